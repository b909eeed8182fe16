//! Air-brake shaft and return cords (the paper's eqs. 8–9; `docs/MODEL.md`, section 7).
//!
//! - Air-brake torque on the shaft (eq. 9): τ29(ω) = p2 ω² + p1 ω + p0 [N·m] while the shaft
//!   turns (ω > 0), resisting with the default negative coefficients; a stopped shaft has no
//!   brake torque. Inside a free or driving mode the polynomial is used for every ω (its
//!   analytic continuation), so that the right-hand side stays smooth across the step in
//!   which the shaft stop is located; the stop event then sets the mode to Stopped.
//! - Return-cord torque on each pulley (eq. 8): τE(N) = −(k1 exp(−((N−n1)/w1)²) +
//!   k2 exp(−((N−n2)/w2)²)) [N·m], N = φ/(2π) the cord turns; negative, it winds the rope back.
//! - Potential energy of the cord, E(φ) = −∫_{φref}^{φ} τE dφ' [J], in closed form with the
//!   error function: E = 2π Σ_j k_j w_j (√π/2) [erf((N−n_j)/w_j) − erf((Nref−n_j)/w_j)].

use std::f64::consts::PI;

use super::special::erf;
use crate::params::ErgometerParams;

/// Air-brake torque polynomial τ29(ω) = p2 ω² + p1 ω + p0 [N·m] at shaft speed `omega`
/// [rad/s] (the caller decides whether the shaft turns; see the module header).
pub fn air_brake_torque(p: &ErgometerParams, omega: f64) -> f64 {
    (p.brake_p2 * omega + p.brake_p1) * omega + p.brake_p0
}

/// Return-cord torque τE on a pulley at pulley angle `phi` [rad], N·m (negative: winds the
/// rope back).
pub fn cord_torque(p: &ErgometerParams, phi: f64) -> f64 {
    let n = phi / (2.0 * PI);
    let g1 = (n - p.cord_n1) / p.cord_w1;
    let g2 = (n - p.cord_n2) / p.cord_w2;
    -(p.cord_k1 * (-g1 * g1).exp() + p.cord_k2 * (-g2 * g2).exp())
}

/// Potential energy stored in a return cord [J] at pulley angle `phi` [rad], relative to the
/// angle `phi_ref` [rad]: E = −∫_{φref}^{φ} τE dφ'.
pub fn cord_energy(p: &ErgometerParams, phi: f64, phi_ref: f64) -> f64 {
    let n = phi / (2.0 * PI);
    let n_ref = phi_ref / (2.0 * PI);
    let half_sqrt_pi = 0.5 * PI.sqrt();
    let term =
        |k: f64, c: f64, w: f64| k * w * half_sqrt_pi * (erf((n - c) / w) - erf((n_ref - c) / w));
    2.0 * PI * (term(p.cord_k1, p.cord_n1, p.cord_w1) + term(p.cord_k2, p.cord_n2, p.cord_w2))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cord_energy_is_minus_the_integral_of_the_torque() {
        let p = ErgometerParams::default();
        let phi_ref = 2.0 * 2.0 * PI;
        assert_eq!(cord_energy(&p, phi_ref, phi_ref), 0.0);
        // dE/dφ = −τE, by a central difference.
        for phi in [0.0, 10.0, 30.0, 60.0, 90.0] {
            let h = 1e-4;
            let fd =
                (cord_energy(&p, phi + h, phi_ref) - cord_energy(&p, phi - h, phi_ref)) / (2.0 * h);
            assert!((fd + cord_torque(&p, phi)).abs() < 1e-9, "phi = {phi}");
        }
        // ∫ by composite Simpson over 0..80 rad.
        let n = 20_000;
        let (a, b) = (phi_ref, 80.0);
        let h = (b - a) / n as f64;
        let mut s = cord_torque(&p, a) + cord_torque(&p, b);
        for i in 1..n {
            s += if i % 2 == 1 { 4.0 } else { 2.0 } * cord_torque(&p, a + i as f64 * h);
        }
        let simpson = -s * h / 3.0;
        let closed = cord_energy(&p, b, phi_ref);
        assert!(
            (simpson - closed).abs() < 1e-12 * closed.abs(),
            "{simpson} vs {closed}"
        );
    }

    #[test]
    fn default_torques_have_the_right_signs() {
        let p = ErgometerParams::default();
        assert!(cord_torque(&p, 12.0) < 0.0);
        assert!(air_brake_torque(&p, 40.0) < 0.0);
        assert_eq!(air_brake_torque(&p, 0.0), p.brake_p0);
        assert!((air_brake_torque(&p, 10.0) - (-0.2 - 0.01 - 0.05)).abs() < 1e-15);
    }
}
