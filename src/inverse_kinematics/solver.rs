//! Inverse kinematics with two closed loops (the paper's section 4; `docs/MODEL.md`,
//! section 5 "Inverse kinematics").
//!
//! q1 and q10 come straight from their tasks.
//!
//! **Lower limbs** (square): for each leg the ankle joint centre a(q1, q_hip, q_knee) must sit
//! at its footrest point F (fixed in T): f(q) = a − F = 0, 3 equations in (hip flexion, hip
//! abduction, knee flexion), solved by Newton–Raphson with the analytic Jacobian; then
//!   J q̇ = −J_q1 q̇1,   J q̈ = −(J̇q̇ + J_q1 q̈1)   (J̇q̇ from the bias acceleration recursion).
//!
//! **Upper limbs** (redundant): 16 coordinates u = (q1, q8, q9, q10, q11–q22) and 12 task
//! equations f(u, t) = 0: paddle middle of each half-paddle at P (3 + 3), shaft axis x_s of
//! each half-paddle along ∓d, written x_s·u1 = x_s·u2 = 0 with (d, u1, u2) the orthonormal
//! paddle frame (2 + 2), and q1 − q1ᵈ(t) = q10 − q10ᵈ(t) = 0 (2). The secondary task of eq. 3 is
//! the criterion over the 14 free joints (q̄ mid-range, Δq range)
//!   H(q) = Σᵢ wᵢ ((qᵢ − q̄ᵢ)/Δqᵢ)² + κ Σᵢ ((qᵢ − q̄ᵢ)/hᵢ)⁸,
//! hᵢ = Δqᵢ/2 the half-range: the paper's (Fournier's) criterion for wᵢ = 1, κ = 0; the
//! weights `ik.weight.*` stiffen chosen directions, the range barrier `ik.term.rangeBarrier`
//! (κ) pushes joints back from their limits (κ per joint at a limit, κ/256 half-way).
//! The solution q(t) is the stationary point of H on the task manifold: the KKT conditions
//!   G(u, λ, t) = [∇H + Jᵀλ; f] = 0,
//! solved by Newton's method on G with the exact Hessian W = ∇²H + Σₖ λₖ ∇²fₖ (analytic second
//! derivatives of the kinematics), warm-started from the Taylor prediction of the previous
//! solution. From a poor start (cold start, after a jump) the paper's damped pseudo-inverse
//! iteration Δu = J^{+λ}(−f) − γ N (u − ū), N = I − J⁺J, brings the pose near the manifold
//! first. Differentiating G along the solution gives the exact rates:
//!   K [u̇; λ̇] = −[(∂ₜJ)ᵀλ; ∂ₜf],     K [ü; λ̈] = −[Ψ′(0); b],     K = [W Jᵀ; J 0],
//! where b = J̇u̇ + ∂ₜ-terms is the exact task bias (recursion with ü = 0) and
//! Ψ(s) = W(u + s u̇, λ + s λ̇, t + s) u̇ + J(·)ᵀ λ̇ + ∂ₜJ(·)ᵀ(λ + s λ̇), differentiated by a
//! central difference (its error, O(h²) ≈ 1e-10 relative, only affects the null-space part of
//! ü: the task-level identity J ü + J̇ u̇ = ẍ holds to solver precision).
//!
//! **Reference (proximity) criterion**: with a reference pose r(t) set
//! ([`IkSolver::set_reference`], the whole-cycle resolution of
//! [`crate::inverse_kinematics::whole_cycle`]) the criterion is H_r(q, t) = Σᵢ ((qᵢ − rᵢ(t))/Δqᵢ)²
//! over the same joints instead of H: the solution is the pose of the task manifold closest to
//! r(t). The criterion then depends on t, and its ∂ₜ∇H_r = −2 ṙ/Δq² joins the rates: the first
//! right-hand side becomes −[(∂ₜJ)ᵀλ + ∂ₜ∇H_r; ∂ₜf], and Ψ(s) gains
//! ∂ₜ∇H_r(t + s) = −2 (ṙ + s r̈)/Δq².
//!
//! **Folds**: a converged pose farther than `ik.jump_threshold` from the warm-start prediction
//! is a branch jump; it is counted and flagged, never hidden.
//!
//! **Unreachable tasks**: when the task equations cannot be met the damped iteration returns
//! the closest pose it reaches, the residual is reported, the rates come from the damped KKT
//! system (K with −μI in its lower-right block), and everything stays finite.

use nalgebra::{SMatrix, SVector, Vector3};
use serde::{Deserialize, Serialize};

use crate::error::SimError;
use crate::inverse_kinematics::tasks::Tasks;
use crate::multibody::kinematics::{
    forward_accelerations, forward_placements, forward_placements_of, forward_velocities,
    point_acceleration, point_position,
};
use crate::multibody::model::{Model, NQ};
use crate::multibody::{Data, VecQ};
use crate::params::{IkParams, IK_WEIGHT_JOINTS};

/// Number of upper-body coordinates.
pub const NU: usize = 16;
/// Number of upper-body task equations.
pub const NT: usize = 12;
/// Size of the KKT system.
pub const NK: usize = NU + NT;
/// Model coordinates of the upper-body unknowns, in order.
pub const UPPER: [usize; NU] = [1, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22];
/// Model coordinates of each leg (hip flexion, hip abduction, knee flexion).
pub const LEGS: [[usize; 3]; 2] = [[2, 3, 4], [5, 6, 7]];
/// Joints moved by the upper-body iteration (q1 and q10 are pinned, the legs are solved).
const UPPER_CHAIN: [usize; 15] = [8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22];
/// Upper-coordinate indices (into `UPPER`) supporting each hand: q1, q8, q9, q10, the arm.
const SIDE_COLS: [[usize; 10]; 2] = [
    [0, 1, 2, 3, 4, 5, 6, 7, 8, 9],
    [0, 1, 2, 3, 10, 11, 12, 13, 14, 15],
];

type MatK = SMatrix<f64, NK, NK>;
type VecK = SVector<f64, NK>;
/// The task Jacobian's shape (12 × 16, `UPPER` columns).
pub type MatTU = SMatrix<f64, NT, NU>;
type MatUU = SMatrix<f64, NU, NU>;
/// An upper-body vector (`UPPER` order).
pub type VecU = SVector<f64, NU>;
/// A task-equation vector (12).
pub type VecT = SVector<f64, NT>;

