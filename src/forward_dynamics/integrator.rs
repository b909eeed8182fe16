//! Embedded Runge–Kutta integration of the trolley and the air-brake shaft with located mode
//! switches: each crossing is located inside the communication step by root finding on its
//! indicator (`docs/MODEL.md`, section 8 "Integrator").
//!
//! **State** y = [q26, q̇26, q29, ω, W_R, W_L, W_B, φ_R, φ_L, φ̇_R, φ̇_L, V_R, V_L, W_D] with,
//! in the mode of the state,
//!
//! y′ = [q̇26, q̈26, ω_shaft, ω̇, τ_R R φ̇_R, τ_L R φ̇_L, −τ29 ω_shaft,
//!       φ̇_R, φ̇_L, φ̈_R, φ̈_L, τ_R ℓ̇_R, τ_L ℓ̇_L, Σ D_i],
//!
//! the last seven with compliant ropes only (pulley angles and speeds, the ropes' work on the tip
//! side V_i and the rope damping loss W_D; see [`crate::forward_dynamics::ergometer`]); with rigid
//! ropes their derivatives are 0 and they take no part in the error control, so the rigid
//! integration is the same, operation for operation, as with seven components. A compliant rope's
//! taut/slack switch is an event like a freewheel switch.
//!
//! where ω_shaft is ω (free), φ̇_i (pulley i drives) or 0 (stopped) and ω̇ is τ29(ω)/I29
//! (free), φ̈_i (driving) or 0 (stopped). W_R, W_L (rope work on the pulleys) and W_B (brake
//! dissipation) are quadrature states: they ride along with the trajectory but are not part of
//! the error control, so they never change the step sequence. In a driving mode ω is
//! re-synchronised to φ̇_i after every accepted step and excluded from the error norm (the
//! right-hand side does not depend on it there).
//!
//! **Method**: Dormand–Prince 5(4) (Dormand & Prince 1980; Hairer, Nørsett & Wanner,
//! *Solving ODEs I*, II.4/II.6), first-same-as-last, local extrapolation, with Hairer's
//! 4th-order continuous extension (`contd5` of DOPRI5) as dense output. Error norm
//! ‖err‖ = sqrt(mean_k (err_k / (atol + rtol·max(|y0_k|, |y1_k|)))²) over q26, q̇26, q29 (and ω
//! when free), rtol = atol = `solver.tolerance`; a step is accepted when ‖err‖ ≤ 1 and the
//! next step is h·min(5, max(0.2, 0.9‖err‖^(−1/5))) (no growth right after a rejection),
//! capped by `solver.max_step`. The controller keeps no memory besides `ErgoState::h_next`,
//! so a copy of the state restores the integration bit-identically.
//!
//! **Events**: after each accepted step [t0, t1] every indicator of the mode (see
//! [`crate::forward_dynamics::ergometer::modes`]) is evaluated at `interior_samples` equally spaced
//! dense-output points and at t1, so that a double crossing inside one step is not missed. An
//! indicator fires where it goes from strictly negative to ≥ 0. The earliest crossing is located by
//! the Illinois variant of regula falsi (with bisection whenever the bracket fails to halve) on the
//! indicator of the dense-output state and `source.motion(t)`, until the bracket is narrower than
//! `solver.event_tolerance`; the right end of the bracket (where the indicator has already crossed)
//! becomes the switch time t*. The state moves there, the mode switches with ω continuous (in the
//! new driving mode ω := φ̇_i, when stopped ω := 0), the event counter increments, the derivative
//! is recomputed and integration restarts at t*. Chattering guard: the reverse indicator of the new
//! mode starts at zero (exactly or within roundoff) and is not armed until it has been strictly
//! negative.
//!
//! **Screening** (no search where no indicator can cross): the Runge–Kutta stages already
//! evaluate every indicator at t0 + c_j h (c = 0.2, 0.3, 0.8, 8/9, 1) on the stage states. With
//! the samples g(t0), g(t0 + c_j h) in time order, D_k = max |Δg_k/Δt| over consecutive
//! samples bounds the indicator's rate, and no point of the step is farther than h/4 from a
//! sample, so g_k(t) ≤ max_j g_k(t_j) + h D_k / 4 over the step. When for every indicator all
//! samples are below −m_k, m_k = h D_k / 2 + 1e-9 scale_k (twice the bound, and the stage
//! states' own error well inside it), the step cannot hold a crossing and the dense-output
//! check is skipped; otherwise it runs as above. The located switch times are therefore those
//! of the full check: screening only saves the interior evaluations of steps far from a
//! switch. An indicator of the new
//! mode that is already clearly positive at t* (beyond 1e-12 of its scale) fires at once
//! (a cascade, at most four at one instant).
//!
//! Nothing here allocates: every buffer lives in [`HybridIntegrator`] or on the stack.

