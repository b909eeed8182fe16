//! A small dense quadratic program with a diagonal Hessian, solved exactly by the dual
//! active-set method of Goldfarb & Idnani (1983), without allocation after construction.
//!
//! Problem (P), n unknowns x, m_e equalities, m_i inequalities:
//!   min ½ xᵀ G x + cᵀ x,   G = diag(g) ≻ 0,
//!   a_kᵀ x = b_k (k < m_e),   a_kᵀ x ≤ b_k (m_e ≤ k < m_e + m_i).
//!
//! The dual method starts from the equality-constrained minimum (dual feasible: the free
//! multipliers of the equalities) and adds one violated inequality p at a time, keeping
//! stationarity G x + c + N μ = 0 over the active normals N. Along the added multiplier
//! μ_p = t the primal and dual directions are
//!   z = H a_p,   r = M⁻¹ Nᵀ G⁻¹ a_p,   M = Nᵀ G⁻¹ N,   H = G⁻¹ − G⁻¹ N M⁻¹ Nᵀ G⁻¹,
//! x(t) = x − t z, μ_A(t) = μ_A − t r. The full step t₂ = v_p / (a_pᵀ z) (v_p = a_pᵀx − b_p the
//! violation) makes p active; the partial step t₁ = min_{r_j > 0} μ_j / r_j drops the active
//! inequality whose multiplier reaches zero first. When neither exists (z = 0 and no r_j > 0)
//! the problem is infeasible. M is refactorised (Cholesky) after every change of the active
//! set: n is at most a few dozen.
//!
//! **Warm start and the final solve.** The optimum of a strictly convex QP is unique, and it is
//! the solution of the equality-constrained problem on its active set A:
//!   μ_A = M_A⁻¹ (N_Aᵀ x₀ − b_A),   x = x₀ − G⁻¹ N_A μ_A,   x₀ = −G⁻¹ c,
//! with μ_k ≥ 0 on the active inequalities and a_kᵀ x ≤ b_k on the others (the KKT conditions,
//! sufficient for a convex problem). Every optimal solve ends with this solve on its active set
//! in a canonical order (equalities, then inequalities by index), so the answer does not depend
//! on the path that found A. A solve first tries the active set of the previous optimal solve
//! (`hint`): when the KKT conditions hold there, that is the optimum in one factorisation,
//! bit-identical to what the dual iteration would give; otherwise the dual iteration runs from
//! the start. In a time series of contact problems the active set changes rarely, so most
//! solves take the first path.
//!
//! **Least violation** (`solve_least_violation`): when (P) is infeasible the inequalities are
//! made elastic, a_kᵀx − s_k ≤ b_k, s_k ≥ 0, and
//!   min ½ xᵀGx + cᵀx + Σ (ρ s_k + ½ ε s_k²)
//! is solved by the same method (always feasible: x from the equalities, s large). For ρ above
//! the largest multiplier of a feasible problem the penalty is exact; otherwise the solution
//! minimises the weighted ℓ₁ violation Σ s_k first and the objective second. The violation
//! reported is max_k s_k.

/// Capacity in unknowns (the elastic problem of the contact model has 11 + 19).
pub const N_MAX: usize = 32;
/// Capacity in constraints (6 + 2 × 19 in the elastic contact problem).
pub const M_MAX: usize = 48;

/// Outcome of a solve.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum QpStatus {
    /// Optimal: every constraint holds.
    Optimal,
    /// No point satisfies every constraint.
    Infeasible,
    /// The equalities are linearly dependent or the iteration limit was reached.
    Failed,
}

