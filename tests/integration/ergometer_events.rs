//! Mode switches of the freewheels under a smooth periodic stroke (analytic tip sinusoids,
//! analytic Σ m a_x), and a constructed case with two switches inside one `advance` call
//! that both fall inside one internal step (a double crossing of one indicator).

use crate::ergometer_common as common;

use common::{run, SineMotion, PADDLER_MASS};
use kayak_ergometer::forward_dynamics::ergometer::modes::Switch;
use kayak_ergometer::forward_dynamics::ergometer::{BrakeMode, ErgoState, ErgometerModel};
use kayak_ergometer::forward_dynamics::integrator::{Event, HybridIntegrator};
use kayak_ergometer::inverse_kinematics::motion::{MotionSource, PaddlerMotion};
use kayak_ergometer::{Params, SimError};
use nalgebra::Vector3;
use std::f64::consts::PI;

const CYCLES: f64 = 4.0;

/// Runs four cycles of the paddling stroke in communication steps of `dt` with internal
/// steps of at most `max_step`.
fn paddling_run(tol: f64, dt: f64, max_step: f64) -> (ErgometerModel, Vec<Event>, ErgoState) {
    let mut p = Params::default();
    p.solver.tolerance = tol;
    p.solver.max_step = max_step;
    let model = ErgometerModel::new(&p).unwrap();
    let mut motion = SineMotion::paddling();
    let mut s = model.initial_state(&motion.motion(0.0).unwrap());
    let mut integ = HybridIntegrator::new();
    let mut events = Vec::new();
    let t_end = CYCLES * motion.period;
    let (steps, rejected) = run(
        &model,
        &mut integ,
        &mut s,
        &mut motion,
        t_end,
        dt,
        &mut events,
    );
    println!(
        "tol {tol:e}, dt {dt:.3}, max step {max_step}: {} events, {steps} steps, {rejected} rejected",
        events.len()
    );
    (model, events, s)
}

/// Screening (skipping the dense-output check where no indicator can cross) saves work and
/// changes nothing: the same switches at the same times and the same final state, bit for
/// bit, as checking every step, over four paddling cycles at two tolerances.
#[test]
fn screening_skips_steps_far_from_switches_and_changes_nothing() {
    for tol in [1e-6, 1e-9] {
        let mut p = Params::default();
        p.solver.tolerance = tol;
        let model = ErgometerModel::new(&p).unwrap();
        let mut result = Vec::new();
        for screening in [true, false] {
            let mut motion = SineMotion::paddling();
            let mut s = model.initial_state(&motion.motion(0.0).unwrap());
            let mut integ = HybridIntegrator::new();
            integ.screening = screening;
            let mut events = Vec::new();
            let t_end = CYCLES * motion.period;
            let (steps, _) = run(
                &model,
                &mut integ,
                &mut s,
                &mut motion,
                t_end,
                1e-3,
                &mut events,
            );
            println!(
                "tol {tol:e}, screening {screening}: {} events, {steps} steps, {} screened",
                events.len(),
                integ.screened_steps
            );
            if screening {
                assert!(
                    integ.screened_steps * 10 > steps * 9,
                    "{} of {steps} steps screened",
                    integ.screened_steps
                );
            } else {
                assert_eq!(integ.screened_steps, 0);
            }
            result.push((events, s));
        }
        assert!(result[0].0.len() >= 8, "{} events", result[0].0.len());
        assert_eq!(result[0], result[1], "tol {tol:e}");
    }
}

/// The event location converges superlinearly (Illinois regula falsi): a switch is located
/// from its first bracket (a quarter of an internal step, ~1e-4 s) to 1e-12 s in a handful of
/// indicator evaluations, where bisection would need log2(1e-4 / 1e-12) ≈ 27. Four cycles of
/// the paddling stroke at the test rate and twice it, rigid and lightly damped compliant
/// ropes (rope switches too); the count includes the candidates an earlier crossing
/// pre-empts.
#[test]
fn event_location_converges_superlinearly() {
    use kayak_ergometer::params::RopeModel;
    for (rate, compliant) in [(1.0, false), (2.0, false), (1.0, true), (2.0, true)] {
        let mut p = Params::default();
        if compliant {
            p.ergometer.rope_model = RopeModel::Compliant;
            p.ergometer.rope_damping = 30.0;
        }
        let model = ErgometerModel::new(&p).unwrap();
        let mut motion = SineMotion::paddling();
        motion.period /= rate;
        let mut s = model.initial_state(&motion.motion(0.0).unwrap());
        let mut integ = HybridIntegrator::new();
        let mut events = Vec::new();
        let t_end = CYCLES * motion.period;
        run(
            &model,
            &mut integ,
            &mut s,
            &mut motion,
            t_end,
            1e-3,
            &mut events,
        );
        let per_event = integ.location_evaluations as f64 / events.len() as f64;
        println!(
            "rate x{rate}, compliant {compliant}: {} events, {} location evaluations ({per_event:.1} per event)",
            events.len(),
            integ.location_evaluations
        );
        assert!(events.len() >= 8, "{} events", events.len());
        // measured 4.0 to 5.5 per event; bisection would take about 27, a secant step of
        // the wrong sign (a regula falsi degraded to its safeguards) 82
        assert!(per_event <= 8.0, "{per_event} evaluations per event");
    }
}

