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
