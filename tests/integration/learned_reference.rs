//! External tasks with the reference learned from the inputs (`ik.externalReference` = 1):
//! the period and tasks of the cycle the inputs paddle, the motion it gives against the same
//! technique as parameter tasks, replays and restored states.

use kayak_ergometer::inverse_kinematics::tasks::fourier;
use kayak_ergometer::params::{ExternalReference, Params, TaskParams, TaskSource};
use kayak_ergometer::simulation::{Simulation, TaskInputs};

/// A technique other than the parameters' (the default's amplitudes changed by up to 12 %,
/// its means by a few centimetres and degrees) at `rate` strokes/min.
fn technique(rate: f64) -> TaskParams {
    let mut t = TaskParams {
        stroke_rate: rate,
        ..Default::default()
    };
    for (i, c) in t.coefficients.iter_mut().enumerate() {
        let f = [1.08, 0.92, 1.05, 1.12, 0.95, 1.1, 0.9][i];
        for v in c[1..].iter_mut() {
            *v *= f;
        }
        c[0] += if i < 3 { 0.02 } else { 0.03 } * if i % 2 == 0 { 1.0 } else { -1.0 };
    }
    t
}

fn external_learned() -> Params {
    let mut p = Params::default();
    p.task.source = TaskSource::External;
    p.ik.external_reference = ExternalReference::Learned;
    p
}

fn inputs(tech: &TaskParams, t: f64) -> TaskInputs {
    TaskInputs::with_derivatives(&fourier(tech, t))
}

#[test]
fn the_learned_reference_gives_the_motion_of_the_same_technique_as_parameter_tasks() {
    let tech = technique(86.0);
    let period = 120.0 / 86.0;
    // the same technique as parameter tasks: resolved over its own cycle
    let pf = Params {
        task: tech,
        ..Default::default()
    };
    let mut f = Simulation::new(pf, 0.0, None).unwrap();
    // through the inputs, every parameter at its default (92 strokes/min as the prior)
    let pe = external_learned();
    let mut e = Simulation::new(pe, 0.0, Some(&inputs(&tech, 0.0))).unwrap();
    let h = 1e-3;
    let mut worst: f64 = 0.0;
    let mut worst_before: f64 = 0.0;
    let mut acc_after: f64 = 0.0;
    let mut learned_at = None;
    let mut artefacts_at_learning = 0;
    let mut last_artefacts = 0;
    let mut longest: f64 = 0.0;
    let mut acc_blend: f64 = 0.0;
    for s in 1..=9000 {
        e.set_inputs(&inputs(&tech, e.time())).unwrap();
        let clock = std::time::Instant::now();
        e.step(h).unwrap();
        longest = longest.max(clock.elapsed().as_secs_f64());
        f.step(h).unwrap();
        let t = e.time();
        if e.outputs().ik_artefacts != last_artefacts {
            last_artefacts = e.outputs().ik_artefacts;
            println!("artefact {last_artefacts} at t = {t:.3} s");
        }
        if learned_at.is_none() && e.learned_period().is_some() {
            learned_at = Some(t);
            artefacts_at_learning = e.outputs().ik_artefacts;
        }
        let d = e
            .outputs()
            .joint_angle
            .iter()
            .zip(&f.outputs().joint_angle)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        match learned_at {
            Some(t0) if t > t0 + period + 0.01 => {
                worst = worst.max(d);
                acc_after = e
                    .outputs()
                    .joint_acceleration
                    .iter()
                    .fold(acc_after, |m, a| m.max(a.abs()));
            }
            None => worst_before = worst_before.max(d),
            _ => {
                acc_blend = e
                    .outputs()
                    .joint_acceleration
                    .iter()
                    .fold(acc_blend, |m, a| m.max(a.abs()))
            }
        }
        let _ = s;
    }
    let t0 = learned_at.expect("a cycle is learned");
    let learned = e.learned_period().unwrap();
    println!(
        "learned at t = {t0:.3} s, period {learned:.6} s (signals' {period:.6} s); joint \
         angles vs the parameter run: {worst_before:.3e} rad before, {worst:.3e} rad after the \
         blend; largest joint acceleration after it {acc_after:.1} rad/s²"
    );
    assert!((learned - period).abs() < 1e-4 * period, "{learned}");
    // two of the longest periods searched (1.5 times the prior's 1.304 s) are needed
    assert!(t0 < 4.2, "{t0}");
    assert!(
        worst < 1e-3,
        "joint angles differ from the parameter run by {worst} rad"
    );
    assert!(acc_after < 100.0, "{acc_after}");
    // the parameters' technique as the reference snapped before (the old behaviour); from
    // the switch on, through the blend, nothing snaps
    assert_eq!(e.outputs().ik_artefacts, artefacts_at_learning);
    assert_eq!(f.outputs().ik_artefacts, 0);
    println!(
        "artefacts before the switch: {artefacts_at_learning}; largest joint acceleration in \
         the blend {acc_blend:.1} rad/s²; longest step {:.1} ms (not asserted)",
        longest * 1e3
    );
}