/// Index of the indicator of mode `from` whose crossing leads to `to`.
fn indicator_of(model: &ErgometerModel, ev: &Event, m: &PaddlerMotion) -> f64 {
    let g = model.indicators(&ev.state, m);
    let k = (0..g.len)
        .find(|&k| g.target[k] == Switch::Brake(ev.to))
        .expect("transition exists");
    g.value[k]
}

#[test]
fn consistent_start_takes_the_fastest_pulley() {
    let model = ErgometerModel::new(&Params::default()).unwrap();
    let mut motion = SineMotion::paddling();
    let m0 = motion.motion(0.0).unwrap();
    let s = model.initial_state(&m0);
    let e = model.evaluate(&s, &m0);
    // Phase 0.3 rad: the right tip is already moving back, the left one forward.
    assert!(
        e.pulley_speed[0] > 0.0 && e.pulley_speed[1] < 0.0,
        "{:?}",
        e.pulley_speed
    );
    assert_eq!(s.mode, BrakeMode::RightDrives);
    assert_eq!(s.omega, e.pulley_speed[0]);
    assert_eq!(e.shaft_speed, e.pulley_speed[0]);
    assert!(e.clutch_torque > 0.0);
    // A faster requested shaft speed leaves the shaft free.
    let mut p = Params::default();
    p.initial.shaft_speed = 100.0;
    let model = ErgometerModel::new(&p).unwrap();
    let s = model.initial_state(&m0);
    assert_eq!((s.mode, s.omega), (BrakeMode::Free, 100.0));
}

#[test]
fn periodic_stroke_switches_are_located_and_continuous() {
    let (model, events, s) = paddling_run(1e-9, 0.01, 0.01);
    let mut motion = SineMotion::paddling();
    // Four switches per cycle (each pulley's catch and release), after the start.
    assert!(events.len() >= 4 * CYCLES as usize - 1, "{}", events.len());
    assert_eq!(s.event_count, events.len() as u64);
    let mut worst_catch: f64 = 0.0;
    let mut worst_g: f64 = 0.0;
    for (n, ev) in events.iter().enumerate() {
        if n > 0 {
            assert!(ev.time > events[n - 1].time, "events in time order");
            assert_eq!(ev.from, events[n - 1].to, "modes chain");
        }
        let m = motion.motion(ev.time).unwrap();
        // The indicator, recomputed from the reported state, is at zero (crossed, g ≥ 0).
        let g = indicator_of(&model, ev, &m);
        assert!(
            (0.0..1e-8).contains(&g),
            "event {n} at {}: g = {g:e}",
            ev.time
        );
        worst_g = worst_g.max(g);
        let before = model.evaluate(&ev.state, &m);
        if ev.from == BrakeMode::Free {
            let i = ev.to.driving_pulley().expect("catch");
            let d = (before.pulley_speed[i] - before.shaft_speed).abs();
            worst_catch = worst_catch.max(d);
            assert!(d < 1e-8, "catch {n}: |φ̇ − ω| = {d:e}");
        }
        // ω is continuous: evaluate the same instant in the new mode.
        let mut after = ev.state;
        after.mode = ev.to;
        after.omega = match ev.to {
            BrakeMode::Free => before.shaft_speed,
            BrakeMode::Stopped => 0.0,
            m => before.pulley_speed[m.driving_pulley().unwrap()],
        };
        let after = model.evaluate(&after, &m);
        assert!(
            (after.shaft_speed - before.shaft_speed).abs() < 1e-8,
            "ω jumps at event {n}: {} → {}",
            before.shaft_speed,
            after.shaft_speed
        );
    }
    println!(
        "{} events; max indicator at root {worst_g:.2e}; max |φ̇_i − ω| at catches {worst_catch:.2e} rad/s",
        events.len()
    );
}

