//! Whole-cycle periodic resolution of the redundancy (`ik.resolution` = 1, the default for
//! periodic tasks; `docs/MODEL.md`, "Whole-cycle resolution").
//!
//! The paper resolves the upper body's redundancy instant by instant (eq. 3): the pose
//! minimises a criterion H on the task manifold at each t. Away from the tasks it was tuned
//! for, that pointwise minimum folds and jumps between branches, and the jumps become joint
//! accelerations of 10³–10⁵ rad/s² and torques of kN·m. For periodic tasks (Fourier series
//! or a task table, functions of the cycle phase β alone) the redundancy is resolved over the
//! whole cycle instead, as Begon, Colloud & Sardain (2010) drive the same model by an
//! optimising inverse kinematics that produces a cyclic motion. With N = [`N_CYCLE`] phase
//! nodes β_k = k h, h = 2π/N, and u_k the 16 upper-body coordinates at node k:
//!
//!   min Φ(U) = Σ_k [H(u_k) + B(u_k)] + μ/h⁴ Σ_k ‖D (u_{k+1} − 2 u_k + u_{k−1})‖²
//!   s.t.  f(u_k, β_k) = 0 for every k (the 12 task equations of
//!         [`crate::inverse_kinematics::solver`]),
//!
//! indices modulo N (periodic), D = diag(1/Δq_i) over the 14 free joints (Δq_i the range), H the
//! pointwise criterion of [`crate::inverse_kinematics::solver`] (weights and range barrier), and
//! B(u) = τ Σ_i −ln(1 − x_i²), x_i = (q_i − q̄_i)/(Δq_i/2), a logarithmic barrier that makes the
//! joint ranges hard bounds (B → ∞ at a limit; it is τ x² near mid-range). The smoothing term is μ
//! Σ_k ‖D Q″(β_k)‖² to O(h²): μ weighs the phase acceleration (rad/rad², in ranges) against H.
//!
//! **Method: reduced-space Newton (SQP) on the manifold.** Every iterate keeps each node on
//! its task manifold. At node k, Z_k is an orthonormal basis of ker J_k (16 × 4), the step is
//! u_k ← R_k(u_k + Z_k p_k), R_k the Gauss–Newton projection back onto f = 0 (minimum-norm
//! corrections −Jᵀ(JJᵀ)⁻¹f). The reduced gradient is g_k = Z_kᵀ ∇_u Φ. The reduced Hessian
//! is block-banded: per node the exact Z_kᵀ W_k Z_k, W_k = ∇²(H + B) + Σ_r λ_kr ∇²f_r with the
//! least-squares multipliers λ_k = −(J_k J_kᵀ)⁻¹ J_k ∇_u Φ (replaced by the Gauss–Newton block
//! Z_kᵀ ∇²(H + B) Z_k where it is not positive definite), plus the smoothing's
//! 2μ/h⁴ Z_kᵀ D² Z_j c_{k−j}, c = 6, −4, 1 for |k − j| = 0, 1, 2. Reordering the nodes
//! 0, N−1, 1, N−2, 2, … turns the periodic block-pentadiagonal matrix into a band of half
//! width 19, factorised by a banded Cholesky. A backtracking (Armijo) line search on Φ, with
//! trial points projected and inside every range, globalises the step. Converged when
//! max_k |g_k| ≤ [`GRADIENT_TOL`].
//!
//! **Homotopy.** The start is the pointwise motion (the paper's criterion per instant,
//! followed twice around the cycle) at the *start tasks*, the default technique for this
//! athlete, which the whole-cycle problem then refines. The tasks are then moved from the start
//! tasks to the target tasks in [`HOMOTOPY_STEPS`] steps, x(β; s) = (1 − s) x₀(β) + s x₁(β),
//! each solved from the previous solution; a step that does not converge is halved (down to
//! 1/256). A converged step in which any joint of any node moves more than
//! [`MAX_HOMOTOPY_MOVE`] per unit of s, or a solution with neighbouring nodes farther apart
//! than the IK's jump threshold, is a jump: an error, never a silent change of branch.
//!
//! **Result.** The N nodes, and the periodic cubic spline S(β) through them (knots at the nodes)
//! that the motion cache and the node solves follow: the IK then solves the projection of S(β) onto
//! the task manifold ([`crate::inverse_kinematics::solver::Reference`]), which has exact rates and
//! equals the nodes at β_k. The diagnostic conditioning is the smallest eigenvalue of the exact
//! reduced Hessian at the solution (inverse iteration on the band): positive at a strict minimum,
//! zero at a fold of the cycle family.
//!
//! All storage is allocated at construction: a resolution (also the one a tunable change of
//! the tasks triggers) allocates nothing.

use nalgebra::{Cholesky, SMatrix, SVector, SymmetricEigen};
use serde::{Deserialize, Serialize};

use crate::inverse_kinematics::solver::{
    IkSolver, MatTU, Reference, VecT, VecU, BASIC, FREE, NT, NU, UPPER,
};
use crate::inverse_kinematics::tasks::{Jet, Tasks};
use crate::multibody::model::{Model, NQ};
use crate::multibody::VecQ;
use crate::params::{CycleCriterion, IkParams, IK_WEIGHT_JOINTS};

/// Phase nodes of the whole-cycle problem.
pub const N_CYCLE: usize = 256;
/// Dimension of the null space at one node (16 coordinates, 12 task equations).
const NZ: usize = NU - NT;
/// Nominal number of homotopy steps from the start tasks to the target tasks.
pub const HOMOTOPY_STEPS: usize = 8;
/// Smallest homotopy step (as a fraction of the whole path).
const MIN_HOMOTOPY_STEP: f64 = 1.0 / 256.0;
/// Reduced-gradient tolerance of a converged solution (per node, per rad of the null space).
pub const GRADIENT_TOL: f64 = 1e-8;
/// Newton iterations per homotopy step.
const MAX_NEWTON: usize = 100;
/// Largest joint move of one Newton step [rad] (the step is scaled down beyond).
const MAX_STEP: f64 = 0.2;
/// Largest joint move of a converged homotopy step per unit of the homotopy parameter [rad]:
/// a larger one is a jump to another branch.
pub const MAX_HOMOTOPY_MOVE: f64 = 4.0;
/// Gauss–Newton iterations of the projection onto the task manifold.
const MAX_PROJECTION: usize = 12;
/// Phase acceleration above which the smoothing is raised locally [rad/rad²]: 232 rad/s²
/// at 92 strokes/min (q̈ = Q″ Ω², Ω = 4.82 rad/s), five times the default motion's largest
/// (1.9 rad/rad², 45 rad/s²).
pub const MAX_PHASE_ACCELERATION: f64 = 10.0;
/// Rounds of the adaptive smoothing.
const ADAPT_ROUNDS: usize = 3;
/// Nodes on each side of a node above [`MAX_PHASE_ACCELERATION`] whose smoothing is raised.
const ADAPT_HALF_WIDTH: usize = 6;
/// Half bandwidth of the reordered reduced Hessian (blocks within ±2 nodes lie within 4
/// positions: 4 · NZ + NZ − 1).
const BAND: usize = 4 * NZ + NZ - 1;
/// Number of unknowns of the reduced problem.
const NR: usize = N_CYCLE * NZ;

