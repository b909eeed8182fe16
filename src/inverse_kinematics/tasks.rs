//! Kinematic task sources (`docs/MODEL.md`, section 4 "Kinematic tasks"): the seven task signals in
//! the trolley frame T with their first and second time derivatives.
//!
//! Fourier source (the paper's eq. 2), β = Ω t, Ω = 2π / T_cycle, T_cycle = 120 / stroke rate:
//!   x  = c1 + c2 cos β + c3 sin β + c4 cos 2β + c5 sin 2β
//!   ẋ  = Ω (−c2 sin β + c3 cos β − 2 c4 sin 2β + 2 c5 cos 2β)
//!   ẍ  = −Ω² (c2 cos β + c3 sin β + 4 c4 cos 2β + 4 c5 sin 2β)
//! extended to N = `task.harmonics` harmonics (0..=10, default 2 = eq. 2):
//!   x  = c1 + Σ_{k=1..N} (c_{2k} cos kβ + c_{2k+1} sin kβ),
//!   ẋ  = Ω Σ k (−c_{2k} sin kβ + c_{2k+1} cos kβ),   ẍ = −Ω² Σ k² (c_{2k} cos kβ + c_{2k+1} sin kβ).
//! Table source: a periodic cubic spline of the phase, see
//! [`crate::inverse_kinematics::task_table`].
//! External source: a quadratic in τ = t − t_k from the last communication point t_k,
//!   x(t) = x_k + ẋ_k τ + ẍ_k τ²/2,
//! with the caller's derivatives or, where none are given, those of the differentiator in
//! [`crate::simulation`].
//!
//! Task order: Px, Py, Pz [m], azimuth ψ, elevation θ, pelvis rotation q1, thorax rotation q10
//! [rad]. The paddle direction from the middle to the right tip is
//! d = (cos θ sin ψ, −cos θ cos ψ, sin θ).

use std::f64::consts::PI;

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

use crate::params::{TaskParams, MAX_HARMONICS};

/// A value with its first and second time derivatives (second-order jet).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Jet {
    /// Value.
    pub v: f64,
    /// First time derivative.
    pub d: f64,
    /// Second time derivative.
    pub dd: f64,
}

impl Jet {
    /// A jet from its three parts.
    pub const fn new(v: f64, d: f64, dd: f64) -> Self {
        Self { v, d, dd }
    }
    /// A constant.
    pub const fn constant(v: f64) -> Self {
        Self { v, d: 0.0, dd: 0.0 }
    }
    /// sin of a jet.
    pub fn sin(self) -> Self {
        let (s, c) = self.v.sin_cos();
        Self::new(s, c * self.d, c * self.dd - s * self.d * self.d)
    }
    /// cos of a jet.
    pub fn cos(self) -> Self {
        let (s, c) = self.v.sin_cos();
        Self::new(c, -s * self.d, -s * self.dd - c * self.d * self.d)
    }
    /// The jet advanced by `s` seconds along its own Taylor expansion (second order).
    pub fn shifted(self, s: f64) -> Self {
        Self::new(
            self.v + s * self.d + 0.5 * s * s * self.dd,
            self.d + s * self.dd,
            self.dd,
        )
    }
    /// True when all three parts are finite.
    pub fn is_finite(&self) -> bool {
        self.v.is_finite() && self.d.is_finite() && self.dd.is_finite()
    }
}

impl std::ops::Mul for Jet {
    type Output = Jet;
    /// Product rule.
    fn mul(self, o: Self) -> Self {
        Self::new(
            self.v * o.v,
            self.d * o.v + self.v * o.d,
            self.dd * o.v + 2.0 * self.d * o.d + self.v * o.dd,
        )
    }
}

impl std::ops::Neg for Jet {
    type Output = Jet;
    fn neg(self) -> Self {
        Self::new(-self.v, -self.d, -self.dd)
    }
}

/// A 3-vector with its first and second time derivatives.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Jet3 {
    /// Value.
    pub v: Vector3<f64>,
    /// First time derivative.
    pub d: Vector3<f64>,
    /// Second time derivative.
    pub dd: Vector3<f64>,
}

impl Jet3 {
    /// Builds from three scalar jets.
    pub fn from_jets(x: Jet, y: Jet, z: Jet) -> Self {
        Self {
            v: Vector3::new(x.v, y.v, z.v),
            d: Vector3::new(x.d, y.d, z.d),
            dd: Vector3::new(x.dd, y.dd, z.dd),
        }
    }
}

/// The seven task signals at one instant.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Tasks {
    /// Time [s].
    pub t: f64,
    /// The seven jets in task order.
    pub x: [Jet; 7],
}