#[test]
fn switch_times_agree_between_tolerances_and_communication_steps() {
    // One call per half cycle (two switches inside each `advance` call) and internal steps
    // limited by the tolerance only, against many short calls.
    let half = 120.0 / 92.0 / 2.0;
    let (_, fine, _) = paddling_run(1e-9, half, 1.0);
    let (_, coarse, _) = paddling_run(1e-6, half, 1.0);
    let (_, short_calls, _) = paddling_run(1e-9, 0.01, 0.01);
    assert_eq!(fine.len(), coarse.len());
    assert_eq!(fine.len(), short_calls.len());
    let mut worst_tol: f64 = 0.0;
    let mut worst_dt: f64 = 0.0;
    for ((a, b), c) in fine.iter().zip(&coarse).zip(&short_calls) {
        assert_eq!((a.from, a.to), (b.from, b.to));
        assert_eq!((a.from, a.to), (c.from, c.to));
        worst_tol = worst_tol.max((a.time - b.time).abs());
        worst_dt = worst_dt.max((a.time - c.time).abs());
    }
    println!("switch times: tol 1e-6 vs 1e-9 differ by ≤ {worst_tol:.2e} s; (max step 1, dt 0.65 s) vs (max step 0.01, dt 0.01 s) by ≤ {worst_dt:.2e} s");
    assert!(worst_tol < 1e-6, "{worst_tol:e}");
    assert!(worst_dt < 1e-7, "{worst_dt:e}");
}

/// The right rope rises and falls vertically above its guide (e_x = 0, so the trolley feels
/// nothing and stays at rest), its pulley speed φ̇_R = Ω cos(2π(t − t_c)); the left tip is at
/// rest. The shaft has no brake (p = 0) and turns at ω0 = 0.99 Ω. So the right pulley
/// catches it at t_c − acos(0.99)/(2π) and lets go at the speed peak t_c (clutch torque
/// I29 φ̈_R = 0), both inside the internal step [0.1, 0.2] whose ends both see φ̇_R < ω.
struct Bump {
    guide: [Vector3<f64>; 2],
    omega_peak: f64,
    radius: f64,
    t_c: f64,
}

impl MotionSource for Bump {
    fn motion(&mut self, t: f64) -> Result<PaddlerMotion, SimError> {
        let w = 2.0 * PI;
        let amp = self.radius * self.omega_peak / w;
        let th = w * (t - self.t_c);
        let up = Vector3::new(0.0, 0.0, 1.0);
        Ok(PaddlerMotion {
            t,
            tip_pos: [
                self.guide[0] + up * (0.6 + amp * th.sin()),
                self.guide[1] + up * 0.5,
            ],
            tip_vel: [up * (amp * w * th.cos()), Vector3::zeros()],
            tip_acc: [up * (-amp * w * w * th.sin()), Vector3::zeros()],
            mass: PADDLER_MASS,
            mass_acc_x: 0.0,
        })
    }
}

fn bump_case(samples: usize) -> (Vec<Event>, ErgoState, f64) {
    let mut p = Params::default();
    p.initial.trolley_position = 0.0;
    p.ergometer.brake_p0 = 0.0;
    p.ergometer.brake_p1 = 0.0;
    p.ergometer.brake_p2 = 0.0;
    p.initial.shaft_speed = 0.99 * 40.0;
    p.solver.max_step = 0.1;
    let model = ErgometerModel::new(&p).unwrap();
    let g = p.geometry;
    let mut motion = Bump {
        guide: [
            Vector3::new(g.rope_guide_x, -g.rope_guide_half_width, g.rope_guide_z),
            Vector3::new(g.rope_guide_x, g.rope_guide_half_width, g.rope_guide_z),
        ],
        omega_peak: 40.0,
        radius: p.ergometer.pulley_radius,
        t_c: 0.15,
    };
    let mut s = model.initial_state(&motion.motion(0.0).unwrap());
    assert_eq!(s.mode, BrakeMode::Free);
    s.h_next = 0.1;
    let mut integ = HybridIntegrator::new();
    integ.interior_samples = samples;
    let r = integ.advance(&model, &mut s, &mut motion, 0.3).unwrap();
    assert_eq!(
        (s.q26, s.v26),
        (0.0, 0.0),
        "e_x = 0: the trolley stays at rest"
    );
    (r.events().to_vec(), s, p.initial.shaft_speed)
}