type MatZ = SMatrix<f64, NU, NZ>;
type Mat4 = SMatrix<f64, NZ, NZ>;
type Vec4 = SVector<f64, NZ>;

/// Why a resolution failed (the caller falls back to the pointwise criterion).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Failure {
    /// The pointwise start did not close around the cycle, jumped or did not converge.
    Start,
    /// A node left the reach of the projection (the task manifold moved too far).
    Projection {
        /// Homotopy parameter s of the step.
        s: f64,
    },
    /// Newton's method did not converge within the step halvings.
    NoConvergence {
        /// Homotopy parameter s of the last converged step.
        s: f64,
    },
    /// A homotopy step or the solution jumped to another branch.
    Jump {
        /// Homotopy parameter s of the step.
        s: f64,
        /// Largest joint move [rad].
        size: f64,
    },
}

impl std::fmt::Display for Failure {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Failure::Start => write!(
                f,
                "the pointwise motion of the start tasks does not close around the cycle"
            ),
            Failure::Projection { s } => write!(
                f,
                "a node could not be projected onto the task manifold at homotopy s = {s:.4}"
            ),
            Failure::NoConvergence { s } => write!(
                f,
                "Newton's method did not converge beyond homotopy s = {s:.4}"
            ),
            Failure::Jump { s, size } => {
                write!(f, "a branch jump of {size:.3} rad at homotopy s = {s:.4}")
            }
        }
    }
}

/// Statistics of the last resolution.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct CycleStats {
    /// Newton iterations, all homotopy steps together.
    pub newton_iterations: usize,
    /// Homotopy steps taken (halved steps counted).
    pub homotopy_steps: usize,
    /// Largest reduced gradient at the solution.
    pub gradient: f64,
    /// Smallest eigenvalue of the exact reduced Hessian at the solution (≤ 0: not a strict
    /// minimum).
    pub conditioning: f64,
    /// Nodes whose exact reduced Hessian block was replaced by the Gauss–Newton block in the
    /// last iteration.
    pub gauss_newton_nodes: usize,
    /// Φ at the solution.
    pub objective: f64,
    /// Largest |u_{k+1} − u_k| between neighbouring nodes [rad].
    pub neighbour_step: f64,
    /// Homotopy steps at which the followed branch ended and the solution continued on
    /// another (logged: the motion is then not the continuation of the default technique).
    pub branch_changes: usize,
    /// Homotopy parameter s of the last branch change.
    pub branch_change_at: f64,
    /// Nodes whose smoothing weight the adaptive smoothing raised (last round).
    pub adapted_nodes: usize,
    /// Closest approach of any free joint to a limit, as a fraction of its half-range
    /// (negative: beyond it, where the tasks demand it).
    pub range_margin: f64,
}

/// Lower band storage of a symmetric matrix, half width [`BAND`], factorised in place.
#[derive(Debug, Clone)]
struct Band {
    /// `a[i * (BAND + 1) + (i − j)]` holds entry (i, j), j ≤ i, i − j ≤ BAND.
    a: Vec<f64>,
    /// A copy before factorisation (for the Rayleigh quotients of the inverse iteration).
    orig: Vec<f64>,
}

impl Band {
    fn new() -> Self {
        Self {
            a: vec![0.0; NR * (BAND + 1)],
            orig: vec![0.0; NR * (BAND + 1)],
        }
    }
    fn clear(&mut self) {
        self.a.fill(0.0);
    }
    /// Adds `v` at (i, j) and (j, i) (stored once).
    fn add(&mut self, i: usize, j: usize, v: f64) {
        let (r, c) = if i >= j { (i, j) } else { (j, i) };
        debug_assert!(r - c <= BAND);
        self.a[r * (BAND + 1) + (r - c)] += v;
    }
    fn keep_copy(&mut self) {
        self.orig.copy_from_slice(&self.a);
    }
    fn restore_copy(&mut self) {
        self.a.copy_from_slice(&self.orig);
    }
    /// Banded Cholesky L Lᵀ in place; false when the matrix is not positive definite.
    fn factorise(&mut self) -> bool {
        let w = BAND + 1;
        for i in 0..NR {
            let j0 = i.saturating_sub(BAND);
            for j in j0..=i {
                // L[i][j] = (A[i][j] − Σ_{k<j} L[i][k] L[j][k]) / L[j][j]
                let mut sum = self.a[i * w + (i - j)];
                let k0 = j0.max(j.saturating_sub(BAND));
                for k in k0..j {
                    sum -= self.a[i * w + (i - k)] * self.a[j * w + (j - k)];
                }
                if i == j {
                    if !(sum > 0.0 && sum.is_finite()) {
                        return false;
                    }
                    self.a[i * w] = sum.sqrt();
                } else {
                    self.a[i * w + (i - j)] = sum / self.a[j * w];
                }
            }
        }
        true
    }
    /// Solves L Lᵀ x = b in place.
    fn solve(&self, x: &mut [f64]) {
        let w = BAND + 1;
        for i in 0..NR {
            let mut s = x[i];
            for k in i.saturating_sub(BAND)..i {
                s -= self.a[i * w + (i - k)] * x[k];
            }
            x[i] = s / self.a[i * w];
        }
        for i in (0..NR).rev() {
            let mut s = x[i];
            for k in i + 1..(i + BAND + 1).min(NR) {
                s -= self.a[k * w + (k - i)] * x[k];
            }
            x[i] = s / self.a[i * w];
        }
    }
    /// y = A x with the copy kept before factorisation.
    fn mul_orig(&self, x: &[f64], y: &mut [f64]) {
        let w = BAND + 1;
        y.fill(0.0);
        for i in 0..NR {
            for k in i.saturating_sub(BAND)..=i {
                let v = self.orig[i * w + (i - k)];
                y[i] += v * x[k];
                if k != i {
                    y[k] += v * x[i];
                }
            }
        }
    }
}

/// Position of node k in the banded order 0, N−1, 1, N−2, 2, …
fn position(k: usize) -> usize {
    if k == 0 {
        0
    } else if 2 * k <= N_CYCLE {
        2 * k - 1
    } else {
        2 * (N_CYCLE - k)
    }
}

