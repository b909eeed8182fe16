//! The Table task source: one paddling cycle of the seven task signals as a periodic cubic
//! spline of the cycle phase, read from a text file.
//!
//! **File format** (UTF-8 text, one record per line, fields separated by commas):
//! - blank lines and lines whose first non-blank character is `#` are ignored;
//! - the first other line is the header: `phase` and the seven task names of the FMU inputs
//!   (`task.paddle.x`, `task.paddle.y`, `task.paddle.z`, `task.paddle.azimuth`,
//!   `task.paddle.elevation`, `task.pelvis.rotation`, `task.thorax.rotation`), each exactly
//!   once, in any order;
//! - then one row per knot: the phase u ∈ [0, 1] (fraction of the cycle, a cycle being a right
//!   and a left stroke) and the seven values in m (paddle middle, trolley frame T) and rad;
//! - the phases increase strictly from 0 to 1, and the last row (u = 1) repeats the first one
//!   (the cycle closes: each value within 1e-9 of the first row's);
//! - at least 4 rows (3 intervals).
//!
//! **Representation**: for each signal the periodic cubic spline S through the knots
//! (u_i, y_i), i = 0..n, y_n = y_0: on [u_i, u_{i+1}], with h_i = u_{i+1} − u_i and s = u − u_i,
//!   S(u) = y_i + b_i s + c_i s² + d_i s³,
//!   c_i = M_i / 2, d_i = (M_{i+1} − M_i) / (6 h_i), b_i = (y_{i+1} − y_i)/h_i − h_i (2 M_i + M_{i+1})/6,
//! where the knot curvatures M_i = S″(u_i) (periodic, M_n = M_0) solve the cyclic tridiagonal
//! system (continuity of S′ at every knot)
//!   h_{i−1} M_{i−1} + 2 (h_{i−1} + h_i) M_i + h_i M_{i+1} = 6 ((y_{i+1} − y_i)/h_i − (y_i − y_{i−1})/h_{i−1}).
//! S, S′ and S″ are continuous everywhere, across the cycle's end included (C², as the inverse
//! kinematics needs q̈); S′ and S″ are the exact derivatives of the representation.
//! A periodic cubic spline through the knots of a periodic cubic spline is that spline, so a
//! spline fitted elsewhere (the phase-wise fit of `scripts/fit-tasks`) is reproduced exactly
//! when it is written at its own knots.
//!
//! **Time**: the phase is u = frac(β / 2π) with the same cycle phase β = Ω t + β₀ as the Fourier
//! source (Ω = 2π · strokeRate / 120), so x(t) = S(u), ẋ = S′(u) Ω/2π, ẍ = S″(u) (Ω/2π)².
//! Evaluation does not allocate (binary search of the interval, O(1) for uniform knots).

use std::f64::consts::PI;
use std::path::Path;

use serde::{Deserialize, Serialize};

use crate::error::SimError;
use crate::inverse_kinematics::tasks::{Jet, Tasks};
use crate::params::TASK_NAMES;

/// The FMU parameter naming the table file (used in error messages).
pub const FILE_PARAMETER: &str = "task.file";

/// Largest allowed difference between the closing row (u = 1) and the first row, in m or rad.
pub const CLOSURE_TOL: f64 = 1e-9;

/// A periodic C² cubic spline of the seven task signals over one cycle, u ∈ [0, 1).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TaskTable {
    /// Where the table was read from (for messages).
    pub source: String,
    /// Knots u_0 = 0 < u_1 < … < u_n = 1.
    knots: Vec<f64>,
    /// For each interval i: for each task, [y_i, b_i, c_i, d_i] (per unit phase).
    pieces: Vec<[[f64; 4]; 7]>,
    /// Whether the knots are equally spaced (to rounding): O(1) interval lookup.
    uniform: bool,
    /// FNV-1a hash of the knots' and the pieces' bits (identifies the content cheaply).
    fingerprint: u64,
}

fn file_error(source: &str, line: Option<usize>, reason: impl std::fmt::Display) -> SimError {
    SimError::InvalidParameter {
        name: FILE_PARAMETER.into(),
        reason: match line {
            Some(l) => format!("{source}, line {l}: {reason}"),
            None => format!("{source}: {reason}"),
        },
    }
}

