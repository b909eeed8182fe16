//! The cycle that the External task inputs paddle, learned from the inputs themselves
//! (`docs/MODEL.md`, "The cycle learned from the inputs").
//!
//! **Samples.** The seven task values x(t_j) at the communication points, in a ring of
//! [`CAPACITY`] samples, at least `spacing` apart (a sample closer to the newest replaces
//! nothing and is dropped), with `spacing` = 2.5 T_max / [`CAPACITY`], so that the ring always
//! holds the window of two of the longest periods considered whatever the communication step.
//!
//! **Period.** T0 = 120 / `task.strokeRate` is only the prior: the period is searched over
//! T ∈ [T0 / [`PRIOR_SPAN`], T0 · [`PRIOR_SPAN`]] = [T_min, T_max]. Over the window of the last
//! 2 T_max the signals are resampled on M = [`GRID`] uniform points u_m (linear interpolation
//! between samples), each signal scaled by its range over the window (metres and radians
//! weigh alike; a constant signal weighs nothing), and for every lag L (T = L δ, δ = 2 T_max/M)
//! the normalised squared difference over the last T_max
//!
//!   d(L) = Σ_{m ≥ M − M/2} ‖u_m − u_{m−L}‖² / Σ_{m ≥ M − M/2} (‖u_m − ū‖² + ‖u_{m−L} − ū‖²)
//!
//! is formed (0 for a signal that repeats with period L δ, about 1 for unrelated samples). The
//! period is the lag of the smallest d, refined to a fraction of δ by the parabola through it
//! and its neighbours. The inputs *repeat* when that smallest d is below [`REPEAT_TOL`]
//! (the mean squared difference of one cycle from the previous one under 1 % of the signals'
//! variance, about 10 % of their amplitude); else they do not repeat, and nothing is fitted.
//!
//! **Fit.** The last period [t − T, t] resampled on [`FIT_GRID`] uniform points and its
//! discrete Fourier transform: for phase β = 2π (τ − (t − T)) / T,
//!
//!   c1 = mean, c_{2k} = (2/M') Σ x_m cos kβ_m, c_{2k+1} = (2/M') Σ x_m sin kβ_m, k = 1..N,
//!
//! the series of [`crate::inverse_kinematics::tasks::fourier_with_phase`] with Ω = 2π/T and
//! β0 = −Ω (t − T): the periodic tasks of the cycle just paddled, as `scripts/fit-tasks` forms
//! them from measured signals. Its residual (the largest |x − series| over the samples of the
//! period, relative to each signal's range) is reported.
//!
//! Everything is allocated at construction; a detection allocates nothing.

use serde::{Deserialize, Serialize};

use crate::params::{TaskParams, MAX_HARMONICS, N_HIGHER};

/// Samples kept (the ring).
pub const CAPACITY: usize = 4096;
/// Uniform points of the period search over the window of 2 T_max.
pub const GRID: usize = 1024;
/// Uniform points of the Fourier fit over one period.
pub const FIT_GRID: usize = 256;
/// The period is searched within the prior period divided and multiplied by this.
pub const PRIOR_SPAN: f64 = 1.5;
/// Normalised squared difference below which the inputs repeat.
pub const REPEAT_TOL: f64 = 0.01;

/// What the learner knows of the inputs' cycle.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub enum CycleStatus {
    /// Not yet two of the longest periods of samples.
    #[default]
    Unknown,
    /// The inputs repeat: a period and its tasks are known.
    Repeating,
    /// The inputs do not repeat within the searched periods.
    NotRepeating,
}

/// A detected cycle: its period, where it starts and its Fourier tasks.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct LearnedCycle {
    /// Period [s].
    pub period: f64,
    /// Start of the fitted period [s] (phase 0 of the series).
    pub start: f64,
    /// The normalised squared difference at the period (0: exactly periodic).
    pub difference: f64,
    /// Largest |x − series| over the samples of the period, relative to the signal's range.
    pub fit_residual: f64,
    /// The fitted tasks: the caller's [`TaskParams`] with the coefficients, the harmonics and
    /// the stroke rate (120 / period) of the cycle; its phase is β = Ω t + [`Self::phase0`].
    pub tasks: TaskParams,
}

impl LearnedCycle {
    /// β0 of the learned series [rad]: β = 2π (t − start) / period.
    pub fn phase0(&self) -> f64 {
        -2.0 * std::f64::consts::PI * self.start / self.period
    }
}