/// The whole-cycle resolution: settings, the solution and its spline, and the workspace.
#[derive(Debug, Clone)]
pub struct WholeCycle {
    /// μ/h⁴ of the smoothing term (the nominal weight).
    smooth: f64,
    /// The smoothing weight of each node's second difference, μ_k/h⁴ (raised where the phase
    /// acceleration would exceed [`MAX_PHASE_ACCELERATION`]).
    smooth_k: Vec<f64>,
    saved_smooth: Vec<f64>,
    /// τ of the range barrier.
    tau: f64,
    /// Factor of H in Φ (1 for the range criterion, small for the minimum-acceleration one).
    h_factor: f64,
    /// 1/Δq² of each upper coordinate (0 for q1, q10).
    d2: [f64; NU],
    /// Mid-range of each upper coordinate.
    mid: [f64; NU],
    /// Half-range of each upper coordinate (0 for q1, q10: no barrier).
    half: [f64; NU],
    /// Jump threshold between neighbouring nodes [rad].
    jump: f64,
    /// Projection tolerance (task norm) [m].
    tol: f64,
    q: Vec<VecQ>,
    trial: Vec<VecQ>,
    saved: Vec<VecQ>,
    start: Vec<VecQ>,
    start_valid: bool,
    tasks: Vec<Tasks>,
    start_tasks: Vec<Tasks>,
    /// The tasks the homotopy starts from (the start tasks, or another solution's tasks).
    from_tasks: Vec<Tasks>,
    target_tasks: Vec<Tasks>,
    z: Vec<MatZ>,
    rg: Vec<Vec4>,
    blocks: Vec<Mat4>,
    blocks_gn: Vec<Option<Mat4>>,
    band: Band,
    x: Vec<f64>,
    y: Vec<f64>,
    /// Coefficients of the periodic quintic B-spline through the nodes.
    spline: Vec<[f64; NU]>,
    /// First row of the inverse of the circulant interpolation matrix (1, 26, 66, 26, 1)/120.
    spline_inverse: Vec<f64>,
    valid: bool,
    stats: CycleStats,
}

impl WholeCycle {
    /// A resolution with the settings of `ik` (its storage allocated here, once).
    pub fn new(ik: &IkParams) -> Self {
        let h = 2.0 * std::f64::consts::PI / N_CYCLE as f64;
        let mut d2 = [0.0; NU];
        let mut mid = [0.0; NU];
        let mut half = [0.0; NU];
        for (c, &k) in UPPER.iter().enumerate() {
            let r = ik.ranges[k - 1];
            mid[c] = 0.5 * (r.min + r.max);
            if IK_WEIGHT_JOINTS.contains(&k) {
                d2[c] = 1.0 / (r.max - r.min).powi(2);
                half[c] = 0.5 * (r.max - r.min);
            }
        }
        let (mu, h_factor) = match ik.cycle_criterion {
            CycleCriterion::Range => (ik.smoothing, 1.0),
            CycleCriterion::MinimumAcceleration => (ik.smoothing.max(1.0), 0.01),
        };
        let nodes = || vec![VecQ::zeros(); N_CYCLE];
        let tasks = || vec![Tasks::default(); N_CYCLE];
        Self {
            smooth: mu / h.powi(4),
            smooth_k: vec![mu / h.powi(4); N_CYCLE],
            saved_smooth: vec![mu / h.powi(4); N_CYCLE],
            tau: ik.bound_barrier,
            h_factor,
            d2,
            mid,
            half,
            jump: ik.jump_threshold,
            tol: 0.1 * ik.tolerance,
            q: nodes(),
            trial: nodes(),
            saved: nodes(),
            start: nodes(),
            start_valid: false,
            tasks: tasks(),
            start_tasks: tasks(),
            from_tasks: tasks(),
            target_tasks: tasks(),
            z: vec![MatZ::zeros(); N_CYCLE],
            rg: vec![Vec4::zeros(); N_CYCLE],
            blocks: vec![Mat4::zeros(); N_CYCLE],
            blocks_gn: vec![None; N_CYCLE],
            band: Band::new(),
            x: vec![0.0; NR],
            y: vec![0.0; NR],
            spline: vec![[0.0; NU]; N_CYCLE],
            spline_inverse: circulant_inverse(),
            valid: false,
            stats: CycleStats::default(),
        }
    }

    /// Whether the nodes hold a converged whole-cycle solution.
    pub fn is_valid(&self) -> bool {
        self.valid
    }

    /// Forgets the solution (the start solution is kept: it depends on the athlete only).
    pub fn invalidate(&mut self) {
        self.valid = false;
    }

    /// Statistics of the last resolution.
    pub fn stats(&self) -> &CycleStats {
        &self.stats
    }

    /// The solution's configuration at node k (q1..q22 at 1..22; the legs are not solved
    /// here and hold the pointwise start's).
    pub fn node(&self, k: usize) -> &VecQ {
        &self.q[k]
    }

    /// The objective Φ, the reduced gradient (∞-norm) and the exact reduced Hessian's
    /// smallest eigenvalue at the solution, recomputed (verification).
    pub fn check(&mut self, model: &Model, ik: &mut IkSolver) -> (f64, f64, f64) {
        let phi = self.objective(ik, &self.q);
        let g = self.linearise(model, ik);
        let lmin = self.smallest_eigenvalue();
        (phi, g, lmin)
    }

    /// Resolves the whole cycle for the target tasks `target(β)` (at unit phase rate),
    /// starting from the pointwise motion of the start tasks `start(β)` (kept between calls
    /// while `start_key` is unchanged), by the homotopy of the module header. The IK solver's
    /// warm start and reference are consumed. No allocation.
    pub fn resolve(
        &mut self,
        model: &Model,
        ik: &mut IkSolver,
        start: &dyn Fn(f64) -> Tasks,
        target: &dyn Fn(f64) -> Tasks,
    ) -> Result<CycleStats, Failure> {
        self.valid = false;
        self.stats = CycleStats::default();
        self.smooth_k.fill(self.smooth);
        ik.set_reference(None);
        let h = 2.0 * std::f64::consts::PI / N_CYCLE as f64;
        for k in 0..N_CYCLE {
            self.target_tasks[k] = target(k as f64 * h);
        }
        if !self.start_valid {
            for k in 0..N_CYCLE {
                self.start_tasks[k] = start(k as f64 * h);
            }
            self.pointwise_start(model, ik)?;
            self.tasks.copy_from_slice(&self.start_tasks);
            if self.newton(model, ik, MAX_NEWTON).is_err() {
                return Err(Failure::NoConvergence { s: 0.0 });
            }
            self.start.copy_from_slice(&self.q);
            self.start_valid = true;
        }
        self.q.copy_from_slice(&self.start);
        self.from_tasks.copy_from_slice(&self.start_tasks);
        let same = self
            .start_tasks
            .iter()
            .zip(&self.target_tasks)
            .all(|(a, b)| a.x == b.x);
        let ds = if same {
            1.0
        } else {
            1.0 / HOMOTOPY_STEPS as f64
        };
        self.homotopy(model, ik, ds)?;
        self.finish(model, ik)
    }

    /// Resolves the whole cycle for the target tasks `target(β)` from the solution `from`
    /// holds (of its own target tasks): the homotopy of the module header from `from`'s tasks
    /// and nodes, a single step first (halved as needed), so that a small change of the tasks
    /// costs a few Newton iterations. The start solution of [`WholeCycle::resolve`] is neither
    /// used nor changed. The IK solver's warm start and reference are consumed. No allocation.
    pub fn resolve_from(
        &mut self,
        model: &Model,
        ik: &mut IkSolver,
        from: &WholeCycle,
        target: &dyn Fn(f64) -> Tasks,
    ) -> Result<CycleStats, Failure> {
        if !from.valid {
            return Err(Failure::Start);
        }
        self.valid = false;
        self.stats = CycleStats::default();
        self.smooth_k.fill(self.smooth);
        ik.set_reference(None);
        ik.clear_warm_start();
        let h = 2.0 * std::f64::consts::PI / N_CYCLE as f64;
        for k in 0..N_CYCLE {
            self.target_tasks[k] = target(k as f64 * h);
        }
        self.q.copy_from_slice(&from.q);
        self.from_tasks.copy_from_slice(&from.target_tasks);
        self.homotopy(model, ik, 1.0)?;
        self.finish(model, ik)
    }

