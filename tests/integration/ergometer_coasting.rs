//! Free coasting of the air-brake shaft against analytic solutions.
//!
//! With both ropes paying in (the tips move towards the guides, so φ̇_i < 0 ≤ ω) no pulley can
//! catch the shaft, which coasts on I29 ω̇ = τ29(ω) while the trolley moves under the rope and
//! bungee forces:
//! - p1 = p0 = 0: I29 ω̇ = p2 ω², ω(t) = ω0 / (1 − p2 ω0 t / I29);
//! - p2 = p1 = 0, p0 < 0: ω(t) = ω0 + p0 t / I29 reaches 0 at t_stop = ω0 I29 / (−p0), where
//!   the mode must become Stopped (and stay so, with ω = 0).

use crate::ergometer_common as common;

use common::PayInMotion;
use kayak_ergometer::forward_dynamics::ergometer::{BrakeMode, ErgometerModel};
use kayak_ergometer::forward_dynamics::integrator::HybridIntegrator;
use kayak_ergometer::inverse_kinematics::motion::MotionSource;
use kayak_ergometer::Params;

fn params() -> Params {
    let mut p = Params::default();
    // A soft bungee so that the trolley moves but the tips keep approaching the guides.
    p.ergometer.bungee_a1 = -30.0;
    p.ergometer.bungee_a3 = 0.0;
    p.initial.trolley_position = 0.35;
    p
}

#[test]
fn quadratic_drag_coasting_matches_the_analytic_solution() {
    let mut p = params();
    p.ergometer.brake_p0 = 0.0;
    p.ergometer.brake_p1 = 0.0;
    p.initial.shaft_speed = 50.0;
    p.solver.tolerance = 1e-12;
    let model = ErgometerModel::new(&p).unwrap();
    let mut motion = PayInMotion::towards_guides(&p, p.initial.trolley_position, 0.2);
    let mut s = model.initial_state(&motion.motion(0.0).unwrap());
    assert_eq!(s.mode, BrakeMode::Free);
    assert_eq!(s.omega, 50.0);
    let (i29, p2, w0) = (p.ergometer.shaft_inertia, p.ergometer.brake_p2, 50.0);
    let mut integ = HybridIntegrator::new();
    let mut worst: f64 = 0.0;
    for k in 1..=200 {
        let t = 0.01 * k as f64;
        let r = integ.advance(&model, &mut s, &mut motion, t).unwrap();
        assert_eq!(r.n_events, 0, "no pulley may catch the shaft");
        assert_eq!(s.t, t, "advance must land exactly on t_end");
        let e = model.evaluate(&s, &motion.motion(t).unwrap());
        assert!(
            e.pulley_speed[0] < 0.0 && e.pulley_speed[1] < 0.0,
            "ropes pay in"
        );
        let exact = w0 / (1.0 - p2 * w0 * t / i29);
        worst = worst.max((s.omega - exact).abs());
        assert!(
            (s.omega - exact).abs() < 1e-8,
            "t = {t}: {} vs {exact}",
            s.omega
        );
    }
    assert_eq!(s.mode, BrakeMode::Free);
    println!(
        "coasting: max |ω − ω_exact| = {worst:.3e} rad/s over 2 s (ω 50 → {:.3})",
        s.omega
    );
}

#[test]
fn constant_drag_stops_the_shaft_at_the_analytic_time() {
    let mut p = params();
    p.ergometer.brake_p2 = 0.0;
    p.ergometer.brake_p1 = 0.0;
    p.ergometer.brake_p0 = -0.05;
    p.initial.shaft_speed = 10.0;
    let model = ErgometerModel::new(&p).unwrap();
    let mut motion = PayInMotion::towards_guides(&p, p.initial.trolley_position, 0.1);
    let mut s = model.initial_state(&motion.motion(0.0).unwrap());
    let t_stop = 10.0 * p.ergometer.shaft_inertia / 0.05;
    let mut integ = HybridIntegrator::new();
    let mut events = Vec::new();
    for k in 1..=40 {
        let r = integ
            .advance(&model, &mut s, &mut motion, 0.1 * k as f64)
            .unwrap();
        events.extend_from_slice(r.events());
        if s.t < t_stop {
            let exact = 10.0 - 0.05 / p.ergometer.shaft_inertia * s.t;
            assert!((s.omega - exact).abs() < 1e-9, "t = {}", s.t);
        }
    }
    assert_eq!(events.len(), 1, "{events:?}");
    let ev = events[0];
    assert_eq!((ev.from, ev.to), (BrakeMode::Free, BrakeMode::Stopped));
    println!(
        "stop time {:.15} s, analytic {t_stop} s, error {:.2e} s",
        ev.time,
        ev.time - t_stop
    );
    assert!((ev.time - t_stop).abs() < 1e-9, "{} vs {t_stop}", ev.time);
    assert_eq!(s.mode, BrakeMode::Stopped);
    assert_eq!(s.omega, 0.0);
    assert_eq!(s.event_count, 1);
    let e = model.evaluate(&s, &motion.motion(s.t).unwrap());
    assert_eq!(e.brake_torque, 0.0);
    assert_eq!(e.shaft_speed, 0.0);
}
