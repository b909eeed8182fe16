//! The `Simulation` API: balances checked from the outputs alone, state snapshot
//! and restore, reset, parameter validation, External task source, slack detection.

use kayak_ergometer::inverse_kinematics::tasks::fourier;
use kayak_ergometer::params::{Params, TaskSource};
use kayak_ergometer::simulation::{Simulation, TaskInputs, WARN_IK_ARTEFACT, WARN_ROPE_SLACK};
use kayak_ergometer::Outputs;

fn run(sim: &mut Simulation, n: usize, h: f64) -> Vec<Outputs> {
    let mut out = Vec::with_capacity(n);
    for _ in 0..n {
        sim.step(h).unwrap();
        out.push(*sim.outputs());
    }
    out
}

#[test]
fn newton_equations_hold_from_the_outputs_alone() {
    let p = Params::default();
    let mut sim = Simulation::new(p, 0.0, None).unwrap();
    let h = 1e-3;
    let out = run(&mut sim, 1500, h);
    let m_t = p.geometry.trolley_mass;
    let m_p = sim.model().paddler_mass;
    let (mut worst_t, mut worst_p, mut worst_root): (f64, f64, f64) = (0.0, 0.0, 0.0);
    for i in 2..out.len() - 2 {
        let o = &out[i];
        // trolley: m_T q̈26 = λ1 + F_f − (seat + feet)_x (the paddler pushes back)
        let contacts_x = o.seat_force[0] + o.foot_force[0][0] + o.foot_force[1][0];
        let lhs = m_t * o.trolley_acceleration;
        let rhs = o.bungee_force + o.friction_force - contacts_x;
        let scale = [
            lhs,
            o.bungee_force,
            contacts_x,
            o.tip_force[0][0],
            o.tip_force[1][0],
        ]
        .iter()
        .fold(0.0f64, |a, b| a.max(b.abs()));
        let r = (lhs - rhs).abs() / scale;
        assert!(r < 1e-6, "trolley Newton residual {r} at t = {}", o.time);
        worst_t = worst_t.max(r);
        // paddler: total external x-force = m × CoM x-acceleration (central difference of
        // the CoM output). q̈26 jumps
        // at a mode switch, so points whose difference stencil contains one are skipped.
        if out[i + 2].event_count != out[i - 2].event_count {
            continue;
        }
        let fx = contacts_x + o.tip_force[0][0] + o.tip_force[1][0];
        let x = |k: usize| out[k].athlete_com[0];
        // fourth-order central difference, error h⁴ x⁽⁶⁾/90
        let acc = (-x(i + 2) + 16.0 * x(i + 1) - 30.0 * x(i) + 16.0 * x(i - 1) - x(i - 2))
            / (12.0 * h * h);
        let r = (fx - m_p * acc).abs() / scale;
        assert!(r < 1e-4, "paddler Newton residual {r} at t = {}", o.time);
        worst_p = worst_p.max(r);
    }
    // six root equations after the contacts, and no yaw moment left for the seat: at every
    // step of a further cycle, not at one instant
    let mut worst_q1: f64 = 0.0;
    for _ in 0..1304 {
        sim.step(h).unwrap();
        let e = sim.evaluation().unwrap();
        worst_root = worst_root.max(e.contacts.root_residual);
        worst_q1 = worst_q1.max(e.contacts.pelvis_torque.abs());
    }
    println!(
        "trolley {worst_t:e}, paddler {worst_p:e}, root {worst_root:e}, q1 torque {worst_q1:e}"
    );
    // rounding of forces of order 1e3 N: measured 4.1e-11 (root) and 3.8e-11 N·m (q1)
    assert!(worst_root < 1e-9, "root residual {worst_root}");
    assert!(worst_q1 < 1e-9, "pelvis torque {worst_q1}");
}