#[test]
fn a_learned_run_replays_bit_identically_and_a_restored_state_continues_it() {
    let tech = technique(96.0);
    let pe = external_learned();
    let run = |n: usize, sim: &mut Simulation| -> Vec<[u64; 3]> {
        (0..n)
            .map(|_| {
                sim.set_inputs(&inputs(&tech, sim.time())).unwrap();
                sim.step(2e-3).unwrap();
                let o = sim.outputs();
                [
                    o.trolley_position.to_bits(),
                    o.joint_angle[12].to_bits(),
                    o.joint_torque[10].to_bits(),
                ]
            })
            .collect()
    };
    let mut a = Simulation::new(pe, 0.0, Some(&inputs(&tech, 0.0))).unwrap();
    let mut b = Simulation::new(pe, 0.0, Some(&inputs(&tech, 0.0))).unwrap();
    // 4.4 s: the cycle is learned and the blend runs
    let first_a = run(2200, &mut a);
    let first_b = run(2200, &mut b);
    assert_eq!(first_a, first_b, "two runs of the same inputs differ");
    assert!(a.learned_period().is_some(), "no cycle learned by 4.4 s");
    // a state saved in the blend, restored into a fresh simulation and serialised through
    // JSON (as the FMU's state bytes are), continues bit for bit
    let snap = a.snapshot();
    let json = serde_json::to_string(&snap).unwrap();
    let back = serde_json::from_str(&json).unwrap();
    let mut c = Simulation::new(pe, 0.0, Some(&inputs(&tech, 0.0))).unwrap();
    c.restore(&back).unwrap();
    let rest_a = run(1500, &mut a);
    let rest_c = run(1500, &mut c);
    assert_eq!(
        rest_a, rest_c,
        "the restored state does not continue the run"
    );
}

#[test]
fn before_a_cycle_is_known_and_without_learning_the_parameters_technique_is_the_reference() {
    // ik.externalReference = 0 (the default): the same run as before the learner existed;
    // = 1: identical until the first cycle is learned
    let tech = technique(86.0);
    let mut p0 = Params::default();
    p0.task.source = TaskSource::External;
    let mut a = Simulation::new(p0, 0.0, Some(&inputs(&tech, 0.0))).unwrap();
    let mut b = Simulation::new(external_learned(), 0.0, Some(&inputs(&tech, 0.0))).unwrap();
    for _ in 0..3000 {
        for s in [&mut a, &mut b] {
            s.set_inputs(&inputs(&tech, s.time())).unwrap();
            s.step(1e-3).unwrap();
        }
        if b.learned_period().is_some() {
            break;
        }
        assert_eq!(
            a.outputs().trolley_position.to_bits(),
            b.outputs().trolley_position.to_bits()
        );
        assert_eq!(a.outputs().joint_angle, b.outputs().joint_angle);
    }
    assert!(a.learned_period().is_none());
}