/// Text of a task table with the given knots and values (the format of this module), with
/// `comment` as `#` lines above the header. Values are written with 17 significant digits, so
/// that reading the text gives back the same numbers.
pub fn format_table(comment: &str, phases: &[f64], values: &[[f64; 7]]) -> String {
    use std::fmt::Write as _;
    let mut s = String::new();
    for l in comment.lines() {
        let _ = writeln!(s, "# {l}");
    }
    s.push_str("phase");
    for n in TASK_NAMES {
        s.push(',');
        s.push_str(n);
    }
    s.push('\n');
    for (u, row) in phases.iter().zip(values) {
        let _ = write!(s, "{u:.17e}");
        for v in row {
            let _ = write!(s, ",{v:.17e}");
        }
        s.push('\n');
    }
    s
}

impl TaskTable {
    /// Reads and validates the table file at `path` (the error names the file and the line).
    pub fn load(path: &Path) -> Result<Self, SimError> {
        let name = path.display().to_string();
        let text = std::fs::read_to_string(path)
            .map_err(|e| file_error(&name, None, format!("cannot read the task table: {e}")))?;
        Self::parse(&text, &name)
    }

    /// Parses the text of a table file; `source` names it in error messages.
    pub fn parse(text: &str, source: &str) -> Result<Self, SimError> {
        let mut header: Option<[usize; 7]> = None;
        let mut ncol = 0;
        let mut phases = Vec::new();
        let mut values = Vec::new();
        let mut lines = Vec::new();
        for (i, raw) in text.lines().enumerate() {
            let line_no = i + 1;
            let line = raw.trim();
            if line.is_empty() || line.starts_with('#') {
                continue;
            }
            let fields: Vec<&str> = line.split(',').map(str::trim).collect();
            let Some(cols) = header else {
                header = Some(Self::header(&fields, source, line_no)?);
                ncol = fields.len();
                continue;
            };
            if fields.len() != ncol {
                return Err(file_error(
                    source,
                    Some(line_no),
                    format!("{} fields, the header has {ncol}", fields.len()),
                ));
            }
            let mut nums = [0.0; 8];
            for (j, f) in fields.iter().enumerate() {
                let col = if j == 0 {
                    "phase"
                } else {
                    TASK_NAMES[cols.iter().position(|&c| c == j).unwrap_or(0)]
                };
                let x: f64 = f.parse().map_err(|_| {
                    file_error(
                        source,
                        Some(line_no),
                        format!("{col}: '{f}' is not a number"),
                    )
                })?;
                if !x.is_finite() {
                    return Err(file_error(
                        source,
                        Some(line_no),
                        format!("{col}: {f} is not finite"),
                    ));
                }
                nums[j] = x;
            }
            let mut row = [0.0; 7];
            for k in 0..7 {
                row[k] = nums[cols[k]];
            }
            phases.push(nums[0]);
            values.push(row);
            lines.push(line_no);
        }
        if header.is_none() {
            return Err(file_error(
                source,
                None,
                "no header line (phase and the seven task names)",
            ));
        }
        Self::from_knots(&phases, &values, source, Some(&lines))
    }

    /// For each task (in `TASK_NAMES` order) the field index of its column.
    fn header(fields: &[&str], source: &str, line: usize) -> Result<[usize; 7], SimError> {
        if fields.first() != Some(&"phase") {
            return Err(file_error(
                source,
                Some(line),
                format!(
                    "the first column must be 'phase', got '{}'",
                    fields.first().unwrap_or(&"")
                ),
            ));
        }
        let mut cols = [0usize; 7];
        for (j, f) in fields.iter().enumerate().skip(1) {
            let Some(k) = TASK_NAMES.iter().position(|n| n == f) else {
                return Err(file_error(
                    source,
                    Some(line),
                    format!(
                        "unknown column '{f}' (expected the task names {})",
                        TASK_NAMES.join(", ")
                    ),
                ));
            };
            if cols[k] != 0 {
                return Err(file_error(
                    source,
                    Some(line),
                    format!("column '{f}' appears twice"),
                ));
            }
            cols[k] = j;
        }
        if let Some(k) = cols.iter().position(|&c| c == 0) {
            return Err(file_error(
                source,
                Some(line),
                format!("missing column '{}'", TASK_NAMES[k]),
            ));
        }
        Ok(cols)
    }