/// Central-difference step of Ψ′(0) [s].
const PSI_STEP: f64 = 1e-5;
/// Largest accepted Newton step [rad]; larger steps fall back to the damped iteration.
const MAX_NEWTON_STEP: f64 = 0.3;
/// Smallest accepted eigenvalue of the reduced Hessian Zᵀ W Z in a Newton step [-].
const MIN_CURVATURE: f64 = 1e-3;
/// Largest damped step [rad].
const MAX_DAMPED_STEP: f64 = 0.2;

/// The warm start kept between solves (plain data, part of the simulation state).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct WarmStart {
    /// Whether the fields hold a solution.
    pub valid: bool,
    /// Time of the solution [s].
    pub t: f64,
    /// Configuration (index 0 unused: the trolley is not part of the IK).
    pub q: [f64; NQ],
    /// Velocities.
    pub qd: [f64; NQ],
    /// Accelerations.
    pub qdd: [f64; NQ],
    /// Multipliers of the upper-body task equations.
    pub lambda: [f64; NT],
    /// Multiplier rates.
    pub lambda_d: [f64; NT],
}

impl Default for WarmStart {
    fn default() -> Self {
        Self {
            valid: false,
            t: 0.0,
            q: [0.0; NQ],
            qd: [0.0; NQ],
            qdd: [0.0; NQ],
            lambda: [0.0; NT],
            lambda_d: [0.0; NT],
        }
    }
}

/// Result of one kinematic evaluation (positions, exact rates, diagnostics). q26 entries are 0:
/// the kinematics is relative to the trolley frame T.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Kinematics {
    /// The tasks solved for.
    pub tasks: Tasks,
    /// Joint angles [rad].
    pub q: VecQ,
    /// Joint velocities [rad/s].
    pub qd: VecQ,
    /// Joint accelerations [rad/s²].
    pub qdd: VecQ,
    /// Task residual: ∞-norm of the position errors [m] and of the direction errors scaled by
    /// half the paddle length [m].
    pub residual: f64,
    /// ∞-norm of ∇H + Jᵀλ, an upper bound of the projected gradient N∇H [-].
    pub projected_gradient: f64,
    /// Smallest eigenvalue of the criterion's reduced Hessian on the task manifold: it goes
    /// to zero at a fold of the solution branch [-].
    pub reduced_hessian_min: f64,
    /// Iterations used (legs and upper body together).
    pub iterations: u32,
    /// Whether every equation met the tolerance.
    pub converged: bool,
    /// Whether the pose jumped to another solution branch relative to the warm start.
    pub jumped: bool,
}

/// A reference pose for the proximity criterion of the whole-cycle resolution
/// ([`crate::inverse_kinematics::whole_cycle`]): value, first and second time derivative of each
/// model coordinate (index 0, the legs, q1 and q10 unused) [rad, rad/s, rad/s²].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Reference {
    /// `q[k] = [r_k, ṙ_k, r̈_k]` for coordinate k.
    pub q: [[f64; 3]; NQ],
}

impl Default for Reference {
    fn default() -> Self {
        Self { q: [[0.0; 3]; NQ] }
    }
}

/// Evaluation of the upper-body system at one configuration.
struct UpperEval {
    f: VecT,
    j: MatTU,
    jt: MatTU,
    ft: VecT,
    g: VecU,
    w: MatUU,
}

/// The upper body's solution: the evaluation at it, the task residual [m, rad], the KKT
/// residual (projected gradient) and whether it converged.
struct UpperSolve {
    ev: UpperEval,
    task_res: f64,
    kkt_res: f64,
    converged: bool,
}

/// The inverse-kinematics solver: settings, warm start and preallocated workspaces.
#[derive(Debug, Clone)]
pub struct IkSolver {
    params: IkParams,
    /// Workspace of the main evaluation (after a solve: placements, velocities and
    /// accelerations of the solution).
    pub data: Data,
    scratch: Data,
    warm: WarmStart,
    /// Coefficient of the quadratic criterion term of each coordinate, w_i / Δq_i².
    weight: [f64; NQ],
    /// Coefficient of the range-barrier term of each coordinate, κ / (Δq_i/2)⁸.
    barrier: [f64; NQ],
    mid: [f64; NQ],
    half_paddle: f64,
    /// The reference pose of the proximity criterion, when one is in force: the criterion is
    /// then H_r(q, t) = Σ_i ((q_i − r_i(t))/Δq_i)² over the free joints instead of H.
    reference: Option<Reference>,
    /// Coefficient of each coordinate's proximity term, 1/Δq_i² (free joints only).
    ref_weight: [f64; NQ],
}

/// The cold-start guess: a seated paddling pose (rad), q1..q22 at indices 1..22.
const COLD_GUESS: [f64; NQ] = [
    0.0, 0.0, 1.6, 0.15, 1.2, 1.6, 0.15, 1.2, 0.25, 0.0, 0.0, 1.2, 0.2, 0.0, 0.6, 0.9, 0.0, 1.2,
    0.2, 0.0, 0.6, 0.9, 0.0,
];

impl IkSolver {
    /// A solver for `model` with settings `params` and no warm start.
    pub fn new(model: &Model, params: &IkParams, paddle_length: f64) -> Self {
        let _ = model;
        let mut weight = [0.0; NQ];
        let mut barrier = [0.0; NQ];
        let mut mid = [0.0; NQ];
        let mut ref_weight = [0.0; NQ];
        for k in 1..NQ {
            let r = params.ranges[k - 1];
            mid[k] = 0.5 * (r.min + r.max);
        }
        // q1 and q10 are fixed by their tasks: no criterion term
        for (i, &k) in IK_WEIGHT_JOINTS.iter().enumerate() {
            let r = params.ranges[k - 1];
            weight[k] = params.weights[i] / (r.max - r.min).powi(2);
            ref_weight[k] = 1.0 / (r.max - r.min).powi(2);
            if params.range_barrier > 0.0 {
                barrier[k] = params.range_barrier / (0.5 * (r.max - r.min)).powi(8);
            }
        }
        Self {
            params: *params,
            data: Data::new(),
            scratch: Data::new(),
            warm: WarmStart::default(),
            weight,
            barrier,
            mid,
            half_paddle: 0.5 * paddle_length,
            reference: None,
            ref_weight,
        }
    }

    /// The settings.
    pub fn params(&self) -> &IkParams {
        &self.params
    }

    /// Sets (or, with `None`, clears) the reference pose of the proximity criterion for the
    /// following solves: with a reference the solution is the pose of the task manifold
    /// closest to r(t) in the metric diag(1/Δq_i²) (a projection), with the exact rates of
    /// that time-dependent criterion.
    pub fn set_reference(&mut self, r: Option<Reference>) {
        self.reference = r;
    }

    /// The reference pose in force.
    pub fn reference(&self) -> Option<&Reference> {
        self.reference.as_ref()
    }