#[test]
fn a_stroke_rate_ramp_and_a_drifting_technique_are_followed_period_by_period() {
    // 86 -> 98 strokes/min over 12 s (the phase the integral of the rate, the derivatives
    // exact), the technique's amplitudes drifting by 4 % meanwhile: learned again period by
    // period, every switch blended: no branch jump after the first switch, and once the first
    // blend is over (it carries, while its weight is small, the snaps of the parameters'
    // technique as the reference: measured 2 in its first 0.16 s) no artefact, and joint
    // accelerations of paddling
    let base = technique(92.0);
    let unit = TaskParams {
        stroke_rate: 120.0 / (2.0 * std::f64::consts::PI),
        ..base
    };
    let omega = |t: f64| 2.0 * std::f64::consts::PI * (86.0 + 12.0 * (t / 12.0).min(1.0)) / 120.0;
    let d_omega = |t: f64| {
        if t < 12.0 {
            2.0 * std::f64::consts::PI * 1.0 / 120.0
        } else {
            0.0
        }
    };
    let beta = |t: f64| {
        let w0 = 2.0 * std::f64::consts::PI * 86.0 / 120.0;
        let tt = t.min(12.0);
        w0 * tt + 0.5 * d_omega(0.0) * tt * tt + omega(12.0) * (t - tt)
    };
    let at = |t: f64| {
        let mut p = unit;
        let f = 1.0 + 0.04 * (t / 12.0).min(1.0);
        for c in p.coefficients.iter_mut() {
            for v in c[1..].iter_mut() {
                *v *= f;
            }
        }
        // x(β(t)) with ẋ = x′ β̇ and ẍ = x″ β̇² + x′ β̈ (the drift's own rate is negligible:
        // 4 % over 12 s)
        let x = fourier(&p, beta(t));
        let (w, dw) = (omega(t), d_omega(t));
        let mut i = TaskInputs::default();
        for k in 0..7 {
            let j = x.x[k];
            i.value[k] = j.v;
            i.d1[k] = j.d * w;
            i.d2[k] = j.dd * w * w + j.d * dw;
            i.has_d1[k] = true;
            i.has_d2[k] = true;
        }
        i
    };
    let mut e = Simulation::new(external_learned(), 0.0, Some(&at(0.0))).unwrap();
    let mut first = None;
    let (mut acc, mut periods) = (0.0f64, Vec::new());
    let (mut jumps0, mut artefacts0) = (0, 0);
    let mut longest_after: f64 = 0.0;
    let mut last_artefacts = 0;
    let mut artefacts1 = None;
    for _ in 0..14000 {
        e.set_inputs(&at(e.time())).unwrap();
        let clock = std::time::Instant::now();
        e.step(1e-3).unwrap();
        let dt = clock.elapsed().as_secs_f64();
        let o = *e.outputs();
        if o.ik_artefacts != last_artefacts {
            last_artefacts = o.ik_artefacts;
            println!("artefact {last_artefacts} at t = {:.3} s", e.time());
        }
        if let Some(p) = e.learned_period() {
            let t_first = *first.get_or_insert_with(|| {
                jumps0 = o.ik_jumps;
                artefacts0 = o.ik_artefacts;
                e.time()
            });
            if e.time() > t_first + 1.4 {
                longest_after = longest_after.max(dt);
                acc = o.joint_acceleration.iter().fold(acc, |m, a| m.max(a.abs()));
                if artefacts1.is_none() {
                    artefacts1 = Some(o.ik_artefacts);
                }
            }
            if periods.last() != Some(&p) {
                periods.push(p);
            }
        }
    }
    let t0 = first.expect("a cycle is learned");
    println!(
        "first learned at {t0:.2} s; {} periods followed, {:.4} .. {:.4} s; largest joint \
         acceleration after the first blend {acc:.1} rad/s²; longest step after it {:.1} ms (not \
         asserted)",
        periods.len(),
        periods[0],
        periods[periods.len() - 1],
        longest_after * 1e3
    );
    assert!(periods.len() >= 3, "{periods:?}");
    // the rate at the end is 98 /min: the last period learned is that of the signals
    let last = periods[periods.len() - 1];
    assert!((last - 120.0 / 98.0).abs() < 0.01 * last, "{last}");
    assert_eq!(e.outputs().ik_jumps, jumps0);
    println!(
        "artefacts after the first switch: {}, after its blend: {}",
        e.outputs().ik_artefacts - artefacts0,
        e.outputs().ik_artefacts - artefacts1.unwrap()
    );
    assert_eq!(Some(e.outputs().ik_artefacts), artefacts1);
    assert!(acc < 200.0, "{acc}");
}