impl Tasks {
    /// Paddle middle P in T with derivatives [m].
    pub fn paddle_middle(&self) -> Jet3 {
        Jet3::from_jets(self.x[0], self.x[1], self.x[2])
    }
    /// The orthonormal frame (d, u1, u2) of the paddle direction with derivatives:
    /// d from the middle to the right tip, u1 = ∂d/∂ψ / cos θ (horizontal), u2 = ∂d/∂θ.
    pub fn paddle_frame(&self) -> [Jet3; 3] {
        let psi = self.x[3];
        let th = self.x[4];
        let (sp, cp, st, ct) = (psi.sin(), psi.cos(), th.sin(), th.cos());
        let d = Jet3::from_jets(ct * sp, -(ct * cp), st);
        let u1 = Jet3::from_jets(cp, sp, Jet::constant(0.0));
        let u2 = Jet3::from_jets(-(st * sp), st * cp, ct);
        [d, u1, u2]
    }
    /// Every value and derivative finite.
    pub fn is_finite(&self) -> bool {
        self.t.is_finite() && self.x.iter().all(Jet::is_finite)
    }
    /// The tasks advanced by `s` seconds along their second-order Taylor expansion.
    pub fn shifted(&self, s: f64) -> Self {
        let mut out = *self;
        out.t += s;
        for j in out.x.iter_mut() {
            *j = j.shifted(s);
        }
        out
    }
}

/// Fourier tasks of eq. 2 at time `t` [s].
pub fn fourier(p: &TaskParams, t: f64) -> Tasks {
    fourier_with_phase(p, t, 0.0)
}

/// Angular frequency of the paddling cycle Ω = 2π · rate / 120 [rad/s].
pub fn cycle_frequency(p: &TaskParams) -> f64 {
    2.0 * PI * p.stroke_rate / 120.0
}

/// Fourier tasks with the cycle phase β = Ω t + β0 (β0 [rad] keeps the phase continuous when
/// the stroke rate is changed during a run).
pub fn fourier_with_phase(p: &TaskParams, t: f64, phase0: f64) -> Tasks {
    let omega = cycle_frequency(p);
    let b = omega * t + phase0;
    let (s1, c1) = b.sin_cos();
    let (s2, c2) = (2.0 * b).sin_cos();
    let n = p.harmonics.min(MAX_HARMONICS) as usize;
    // harmonics 1 and 2 switched off below N (eq. 2 is N = 2: factors 1, bit for bit)
    let (w1, w2) = (f64::from(u8::from(n >= 1)), f64::from(u8::from(n >= 2)));
    let (c1, s1, c2, s2) = (c1 * w1, s1 * w1, c2 * w2, s2 * w2);
    let mut x = [Jet::default(); 7];
    for (k, c) in p.coefficients.iter().enumerate() {
        x[k] = Jet::new(
            c[0] + c[1] * c1 + c[2] * s1 + c[3] * c2 + c[4] * s2,
            omega * (-c[1] * s1 + c[2] * c1 - 2.0 * c[3] * s2 + 2.0 * c[4] * c2),
            -omega * omega * (c[1] * c1 + c[2] * s1 + 4.0 * c[3] * c2 + 4.0 * c[4] * s2),
        );
    }
    for m in 3..=n {
        let (sm, cm) = (m as f64 * b).sin_cos();
        let fm = m as f64;
        for (k, c) in p.higher.iter().enumerate() {
            let (a, bb) = (c[2 * (m - 3)], c[2 * (m - 3) + 1]);
            x[k].v += a * cm + bb * sm;
            x[k].d += omega * fm * (-a * sm + bb * cm);
            x[k].dd -= omega * omega * fm * fm * (a * cm + bb * sm);
        }
    }
    Tasks { t, x }
}

/// The tasks of `p` followed by an athlete whose arm length is `ratio` times the reference
/// athlete's (`task.followAthlete`): the mean paddle position (c1 of Px, Py, Pz, the mean over
/// the cycle) is scaled about T's origin by `ratio`; the amplitudes, the angles and everything
/// else are unchanged. `ratio` = 1 returns `p` itself (bit for bit).
pub fn follow_athlete(p: &TaskParams, ratio: f64) -> TaskParams {
    let mut out = *p;
    if ratio != 1.0 {
        for row in out.coefficients.iter_mut().take(3) {
            row[0] *= ratio;
        }
    }
    out
}