    /// Mid-range q̄_k of each coordinate [rad].
    pub fn mid_range(&self) -> &[f64; NQ] {
        &self.mid
    }

    /// Value, gradient and Hessian diagonal of the range criterion H (the weights and the
    /// range barrier, never the reference) over the upper-body coordinates (`UPPER` order).
    pub fn range_criterion(&self, q: &VecQ) -> (f64, VecU, VecU) {
        let (mut h, mut g, mut d) = (0.0, VecU::zeros(), VecU::zeros());
        for (c, &k) in UPPER.iter().enumerate() {
            let (a, b, e) = self.range_term(k, q[k]);
            h += a;
            g[c] = b;
            d[c] = e;
        }
        (h, g, d)
    }

    /// ∂ₜ∇H of the criterion in force at `s` seconds from the solve's instant (`UPPER`
    /// order): −2 (ṙ + s r̈)/Δq² with a reference, 0 without.
    fn criterion_time_gradient(&self, s: f64) -> VecU {
        let mut gt = VecU::zeros();
        if let Some(r) = &self.reference {
            for (c, &k) in UPPER.iter().enumerate() {
                gt[c] = -2.0 * self.ref_weight[k] * (r.q[k][1] + s * r.q[k][2]);
            }
        }
        gt
    }

    /// The warm start in force.
    pub fn warm_start(&self) -> &WarmStart {
        &self.warm
    }

    /// Replaces the warm start (snapshot restore).
    pub fn set_warm_start(&mut self, w: WarmStart) {
        self.warm = w;
    }

    /// Forgets the warm start: the next solve is a cold start.
    pub fn clear_warm_start(&mut self) {
        self.warm.valid = false;
    }

    /// Criterion H(q) over the free joints.
    pub fn criterion(&self, q: &VecQ) -> f64 {
        (1..NQ).map(|k| self.term(k, q[k]).0).sum()
    }

    /// Value, first and second derivative of coordinate k's term of the criterion in force
    /// at q_k: ((q_k − r_k)/Δq_k)² with a reference, otherwise that of H
    /// ([`Self::range_term`]).
    #[inline]
    fn term(&self, k: usize, qk: f64) -> (f64, f64, f64) {
        if let Some(r) = &self.reference {
            let w = self.ref_weight[k];
            let u = qk - r.q[k][0];
            return (w * u * u, 2.0 * w * u, 2.0 * w);
        }
        self.range_term(k, qk)
    }

    /// Value, first and second derivative of coordinate k's terms of H at q_k:
    /// w_k u²/Δq_k² + κ (u/(Δq_k/2))⁸, u = q_k − q̄_k.
    #[inline]
    fn range_term(&self, k: usize, qk: f64) -> (f64, f64, f64) {
        let u = qk - self.mid[k];
        let w = self.weight[k];
        let (mut h, mut g, mut hh) = (w * (u * u), 2.0 * w * u, 2.0 * w);
        let b = self.barrier[k];
        if b != 0.0 {
            // κ (u/h)⁸, h = Δq/2 the half-range: κ at a limit, κ/256 half-way
            let u2 = u * u;
            let u6 = u2 * u2 * u2;
            h += b * u6 * u2;
            g += 8.0 * b * u6 * u;
            hh += 56.0 * b * u6;
        }
        (h, g, hh)
    }

    /// Solves the kinematics for `tasks`, warm-started from the previous solution when there
    /// is one, and makes the solution the new warm start.
    pub fn solve(&mut self, model: &Model, tasks: &Tasks) -> Result<Kinematics, SimError> {
        if !tasks.is_finite() {
            return Err(SimError::Kinematics {
                time: tasks.t,
                reason: "non-finite task values or derivatives".into(),
            });
        }
        let (q0, lam0, predicted) = if self.warm.valid {
            let dt = tasks.t - self.warm.t;
            let mut q = VecQ::zeros();
            for k in 1..NQ {
                q[k] = self.warm.q[k] + dt * self.warm.qd[k] + 0.5 * dt * dt * self.warm.qdd[k];
            }
            let mut lam = [0.0; NT];
            for (r, l) in lam.iter_mut().enumerate() {
                *l = self.warm.lambda[r] + dt * self.warm.lambda_d[r];
            }
            (q, lam, dt.abs() <= 0.05)
        } else {
            // a cold start begins at the reference pose when there is one (it lies on or
            // next to the task manifold), else at the seated guess
            let mut q = VecQ::from_column_slice(&COLD_GUESS);
            if let Some(r) = &self.reference {
                for &k in &IK_WEIGHT_JOINTS {
                    q[k] = r.q[k][0];
                }
            }
            (q, [0.0; NT], false)
        };
        let mut kin = self.solve_from(model, tasks, q0, lam0, !self.warm.valid)?;
        if predicted {
            let jump = (1..NQ)
                .map(|k| (kin.q[k] - q0[k]).abs())
                .fold(0.0, f64::max);
            kin.jumped = jump > self.params.jump_threshold;
        }
        Ok(kin)
    }

    /// Solves from the cold-start guess, ignoring (and then replacing) the warm start.
    pub fn solve_cold(&mut self, model: &Model, tasks: &Tasks) -> Result<Kinematics, SimError> {
        self.warm.valid = false;
        self.solve(model, tasks)
    }

    /// One instant: the legs' loops, the upper body's minimum on the task manifold, then the
    /// exact rates (the module header gives the equations of each part).
    fn solve_from(
        &mut self,
        model: &Model,
        tasks: &Tasks,
        mut q: VecQ,
        lam0: [f64; NT],
        cold: bool,
    ) -> Result<Kinematics, SimError> {
        q[0] = 0.0;
        q[1] = tasks.x[5].v;
        q[10] = tasks.x[6].v;
        let mut iterations = 0u32;
        let leg_res = self.solve_legs(model, &mut q, &mut iterations);
        let mut lam = VecT::from_column_slice(&lam0);
        let upper = self.solve_upper(model, tasks, &mut q, &mut lam, cold, &mut iterations);
        let converged = upper.converged && leg_res <= self.params.tolerance.max(1e-10);
        let (kkt, reduced_hessian_min) = self.rate_system(&upper.ev, &q, &mut lam, converged);
        let (qd, lam_d) = self.velocities(model, tasks, &upper.ev, &kkt, &lam)?;
        let qdd = self.accelerations(model, tasks, &q, &qd, &lam, &lam_d, &kkt)?;

        let all_finite = q
            .iter()
            .chain(qd.iter())
            .chain(qdd.iter())
            .all(|v| v.is_finite());
        if !all_finite {
            return Err(SimError::Kinematics {
                time: tasks.t,
                reason: "non-finite joint state".into(),
            });
        }
        self.warm = WarmStart {
            valid: true,
            t: tasks.t,
            q: q.into(),
            qd: qd.into(),
            qdd: qdd.into(),
            lambda: lam.into(),
            lambda_d: lam_d.into(),
        };
        Ok(Kinematics {
            tasks: *tasks,
            q,
            qd,
            qdd,
            residual: upper.task_res.max(leg_res),
            projected_gradient: upper.kkt_res,
            reduced_hessian_min,
            iterations,
            converged,
            jumped: false,
        })
    }