#[test]
fn snapshot_restore_continues_bit_identically_and_reset_replays() {
    let p = Params::default();
    let mut a = Simulation::new(p, 0.0, None).unwrap();
    run(&mut a, 400, 1e-3);
    let snap = a.snapshot();
    let text = serde_json::to_string(&snap).unwrap();
    let after_a = run(&mut a, 400, 1e-3);
    let mut b = Simulation::new(p, 0.0, None).unwrap();
    b.restore(&serde_json::from_str(&text).unwrap()).unwrap();
    let after_b = run(&mut b, 400, 1e-3);
    for (x, y) in after_a.iter().zip(&after_b) {
        assert_eq!(
            serde_json::to_string(x).unwrap(),
            serde_json::to_string(y).unwrap()
        );
    }
    // reset replays the run from the start
    let first = {
        let mut c = Simulation::new(p, 0.0, None).unwrap();
        run(&mut c, 300, 1e-3)
    };
    a.reset().unwrap();
    assert_eq!(a.time(), 0.0);
    let again = run(&mut a, 300, 1e-3);
    assert_eq!(first, again);
}

#[test]
fn invalid_parameters_are_refused_with_their_name() {
    type Mutation = Box<dyn Fn(&mut Params)>;
    let cases: Vec<(&str, Mutation)> = vec![
        ("athlete.mass", Box::new(|p| p.athlete.mass = f64::NAN)),
        ("athlete.mass", Box::new(|p| p.athlete.mass = -70.0)),
        ("trolley.mass", Box::new(|p| p.geometry.trolley_mass = 0.0)),
        (
            "brake.shaft.inertia",
            Box::new(|p| p.ergometer.shaft_inertia = -0.01),
        ),
        (
            "brake.pulley.inertia",
            Box::new(|p| p.ergometer.pulley_inertia = 0.0),
        ),
        (
            "brake.pulleyRadius",
            Box::new(|p| p.ergometer.pulley_radius = f64::INFINITY),
        ),
        ("paddle.mass", Box::new(|p| p.geometry.paddle_mass = 0.0)),
    ];
    for (name, set) in cases {
        let mut p = Params::default();
        set(&mut p);
        let e = Simulation::new(p, 0.0, None).unwrap_err().to_string();
        assert!(e.contains(name), "{name}: {e}");
    }
    // a fixed parameter cannot change during a run; a tunable one can
    let mut sim = Simulation::new(Params::default(), 0.0, None).unwrap();
    sim.step(1e-3).unwrap();
    let mut p = *sim.params();
    p.geometry.trolley_mass = 30.0;
    assert!(sim.set_params(p).is_err());
    let mut p = *sim.params();
    p.ergometer.brake_p2 = -3e-3;
    p.task.stroke_rate = 100.0;
    sim.set_params(p).unwrap();
    sim.step(1e-3).unwrap();
    assert!(sim.outputs().trolley_position.is_finite());
    // NaN step size or inputs are refused and nothing is lost
    assert!(sim.step(f64::NAN).is_err());
    let mut bad = TaskInputs::default();
    bad.value[2] = f64::NAN;
    let e = sim.set_inputs(&bad).unwrap_err().to_string();
    assert!(e.contains("task.paddle.z"), "{e}");
    sim.step(1e-3).unwrap();
}

#[test]
fn external_source_with_exact_derivatives_reproduces_the_fourier_run() {
    let p = Params::default();
    let mut f = Simulation::new(p, 0.0, None).unwrap();
    let mut pe = p;
    pe.task.source = TaskSource::External;
    let inputs_at = |t: f64| TaskInputs::with_derivatives(&fourier(&p.task, t));
    let mut e = Simulation::new(pe, 0.0, Some(&inputs_at(0.0))).unwrap();
    let h = 1e-3;
    let mut worst: f64 = 0.0;
    for s in 1..=2000 {
        e.set_inputs(&inputs_at(e.time())).unwrap();
        e.step(h).unwrap();
        f.step(h).unwrap();
        let d = (e.outputs().trolley_position - f.outputs().trolley_position).abs();
        worst = worst.max(d);
        let _ = s;
    }
    // the quadratic over each 1 ms step differs from the series by ~x⃛h³/6 ≈ 1e-9
    assert!(worst < 1e-6, "trolley positions differ by {worst} m");
    println!("External vs Fourier: largest trolley difference {worst:e} m");
}