use crate::error::SimError;
use crate::forward_dynamics::ergometer::modes::{Switch, MAX_INDICATORS};
use crate::forward_dynamics::ergometer::{
    BrakeMode, ErgoEval, ErgoState, ErgometerModel, Indicators,
};
use crate::inverse_kinematics::motion::{MotionSource, PaddlerMotion, LEFT, RIGHT};

/// Number of integrated components.
const NY: usize = 14;
const I_Q26: usize = 0;
const I_V26: usize = 1;
const I_Q29: usize = 2;
const I_OMEGA: usize = 3;
const I_WR: usize = 4;
const I_WL: usize = 5;
const I_WB: usize = 6;
const I_PHI: [usize; 2] = [7, 8];
const I_DPHI: [usize; 2] = [9, 10];
const I_VTIP: [usize; 2] = [11, 12];
const I_WD: usize = 13;

/// Capacity of `StepReport::events`.
pub const MAX_EVENTS: usize = 32;

/// Internal steps (accepted and rejected) allowed in one `advance` call before it gives up
/// with an error instead of crawling (10⁵ steps for a 1 ms communication step is a step of
/// 10 ns: the motion is not something the model can follow).
pub const MAX_STEPS_PER_ADVANCE: u64 = 100_000;
/// Largest number of interior dense-output points checked per step for double crossings.
pub const MAX_INTERIOR_SAMPLES: usize = 7;
/// Default number of interior dense-output points checked per step.
pub const DEFAULT_INTERIOR_SAMPLES: usize = 3;
/// Largest number of immediate (cascaded) switches at one instant.
pub(crate) const MAX_CASCADE: usize = 4;
/// An indicator of the new mode above this fraction of its scale fires at once.
pub(crate) const CASCADE_THRESHOLD: f64 = 1e-12;

// Dormand–Prince 5(4) tableau.
const C: [f64; 7] = [0.0, 0.2, 0.3, 0.8, 8.0 / 9.0, 1.0, 1.0];
const A: [[f64; 6]; 7] = [
    [0.0; 6],
    [0.2, 0.0, 0.0, 0.0, 0.0, 0.0],
    [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0],
    [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0],
    [
        19372.0 / 6561.0,
        -25360.0 / 2187.0,
        64448.0 / 6561.0,
        -212.0 / 729.0,
        0.0,
        0.0,
    ],
    [
        9017.0 / 3168.0,
        -355.0 / 33.0,
        46732.0 / 5247.0,
        49.0 / 176.0,
        -5103.0 / 18656.0,
        0.0,
    ],
    // The 5th-order weights (FSAL: the last stage is evaluated at the new point).
    [
        35.0 / 384.0,
        0.0,
        500.0 / 1113.0,
        125.0 / 192.0,
        -2187.0 / 6784.0,
        11.0 / 84.0,
    ],
];
/// Error weights: 5th-order minus embedded 4th-order weights.
const E: [f64; 7] = [
    71.0 / 57600.0,
    0.0,
    -71.0 / 16695.0,
    71.0 / 1920.0,
    -17253.0 / 339200.0,
    22.0 / 525.0,
    -1.0 / 40.0,
];
/// Dense-output weights of Hairer's DOPRI5 continuous extension.
const D: [f64; 7] = [
    -12715105075.0 / 11282082432.0,
    0.0,
    87487479700.0 / 32700410799.0,
    -10690763975.0 / 1880347072.0,
    701980252875.0 / 199316789632.0,
    -1453857185.0 / 822651844.0,
    69997945.0 / 29380423.0,
];

/// One located mode switch.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Event {
    /// Switch time t* [s].
    pub time: f64,
    /// Mode before the switch.
    pub from: BrakeMode,
    /// Mode after the switch (equal to `from` for a rope switch).
    pub to: BrakeMode,
    /// What switched: the freewheel mode, or a compliant rope going taut or slack.
    pub switch: Switch,
    /// Value of the firing indicator at t* (≥ 0, within |ġ|·event_tolerance of 0; rad/s or
    /// N·m).
    pub indicator: f64,
    /// State at t*, still in the mode `from` (ω is the shaft speed of that mode), before
    /// the switch.
    pub state: ErgoState,
}

/// What one `advance` call did.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepReport {
    /// Mode switches in time order; the first `n_events` entries are valid.
    pub events: [Event; MAX_EVENTS],
    /// Number of valid entries in `events`.
    pub n_events: usize,
    /// Mode switches beyond the capacity of `events` (handled, not stored).
    pub events_dropped: u64,
    /// Accepted internal steps.
    pub steps: u64,
    /// Rejected internal steps.
    pub rejected: u64,
}