    /// The lower limbs: Newton–Raphson per leg on f(q) = a − F = 0 (only the leg's frames
    /// move), a damped step when the Newton step is too long. Returns the larger of the two
    /// legs' residuals [m]; `q` holds the legs' solution.
    fn solve_legs(&mut self, model: &Model, q: &mut VecQ, iterations: &mut u32) -> f64 {
        let tol = self.params.tolerance;
        let mut leg_res = 0.0f64;
        forward_placements(model, &mut self.data, q);
        for side in 0..2 {
            let cols = LEGS[side];
            let mut res = f64::INFINITY;
            for _ in 0..self.params.max_iterations {
                *iterations += 1;
                forward_placements_of(model, &mut self.data, q, &cols);
                let (f, j) = self.leg_system(model, side);
                res = f.amax();
                let jtj = j * j.transpose();
                let step = match j.lu().solve(&(-f)) {
                    Some(s) if s.amax() <= MAX_NEWTON_STEP => s,
                    _ => {
                        let d2 = self.params.damping.powi(2).max(1e-8);
                        let m = jtj + nalgebra::Matrix3::identity() * d2;
                        let y = m.lu().solve(&(-f)).unwrap_or_else(nalgebra::Vector3::zeros);
                        clamp_step(j.transpose() * y, MAX_DAMPED_STEP)
                    }
                };
                for (c, &k) in cols.iter().enumerate() {
                    q[k] += step[c];
                }
                if res <= tol && step.amax() <= 1e-10 {
                    break;
                }
            }
            forward_placements_of(model, &mut self.data, q, &cols);
            res = res.min(self.leg_system(model, side).0.amax());
            leg_res = leg_res.max(res);
        }
        leg_res
    }

    /// The upper limbs: inertia-corrected Newton on the KKT system (a minimum of H on the task
    /// manifold, never a saddle), the damped pseudo-inverse iteration as fallback. `q` and `lam`
    /// hold the solution and its multipliers; the placements in `data` are those of `q`.
    fn solve_upper(
        &mut self,
        model: &Model,
        tasks: &Tasks,
        q: &mut VecQ,
        lam: &mut VecT,
        cold: bool,
        iterations: &mut u32,
    ) -> UpperSolve {
        let tol = self.params.tolerance;
        let max_it = self.params.max_iterations;
        let mut kkt_res = f64::INFINITY;
        let mut task_res = f64::INFINITY;
        let mut converged = false;
        let mut newton_steps = 0;
        let mut final_ev: Option<UpperEval> = None;
        let upper_it = if cold { 8 * max_it } else { max_it };
        for _ in 0..upper_it {
            *iterations += 1;
            forward_placements_of(model, &mut self.data, q, &UPPER_CHAIN);
            let ev = self.upper_system(model, &self.data, q, lam, tasks, true);
            task_res = self.task_norm(&ev.f);
            kkt_res = (ev.g + ev.j.transpose() * *lam).amax();
            if task_res <= tol && kkt_res <= tol && newton_steps > 0 {
                converged = true;
                final_ev = Some(ev);
                break;
            }
            match self.newton_step(&ev, q, lam) {
                Some(full) => newton_steps += full as i32,
                None => {
                    let dq = self.damped_step(&ev, q);
                    for (c, &kq) in UPPER.iter().enumerate() {
                        q[kq] += dq[c];
                    }
                    *lam = least_squares_multipliers(&ev.j, &ev.g);
                }
            }
        }
        // the final evaluation at the solution (placements in `data` are those of q)
        let ev = match final_ev {
            Some(ev) => ev,
            None => {
                forward_placements_of(model, &mut self.data, q, &UPPER_CHAIN);
                self.upper_system(model, &self.data, q, lam, tasks, true)
            }
        };
        task_res = task_res.min(self.task_norm(&ev.f));
        kkt_res = kkt_res.min((ev.g + ev.j.transpose() * *lam).amax());
        if !converged {
            converged = task_res <= tol.max(1e-10) && kkt_res <= 1e-8;
        }
        UpperSolve {
            ev,
            task_res,
            kkt_res,
            converged,
        }
    }

    /// One Newton step of the upper body on the null-space KKT system, W shifted until the
    /// reduced Hessian is positive definite (the step is then a descent step of H on the
    /// linearised manifold) and the step limited to [`MAX_NEWTON_STEP`]. `None` when the
    /// system is singular; otherwise whether the step was a full, unshifted Newton step.
    fn newton_step(&self, ev: &UpperEval, q: &mut VecQ, lam: &mut VecT) -> Option<bool> {
        let mut ns = NullSpaceKkt::new(&ev.j, &ev.w)?;
        let mut sigma = 0.0;
        if !ns.positive_definite(MIN_CURVATURE) {
            sigma = MIN_CURVATURE - ns.min_eig() + 0.1;
            let mut w = ev.w;
            for d in 0..NU {
                w[(d, d)] += sigma;
            }
            ns = NullSpaceKkt::new(&ev.j, &w).unwrap_or(ns);
        }
        let (dq, lam_new) = ns.solve(&(-ev.g), &(-ev.f))?;
        let big = dq.amax();
        let alpha = if big > MAX_NEWTON_STEP {
            MAX_NEWTON_STEP / big
        } else {
            1.0
        };
        for (c, &kq) in UPPER.iter().enumerate() {
            q[kq] += alpha * dq[c];
        }
        *lam += (lam_new - *lam) * alpha;
        Some(alpha == 1.0 && sigma == 0.0)
    }

