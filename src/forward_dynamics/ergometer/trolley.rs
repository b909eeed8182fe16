//! Forces on the trolley from the frame (the paper's eq. 4; `docs/MODEL.md`, section 7).
//!
//! - Bungee: λ1(q26) = a3 q26³ + a2 q26² + a1 q26 for q26 > 0, and 0 for q26 ≤ 0 (a cord
//!   cannot push). q26 = 0 is the bungee's unstretched length; with the default negative
//!   coefficients the bungee pulls the trolley back (−x).
//! - Rail friction (optional, 0 by default): F = −F_c tanh(q̇26 / v_s) − c q̇26, a Coulomb
//!   force regularised over the speed v_s plus a viscous term.
//!
//! Both act on the trolley along W x, in N.

use crate::params::ErgometerParams;

/// Bungee force on the trolley along W x [N] at trolley position `q26` [m].
pub fn bungee_force(p: &ErgometerParams, q26: f64) -> f64 {
    if q26 > 0.0 {
        ((p.bungee_a3 * q26 + p.bungee_a2) * q26 + p.bungee_a1) * q26
    } else {
        0.0
    }
}

/// Rail friction force on the trolley along W x [N] at trolley velocity `v26` [m/s].
pub fn rail_friction(p: &ErgometerParams, v26: f64) -> f64 {
    -p.friction_coulomb * (v26 / p.friction_speed).tanh() - p.friction_viscous * v26
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bungee_cannot_push_and_follows_the_cubic() {
        let p = ErgometerParams::default();
        assert_eq!(bungee_force(&p, -0.1), 0.0);
        assert_eq!(bungee_force(&p, 0.0), 0.0);
        // Defaults a1 = −300, a2 = 0, a3 = −50: λ1(1.2) = −360 − 86.4 = −446.4 N.
        assert!((bungee_force(&p, 1.2) + 446.4).abs() < 1e-12);
    }

    #[test]
    fn friction_opposes_motion() {
        let p = ErgometerParams {
            friction_coulomb: 20.0,
            friction_viscous: 5.0,
            ..ErgometerParams::default()
        };
        assert!(rail_friction(&p, 0.5) < 0.0);
        assert!(rail_friction(&p, -0.5) > 0.0);
        assert_eq!(rail_friction(&p, 0.0), 0.0);
        assert!((rail_friction(&p, 1.0) + 20.0 * (100.0f64).tanh() + 5.0).abs() < 1e-12);
    }
}
