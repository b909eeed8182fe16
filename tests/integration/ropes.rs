//! Compliant ropes (`rope.model` = 1): convergence to the rigid model, the energy balance with
//! the ropes' spring energy and damping loss, slack ropes, located taut/slack switches and the
//! state restore. The ergometer alone is driven by the analytic paddling stroke.

use crate::ergometer_common::SineMotion;

use kayak_ergometer::forward_dynamics::ergometer::modes::Switch;
use kayak_ergometer::forward_dynamics::ergometer::{BrakeMode, ErgoState, ErgometerModel};
use kayak_ergometer::forward_dynamics::integrator::{Event, HybridIntegrator};
use kayak_ergometer::inverse_kinematics::motion::MotionSource;
use kayak_ergometer::params::RopeModel;
use kayak_ergometer::simulation::Simulation;
use kayak_ergometer::Params;

/// Equivalent mass of the shaft and a pulley seen through the rope [kg]: (I29 + I_p) / R².
fn catch_mass(p: &Params) -> f64 {
    let e = &p.ergometer;
    (e.shaft_inertia + e.pulley_inertia) / (e.pulley_radius * e.pulley_radius)
}

fn compliant(k: f64, c: f64) -> Params {
    let mut p = Params::default();
    p.ergometer.rope_model = RopeModel::Compliant;
    p.ergometer.rope_stiffness = k;
    p.ergometer.rope_damping = c;
    p
}

/// What a run of the ergometer under the paddling stroke gives.
struct Run {
    /// Brake switches (time order).
    brake_events: Vec<Event>,
    /// Rope switches.
    rope_events: Vec<Event>,
    /// Largest tension of either rope over the last three cycles [N].
    peak: f64,
    /// Mean power of the tips on the ropes over the last three cycles [W].
    mean_tip_power: f64,
    /// Trolley position at the sampling points [m].
    q26: Vec<f64>,
    /// Final state.
    state: ErgoState,
    /// Smallest rope-damping power and smallest tension seen [W], [N].
    min_loss: f64,
    min_tension: f64,
}

/// Four cycles in communication steps of `dt`, sampling the tensions at every step.
fn run(p: &Params, dt: f64) -> Run {
    let model = ErgometerModel::new(p).unwrap();
    let mut motion = SineMotion::paddling();
    let mut s = model.initial_state(&motion.motion(0.0).unwrap());
    let mut integ = HybridIntegrator::new();
    let period = motion.period;
    let n = (4.0 * period / dt).round() as usize;
    let mut out = Run {
        brake_events: Vec::new(),
        rope_events: Vec::new(),
        peak: 0.0,
        mean_tip_power: 0.0,
        q26: Vec::with_capacity(n),
        state: s,
        min_loss: f64::INFINITY,
        min_tension: f64::INFINITY,
    };
    let (mut work, mut time) = (0.0, 0.0);
    for i in 1..=n {
        let t = i as f64 * dt;
        let r = integ.advance(&model, &mut s, &mut motion, t).unwrap();
        for e in r.events() {
            if matches!(e.switch, Switch::Brake(_)) {
                out.brake_events.push(*e);
            } else {
                out.rope_events.push(*e);
            }
        }
        let e = model.evaluate(&s, &motion.motion(t).unwrap());
        assert!(e.tension.iter().all(|v| v.is_finite()) && e.trolley_acc.is_finite());
        out.q26.push(s.q26);
        out.min_loss = out.min_loss.min(e.damper_power);
        out.min_tension = out.min_tension.min(e.tension[0].min(e.tension[1]));
        if t > period {
            out.peak = out.peak.max(e.tension[0].max(e.tension[1]));
            work += (e.tip_power[0] + e.tip_power[1]) * dt;
            time += dt;
        }
    }
    out.mean_tip_power = work / time;
    out.state = s;
    out
}

/// Freewheel switches grouped into clusters: a compliant rope can make the freewheel rattle,
/// a release followed within `gap` by a re-catch and a second release (the rope's stored
/// stretch whips the light pulley ahead of the shaft). Each cluster: its first time and the
/// mode after its last switch; and the number of extra switches.
fn clusters(events: &[Event], gap: f64) -> (Vec<(f64, BrakeMode)>, usize) {
    let mut out: Vec<(f64, BrakeMode)> = Vec::new();
    let mut last_time = f64::NEG_INFINITY;
    for e in events {
        if e.time - last_time < gap {
            if let Some(c) = out.last_mut() {
                c.1 = e.to;
            }
        } else {
            out.push((e.time, e.to));
        }
        last_time = e.time;
    }
    let extra = events.len() - out.len();
    (out, extra)
}