    /// The KKT system of the rates at the solution, and the smallest eigenvalue of the
    /// reduced Hessian. Converged: the null-space method with the exact W. Otherwise (an
    /// unreachable task) the multipliers and the constraint curvature mean nothing, so the
    /// rates come from the damped system with the criterion's own (positive) Hessian, λ = 0
    /// (written to `lam`) and no Ψ′ term; they stay bounded by the damping instead of following
    /// a near-singular Jacobian.
    fn rate_system(&self, ev: &UpperEval, q: &VecQ, lam: &mut VecT, converged: bool) -> (Kkt, f64) {
        let mu = if converged {
            0.0
        } else {
            self.params.damping.powi(2).max(1e-10)
        };
        let null_space = if converged {
            NullSpaceKkt::new(&ev.j, &ev.w)
        } else {
            None
        };
        let reduced_hessian_min = match &null_space {
            Some(ns) => ns.min_eig(),
            None => reduced_hessian_min_eig(&ev.j, &ev.w),
        };
        if null_space.is_none() {
            *lam = VecT::zeros();
        }
        let kkt = match null_space {
            Some(ns) => Kkt::NullSpace(ns),
            None => {
                let mut w = MatUU::zeros();
                for (c, &k) in UPPER.iter().enumerate() {
                    w[(c, c)] = self.term(k, q[k]).2 + 1e-9;
                }
                Kkt::Full(kkt_matrix(&w, &ev.j, mu).lu())
            }
        };
        (kkt, reduced_hessian_min)
    }

    /// The velocities: K [u̇; λ̇] = −[(∂ₜJ)ᵀλ + ∂ₜ∇H; ∂ₜf] for the upper body, then each leg's
    /// J q̇_leg = −J_q1 q̇1. Leaves the velocities of the solution in `data`.
    fn velocities(
        &mut self,
        model: &Model,
        tasks: &Tasks,
        ev: &UpperEval,
        kkt: &Kkt,
        lam: &VecT,
    ) -> Result<(VecQ, VecT), SimError> {
        let mut qd = VecQ::zeros();
        qd[1] = tasks.x[5].d;
        qd[10] = tasks.x[6].d;
        // a time-dependent criterion (a reference) adds ∂ₜ∇H to the differentiated
        // stationarity condition
        let gt = self.criterion_time_gradient(0.0);
        let (v, lam_d) = kkt
            .solve(&(-(ev.jt.transpose() * lam + gt)), &(-ev.ft))
            .ok_or_else(|| SimError::Kinematics {
                time: tasks.t,
                reason: "singular KKT matrix".into(),
            })?;
        for (c, &kq) in UPPER.iter().enumerate() {
            qd[kq] = v[c];
        }
        for side in 0..2 {
            let (_, j) = self.leg_system(model, side);
            let col_q1 = self.leg_q1_column(model, side);
            let v = solve3(&j, &(-col_q1 * qd[1]), self.params.damping);
            for (c, &k) in LEGS[side].iter().enumerate() {
                qd[k] = v[c];
            }
        }
        forward_velocities(model, &mut self.data, &qd);
        Ok((qd, lam_d))
    }

    /// The accelerations: the bias recursion (q̈ = 0), K [ü; λ̈] = −[Ψ′(0); b] for the upper
    /// body (Ψ′ by central differences of step [`PSI_STEP`]), then each leg's
    /// J q̈_leg = −(bias + J_q1 q̈1). Leaves the accelerations of the solution in `data`.
    #[allow(clippy::too_many_arguments)]
    fn accelerations(
        &mut self,
        model: &Model,
        tasks: &Tasks,
        q: &VecQ,
        qd: &VecQ,
        lam: &VecT,
        lam_d: &VecT,
        kkt: &Kkt,
    ) -> Result<VecQ, SimError> {
        let upper_ok = matches!(kkt, Kkt::NullSpace(_));
        let zero = VecQ::zeros();
        forward_accelerations(model, &mut self.data, qd, &zero);
        let b = self.upper_bias(model, tasks, q);
        let mut qd_u = VecU::zeros();
        for (c, &kq) in UPPER.iter().enumerate() {
            qd_u[c] = qd[kq];
        }
        let psi_p = self.psi(model, q, qd, lam, lam_d, tasks, PSI_STEP, &qd_u);
        let psi_m = self.psi(model, q, qd, lam, lam_d, tasks, -PSI_STEP, &qd_u);
        let dpsi = if upper_ok {
            (psi_p - psi_m) / (2.0 * PSI_STEP)
        } else {
            VecU::zeros()
        };
        let (a, _) = kkt
            .solve(&(-dpsi), &(-b))
            .ok_or_else(|| SimError::Kinematics {
                time: tasks.t,
                reason: "singular KKT matrix".into(),
            })?;
        let mut qdd = VecQ::zeros();
        for (c, &kq) in UPPER.iter().enumerate() {
            qdd[kq] = a[c];
        }
        for side in 0..2 {
            // J q̈_leg = −(bias + J_q1 q̈1), bias from the q̈ = 0 recursion still in `data`
            let (_, j) = self.leg_system(model, side);
            let jt = model.landmarks.shank_joint[side];
            let p = point_position(&self.data, jt, &model.landmarks.ankle[side]);
            let bias = point_acceleration(&self.data, jt, &p);
            let col_q1 = self.leg_q1_column(model, side);
            let a = solve3(&j, &(-(bias + col_q1 * qdd[1])), self.params.damping);
            for (c, &k) in LEGS[side].iter().enumerate() {
                qdd[k] = a[c];
            }
        }
        forward_accelerations(model, &mut self.data, qd, &qdd);
        Ok(qdd)
    }

    /// Ankle error and its 3×3 Jacobian for one leg (placements current).
    fn leg_system(&self, model: &Model, side: usize) -> (Vector3<f64>, nalgebra::Matrix3<f64>) {
        let jt = model.landmarks.shank_joint[side];
        let p = point_position(&self.data, jt, &model.landmarks.ankle[side]);
        let f = p - model.landmarks.footrest[side];
        let mut j = nalgebra::Matrix3::zeros();
        for (c, &k) in LEGS[side].iter().enumerate() {
            let s = &self.data.s[k];
            j.set_column(c, &(s.v + s.w.cross(&p)));
        }
        (f, j)
    }

    /// Ankle Jacobian column of q1 for one leg.
    fn leg_q1_column(&self, model: &Model, side: usize) -> Vector3<f64> {
        let jt = model.landmarks.shank_joint[side];
        let p = point_position(&self.data, jt, &model.landmarks.ankle[side]);
        let s = &self.data.s[1];
        s.v + s.w.cross(&p)
    }

    /// ∞-norm of the upper task equations in metres.
    fn task_norm(&self, f: &VecT) -> f64 {
        let mut r = 0.0f64;
        for (k, v) in f.iter().enumerate() {
            let scale = match k {
                3 | 4 | 8 | 9 => self.half_paddle,
                _ => 1.0,
            };
            r = r.max(v.abs() * scale);
        }
        r
    }