impl Default for StepReport {
    fn default() -> Self {
        Self {
            events: [Event::default(); MAX_EVENTS],
            n_events: 0,
            events_dropped: 0,
            steps: 0,
            rejected: 0,
        }
    }
}

impl StepReport {
    /// The stored events, in time order.
    pub fn events(&self) -> &[Event] {
        &self.events[..self.n_events]
    }

    fn push(&mut self, e: Event) {
        if self.n_events < MAX_EVENTS {
            self.events[self.n_events] = e;
            self.n_events += 1;
        } else {
            self.events_dropped += 1;
        }
    }
}

/// Workspace of the hybrid integrator (allocated once, reused by every `advance`).
#[derive(Debug, Clone)]
pub struct HybridIntegrator {
    /// Interior dense-output points checked per accepted step for double crossings
    /// (clamped to [`MAX_INTERIOR_SAMPLES`]; 0 checks only the step ends).
    pub interior_samples: usize,
    /// Whether steps far from any crossing skip the dense-output check (module header,
    /// "Screening"); on by default. Off, every accepted step is checked.
    pub screening: bool,
    k: [[f64; NY]; 7],
    y0: [f64; NY],
    y1: [f64; NY],
    ys: [f64; NY],
    rcont: [[f64; NY]; 5],
    /// Components integrated: all `NY` with compliant ropes, the first 7 otherwise (the others
    /// then stay 0).
    ny: usize,
    /// Indicator values at the stages of the last attempted step (screening).
    stage_g: [[f64; MAX_INDICATORS]; 7],
    /// Steps whose dense-output event check the screening skipped (statistics).
    pub screened_steps: u64,
    /// Indicator evaluations of the event location (statistics: the regula falsi's cost;
    /// about log2(bracket / tolerance) would mean it had degraded to bisection).
    pub location_evaluations: u64,
    t0: f64,
    t1: f64,
    h: f64,
}

impl Default for HybridIntegrator {
    fn default() -> Self {
        Self::new()
    }
}

/// A candidate crossing: indicator `k` goes from `ga < 0` at `ta` to `gb ≥ 0` at `tb`.
#[derive(Debug, Clone, Copy)]
struct Bracket {
    k: usize,
    ta: f64,
    ga: f64,
    tb: f64,
    gb: f64,
}

/// Refuses an end time that is not finite or before the state's time, and a non-finite
/// state.
fn check_advance(state: &ErgoState, t_end: f64) -> Result<(), SimError> {
    if !t_end.is_finite() || t_end < state.t {
        return Err(integration_error(
            state.t,
            "the end time must be finite and not before the state's time",
        ));
    }
    if !pack(state).iter().all(|v| v.is_finite()) || !state.t.is_finite() {
        return Err(integration_error(state.t, "non-finite state"));
    }
    Ok(())
}

/// The step-size factor of the controller for the error norm `err` of a fifth-order step:
/// 0.9 err^(−1/5), within [0.2, 5].
fn step_factor(err: f64) -> f64 {
    if err == 0.0 {
        5.0
    } else {
        (0.9 * err.powf(-0.2)).clamp(0.2, 5.0)
    }
}

/// The freewheel mode after `switch` from `mode`.
fn brake_target(mode: BrakeMode, switch: Switch) -> BrakeMode {
    match switch {
        Switch::Brake(to) => to,
        _ => mode,
    }
}

fn integration_error(time: f64, reason: &str) -> SimError {
    SimError::Integration {
        time,
        reason: reason.to_string(),
    }
}

fn motion_is_finite(m: &PaddlerMotion) -> bool {
    let vec_ok =
        |v: &[nalgebra::Vector3<f64>; 2]| v.iter().all(|x| x.iter().all(|c| c.is_finite()));
    m.t.is_finite()
        && m.mass.is_finite()
        && m.mass_acc_x.is_finite()
        && vec_ok(&m.tip_pos)
        && vec_ok(&m.tip_vel)
        && vec_ok(&m.tip_acc)
}

fn pack(s: &ErgoState) -> [f64; NY] {
    [
        s.q26,
        s.v26,
        s.q29,
        s.omega,
        s.rope_work[RIGHT],
        s.rope_work[LEFT],
        s.brake_work,
        s.pulley_angle[RIGHT],
        s.pulley_angle[LEFT],
        s.pulley_speed[RIGHT],
        s.pulley_speed[LEFT],
        s.tip_work[RIGHT],
        s.tip_work[LEFT],
        s.damper_work,
    ]
}