/// Problem data, solution and workspace (fixed capacity, allocated once: no allocation in a
/// solve).
#[derive(Debug, Clone)]
pub struct DiagQp {
    /// Number of unknowns.
    pub n: usize,
    /// Number of equalities (the first rows of `a`).
    pub me: usize,
    /// Number of inequalities (the rows after the equalities).
    pub mi: usize,
    /// Diagonal of G (> 0).
    pub g: [f64; N_MAX],
    /// Linear term c.
    pub c: [f64; N_MAX],
    /// Constraint rows a_k (boxed: the workspace stays small on the stack, also when cloned).
    pub a: Box<[[f64; N_MAX]; M_MAX]>,
    /// Right-hand sides b_k.
    pub b: [f64; M_MAX],
    /// Solution.
    pub x: [f64; N_MAX],
    /// Multipliers of every constraint at the solution (0 for inactive inequalities; ≥ 0 for
    /// the active ones; free sign for the equalities).
    pub multiplier: [f64; M_MAX],
    /// Iterations (active-set changes) of the last solve.
    pub iterations: usize,
    /// Whether a solve tries the previous active set first and ends with the canonical final
    /// solve (module header). Off for problems whose x₀ = −G⁻¹c is far from the optimum (the
    /// elastic problem, with its tiny curvature on the slacks), where the final solve from x₀
    /// would cancel many digits; the dual iterate is then the answer.
    pub warm_start: bool,
    // ---- workspace
    active: [usize; N_MAX],
    mu: [f64; N_MAX],
    q: usize,
    chol: Box<[[f64; N_MAX]; N_MAX]>,
    tmp: [f64; N_MAX],
    w: [f64; N_MAX],
    z: [f64; N_MAX],
    r: [f64; N_MAX],
    skip: [bool; M_MAX],
    /// Row norms |a_k| of the inequalities of the current solve.
    norm: [f64; M_MAX],
    /// Active inequalities of the last optimal solve, ascending (the warm start).
    hint: [usize; N_MAX],
    hint_len: usize,
    /// Whether the last solve ended on the warm-start path.
    warm_hit: bool,
}

impl Default for DiagQp {
    fn default() -> Self {
        Self::new()
    }
}

/// Relative tolerance of the feasibility test and of the rank test on z.
const EPS: f64 = 1e-12;
/// Relative size of a_pᵀ H a_p = |z|²_G against a_pᵀ G⁻¹ a_p = |w|²_G below which a_p counts as
/// dependent on the active normals (|z| ≤ 1e-5 |w|); it exceeds the Cholesky pivot test of
/// `factorize` (1e-12), so that an added constraint always keeps M positive definite.
const RANK_EPS: f64 = 1e-10;
/// Violation (relative to the problem's scale and the row norm) of a dependent constraint that
/// is accepted as rounding at a degenerate vertex.
const DEGENERATE_TOL: f64 = 1e-9;
/// Largest number of active-set changes per solve.
const MAX_ITERATIONS: usize = 200;

impl DiagQp {
    /// An empty problem.
    pub fn new() -> Self {
        Self {
            n: 0,
            me: 0,
            mi: 0,
            g: [1.0; N_MAX],
            c: [0.0; N_MAX],
            a: Box::new([[0.0; N_MAX]; M_MAX]),
            b: [0.0; M_MAX],
            x: [0.0; N_MAX],
            multiplier: [0.0; M_MAX],
            iterations: 0,
            warm_start: true,
            active: [0; N_MAX],
            mu: [0.0; N_MAX],
            q: 0,
            chol: Box::new([[0.0; N_MAX]; N_MAX]),
            tmp: [0.0; N_MAX],
            w: [0.0; N_MAX],
            z: [0.0; N_MAX],
            r: [0.0; N_MAX],
            skip: [false; M_MAX],
            norm: [0.0; M_MAX],
            hint: [0; N_MAX],
            hint_len: 0,
            warm_hit: false,
        }
    }

    /// Sets the sizes and clears the data (g = 1, c = 0, a = 0, b = 0).
    pub fn reset(&mut self, n: usize, me: usize, mi: usize) {
        assert!(
            n <= N_MAX && me + mi <= M_MAX && me <= n,
            "QP capacity exceeded"
        );
        self.n = n;
        self.me = me;
        self.mi = mi;
        for k in 0..N_MAX {
            self.g[k] = 1.0;
            self.c[k] = 0.0;
            self.x[k] = 0.0;
        }
        // only columns < n of rows < me + mi are ever read
        for row in self.a.iter_mut().take(me + mi) {
            row[..n].fill(0.0);
        }
        self.b = [0.0; M_MAX];
        self.multiplier = [0.0; M_MAX];
    }

    /// Active inequalities (constraint indices, ascending) of the last optimal solve: the
    /// warm start of the next solve.
    pub fn active_hint(&self) -> &[usize] {
        &self.hint[..self.hint_len]
    }