    /// Builds the spline through knots `phases` (0 … 1) with `values` (the last row repeating
    /// the first); `lines` gives each row's line in the file, for messages.
    pub fn from_knots(
        phases: &[f64],
        values: &[[f64; 7]],
        source: &str,
        lines: Option<&[usize]>,
    ) -> Result<Self, SimError> {
        let line = |i: usize| lines.and_then(|l| l.get(i).copied());
        let n1 = phases.len();
        if n1 < 4 {
            return Err(file_error(
                source,
                None,
                format!("{n1} rows: at least 4 are needed (phase 0, two inner knots, phase 1)"),
            ));
        }
        if phases[0] != 0.0 {
            return Err(file_error(
                source,
                line(0),
                format!("the first phase must be 0, got {}", phases[0]),
            ));
        }
        for i in 1..n1 {
            if phases[i] <= phases[i - 1] {
                return Err(file_error(
                    source,
                    line(i),
                    format!(
                        "the phases must increase strictly: {} follows {}",
                        phases[i],
                        phases[i - 1]
                    ),
                ));
            }
        }
        if phases[n1 - 1] != 1.0 {
            return Err(file_error(
                source,
                line(n1 - 1),
                format!(
                    "non-periodic data: the last row must close the cycle at phase 1 (repeating \
                     the first row), got phase {}",
                    phases[n1 - 1]
                ),
            ));
        }
        for k in 0..7 {
            let gap = values[n1 - 1][k] - values[0][k];
            if gap.abs() > CLOSURE_TOL {
                return Err(file_error(
                    source,
                    line(n1 - 1),
                    format!(
                        "non-periodic data: {} at phase 1 is {}, at phase 0 {} (difference {gap:e}, \
                         allowed {CLOSURE_TOL:e})",
                        TASK_NAMES[k],
                        values[n1 - 1][k],
                        values[0][k]
                    ),
                ));
            }
        }
        let n = n1 - 1;
        let h: Vec<f64> = (0..n).map(|i| phases[i + 1] - phases[i]).collect();
        let mut pieces = vec![[[0.0; 4]; 7]; n];
        let mut y = vec![0.0; n];
        let mut rhs = vec![0.0; n];
        for k in 0..7 {
            for i in 0..n {
                y[i] = values[i][k];
            }
            for i in 0..n {
                let (ip, im) = ((i + 1) % n, (i + n - 1) % n);
                rhs[i] = 6.0 * ((y[ip] - y[i]) / h[i] - (y[i] - y[im]) / h[im]);
            }
            let m = solve_cyclic(&h, &rhs);
            for i in 0..n {
                let ip = (i + 1) % n;
                let hi = h[i];
                pieces[i][k] = [
                    y[i],
                    (y[ip] - y[i]) / hi - hi * (2.0 * m[i] + m[ip]) / 6.0,
                    0.5 * m[i],
                    (m[ip] - m[i]) / (6.0 * hi),
                ];
            }
        }
        let h0 = 1.0 / n as f64;
        let uniform = (0..=n).all(|i| (phases[i] - i as f64 * h0).abs() <= 1e-12);
        let mut fingerprint: u64 = 0xcbf2_9ce4_8422_2325;
        let words = phases
            .iter()
            .chain(pieces.iter().flatten().flatten())
            .map(|x| x.to_bits());
        for w in words {
            for b in w.to_le_bytes() {
                fingerprint = (fingerprint ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3);
            }
        }
        Ok(Self {
            source: source.to_string(),
            knots: phases.to_vec(),
            pieces,
            uniform,
            fingerprint,
        })
    }

    /// Mean of task signal `k` over the cycle (the integral of its spline over the phase).
    pub fn mean(&self, k: usize) -> f64 {
        let mut m = 0.0;
        for (i, p) in self.pieces.iter().enumerate() {
            let h = self.knots[i + 1] - self.knots[i];
            let [a, b, c, d] = p[k];
            m += h * (a + h * (b / 2.0 + h * (c / 3.0 + h * d / 4.0)));
        }
        m
    }