fn unpack(base: &ErgoState, t: f64, y: &[f64; NY]) -> ErgoState {
    ErgoState {
        t,
        q26: y[I_Q26],
        v26: y[I_V26],
        q29: y[I_Q29],
        omega: y[I_OMEGA],
        rope_work: [y[I_WR], y[I_WL]],
        brake_work: y[I_WB],
        pulley_angle: [y[I_PHI[RIGHT]], y[I_PHI[LEFT]]],
        pulley_speed: [y[I_DPHI[RIGHT]], y[I_DPHI[LEFT]]],
        tip_work: [y[I_VTIP[RIGHT]], y[I_VTIP[LEFT]]],
        damper_work: y[I_WD],
        ..*base
    }
}

fn rhs(e: &ErgoEval, s: &ErgoState) -> [f64; NY] {
    let mut f = [0.0; NY];
    f[..7].copy_from_slice(&[
        s.v26,
        e.trolley_acc,
        e.shaft_speed,
        e.shaft_acc,
        e.rope_power[RIGHT],
        e.rope_power[LEFT],
        e.brake_power,
    ]);
    if e.compliant {
        for i in [RIGHT, LEFT] {
            f[I_PHI[i]] = s.pulley_speed[i];
            f[I_DPHI[i]] = e.pulley_acc[i];
            f[I_VTIP[i]] = e.tip_power[i];
        }
        f[I_WD] = e.damper_power;
    }
    f
}

/// The state after a switch: the new freewheel mode with ω continuous, or the rope's new
/// taut/slack state.
pub(crate) fn switched(s_root: &ErgoState, e_root: &ErgoEval, switch: Switch) -> ErgoState {
    let to = match switch {
        Switch::Brake(to) => to,
        Switch::Taut(i) | Switch::Slack(i) => {
            let mut s = *s_root;
            s.rope_taut[i] = matches!(switch, Switch::Taut(_));
            s.rope_events += 1;
            return s;
        }
        Switch::None => return *s_root,
    };
    let omega = match to {
        BrakeMode::Free => e_root.shaft_speed,
        BrakeMode::RightDrives => e_root.pulley_speed[RIGHT],
        BrakeMode::LeftDrives => e_root.pulley_speed[LEFT],
        BrakeMode::Stopped => 0.0,
    };
    ErgoState {
        mode: to,
        omega,
        event_count: s_root.event_count + 1,
        ..*s_root
    }
}

impl HybridIntegrator {
    /// A fresh workspace with [`DEFAULT_INTERIOR_SAMPLES`] interior event checks per step.
    pub fn new() -> Self {
        Self {
            interior_samples: DEFAULT_INTERIOR_SAMPLES,
            screening: true,
            k: [[0.0; NY]; 7],
            y0: [0.0; NY],
            y1: [0.0; NY],
            ys: [0.0; NY],
            rcont: [[0.0; NY]; 5],
            ny: NY,
            stage_g: [[0.0; MAX_INDICATORS]; 7],
            screened_steps: 0,
            location_evaluations: 0,
            t0: 0.0,
            t1: 0.0,
            h: 0.0,
        }
    }

    /// Motion at `t`, checked finite.
    fn motion<S: MotionSource>(source: &mut S, t: f64) -> Result<PaddlerMotion, SimError> {
        let m = source.motion(t)?;
        if motion_is_finite(&m) {
            Ok(m)
        } else {
            Err(integration_error(t, "non-finite paddler motion"))
        }
    }

    /// Evaluates the model at (t, y) in the mode of `base`; checks the derivative is finite.
    fn eval_at<S: MotionSource>(
        model: &ErgometerModel,
        source: &mut S,
        base: &ErgoState,
        t: f64,
        y: &[f64; NY],
    ) -> Result<(ErgoState, ErgoEval, [f64; NY]), SimError> {
        let m = Self::motion(source, t)?;
        let s = unpack(base, t, y);
        let e = model.evaluate_core(&s, &m);
        let f = rhs(&e, &s);
        if f.iter().all(|v| v.is_finite()) && e.clutch_torque.is_finite() {
            Ok((s, e, f))
        } else {
            Err(integration_error(
                t,
                "non-finite ergometer dynamics (rope length 0 or invalid state)",
            ))
        }
    }