    /// Sets the warm start (indices of inequalities; any out-of-range or duplicate index is
    /// dropped). It changes only how fast the next solve is, never its answer beyond rounding
    /// in a degenerate problem.
    pub fn set_active_hint(&mut self, hint: &[usize]) {
        self.hint_len = 0;
        let mut sorted = [usize::MAX; N_MAX];
        let mut len = 0;
        for &k in hint.iter().take(N_MAX) {
            if k < M_MAX && !sorted[..len].contains(&k) {
                sorted[len] = k;
                len += 1;
            }
        }
        sorted[..len].sort_unstable();
        self.hint[..len].copy_from_slice(&sorted[..len]);
        self.hint_len = len;
    }

    /// Whether the last solve found its optimum on the warm start's active set.
    pub fn warm_start_hit(&self) -> bool {
        self.warm_hit
    }

    /// a_kᵀ x − b_k for constraint k at `x`.
    pub fn residual(&self, k: usize, x: &[f64; N_MAX]) -> f64 {
        let row = &self.a[k];
        let mut s = -self.b[k];
        for j in 0..self.n {
            s += row[j] * x[j];
        }
        s
    }

    /// Objective ½ xᵀGx + cᵀx at `x`.
    pub fn objective(&self, x: &[f64; N_MAX]) -> f64 {
        (0..self.n)
            .map(|j| 0.5 * self.g[j] * x[j] * x[j] + self.c[j] * x[j])
            .sum()
    }

    /// Scale of the problem for the relative tolerances: the largest |b_k|, |a_k|·|x| and |c|/g.
    fn scale(&self) -> f64 {
        let mut s = 1.0f64;
        for k in 0..self.me + self.mi {
            s = s.max(self.b[k].abs());
        }
        for j in 0..self.n {
            s = s.max((self.c[j] / self.g[j]).abs());
        }
        s
    }

    /// Solves (P). On `Optimal` the solution is in `x` and the multipliers in `multiplier`;
    /// on `Infeasible` `x` holds the last dual iterate (it satisfies the equalities).
    pub fn solve(&mut self) -> QpStatus {
        let n = self.n;
        self.iterations = 0;
        self.warm_hit = false;
        self.multiplier = [0.0; M_MAX];
        self.skip = [false; M_MAX];
        for k in self.me..self.me + self.mi {
            self.norm[k] = row_norm(&self.a[k], n).max(1e-300);
        }
        let tol = EPS * self.scale();
        if self.warm_start && self.hint_len > 0 && self.try_hint(tol) {
            self.warm_hit = true;
            self.store_multipliers();
            return QpStatus::Optimal;
        }
        // equality-constrained minimum: every equality active at once
        self.q = 0;
        for k in 0..self.me {
            self.active[self.q] = k;
            self.q += 1;
        }
        if !self.solve_on_active() {
            return QpStatus::Failed;
        }
        loop {
            // most violated inequality (scaled by its row norm)
            let mut p = usize::MAX;
            let mut worst = 0.0;
            for k in self.me..self.me + self.mi {
                if self.skip[k] || self.is_active(k) {
                    continue;
                }
                let v = self.residual(k, &self.x);
                let norm = self.norm[k];
                if v > tol * norm && v / norm > worst {
                    worst = v / norm;
                    p = k;
                }
            }
            if p == usize::MAX {
                if self.warm_start {
                    self.finish_optimal();
                } else {
                    self.store_multipliers();
                }
                return QpStatus::Optimal;
            }
            match self.add_constraint(p) {
                Ok(()) => {}
                Err(status) => {
                    self.store_multipliers();
                    return status;
                }
            }
        }
    }

    /// x and μ of the equality-constrained problem on the active set (module header):
    /// μ_A = M_A⁻¹ (N_Aᵀ x₀ − b_A), x = x₀ − G⁻¹ N_A μ_A. False when M_A is singular.
    fn solve_on_active(&mut self) -> bool {
        let n = self.n;
        for j in 0..n {
            self.x[j] = -self.c[j] / self.g[j];
        }
        if !self.factorize() {
            return false;
        }
        if self.q == 0 {
            return true;
        }
        for i in 0..self.q {
            let k = self.active[i];
            self.tmp[i] = self.residual(k, &self.x);
        }
        self.chol_solve_tmp();
        for i in 0..self.q {
            self.mu[i] = self.tmp[i];
        }
        for j in 0..n {
            let mut s = 0.0;
            for i in 0..self.q {
                s += self.a[self.active[i]][j] * self.mu[i];
            }
            self.x[j] -= s / self.g[j];
        }
        true
    }