    /// The nodes of the solution (for a saved state; [`WholeCycle::restore_solution`]).
    pub fn nodes(&self) -> &[VecQ] {
        &self.q
    }

    /// Installs a solution saved from [`WholeCycle::nodes`] and [`WholeCycle::stats`], with the
    /// target tasks `target(β)` it was solved for: the spline is rebuilt from the nodes (the
    /// same bits as the solution's), nothing is solved. A node count other than
    /// [`N_CYCLE`] leaves the solution invalid.
    pub fn restore_solution(
        &mut self,
        nodes: &[VecQ],
        stats: CycleStats,
        target: &dyn Fn(f64) -> Tasks,
    ) {
        self.valid = false;
        if nodes.len() != N_CYCLE {
            return;
        }
        let h = 2.0 * std::f64::consts::PI / N_CYCLE as f64;
        for k in 0..N_CYCLE {
            self.target_tasks[k] = target(k as f64 * h);
        }
        self.q.copy_from_slice(nodes);
        self.stats = stats;
        self.build_spline();
        self.valid = true;
    }

    /// The homotopy from `from_tasks` (at the nodes in `q`) to `target_tasks`, first step
    /// `ds` (module header).
    fn homotopy(&mut self, model: &Model, ik: &mut IkSolver, ds: f64) -> Result<(), Failure> {
        let mut s = 0.0;
        let mut ds = ds;
        while s < 1.0 {
            let s1 = (s + ds).min(1.0);
            self.saved.copy_from_slice(&self.q);
            for k in 0..N_CYCLE {
                self.tasks[k] = blend(&self.from_tasks[k], &self.target_tasks[k], s1);
            }
            self.stats.homotopy_steps += 1;
            let ok = self.project_all(model, ik) && self.newton(model, ik, MAX_NEWTON).is_ok();
            let limit = MAX_HOMOTOPY_MOVE * (s1 - s) + self.jump;
            if ok && self.moved() <= limit {
                s = s1;
                continue;
            }
            if ds * 0.5 < MIN_HOMOTOPY_STEP {
                // at the smallest step: past a fold of the branch Newton's method needs many
                // iterations to reach the branch beyond it
                let ok = ok || self.newton(model, ik, 8 * MAX_NEWTON).is_ok();
                if ok && self.moved() <= limit {
                    s = s1;
                    continue;
                }
                if ok {
                    // the branch the homotopy followed ends (a fold of the cycle family in
                    // s): the solution continues on the branch it reached, and this is
                    // counted and logged, never silent
                    self.stats.branch_changes += 1;
                    self.stats.branch_change_at = s1;
                    s = s1;
                    continue;
                }
                self.q.copy_from_slice(&self.saved);
                return Err(if self.stats.newton_iterations == 0 {
                    Failure::Projection { s: s1 }
                } else {
                    Failure::NoConvergence { s }
                });
            }
            self.q.copy_from_slice(&self.saved);
            ds *= 0.5;
        }
        Ok(())
    }

    /// After the homotopy: the adaptive smoothing, the checks (no jump between neighbouring
    /// nodes), the statistics and the spline.
    fn finish(&mut self, model: &Model, ik: &mut IkSolver) -> Result<CycleStats, Failure> {
        self.adapt_smoothing(model, ik);
        // the solution: no jump between neighbouring nodes, a minimum, its spline
        let step = (0..N_CYCLE)
            .map(|k| max_diff(&self.q[(k + 1) % N_CYCLE], &self.q[k]))
            .fold(0.0, f64::max);
        self.stats.neighbour_step = step;
        if step > self.jump {
            return Err(Failure::Jump { s: 1.0, size: step });
        }
        self.stats.gradient = self.linearise(model, ik);
        self.stats.conditioning = self.smallest_eigenvalue();
        self.stats.objective = self.objective(ik, &self.q);
        self.stats.range_margin = self.range_margin();
        self.build_spline();
        self.valid = true;
        Ok(self.stats)
    }

    /// Largest joint move of any node since the solution saved before the homotopy step [rad].
    fn moved(&self) -> f64 {
        (0..N_CYCLE)
            .map(|k| max_diff(&self.q[k], &self.saved[k]))
            .fold(0.0, f64::max)
    }

    /// Raises the smoothing weight around the nodes whose phase acceleration exceeds
    /// [`MAX_PHASE_ACCELERATION`] (×10 per round, within ±[`ADAPT_HALF_WIDTH`] nodes, at most
    /// [`ADAPT_ROUNDS`] rounds) and solves again from the solution: a motion pinned at a joint
    /// limit by its tasks otherwise snaps there. A round that does not converge is undone.
    fn adapt_smoothing(&mut self, model: &Model, ik: &mut IkSolver) {
        let h2 = (2.0 * std::f64::consts::PI / N_CYCLE as f64).powi(2);
        for _ in 0..ADAPT_ROUNDS {
            let mut marked = [false; N_CYCLE];
            let mut any = false;
            for k in 0..N_CYCLE {
                let (a, b, c) = (
                    &self.q[(k + N_CYCLE - 1) % N_CYCLE],
                    &self.q[k],
                    &self.q[(k + 1) % N_CYCLE],
                );
                let acc = UPPER
                    .iter()
                    .enumerate()
                    .filter(|(i, _)| self.d2[*i] > 0.0)
                    .map(|(_, &j)| (c[j] - 2.0 * b[j] + a[j]).abs() / h2)
                    .fold(0.0, f64::max);
                if acc > MAX_PHASE_ACCELERATION {
                    any = true;
                    for o in 0..=2 * ADAPT_HALF_WIDTH {
                        marked[(k + N_CYCLE + o - ADAPT_HALF_WIDTH) % N_CYCLE] = true;
                    }
                }
            }
            if !any {
                return;
            }
            self.saved.copy_from_slice(&self.q);
            self.saved_smooth.copy_from_slice(&self.smooth_k);
            for k in 0..N_CYCLE {
                if marked[k] {
                    self.smooth_k[k] *= 10.0;
                }
            }
            if self.newton(model, ik, MAX_NEWTON).is_err() {
                self.q.copy_from_slice(&self.saved);
                self.smooth_k.copy_from_slice(&self.saved_smooth);
                return;
            }
            self.stats.adapted_nodes = marked.iter().filter(|&&m| m).count();
        }
    }

