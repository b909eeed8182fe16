//! Contact forces and joint torques at one instant (the paper's section 6; `docs/MODEL.md`,
//! section 9 "Inverse dynamics").
//!
//! 1. RNEA over the tree with the rope forces on the tips gives F₁, the spatial force the
//!    trolley must transmit to the paddler-and-paddle subtree: the six root equations.
//! 2. The setting forces λ_b at the seat point S and the two ankle joint centres satisfy
//!    C λ_b = F₁ (moments about the W origin, then forces). Two distributions
//!    (`contact.model`):
//!    - **0, the paper's weighted pseudo-inverse** (eq. 19): λ_b = (f_S, f_R, f_L) (9
//!      unknowns), C = [[S]× [A_R]× [A_L]×; 1 1 1] (6 × 9), the solution of least λ_bᵀ W λ_b,
//!      λ_b = W⁻¹ Cᵀ (C W⁻¹ Cᵀ)⁻¹ F₁, W diagonal, penalising the seat's fore-aft and lateral
//!      components;
//!    - **1, the constrained distribution** ([`contact`]): λ_b = (f_S, M_Sx, f_R, f_L)
//!      (10 unknowns: the seat also carries a roll moment, and its yaw friction torque
//!      −μ r F_Sz tanh(q̇1/ω_s) opposes the pelvis rotation), the same six equations exactly,
//!      least λ_bᵀ W λ_b subject to a unilateral seat, friction pyramids at the seat and the
//!      feet, the strap limit on foot pull and the seat's roll capacity, solved exactly by a
//!      dual active-set method ([`qp`]); the least-violation solution when they cannot all
//!      hold.
//! 3. A second RNEA with every external force (ropes, seat, feet) gives τ for q2..q22; the
//!    upper loop is cut at the paddle middle (no force between the half-paddles).
//! 4. **Rigid paddle** (`paddle.junction` = 1, the paper's 7.3): the halves exchange a wrench
//!    w = (f_J, m_J) at the middle P, +w on the right half, −w on the left. It is internal, so
//!    the root equations and the contacts do not change; with the loop closed it is
//!    indeterminate, and it is chosen to minimise the sum of the squared arm torques (q11–q22,
//!    every weight 1). Only the arm joints feel it: joint k of arm i (not shared with the other
//!    arm) gets −σ_i s_kᵀ (m_J + P × f_J, f_J), σ_R = 1, σ_L = −1, s_k its motion axis in W
//!    at O (an external wrench on a body lowers the torque its ancestors must give); the
//!    shared joints get both and nothing. So τ = τ₀ + B w (B: 12 × 6) and
//!    w = −(BᵀB)⁻¹ Bᵀ τ₀,arms (least squares), after which Bᵀ τ_arms = 0.
//!
//! Checks: with the contacts included F₁ = 0, and the trolley's Newton equation
//! m_T q̈26 = λ1 + F_f − (f_S + f_R + f_L)_x holds from the outputs alone (the seat moments
//! have no x-force).

use nalgebra::{SMatrix, SVector, Vector3};

use crate::multibody::kinematics::{forward_kinematics, point_position};
use crate::multibody::model::{Model, NJ};
use crate::multibody::rnea::rnea_from_kinematics;
use crate::multibody::spatial::Force;
use crate::multibody::{Data, VecQ};
use crate::outputs::N_TORQUES;
use crate::params::{ContactModel, ContactParams, PaddleJunction};

use super::contact::ContactSolver;