/// As the rope stiffens, with the catch critically damped (c = 2√(k m), m the shaft's and a
/// pulley's inertia seen through the rope), the compliant model converges to the rigid one:
/// peak tension, mean power, the catch and release times and the trolley. The freewheel may
/// rattle at a release (a re-catch within microseconds); those switches are counted apart.
/// The table is the model document's.
#[test]
fn compliant_ropes_converge_to_the_rigid_model() {
    let dt = 2e-4;
    let rigid = run(&Params::default(), dt);
    let (rigid_clusters, rigid_extra) = clusters(&rigid.brake_events, 1e-3);
    assert_eq!(rigid_extra, 0);
    println!(
        "rigid: peak {:.2} N, mean tip power {:.3} W, {} switches",
        rigid.peak,
        rigid.mean_tip_power,
        rigid.brake_events.len()
    );
    let m = catch_mass(&Params::default());
    println!(
        "| k [N/m] | c [N s/m] | peak [N] | mean power [W] | largest switch shift [ms] | rattle switches | largest trolley difference [mm] |"
    );
    let mut errors = Vec::new();
    for k in [1e4, 1e5, 1e6] {
        let c = 2.0 * (k * m).sqrt();
        let r = run(&compliant(k, c), dt);
        let (cl, extra) = clusters(&r.brake_events, 1e-3);
        assert_eq!(cl.len(), rigid_clusters.len(), "k {k}");
        let shift = cl
            .iter()
            .zip(&rigid_clusters)
            .map(|(a, b)| {
                assert_eq!(a.1, b.1, "k {k}: mode after the switch at {}", a.0);
                (a.0 - b.0).abs()
            })
            .fold(0.0, f64::max);
        let dq = r
            .q26
            .iter()
            .zip(&rigid.q26)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        println!(
            "| {k:.0e} | {c:.0} | {:.2} | {:.3} | {:.3} | {extra} | {:.3} |",
            r.peak,
            r.mean_tip_power,
            1e3 * shift,
            1e3 * dq
        );
        // the rope only dissipates, and never pushes
        assert!(r.min_loss >= -1e-9, "k {k}: damping power {}", r.min_loss);
        assert!(r.min_tension >= 0.0, "k {k}: a compliant rope pushed");
        errors.push((
            (r.peak - rigid.peak).abs() / rigid.peak,
            (r.mean_tip_power - rigid.mean_tip_power).abs() / rigid.mean_tip_power,
            shift,
            dq,
        ));
    }
    let (first, stiff) = (errors[0], errors[2]);
    assert!(
        stiff.0 < 0.01,
        "peak tension {:.2} % off at 1e6 N/m",
        100.0 * stiff.0
    );
    assert!(stiff.1 < 1e-3, "mean power {:.3} % off", 100.0 * stiff.1);
    assert!(
        stiff.2 < 1e-3 && stiff.3 < 1e-3,
        "shift {} s, trolley {} m",
        stiff.2,
        stiff.3
    );
    // and every error is smaller at 1e6 than at 1e4 N/m
    assert!(
        stiff.1 < first.1 && stiff.2 < first.2 && stiff.3 < first.3,
        "{errors:?}"
    );
}

/// Energy over two cycles of the default compliant rope: the tips' work on the ropes equals
/// the ropes' work on the pulleys plus the change of the ropes' spring energy plus their
/// damping loss, and the pulleys' work goes into the shaft, pulleys, cords and brake.
#[test]
fn compliant_rope_energy_balance_closes() {
    let mut p = compliant(
        kayak_ergometer::params::DEFAULT_ROPE_STIFFNESS,
        kayak_ergometer::params::DEFAULT_ROPE_DAMPING,
    );
    p.solver.tolerance = 1e-10;
    let model = ErgometerModel::new(&p).unwrap();
    let mut motion = SineMotion::paddling();
    let m0 = motion.motion(0.0).unwrap();
    let mut s = model.initial_state(&m0);
    let e0 = model.evaluate(&s, &m0);
    let mut integ = HybridIntegrator::new();
    let t_end = 2.0 * motion.period;
    let n = (t_end / 1e-3).round() as usize;
    let mut events = 0;
    for i in 1..=n {
        let r = integ
            .advance(&model, &mut s, &mut motion, t_end * i as f64 / n as f64)
            .unwrap();
        events += r.n_events;
    }
    let e1 = model.evaluate(&s, &motion.motion(t_end).unwrap());
    let tip = s.tip_work[0] + s.tip_work[1];
    let pulleys = s.rope_work[0] + s.rope_work[1];
    let spring =
        (e1.spring_energy[0] + e1.spring_energy[1]) - (e0.spring_energy[0] + e0.spring_energy[1]);
    let rope_residual = tip - pulleys - spring - s.damper_work;
    let stored = |e: &kayak_ergometer::forward_dynamics::ergometer::ErgoEval| {
        e.shaft_kinetic
            + e.pulley_kinetic[0]
            + e.pulley_kinetic[1]
            + e.cord_energy[0]
            + e.cord_energy[1]
    };
    let shaft_residual = pulleys - (stored(&e1) - stored(&e0)) - s.brake_work;
    println!(
        "tip work {tip:.6} J = pulleys {pulleys:.6} + spring {spring:.3e} + damping {:.6} J \
         (residual {rope_residual:.2e}); pulleys: residual {shaft_residual:.2e}; {events} events",
        s.damper_work
    );
    assert!(tip > 100.0 && s.damper_work > 0.0 && events > 4);
    assert!(rope_residual.abs() <= 1e-6 * tip, "{rope_residual:e}");
    assert!(shaft_residual.abs() <= 1e-6 * tip, "{shaft_residual:e}");
}