/// The sample ring and the period search (module header).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct InputCycle {
    t: Vec<f64>,
    x: Vec<[f64; 7]>,
    /// Index of the oldest sample.
    head: usize,
    len: usize,
    /// Smallest spacing of kept samples [s].
    spacing: f64,
    /// The prior period T0 [s].
    prior: f64,
    /// Scratch of the search (uniform resampling of the window) and of the fit.
    #[serde(skip)]
    grid: Vec<[f64; 7]>,
    /// What the last detection found.
    status: CycleStatus,
    last: Option<LearnedCycle>,
}

impl InputCycle {
    /// A learner for the prior period `prior` [s] (120 / `task.strokeRate`).
    pub fn new(prior: f64) -> Self {
        let mut c = Self {
            t: vec![0.0; CAPACITY],
            x: vec![[0.0; 7]; CAPACITY],
            head: 0,
            len: 0,
            spacing: 0.0,
            prior: 1.0,
            grid: vec![[0.0; 7]; GRID.max(FIT_GRID)],
            status: CycleStatus::Unknown,
            last: None,
        };
        c.set_prior(prior);
        c
    }

    /// Changes the prior period [s] (a new `task.strokeRate`); the samples are kept.
    pub fn set_prior(&mut self, prior: f64) {
        self.prior = prior;
        self.spacing = 2.5 * self.t_max() / CAPACITY as f64;
    }

    /// The prior period T0 [s].
    pub fn prior(&self) -> f64 {
        self.prior
    }

    /// Longest period searched [s].
    pub fn t_max(&self) -> f64 {
        self.prior * PRIOR_SPAN
    }

    /// Shortest period searched [s].
    pub fn t_min(&self) -> f64 {
        self.prior / PRIOR_SPAN
    }

    /// Forgets every sample (a reset, or inputs that jumped in time).
    pub fn clear(&mut self) {
        self.head = 0;
        self.len = 0;
        self.status = CycleStatus::Unknown;
        self.last = None;
    }

    /// The number of samples held.
    pub fn len(&self) -> usize {
        self.len
    }

    /// Whether no sample is held.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// What the last detection found.
    pub fn status(&self) -> CycleStatus {
        self.status
    }

    /// The last cycle found, when the inputs repeat.
    pub fn last(&self) -> Option<&LearnedCycle> {
        self.last.as_ref()
    }

    fn at(&self, i: usize) -> (f64, &[f64; 7]) {
        let j = (self.head + i) % CAPACITY;
        (self.t[j], &self.x[j])
    }

    /// Records the inputs `x` at `t` [s]. A time before the newest sample clears the ring
    /// first (the inputs restarted); a time within `spacing` of it is dropped.
    pub fn push(&mut self, t: f64, x: &[f64; 7]) {
        if self.len > 0 {
            let (newest, _) = self.at(self.len - 1);
            if t < newest {
                self.clear();
            } else if t - newest < self.spacing {
                return;
            }
        }
        let j = (self.head + self.len) % CAPACITY;
        self.t[j] = t;
        self.x[j] = *x;
        if self.len < CAPACITY {
            self.len += 1;
        } else {
            self.head = (self.head + 1) % CAPACITY;
        }
    }

    /// The span of the samples held [s].
    pub fn span(&self) -> f64 {
        if self.len < 2 {
            return 0.0;
        }
        self.at(self.len - 1).0 - self.at(0).0
    }

    /// Linear interpolation of the samples at `t`, from sample index `from` on (returns the
    /// value and the index of the interval's left end, to resume from).
    fn sample(&self, t: f64, mut from: usize) -> ([f64; 7], usize) {
        while from + 2 < self.len && self.at(from + 1).0 <= t {
            from += 1;
        }
        let (t0, x0) = self.at(from);
        let (t1, x1) = self.at((from + 1).min(self.len - 1));
        let w = if t1 > t0 {
            ((t - t0) / (t1 - t0)).clamp(0.0, 1.0)
        } else {
            0.0
        };
        let mut v = [0.0; 7];
        for i in 0..7 {
            v[i] = x0[i] + w * (x1[i] - x0[i]);
        }
        (v, from)
    }

    /// Resamples [a, b] on `n` uniform points into the scratch grid (`periodic`: b excluded).
    fn resample(&mut self, a: f64, b: f64, n: usize, periodic: bool) {
        let step = (b - a) / if periodic { n as f64 } else { (n - 1) as f64 };
        let mut from = 0;
        for m in 0..n {
            let (v, f) = self.sample(a + step * m as f64, from);
            from = f;
            self.grid[m] = v;
        }
    }