/// Results of the inverse dynamics at one instant (forces on the paddler, in W).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactForces {
    /// Seat force on the pelvis at S [N].
    pub seat: Vector3<f64>,
    /// Seat moment on the pelvis (roll x, 0, yaw z) [N·m]; zero in the pseudo-inverse model.
    pub seat_moment: Vector3<f64>,
    /// Footrest force on each foot at the ankle joint centre [N], `[right, left]`.
    pub foot: [Vector3<f64>; 2],
    /// Seat point S in W [m].
    pub seat_point: Vector3<f64>,
    /// Ankle joint centres in W [m].
    pub ankle_point: [Vector3<f64>; 2],
    /// Joint torques of q2..q22 [N·m].
    pub torque: [f64; N_TORQUES],
    /// Residual of the six root equations after the contacts: |F₁| (N and N·m).
    pub root_residual: f64,
    /// Generalized force left on q1 (must vanish: the contacts balance the pelvis) [N·m].
    pub pelvis_torque: f64,
    /// Largest violation of the constrained model's contact constraints by the returned
    /// distribution (0 when every constraint holds; with the pseudo-inverse, which ignores
    /// them, how far it is from admissible) [N].
    pub violation: f64,
    /// Rigid paddle: force of the left half-paddle on the right one at the paddle middle, W
    /// [N] (0 when the loop is cut).
    pub junction_force: Vector3<f64>,
    /// Rigid paddle: moment of the left half-paddle on the right one about the paddle middle,
    /// W [N·m].
    pub junction_moment: Vector3<f64>,
    /// Pseudo-inverse model: the contact system C W⁻¹ Cᵀ was singular (S and the ankles
    /// collinear), so the six root equations have no unique exact distribution; the forces are
    /// then the least-squares, minimum-norm one (SVD), and `root_residual` shows what is left
    /// unbalanced. Never zeros posing as a result.
    pub singular: bool,
}

/// Contact forces and joint torques for the full state q, q̇, q̈ (q26 included) and the rope
/// forces on the tips (W), with the distribution `params.model`; `solver` is the constrained
/// model's preallocated workspace.
#[allow(clippy::too_many_arguments)]
pub fn inverse_dynamics(
    model: &Model,
    data: &mut Data,
    q: &VecQ,
    qd: &VecQ,
    qdd: &VecQ,
    tip_force: &[Vector3<f64>; 2],
    params: &ContactParams,
    solver: &mut ContactSolver,
) -> ContactForces {
    let lm = &model.landmarks;
    forward_kinematics(model, data, q, qd, qdd);
    let mut fext = [Force::zero(); NJ];
    for s in 0..2 {
        let j = lm.hand_joint[s];
        let tip = point_position(data, j, &lm.tip[s]);
        fext[j] = fext[j].add(&Force::at_point(&tip_force[s], &tip));
    }
    rnea_from_kinematics(model, data, qd, &fext);
    let root = data.f[1];
    let rhs = SVector::<f64, 6>::new(root.n.x, root.n.y, root.n.z, root.f.x, root.f.y, root.f.z);

    let seat_point = point_position(data, 1, &lm.seat);
    let ankle_point = [
        point_position(data, lm.shank_joint[0], &lm.ankle[0]),
        point_position(data, lm.shank_joint[1], &lm.ankle[1]),
    ];
    let mut singular = false;
    let (seat, seat_moment, foot, violation) = match params.model {
        ContactModel::PseudoInverse => {
            let (seat, foot, s) = pseudo_inverse(&rhs, &seat_point, &ankle_point, params);
            singular = s;
            let v =
                solver.violation_of(&seat, 0.0, &foot, &seat_point, &ankle_point, params, qd[1]);
            (seat, Vector3::zeros(), foot, v)
        }
        ContactModel::Constrained => {
            let d = solver.solve(
                &rhs,
                &seat_point,
                &ankle_point,
                params,
                qd[1],
                model.paddler_mass,
            );
            (d.seat, d.seat_moment, d.foot, d.violation)
        }
    };
    if params.model == ContactModel::Constrained {
        fext[1] = fext[1].add(&Force {
            n: seat_moment,
            f: Vector3::zeros(),
        });
    }
    fext[1] = fext[1].add(&Force::at_point(&seat, &seat_point));
    for s in 0..2 {
        let j = lm.shank_joint[s];
        fext[j] = fext[j].add(&Force::at_point(&foot[s], &ankle_point[s]));
    }
    rnea_from_kinematics(model, data, qd, &fext);
    let r = data.f[1];
    let mut torque = [0.0; N_TORQUES];
    for (k, t) in torque.iter_mut().enumerate() {
        *t = data.tau[k + 2];
    }
    let (junction_force, junction_moment) = match params.junction {
        PaddleJunction::Cut => (Vector3::zeros(), Vector3::zeros()),
        PaddleJunction::Rigid => {
            let j = JunctionMap::new(model, data);
            let w = j.least_torque_wrench(&torque);
            j.apply(&w, &mut torque);
            (
                Vector3::new(w[0], w[1], w[2]),
                Vector3::new(w[3], w[4], w[5]),
            )
        }
    };
    ContactForces {
        seat,
        seat_moment,
        foot,
        seat_point,
        ankle_point,
        torque,
        root_residual: r.n.amax().max(r.f.amax()),
        pelvis_torque: data.tau[1],
        violation,
        junction_force,
        junction_moment,
        singular,
    }
}