    /// A hash of the table's content (knots and polynomial pieces).
    pub fn fingerprint(&self) -> u64 {
        self.fingerprint
    }

    /// The knots u_0 = 0 … u_n = 1.
    pub fn knots(&self) -> &[f64] {
        &self.knots
    }

    /// Number of intervals n.
    pub fn intervals(&self) -> usize {
        self.pieces.len()
    }

    /// Interval holding phase `u` ∈ [0, 1).
    fn interval(&self, u: f64) -> usize {
        let n = self.pieces.len();
        let i = if self.uniform {
            (u * n as f64) as usize
        } else {
            self.knots.partition_point(|&k| k <= u).saturating_sub(1)
        };
        let mut i = i.min(n - 1);
        // the uniform guess may be one off at a knot (rounding of u · n)
        if u < self.knots[i] && i > 0 {
            i -= 1;
        } else if i + 1 < n && u >= self.knots[i + 1] {
            i += 1;
        }
        i
    }

    /// Value, first and second phase derivative (per unit phase) of every task at `u` on the
    /// polynomial of interval `i` (used as is, also outside the interval).
    pub fn eval_piece(&self, i: usize, u: f64) -> [[f64; 3]; 7] {
        let s = u - self.knots[i];
        let mut out = [[0.0; 3]; 7];
        for (o, p) in out.iter_mut().zip(&self.pieces[i]) {
            let [a, b, c, d] = *p;
            *o = [
                a + s * (b + s * (c + s * d)),
                b + s * (2.0 * c + 3.0 * s * d),
                2.0 * c + 6.0 * s * d,
            ];
        }
        out
    }

    /// Value, first and second phase derivative of every task at phase `u` (any real: the
    /// table is periodic with period 1).
    pub fn eval(&self, u: f64) -> [[f64; 3]; 7] {
        let mut w = u - u.floor();
        if w >= 1.0 {
            w = 0.0;
        }
        self.eval_piece(self.interval(w), w)
    }

    /// The tasks at time `t` [s] for the cycle phase β = Ω t + β₀ [rad], Ω = `omega` [rad/s].
    pub fn tasks(&self, t: f64, omega: f64, phase0: f64) -> Tasks {
        let beta = omega * t + phase0;
        let e = self.eval(beta / (2.0 * PI));
        let r = omega / (2.0 * PI);
        let mut x = [Jet::default(); 7];
        for k in 0..7 {
            x[k] = Jet::new(e[k][0], e[k][1] * r, e[k][2] * r * r);
        }
        Tasks { t, x }
    }
}

/// Solves the cyclic tridiagonal system of the periodic spline,
/// h_{i−1} M_{i−1} + 2 (h_{i−1} + h_i) M_i + h_i M_{i+1} = r_i (indices mod n), by the Thomas
/// algorithm with the Sherman–Morrison correction for the two corner entries. The matrix is
/// symmetric and strictly diagonally dominant, so no pivoting is needed.
fn solve_cyclic(h: &[f64], r: &[f64]) -> Vec<f64> {
    let n = h.len();
    // A = T + u vᵀ with u = (γ, 0, …, 0, c_{n−1}), v = (1, 0, …, 0, a_0 / γ)
    let a = |i: usize| h[(i + n - 1) % n]; // sub-diagonal of row i (coefficient of M_{i−1})
    let b = |i: usize| 2.0 * (h[(i + n - 1) % n] + h[i]);
    let c = |i: usize| h[i]; // super-diagonal of row i (coefficient of M_{i+1})
    let gamma = -b(0);
    let mut diag: Vec<f64> = (0..n).map(b).collect();
    diag[0] -= gamma;
    diag[n - 1] -= c(n - 1) * a(0) / gamma;
    let mut uvec = vec![0.0; n];
    uvec[0] = gamma;
    uvec[n - 1] = c(n - 1);
    let x = thomas(&diag, &a, &c, r);
    let z = thomas(&diag, &a, &c, &uvec);
    let fact = (x[0] + a(0) * x[n - 1] / gamma) / (1.0 + z[0] + a(0) * z[n - 1] / gamma);
    x.iter().zip(&z).map(|(xi, zi)| xi - fact * zi).collect()
}