#[test]
fn a_snapped_joint_of_external_motion_is_counted_as_an_artefact() {
    // the default technique through the inputs: smooth, no artefact; the same with the
    // paddle's middle carried 3 cm forward within 10 ms from t = 0.5 s (a quintic smoothstep,
    // with its exact derivatives: an acceleration and a deceleration lobe of 1 700 m/s²):
    // the joints follow it at thousands of rad/s², which the counter sees (once per lobe
    // above the bound), with the warning in those steps only
    let p = Params::default();
    let mut pe = p;
    pe.task.source = TaskSource::External;
    for kink in [0.0, 0.03] {
        let inputs_at = |t: f64| {
            let mut i = TaskInputs::with_derivatives(&fourier(&p.task, t));
            let (w, u) = (0.01, ((t - 0.5) / 0.01).clamp(0.0, 1.0));
            let s = u * u * u * (10.0 - 15.0 * u + 6.0 * u * u);
            let ds = 30.0 * u * u * (1.0 - u) * (1.0 - u) / w;
            let dds = 60.0 * u * (1.0 - u) * (1.0 - 2.0 * u) / (w * w);
            i.value[0] += kink * s;
            i.d1[0] += kink * ds;
            i.d2[0] += kink * dds;
            i
        };
        let mut e = Simulation::new(pe, 0.0, Some(&inputs_at(0.0))).unwrap();
        let mut warned = Vec::new();
        let mut largest: f64 = 0.0;
        for s in 0..1500 {
            e.set_inputs(&inputs_at(e.time())).unwrap();
            let info = e.step(1e-3).unwrap();
            if info.warnings & WARN_IK_ARTEFACT != 0 {
                warned.push(s);
            }
            let o = e.outputs();
            largest = o
                .joint_acceleration
                .iter()
                .fold(largest, |m, a| m.max(a.abs()));
        }
        let n = e.outputs().ik_artefacts;
        println!(
            "kink {kink} m: {n} artefacts, warned at steps {warned:?}, largest joint \
             acceleration {largest:.0} rad/s²"
        );
        if kink == 0.0 {
            assert_eq!(n, 0);
            assert!(warned.is_empty());
            assert!(largest < 100.0, "{largest}");
        } else {
            assert!(largest > 300.0, "{largest}");
            assert!((1..=2).contains(&n), "{n} excursions");
            assert_eq!(warned.len(), n as usize);
            assert!(warned.iter().all(|s| (499..=511).contains(s)), "{warned:?}");
        }
    }
}

#[test]
fn a_rope_without_return_cord_goes_slack_and_is_flagged() {
    let mut p = Params::default();
    p.ergometer.cord_k1 = 0.0;
    p.ergometer.cord_k2 = 0.0;
    let mut sim = Simulation::new(p, 0.0, None).unwrap();
    let mut warned = false;
    let mut flagged = false;
    for _ in 0..1500 {
        let info = sim.step(1e-3).unwrap();
        warned |= info.warnings & WARN_ROPE_SLACK != 0;
        flagged |= sim.outputs().rope_slack;
        let o = sim.outputs();
        assert!(o.trolley_position.is_finite() && o.rope_tension.iter().all(|v| v.is_finite()));
    }
    assert!(flagged && warned);
}

#[test]
fn energy_of_the_air_brake_balances_over_a_cycle_of_the_default_motion() {
    // Σ rope work on the pulleys = Δ(shaft + pulley kinetic energy) + brake dissipation
    // + Δ(return-cord energy), with the IK-driven motion of the default scenario
    let p = Params::default();
    let mut sim = Simulation::new(p, 0.0, None).unwrap();
    let h = 1e-3;
    let energy = |sim: &Simulation| {
        let e = sim.evaluation().unwrap().ergo;
        let s = sim.ergo_state();
        let stored = e.shaft_kinetic
            + e.pulley_kinetic.iter().sum::<f64>()
            + e.cord_energy.iter().sum::<f64>();
        (s.rope_work.iter().sum::<f64>(), s.brake_work, stored)
    };
    for _ in 0..2000 {
        sim.step(h).unwrap();
    }
    let (w0, b0, e0) = energy(&sim);
    let t_end = sim.time() + p.cycle_period();
    while sim.time() < t_end - 1e-12 {
        sim.step(h.min(t_end - sim.time())).unwrap();
    }
    let (w1, b1, e1) = energy(&sim);
    let rope = w1 - w0;
    let rhs = (b1 - b0) + (e1 - e0);
    let r = (rope - rhs).abs() / rope.abs();
    println!(
        "cycle rope work {rope:.4} J, brake {:.4} J, residual {r:e}",
        b1 - b0
    );
    assert!(rope > 100.0);
    assert!(r < 1e-4, "energy residual {r}");
}

