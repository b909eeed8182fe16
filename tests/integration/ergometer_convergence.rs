//! Halving the integration tolerance changes the trolley trajectory by less than a bound
//! derived from the error control.
//!
//! **The bound.** An accepted Dormand–Prince step has an RMS-weighted local error estimate
//! ≤ 1 over n_c ≤ 4 components with weights tol·(1 + |y_k|), so each component's local error
//! is at most √n_c·tol·(1 + |y_k|) ≤ 2 tol (1 + |y_k|): for the trolley (|q26| < 1 m,
//! |q̇26| < 1 m/s) δq, δv ≤ 4 tol per step, for the shaft δω ≤ 2 tol (1 + ω_max). (The
//! estimate is that of the embedded 4th-order solution; the propagated 5th-order one is more
//! accurate, so this is conservative.)
//! - Propagation in the trolley: linearised, the trolley is an undamped oscillator
//!   (bungee stiffness |a1| = 300 N/m, mass M ≤ M_tot + reflected pulley inertia
//!   (I29 + I_i)/R² ≈ 108 kg, so ω_n ≥ 1.67 rad/s); a perturbation (δq, δv) keeps
//!   |δq(t)| ≤ |δq| + |δv|/ω_n. Summed over N accepted steps: N tol (4 + 4/ω_n).
//! - Through the switches: the coasting shaft contracts errors (∂τ29/∂ω < 0), so the shaft
//!   error stays ≤ N δω_max. At a catch it shifts the switch by δω/ġ, ġ = φ̈_i − ω̇ the
//!   indicator's rate, and the jump Δa of q̈26 at the switch then changes q̇26 by Δa δt and
//!   q26 by at most Δa δt/ω_n. (At a release the clutch torque is zero, the tension and q̈26
//!   are continuous: no first-order contribution.) Δa and ġ are measured at every catch.
//!
//! B(tol) = N tol (4 + 4/ω_n) + Σ_catches Δa_k/(ġ_k ω_n) · N · 2 tol (1 + ω_max), and
//! |q26(tol) − q26(tol/2)| ≤ B(tol) + B(tol/2).

use crate::ergometer_common as common;

use common::SineMotion;
use kayak_ergometer::forward_dynamics::ergometer::{BrakeMode, ErgometerModel};
use kayak_ergometer::forward_dynamics::integrator::HybridIntegrator;
use kayak_ergometer::inverse_kinematics::motion::MotionSource;
use kayak_ergometer::Params;

const OMEGA_N_MIN: f64 = 1.67;

struct Run {
    q26: Vec<f64>,
    bound: f64,
}

fn run(tol: f64) -> Run {
    let mut p = Params::default();
    p.solver.tolerance = tol;
    p.solver.max_step = 1.0;
    let model = ErgometerModel::new(&p).unwrap();
    let mut motion = SineMotion::paddling();
    let mut s = model.initial_state(&motion.motion(0.0).unwrap());
    let mut integ = HybridIntegrator::new();
    let t_end = 3.0 * motion.period;
    let n = 30;
    let mut q26 = Vec::with_capacity(n);
    let mut steps = 0;
    let mut omega_max: f64 = 0.0;
    let mut catch_gain = 0.0;
    for k in 1..=n {
        let r = integ
            .advance(&model, &mut s, &mut motion, t_end * k as f64 / n as f64)
            .unwrap();
        steps += r.steps;
        q26.push(s.q26);
        omega_max = omega_max.max(s.omega);
        for ev in r.events() {
            if ev.from != BrakeMode::Free {
                continue;
            }
            let m = motion.motion(ev.time).unwrap();
            let before = model.evaluate(&ev.state, &m);
            let i = ev.to.driving_pulley().unwrap();
            let mut after = ev.state;
            after.mode = ev.to;
            let after = model.evaluate(&after, &m);
            let g_rate = before.pulley_acc[i] - before.shaft_acc;
            assert!(g_rate > 0.0, "a catch is a transversal crossing");
            catch_gain += (after.trolley_acc - before.trolley_acc).abs() / (g_rate * OMEGA_N_MIN);
        }
    }
    let nt = steps as f64 * tol;
    let bound = nt * (4.0 + 4.0 / OMEGA_N_MIN) + catch_gain * nt * 2.0 * (1.0 + omega_max);
    println!("tol {tol:e}: {steps} steps, bound {bound:.3e} m");
    Run { q26, bound }
}

#[test]
fn halving_the_tolerance_stays_within_the_derived_bound() {
    let tol = 1e-7;
    let a = run(tol);
    let b = run(tol / 2.0);
    let diff = a
        .q26
        .iter()
        .zip(&b.q26)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max);
    let bound = a.bound + b.bound;
    println!("max |q26(tol) − q26(tol/2)| = {diff:.3e} m, bound {bound:.3e} m");
    assert!(diff > 0.0, "the tolerance must change the step sequence");
    assert!(diff < bound, "{diff:e} ≥ {bound:e}");
    // the derived bound is a worst case (errors of every step adding up, each catch at its
    // largest gain) and sits 940× above the measured 1.28e-7 m; the difference of two runs
    // whose local errors are tol and tol/2 is also checked at 100× the measured value
    assert!(diff < 1.3e-5, "{diff:e} m");
}