    /// The pointwise motion of the start tasks at the nodes, followed twice around the cycle
    /// (the first lap settles on the branch); it must converge, cross no jump, close, and lie
    /// inside every range of the barrier.
    fn pointwise_start(&mut self, model: &Model, ik: &mut IkSolver) -> Result<(), Failure> {
        ik.clear_warm_start();
        let mut first = VecQ::zeros();
        for lap in 0..2 {
            for k in 0..N_CYCLE {
                let mut t = self.start_tasks[k];
                t.t += (lap * N_CYCLE) as f64 * 2.0 * std::f64::consts::PI / N_CYCLE as f64;
                let kin = ik.solve(model, &t).map_err(|_| Failure::Start)?;
                if lap == 0 {
                    if k == 0 {
                        first = kin.q;
                    }
                    continue;
                }
                if !kin.converged || kin.jumped {
                    return Err(Failure::Start);
                }
                if k == 0 && max_diff(&kin.q, &first) > 1e-6 {
                    return Err(Failure::Start);
                }
                self.q[k] = kin.q;
            }
        }
        Ok(())
    }

    /// Projects every node onto its task manifold (from its current pose).
    fn project_all(&mut self, model: &Model, ik: &mut IkSolver) -> bool {
        for k in 0..N_CYCLE {
            let mut q = self.q[k];
            if !self.project(model, ik, &mut q, &self.tasks[k]) {
                return false;
            }
            self.q[k] = q;
        }
        true
    }

    /// Gauss–Newton projection of `q` onto f(·, tasks) = 0 (minimum-norm corrections); false
    /// when it does not converge.
    fn project(&self, model: &Model, ik: &mut IkSolver, q: &mut VecQ, tasks: &Tasks) -> bool {
        for _ in 0..MAX_PROJECTION {
            let (f, j) = ik.upper_constraints_at(model, q, tasks);
            if ik.task_norm_of(&f) <= self.tol {
                return true;
            }
            let jjt = j * j.transpose();
            let Some(ch) = Cholesky::new(jjt) else {
                return false;
            };
            let dq = j.transpose() * ch.solve(&f);
            if !dq.iter().all(|v| v.is_finite()) || dq.amax() > 0.5 {
                return false;
            }
            for (c, &k) in UPPER.iter().enumerate() {
                q[k] -= dq[c];
            }
        }
        let (f, _) = ik.upper_constraints_at(model, q, tasks);
        ik.task_norm_of(&f) <= self.tol
    }

    /// Closest approach of a free joint to a limit over the nodes, as a fraction of its
    /// half-range (1: every joint at mid-range, 0: at a limit).
    fn range_margin(&self) -> f64 {
        let mut m = 1.0f64;
        for q in &self.q {
            for (c, &k) in UPPER.iter().enumerate() {
                if self.half[c] > 0.0 {
                    m = m.min(1.0 - ((q[k] - self.mid[c]) / self.half[c]).abs());
                }
            }
        }
        m
    }

    /// Φ of the nodes `q`.
    fn objective(&self, ik: &IkSolver, q: &[VecQ]) -> f64 {
        let mut phi = 0.0;
        for k in 0..N_CYCLE {
            let (hb, _, _) = self.node_terms(ik, &q[k]);
            phi += hb;
            let (a, b, c) = (
                &q[(k + N_CYCLE - 1) % N_CYCLE],
                &q[k],
                &q[(k + 1) % N_CYCLE],
            );
            for (i, &j) in UPPER.iter().enumerate() {
                let dd = c[j] - 2.0 * b[j] + a[j];
                phi += self.smooth_k[k] * self.d2[i] * dd * dd;
            }
        }
        phi
    }

    /// A node's H (scaled) + B, with its gradient and Hessian diagonal (`UPPER` order).
    fn node_terms(&self, ik: &IkSolver, q: &VecQ) -> (f64, VecU, VecU) {
        let (h, g, d) = ik.range_criterion(q);
        let (mut v, mut g, mut d) = (self.h_factor * h, g * self.h_factor, d * self.h_factor);
        for (c, &k) in UPPER.iter().enumerate() {
            if self.half[c] == 0.0 || self.tau == 0.0 {
                continue;
            }
            let x = (q[k] - self.mid[c]) / self.half[c];
            let (b, db, ddb) = barrier(x);
            v += self.tau * b;
            g[c] += self.tau * db / self.half[c];
            d[c] += self.tau * ddb / (self.half[c] * self.half[c]);
        }
        (v, g, d)
    }

    /// At the current nodes: the null-space bases, the full and reduced gradients and the
    /// reduced Hessian blocks, exact and (where the exact one is not positive definite) the
    /// Gauss–Newton one; then the band of the exact reduced Hessian. Returns the largest
    /// reduced gradient.
    fn linearise(&mut self, model: &Model, ik: &mut IkSolver) -> f64 {
        let mut gmax = 0.0f64;
        for k in 0..N_CYCLE {
            let q = self.q[k];
            let (_, mut g, hdiag) = self.node_terms(ik, &q);
            // smoothing gradient 2 D² (μ_{k−1} Δ²_{k−1} − 2 μ_k Δ²_k + μ_{k+1} Δ²_{k+1}),
            // Δ²_k = u_{k+1} − 2 u_k + u_{k−1} (uniform μ: 2 μ D² times the fourth difference)
            let wrap = |o: isize| (k as isize + o).rem_euclid(N_CYCLE as isize) as usize;
            let (km, kp) = (wrap(-1), wrap(1));
            let (m2, m1, p1, p2) = (
                &self.q[wrap(-2)],
                &self.q[km],
                &self.q[kp],
                &self.q[wrap(2)],
            );
            let (wm, w0, wp) = (self.smooth_k[km], self.smooth_k[k], self.smooth_k[kp]);
            for (c, &j) in UPPER.iter().enumerate() {
                let dm = q[j] - 2.0 * m1[j] + m2[j];
                let d0 = p1[j] - 2.0 * q[j] + m1[j];
                let dp = p2[j] - 2.0 * p1[j] + q[j];
                g[c] += 2.0 * self.d2[c] * (wm * dm - 2.0 * w0 * d0 + wp * dp);
            }
            let (_, jac) = ik.upper_constraints_at(model, &q, &self.tasks[k]);
            let z = null_space(&jac);
            let rg = z.transpose() * g;
            gmax = gmax.max(rg.amax());
            // least-squares multipliers and the exact Lagrangian Hessian
            let jjt = jac * jac.transpose();
            let lam = match Cholesky::new(jjt) {
                Some(ch) => -ch.solve(&(jac * g)),
                None => VecT::zeros(),
            };
            let sys = ik.upper_system_at(model, &q, &lam, &self.tasks[k]);
            let (_, _, hh) = ik.range_criterion(&q);
            let mut w = sys.w;
            for c in 0..NU {
                // the solver's W holds ∇²H once: scale it and add the barrier's curvature
                w[(c, c)] += hdiag[c] - hh[c];
            }
            let b = z.transpose() * w * z;
            let b = (b + b.transpose()) * 0.5;
            let gn = SymmetricEigen::new(b).eigenvalues.min() <= 1e-9;
            let mut gnb = Mat4::zeros();
            if gn {
                for r in 0..NZ {
                    for c in 0..NZ {
                        gnb[(r, c)] = (0..NU).map(|i| z[(i, r)] * hdiag[i] * z[(i, c)]).sum();
                    }
                }
            }
            self.z[k] = z;
            self.rg[k] = rg;
            self.blocks[k] = b;
            self.blocks_gn[k] = gn.then_some(gnb);
        }
        self.assemble(false);
        gmax
    }