/// Number of arm joints that feel the junction wrench (q11–q22).
const N_ARM: usize = 12;

/// The linear map B from the junction wrench w = (f_J, m_J) (W, at the paddle middle) to the
/// arm joint torques (module header, step 4).
pub struct JunctionMap {
    /// Rows: arm joint (q index) and its 6 coefficients.
    rows: [(usize, [f64; 6]); N_ARM],
    /// Number of valid rows.
    n: usize,
    /// The paddle middle P in W (right half's) [m].
    pub point: Vector3<f64>,
}

impl JunctionMap {
    /// B at the current placements of `data` (forward kinematics done).
    pub fn new(model: &Model, data: &Data) -> Self {
        let lm = &model.landmarks;
        let point = point_position(data, lm.hand_joint[0], &lm.paddle_middle[0]);
        let mut chain = [[false; NJ]; 2];
        for (side, c) in chain.iter_mut().enumerate() {
            let mut j = Some(lm.hand_joint[side]);
            while let Some(k) = j {
                c[k] = true;
                j = model.joints[k].parent;
            }
        }
        let mut rows = [(0usize, [0.0; 6]); N_ARM];
        let mut n = 0;
        for k in 0..NJ {
            // an external wrench F on a body lowers the torque its ancestors must give by s·F
            let sign = match (chain[0][k], chain[1][k]) {
                (true, false) => -1.0,
                (false, true) => 1.0,
                _ => continue,
            };
            if n == N_ARM {
                break;
            }
            // s · (m + P × f, f) = (s.w × P + s.v) · f + s.w · m
            let s = &data.s[k];
            let cf = s.w.cross(&point) + s.v;
            rows[n] = (
                k,
                [
                    sign * cf.x,
                    sign * cf.y,
                    sign * cf.z,
                    sign * s.w.x,
                    sign * s.w.y,
                    sign * s.w.z,
                ],
            );
            n += 1;
        }
        Self { rows, n, point }
    }

    /// The wrench of least Σ τ_arm² for the torques `torque` (q2..q22 order) of the cut loop.
    pub fn least_torque_wrench(&self, torque: &[f64; N_TORQUES]) -> SVector<f64, 6> {
        let mut btb = SMatrix::<f64, 6, 6>::zeros();
        let mut btt = SVector::<f64, 6>::zeros();
        for &(k, b) in &self.rows[..self.n] {
            let bv = SVector::<f64, 6>::from_column_slice(&b);
            btb += bv * bv.transpose();
            btt += bv * torque[k - 2];
        }
        // a tiny relative regularisation keeps a degenerate arm pose finite
        let reg = 1e-12 * btb.trace().max(1e-300);
        btb += SMatrix::<f64, 6, 6>::identity() * reg;
        match btb.cholesky() {
            Some(ch) => -ch.solve(&btt),
            None => SVector::zeros(),
        }
    }

    /// Adds B w to the arm torques.
    pub fn apply(&self, w: &SVector<f64, 6>, torque: &mut [f64; N_TORQUES]) {
        for &(k, b) in &self.rows[..self.n] {
            let bv = SVector::<f64, 6>::from_column_slice(&b);
            torque[k - 2] += bv.dot(w);
        }
    }

    /// The arm joints (q indices) the wrench acts on.
    pub fn joints(&self) -> impl Iterator<Item = usize> + '_ {
        self.rows[..self.n].iter().map(|r| r.0)
    }
}

