//! The Model Exchange view of the monolith (`Simulation::me_*`, no FMI): its event
//! indicators change sign where the Co-Simulation integrator locates the switches, its event
//! update makes the integrator's switches, the declared derivative dependencies are the true
//! ones, the outputs agree with the derivatives, the unsupported configurations are refused
//! by name, and the derivative path allocates nothing.

use kayak_ergometer::forward_dynamics::ergometer::BrakeMode;
use kayak_ergometer::params::{RopeModel, TaskSource};
use kayak_ergometer::simulation::{
    ModeSwitch, ME_ARM_FRACTION, ME_DERIVATIVE_DEPENDENCIES, ME_NX, ME_NZ,
};
use kayak_ergometer::{variables, Params, SimError, Simulation};

use crate::alloc_counter::allocations;

fn default_sim() -> Simulation {
    Simulation::new(Params::default(), 0.0, Some(&variables::default_inputs())).unwrap()
}

/// Runs Co-Simulation for `duration` s in 1 ms steps; returns the switches.
fn run_cs(sim: &mut Simulation, duration: f64) -> Vec<ModeSwitch> {
    let mut out = Vec::new();
    let n = (duration / 1e-3).round() as usize;
    for _ in 0..n {
        let info = sim.step(1e-3).unwrap();
        out.extend_from_slice(info.switches());
    }
    out
}

/// A copy of `base` in Model Exchange at time `t` [s] with the states `x` in mode `mode`,
/// every indicator armed.
fn me_at(base: &Simulation, t: f64, x: &[f64; ME_NX], mode: BrakeMode) -> Simulation {
    let mut snap = base.snapshot();
    snap.ergo.t = t;
    [snap.ergo.q26, snap.ergo.v26, snap.ergo.q29, snap.ergo.omega] = *x;
    snap.ergo.mode = mode;
    snap.me_armed = [true; 5];
    let mut s = base.clone();
    s.restore(&snap).unwrap();
    s
}

#[test]
fn event_indicators_change_sign_where_the_integrator_switches() {
    let mut cs = default_sim();
    let switches = run_cs(&mut cs, 3.0);
    // the default run switches about 3 times a second
    assert!(switches.len() >= 8, "{} switches", switches.len());
    // the switch is located to solver.eventTolerance = 1e-12 s; 1e-9 s either side the
    // firing indicator is ġ·1e-9 away from zero, about 1e-7 rad/s or N·m, while the motion
    // of Model Exchange (the motion cache at t) and of Co-Simulation (quintic Hermite between
    // 2 ms nodes) differ by ~1e-10 relative
    let delta = 1e-9;
    let mut i = 0;
    let mut checked = 0;
    while i < switches.len() {
        let first = switches[i];
        let group: Vec<ModeSwitch> = switches[i..]
            .iter()
            .take_while(|s| s.time == first.time)
            .copied()
            .collect();
        let from = BrakeMode::from_code(first.from).unwrap();
        let at = |dt: f64| {
            let mut s = me_at(&cs, first.time, &first.state, from);
            let dx = s.me_derivatives().unwrap();
            // x(t* + dt) to O(dt²) ~ 1e-18 of the states' second derivatives
            let x: [f64; ME_NX] = std::array::from_fn(|k| first.state[k] + dt * dx[k]);
            s.me_set_time(first.time + dt);
            s.me_set_states(&x);
            s
        };
        let mut before = at(-delta);
        let z = before.me_indicators().unwrap();
        let ev = before.me_event().unwrap();
        assert_eq!(
            ev.n,
            0,
            "t* - 1e-9 = {}: the event update switched ({:?}), indicators {z:?}",
            first.time - delta,
            ev.switches()
        );
        assert!(z.iter().all(|v| *v < 0.0), "{z:?}");
        let mut after = at(delta);
        let z = after.me_indicators().unwrap();
        assert!(z.iter().any(|v| *v >= 0.0), "t* + 1e-9: {z:?}");
        let ev = after.me_event().unwrap();
        let got: Vec<(i32, i32)> = ev
            .switches()
            .iter()
            .map(|s| (s.from.code(), s.to.code()))
            .collect();
        let want: Vec<(i32, i32)> = group.iter().map(|s| (s.from, s.to)).collect();
        assert_eq!(got, want, "t* = {}", first.time);
        // the state resets of the integrator: ω follows the new mode
        let x = after.me_states();
        let o = {
            after.me_evaluate_outputs().unwrap();
            *after.outputs()
        };
        match BrakeMode::from_code(group.last().unwrap().to).unwrap() {
            BrakeMode::Stopped => assert_eq!(x[3], 0.0),
            BrakeMode::RightDrives => assert_eq!(x[3], o.pulley_speed[0]),
            BrakeMode::LeftDrives => assert_eq!(x[3], o.pulley_speed[1]),
            BrakeMode::Free => assert_eq!(x[3], o.shaft_speed),
        }
        checked += 1;
        i += group.len();
    }
    assert!(checked >= 8);
}