    /// Task equations, Jacobian, its explicit time derivative, criterion gradient and the
    /// Lagrangian Hessian at `q` (placements in `data` must be those of `q`).
    fn upper_system(
        &self,
        model: &Model,
        data: &Data,
        q: &VecQ,
        lam: &VecT,
        tasks: &Tasks,
        hessian: bool,
    ) -> UpperEval {
        let lm = &model.landmarks;
        let pm = tasks.paddle_middle();
        let [_, u1, u2] = tasks.paddle_frame();
        let mut f = VecT::zeros();
        let mut j = MatTU::zeros();
        let mut jt = MatTU::zeros();
        let mut ft = VecT::zeros();
        let mut w = MatUU::zeros();
        for side in 0..2 {
            let hj = lm.hand_joint[side];
            let p = point_position(data, hj, &lm.paddle_middle[side]);
            let x = data.o_r[hj] * lm.shaft_axis;
            let r0 = 5 * side;
            let e = p - pm.v;
            for i in 0..3 {
                f[r0 + i] = e[i];
                ft[r0 + i] = -pm.d[i];
            }
            f[r0 + 3] = x.dot(&u1.v);
            f[r0 + 4] = x.dot(&u2.v);
            ft[r0 + 3] = x.dot(&u1.d);
            ft[r0 + 4] = x.dot(&u2.d);
            // columns of the side's chain; c_b = J_b × μ + Jx_b × ν for the Hessian below
            let mut cvec = [Vector3::zeros(); 10];
            let mu = Vector3::new(lam[r0], lam[r0 + 1], lam[r0 + 2]);
            let nu = u1.v * lam[r0 + 3] + u2.v * lam[r0 + 4];
            for (ib, &c) in SIDE_COLS[side].iter().enumerate() {
                let k = UPPER[c];
                let s = &data.s[k];
                let jp = s.v + s.w.cross(&p);
                let jx = s.w.cross(&x);
                for i in 0..3 {
                    j[(r0 + i, c)] = jp[i];
                }
                j[(r0 + 3, c)] = jx.dot(&u1.v);
                j[(r0 + 4, c)] = jx.dot(&u2.v);
                jt[(r0 + 3, c)] = jx.dot(&u1.d);
                jt[(r0 + 4, c)] = jx.dot(&u2.d);
                cvec[ib] = jp.cross(&mu) + jx.cross(&nu);
            }
            if hessian {
                // Σ λ ∇²f for joints a (ancestor) and b (a or a descendant):
                //   μ·(a_a × (a_b × (p − o_b))) + ν·(a_a × (a_b × x))
                //   = μ·(a_a × J_b) + ν·(a_a × Jx_b) = a_a · (J_b × μ + Jx_b × ν) = a_a · c_b
                // (see `jacobian::point_hessian`; the triple-product form is one dot product
                // per pair)
                let cols = &SIDE_COLS[side];
                for (ia, &ca) in cols.iter().enumerate() {
                    let axis = data.axis[UPPER[ca]];
                    for (ib, &cb) in cols.iter().enumerate().skip(ia) {
                        let h = axis.dot(&cvec[ib]);
                        w[(ca, cb)] += h;
                        if ca != cb {
                            w[(cb, ca)] += h;
                        }
                    }
                }
            }
        }
        f[10] = q[1] - tasks.x[5].v;
        f[11] = q[10] - tasks.x[6].v;
        ft[10] = -tasks.x[5].d;
        ft[11] = -tasks.x[6].d;
        j[(10, 0)] = 1.0;
        j[(11, 3)] = 1.0;
        let mut g = VecU::zeros();
        for (c, &k) in UPPER.iter().enumerate() {
            let (_, gk, hk) = self.term(k, q[k]);
            g[c] = gk;
            w[(c, c)] += hk;
        }
        UpperEval { f, j, jt, ft, g, w }
    }

    /// Exact task bias b (second time derivative of f with ü = 0); `self.data` must hold the
    /// q̈ = 0 recursion.
    fn upper_bias(&self, model: &Model, tasks: &Tasks, q: &VecQ) -> VecT {
        let lm = &model.landmarks;
        let pm = tasks.paddle_middle();
        let [_, u1, u2] = tasks.paddle_frame();
        let d = &self.data;
        let mut b = VecT::zeros();
        for side in 0..2 {
            let hj = lm.hand_joint[side];
            let p = point_position(d, hj, &lm.paddle_middle[side]);
            let x = d.o_r[hj] * lm.shaft_axis;
            let r0 = 5 * side;
            let acc = point_acceleration(d, hj, &p) - pm.dd;
            for i in 0..3 {
                b[r0 + i] = acc[i];
            }
            let om = d.v[hj].w;
            let xd = om.cross(&x);
            let xdd = d.a[hj].w.cross(&x) + om.cross(&xd);
            for (r, u) in [(3, &u1), (4, &u2)] {
                b[r0 + r] = u.dd.dot(&x) + 2.0 * u.d.dot(&xd) + u.v.dot(&xdd);
            }
        }
        let _ = q;
        b[10] = -tasks.x[5].dd;
        b[11] = -tasks.x[6].dd;
        b
    }

    /// Ψ(s) of the module header.
    #[allow(clippy::too_many_arguments)]
    fn psi(
        &mut self,
        model: &Model,
        q: &VecQ,
        qd: &VecQ,
        lam: &VecT,
        lam_d: &VecT,
        tasks: &Tasks,
        s: f64,
        qd_u: &VecU,
    ) -> VecU {
        let qs = q + qd * s;
        let ls = lam + lam_d * s;
        let ts = tasks.shifted(s);
        forward_placements_of(model, &mut self.scratch, &qs, &UPPER);
        let ev = self.upper_system(model, &self.scratch, &qs, &ls, &ts, true);
        ev.w * qd_u
            + ev.j.transpose() * lam_d
            + ev.jt.transpose() * ls
            + self.criterion_time_gradient(s)
    }

    /// One step of the damped pseudo-inverse iteration with the null-space criterion (eq. 3).
    fn damped_step(&self, ev: &UpperEval, q: &VecQ) -> VecU {
        let d2 = self.params.damping.powi(2).max(1e-12);
        let jjt = ev.j * ev.j.transpose();
        let damped = jjt + MatTT::identity() * d2;
        let lu = damped.lu();
        let y = lu.solve(&(-ev.f)).unwrap_or_else(VecT::zeros);
        let task_step = ev.j.transpose() * y;
        // null-space step towards the criterion's minimum (its Newton step −(q − q̄)),
        // projected with N = I − Jᵀ(JJᵀ + λ²)⁻¹J
        let mut z = VecU::zeros();
        for (c, &k) in UPPER.iter().enumerate() {
            let target = match &self.reference {
                Some(r) => r.q[k][0],
                None => self.mid[k],
            };
            z[c] = if self.weight[k] > 0.0 {
                -(q[k] - target)
            } else {
                0.0
            };
        }
        let jz = ev.j * z;
        let proj = z - ev.j.transpose() * lu.solve(&jz).unwrap_or_else(VecT::zeros);
        clamp_step(task_step + proj * 0.5, MAX_DAMPED_STEP)
    }
}