    /// The active set in canonical order: equalities, then the active inequalities ascending
    /// (skipped degenerate ones excluded).
    fn canonical_active(&mut self, inequalities: &[usize]) {
        self.q = 0;
        for k in 0..self.me {
            self.active[self.q] = k;
            self.q += 1;
        }
        for &k in inequalities {
            self.active[self.q] = k;
            self.q += 1;
        }
    }

    /// Tries the warm start: the KKT conditions on the hinted active set.
    fn try_hint(&mut self, tol: f64) -> bool {
        let (me, mi) = (self.me, self.mi);
        if self.me + self.hint_len > self.n {
            return false;
        }
        let hint = self.hint;
        let hint = &hint[..self.hint_len];
        if hint.iter().any(|&k| k < me || k >= me + mi) {
            return false;
        }
        self.canonical_active(hint);
        if !self.solve_on_active() {
            return false;
        }
        if !self.mu[me..self.q].iter().all(|&m| m >= 0.0) {
            return false;
        }
        for k in me..me + mi {
            let inside = self.residual(k, &self.x) <= tol * self.norm[k]; // false for NaN
            if !hint.contains(&k) && !inside {
                return false;
            }
        }
        true
    }

    /// After the dual iteration found the optimum: the final solve on the canonical active
    /// set (so the answer does not depend on the path), and the new warm start.
    fn finish_optimal(&mut self) {
        let me = self.me;
        let mut ineq = [0usize; N_MAX];
        let mut len = 0;
        for i in 0..self.q {
            if self.active[i] >= me {
                ineq[len] = self.active[i];
                len += 1;
            }
        }
        ineq[..len].sort_unstable();
        let (x, mu, active, q) = (self.x, self.mu, self.active, self.q);
        self.canonical_active(&ineq[..len]);
        let ok = self.solve_on_active() && self.mu[me..self.q].iter().all(|&m| m >= 0.0);
        if !ok {
            // rounding made the canonical solve worse than the iterate: keep the iterate
            self.x = x;
            self.mu = mu;
            self.active = active;
            self.q = q;
        }
        self.hint[..len].copy_from_slice(&ineq[..len]);
        self.hint_len = len;
        self.store_multipliers();
    }

    fn is_active(&self, k: usize) -> bool {
        self.active[..self.q].contains(&k)
    }