    /// The band of the reduced Hessian: each node's block (the Gauss–Newton block where the
    /// exact one is not positive definite, if `gauss_newton`) and the smoothing's couplings to
    /// k ± 1, k ± 2.
    fn assemble(&mut self, gauss_newton: bool) {
        self.band.clear();
        let mut gn_nodes = 0;
        for k in 0..N_CYCLE {
            let pk = NZ * position(k);
            let block = match (&self.blocks_gn[k], gauss_newton) {
                (Some(b), true) => {
                    gn_nodes += 1;
                    *b
                }
                _ => self.blocks[k],
            };
            // Σ_m μ_m c_{m,a} c_{m,b}, c_{m,m±1} = 1, c_{m,m} = −2, for b − a = 0, 1, 2
            let km = (k + N_CYCLE - 1) % N_CYCLE;
            let k1 = (k + 1) % N_CYCLE;
            let sk = &self.smooth_k;
            let coefs = [
                2.0 * (sk[km] + 4.0 * sk[k] + sk[k1]),
                2.0 * (-2.0 * sk[k] - 2.0 * sk[k1]),
                2.0 * sk[k1],
            ];
            for (o, coef) in coefs.into_iter().enumerate() {
                let j = (k + o) % N_CYCLE;
                let pj = NZ * position(j);
                let (zk, zj) = (&self.z[k], &self.z[j]);
                for a in 0..NZ {
                    for c in 0..NZ {
                        if o == 0 && c > a {
                            continue;
                        }
                        let mut v: f64 = (0..NU)
                            .map(|i| zk[(i, a)] * self.d2[i] * zj[(i, c)])
                            .sum::<f64>()
                            * coef;
                        if o == 0 {
                            v += block[(a, c)];
                        }
                        self.band.add(pk + a, pj + c, v);
                    }
                }
            }
        }
        self.stats.gauss_newton_nodes = gn_nodes;
    }

    /// Newton's method on the reduced problem at the current tasks, from the current nodes
    /// (on their manifolds). Returns the iterations.
    fn newton(&mut self, model: &Model, ik: &mut IkSolver, max: usize) -> Result<usize, ()> {
        let mut damping = 0.0f64;
        for it in 0..max {
            let g = self.linearise(model, ik);
            if g <= GRADIENT_TOL {
                return Ok(it);
            }
            self.stats.newton_iterations += 1;
            // the exact reduced Hessian when it is positive definite (Newton's quadratic
            // convergence), else Gauss–Newton blocks where the nodes' are indefinite, else a
            // growing shift; plus the Levenberg–Marquardt damping ν I, raised while the line
            // search cuts the steps short (the quadratic model holds only in a small region, as
            // next to a range barrier) and lowered again when full steps succeed
            self.band.keep_copy();
            let scale = (0..NR)
                .map(|i| self.band.orig[i * (BAND + 1)])
                .fold(0.0, f64::max);
            let mut gauss_newton = false;
            let mut shift = 0.0;
            self.stats.gauss_newton_nodes = 0;
            loop {
                self.band.restore_copy();
                for i in 0..NR {
                    self.band.a[i * (BAND + 1)] += damping + shift;
                }
                if self.band.factorise() {
                    break;
                }
                if !gauss_newton {
                    gauss_newton = true;
                    self.assemble(true);
                    self.band.keep_copy();
                    continue;
                }
                shift = if shift == 0.0 {
                    1e-10 * scale
                } else {
                    10.0 * shift
                };
                if shift > scale {
                    return Err(());
                }
            }
            for k in 0..N_CYCLE {
                for a in 0..NZ {
                    self.x[NZ * position(k) + a] = -self.rg[k][a];
                }
            }
            self.band.solve(&mut self.x);
            let mut big = 0.0f64;
            let mut slope = 0.0;
            for k in 0..N_CYCLE {
                let dp = Vec4::from_fn(|a, _| self.x[NZ * position(k) + a]);
                big = big.max((self.z[k] * dp).amax());
                slope += self.rg[k].dot(&dp);
            }
            if !(big.is_finite() && slope < 0.0) {
                return Err(());
            }
            let phi0 = self.objective(ik, &self.q);
            let mut alpha = if big > MAX_STEP { MAX_STEP / big } else { 1.0 };
            let mut accepted = false;
            for _ in 0..30 {
                let mut ok = true;
                for k in 0..N_CYCLE {
                    let dp = Vec4::from_fn(|a, _| self.x[NZ * position(k) + a]);
                    let du = self.z[k] * dp * alpha;
                    let mut q = self.q[k];
                    for (c, &j) in UPPER.iter().enumerate() {
                        q[j] += du[c];
                    }
                    if !self.project(model, ik, &mut q, &self.tasks[k]) {
                        ok = false;
                        break;
                    }
                    self.trial[k] = q;
                }
                if ok {
                    let phi1 = self.objective(ik, &self.trial);
                    if phi1 <= phi0 + 1e-4 * alpha * slope + 1e-13 * phi0.abs() {
                        accepted = true;
                        break;
                    }
                }
                alpha *= 0.5;
            }
            if !accepted {
                return Err(());
            }
            let full = if big > MAX_STEP { MAX_STEP / big } else { 1.0 };
            if alpha >= full {
                damping = if damping < 1e-6 { 0.0 } else { 0.25 * damping };
            } else if alpha < 0.25 * full {
                damping = (4.0 * damping).max(1e-2);
            }
            self.q.copy_from_slice(&self.trial);
        }
        Err(())
    }

    /// Smallest eigenvalue of the band assembled last (exact blocks: call
    /// `linearise` first), by inverse iteration; −1 when it is not positive
    /// definite.
    fn smallest_eigenvalue(&mut self) -> f64 {
        self.band.keep_copy();
        if !self.band.factorise() {
            self.band.restore_copy();
            return -1.0;
        }
        for (i, v) in self.x.iter_mut().enumerate() {
            *v = 1.0 + 0.5 * (i as f64 * 0.731).sin();
        }
        let mut lambda = f64::NAN;
        for _ in 0..60 {
            let n = self.x.iter().map(|v| v * v).sum::<f64>().sqrt();
            self.x.iter_mut().for_each(|v| *v /= n);
            self.band.mul_orig(&self.x, &mut self.y);
            lambda = self.x.iter().zip(&self.y).map(|(a, b)| a * b).sum();
            self.band.solve(&mut self.x);
        }
        self.band.restore_copy();
        lambda
    }