type MatTT = SMatrix<f64, NT, NT>;

/// The upper-body system at one configuration, exposed for verification: task equations f,
/// their Jacobian J (12 × 16, columns in `UPPER` order), the explicit time derivative ∂ₜJ and
/// ∂ₜf, the criterion gradient ∇H and the Lagrangian Hessian W = ∇²H + Σ λₖ ∇²fₖ.
#[derive(Debug, Clone, Copy)]
pub struct UpperSystem {
    /// Task equations.
    pub f: VecT,
    /// Jacobian.
    pub j: MatTU,
    /// ∂J/∂t at fixed q.
    pub jt: MatTU,
    /// ∂f/∂t at fixed q.
    pub ft: VecT,
    /// ∇H.
    pub g: VecU,
    /// Lagrangian Hessian.
    pub w: MatUU,
}

impl IkSolver {
    /// The upper-body task equations f and their Jacobian J (12 × 16, `UPPER` order) at `q`
    /// for `tasks`, without the second derivatives (the whole-cycle resolution's projection).
    pub fn upper_constraints_at(
        &mut self,
        model: &Model,
        q: &VecQ,
        tasks: &Tasks,
    ) -> (VecT, MatTU) {
        forward_placements(model, &mut self.scratch, q);
        let e = self.upper_system(model, &self.scratch, q, &VecT::zeros(), tasks, false);
        (e.f, e.j)
    }

    /// ∞-norm of the upper task equations `f` in metres (direction errors scaled by half the
    /// paddle length), the measure of `ik.tolerance`.
    pub fn task_norm_of(&self, f: &VecT) -> f64 {
        self.task_norm(f)
    }

    /// Evaluates the upper-body system at `q` with multipliers `lam` (verification helper).
    pub fn upper_system_at(
        &mut self,
        model: &Model,
        q: &VecQ,
        lam: &VecT,
        tasks: &Tasks,
    ) -> UpperSystem {
        forward_placements(model, &mut self.scratch, q);
        let e = self.upper_system(model, &self.scratch, q, lam, tasks, true);
        UpperSystem {
            f: e.f,
            j: e.j,
            jt: e.jt,
            ft: e.ft,
            g: e.g,
            w: e.w,
        }
    }
}

/// Basic columns (q1, q10, shoulders, elbows, pronations) of the null-space partition of J.
pub(crate) const BASIC: [usize; NT] = [0, 3, 4, 5, 6, 7, 8, 10, 11, 12, 13, 14];
/// Non-basic columns (q8, q9, the wrists): the null-space coordinates.
pub(crate) const FREE: [usize; NU - NT] = [1, 2, 9, 15];
type MatZ = SMatrix<f64, NU, { NU - NT }>;
type MatR = SMatrix<f64, { NU - NT }, { NU - NT }>;

/// The KKT system [W Jᵀ; J 0] solved by the null-space method: J = [J_B J_N] with J_B
/// invertible, Z = [−J_B⁻¹ J_N; I] a basis of ker J, and the reduced Hessian Zᵀ W Z (4 × 4),
/// whose Cholesky factorisation also tells the inertia (positive definite ⇔ a minimum).
struct NullSpaceKkt {
    jb_inv: MatTT,
    z: MatZ,
    w: MatUU,
    hr: MatR,
    hr_chol: Option<nalgebra::Cholesky<f64, nalgebra::Const<{ NU - NT }>>>,
}

impl NullSpaceKkt {
    fn new(j: &MatTU, w: &MatUU) -> Option<Self> {
        let mut jb = MatTT::zeros();
        let mut jn = SMatrix::<f64, NT, { NU - NT }>::zeros();
        for r in 0..NT {
            for (c, &k) in BASIC.iter().enumerate() {
                jb[(r, c)] = j[(r, k)];
            }
            for (c, &k) in FREE.iter().enumerate() {
                jn[(r, c)] = j[(r, k)];
            }
        }
        let jb_inv = jb.lu().try_inverse()?;
        let zb = -(jb_inv * jn);
        let mut z = MatZ::zeros();
        for (c, &k) in FREE.iter().enumerate() {
            z[(k, c)] = 1.0;
        }
        for (r, &k) in BASIC.iter().enumerate() {
            for c in 0..NU - NT {
                z[(k, c)] = zb[(r, c)];
            }
        }
        let hr = z.transpose() * w * z;
        let hr_chol = hr.cholesky();
        Some(Self {
            jb_inv,
            z,
            w: *w,
            hr,
            hr_chol,
        })
    }

    /// Whether the smallest eigenvalue of Zᵀ W Z relative to the metric ZᵀZ exceeds `min`:
    /// by Sylvester's law of inertia, exactly when Zᵀ W Z − min ZᵀZ has a Cholesky factor
    /// (a 4 × 4 factorisation instead of the eigenvalues of [`Self::min_eig`]).
    fn positive_definite(&self, min: f64) -> bool {
        if self.hr_chol.is_none() {
            return false;
        }
        let shifted = self.hr - self.z.transpose() * self.z * min;
        shifted.cholesky().is_some()
    }

    /// Smallest eigenvalue of Zᵀ W Z relative to the metric ZᵀZ (the generalised problem
    /// reduced to standard form by the Cholesky factor of ZᵀZ ≥ I).
    fn min_eig(&self) -> f64 {
        let zz = self.z.transpose() * self.z;
        let Some(ch) = zz.cholesky() else {
            return f64::NAN;
        };
        let Some(li) = ch.l().try_inverse() else {
            return f64::NAN;
        };
        let m = li * self.hr * li.transpose();
        ((m + m.transpose()) * 0.5).symmetric_eigenvalues().min()
    }

    /// Solves W x + Jᵀ μ = r1, J x = r2.
    fn solve(&self, r1: &VecU, r2: &VecT) -> Option<(VecU, VecT)> {
        let xb = self.jb_inv * r2;
        let mut xp = VecU::zeros();
        for (r, &k) in BASIC.iter().enumerate() {
            xp[k] = xb[r];
        }
        let rhs = self.z.transpose() * (r1 - self.w * xp);
        let y = match &self.hr_chol {
            Some(ch) => ch.solve(&rhs),
            None => self.hr.lu().solve(&rhs)?,
        };
        let x = xp + self.z * y;
        let res = r1 - self.w * x;
        let mut rb = VecT::zeros();
        for (r, &k) in BASIC.iter().enumerate() {
            rb[r] = res[k];
        }
        let mu = self.jb_inv.transpose() * rb;
        (x.iter().chain(mu.iter()).all(|v| v.is_finite())).then_some((x, mu))
    }
}