#[test]
fn the_event_update_respects_the_arming_rule() {
    // right after a release the reverse indicator sits at zero: not armed, so the event
    // update at that point does not switch back
    let mut cs = default_sim();
    let switches = run_cs(&mut cs, 1.5);
    let release = switches
        .iter()
        .find(|s| s.to == BrakeMode::Free.code())
        .copied()
        .expect("a release in 1.5 s");
    // 1e-9 s after the located release (the state moved along ẋ): the release indicator is
    // then ġ·1e-9 ≈ 1e-7 N·m past zero, beyond the ~1e-8 N·m by which the motions of Model
    // Exchange (the cache at t) and Co-Simulation (quintic Hermite between 2 ms nodes) move it
    // (measured −1.1e-8 N·m at the located time itself with the whole-cycle motion)
    let delta = 1e-9;
    let d = {
        let mut probe = me_at(
            &cs,
            release.time,
            &release.state,
            BrakeMode::from_code(release.from).unwrap(),
        );
        probe.me_derivatives().unwrap()
    };
    let mut x = release.state;
    for (xi, di) in x.iter_mut().zip(d) {
        *xi += delta * di;
    }
    let mut s = me_at(
        &cs,
        release.time + delta,
        &x,
        BrakeMode::from_code(release.from).unwrap(),
    );
    let ev = s.me_event().unwrap();
    assert_eq!(ev.n, 1, "{:?}", ev.switches());
    assert_eq!(s.me_mode(), BrakeMode::Free);
    let z = s.me_indicators().unwrap();
    let k = (release.from - 1) as usize; // the catch indicator of the pulley that let go
    assert!(!s.me_armed()[k], "the reverse indicator must not be armed");
    // it sits at zero (within roundoff), and the master sees it one band lower: the restart
    // is away from zero (the scale of a speed indicator is 1 + |φ̇_R| + |φ̇_L| + |ω_shaft|)
    s.me_evaluate_outputs().unwrap();
    let o = *s.outputs();
    let scale = 1.0 + o.pulley_speed[0].abs() + o.pulley_speed[1].abs() + o.shaft_speed.abs();
    let band = ME_ARM_FRACTION * scale;
    assert!((z[k] + band).abs() <= 1e-12 * scale, "{z:?}, band {band:e}");
    assert!(
        z.iter().all(|v| *v <= -0.5 * band),
        "every indicator below zero: {z:?}"
    );
    let again = s.me_event().unwrap();
    assert_eq!(again.n, 0, "{:?}", again.switches());
    assert_eq!(s.me_mode(), BrakeMode::Free);
}

#[test]
fn declared_derivative_dependencies_are_the_true_ones() {
    let mut cs = default_sim();
    let mut seen = [[false; ME_NX]; ME_NX];
    let mut modes = std::collections::HashSet::new();
    for _ in 0..40 {
        run_cs(&mut cs, 0.05);
        let x0 = cs.me_states();
        let mut s = me_at(&cs, cs.time(), &x0, cs.ergo_state().mode);
        modes.insert(s.me_mode());
        let d0 = s.me_derivatives().unwrap();
        for j in 0..ME_NX {
            let mut x = x0;
            x[j] += 1e-6 * x0[j].abs().max(1.0);
            s.me_set_states(&x);
            let d = s.me_derivatives().unwrap();
            for i in 0..ME_NX {
                // a dependence shows as a change far above roundoff (1e-6 relative steps)
                let changed = (d[i] - d0[i]).abs() > 1e-12 * d0[i].abs().max(1.0);
                if changed {
                    assert!(
                        ME_DERIVATIVE_DEPENDENCIES[i].contains(&j),
                        "der(x{i}) depends on x{j} in mode {:?}, undeclared",
                        s.me_mode()
                    );
                    seen[i][j] = true;
                }
            }
            s.me_set_states(&x0);
        }
    }
    assert!(modes.len() >= 2, "{modes:?}");
    for (i, deps) in ME_DERIVATIVE_DEPENDENCIES.iter().enumerate() {
        for &j in deps.iter() {
            assert!(
                seen[i][j],
                "der(x{i}) never depended on x{j}: over-declared"
            );
        }
    }
}

#[test]
fn outputs_agree_with_states_and_derivatives() {
    let mut cs = default_sim();
    run_cs(&mut cs, 0.4);
    let mut s = me_at(&cs, cs.time(), &cs.me_states(), cs.ergo_state().mode);
    let x = [0.31, -0.2, 123.0, s.me_states()[3]];
    s.me_set_time(0.4005);
    s.me_set_states(&x);
    let dx = s.me_derivatives().unwrap();
    s.me_evaluate_outputs().unwrap();
    let o = s.outputs();
    assert_eq!(o.time, 0.4005);
    assert_eq!(
        [o.trolley_position, o.trolley_velocity, o.shaft_angle],
        [x[0], x[1], x[2]]
    );
    assert_eq!(dx[0], o.trolley_velocity);
    assert_eq!(dx[1], o.trolley_acceleration);
    assert_eq!(dx[2], o.shaft_speed);
    assert_eq!(dx[3], o.shaft_acceleration);
    assert_eq!(s.me_indicators().unwrap().len(), ME_NZ);
}

#[test]
fn unsupported_configurations_are_refused_by_name() {
    let named = |p: Params| match Simulation::new(p, 0.0, Some(&variables::default_inputs()))
        .unwrap()
        .me_start()
    {
        Err(SimError::InvalidParameter { name, .. }) => name,
        r => panic!("{r:?}"),
    };
    let mut p = Params::default();
    p.ergometer.rope_model = RopeModel::Compliant;
    assert_eq!(named(p), "rope.model");
    let mut p = Params::default();
    p.task.source = TaskSource::External;
    assert_eq!(named(p), "task.source");
    assert!(default_sim().me_start().is_ok());
}

#[test]
fn the_derivative_path_allocates_nothing() {
    let mut s = default_sim();
    s.me_start().unwrap();
    let x0 = s.me_states();
    // warm up (the first IK solve at a new time)
    s.me_set_time(0.001);
    s.me_derivatives().unwrap();
    let n = allocations(|| {
        for k in 2..200 {
            let t = k as f64 * 1e-3;
            s.me_set_time(t);
            s.me_set_states(&[x0[0] + 1e-4 * t, x0[1], x0[2] + t, x0[3]]);
            s.me_derivatives().unwrap();
            s.me_indicators().unwrap();
            s.me_event().unwrap();
        }
    });
    assert_eq!(n, 0);
}