/// External tasks: the quadratic through the values and derivatives given at `t0`, at `t`.
pub fn external(t0: f64, value: &[f64; 7], d1: &[f64; 7], d2: &[f64; 7], t: f64) -> Tasks {
    let tau = t - t0;
    let mut x = [Jet::default(); 7];
    for k in 0..7 {
        x[k] = Jet::new(value[k], d1[k], d2[k]).shifted(tau);
    }
    Tasks { t, x }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fourier_derivatives_match_finite_differences() {
        let p = TaskParams::default();
        let h = 1e-5;
        for &t in &[0.0, 0.3, 0.77, 1.2] {
            let (a, b, c) = (fourier(&p, t - h), fourier(&p, t), fourier(&p, t + h));
            for k in 0..7 {
                let d = (c.x[k].v - a.x[k].v) / (2.0 * h);
                let dd = (c.x[k].d - a.x[k].d) / (2.0 * h);
                assert!((d - b.x[k].d).abs() < 1e-7, "task {k} d");
                assert!((dd - b.x[k].dd).abs() < 1e-5, "task {k} dd");
            }
        }
    }

    /// Each higher coefficient alone adds its documented term: c(2m) cos mβ + c(2m+1) sin mβ,
    /// c(2m) stored at `higher[k][2(m − 3)]`, c(2m+1) at `higher[k][2(m − 3) + 1]`, to the value
    /// and (times mΩ, m²Ω²) to its derivatives.
    #[test]
    fn each_higher_coefficient_adds_its_own_harmonic() {
        let base = TaskParams {
            harmonics: MAX_HARMONICS,
            ..Default::default()
        };
        let omega = cycle_frequency(&base);
        for j in 0..crate::params::N_HIGHER {
            let (m, is_sin) = (3 + j / 2, j % 2 == 1);
            for k in [0, 6] {
                let mut p = base;
                p.higher[k][j] = 0.02;
                for &t in &[0.1, 0.55, 1.1] {
                    let (a, b) = (fourier(&base, t), fourier(&p, t));
                    let mb = m as f64 * omega * t;
                    let (v, d, dd) = if is_sin {
                        (mb.sin(), mb.cos(), -mb.sin())
                    } else {
                        (mb.cos(), -mb.sin(), -mb.cos())
                    };
                    let w = m as f64 * omega;
                    let got = [
                        b.x[k].v - a.x[k].v,
                        b.x[k].d - a.x[k].d,
                        b.x[k].dd - a.x[k].dd,
                    ];
                    let want = [0.02 * v, 0.02 * w * d, 0.02 * w * w * dd];
                    for (g, e) in got.iter().zip(want) {
                        assert!(
                            (g - e).abs() <= 1e-12 * (1.0 + e.abs()),
                            "c{}: {g} vs {e}",
                            2 * m + usize::from(is_sin)
                        );
                    }
                    // the other tasks do not move
                    assert_eq!(b.x[3].v, a.x[3].v);
                }
            }
        }
    }

    #[test]
    fn higher_harmonics_derivatives_match_finite_differences_and_n_switches_terms() {
        let mut p = TaskParams {
            harmonics: MAX_HARMONICS,
            ..Default::default()
        };
        for (i, row) in p.higher.iter_mut().enumerate() {
            for (j, c) in row.iter_mut().enumerate() {
                *c = 0.01 * ((i * 16 + j) as f64).sin();
            }
        }
        let h = 1e-6;
        for &t in &[0.0, 0.3, 0.77, 1.2] {
            let (a, b, c) = (fourier(&p, t - h), fourier(&p, t), fourier(&p, t + h));
            for k in 0..7 {
                let scale = 1.0 + b.x[k].dd.abs();
                assert!(((c.x[k].v - a.x[k].v) / (2.0 * h) - b.x[k].d).abs() < 1e-7 * scale);
                assert!(((c.x[k].d - a.x[k].d) / (2.0 * h) - b.x[k].dd).abs() < 1e-5 * scale);
            }
        }
        // N = 2 ignores c6.. and is eq. 2 bit for bit
        p.harmonics = 2;
        let d = TaskParams::default();
        assert_eq!(fourier(&p, 0.41), fourier(&d, 0.41));
        // N = 0 leaves the constants
        p.harmonics = 0;
        let z = fourier(&p, 0.41);
        for k in 0..7 {
            assert_eq!(z.x[k], Jet::constant(p.coefficients[k][0]));
        }
    }

    #[test]
    fn paddle_frame_is_orthonormal_with_consistent_derivatives() {
        let p = TaskParams::default();
        let h = 1e-5;
        let t = 0.41;
        let f = fourier(&p, t).paddle_frame();
        let fa = fourier(&p, t - h).paddle_frame();
        let fb = fourier(&p, t + h).paddle_frame();
        for i in 0..3 {
            assert!((f[i].v.norm() - 1.0).abs() < 1e-14);
            for j in 0..i {
                assert!(f[i].v.dot(&f[j].v).abs() < 1e-14);
            }
            assert!(((fb[i].v - fa[i].v) / (2.0 * h) - f[i].d).norm() < 1e-7);
            assert!(((fb[i].d - fa[i].d) / (2.0 * h) - f[i].dd).norm() < 1e-5);
        }
    }
}