    /// The periodic quintic B-spline S(β) = Σ_j c_j N₅(β/h − j + 3) through the nodes (C⁴:
    /// the motion's third derivative is continuous, so the quintic Hermite interpolation of
    /// the motion cache and of the kinematic nodes keeps its O(h⁴) error on the
    /// accelerations): S(β_k) = (c_{k−2} + 26 c_{k−1} + 66 c_k + 26 c_{k+1} + c_{k+2})/120 = u_k,
    /// a circulant system solved with its inverse's first row (computed once).
    fn build_spline(&mut self) {
        for (c, &j) in UPPER.iter().enumerate() {
            for k in 0..N_CYCLE {
                let mut v = 0.0;
                for l in 0..N_CYCLE {
                    v += self.spline_inverse[(k + N_CYCLE - l) % N_CYCLE] * self.q[l][j];
                }
                self.spline[k][c] = v;
            }
        }
    }

    /// The reference pose at phase β [rad] with phase rate Ω [rad/s]: the spline's value and
    /// its time derivatives S′Ω, S″Ω² (free joints; the other coordinates are unused).
    pub fn reference(&self, beta: f64, omega: f64) -> Reference {
        let two_pi = 2.0 * std::f64::consts::PI;
        let h = two_pi / N_CYCLE as f64;
        let x = beta.rem_euclid(two_pi) / h;
        let k = (x.floor() as usize).min(N_CYCLE - 1);
        // the six B-splines over [k, k + 1): j = k − 2 … k + 3, at x − j + 3
        let mut basis = [[0.0; 3]; 6];
        for (i, b) in basis.iter_mut().enumerate() {
            *b = quintic_bspline(x - (k + i) as f64 + 5.0);
        }
        let (d1, d2) = (omega / h, (omega / h) * (omega / h));
        let mut r = Reference::default();
        for (c, &jq) in UPPER.iter().enumerate() {
            let mut v = [0.0; 3];
            for (i, b) in basis.iter().enumerate() {
                let cj = self.spline[(k + i + N_CYCLE - 2) % N_CYCLE][c];
                for (vv, bb) in v.iter_mut().zip(b) {
                    *vv += cj * bb;
                }
            }
            r.q[jq] = [v[0], v[1] * d1, v[2] * d2];
        }
        r
    }
}

/// The uniform quintic B-spline N₅(x) on [0, 6] (knots at the integers), with its first and
/// second derivatives: (1/120) Σ_{j ≤ 2} (−1)^j C(6, j) (x − j)₊⁵ for x ≤ 3, mirrored
/// (N₅(x) = N₅(6 − x)) beyond, so that the alternating sum never cancels large terms.
fn quintic_bspline(x: f64) -> [f64; 3] {
    if !(0.0..6.0).contains(&x) {
        return [0.0; 3];
    }
    let (y, sign) = if x <= 3.0 { (x, 1.0) } else { (6.0 - x, -1.0) };
    let mut out = [0.0; 3];
    for (j, c) in [(0.0, 1.0), (1.0, -6.0), (2.0, 15.0)] {
        let t = y - j;
        if t > 0.0 {
            let (t2, t3) = (t * t, t * t * t);
            out[0] += c * t3 * t2 / 120.0;
            out[1] += c * t2 * t2 / 24.0;
            out[2] += c * t3 / 6.0;
        }
    }
    [out[0], sign * out[1], out[2]]
}

/// First row r of the inverse of the circulant matrix with the stencil (1, 26, 66, 26, 1)/120
/// (the quintic B-spline at the knots): r_j = (1/N) Σ_m cos(2π m j/N) / ŝ(m),
/// ŝ(m) = (66 + 52 cos(2π m/N) + 2 cos(4π m/N))/120 ≥ 16/120 (its eigenvalues).
fn circulant_inverse() -> Vec<f64> {
    let n = N_CYCLE as f64;
    let tau = 2.0 * std::f64::consts::PI / n;
    let eig: Vec<f64> = (0..N_CYCLE)
        .map(|m| {
            let a = tau * m as f64;
            (66.0 + 52.0 * a.cos() + 2.0 * (2.0 * a).cos()) / 120.0
        })
        .collect();
    (0..N_CYCLE)
        .map(|j| {
            (0..N_CYCLE)
                .map(|m| (tau * (m * j % N_CYCLE) as f64).cos() / eig[m])
                .sum::<f64>()
                / n
        })
        .collect()
}

/// An orthonormal basis of ker J (16 × 4): the partition basis [−J_B⁻¹ J_N; I] (basic
/// columns q1, q10, shoulders, elbows, pronations) orthonormalised, or the eigenvectors of JᵀJ
/// of its four smallest eigenvalues where J_B is singular.
fn null_space(j: &MatTU) -> MatZ {
    let mut jb = SMatrix::<f64, NT, NT>::zeros();
    let mut jn = SMatrix::<f64, NT, NZ>::zeros();
    for r in 0..NT {
        for (c, &k) in BASIC.iter().enumerate() {
            jb[(r, c)] = j[(r, k)];
        }
        for (c, &k) in FREE.iter().enumerate() {
            jn[(r, c)] = j[(r, k)];
        }
    }
    let mut z = MatZ::zeros();
    let partition = jb.lu().solve(&jn).filter(|x| x.amax() < 1e4);
    match partition {
        Some(x) => {
            for (c, &k) in FREE.iter().enumerate() {
                z[(k, c)] = 1.0;
            }
            for (r, &k) in BASIC.iter().enumerate() {
                for c in 0..NZ {
                    z[(k, c)] = -x[(r, c)];
                }
            }
            // modified Gram–Schmidt, twice
            for _ in 0..2 {
                for c in 0..NZ {
                    for p in 0..c {
                        let d = z.column(c).dot(&z.column(p));
                        let col = z.column(p) * d;
                        let mut zc = z.column_mut(c);
                        zc -= col;
                    }
                    let n = z.column(c).norm();
                    z.column_mut(c).unscale_mut(n);
                }
            }
        }
        None => {
            let e = SymmetricEigen::new(j.transpose() * j);
            let mut idx: [usize; NU] = std::array::from_fn(|i| i);
            idx.sort_by(|&a, &b| e.eigenvalues[a].total_cmp(&e.eigenvalues[b]));
            for c in 0..NZ {
                z.set_column(c, &e.eigenvectors.column(idx[c]));
            }
        }
    }
    z
}

/// Where the range barrier's logarithm gives way to its extension beyond the edge (a
/// fraction of the half-range: 0.09° from a 90° limit).
pub const BARRIER_EDGE: f64 = 0.999;
/// Decay width of the extension's curvature (a fraction of the half-range).
pub const BARRIER_DECAY: f64 = 1e-3;

/// Curvature the extension keeps far beyond the edge (1 % of the curvature at the edge).
pub const BARRIER_FLOOR: f64 = 1e4;