    /// Steps 2(a)–(c) of Goldfarb–Idnani for the violated constraint `p`.
    fn add_constraint(&mut self, p: usize) -> Result<(), QpStatus> {
        let n = self.n;
        let mut mu_p = 0.0;
        loop {
            self.iterations += 1;
            if self.iterations > MAX_ITERATIONS {
                return Err(QpStatus::Failed);
            }
            // w = G⁻¹ a_p, r = M⁻¹ Nᵀ w, z = w − G⁻¹ N r
            for j in 0..n {
                self.w[j] = self.a[p][j] / self.g[j];
            }
            for i in 0..self.q {
                let k = self.active[i];
                let mut s = 0.0;
                for j in 0..n {
                    s += self.a[k][j] * self.w[j];
                }
                self.tmp[i] = s;
            }
            self.chol_solve_tmp();
            for i in 0..self.q {
                self.r[i] = self.tmp[i];
            }
            for j in 0..n {
                let mut s = 0.0;
                for i in 0..self.q {
                    s += self.a[self.active[i]][j] * self.r[i];
                }
                self.z[j] = self.w[j] - s / self.g[j];
            }
            let az: f64 = (0..n).map(|j| self.a[p][j] * self.z[j]).sum();
            let aw: f64 = (0..n).map(|j| self.a[p][j] * self.w[j]).sum();
            let v_p = self.residual(p, &self.x);
            // partial step: the first active inequality whose multiplier reaches zero
            let mut t1 = f64::INFINITY;
            let mut drop = usize::MAX;
            for i in 0..self.q {
                if self.active[i] < self.me || self.r[i] <= 0.0 {
                    continue;
                }
                let t = self.mu[i] / self.r[i];
                if t < t1 {
                    t1 = t;
                    drop = i;
                }
            }
            // full step (a_p independent of the active normals: z = H a_p ≠ 0; at a vertex,
            // q = n, z vanishes and only rounding is left)
            let t2 = if self.q < n && az > RANK_EPS * aw.max(1e-300) {
                v_p.max(0.0) / az
            } else {
                f64::INFINITY
            };
            let t = t1.min(t2);
            if !t.is_finite() {
                // a_p depends on the active normals and no multiplier can give way: infeasible,
                // unless the violation is only rounding at a degenerate vertex
                let norm = self.norm[p];
                if mu_p == 0.0 && v_p <= DEGENERATE_TOL * self.scale() * norm {
                    self.skip[p] = true;
                    return Ok(());
                }
                return Err(QpStatus::Infeasible);
            }
            if t2.is_finite() {
                for j in 0..n {
                    self.x[j] -= t * self.z[j];
                }
            }
            for i in 0..self.q {
                self.mu[i] -= t * self.r[i];
            }
            mu_p += t;
            if t2 <= t1 {
                // p becomes active
                self.active[self.q] = p;
                self.mu[self.q] = mu_p;
                self.q += 1;
                if !self.factorize() {
                    return Err(QpStatus::Failed);
                }
                return Ok(());
            }
            // drop the blocking constraint and try p again
            self.mu[drop] = 0.0;
            for i in drop..self.q - 1 {
                self.active[i] = self.active[i + 1];
                self.mu[i] = self.mu[i + 1];
            }
            self.q -= 1;
            if !self.factorize() {
                return Err(QpStatus::Failed);
            }
        }
    }

    /// Cholesky factor of M = Nᵀ G⁻¹ N over the active set (lower triangle in `chol`).
    fn factorize(&mut self) -> bool {
        let (n, q) = (self.n, self.q);
        for i in 0..q {
            for l in 0..=i {
                let (ki, kl) = (self.active[i], self.active[l]);
                let mut s = 0.0;
                for j in 0..n {
                    s += self.a[ki][j] * self.a[kl][j] / self.g[j];
                }
                self.chol[i][l] = s;
            }
        }
        for i in 0..q {
            for l in 0..=i {
                let mut s = self.chol[i][l];
                for k in 0..l {
                    s -= self.chol[i][k] * self.chol[l][k];
                }
                if i == l {
                    if s <= EPS * self.chol[i][i].abs().max(1e-300) || !s.is_finite() {
                        return false;
                    }
                    self.chol[i][i] = s.sqrt();
                } else {
                    self.chol[i][l] = s / self.chol[l][l];
                }
            }
        }
        true
    }

    /// tmp ← M⁻¹ tmp with the Cholesky factor.
    fn chol_solve_tmp(&mut self) {
        let q = self.q;
        for i in 0..q {
            let mut s = self.tmp[i];
            for k in 0..i {
                s -= self.chol[i][k] * self.tmp[k];
            }
            self.tmp[i] = s / self.chol[i][i];
        }
        for i in (0..q).rev() {
            let mut s = self.tmp[i];
            for k in i + 1..q {
                s -= self.chol[k][i] * self.tmp[k];
            }
            self.tmp[i] = s / self.chol[i][i];
        }
    }

    fn store_multipliers(&mut self) {
        self.multiplier = [0.0; M_MAX];
        for i in 0..self.q {
            self.multiplier[self.active[i]] = self.mu[i];
        }
    }

    /// Builds in `elastic` the least-violation problem of `self` (module header) with penalty
    /// ρ per unit of violation and curvature ε: unknowns (x, s), the same equalities, the
    /// inequalities a_kᵀx − s_k ≤ b_k and −s_k ≤ 0.
    pub fn make_elastic(&self, elastic: &mut DiagQp, rho: f64, eps: f64) {
        let (n, me, mi) = (self.n, self.me, self.mi);
        elastic.reset(n + mi, me, 2 * mi);
        elastic.warm_start = false;
        for j in 0..n {
            elastic.g[j] = self.g[j];
            elastic.c[j] = self.c[j];
        }
        for k in 0..mi {
            elastic.g[n + k] = eps;
            elastic.c[n + k] = rho;
        }
        for k in 0..me + mi {
            elastic.a[k][..n].copy_from_slice(&self.a[k][..n]);
            elastic.b[k] = self.b[k];
        }
        for k in 0..mi {
            elastic.a[me + k][n + k] = -1.0;
            elastic.a[me + mi + k][n + k] = -1.0;
        }
    }
}