#[test]
fn double_crossing_inside_one_internal_step_is_found_in_order() {
    let (events, s, _) = bump_case(3);
    assert_eq!(events.len(), 2, "{events:#?}");
    let t_catch = 0.15 - (0.99f64).acos() / (2.0 * PI);
    assert_eq!(
        (events[0].from, events[0].to),
        (BrakeMode::Free, BrakeMode::RightDrives)
    );
    assert_eq!(
        (events[1].from, events[1].to),
        (BrakeMode::RightDrives, BrakeMode::Free)
    );
    println!(
        "catch {:.15} (analytic {t_catch:.15}), release {:.15} (analytic 0.15)",
        events[0].time, events[1].time
    );
    assert!((events[0].time - t_catch).abs() < 1e-10);
    assert!((events[1].time - 0.15).abs() < 1e-10);
    // After the release the shaft keeps the peak pulley speed (no brake).
    assert!((s.omega - 40.0).abs() < 1e-9, "{}", s.omega);
    assert_eq!(s.mode, BrakeMode::Free);
    assert_eq!(s.event_count, 2);
}

#[test]
fn double_crossing_is_invisible_at_the_step_ends() {
    // Proof that the construction puts both crossings inside one internal step: checking the
    // indicators only at the step ends misses the catch, and the shaft coasts on untouched.
    let (events, s, omega0) = bump_case(0);
    assert!(events.is_empty(), "{events:?}");
    assert_eq!(s.omega, omega0);
}

/// A shaft brake strong enough (p0 = −3 N·m) to stop the shaft between strokes: the free →
/// stopped and stopped → driving switches are located, ω stays continuous, and the energy
/// balance of the quadrature states still closes.
#[test]
fn shaft_stops_between_strokes_and_is_caught_again() {
    let mut p = Params::default();
    p.ergometer.brake_p0 = -3.0;
    p.solver.tolerance = 1e-10;
    let model = ErgometerModel::new(&p).unwrap();
    let mut motion = SineMotion::paddling();
    let mut s = model.initial_state(&motion.motion(0.0).unwrap());
    let e0 = model.evaluate(&s, &motion.motion(0.0).unwrap());
    let mut integ = HybridIntegrator::new();
    let mut events = Vec::new();
    run(
        &model,
        &mut integ,
        &mut s,
        &mut motion,
        3.0,
        0.01,
        &mut events,
    );
    let stops = events.iter().filter(|e| e.to == BrakeMode::Stopped).count();
    let restarts = events
        .iter()
        .filter(|e| e.from == BrakeMode::Stopped)
        .count();
    assert!(stops >= 2 && restarts >= 2, "{events:#?}");
    for ev in &events {
        let m = motion.motion(ev.time).unwrap();
        let g = indicator_of(&model, ev, &m);
        assert!((0.0..1e-8).contains(&g), "{ev:?}");
        let before = model.evaluate(&ev.state, &m);
        match (ev.from, ev.to) {
            (BrakeMode::Free, BrakeMode::Stopped) => assert!(before.shaft_speed.abs() < 1e-8),
            (BrakeMode::Stopped, to) => {
                let i = to.driving_pulley().unwrap();
                assert!(before.pulley_speed[i].abs() < 1e-8);
            }
            _ => {}
        }
    }
    let e1 = model.evaluate(&s, &motion.motion(s.t).unwrap());
    let stored = |e: &kayak_ergometer::forward_dynamics::ergometer::ErgoEval| {
        e.shaft_kinetic
            + e.pulley_kinetic[0]
            + e.pulley_kinetic[1]
            + e.cord_energy[0]
            + e.cord_energy[1]
    };
    let rope = s.rope_work[0] + s.rope_work[1];
    let residual = rope - s.brake_work - (stored(&e1) - stored(&e0));
    println!(
        "{} events ({stops} stops); energy residual {residual:.2e} J of {rope:.3} J",
        events.len()
    );
    assert!((residual / rope).abs() < 1e-6);
}