/// A stroke far too fast for the pulleys' return cords: the ropes go slack on the recovery
/// (τ = 0, never negative, no NaN), and every taut/slack switch is located where its
/// indicator crosses zero.
#[test]
fn slack_ropes_carry_no_force_and_their_switches_are_located() {
    let p = compliant(2e4, 30.0); // lightly damped: the ropes bounce
    let model = ErgometerModel::new(&p).unwrap();
    let mut motion = SineMotion::paddling();
    motion.period *= 0.5; // twice the stroke rate: the cord cannot rewind the rope in time
    let mut s = model.initial_state(&motion.motion(0.0).unwrap());
    let mut integ = HybridIntegrator::new();
    let (mut slack_samples, mut rope_events) = (0, Vec::new());
    for i in 1..=(4.0 * motion.period / 1e-3).round() as usize {
        let t = i as f64 * 1e-3;
        let r = integ.advance(&model, &mut s, &mut motion, t).unwrap();
        rope_events.extend(
            r.events()
                .iter()
                .filter(|e| !matches!(e.switch, Switch::Brake(_)))
                .copied(),
        );
        let e = model.evaluate(&s, &motion.motion(t).unwrap());
        for side in 0..2 {
            assert!(e.tension[side].is_finite() && e.tension[side] >= 0.0);
            if !s.rope_taut[side] {
                assert_eq!(e.tension[side], 0.0);
                slack_samples += 1;
            }
        }
    }
    println!(
        "{} rope switches, {slack_samples} slack samples",
        rope_events.len()
    );
    assert!(rope_events.len() >= 4 && slack_samples > 50);
    assert_eq!(s.rope_events as usize, rope_events.len());
    for ev in &rope_events {
        // the state at the event, still before the switch: the firing indicator is ~0
        let m = motion.motion(ev.time).unwrap();
        let e = model.evaluate(&ev.state, &m);
        let (side, g) = match ev.switch {
            Switch::Slack(i) => (i, -e.tension_candidate[i]),
            Switch::Taut(i) => (
                i,
                (p.ergometer.rope_stiffness * e.stretch[i]).min(e.tension_candidate[i]),
            ),
            _ => unreachable!(),
        };
        // |dg/dt| ≲ k |ṡ| + c |s̈| ≈ 2e4 N/s here: 1e-12 s of event tolerance is far below 1e-6 N
        assert!(
            (0.0..1e-6).contains(&g),
            "side {side} at {}: g = {g:e}",
            ev.time
        );
    }
}

/// A compliant run saved and restored mid-stroke continues bit for bit (the pulley states and
/// the taut/slack flags are part of the state).
#[test]
fn compliant_state_restore_continues_bit_identically() {
    let p = compliant(2e4, 30.0);
    let mut sim = Simulation::new(p, 0.0, None).unwrap();
    for _ in 0..700 {
        sim.step(1e-3).unwrap();
    }
    let snap = sim.snapshot();
    let json = serde_json::to_string(&snap).unwrap();
    let mut a = Vec::new();
    for _ in 0..300 {
        sim.step(1e-3).unwrap();
        a.push(*sim.outputs());
    }
    let mut other = Simulation::new(Params::default(), 0.0, None).unwrap();
    other
        .restore(&serde_json::from_str(&json).unwrap())
        .unwrap();
    for (i, want) in a.iter().enumerate() {
        other.step(1e-3).unwrap();
        assert_eq!(other.outputs(), want, "step {i}");
    }
    assert!(a.iter().any(|o| o.rope_stretch[0] != 0.0));
}
