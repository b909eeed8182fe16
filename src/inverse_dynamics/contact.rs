//! The constrained contact distribution (`contact.model` = 1, beyond the paper;
//! `docs/MODEL.md`, section 9 "Inverse dynamics").
//!
//! Unknowns (10, W axes, on the paddler): the seat force f_S at the seat point S, the seat's
//! roll moment M_Sx, and the footrest forces f_R, f_L at the ankle joint centres A_R, A_L. The
//! seat's yaw moment is not an unknown but its friction law: the pelvis turns on the seat
//! (q̇1 ≠ 0), so that contact slides, and its friction torque opposes the turning,
//!   M_Sz = −μ_seat r_seat F_Sz tanh(q̇1 / ω_s),
//! r_seat the patch's effective radius and ω_s a regularisation speed: |M_Sz| ≤ μ_seat r_seat F_Sz
//! and M_Sz q̇1 ≤ 0 (it dissipates, it never drives the pelvis; with r_seat = 0 there is no
//! yaw moment). The six root equations hold exactly:
//!   S × f_S + (M_Sx, 0, M_Sz) + A_R × f_R + A_L × f_L = F₁,n,   f_S + f_R + f_L = F₁,f,
//! and the distribution minimises λᵀWλ (W diagonal: `contact.seat.weight.*`,
//! `contact.seat.weight.momentX`, `contact.foot.weight.*`) subject to, in newtons:
//! - the unilateral seat: F_Sz ≥ 0;
//! - the seat's friction pyramid: |F_Sx| ≤ μ_seat F_Sz, |F_Sy| ≤ μ_seat F_Sz;
//! - the seat's roll capacity (the centre of pressure within ±d of S laterally):
//!   |M_Sx| ≤ d F_Sz, written |M_Sx|/d ≤ F_Sz;
//! - per foot, with n = (−cos α, 0, sin α) the footrest normal (on the foot), t₁ = (0, 1, 0)
//!   and t₂ = (sin α, 0, cos α) its tangents, f_n = n·f: the strap limit f_n ≥ −F_strap and the
//!   friction pyramid |t_k·f| ≤ μ_foot (f_n + F_strap) (the strapped foot is clamped: a foot
//!   pulling on its strap at the limit has no friction left, one at rest has μ F_strap).
//!
//! The seat, the ankles and the pelvis's roll do not move relative to the trolley, so these
//! contacts do no work; only the yaw friction does (≤ 0), and the joints' net work equals the
//! ropes' work plus the seat's friction loss. When the constraints cannot all hold with the root
//! equations, the least-violation distribution is returned and the violation reported (never a
//! failure): see [`super::qp`].

use nalgebra::{SVector, Vector3};

use super::qp::{RobustQp, N_MAX};
use crate::multibody::model::G;
use crate::params::ContactParams;

/// Number of unknowns.
pub const N_UNKNOWNS: usize = 10;
/// Number of inequality constraints.
pub const N_CONSTRAINTS: usize = 17;

/// One distribution of the constrained model (W, on the paddler).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Distribution {
    /// Seat force at S [N].
    pub seat: Vector3<f64>,
    /// Seat moment (roll x, 0, yaw z) [N·m].
    pub seat_moment: Vector3<f64>,
    /// Foot forces at the ankle joint centres, `[right, left]` [N].
    pub foot: [Vector3<f64>; 2],
    /// Largest constraint violation [N] (0: every constraint holds).
    pub violation: f64,
    /// Whether every constraint holds.
    pub feasible: bool,
}

/// The constrained model's preallocated solver.
#[derive(Debug, Clone, Default)]
pub struct ContactSolver {
    /// The quadratic program of the last solve (rows as in the module header).
    pub qp: RobustQp,
}

impl ContactSolver {
    /// A solver with its workspace.
    pub fn new() -> Self {
        Self::default()
    }

    /// The seat's yaw friction torque per newton of F_Sz at pelvis rotation speed `q1_rate`
    /// [rad/s]: M_Sz = −k F_Sz [m].
    pub fn yaw_coefficient(p: &ContactParams, q1_rate: f64) -> f64 {
        if p.seat_yaw_radius == 0.0 || p.mu_seat == 0.0 {
            return 0.0;
        }
        p.mu_seat * p.seat_yaw_radius * (q1_rate / p.seat_yaw_speed).tanh()
    }