fn row_norm(row: &[f64; N_MAX], n: usize) -> f64 {
    row[..n].iter().map(|v| v * v).sum::<f64>().sqrt()
}

/// A QP that never fails: the exact solution when feasible, otherwise the least-violation
/// solution of the elastic problem (module header).
#[derive(Debug, Clone, Default)]
pub struct RobustQp {
    /// The problem (fill it, then call `solve`); on return `x` holds the answer.
    pub qp: DiagQp,
    /// Workspace of the elastic problem.
    pub elastic: DiagQp,
    /// Largest constraint violation of the answer (0 when feasible), in the units of the
    /// constraint rows.
    pub violation: f64,
    /// Status of the primary solve.
    pub status: Option<QpStatus>,
}

impl RobustQp {
    /// Solves `self.qp`; when it is infeasible (or fails), solves the elastic problem with
    /// penalty `rho` and curvature `eps` and copies its x into `self.qp.x`. Returns whether the
    /// primary problem was feasible. The multipliers in `self.qp.multiplier` are those of the
    /// primary problem only when it was feasible.
    pub fn solve(&mut self, rho: f64, eps: f64) -> bool {
        let st = self.qp.solve();
        self.status = Some(st);
        if st == QpStatus::Optimal {
            self.violation = 0.0;
            return true;
        }
        self.qp.make_elastic(&mut self.elastic, rho, eps);
        let st2 = self.elastic.solve();
        let n = self.qp.n;
        if st2 == QpStatus::Optimal {
            self.qp.x[..n].copy_from_slice(&self.elastic.x[..n]);
        } else {
            // last resort: the equality-constrained minimum (finite by construction)
            self.qp.me_only_solution();
        }
        let mut v = 0.0f64;
        for k in self.qp.me..self.qp.me + self.qp.mi {
            v = v.max(self.qp.residual(k, &self.qp.x));
        }
        self.violation = v;
        false
    }
}

impl DiagQp {
    /// x ← the minimum on the equalities alone (used when every other solve failed).
    fn me_only_solution(&mut self) {
        let mi = self.mi;
        self.mi = 0;
        let _ = self.solve();
        self.mi = mi;
        if !self.x[..self.n].iter().all(|v| v.is_finite()) {
            self.x = [0.0; N_MAX];
        }
    }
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

    /// Stationarity G x + c + Σ μ a = 0 at an optimal answer, on small random problems.
    #[test]
    fn small_random_problems_are_stationary() {
        let mut s = 7u64;
        let mut qp = DiagQp::new();
        for case in 0..2000 {
            let (n, me, mi) = (4, 1, 6);
            qp.reset(n, me, mi);
            for j in 0..n {
                qp.g[j] = 0.5 + lcg(&mut s).abs() * 10.0;
                qp.c[j] = lcg(&mut s);
            }
            for k in 0..me + mi {
                for j in 0..n {
                    qp.a[k][j] = lcg(&mut s);
                }
                qp.b[k] = if k < me {
                    lcg(&mut s)
                } else {
                    lcg(&mut s) - 0.3
                };
            }
            if qp.solve() != QpStatus::Optimal {
                continue;
            }
            for j in 0..n {
                let mut r = qp.g[j] * qp.x[j] + qp.c[j];
                // relative to the largest term of the sum
                let mut scale = (qp.g[j] * qp.x[j]).abs().max(qp.c[j].abs()).max(1.0);
                for k in 0..me + mi {
                    r += qp.multiplier[k] * qp.a[k][j];
                    scale = scale.max((qp.multiplier[k] * qp.a[k][j]).abs());
                }
                assert!(
                    r.abs() < 1e-12 * scale,
                    "case {case} row {j}: {r:e} of {scale:e}"
                );
            }
            let xs = qp.x[..n].iter().fold(1.0f64, |m, v| m.max(v.abs()));
            for k in me..me + mi {
                assert!(
                    qp.residual(k, &qp.x) < 1e-9 * xs,
                    "case {case}: infeasible {k}"
                );
                assert!(qp.multiplier[k] >= 0.0);
            }
        }
    }