    /// Searches the period and fits the cycle (module header) at the newest sample, for the
    /// series with `template`'s harmonics (at least 1). Returns what it found (also kept).
    pub fn detect(&mut self, template: &TaskParams) -> CycleStatus {
        let t_max = self.t_max();
        if self.len < 16 || self.span() < 2.0 * t_max {
            self.status = CycleStatus::Unknown;
            self.last = None;
            return self.status;
        }
        let t_end = self.at(self.len - 1).0;
        self.resample(t_end - 2.0 * t_max, t_end, GRID, false);
        let delta = 2.0 * t_max / (GRID - 1) as f64;
        // scale of each signal: its range over the window
        let mut lo = [f64::INFINITY; 7];
        let mut hi = [f64::NEG_INFINITY; 7];
        let mut mean = [0.0; 7];
        for g in &self.grid[..GRID] {
            for i in 0..7 {
                lo[i] = lo[i].min(g[i]);
                hi[i] = hi[i].max(g[i]);
                mean[i] += g[i] / GRID as f64;
            }
        }
        let scale = std::array::from_fn::<f64, 7, _>(|i| {
            let r = hi[i] - lo[i];
            if r > 1e-12 {
                1.0 / r
            } else {
                0.0
            }
        });
        let l_min = (self.t_min() / delta).floor().max(2.0) as usize;
        let l_max = ((t_max / delta).ceil() as usize).min(GRID / 2);
        let first = GRID - GRID / 2;
        let diff = |l: usize| -> f64 {
            let (mut num, mut den) = (0.0, 0.0);
            for m in first..GRID {
                let (a, b) = (&self.grid[m], &self.grid[m - l]);
                for i in 0..7 {
                    let s = scale[i];
                    let (da, db) = ((a[i] - mean[i]) * s, (b[i] - mean[i]) * s);
                    num += (da - db) * (da - db);
                    den += da * da + db * db;
                }
            }
            if den > 0.0 {
                num / den
            } else {
                f64::INFINITY
            }
        };
        let (mut best, mut best_d) = (l_min, f64::INFINITY);
        for l in l_min..=l_max {
            let d = diff(l);
            if d < best_d {
                best = l;
                best_d = d;
            }
        }
        if best_d.is_nan() || best_d >= REPEAT_TOL {
            self.status = CycleStatus::NotRepeating;
            self.last = None;
            return self.status;
        }
        // the parabola through the smallest and its neighbours
        let mut lag = best as f64;
        if best > l_min && best < l_max {
            let (a, b, c) = (diff(best - 1), best_d, diff(best + 1));
            let den = a - 2.0 * b + c;
            if den > 0.0 {
                lag += (0.5 * (a - c) / den).clamp(-0.5, 0.5);
            }
        }
        let period = lag * delta;
        let start = t_end - period;
        // the Fourier fit of the last period
        self.resample(start, t_end, FIT_GRID, true);
        let n = template.harmonics.clamp(1, MAX_HARMONICS) as usize;
        let mut tasks = *template;
        tasks.harmonics = n as u32;
        tasks.stroke_rate = 120.0 / period;
        tasks.higher = [[0.0; N_HIGHER]; 7];
        let two_pi = 2.0 * std::f64::consts::PI;
        for i in 0..7 {
            let c1 = self.grid[..FIT_GRID].iter().map(|g| g[i]).sum::<f64>() / FIT_GRID as f64;
            tasks.set_coefficient(i, 1, c1);
            for k in 1..=n {
                let (mut a, mut b) = (0.0, 0.0);
                for (m, g) in self.grid[..FIT_GRID].iter().enumerate() {
                    let (s, c) = (two_pi * (k * m) as f64 / FIT_GRID as f64).sin_cos();
                    a += g[i] * c;
                    b += g[i] * s;
                }
                tasks.set_coefficient(i, 2 * k, 2.0 * a / FIT_GRID as f64);
                tasks.set_coefficient(i, 2 * k + 1, 2.0 * b / FIT_GRID as f64);
            }
            for k in n + 1..=2 {
                // eq. 2's c4, c5 when fewer harmonics are fitted
                tasks.set_coefficient(i, 2 * k, 0.0);
                tasks.set_coefficient(i, 2 * k + 1, 0.0);
            }
        }
        // the fit's residual over the samples of the period
        let omega = two_pi / period;
        let mut res: f64 = 0.0;
        for j in 0..self.len {
            let (tj, xj) = self.at(j);
            if tj < start {
                continue;
            }
            let beta = omega * (tj - start);
            for i in 0..7 {
                if scale[i] == 0.0 {
                    continue;
                }
                let mut v = tasks.coefficient(i, 1);
                for k in 1..=n {
                    let (s, c) = (k as f64 * beta).sin_cos();
                    v += tasks.coefficient(i, 2 * k) * c + tasks.coefficient(i, 2 * k + 1) * s;
                }
                res = res.max((xj[i] - v).abs() * scale[i]);
            }
        }
        self.status = CycleStatus::Repeating;
        self.last = Some(LearnedCycle {
            period,
            start,
            difference: best_d,
            fit_residual: res,
            tasks,
        });
        self.status
    }
}