    /// Fills `self.qp.qp` with the problem for the root wrench `rhs` = (moment about O,
    /// force) [N·m, N], the seat point and the ankle points (W) [m], and the pelvis rotation
    /// speed q̇1 [rad/s].
    pub fn build(
        &mut self,
        rhs: &SVector<f64, 6>,
        seat_point: &Vector3<f64>,
        ankle_point: &[Vector3<f64>; 2],
        p: &ContactParams,
        q1_rate: f64,
    ) {
        let k_yaw = Self::yaw_coefficient(p, q1_rate);
        let qp = &mut self.qp.qp;
        qp.reset(N_UNKNOWNS, 6, N_CONSTRAINTS);
        // objective
        for k in 0..3 {
            qp.g[k] = p.seat[k];
            qp.g[4 + k] = p.foot[k];
            qp.g[7 + k] = p.foot[k];
        }
        qp.g[3] = p.seat_roll_weight;
        // root equations: moment rows 0..3, force rows 3..6
        let force_cols = [
            (0usize, *seat_point),
            (4, ankle_point[0]),
            (7, ankle_point[1]),
        ];
        for (col0, pt) in force_cols {
            for k in 0..3 {
                let e = Vector3::ith(k, 1.0);
                let m = pt.cross(&e);
                for r in 0..3 {
                    qp.a[r][col0 + k] = m[r];
                }
                qp.a[3 + k][col0 + k] = 1.0;
            }
        }
        qp.a[0][3] = 1.0; // roll moment about x
        qp.a[2][2] -= k_yaw; // the yaw friction torque carried by F_Sz
        for r in 0..6 {
            qp.b[r] = rhs[r];
        }
        // inequalities a x ≤ b
        let mut row = 6;
        let mut put = |qp: &mut super::qp::DiagQp, coefs: &[(usize, f64)], b: f64| {
            let a = &mut qp.a[row];
            *a = [0.0; N_MAX];
            for &(j, v) in coefs {
                a[j] += v;
            }
            qp.b[row] = b;
            row += 1;
        };
        let mu = p.mu_seat;
        put(qp, &[(2, -1.0)], 0.0);
        put(qp, &[(0, 1.0), (2, -mu)], 0.0);
        put(qp, &[(0, -1.0), (2, -mu)], 0.0);
        put(qp, &[(1, 1.0), (2, -mu)], 0.0);
        put(qp, &[(1, -1.0), (2, -mu)], 0.0);
        // roll: |M_x|/d ≤ F_z (M_x ≤ 0 and ≥ 0, in N·m, when d = 0)
        let (lx, cx) = if p.seat_roll_arm > 0.0 {
            (p.seat_roll_arm, 1.0)
        } else {
            (1.0, 0.0)
        };
        put(qp, &[(3, 1.0 / lx), (2, -cx)], 0.0);
        put(qp, &[(3, -1.0 / lx), (2, -cx)], 0.0);
        // feet
        let (sa, ca) = p.footrest_angle.sin_cos();
        let n = [-ca, 0.0, sa];
        let t2 = [sa, 0.0, ca];
        let mf = p.mu_foot;
        let fs = p.strap_force;
        for col0 in [4usize, 7] {
            put(qp, &[(col0, -n[0]), (col0 + 2, -n[2])], fs);
            for sgn in [1.0, -1.0] {
                // ±t·f − μ n·f ≤ μ F_strap, t = t1 then t2
                put(
                    qp,
                    &[(col0 + 1, sgn), (col0, -mf * n[0]), (col0 + 2, -mf * n[2])],
                    mf * fs,
                );
                put(
                    qp,
                    &[
                        (col0, sgn * t2[0] - mf * n[0]),
                        (col0 + 2, sgn * t2[2] - mf * n[2]),
                    ],
                    mf * fs,
                );
            }
        }
        debug_assert_eq!(row, 6 + N_CONSTRAINTS);
    }

    /// Largest violation [N] of the constrained model's inequalities by a given seat force,
    /// seat roll moment and foot forces (for the pseudo-inverse, which ignores them); the
    /// root-equation rows are not checked.
    #[allow(clippy::too_many_arguments)]
    pub fn violation_of(
        &mut self,
        seat: &Vector3<f64>,
        roll: f64,
        foot: &[Vector3<f64>; 2],
        seat_point: &Vector3<f64>,
        ankle_point: &[Vector3<f64>; 2],
        p: &ContactParams,
        q1_rate: f64,
    ) -> f64 {
        self.build(&SVector::zeros(), seat_point, ankle_point, p, q1_rate);
        let qp = &self.qp.qp;
        let mut x = [0.0; N_MAX];
        x[..3].copy_from_slice(seat.as_slice());
        x[3] = roll;
        x[4..7].copy_from_slice(foot[0].as_slice());
        x[7..10].copy_from_slice(foot[1].as_slice());
        (qp.me..qp.me + qp.mi)
            .map(|k| qp.residual(k, &x))
            .fold(0.0, f64::max)
    }

    /// The constrained distribution for the root wrench `rhs` (moment about O, force) at
    /// pelvis rotation speed `q1_rate` [rad/s], with the paddler's mass `mass` [kg] setting
    /// the force scale of the least-violation penalty.
    #[allow(clippy::too_many_arguments)]
    pub fn solve(
        &mut self,
        rhs: &SVector<f64, 6>,
        seat_point: &Vector3<f64>,
        ankle_point: &[Vector3<f64>; 2],
        p: &ContactParams,
        q1_rate: f64,
        mass: f64,
    ) -> Distribution {
        self.build(rhs, seat_point, ankle_point, p, q1_rate);
        let gmax = (0..N_UNKNOWNS).map(|j| self.qp.qp.g[j]).fold(0.0, f64::max);
        let scale = (mass * G).max(rhs.amax()).max(1.0);
        // penalty well above any multiplier of a feasible problem (≈ W λ ≤ gmax · scale)
        let rho = 1e3 * gmax * scale;
        let feasible = self.qp.solve(rho, rho / scale);
        let x = &self.qp.qp.x;
        let k_yaw = Self::yaw_coefficient(p, q1_rate);
        Distribution {
            seat: Vector3::new(x[0], x[1], x[2]),
            seat_moment: Vector3::new(x[3], 0.0, -k_yaw * x[2]),
            foot: [
                Vector3::new(x[4], x[5], x[6]),
                Vector3::new(x[7], x[8], x[9]),
            ],
            violation: self.qp.violation,
            feasible,
        }
    }
}