    fn random_problem(qp: &mut DiagQp, s: &mut u64, drift: Option<(f64, u64)>) {
        let (n, me, mi) = (5, 2, 8);
        // `drift`: (time, seed) gives a smooth family of problems of the same seed
        let mut local = drift.map_or(*s, |(_, seed)| seed);
        let t = drift.map_or(0.0, |(t, _)| t);
        qp.reset(n, me, mi);
        for j in 0..n {
            qp.g[j] = 0.5 + lcg(&mut local).abs() * 10.0;
            qp.c[j] = lcg(&mut local) + 0.5 * (t + j as f64).sin();
        }
        for k in 0..me + mi {
            for j in 0..n {
                qp.a[k][j] = lcg(&mut local);
            }
            qp.b[k] =
                lcg(&mut local) - if k < me { 0.0 } else { 0.3 } + 0.2 * (2.0 * t + k as f64).cos();
        }
        if drift.is_none() {
            *s = local;
        }
    }

    /// The answer does not depend on the warm start: a solve with any hint (right, wrong,
    /// empty) equals the cold solve bit for bit.
    #[test]
    fn warm_start_does_not_change_the_answer() {
        let mut s = 11u64;
        let (mut cold, mut warm) = (DiagQp::new(), DiagQp::new());
        let mut optimal = 0;
        for case in 0..2000 {
            let mut s2 = s;
            random_problem(&mut cold, &mut s, None);
            random_problem(&mut warm, &mut s2, None);
            cold.set_active_hint(&[]);
            let st = cold.solve();
            // a hint of random inequalities
            let h = [2 + case % 8, 2 + (case * 7) % 8, 2 + (case / 3) % 8];
            warm.set_active_hint(&h[..1 + case % 3]);
            assert_eq!(warm.solve(), st, "case {case}");
            if st == QpStatus::Optimal {
                optimal += 1;
                assert_eq!(&warm.x[..5], &cold.x[..5], "case {case}");
                assert_eq!(
                    &warm.multiplier[..10],
                    &cold.multiplier[..10],
                    "case {case}"
                );
                // the hint of an optimal solve is its active set: the next solve of the
                // same problem takes the warm path
                let hint = cold.active_hint().to_vec();
                for &k in &hint {
                    assert!(cold.multiplier[k] >= 0.0);
                }
                warm.set_active_hint(&hint);
                assert_eq!(warm.solve(), QpStatus::Optimal);
                assert!(warm.warm_start_hit(), "case {case}");
                assert_eq!(&warm.x[..5], &cold.x[..5], "case {case}");
            }
        }
        assert!(optimal > 500, "only {optimal} optimal cases");
    }

    /// In a smooth family of problems the active set rarely changes: most solves take the
    /// warm path, and every answer equals the cold solve.
    #[test]
    fn smooth_sequences_mostly_take_the_warm_path() {
        let (mut seq, mut cold) = (DiagQp::new(), DiagQp::new());
        let (mut hits, mut optimal) = (0, 0);
        for seed in 0..20u64 {
            seq.set_active_hint(&[]);
            for i in 0..200 {
                let t = i as f64 * 0.01;
                let mut dummy = 0;
                random_problem(&mut seq, &mut dummy, Some((t, seed + 1)));
                random_problem(&mut cold, &mut dummy, Some((t, seed + 1)));
                cold.set_active_hint(&[]);
                let st = seq.solve();
                assert_eq!(cold.solve(), st);
                if st == QpStatus::Optimal {
                    optimal += 1;
                    hits += usize::from(seq.warm_start_hit());
                    assert_eq!(&seq.x[..5], &cold.x[..5], "seed {seed} step {i}");
                }
            }
        }
        assert!(optimal > 500, "{optimal}");
        assert!(hits * 10 > optimal * 9, "{hits} warm of {optimal}");
    }
}