/// The scratch grid is not serialised: a deserialised learner gets its own.
impl InputCycle {
    /// Restores the scratch storage after deserialisation.
    pub fn after_deserialize(&mut self) {
        if self.grid.len() < GRID.max(FIT_GRID) {
            self.grid = vec![[0.0; 7]; GRID.max(FIT_GRID)];
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::inverse_kinematics::tasks::fourier_with_phase;

    fn feed(c: &mut InputCycle, p: &TaskParams, phase0: f64, t0: f64, t1: f64, h: f64) {
        let mut t = t0;
        while t <= t1 + 1e-12 {
            let x = fourier_with_phase(p, t, phase0);
            c.push(t, &x.x.map(|j| j.v));
            t += h;
        }
    }

    #[test]
    fn the_period_and_the_tasks_of_fourier_inputs_are_found() {
        // the default technique at 84 and 100 strokes/min, the prior at the default 92
        for (rate, h) in [(84.0, 1e-3), (100.0, 1e-3), (92.0, 7e-3)] {
            let p = TaskParams {
                stroke_rate: rate,
                ..Default::default()
            };
            let mut c = InputCycle::new(120.0 / 92.0);
            feed(&mut c, &p, 0.3, 0.0, 6.0, h);
            assert_eq!(c.detect(&TaskParams::default()), CycleStatus::Repeating);
            let l = c.last().unwrap();
            let want = 120.0 / rate;
            println!(
                "{rate} /min, steps of {h} s: period {:.6} s (signals' {want:.6} s), \
                 difference {:.1e}, fit residual {:.1e}",
                l.period, l.difference, l.fit_residual
            );
            assert!(
                (l.period - want).abs() < 1e-4 * want,
                "{rate}: period {} s, signals' {want} s",
                l.period
            );
            assert!(l.difference < 1e-3, "{}", l.difference);
            // the series reproduces the inputs over the last period
            assert!(
                l.fit_residual < 1e-3,
                "{rate}: fit residual {}",
                l.fit_residual
            );
            let t = 5.9;
            let a = fourier_with_phase(&p, t, 0.3);
            let b = fourier_with_phase(&l.tasks, t, l.phase0());
            for i in 0..7 {
                assert!((a.x[i].v - b.x[i].v).abs() < 1e-3, "{rate} {i}");
            }
        }
    }

    #[test]
    fn inputs_that_do_not_repeat_are_said_to_and_too_few_samples_are_unknown() {
        let mut c = InputCycle::new(120.0 / 92.0);
        let p = TaskParams::default();
        feed(&mut c, &p, 0.0, 0.0, 1.0, 1e-3);
        assert_eq!(c.detect(&p), CycleStatus::Unknown);
        // a chirp: the rate doubles over the window
        let mut c = InputCycle::new(120.0 / 92.0);
        let mut t = 0.0;
        while t < 6.0 {
            let phase = 2.0 * std::f64::consts::PI * (0.5 * t + 0.15 * t * t);
            let mut x = [0.0; 7];
            for (i, v) in x.iter_mut().enumerate() {
                *v = (phase + i as f64).sin() * 0.1;
            }
            c.push(t, &x);
            t += 1e-3;
        }
        assert_eq!(c.detect(&p), CycleStatus::NotRepeating);
        assert!(c.last().is_none());
    }

    #[test]
    fn the_ring_keeps_the_window_whatever_the_step_and_restarts_on_a_time_going_back() {
        let p = TaskParams::default();
        let mut c = InputCycle::new(120.0 / 92.0);
        // 0.1 ms steps for 6 s: 60 000 samples, of which the ring keeps those spaced
        feed(&mut c, &p, 0.0, 0.0, 6.0, 1e-4);
        assert!(c.span() >= 2.0 * c.t_max(), "{}", c.span());
        assert_eq!(c.detect(&p), CycleStatus::Repeating);
        c.push(1.0, &[0.0; 7]);
        assert_eq!(c.len(), 1);
    }
}