/// The right pulley decelerates more slowly than the shaft would coast
/// (|φ̈_R| ≤ 2πΩ < |p0|/I29): its clutch torque stays positive down to φ̇_R = 0, so the
/// shaft stops with it (right drives → stopped at t = 1/4), and the pulley catches the
/// stopped shaft again when φ̇_R rises through 0 (t = 3/4).
#[test]
fn driving_pulley_takes_the_shaft_to_a_stop() {
    let mut p = Params::default();
    p.initial.trolley_position = 0.0;
    p.ergometer.brake_p0 = -0.15;
    p.ergometer.brake_p1 = 0.0;
    p.ergometer.brake_p2 = 0.0;
    let model = ErgometerModel::new(&p).unwrap();
    let g = p.geometry;
    let mut motion = Bump {
        guide: [
            Vector3::new(g.rope_guide_x, -g.rope_guide_half_width, g.rope_guide_z),
            Vector3::new(g.rope_guide_x, g.rope_guide_half_width, g.rope_guide_z),
        ],
        omega_peak: 1.0,
        radius: p.ergometer.pulley_radius,
        t_c: 0.0,
    };
    let mut s = model.initial_state(&motion.motion(0.0).unwrap());
    assert_eq!((s.mode, s.omega), (BrakeMode::RightDrives, 1.0));
    let mut integ = HybridIntegrator::new();
    let r = integ.advance(&model, &mut s, &mut motion, 0.9).unwrap();
    let ev = r.events();
    assert_eq!(ev.len(), 2, "{ev:#?}");
    assert_eq!(
        (ev[0].from, ev[0].to),
        (BrakeMode::RightDrives, BrakeMode::Stopped)
    );
    assert_eq!(
        (ev[1].from, ev[1].to),
        (BrakeMode::Stopped, BrakeMode::RightDrives)
    );
    println!(
        "stop {:.15} (analytic 0.25), catch {:.15} (analytic 0.75)",
        ev[0].time, ev[1].time
    );
    assert!((ev[0].time - 0.25).abs() < 1e-10);
    assert!((ev[1].time - 0.75).abs() < 1e-10);
    let e = model.evaluate(&s, &motion.motion(s.t).unwrap());
    assert_eq!(s.mode, BrakeMode::RightDrives);
    assert!((e.shaft_speed - (2.0 * PI * 0.9).cos()).abs() < 1e-12);
}

/// After a discontinuous change of the prescribed motion (a tunable task parameter set at a
/// communication point) the freewheel constraints are restored: in a driving mode the shaft
/// follows its pulley while that one turns forward and stops with it when no pulley turns
/// forward (the tips stopped); from Free, a pulley now faster than the shaft
/// drives it. Each mode change counts as an event.
#[test]
fn a_discontinuous_motion_restores_the_freewheel_constraints() {
    let model = ErgometerModel::new(&Params::default()).unwrap();
    let mut motion = SineMotion::paddling();
    let mut s = model.initial_state(&motion.motion(0.0).unwrap());
    let mut integ = HybridIntegrator::new();
    // run until a pulley drives
    let mut t = 0.0;
    while s.mode.driving_pulley().is_none() {
        t += 1e-3;
        integ.advance(&model, &mut s, &mut motion, t).unwrap();
    }
    let i = s.mode.driving_pulley().unwrap();
    let m = motion.motion(t).unwrap();
    let speed = |m: &PaddlerMotion, s: &ErgoState| model.evaluate(s, m).pulley_speed;
    assert!(speed(&m, &s)[i] > 1.0 && (s.omega - speed(&m, &s)[i]).abs() < 1e-9);
    // slower but forward: still driving, at the new speed; no event
    let mut slow = m;
    slow.tip_vel = m.tip_vel.map(|v| v * 0.5);
    let mut a = s;
    let n0 = a.event_count;
    assert!(!model.make_consistent(&mut a, &slow));
    assert_eq!(a.mode, s.mode);
    assert!((a.omega - speed(&slow, &a)[i]).abs() < 1e-12 && a.event_count == n0);
    // the tips stopped: no pulley turns forward, the shaft stops with its pulley; one event
    let mut back = m;
    back.tip_vel = [Vector3::zeros(); 2];
    let mut b = s;
    assert!(
        speed(&back, &b).iter().all(|&w| w <= 0.0),
        "{:?}",
        speed(&back, &b)
    );
    assert!(model.make_consistent(&mut b, &back));
    assert_eq!(
        (b.mode, b.omega, b.event_count),
        (BrakeMode::Stopped, 0.0, n0 + 1)
    );
    // from Free: the faster pulley catches the shaft
    let mut c = s;
    c.mode = BrakeMode::Free;
    c.omega = 0.5 * speed(&m, &c)[i];
    let mut fast = m;
    fast.tip_vel = m.tip_vel.map(|v| v * 1.2);
    assert!(model.make_consistent(&mut c, &fast));
    let sp = speed(&fast, &c);
    let best = if sp[1] > sp[0] { 1 } else { 0 };
    assert_eq!(c.mode.driving_pulley(), Some(best));
    assert_eq!(c.omega, sp[best]);
}