    /// One Dormand–Prince step of size `h` from (t0, y0) with k[0] = f(t0, y0), ending at
    /// `t1` (= t0 + h, given exactly so the last step lands on t_end). Leaves y1 and k[6];
    /// returns the error norm and the evaluation at t1.
    fn try_step<S: MotionSource>(
        &mut self,
        model: &ErgometerModel,
        source: &mut S,
        base: &ErgoState,
        t0: f64,
        t1: f64,
        h: f64,
    ) -> Result<(f64, ErgoState, ErgoEval), SimError> {
        let mut last = None;
        for stage in 1..7 {
            for c in 0..self.ny {
                let mut acc = 0.0;
                for (j, a) in A[stage].iter().enumerate().take(stage) {
                    acc += a * self.k[j][c];
                }
                self.ys[c] = self.y0[c] + h * acc;
            }
            let t = if stage >= 5 { t1 } else { t0 + C[stage] * h };
            let (s, e, f) = Self::eval_at(model, source, base, t, &self.ys)?;
            self.k[stage] = f;
            self.stage_g[stage] = model.indicators_of(&e).value;
            if stage == 6 {
                last = Some((s, e));
            }
        }
        self.y1 = self.ys;
        let (s1, e1) = last.ok_or_else(|| integration_error(t0, "internal: no last stage"))?;
        let tol = model.solver().tolerance;
        let mut sum = 0.0;
        let mut n = 0.0;
        let compliant = model.compliant();
        for c in [
            I_Q26, I_V26, I_Q29, I_OMEGA, I_PHI[0], I_PHI[1], I_DPHI[0], I_DPHI[1],
        ] {
            if c == I_OMEGA && base.mode != BrakeMode::Free {
                continue;
            }
            if c >= I_PHI[0] && !compliant {
                continue;
            }
            let mut err = 0.0;
            for (j, ej) in E.iter().enumerate() {
                err += ej * self.k[j][c];
            }
            let sc = tol + tol * self.y0[c].abs().max(self.y1[c].abs());
            sum += (h * err / sc).powi(2);
            n += 1.0;
        }
        Ok(((sum / n).sqrt(), s1, e1))
    }

    /// Dense-output coefficients of the accepted step [t0, t1].
    fn prepare_dense(&mut self) {
        let h = self.h;
        for c in 0..self.ny {
            let dy = self.y1[c] - self.y0[c];
            let bspl = h * self.k[0][c] - dy;
            self.rcont[0][c] = self.y0[c];
            self.rcont[1][c] = dy;
            self.rcont[2][c] = bspl;
            self.rcont[3][c] = dy - h * self.k[6][c] - bspl;
            let mut d = 0.0;
            for (j, dj) in D.iter().enumerate() {
                d += dj * self.k[j][c];
            }
            self.rcont[4][c] = h * d;
        }
    }

    /// Dense-output state at time t ∈ [t0, t1] (exact end points).
    fn dense(&self, t: f64) -> [f64; NY] {
        if t == self.t1 {
            return self.y1;
        }
        if t == self.t0 {
            return self.y0;
        }
        let th = (t - self.t0) / self.h;
        let th1 = 1.0 - th;
        let r = &self.rcont;
        let mut y = [0.0; NY];
        for (c, yc) in y.iter_mut().enumerate().take(self.ny) {
            *yc = r[0][c] + th * (r[1][c] + th1 * (r[2][c] + th * (r[3][c] + th1 * r[4][c])));
        }
        y
    }

    /// Indicators of the mode of `base` at time t of the accepted step (dense output).
    fn indicators_at<S: MotionSource>(
        &self,
        model: &ErgometerModel,
        source: &mut S,
        base: &ErgoState,
        t: f64,
    ) -> Result<(Indicators, ErgoState, ErgoEval), SimError> {
        let y = self.dense(t);
        let (s, e, _) = Self::eval_at(model, source, base, t, &y)?;
        let g = model.indicators_of(&e);
        if g.has_nan() {
            return Err(integration_error(t, "non-finite switching indicator"));
        }
        Ok((g, s, e))
    }

    /// Locates the crossing of indicator `b.k` in [ta, tb] to `tol` in time (Illinois
    /// regula falsi, bisection when the bracket does not halve in two iterations). Returns
    /// the right end of the final bracket.
    fn locate<S: MotionSource>(
        &mut self,
        model: &ErgometerModel,
        source: &mut S,
        base: &ErgoState,
        b: Bracket,
        tol: f64,
    ) -> Result<f64, SimError> {
        let (mut ta, mut tb) = (b.ta, b.tb);
        let (mut ga, mut gb) = (b.ga, b.gb);
        // Which end was replaced last: -1 left, +1 right, 0 none.
        let mut side = 0i32;
        // Bracket widths one and two iterations ago.
        let (mut w1, mut w2) = (f64::INFINITY, f64::INFINITY);
        let mut iter = 0;
        while tb - ta > tol && gb != 0.0 {
            iter += 1;
            if iter > 200 {
                return Err(integration_error(ta, "event location did not converge"));
            }
            let width = tb - ta;
            let mut t = if width > 0.5 * w2 {
                0.5 * (ta + tb)
            } else {
                tb - gb * (tb - ta) / (gb - ga)
            };
            let margin = 0.25 * tol.min(width);
            t = t.max(ta + margin).min(tb - margin);
            if !(t > ta && t < tb) {
                break;
            }
            let (g, _, _) = self.indicators_at(model, source, base, t)?;
            self.location_evaluations += 1;
            let gt = g.value[b.k];
            if gt >= 0.0 {
                tb = t;
                gb = gt;
                if side == 1 {
                    ga *= 0.5;
                }
                side = 1;
            } else {
                ta = t;
                ga = gt;
                if side == -1 {
                    gb *= 0.5;
                }
                side = -1;
            }
            w2 = w1;
            w1 = width;
        }
        Ok(tb)
    }