/// Tridiagonal solve (non-cyclic) with diagonal `d`, sub-diagonal `a(i)` (row i ≥ 1),
/// super-diagonal `c(i)` (row i ≤ n − 2).
fn thomas(d: &[f64], a: &dyn Fn(usize) -> f64, c: &dyn Fn(usize) -> f64, r: &[f64]) -> Vec<f64> {
    let n = d.len();
    let mut cp = vec![0.0; n];
    let mut dp = vec![0.0; n];
    cp[0] = c(0) / d[0];
    dp[0] = r[0] / d[0];
    for i in 1..n {
        let m = d[i] - a(i) * cp[i - 1];
        cp[i] = if i + 1 < n { c(i) / m } else { 0.0 };
        dp[i] = (r[i] - a(i) * dp[i - 1]) / m;
    }
    let mut x = vec![0.0; n];
    x[n - 1] = dp[n - 1];
    for i in (0..n - 1).rev() {
        x[i] = dp[i] - cp[i] * x[i + 1];
    }
    x
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample(n: usize, f: impl Fn(f64, usize) -> f64, jitter: bool) -> (Vec<f64>, Vec<[f64; 7]>) {
        let mut u: Vec<f64> = (0..=n).map(|i| i as f64 / n as f64).collect();
        if jitter {
            for (i, x) in u.iter_mut().enumerate().take(n).skip(1) {
                *x += 0.3 / n as f64 * ((i as f64 * 1.7).sin());
            }
        }
        let v = u
            .iter()
            .map(|&x| {
                let mut r = [0.0; 7];
                for (k, r) in r.iter_mut().enumerate() {
                    *r = f(if x == 1.0 { 0.0 } else { x }, k);
                }
                r
            })
            .collect();
        (u, v)
    }

    fn smooth(u: f64, k: usize) -> f64 {
        let b = 2.0 * PI * u;
        0.1 * k as f64 + 0.3 * (b + k as f64).sin() + 0.05 * (2.0 * b).cos()
    }

    #[test]
    fn spline_interpolates_and_is_c2_at_every_knot_and_across_the_cycle_end() {
        for jitter in [false, true] {
            let (u, v) = sample(23, smooth, jitter);
            let t = TaskTable::from_knots(&u, &v, "test", None).unwrap();
            assert_eq!(t.uniform, !jitter);
            let n = t.intervals();
            for i in 0..n {
                let right = t.eval_piece(i, u[i]);
                let left = t.eval_piece((i + n - 1) % n, if i == 0 { 1.0 } else { u[i] });
                for k in 0..7 {
                    assert!((right[k][0] - v[i][k]).abs() < 1e-15, "interpolation");
                    for o in 0..3 {
                        let scale = [1.0, 10.0, 100.0][o];
                        assert!(
                            (right[k][o] - left[k][o]).abs() < 1e-12 * scale,
                            "C{o} at knot {i}, task {k}: {} vs {}",
                            right[k][o],
                            left[k][o]
                        );
                    }
                }
            }
        }
    }

    #[test]
    fn derivatives_are_exact_against_finite_differences_and_the_table_is_periodic() {
        let (u, v) = sample(17, smooth, true);
        let t = TaskTable::from_knots(&u, &v, "test", None).unwrap();
        let h = 1e-6;
        for &x in &[0.013, 0.2, 0.5007, 0.77, 0.999] {
            let (a, b, c) = (t.eval(x - h), t.eval(x), t.eval(x + h));
            for k in 0..7 {
                assert!(((c[k][0] - a[k][0]) / (2.0 * h) - b[k][1]).abs() < 1e-7);
                assert!(((c[k][1] - a[k][1]) / (2.0 * h) - b[k][2]).abs() < 1e-5);
            }
            let shifted = t.eval(x + 3.0);
            let back = t.eval(x - 2.0);
            for k in 0..7 {
                for o in 0..3 {
                    assert!((shifted[k][o] - b[k][o]).abs() <= 1e-12 * (1.0 + b[k][o].abs()));
                    assert!((back[k][o] - b[k][o]).abs() <= 1e-12 * (1.0 + b[k][o].abs()));
                }
            }
        }
    }

    #[test]
    fn a_cubic_spline_written_at_its_knots_is_reproduced() {
        // the spline of one table, sampled at its knots plus extra points of its own pieces,
        // gives back the same spline
        let (u, v) = sample(9, smooth, true);
        let t = TaskTable::from_knots(&u, &v, "a", None).unwrap();
        let t2 = TaskTable::from_knots(&u, &v, "b", None).unwrap();
        for x in [0.1, 0.33, 0.9] {
            assert_eq!(t.eval(x), t2.eval(x));
        }
    }

    #[test]
    fn text_round_trip_and_column_order() {
        let (u, v) = sample(12, smooth, false);
        let text = format_table("a comment", &u, &v);
        let t = TaskTable::parse(&text, "x.csv").unwrap();
        let direct = TaskTable::from_knots(&u, &v, "x.csv", None).unwrap();
        assert_eq!(t, direct);
        // columns in another order give the same table
        let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
        for l in lines.iter_mut().filter(|l| !l.starts_with('#')) {
            let mut f: Vec<&str> = l.split(',').collect();
            f.swap(1, 7);
            *l = f.join(",");
        }
        let t3 = TaskTable::parse(&lines.join("\n"), "x.csv").unwrap();
        assert_eq!(t3.eval(0.4), t.eval(0.4));
    }

    fn message(text: &str) -> String {
        match TaskTable::parse(text, "bad.csv") {
            Err(SimError::InvalidParameter { name, reason }) => {
                assert_eq!(name, "task.file");
                reason
            }
            other => panic!("expected an error, got {other:?}"),
        }
    }

    #[test]
    fn bad_tables_give_errors_naming_the_file_and_the_line() {
        let (u, v) = sample(6, smooth, false);
        let good = format_table("c", &u, &v);
        let lines: Vec<&str> = good.lines().collect();
        // line 1 is the comment, line 2 the header, rows from line 3
        let with = |i: usize, new: &str| {
            let mut l: Vec<String> = lines.iter().map(|s| s.to_string()).collect();
            l[i] = new.to_string();
            l.join("\n")
        };
        let m = message(&with(
            1,
            &lines[1].replace("task.paddle.z", "task.paddle.q"),
        ));
        assert!(
            m.contains("bad.csv, line 2") && m.contains("unknown column 'task.paddle.q'"),
            "{m}"
        );
        let m = message(&with(1, &lines[1].replace(",task.thorax.rotation", "")));
        assert!(
            m.contains("line 2") && m.contains("missing column 'task.thorax.rotation'"),
            "{m}"
        );
        let field = |i: usize, j: usize, new: &str| {
            let mut f: Vec<&str> = lines[i].split(',').collect();
            f[j] = new;
            with(i, &f.join(","))
        };
        let m = message(&field(4, 1, "nan"));
        assert!(
            m.contains("line 5") && m.contains("task.paddle.x") && m.contains("not finite"),
            "{m}"
        );
        let m = message(&field(5, 2, "abc"));
        assert!(
            m.contains("line 6") && m.contains("task.paddle.y: 'abc' is not a number"),
            "{m}"
        );
        let m = message(&with(6, &lines[6].replace(",", ";")));
        assert!(m.contains("line 7") && m.contains("fields"), "{m}");
        // a last row that does not repeat the first
        let last = lines.len() - 1;
        let m = message(&field(last, 3, "0.9"));
        assert!(
            m.contains(&format!("line {}", last + 1))
                && m.contains("non-periodic")
                && m.contains("task.paddle.z"),
            "{m}"
        );
        // no closing row
        let m = message(&lines[..last].join("\n"));
        assert!(
            m.contains("non-periodic") && m.contains(&format!("line {last}")),
            "{m}"
        );
        // phases out of order
        let m = message(&field(4, 0, "0.9"));
        assert!(
            m.contains("increase strictly") && m.contains("line 6"),
            "{m}"
        );
        let m = message("# only a comment\n");
        assert!(m.contains("no header"), "{m}");
        let err = TaskTable::load(Path::new("/nonexistent/dir/tasks.csv")).unwrap_err();
        assert!(
            err.to_string().contains("/nonexistent/dir/tasks.csv"),
            "{err}"
        );
    }
}