/// A freewheel cannot overrun its shaft: φ̇_i ≤ ω at every output (up to the event
/// tolerance times the pulley acceleration).
fn assert_freewheels(o: &Outputs) {
    for i in 0..2 {
        assert!(
            o.pulley_speed[i] <= o.shaft_speed + 1e-6,
            "pulley {i} overruns the shaft at t = {}: {} > {}",
            o.time,
            o.pulley_speed[i],
            o.shaft_speed
        );
    }
}

#[test]
fn freewheels_never_overrun_the_shaft_in_the_default_run() {
    let mut sim = Simulation::new(Params::default(), 0.0, None).unwrap();
    assert_freewheels(sim.outputs());
    for o in run(&mut sim, 3000, 1e-3) {
        assert_freewheels(&o);
    }
}

#[test]
fn tunable_task_changes_mid_run_keep_the_hybrid_state_consistent() {
    // a faster stroke with a wider azimuth swing set at t = 0.55 s, while the brake is free:
    // the tip speeds jump at that instant, so a pulley now pays out faster than the coasting
    // shaft. The freewheel must then drive it at once (without the consistency step the
    // pulleys overran the shaft by up to 17 rad/s), and the run goes on.
    let mut sim = Simulation::new(Params::default(), 0.0, None).unwrap();
    run(&mut sim, 550, 1e-3);
    assert_eq!(
        sim.outputs().brake_mode,
        0,
        "the change falls in a free phase"
    );
    let mut p = *sim.params();
    p.task.stroke_rate = 130.0;
    p.task.coefficients[3][1] = 0.8;
    sim.set_params(p).unwrap();
    for o in run(&mut sim, 1500, 1e-3) {
        assert_freewheels(&o);
        assert!(o.task_residual < 1e-9 && o.trolley_position.is_finite());
    }
    // a change of the brake and bungee coefficients is smooth
    let mut p = *sim.params();
    p.ergometer.brake_p2 *= 1.5;
    p.ergometer.bungee_a1 *= 1.2;
    sim.set_params(p).unwrap();
    for o in run(&mut sim, 500, 1e-3) {
        assert_freewheels(&o);
    }
}

#[test]
fn an_unreachable_task_keeps_the_simulation_running_with_a_residual() {
    // the paddle middle moved 0.65 m (partly reachable) and 1.65 m forward during a run,
    // and unreachable from the start: the closest pose is used, the residual is reported, a warning is raised once,
    // every output stays finite and the steps keep their normal cost (no crawl)
    use kayak_ergometer::simulation::WARN_TASK_UNREACHABLE;
    for c1 in [1.0, 2.0] {
        let mut sim = Simulation::new(Params::default(), 0.0, None).unwrap();
        run(&mut sim, 1000, 1e-3);
        let mut p = *sim.params();
        p.task.coefficients[0][0] = c1;
        sim.set_params(p).unwrap();
        let mut warned = 0;
        for _ in 0..1000 {
            let info = sim.step(1e-3).unwrap();
            warned += (info.warnings & WARN_TASK_UNREACHABLE != 0) as u32;
            let o = sim.outputs();
            if c1 == 2.0 {
                assert!(o.task_residual > 0.1, "residual {}", o.task_residual);
            }
            let v = [
                o.trolley_position,
                o.rope_tension[0],
                o.seat_force[2],
                o.joint_power,
            ];
            assert!(v.iter().all(|x| x.is_finite()));
            assert!(o
                .joint_angle
                .iter()
                .chain(o.joint_velocity.iter())
                .all(|x| x.is_finite()));
        }
        // c1 = 1.0 is reachable at some phases of the cycle (several excursions), 2.0 never
        if c1 == 2.0 {
            assert_eq!(warned, 1, "one warning per excursion");
        } else {
            assert!(warned >= 1);
        }
    }
    let mut p = Params::default();
    p.task.coefficients[0][0] = 2.0;
    let mut sim = Simulation::new(p, 0.0, None).unwrap();
    assert!(sim.outputs().task_residual > 0.1);
    run(&mut sim, 200, 1e-3);
    assert!(sim.outputs().trolley_position.is_finite());
}