    /// Integrates `state` from `state.t` to exactly `t_end` [s], locating and applying every
    /// mode switch on the way. On error `state` is left at the last accepted point (never
    /// NaN).
    pub fn advance<S: MotionSource>(
        &mut self,
        model: &ErgometerModel,
        state: &mut ErgoState,
        source: &mut S,
        t_end: f64,
    ) -> Result<StepReport, SimError> {
        let mut report = StepReport::default();
        check_advance(state, t_end)?;
        if t_end == state.t {
            return Ok(report);
        }
        let solver = *model.solver();
        self.ny = if model.compliant() { NY } else { I_PHI[0] };
        // the components beyond `ny` are never written by a rigid step: keep them 0
        for c in self.ny..NY {
            self.ys[c] = 0.0;
            self.y1[c] = 0.0;
        }
        let ns = self.interior_samples.min(MAX_INTERIOR_SAMPLES);
        let mut cur = *state;
        self.y0 = pack(&cur);
        let (_, e0, f0) = Self::eval_at(model, source, &cur, cur.t, &self.y0)?;
        self.k[0] = f0;
        let mut g0 = model.indicators_of(&e0);
        let mut h = if cur.h_next > 0.0 {
            cur.h_next
        } else {
            0.01 * solver.tolerance.powf(0.2)
        }
        .min(solver.max_step);
        let mut rejected_last = false;
        loop {
            let t0 = cur.t;
            if t0 >= t_end {
                break;
            }
            let remaining = t_end - t0;
            let h_prop = h;
            let (step, t1, shortened) = if h >= remaining * (1.0 - 1e-12) {
                (remaining, t_end, h > remaining)
            } else {
                (h, t0 + h, false)
            };
            let h_min = 16.0 * f64::EPSILON * t0.abs().max(1.0);
            if step < h_min && t1 != t_end {
                return Err(integration_error(t0, "step size underflow"));
            }
            if report.steps + report.rejected > MAX_STEPS_PER_ADVANCE {
                return Err(integration_error(
                    t0,
                    "too many internal steps in one call (a stiff or discontinuous prescribed \
                     motion?)",
                ));
            }
            let (err, s1, e1) = self.try_step(model, source, &cur, t0, t1, step)?;
            if !err.is_finite() {
                return Err(integration_error(t0, "non-finite error estimate"));
            }
            let fac = step_factor(err);
            if err > 1.0 {
                report.rejected += 1;
                rejected_last = true;
                h = step * fac.min(1.0);
                continue;
            }
            // Accepted.
            report.steps += 1;
            let mut h_new = step * if rejected_last { fac.min(1.0) } else { fac };
            if shortened {
                h_new = h_new.max(h_prop);
            }
            h = h_new.min(solver.max_step);
            rejected_last = false;
            self.t0 = t0;
            self.t1 = t1;
            self.h = step;
            // In a driving mode the shaft is slaved to the pulley.
            if let Some(i) = cur.mode.driving_pulley() {
                self.y1[I_OMEGA] = e1.pulley_speed[i];
            }
            self.prepare_dense();
            let g1 = model.indicators_of(&e1);
            if g1.has_nan() {
                return Err(integration_error(t1, "non-finite switching indicator"));
            }
            match self.find_event(model, source, &cur, &g0, &g1, ns)? {
                None => {
                    cur = ErgoState {
                        h_next: h,
                        ..unpack(&cur, t1, &self.y1)
                    };
                    debug_assert_eq!(cur.t, s1.t);
                    self.y0 = self.y1;
                    self.k[0] = self.k[6];
                    g0 = g1;
                }
                Some((k, t_star)) => {
                    let (s_new, f_new, g_new) =
                        self.switch_at(model, source, &cur, k, t_star, &mut report)?;
                    self.k[0] = f_new;
                    g0 = g_new;
                    cur = ErgoState { h_next: h, ..s_new };
                }
            }
            *state = cur;
        }
        state.h_next = h;
        Ok(report)
    }