/// The factorised KKT system used for the rates (on the stack: no allocation).
#[allow(clippy::large_enum_variant)]
enum Kkt {
    /// Null-space method (converged, J_B invertible).
    NullSpace(NullSpaceKkt),
    /// Full LU of the (possibly regularised) KKT matrix.
    Full(nalgebra::LU<f64, nalgebra::Const<NK>, nalgebra::Const<NK>>),
}

impl Kkt {
    fn solve(&self, r1: &VecU, r2: &VecT) -> Option<(VecU, VecT)> {
        match self {
            Kkt::NullSpace(ns) => ns.solve(r1, r2),
            Kkt::Full(lu) => {
                let mut rhs = VecK::zeros();
                rhs.fixed_rows_mut::<NU>(0).copy_from(r1);
                rhs.fixed_rows_mut::<NT>(NU).copy_from(r2);
                let z = lu.solve(&rhs)?;
                Some((
                    z.fixed_rows::<NU>(0).into_owned(),
                    z.fixed_rows::<NT>(NU).into_owned(),
                ))
            }
        }
    }
}

fn kkt_matrix(w: &MatUU, j: &MatTU, mu: f64) -> MatK {
    let mut k = MatK::zeros();
    k.fixed_view_mut::<NU, NU>(0, 0).copy_from(w);
    k.fixed_view_mut::<NU, NT>(0, NU).copy_from(&j.transpose());
    k.fixed_view_mut::<NT, NU>(NU, 0).copy_from(j);
    for r in 0..NT {
        k[(NU + r, NU + r)] = -mu;
    }
    k
}

/// Smallest eigenvalue of the reduced Hessian Zᵀ W Z, Z = [−J_B⁻¹ J_N; I] a basis of the null
/// space of J with the basic columns q1, q10 and the shoulder, elbow and pronation joints and
/// the non-basic q8, q9 and the two wrists. NaN when J_B is singular.
pub fn reduced_hessian_min_eig(j: &MatTU, w: &MatUU) -> f64 {
    pub(crate) const BASIC: [usize; NT] = [0, 3, 4, 5, 6, 7, 8, 10, 11, 12, 13, 14];
    const FREE: [usize; 4] = [1, 2, 9, 15];
    let mut jb = MatTT::zeros();
    let mut jn = SMatrix::<f64, NT, 4>::zeros();
    for r in 0..NT {
        for (c, &k) in BASIC.iter().enumerate() {
            jb[(r, c)] = j[(r, k)];
        }
        for (c, &k) in FREE.iter().enumerate() {
            jn[(r, c)] = j[(r, k)];
        }
    }
    let Some(zb) = jb.lu().solve(&(-jn)) else {
        return f64::NAN;
    };
    let mut z = SMatrix::<f64, NU, 4>::zeros();
    for (c, &k) in FREE.iter().enumerate() {
        z[(k, c)] = 1.0;
    }
    for (r, &k) in BASIC.iter().enumerate() {
        for c in 0..4 {
            z[(k, c)] = zb[(r, c)];
        }
    }
    // generalised problem Zᵀ W Z v = μ Zᵀ Z v, reduced to standard form with the Cholesky
    // factor of ZᵀZ (≥ I, always positive definite): the sign of μ is the inertia
    let hr = z.transpose() * w * z;
    let zz = z.transpose() * z;
    let Some(ch) = zz.cholesky() else {
        return f64::NAN;
    };
    let l = ch.l();
    let Some(li) = l.try_inverse() else {
        return f64::NAN;
    };
    let m = li * hr * li.transpose();
    let m = (m + m.transpose()) * 0.5;
    m.symmetric_eigenvalues().min()
}

fn least_squares_multipliers(j: &MatTU, g: &VecU) -> VecT {
    // λ = −(J Jᵀ)⁻¹ J g minimises |g + Jᵀλ|
    let jjt = j * j.transpose() + MatTT::identity() * 1e-14;
    jjt.lu().solve(&(-(j * g))).unwrap_or_else(VecT::zeros)
}

fn clamp_step<const N: usize>(s: SVector<f64, N>, max: f64) -> SVector<f64, N> {
    let m = s.amax();
    if m > max && m.is_finite() {
        s * (max / m)
    } else if m.is_finite() {
        s
    } else {
        SVector::zeros()
    }
}

fn solve3(j: &nalgebra::Matrix3<f64>, rhs: &Vector3<f64>, damping: f64) -> Vector3<f64> {
    j.lu().solve(rhs).unwrap_or_else(|| {
        let d2 = damping.powi(2).max(1e-10);
        let m = j * j.transpose() + nalgebra::Matrix3::identity() * d2;
        j.transpose() * m.lu().solve(rhs).unwrap_or_else(Vector3::zeros)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn lcg(s: &mut u64) -> f64 {
        *s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((*s >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    }

    /// The Cholesky test of the shifted reduced Hessian agrees with the smallest generalised
    /// eigenvalue on random Jacobians and indefinite Hessians (Sylvester's law of inertia),
    /// away from the boundary where rounding decides.
    #[test]
    fn positive_definite_test_agrees_with_the_smallest_eigenvalue() {
        let mut s = 3u64;
        let (mut yes, mut no) = (0, 0);
        for _ in 0..2000 {
            let j = MatTU::from_fn(|_, _| lcg(&mut s));
            let a = MatUU::from_fn(|_, _| lcg(&mut s));
            let shift = 1.5 * lcg(&mut s);
            let w = a * a.transpose() * 0.1 + MatUU::identity() * shift;
            let Some(ns) = NullSpaceKkt::new(&j, &w) else {
                continue;
            };
            let lmin = ns.min_eig();
            for min in [MIN_CURVATURE, 0.05] {
                if (lmin - min).abs() < 1e-9 * (1.0 + lmin.abs()) {
                    continue;
                }
                let expect = ns.hr_chol.is_some() && lmin > min;
                assert_eq!(ns.positive_definite(min), expect, "λmin {lmin}, min {min}");
                if expect {
                    yes += 1;
                } else {
                    no += 1;
                }
            }
        }
        assert!(yes > 200 && no > 200, "{yes} positive, {no} not");
    }
}