/// The paper's weighted pseudo-inverse (eq. 19): the seat force and the two foot forces of
/// least λ_bᵀ W λ_b that meet the six root equations C λ_b = F₁ exactly, and `false`; when
/// C W⁻¹ Cᵀ is singular, the least-squares minimum-norm distribution (SVD) and `true`.
pub(crate) fn pseudo_inverse(
    rhs: &SVector<f64, 6>,
    seat_point: &Vector3<f64>,
    ankle_point: &[Vector3<f64>; 2],
    weights: &ContactParams,
) -> (Vector3<f64>, [Vector3<f64>; 2], bool) {
    let points = [*seat_point, ankle_point[0], ankle_point[1]];
    let mut c = SMatrix::<f64, 6, 9>::zeros();
    let mut winv = SVector::<f64, 9>::zeros();
    for (b, p) in points.iter().enumerate() {
        for k in 0..3 {
            let e = Vector3::ith(k, 1.0);
            let m = p.cross(&e);
            let col = 3 * b + k;
            for r in 0..3 {
                c[(r, col)] = m[r];
                c[(3 + r, col)] = e[r];
            }
            winv[col] = 1.0
                / if b == 0 {
                    weights.seat[k]
                } else {
                    weights.foot[k]
                };
        }
    }
    let cw = c * SMatrix::<f64, 9, 9>::from_diagonal(&winv);
    let a = cw * c.transpose();
    let (y, singular) = match a.lu().solve(rhs) {
        // a nearly singular matrix can give a finite y that does not solve the system
        Some(y) if (a * y - rhs).amax() <= 1e-9 * rhs.amax().max(1.0) => (y, false),
        _ => {
            // rank-deficient: the least-squares answer of smallest norm, reported
            let eps = 1e-12 * a.amax().max(f64::MIN_POSITIVE);
            let y = a
                .svd(true, true)
                .solve(rhs, eps)
                .unwrap_or_else(|_| SVector::repeat(f64::NAN));
            (y, true)
        }
    };
    let lam = cw.transpose() * y;
    let seat = Vector3::new(lam[0], lam[1], lam[2]);
    let foot = [
        Vector3::new(lam[3], lam[4], lam[5]),
        Vector3::new(lam[6], lam[7], lam[8]),
    ];
    (seat, foot, singular)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// C λ for the seat and foot forces at their points: (moment about O, force).
    fn wrench(points: &[Vector3<f64>; 3], f: &[Vector3<f64>; 3]) -> SVector<f64, 6> {
        let (mut n, mut s) = (Vector3::zeros(), Vector3::zeros());
        for (p, f) in points.iter().zip(f) {
            n += p.cross(f);
            s += f;
        }
        SVector::<f64, 6>::new(n.x, n.y, n.z, s.x, s.y, s.z)
    }

    #[test]
    fn a_singular_contact_system_is_reported_never_zeros() {
        let w = ContactParams::default();
        let rhs = SVector::<f64, 6>::new(12.0, -30.0, 4.0, 50.0, -8.0, 700.0);
        // regular: the six equations hold exactly
        let seat = Vector3::new(0.0, 0.0, 0.0);
        let ankles = [Vector3::new(0.8, -0.15, 0.1), Vector3::new(0.8, 0.15, 0.1)];
        let (s, f, singular) = pseudo_inverse(&rhs, &seat, &ankles, &w);
        assert!(!singular);
        let r = wrench(&[seat, ankles[0], ankles[1]], &[s, f[0], f[1]]) - rhs;
        assert!(r.amax() < 1e-9 * rhs.amax(), "{r}");
        // the seat and the ankles on one line: no moment about it can be carried
        let ankles = [Vector3::new(0.8, 0.0, 0.1), Vector3::new(1.6, 0.0, 0.2)];
        let (s, f, singular) = pseudo_inverse(&rhs, &seat, &ankles, &w);
        assert!(singular, "reported");
        let lam = [s, f[0], f[1]];
        assert!(lam.iter().all(|v| v.iter().all(|x| x.is_finite())));
        assert!(s.norm() + f[0].norm() + f[1].norm() > 1.0, "not zeros");
        // the least-squares answer: the residual is orthogonal to every achievable wrench
        let pts = [seat, ankles[0], ankles[1]];
        let r = wrench(&pts, &lam) - rhs;
        for b in 0..3 {
            for k in 0..3 {
                let mut e = [Vector3::zeros(); 3];
                e[b][k] = 1.0;
                let col = wrench(&pts, &e);
                assert!(col.dot(&r).abs() < 1e-8 * rhs.norm(), "column {b}{k}");
            }
        }
        // and the force balance, which the line does not hinder, holds exactly
        let total = s + f[0] + f[1];
        assert!((total - Vector3::new(rhs[3], rhs[4], rhs[5])).amax() < 1e-9 * rhs.amax());
    }
}