    /// Screening (module header): whether no indicator can reach zero inside the accepted
    /// step, from its values at t0, at the stages and at t1.
    fn cannot_cross(&self, g0: &Indicators, g1: &Indicators) -> bool {
        let h = self.t1 - self.t0;
        // stage order in time: c = 0, 0.2, 0.3, 0.8, 8/9, 1 (stages 5 and 6 both at t1; the
        // last is the accepted end point)
        const ORDER: [usize; 5] = [1, 2, 3, 4, 6];
        for k in 0..g0.len {
            let mut prev_t = 0.0;
            let mut prev_g = g0.value[k];
            let mut gmax = prev_g;
            let mut rate = 0.0f64;
            for &j in &ORDER {
                let g = if j == 6 {
                    g1.value[k]
                } else {
                    self.stage_g[j][k]
                };
                let c = C[j];
                rate = rate.max((g - prev_g).abs() / ((c - prev_t) * h));
                gmax = gmax.max(g);
                prev_t = c;
                prev_g = g;
            }
            let margin = 0.5 * h * rate + 1e-9 * g0.scale[k].max(g1.scale[k]);
            let below = gmax < -margin; // false as well when anything is NaN
            if !below {
                return false;
            }
        }
        true
    }

    /// Applies the switch `k` located at `t_star` (inside the step just accepted from `cur`):
    /// the state at the root with ω continuous, the event reported, the new mode; then every
    /// switch that the new mode's indicators already call for at `t_star` (above
    /// [`CASCADE_THRESHOLD`] of their scale; at most [`MAX_CASCADE`]). Returns the state after
    /// the last switch, its derivative and its indicators, from which integration restarts.
    fn switch_at<S: MotionSource>(
        &mut self,
        model: &ErgometerModel,
        source: &mut S,
        cur: &ErgoState,
        k: usize,
        t_star: f64,
        report: &mut StepReport,
    ) -> Result<(ErgoState, [f64; NY], Indicators), SimError> {
        let (g_root, mut s_root, e_root) = self.indicators_at(model, source, cur, t_star)?;
        s_root.omega = e_root.shaft_speed;
        let switch = g_root.target[k];
        report.push(Event {
            time: t_star,
            from: cur.mode,
            to: brake_target(cur.mode, switch),
            switch,
            indicator: g_root.value[k],
            state: s_root,
        });
        let mut s_new = switched(&s_root, &e_root, switch);
        let mut cascade = 0;
        loop {
            self.y0 = pack(&s_new);
            let (_, e, f) = Self::eval_at(model, source, &s_new, t_star, &self.y0)?;
            let g = model.indicators_of(&e);
            if g.has_nan() {
                return Err(integration_error(t_star, "non-finite indicator"));
            }
            let fire = (0..g.len).find(|&j| g.value[j] > CASCADE_THRESHOLD * g.scale[j]);
            let Some(j) = fire else {
                return Ok((s_new, f, g));
            };
            cascade += 1;
            if cascade > MAX_CASCADE {
                return Err(integration_error(t_star, "air-brake mode chattering"));
            }
            let mut s_before = s_new;
            s_before.omega = e.shaft_speed;
            report.push(Event {
                time: t_star,
                from: s_new.mode,
                to: brake_target(s_new.mode, g.target[j]),
                switch: g.target[j],
                indicator: g.value[j],
                state: s_before,
            });
            s_new = switched(&s_before, &e, g.target[j]);
        }
    }