/// One evaluation of the prescribed motion per kinematic node: a 1 ms step is one node (the
/// kinematics step is 2 ms), from the motion cache or from an IK solve, each converged and
/// without a jump, the largest residual at the IK's bound.
#[test]
fn one_motion_evaluation_per_kinematic_node() {
    for cache in [true, false] {
        let mut p = Params::default();
        p.solver.motion_cache = cache;
        let mut sim = Simulation::new(p, 0.0, None).unwrap();
        let before = *sim.ik_stats();
        for _ in 0..500 {
            sim.step(1e-3).unwrap();
        }
        for _ in 0..50 {
            sim.step(5e-3).unwrap(); // three nodes each (2 ms apart at most)
        }
        let s = *sim.ik_stats();
        println!("cache {cache}: {before:?} -> {s:?}");
        assert_eq!(
            s.evaluations - before.evaluations,
            500 + 50 * 3,
            "cache {cache}"
        );
        assert_eq!((s.unconverged, s.jumps), (0, 0));
        assert!(s.max_residual <= 1e-12, "{}", s.max_residual);
    }
}

/// A run that starts at t0 ≠ 0 (an FMI master's start time) with a shaft turned to a given
/// angle: the ergometer state starts there, at rest in its bookkeeping (no event, no work),
/// and the first step advances it by the step only.
#[test]
fn a_run_starts_at_its_start_time_and_initial_shaft_angle() {
    let mut p = Params::default();
    p.initial.shaft_angle = 1.3;
    let t0 = 2.5;
    let mut sim = Simulation::new(p, t0, None).unwrap();
    let s = *sim.ergo_state();
    assert_eq!((s.t, s.q29, s.event_count), (t0, 1.3, 0));
    assert_eq!((s.rope_work, s.brake_work), ([0.0; 2], 0.0));
    assert!(s.h_next > 0.0 && s.h_next <= p.solver.max_step);
    sim.step(1e-3).unwrap();
    let s1 = *sim.ergo_state();
    assert_eq!(s1.t, t0 + 1e-3);
    // one millisecond of shaft rotation, not 2.5 s of it
    assert!((s1.q29 - 1.3).abs() < 0.1, "{}", s1.q29);
}

#[test]
fn a_step_longer_than_the_bound_is_refused_before_any_work() {
    use kayak_ergometer::simulation::MAX_NODES_PER_STEP;
    let p = Params::default();
    let mut a = Simulation::new(p, 0.0, None).unwrap();
    let mut b = Simulation::new(p, 0.0, None).unwrap();
    let max = a.max_step();
    assert_eq!(max, MAX_NODES_PER_STEP as f64 * p.solver.kinematics_step);
    for h in [1e15, max * (1.0 + 1e-12), f64::MAX] {
        let e = a.step(h).unwrap_err().to_string();
        assert!(
            e.contains("longer than") && e.contains("kinematic nodes"),
            "{e}"
        );
        assert_eq!(a.time(), 0.0, "nothing changed");
    }
    // the refused steps left nothing behind: the run goes on as a fresh one
    let x = run(&mut a, 50, 1e-3);
    let y = run(&mut b, 50, 1e-3);
    assert_eq!(x, y);
}

#[test]
fn a_step_whose_integrator_work_passes_the_bound_ends_early_at_a_node() {
    use kayak_ergometer::simulation::MAX_INTEGRATOR_STEPS_PER_STEP;
    let mut p = Params::default();
    // an internal step of at most 1 µs: 2 000 integrator steps per 2 ms node, so the bound
    // of 10⁶ is reached after 500 nodes (1 s) of a 4 s step
    p.solver.max_step = 1e-6;
    let h = p.solver.kinematics_step;
    let mut a = Simulation::new(p, 0.0, None).unwrap();
    let info = a.step(4.0).unwrap();
    assert!(info.ended_early);
    let t = a.time();
    let nodes = t / h;
    assert!((nodes - nodes.round()).abs() < 1e-6, "ended at a node: {t}");
    let per_node = h / 1e-6;
    let expected = MAX_INTEGRATOR_STEPS_PER_STEP as f64 / per_node * h;
    assert!(
        t > 0.0 && t < 4.0 && (t - expected).abs() < 0.05 * expected,
        "{t} vs {expected}"
    );
    // the state there is consistent: a step on from it is an ordinary step
    let next = a.step(1e-3).unwrap();
    assert!(!next.ended_early);
    assert!((a.time() - (t + 1e-3)).abs() < 1e-12);
    assert!(a.outputs().trolley_position.is_finite());
}