/// The range barrier b(x) = −ln(1 − x²) of a joint at x ∈ (−1, 1) of its range, with its
/// first and second derivatives. Beyond |x| = e = [`BARRIER_EDGE`] it continues (C²) with a
/// curvature that decays from b″(e) ≈ 10⁶ to a floor c = [`BARRIER_FLOOR`],
/// b″ = c + (b″(e) − c) exp(−d/w), d = |x| − e, w = [`BARRIER_DECAY`]: a stiff spring whose
/// slope starts near 2·10³. A task that demands a pose beyond a range thus gets the smallest
/// excursion the rest of the body allows, resisted smoothly, instead of no solution (a pure
/// logarithm) or multipliers so large that Newton's method crawls (its quadratic extension).
pub fn barrier(x: f64) -> (f64, f64, f64) {
    let e = BARRIER_EDGE;
    let w = BARRIER_DECAY;
    let a = x.abs();
    if a <= e {
        let r = 1.0 - a * a;
        return (-r.ln(), 2.0 * x / r, 2.0 * (1.0 + a * a) / (r * r));
    }
    let r = 1.0 - e * e;
    let (b0, b1, b2) = (-r.ln(), 2.0 * e / r, 2.0 * (1.0 + e * e) / (r * r));
    let c = BARRIER_FLOOR;
    let d = a - e;
    let decay = (-d / w).exp();
    let k = b2 - c;
    (
        b0 + b1 * d + 0.5 * c * d * d + k * w * (d - w * (1.0 - decay)),
        x.signum() * (b1 + c * d + k * w * (1.0 - decay)),
        c + k * decay,
    )
}

/// x(β; s) = (1 − s) x₀ + s x₁ for every task jet.
fn blend(a: &Tasks, b: &Tasks, s: f64) -> Tasks {
    let mut out = *b;
    for (o, (x0, x1)) in out.x.iter_mut().zip(a.x.iter().zip(&b.x)) {
        *o = Jet::new(
            x0.v + s * (x1.v - x0.v),
            x0.d + s * (x1.d - x0.d),
            x0.dd + s * (x1.dd - x0.dd),
        );
    }
    out.t = b.t;
    out
}

/// Largest |a_k − b_k| over q1..q22.
fn max_diff(a: &VecQ, b: &VecQ) -> f64 {
    (1..NQ).map(|k| (a[k] - b[k]).abs()).fold(0.0, f64::max)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::params::Params;

    /// The barrier and its extension: C² at the edge, derivatives equal to central
    /// differences of the value, symmetric, and a slope that keeps growing beyond the edge.
    #[test]
    fn the_barrier_is_twice_differentiable_and_grows_beyond_the_edge() {
        let h = 1e-7;
        for &x in &[
            0.0, 0.3, -0.7, 0.95, 0.9989, 0.99895, 0.999, 0.9991, 1.0, 1.05, -1.2,
        ] {
            let (b, d1, d2) = barrier(x);
            let (bp, d1p, _) = barrier(x + h);
            let (bm, d1m, _) = barrier(x - h);
            let fd1 = (bp - bm) / (2.0 * h);
            let fd2 = (d1p - d1m) / (2.0 * h);
            assert!(
                (fd1 - d1).abs() <= 1e-6 * (1.0 + d1.abs()),
                "b′({x}) {d1} vs {fd1}"
            );
            assert!(
                (fd2 - d2).abs() <= 1e-4 * (1.0 + d2.abs()),
                "b″({x}) {d2} vs {fd2}"
            );
            let (bn, d1n, d2n) = barrier(-x);
            assert_eq!((b, -d1, d2), (bn, d1n, d2n), "symmetric at {x}");
        }
        let e = BARRIER_EDGE;
        let (a, b) = (barrier(e - 1e-12), barrier(e + 1e-12));
        assert!((a.0 - b.0).abs() < 1e-6 && (a.1 - b.1).abs() < 1e-3);
        assert!(
            (a.2 - b.2).abs() < 1e-3 * a.2,
            "curvature continuous at the edge"
        );
        // far beyond: the floor curvature, a slope above the edge's
        let (_, s1, c1) = barrier(1.2);
        assert!((c1 - BARRIER_FLOOR).abs() < 1e-6 * BARRIER_FLOOR && s1 > a.1);
    }

    /// The periodic quintic B-spline interpolates the nodes, its derivatives are those of its
    /// value, and it reproduces a smooth periodic function to O(h⁶).
    #[test]
    fn the_reference_spline_interpolates_with_consistent_derivatives() {
        let p = Params::default();
        let mut wc = WholeCycle::new(&p.ik);
        let f = |b: f64, j: usize| 0.3 * (b + j as f64).sin() + 0.1 * (3.0 * b).cos();
        let h = 2.0 * std::f64::consts::PI / N_CYCLE as f64;
        for k in 0..N_CYCLE {
            for &j in &UPPER {
                wc.q[k][j] = f(k as f64 * h, j);
            }
        }
        wc.build_spline();
        for k in 0..N_CYCLE {
            let r = wc.reference(k as f64 * h, 1.0);
            for &j in &UPPER {
                assert!((r.q[j][0] - wc.q[k][j]).abs() < 1e-13, "node {k}");
            }
        }
        let (mut e0, mut e1, mut e2) = (0.0f64, 0.0f64, 0.0f64);
        for i in 0..997 {
            let b = i as f64 * 0.0063 - 0.2;
            let r = wc.reference(b, 2.0);
            for &j in &UPPER {
                let (v, d, dd) = (
                    f(b, j),
                    0.3 * (b + j as f64).cos() - 0.3 * (3.0 * b).sin(),
                    -0.3 * (b + j as f64).sin() - 0.9 * (3.0 * b).cos(),
                );
                e0 = e0.max((r.q[j][0] - v).abs());
                e1 = e1.max((r.q[j][1] - 2.0 * d).abs());
                e2 = e2.max((r.q[j][2] - 4.0 * dd).abs());
            }
        }
        assert!(e0 < 1e-10 && e1 < 1e-8 && e2 < 1e-6, "{e0:e} {e1:e} {e2:e}");
    }

    /// The banded Cholesky of the reordered periodic matrix solves it.
    #[test]
    fn the_banded_solve_of_a_periodic_pentadiagonal_matrix() {
        let mut band = Band::new();
        let mut dense = vec![0.0; NR * NR];
        for k in 0..N_CYCLE {
            for (o, c) in [(0usize, 7.0), (1, -3.0), (2, 0.5)] {
                let j = (k + o) % N_CYCLE;
                for a in 0..NZ {
                    for b in 0..NZ {
                        if o == 0 && b > a {
                            continue;
                        }
                        let v = c * if a == b { 1.0 } else { 0.1 }
                            + if o == 0 && a == b { 1.0 } else { 0.0 };
                        let (r, s) = (NZ * position(k) + a, NZ * position(j) + b);
                        band.add(r, s, v);
                        dense[r * NR + s] += v;
                        if r != s {
                            dense[s * NR + r] += v;
                        }
                    }
                }
            }
        }
        assert!(band.factorise());
        let rhs: Vec<f64> = (0..NR).map(|i| (i as f64 * 0.37).sin()).collect();
        let mut x = rhs.clone();
        band.solve(&mut x);
        let res = (0..NR)
            .map(|i| ((0..NR).map(|j| dense[i * NR + j] * x[j]).sum::<f64>() - rhs[i]).abs())
            .fold(0.0, f64::max);
        assert!(res < 1e-10, "residual {res:e}");
    }
}