    /// Earliest crossing in the accepted step [t0, t1]: indicator index and switch time.
    fn find_event<S: MotionSource>(
        &mut self,
        model: &ErgometerModel,
        source: &mut S,
        base: &ErgoState,
        g0: &Indicators,
        g1: &Indicators,
        ns: usize,
    ) -> Result<Option<(usize, f64)>, SimError> {
        let (t0, t1) = (self.t0, self.t1);
        let len = g0.len;
        if self.screening && self.cannot_cross(g0, g1) {
            self.screened_steps += 1;
            return Ok(None);
        }
        // Sample times and indicator values: t0, interior points, t1.
        let mut ts = [0.0; MAX_INTERIOR_SAMPLES + 2];
        let mut gs = [[0.0; MAX_INDICATORS]; MAX_INTERIOR_SAMPLES + 2];
        ts[0] = t0;
        gs[0] = g0.value;
        for j in 1..=ns {
            let t = t0 + (t1 - t0) * (j as f64 / (ns + 1) as f64);
            ts[j] = t;
            gs[j] = self.indicators_at(model, source, base, t)?.0.value;
        }
        ts[ns + 1] = t1;
        gs[ns + 1] = g1.value;
        let mut brackets = [None::<Bracket>; MAX_INDICATORS];
        for (k, slot) in brackets.iter_mut().enumerate().take(len) {
            let mut armed = gs[0][k] < 0.0;
            for j in 1..=ns + 1 {
                let g = gs[j][k];
                if armed && g >= 0.0 {
                    *slot = Some(Bracket {
                        k,
                        ta: ts[j - 1],
                        ga: gs[j - 1][k],
                        tb: ts[j],
                        gb: g,
                    });
                    break;
                }
                if g < 0.0 {
                    armed = true;
                }
            }
        }
        let tol = model.solver().event_tolerance;
        let mut best: Option<(usize, f64)> = None;
        // Locate the candidates in order of their bracket start; a later bracket can only
        // win if it starts before the best root found so far.
        let mut order = [0usize; MAX_INDICATORS];
        for (k, o) in order.iter_mut().enumerate() {
            *o = k;
        }
        // Ties keep the indicator order of the mode (see `ergometer::modes`).
        order[..len].sort_unstable_by(|&a, &b| {
            let ka = brackets[a].map_or(f64::INFINITY, |x| x.ta);
            let kb = brackets[b].map_or(f64::INFINITY, |x| x.ta);
            ka.total_cmp(&kb).then(a.cmp(&b))
        });
        for &k in &order[..len] {
            let Some(b) = brackets[k] else { continue };
            if let Some((_, tb)) = best {
                if b.ta >= tb {
                    continue;
                }
            }
            let t = self.locate(model, source, base, b, tol)?;
            if best.is_none_or(|(_, tb)| t < tb) {
                best = Some((k, t));
            }
        }
        Ok(best)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dormand_prince_tableau_is_consistent() {
        for (i, row) in A.iter().enumerate().take(6) {
            let sum: f64 = row.iter().sum();
            assert!(
                (sum - C[i]).abs() < 1e-15,
                "row {i}: Σa = {sum}, c = {}",
                C[i]
            );
        }
        let b: f64 = A[6].iter().sum();
        assert!((b - 1.0).abs() < 1e-15);
        // The error weights and the dense-output weights annihilate constants.
        assert!(E.iter().sum::<f64>().abs() < 1e-16);
        assert!(D.iter().sum::<f64>().abs() < 1e-14);
        // Order conditions of the 5th-order weights up to order 3: Σ b c = 1/2, Σ b c² = 1/3.
        let bc: f64 = (0..6).map(|j| A[6][j] * C[j]).sum();
        let bc2: f64 = (0..6).map(|j| A[6][j] * C[j] * C[j]).sum();
        assert!((bc - 0.5).abs() < 1e-15 && (bc2 - 1.0 / 3.0).abs() < 1e-15);
    }

    /// A non-finite value in any one field of the motion is caught (each field alone, every
    /// component of the tip vectors), and a finite motion passes.
    #[test]
    fn a_non_finite_motion_field_is_caught_wherever_it_is() {
        use nalgebra::Vector3;
        let ok = PaddlerMotion {
            t: 0.5,
            tip_pos: [Vector3::new(1.0, -0.5, 0.4), Vector3::new(0.9, 0.6, 0.3)],
            tip_vel: [Vector3::new(0.1, 0.2, 0.3); 2],
            tip_acc: [Vector3::new(-1.0, 2.0, 0.5); 2],
            mass: 80.0,
            mass_acc_x: 12.0,
        };
        assert!(motion_is_finite(&ok));
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            let mut cases = Vec::new();
            let mut m = ok;
            m.t = bad;
            cases.push(m);
            let mut m = ok;
            m.mass = bad;
            cases.push(m);
            let mut m = ok;
            m.mass_acc_x = bad;
            cases.push(m);
            for side in 0..2 {
                for i in 0..3 {
                    for field in 0..3 {
                        let mut m = ok;
                        let v = [&mut m.tip_pos, &mut m.tip_vel, &mut m.tip_acc];
                        v[field][side][i] = bad;
                        cases.push(m);
                    }
                }
            }
            assert_eq!(cases.len(), 21);
            for (k, m) in cases.iter().enumerate() {
                assert!(!motion_is_finite(m), "case {k} with {bad}");
            }
        }
    }

    #[test]
    fn dense_output_interpolates_a_quartic_exactly() {
        // y' = 4 t³ has stages k_j = 4 (t0 + c_j h)³; a 4th-order continuous extension
        // reproduces y = t⁴ at every θ.
        let mut w = HybridIntegrator::new();
        let (t0, h) = (0.3, 0.2);
        for (j, c) in C.iter().enumerate() {
            let t: f64 = t0 + c * h;
            w.k[j] = [4.0 * t.powi(3); NY];
        }
        w.y0 = [t0.powi(4); NY];
        w.y1 = [(t0 + h).powi(4); NY];
        w.t0 = t0;
        w.t1 = t0 + h;
        w.h = h;
        w.prepare_dense();
        for th in [0.0, 0.1, 0.37, 0.5, 0.93, 1.0] {
            let t: f64 = t0 + th * h;
            let y = w.dense(t);
            assert!(
                (y[0] - t.powi(4)).abs() < 1e-15,
                "θ = {th}: {} vs {}",
                y[0],
                t.powi(4)
            );
        }
    }
}
