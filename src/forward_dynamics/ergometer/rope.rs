//! Rope kinematics (the paper's eqs. 10–12; `docs/MODEL.md`, section 7).
//!
//! Rope i runs straight from its guide point G_i (the pulley exit, fixed in W) to the paddle
//! tip T_i. With the tip in W, T = T_T + (q26, 0, 0), Ṫ = Ṫ_T + (q̇26, 0, 0) and
//! T̈ = T̈_T + (q̈26, 0, 0):
//!
//! s = T − G, ℓ = |s|, e = s/ℓ (unit vector from the guide to the tip),
//! φ = φ0 + (ℓ − ℓ0)/R (the pulley turns as the rope pays out),
//! φ̇ = e·Ṫ / R,
//! φ̈ = (e·T̈ + (|Ṫ|² − (e·Ṫ)²)/ℓ) / R = A + B q̈26, with
//! A = (e·T̈_T + |Ṫ − (e·Ṫ)e|²/ℓ) / R and B = e_x / R.
//!
//! The perpendicular part |Ṫ|² − (e·Ṫ)² is computed as the squared norm of Ṫ − (e·Ṫ)e, which
//! is never negative and free of cancellation.

use nalgebra::Vector3;

/// Kinematics of one rope and its pulley at one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RopeKinematics {
    /// Rope length ℓ from guide to tip [m].
    pub length: f64,
    /// Unit vector e from the guide to the tip, W [-].
    pub dir: Vector3<f64>,
    /// Pulley angle φ [rad].
    pub angle: f64,
    /// Pulley speed φ̇ [rad/s] (> 0: the rope pays out).
    pub speed: f64,
    /// Part of the pulley acceleration independent of the trolley acceleration, A [rad/s²].
    pub acc_free: f64,
    /// Sensitivity of the pulley acceleration to the trolley acceleration, B = e_x/R [rad/m].
    pub acc_gain: f64,
}

/// Rope kinematics from the guide point `guide` (W) and the tip position, velocity and
/// acceleration. `tip_pos_w` and `tip_vel_w` are in W (trolley motion included);
/// `tip_acc_rel` is the tip acceleration relative to T (the trolley acceleration enters
/// through `acc_gain`). `radius` is the pulley radius [m]; `phi0` [rad] and `ell0` [m] are the
/// reference pulley angle and rope length.
pub fn rope_kinematics(
    guide: &Vector3<f64>,
    tip_pos_w: &Vector3<f64>,
    tip_vel_w: &Vector3<f64>,
    tip_acc_rel: &Vector3<f64>,
    radius: f64,
    phi0: f64,
    ell0: f64,
) -> RopeKinematics {
    let s = tip_pos_w - guide;
    let length = s.norm();
    let dir = s / length;
    let along = dir.dot(tip_vel_w);
    let perp = tip_vel_w - dir * along;
    RopeKinematics {
        length,
        dir,
        angle: phi0 + (length - ell0) / radius,
        speed: along / radius,
        acc_free: (dir.dot(tip_acc_rel) + perp.norm_squared() / length) / radius,
        acc_gain: dir.x / radius,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A tip on an analytic curve in W, with the trolley acceleration folded into acc_rel by
    /// taking q̈26 = 0: φ̇ and φ̈ must match central differences of φ(t).
    #[test]
    fn speed_and_acceleration_match_finite_differences() {
        let g = Vector3::new(2.2, -0.3, -0.05);
        let pos = |t: f64| {
            Vector3::new(
                1.0 + 0.4 * (3.0 * t).cos(),
                -0.5 + 0.2 * t.sin(),
                0.3 * (2.0 * t).sin(),
            )
        };
        let vel =
            |t: f64| Vector3::new(-1.2 * (3.0 * t).sin(), 0.2 * t.cos(), 0.6 * (2.0 * t).cos());
        let acc = |t: f64| {
            Vector3::new(
                -3.6 * (3.0 * t).cos(),
                -0.2 * t.sin(),
                -1.2 * (2.0 * t).sin(),
            )
        };
        let r = 0.035;
        let ell0 = (pos(0.0) - g).norm();
        let k = |t: f64| rope_kinematics(&g, &pos(t), &vel(t), &acc(t), r, 4.0, ell0);
        assert!((k(0.0).angle - 4.0).abs() < 1e-15);
        let h = 1e-4;
        for t in [0.1, 0.7, 1.3, 2.9] {
            let fd_speed = (k(t + h).angle - k(t - h).angle) / (2.0 * h);
            let fd_acc = (k(t + h).speed - k(t - h).speed) / (2.0 * h);
            let kt = k(t);
            assert!(
                (fd_speed - kt.speed).abs() < 1e-6 * (1.0 + kt.speed.abs()),
                "t = {t}"
            );
            assert!(
                (fd_acc - kt.acc_free).abs() < 1e-5 * (1.0 + kt.acc_free.abs()),
                "t = {t}"
            );
            assert!((kt.dir.norm() - 1.0).abs() < 1e-15);
            assert_eq!(kt.acc_gain, kt.dir.x / r);
        }
    }
}
