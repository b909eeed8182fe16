//! The simulation API, with no FMI in it: build from parameters, step, read outputs,
//! snapshot/restore, reset.
//!
//! One communication step [t, t + h]:
//! 1. the task provider is fixed for the step (Fourier, or for the External source the
//!    quadratic through the inputs held at t, with the caller's derivatives or the
//!    differentiator's estimates);
//! 2. the hybrid integrator advances the trolley and shaft to t + h, evaluating the
//!    prescribed motion (IK + RNEA root row) wherever it needs it and locating every mode
//!    switch;
//! 3. at t + h the kinematics, the ergometer quantities and the inverse dynamics are
//!    evaluated once more for the outputs.
//!
//! **Roles.** The same simulation runs the monolith ([`Role::Monolith`], steps 1–3) or the
//! paddler side of the split system ([`Role::Paddler`], the KayakPaddler FMU): there step 2
//! is another model's, the integrator is not used, and the trolley's motion and the rope
//! forces at the output instant are given ([`TrolleyResponse`], set by
//! [`Simulation::set_response`]). The inverse dynamics of step 3 then uses them as they are
//! (q26, q̇26, q̈26 and the tip forces replace the integrated ones), so those outputs depend
//! directly on them; the tip kinematics and Σ m_b a_b,x of [`crate::outputs::CouplingOutputs`]
//! do not.
//!
//! **Differentiator** (External source without derivatives): the derivatives at the newest
//! sample t_k come from the quadratic through the last three samples (second-order backward
//! differences on a non-uniform grid); with two samples the slope of the last interval and no
//! curvature; with one sample zero. Derivatives supplied by the caller take precedence, per
//! signal and per order, for the coming step only.

use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Arc;

use serde::{Deserialize, Serialize};

use crate::error::SimError;
use crate::forward_dynamics::ergometer::modes::Switch;
use crate::forward_dynamics::ergometer::{ErgoEval, ErgoState, ErgometerModel};
use crate::forward_dynamics::integrator::{HybridIntegrator, StepReport};
use crate::inverse_dynamics::{inverse_dynamics, ContactForces, ContactSolver};
use crate::inverse_kinematics::input_cycle::{CycleStatus, InputCycle};
use crate::inverse_kinematics::motion::{PaddlerMotion, TrolleyResponse};
use crate::inverse_kinematics::motion_cache::MotionCache;
use crate::inverse_kinematics::paddler::{IkStats, InterpolatedSource, MotionNode, TaskProvider};
use crate::inverse_kinematics::solver::{IkSolver, Kinematics, Reference, WarmStart};
use crate::inverse_kinematics::task_table::TaskTable;
use crate::inverse_kinematics::tasks::{cycle_frequency, follow_athlete, Tasks};
use crate::inverse_kinematics::whole_cycle::WholeCycle;
use crate::multibody::kinematics::center_of_mass;
use crate::multibody::model::Model;
use crate::multibody::{Data, VecQ};
use crate::outputs::Outputs;
use crate::params::{ExternalReference, Resolution};
use crate::params::{Params, TaskSource, N_PADDLER, TASK_NAMES};

mod me;
pub use me::{
    MeEvent, MeSwitch, ME_ARM_FRACTION, ME_DERIVATIVE_DEPENDENCIES, ME_NOMINALS, ME_NX, ME_NZ,
};

/// Maximum number of mode switches reported by one `step` (more are counted in
/// `StepInfo::switches_dropped`).
pub const MAX_SWITCHES_PER_STEP: usize = 32;

/// Warning bit: the task became unreachable (residual above tolerance) in this step.
pub const WARN_TASK_UNREACHABLE: u32 = 1;
/// Warning bit: an inverse-kinematics branch jump (fold) was detected in this step.
pub const WARN_IK_JUMP: u32 = 2;
/// Warning bit: a rope went slack (negative tension) in this step.
pub const WARN_ROPE_SLACK: u32 = 4;
/// Warning bit: the seat's vertical force went negative in this step.
pub const WARN_SEAT_LIFT: u32 = 8;
/// Warning bit: the trolley left the rail travel in this step.
pub const WARN_RAIL: u32 = 16;
/// Warning bit: the pseudo-inverse's contact system became singular in this step.
pub const WARN_CONTACT_SINGULAR: u32 = 32;

/// Warning bit: the whole-cycle resolution failed, and the motion follows the pointwise
/// criterion (`Simulation::cycle_failure` tells why).
pub const WARN_CYCLE_FALLBACK: u32 = 64;

/// Warning bit: the whole-cycle homotopy changed branch (a fold of the family between the
/// default technique and the tasks): the motion solves the tasks on another branch.
pub const WARN_CYCLE_BRANCH: u32 = 128;

/// Warning bit: the whole-cycle resolution of the tasks learned from the inputs failed; the
/// motion keeps following the reference in force (`ik.externalReference` = 1).
pub const WARN_LEARNED_CYCLE: u32 = 512;

/// Warning bit: a joint acceleration went above
/// [`crate::inverse_kinematics::paddler::JOINT_ACC_ARTEFACT`] in this step (an artefact of the
/// motion's resolution; `diagnostics.ikArtefacts`).
pub const WARN_IK_ARTEFACT: u32 = 256;

/// Human-readable text of each warning bit.
pub const WARNING_TEXT: [(u32, &str); 10] = [
    (
        WARN_TASK_UNREACHABLE,
        "the kinematic task is unreachable: closest pose used, see diagnostics.taskResidual",
    ),
    (
        WARN_IK_JUMP,
        "inverse-kinematics branch jump (fold): the pose jumped to another solution branch",
    ),
    (
        WARN_ROPE_SLACK,
        "a rope went slack: a rigid rope's tension is negative (the taut-rope assumption fails), a compliant rope carries no force (diagnostics.ropeSlack)",
    ),
    (
        WARN_SEAT_LIFT,
        "the seat's vertical force is negative: the paddler would lift off the seat",
    ),
    (WARN_RAIL, "the trolley left its rail travel"),
    (
        WARN_CONTACT_SINGULAR,
        "the contact system is singular: least-squares contact forces, see the root residual",
    ),
    (
        WARN_CYCLE_FALLBACK,
        "the whole-cycle resolution of the redundancy failed (no convergence of its homotopy, or a jump between neighbouring phase nodes): the motion follows the pointwise criterion (ik.resolution = 0), see docs/MODEL.md",
    ),
    (
        WARN_CYCLE_BRANCH,
        "the whole-cycle homotopy from the default technique crossed a fold: the motion is a whole-cycle solution of the tasks on another branch, not the continuation of the default technique's",
    ),
    (
        WARN_IK_ARTEFACT,
        "a joint acceleration went above 300 rad/s^2, which no paddler reaches: an artefact of the motion's resolution (see diagnostics.ikArtefacts)",
    ),
    (
        WARN_LEARNED_CYCLE,
        "the whole-cycle resolution of the tasks learned from the inputs failed: the motion keeps following the reference in force",
    ),
];

/// One air-brake mode switch located inside a step.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ModeSwitch {
    /// Time of the switch [s].
    pub time: f64,
    /// Mode before (0 free, 1 right drives, 2 left drives, 3 stopped).
    pub from: i32,
    /// Mode after.
    pub to: i32,
    /// Trolley position [m], velocity [m/s], shaft angle [rad] and the shaft speed of the mode
    /// before [rad/s] at the switch (the Model Exchange states, see [`ME_NX`]).
    pub state: [f64; ME_NX],
}

/// Bound on the work of one communication step: at most this many kinematic nodes (one
/// inverse-kinematics solution each, every `solver.kinematicsStep`). At the default 2 ms it is
/// 500 s of paddling, about 8 s of CPU at the 32 µs per node measured in a release build
/// (16 ms per simulated second in 1 ms communication steps). A longer step is refused before any work ([`Simulation::max_step`]).
pub const MAX_NODES_PER_STEP: u64 = 250_000;

/// Bound on the integrator's internal steps (accepted and rejected) in one communication
/// step, about 3 s of CPU (measured: 3.2 s for 10⁶ steps of at most 1 µs). A step within
/// [`MAX_NODES_PER_STEP`] reaches it only if its nodes average more than 4 integrator steps
/// (the default `solver.maxStep` is 5 nodes long); a step that needs
/// more (a tiny `solver.maxStep`, a motion the trolley cannot follow) ends early at the last
/// node reached ([`StepInfo::ended_early`]): the state there is consistent and the caller
/// can go on from it.
pub const MAX_INTEGRATOR_STEPS_PER_STEP: u64 = 1_000_000;

/// The longest communication step [s] for kinematic nodes every `kinematics_step` [s]:
/// [`MAX_NODES_PER_STEP`] of them.
pub fn max_step_for(kinematics_step: f64) -> f64 {
    MAX_NODES_PER_STEP as f64 * kinematics_step
}

/// What happened during one `step`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct StepInfo {
    /// Mode switches in time order (the first `n_switches` entries are valid).
    pub switches: [ModeSwitch; MAX_SWITCHES_PER_STEP],
    /// Number of valid entries of `switches`.
    pub n_switches: usize,
    /// Mode switches beyond the capacity of `switches`.
    pub switches_dropped: usize,
    /// Warning bits (`WARN_*`) of excursions that started in this step.
    pub warnings: u32,
    /// The step ended before its end time, at a kinematic node, because its integrator steps
    /// passed [`MAX_INTEGRATOR_STEPS_PER_STEP`]; the simulation's time is where it ended.
    pub ended_early: bool,
}

impl StepInfo {
    /// Records the freewheel switches of an integrator report (a compliant rope's taut/slack
    /// switches are not freewheel switches), counting those beyond the capacity as dropped.
    pub(crate) fn record_switches(&mut self, report: &StepReport) {
        for e in report.events() {
            if !matches!(e.switch, Switch::Brake(_)) {
                continue;
            }
            if self.n_switches < MAX_SWITCHES_PER_STEP {
                let s = &e.state;
                self.switches[self.n_switches] = ModeSwitch {
                    time: e.time,
                    from: e.from.code(),
                    to: e.to.code(),
                    state: [s.q26, s.v26, s.q29, s.omega],
                };
                self.n_switches += 1;
            } else {
                self.switches_dropped += 1;
            }
        }
        self.switches_dropped += report.events_dropped as usize;
    }
}

impl StepInfo {
    /// The valid mode switches.
    pub fn switches(&self) -> &[ModeSwitch] {
        &self.switches[..self.n_switches]
    }
    /// The texts of the warnings raised in this step.
    pub fn warning_texts(&self) -> impl Iterator<Item = &'static str> + '_ {
        WARNING_TEXT
            .iter()
            .filter(move |(bit, _)| self.warnings & bit != 0)
            .map(|(_, t)| *t)
    }
}

/// What a [`Simulation`] computes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub enum Role {
    /// Paddler, trolley and air brake together (the KayakErgometer FMU).
    #[default]
    Monolith,
    /// The paddler alone, the trolley's motion and the rope forces given (KayakPaddler).
    Paddler,
}

/// Task input values with optional time derivatives, for the External task source.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct TaskInputs {
    /// The seven task values in `TASK_NAMES` order (m, rad).
    pub value: [f64; 7],
    /// First time derivatives (used when `has_d1`).
    pub d1: [f64; 7],
    /// Second time derivatives (used when `has_d2`).
    pub d2: [f64; 7],
    /// Whether `d1` was supplied by the caller for the coming step.
    pub has_d1: [bool; 7],
    /// Whether `d2` was supplied by the caller for the coming step.
    pub has_d2: [bool; 7],
}

impl TaskInputs {
    /// The values of `tasks` with their exact first and second derivatives (as a master that
    /// sets input derivatives gives them).
    pub fn with_derivatives(tasks: &Tasks) -> Self {
        let mut i = Self::default();
        for k in 0..7 {
            i.value[k] = tasks.x[k].v;
            i.d1[k] = tasks.x[k].d;
            i.d2[k] = tasks.x[k].dd;
            i.has_d1[k] = true;
            i.has_d2[k] = true;
        }
        i
    }
}

/// The last three input samples of the External source (newest last).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct InputHistory {
    /// Sample times [s].
    pub t: [f64; 3],
    /// Sample values.
    pub x: [[f64; 7]; 3],
    /// Number of valid samples (0..=3).
    pub n: usize,
}

impl InputHistory {
    /// Records the sample at `t` (replacing the newest one when `t` repeats).
    pub fn push(&mut self, t: f64, x: &[f64; 7]) {
        if self.n > 0 && self.t[2] == t {
            self.x[2] = *x;
            return;
        }
        self.t = [self.t[1], self.t[2], t];
        self.x = [self.x[1], self.x[2], *x];
        self.n = (self.n + 1).min(3);
    }
    /// Estimated first and second derivatives of signal `k` at the newest sample.
    pub fn derivatives(&self, k: usize) -> (f64, f64) {
        match self.n {
            0 | 1 => (0.0, 0.0),
            2 => {
                let h = self.t[2] - self.t[1];
                ((self.x[2][k] - self.x[1][k]) / h, 0.0)
            }
            _ => {
                // quadratic through (t0, x0), (t1, x1), (t2, x2), differentiated at t2
                let (t0, t1, t2) = (self.t[0], self.t[1], self.t[2]);
                let (x0, x1, x2) = (self.x[0][k], self.x[1][k], self.x[2][k]);
                let d01 = (x1 - x0) / (t1 - t0);
                let d12 = (x2 - x1) / (t2 - t1);
                let c = (d12 - d01) / (t2 - t0);
                (d12 + c * (t2 - t1), 2.0 * c)
            }
        }
    }
}

/// Complete, plain, serde-serialisable state of a simulation.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Snapshot {
    /// Format version of this structure.
    pub version: u32,
    /// Parameters in force.
    pub params: Params,
    /// Start time [s].
    pub start_time: f64,
    /// Inputs given at the start (External source).
    pub initial_inputs: TaskInputs,
    /// Trolley and air-brake state.
    pub ergo: ErgoState,
    /// IK warm start.
    pub warm: WarmStart,
    /// Task provider in force.
    pub provider: TaskProvider,
    /// Latest inputs.
    pub inputs: TaskInputs,
    /// Differentiator history.
    pub history: InputHistory,
    /// IK statistics.
    pub stats: IkStats,
    /// Excursion flags (unreachable, slack, seat lift, rail).
    pub excursions: [bool; 4],
    /// Exact prescribed motion at the current time (start node of the next step).
    pub node: MotionNode,
    /// Outputs at the current time.
    pub outputs: Outputs,
    /// Warm start of the contact distribution (its last active set). It changes how fast the
    /// next solve is, not its answer, but is kept so that a restored run repeats the original
    /// bit for bit even at a degenerate contact problem.
    #[serde(default)]
    pub contact_hint: Vec<usize>,
    /// What the simulation computes (absent in older snapshots: the monolith).
    #[serde(default)]
    pub role: Role,
    /// Trolley motion and tip forces in force (paddler role).
    #[serde(default)]
    pub response: TrolleyResponse,
    /// Trolley motion and tip forces given at the start (paddler role).
    #[serde(default)]
    pub initial_response: TrolleyResponse,
    /// Model Exchange: which event indicators of the mode are armed (see `me`).
    #[serde(default)]
    pub me_armed: [bool; crate::forward_dynamics::ergometer::modes::MAX_INDICATORS],
    /// External source: the reference technique (the parameters' Fourier tasks) whose
    /// whole-cycle solution the motion follows, with its phase (absent: none).
    #[serde(default)]
    pub reference_tasks: Option<TaskProvider>,
    /// External source with `ik.externalReference` = 1: the learner of the inputs' cycle,
    /// the time of its next detection [s] and the blend from the previous reference.
    #[serde(default)]
    pub learned: Option<LearnedState>,
}

/// The state of the learned reference (`ik.externalReference` = 1) in a [`Snapshot`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LearnedState {
    /// The samples and the last detection.
    pub learner: InputCycle,
    /// Time of the next detection [s].
    pub next_detect: f64,
    /// The blend in progress, if any.
    pub blend: Option<BlendState>,
    /// Whether the reference in force is a learned one.
    pub in_force: bool,
    /// The nodes and statistics of the learned solution in force (a homotopy from the
    /// previous solution made it: it is carried, not solved again).
    #[serde(default)]
    pub nodes: Vec<[f64; crate::multibody::model::NQ]>,
    /// Their statistics.
    #[serde(default)]
    pub stats: Option<crate::inverse_kinematics::whole_cycle::CycleStats>,
    /// The previous solution's nodes and statistics while a blend from it needs them.
    #[serde(default)]
    pub previous_nodes: Vec<[f64; crate::multibody::model::NQ]>,
    /// Their statistics.
    #[serde(default)]
    pub previous_stats: Option<crate::inverse_kinematics::whole_cycle::CycleStats>,
}

/// A blend from the previous reference technique to the one in force over [t0, t1]: the
/// reference pose is r = r_prev + w (r_new − r_prev), w the quintic smoothstep of
/// (t − t0)/(t1 − t0), with its exact rates.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BlendState {
    /// The previous reference technique, with its phase.
    pub from: TaskProvider,
    /// Whether the previous technique has its own whole-cycle solution (else only the phase
    /// changed: the solution in force serves both).
    pub own_cycle: bool,
    /// Start of the blend [s].
    pub t0: f64,
    /// End of the blend [s].
    pub t1: f64,
}

/// Source of the outputs' generation numbers: every evaluation of the outputs, in any
/// simulation of the process, takes the next one, so that a reader can tell whether outputs it
/// copied are still those in force.
static OUTPUTS_GENERATION: AtomicU64 = AtomicU64::new(1);

pub(crate) fn next_generation() -> u64 {
    OUTPUTS_GENERATION.fetch_add(1, Ordering::Relaxed)
}

/// Version of [`Snapshot`].
pub const SNAPSHOT_VERSION: u32 = 2;

/// A running simulation.
#[derive(Debug, Clone)]
pub struct Simulation {
    params: Params,
    model: Model,
    ergo_model: ErgometerModel,
    ik: IkSolver,
    integrator: HybridIntegrator,
    data: Data,
    /// Workspace of the constrained contact model (boxed: it is large, and allocated once).
    contact: Box<ContactSolver>,
    /// The motion of Fourier tasks over one cycle (a function of the parameters: rebuilt when
    /// they change, never serialised).
    cache: MotionCache,
    /// The whole-cycle resolution of periodic tasks (`ik.resolution` = 1): the solution the
    /// motion follows, a function of the parameters like the cache (never serialised).
    cycle: WholeCycle,
    /// The periodic tasks `cycle` holds (their coefficients or table), when it is valid.
    cycle_key: Option<CycleKey>,
    /// External source with `ik.resolution` = 1: the reference technique, the parameters'
    /// Fourier tasks (`task.*`, `task.strokeRate`), whose whole-cycle solution the motion
    /// follows as the pose closest to it on the inputs' task manifold.
    reference_tasks: Option<TaskProvider>,
    /// Why the last whole-cycle resolution failed (the motion then follows the pointwise
    /// criterion).
    cycle_failure: Option<crate::inverse_kinematics::whole_cycle::Failure>,
    /// External source with `ik.externalReference` = 1: the learner, the next detection time
    /// and the blend in progress (see [`LearnedState`]).
    learning: Option<Box<Learning>>,
    /// The athlete's arm length relative to the reference athlete's, when the tasks follow
    /// the athlete (`task.followAthlete`); else 1.
    arm_ratio: f64,
    /// Warnings raised outside a step (at construction or a parameter change), reported by
    /// the next step.
    pending_warnings: u32,
    start_time: f64,
    initial_inputs: TaskInputs,
    state: ErgoState,
    provider: TaskProvider,
    inputs: TaskInputs,
    history: InputHistory,
    stats: IkStats,
    excursions: [bool; 4],
    node: MotionNode,
    outputs: Outputs,
    /// Generation number of `outputs` (a new one whenever they change).
    generation: u64,
    /// The last evaluation, for callers that want more than `Outputs`.
    last: Option<Evaluation>,
    /// What the simulation computes.
    role: Role,
    /// Trolley motion and tip forces in force (paddler role).
    response: TrolleyResponse,
    /// Trolley motion and tip forces given at the start (paddler role; for `reset`).
    initial_response: TrolleyResponse,
    /// Model Exchange: the prescribed motion at the last time asked for.
    me_motion: Option<me::MeMotion>,
    /// Model Exchange: which event indicators of the mode are armed.
    me_armed: [bool; crate::forward_dynamics::ergometer::modes::MAX_INDICATORS],
}

/// The learned reference of External tasks (`ik.externalReference` = 1; `docs/MODEL.md`,
/// "The cycle learned from the inputs").
#[derive(Debug, Clone)]
struct Learning {
    learner: InputCycle,
    next_detect: f64,
    blend: Option<BlendState>,
    /// Whether the reference in force is a learned one (else still the parameters' tasks).
    in_force: bool,
    /// The previous technique's whole-cycle solution while a blend needs it (its storage is
    /// kept and swapped with the simulation's: nothing is allocated at a switch).
    previous: WholeCycle,
    previous_key: Option<CycleKey>,
}

/// Learned coefficients closer than this to those in force [m, rad] keep the whole-cycle
/// solution in force (only the phase and the rate follow the inputs).
const LEARNED_TASKS_TOL: f64 = 1e-4;

/// The acceleration a blend between two references adds at most [rad/s²]: a blend over d
/// seconds of references Δ apart adds up to 5.77 Δ / d² (the quintic smoothstep's largest
/// second derivative), so d = √(5.77 Δ / A), within a quarter and one period.
const BLEND_ACCELERATION: f64 = 100.0;

/// The learned tasks with the phase origin moved to where the first harmonic of the first
/// signal that has one (the paddle's x in practice) is a cosine of positive amplitude, and
/// the phase offset that keeps the series unchanged: tasks learned a period apart from
/// inputs that repeat then have the same coefficients, wherever their period started.
fn canonical_phase(
    mut tasks: crate::params::TaskParams,
    phase0: f64,
) -> (crate::params::TaskParams, f64) {
    let n = tasks.harmonics.min(crate::params::MAX_HARMONICS) as usize;
    let Some(i) = (0..7).find(|&i| tasks.coefficient(i, 2).hypot(tasks.coefficient(i, 3)) > 1e-6)
    else {
        return (tasks, phase0);
    };
    let phi = tasks.coefficient(i, 3).atan2(tasks.coefficient(i, 2));
    for s in 0..7 {
        for k in 1..=n {
            let (a, b) = (tasks.coefficient(s, 2 * k), tasks.coefficient(s, 2 * k + 1));
            let (sk, ck) = (k as f64 * phi).sin_cos();
            tasks.set_coefficient(s, 2 * k, a * ck + b * sk);
            tasks.set_coefficient(s, 2 * k + 1, -a * sk + b * ck);
        }
    }
    (tasks, phase0 - phi)
}

/// Whether two Fourier task sets agree within [`LEARNED_TASKS_TOL`] in every coefficient.
fn tasks_close(a: &crate::params::TaskParams, b: &crate::params::TaskParams) -> bool {
    let n = 2 * crate::params::MAX_HARMONICS as usize + 1;
    a.harmonics == b.harmonics
        && (0..7).all(|i| {
            (1..=n).all(|c| (a.coefficient(i, c) - b.coefficient(i, c)).abs() <= LEARNED_TASKS_TOL)
        })
}

/// The quintic smoothstep w(u) = 10u³ − 15u⁴ + 6u⁵ of u = (t − t0)/(t1 − t0), with its first
/// and second time derivatives (0 and 1 outside [t0, t1]).
fn smoothstep(t: f64, t0: f64, t1: f64) -> [f64; 3] {
    let d = t1 - t0;
    if d <= 0.0 || t >= t1 {
        return [1.0, 0.0, 0.0];
    }
    if t <= t0 {
        return [0.0, 0.0, 0.0];
    }
    let u = (t - t0) / d;
    let w = u * u * u * (10.0 - 15.0 * u + 6.0 * u * u);
    let dw = 30.0 * u * u * (1.0 - u) * (1.0 - u) / d;
    let ddw = 60.0 * u * (1.0 - u) * (1.0 - 2.0 * u) / (d * d);
    [w, dw, ddw]
}

/// r_from + w (r_to − r_from) with the rates of the product.
fn blend_reference(from: &Reference, to: &Reference, w: [f64; 3]) -> Reference {
    let mut r = Reference::default();
    for k in 0..crate::multibody::model::NQ {
        let (a, b) = (from.q[k], to.q[k]);
        let d = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
        r.q[k] = [
            a[0] + w[0] * d[0],
            a[1] + w[0] * d[1] + w[1] * d[0],
            a[2] + w[0] * d[2] + 2.0 * w[1] * d[1] + w[2] * d[0],
        ];
    }
    r
}

/// What a whole-cycle solution was solved for: the Fourier tasks (stroke rate excluded) or a
/// table's content.
// compared by value on the stack at every refresh: boxing the large variant would allocate
#[allow(clippy::large_enum_variant)]
#[derive(Debug, Clone, Copy, PartialEq)]
enum CycleKey {
    Fourier([[f64; 5]; 7], u32, [[f64; crate::params::N_HIGHER]; 7]),
    Table(u64),
}

impl CycleKey {
    fn of(provider: &TaskProvider) -> Option<Self> {
        match provider {
            TaskProvider::Fourier { params, .. } => {
                let mut higher = params.higher;
                let used = 2
                    * (params.harmonics.min(crate::params::MAX_HARMONICS) as usize)
                        .saturating_sub(2);
                for row in higher.iter_mut() {
                    row[used..].fill(0.0);
                }
                Some(CycleKey::Fourier(
                    params.coefficients,
                    params.harmonics,
                    higher,
                ))
            }
            TaskProvider::Table { table, .. } => Some(CycleKey::Table(table.fingerprint())),
            TaskProvider::External { .. } => None,
        }
    }
}

/// Everything computed at one output instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Evaluation {
    /// Kinematics relative to T.
    pub kinematics: Kinematics,
    /// Tip kinematics relative to T and the root row.
    pub motion: PaddlerMotion,
    /// Ergometer quantities.
    pub ergo: ErgoEval,
    /// Contact forces and torques.
    pub contacts: ContactForces,
}

fn check_inputs(inputs: &TaskInputs) -> Result<(), SimError> {
    for i in 0..7 {
        for v in [inputs.value[i], inputs.d1[i], inputs.d2[i]] {
            if !v.is_finite() {
                return Err(SimError::InvalidInput {
                    name: TASK_NAMES[i].into(),
                    value: v,
                });
            }
        }
    }
    Ok(())
}

/// Public name of the first parameter group that differs in a fixed (non-tunable) part.
pub(crate) fn first_fixed_difference(a: &Params, b: &Params) -> Option<&'static str> {
    let mut t = *b;
    // copy the tunable parameters of b onto a's values: what remains must be equal
    t.task.stroke_rate = a.task.stroke_rate;
    t.task.coefficients = a.task.coefficients;
    t.task.harmonics = a.task.harmonics;
    t.task.higher = a.task.higher;
    t.ergometer.brake_p0 = a.ergometer.brake_p0;
    t.ergometer.brake_p1 = a.ergometer.brake_p1;
    t.ergometer.brake_p2 = a.ergometer.brake_p2;
    t.ergometer.bungee_a1 = a.ergometer.bungee_a1;
    t.ergometer.bungee_a2 = a.ergometer.bungee_a2;
    t.ergometer.bungee_a3 = a.ergometer.bungee_a3;
    if t.athlete != a.athlete {
        Some("athlete.*")
    } else if t.geometry != a.geometry {
        Some("geometry / paddle / rope / trolley parameters")
    } else if t.task.source != a.task.source {
        Some("task.source")
    } else if t.task.follow_athlete != a.task.follow_athlete {
        Some("task.followAthlete")
    } else if t.ik != a.ik {
        Some("ik.* / joint ranges")
    } else if t.ergometer != a.ergometer {
        Some("friction / cord / brake inertia and radius parameters")
    } else if t.initial != a.initial {
        Some("initial.*")
    } else if t.solver != a.solver {
        Some("solver.*")
    } else if t.contact != a.contact {
        Some("contact.*")
    } else if t.coupling != a.coupling {
        Some("athlete.totalMass / coupling.maxTipJump")
    } else {
        None
    }
}

/// The trolley and air-brake outputs of the state `s` and its evaluation `e`: time, trolley
/// position, velocity and acceleration, shaft, pulleys, mode, event count, bungee and
/// friction forces, rope tensions and tip forces, rope and brake power, rope slack.
pub(crate) fn fill_ergometer_outputs(o: &mut Outputs, s: &ErgoState, e: &ErgoEval) {
    o.time = s.t;
    o.trolley_position = s.q26;
    o.trolley_velocity = s.v26;
    o.trolley_acceleration = e.trolley_acc;
    o.shaft_angle = s.q29;
    o.shaft_speed = e.shaft_speed;
    o.shaft_acceleration = e.shaft_acc;
    o.pulley_angle = e.pulley_angle;
    o.cord_turns = e.pulley_angle.map(|a| a / std::f64::consts::TAU);
    o.pulley_speed = e.pulley_speed;
    o.brake_mode = s.mode.code();
    o.event_count = s.event_count.min(i32::MAX as u64) as i32;
    o.bungee_force = e.bungee_force;
    o.friction_force = e.friction_force;
    o.rope_tension = e.tension;
    for side in 0..2 {
        o.tip_force[side] = e.tip_force[side].into();
    }
    o.rope_power = e.rope_power;
    o.brake_power = e.brake_power;
    o.rope_slack = e.slack[0] || e.slack[1];
    o.rope_stretch = e.stretch;
    o.tip_power = e.tip_power;
    o.rope_damping_power = e.damper_power;
}

/// Landmarks of [`crate::outputs::POINT_NAMES`] in W from the placements in `d`.
pub fn landmark_points(model: &Model, d: &Data) -> [[f64; 3]; crate::outputs::N_POINTS] {
    use crate::multibody::kinematics::point_position;
    use nalgebra::Vector3;
    let lm = &model.landmarks;
    let a = &model.anthropometry;
    let g = &model.joints;
    let origin = |j: usize| d.o_p[j];
    let neck = (origin(11) + origin(17)) * 0.5;
    let head_top_local = Vector3::new(
        0.0,
        0.0,
        g[11].placement_p.z + model.head_offset + a.head.length,
    );
    let pts: [Vector3<f64>; crate::outputs::N_POINTS] = [
        point_position(d, 1, &lm.seat),
        origin(2),
        origin(4),
        point_position(d, 4, &lm.ankle[0]),
        origin(5),
        origin(7),
        point_position(d, 7, &lm.ankle[1]),
        origin(8),
        neck,
        point_position(d, 10, &head_top_local),
        origin(11),
        origin(14),
        origin(16),
        point_position(d, 16, &lm.grip[0]),
        origin(17),
        origin(20),
        origin(22),
        point_position(d, 22, &lm.grip[1]),
        point_position(d, 16, &lm.paddle_middle[0]),
        origin(0),
    ];
    pts.map(|p| p.into())
}

impl Simulation {
    /// Builds a simulation at start time `t0` [s] with validated parameters and, for the
    /// External task source, the initial task inputs. The Table task source needs
    /// [`Simulation::with_table`].
    pub fn new(params: Params, t0: f64, inputs: Option<&TaskInputs>) -> Result<Self, SimError> {
        Self::build(
            params,
            t0,
            inputs,
            Role::Monolith,
            &TrolleyResponse::default(),
            None,
        )
    }

    /// As [`Simulation::new`], with the task table of the Table source (`task.source` = 2;
    /// ignored by the other sources).
    pub fn with_table(
        params: Params,
        t0: f64,
        inputs: Option<&TaskInputs>,
        table: Option<Arc<TaskTable>>,
    ) -> Result<Self, SimError> {
        Self::build(
            params,
            t0,
            inputs,
            Role::Monolith,
            &TrolleyResponse::default(),
            table,
        )
    }

    /// Builds the paddler side of the split system ([`Role::Paddler`]) at `t0` [s], with the
    /// trolley's motion and the rope forces `response` at `t0`.
    pub fn new_paddler(
        params: Params,
        t0: f64,
        inputs: Option<&TaskInputs>,
        response: &TrolleyResponse,
    ) -> Result<Self, SimError> {
        Self::build(params, t0, inputs, Role::Paddler, response, None)
    }

    /// As [`Simulation::new_paddler`], with the task table of the Table source.
    pub fn new_paddler_with_table(
        params: Params,
        t0: f64,
        inputs: Option<&TaskInputs>,
        response: &TrolleyResponse,
        table: Option<Arc<TaskTable>>,
    ) -> Result<Self, SimError> {
        Self::build(params, t0, inputs, Role::Paddler, response, table)
    }

    fn build(
        params: Params,
        t0: f64,
        inputs: Option<&TaskInputs>,
        role: Role,
        response: &TrolleyResponse,
        table: Option<Arc<TaskTable>>,
    ) -> Result<Self, SimError> {
        params.validate()?;
        response.check()?;
        let arm_ratio = if params.task.follow_athlete {
            crate::multibody::anthropometry::arm_ratio(&params.athlete)
        } else {
            1.0
        };
        let provider = match (params.task.source, table) {
            (TaskSource::Table, Some(table)) => {
                let offset = if arm_ratio != 1.0 {
                    [0, 1, 2].map(|k| (arm_ratio - 1.0) * table.mean(k))
                } else {
                    [0.0; 3]
                };
                TaskProvider::Table {
                    table,
                    params: params.task,
                    phase0: 0.0,
                    offset,
                }
            }
            (TaskSource::Table, None) => {
                return Err(SimError::InvalidParameter {
                    name: crate::inverse_kinematics::task_table::FILE_PARAMETER.into(),
                    reason: "task.source = 2 (Table) needs a task table file".into(),
                })
            }
            _ => TaskProvider::fourier(follow_athlete(&params.task, arm_ratio)),
        };
        if !t0.is_finite() {
            return Err(SimError::InvalidInput {
                name: "startTime".into(),
                value: t0,
            });
        }
        let initial_inputs = inputs.copied().unwrap_or_default();
        check_inputs(&initial_inputs)?;
        let model = Model::new(&params)?;
        let ergo_model = ErgometerModel::new(&params)?;
        let ik = IkSolver::new(&model, &params.ik, params.geometry.paddle_length);
        let mut sim = Self {
            params,
            model,
            ergo_model,
            ik,
            integrator: HybridIntegrator::new(),
            data: Data::new(),
            contact: Box::default(),
            cache: MotionCache::new(),
            cycle: WholeCycle::new(&params.ik),
            cycle_key: None,
            reference_tasks: (params.task.source == TaskSource::External
                && params.ik.resolution == Resolution::WholeCycle)
                .then(|| TaskProvider::fourier(follow_athlete(&params.task, arm_ratio))),
            cycle_failure: None,
            learning: (params.task.source == TaskSource::External
                && params.ik.resolution == Resolution::WholeCycle
                && params.ik.external_reference == ExternalReference::Learned)
                .then(|| {
                    Box::new(Learning {
                        learner: InputCycle::new(120.0 / params.task.stroke_rate),
                        next_detect: t0,
                        blend: None,
                        in_force: false,
                        previous: WholeCycle::new(&params.ik),
                        previous_key: None,
                    })
                }),
            arm_ratio,
            pending_warnings: 0,
            start_time: t0,
            initial_inputs,
            state: ErgoState::default(),
            provider,
            inputs: initial_inputs,
            history: InputHistory::default(),
            stats: IkStats::default(),
            excursions: [false; 4],
            node: MotionNode::default(),
            outputs: Outputs::default(),
            generation: 0,
            last: None,
            role,
            response: *response,
            initial_response: *response,
            me_motion: None,
            me_armed: [false; crate::forward_dynamics::ergometer::modes::MAX_INDICATORS],
        };
        sim.state.t = t0;
        sim.prepare_provider(t0);
        sim.refresh_cache();
        let (k, node, m0) = sim.solve_node(t0)?;
        sim.node = node;
        sim.state = match role {
            Role::Monolith => sim.ergo_model.initial_state(&m0),
            Role::Paddler => ErgoState::default(),
        };
        sim.state.t = t0;
        sim.apply_response();
        let mut info = StepInfo::default();
        sim.evaluate_outputs(&k, &m0, &mut info)?;
        Ok(sim)
    }

    /// What the simulation computes.
    pub fn role(&self) -> Role {
        self.role
    }

    /// Paddler role: sets the trolley's motion and the rope forces at the current time
    /// (non-finite values are refused with their names, nothing changed) and re-evaluates the
    /// inverse dynamics with them, so that the outputs at the current time use them. The
    /// kinematics are not solved again. The monolith refuses the call.
    pub fn set_response(&mut self, response: &TrolleyResponse) -> Result<StepInfo, SimError> {
        if self.role != Role::Paddler {
            return Err(SimError::State(
                "the trolley motion is an input of the paddler side only".into(),
            ));
        }
        response.check()?;
        if *response == self.response && self.last.is_some() {
            return Ok(StepInfo::default());
        }
        self.response = *response;
        self.apply_response();
        let (k, m) = match &self.last {
            Some(e) => (e.kinematics, e.motion),
            None => {
                let (k, _, m) = self.solve_node(self.state.t)?;
                (k, m)
            }
        };
        let mut info = StepInfo::default();
        self.evaluate_outputs(&k, &m, &mut info)?;
        Ok(info)
    }

    /// The trolley motion and tip forces in force (paddler role).
    pub fn response(&self) -> &TrolleyResponse {
        &self.response
    }

    /// Paddler role: the trolley state is the one given.
    fn apply_response(&mut self) {
        if self.role == Role::Paddler {
            self.state.q26 = self.response.position;
            self.state.v26 = self.response.velocity;
        }
    }

    /// Parameters in force.
    pub fn params(&self) -> &Params {
        &self.params
    }

    /// The model in use.
    pub fn model(&self) -> &Model {
        &self.model
    }

    /// Current time [s].
    pub fn time(&self) -> f64 {
        self.state.t
    }

    /// Trolley and air-brake state.
    pub fn ergo_state(&self) -> &ErgoState {
        &self.state
    }

    /// The full evaluation at the current time.
    pub fn evaluation(&self) -> Option<&Evaluation> {
        self.last.as_ref()
    }

    /// Replaces the parameters at a communication point. Only tunable parameters (stroke
    /// rate, task coefficients, brake p0..p2, bungee a1..a3) may differ from those in force;
    /// any other change is refused with an error naming the parameter, and nothing changes.
    /// A new stroke rate keeps the cycle phase continuous.
    pub fn set_params(&mut self, params: Params) -> Result<(), SimError> {
        params.validate()?;
        if let Some(name) = first_fixed_difference(&self.params, &params) {
            return Err(SimError::InvalidParameter {
                name: name.into(),
                reason: "fixed after initialisation; only task.strokeRate, the task \
                         coefficients, brake.p0..p2 and bungee.a1..a3 are tunable"
                    .into(),
            });
        }
        let ergo_model = ErgometerModel::new(&params)?;
        let t = self.state.t;
        let motion_changed = params.task != self.params.task;
        let saved = (
            self.provider.clone(),
            self.params,
            self.ergo_model,
            self.state,
        );
        let warm = *self.ik.warm_start();
        match &mut self.provider {
            TaskProvider::Fourier {
                params: old,
                phase0,
            }
            | TaskProvider::Table {
                params: old,
                phase0,
                ..
            } => {
                let phase = cycle_frequency(old) * t + *phase0;
                *phase0 = phase - cycle_frequency(&params.task) * t;
                *old = follow_athlete(&params.task, self.arm_ratio);
            }
            TaskProvider::External { .. } => {}
        }
        let learned_in_force = self.learning.as_ref().is_some_and(|l| l.in_force);
        if let Some(TaskProvider::Fourier {
            params: old,
            phase0,
        }) = self.reference_tasks.as_mut().filter(|_| !learned_in_force)
        {
            let phase = cycle_frequency(old) * t + *phase0;
            *phase0 = phase - cycle_frequency(&params.task) * t;
            *old = follow_athlete(&params.task, self.arm_ratio);
        }
        self.params = params;
        self.ergo_model = ergo_model;
        if let Some(l) = self.learning.as_mut() {
            l.learner.set_prior(120.0 / params.task.stroke_rate);
        }
        if motion_changed && self.reference_tasks.is_some() && !learned_in_force {
            // External: the reference technique changed; the motion follows it from the next
            // node on
            self.refresh_cache();
        }
        if motion_changed && self.params.task.source != TaskSource::External {
            // the prescribed motion changes at t: the next step starts from the new motion's
            // exact node, and the freewheels are made consistent with it
            self.refresh_cache();
            match self.solve_node(t) {
                Ok((_, node, m)) => {
                    self.node = node;
                    self.ergo_model.make_consistent(&mut self.state, &m);
                }
                Err(e) => {
                    (self.provider, self.params, self.ergo_model, self.state) = saved;
                    self.ik.set_warm_start(warm);
                    return Err(e);
                }
            }
        }
        Ok(())
    }

    /// Sets the task inputs (External source) for the coming step; non-finite values are
    /// refused with the input's name and nothing is changed.
    pub fn set_inputs(&mut self, inputs: &TaskInputs) -> Result<(), SimError> {
        check_inputs(inputs)?;
        self.inputs = *inputs;
        Ok(())
    }

    /// The inputs in force.
    pub fn inputs(&self) -> &TaskInputs {
        &self.inputs
    }

    fn prepare_provider(&mut self, t: f64) {
        match self.params.task.source {
            TaskSource::Fourier => {
                if !matches!(self.provider, TaskProvider::Fourier { .. }) {
                    self.provider =
                        TaskProvider::fourier(follow_athlete(&self.params.task, self.arm_ratio));
                }
                return;
            }
            // the table provider is set at construction and kept
            TaskSource::Table => return,
            TaskSource::External => {}
        }
        self.history.push(t, &self.inputs.value);
        if let Some(l) = self.learning.as_mut() {
            l.learner.push(t, &self.inputs.value);
            if t >= l.next_detect {
                self.learn(t);
            }
        }
        let mut d1 = [0.0; 7];
        let mut d2 = [0.0; 7];
        for k in 0..7 {
            let (e1, e2) = self.history.derivatives(k);
            d1[k] = if self.inputs.has_d1[k] {
                self.inputs.d1[k]
            } else {
                e1
            };
            d2[k] = if self.inputs.has_d2[k] {
                self.inputs.d2[k]
            } else {
                e2
            };
        }
        self.provider = TaskProvider::External {
            t0: t,
            value: self.inputs.value,
            d1,
            d2,
        };
    }

    /// The longest communication step [s] that [`Simulation::step`] takes
    /// ([`MAX_NODES_PER_STEP`] kinematic nodes).
    pub fn max_step(&self) -> f64 {
        max_step_for(self.params.solver.kinematics_step)
    }

    /// Advances by one communication step `h` [s] > 0, at most [`Simulation::max_step`]
    /// (a longer one is refused and nothing changes). The step ends early, at a kinematic
    /// node, when its integrator steps pass [`MAX_INTEGRATOR_STEPS_PER_STEP`]
    /// ([`StepInfo::ended_early`]).
    pub fn step(&mut self, h: f64) -> Result<StepInfo, SimError> {
        if !(h.is_finite() && h > 0.0) {
            return Err(SimError::Integration {
                time: self.state.t,
                reason: format!("communication step must be finite and > 0, got {h}"),
            });
        }
        let max = self.max_step();
        if h > max {
            return Err(SimError::Integration {
                time: self.state.t,
                reason: format!(
                    "a communication step of {h} s is longer than the {max} s of one step \
                     ({MAX_NODES_PER_STEP} kinematic nodes of solver.kinematicsStep)"
                ),
            });
        }
        let t = self.state.t;
        self.prepare_provider(t);
        let before = self.stats;
        let t_end = t + h;
        let n_sub = (h / self.params.solver.kinematics_step).ceil().max(1.0) as usize;
        let mut work = 0u64;
        let mut info = StepInfo {
            warnings: std::mem::take(&mut self.pending_warnings),
            ..Default::default()
        };
        let mut last = None;
        for i in 1..=n_sub {
            let tb = if i == n_sub {
                t_end
            } else {
                t + h * i as f64 / n_sub as f64
            };
            let (k, node, m) = self.solve_node(tb)?;
            if self.role == Role::Paddler {
                // no dynamics here: the trolley's motion comes from the other side
                self.node = node;
                self.state.t = tb;
                last = Some((k, m));
                continue;
            }
            let mut source = InterpolatedSource {
                a: self.node,
                b: node,
            };
            let report =
                self.integrator
                    .advance(&self.ergo_model, &mut self.state, &mut source, tb)?;
            self.node = source.b;
            info.record_switches(&report);
            last = Some((k, m));
            work += report.steps + report.rejected;
            if work > MAX_INTEGRATOR_STEPS_PER_STEP && i < n_sub {
                info.ended_early = true;
                break;
            }
        }
        let (k, m) = last.expect("at least one kinematic node per step");
        if self.stats.jumps > before.jumps {
            info.warnings |= WARN_IK_JUMP;
        }
        if self.stats.artefacts > before.artefacts {
            info.warnings |= WARN_IK_ARTEFACT;
        }
        let unreachable = self.stats.unconverged > before.unconverged;
        if unreachable && !self.excursions[0] {
            info.warnings |= WARN_TASK_UNREACHABLE;
        }
        self.excursions[0] = unreachable;
        self.evaluate_outputs(&k, &m, &mut info)?;
        Ok(info)
    }

    /// External source with `ik.externalReference` = 1, at the detection time `t` of the
    /// schedule: looks for the inputs' cycle and, when they repeat, makes the learned tasks the
    /// reference, blended in from the reference in force over one period (`docs/MODEL.md`,
    /// "The cycle learned from the inputs"). The next detection comes one period later (a
    /// quarter of the prior period while no cycle is known); no switch starts while a blend
    /// runs.
    fn learn(&mut self, t: f64) {
        let Some(l) = self.learning.as_mut() else {
            return;
        };
        let status = l.learner.detect(&self.params.task);
        let prior = l.learner.prior();
        if let Some(b) = &l.blend {
            if t < b.t1 {
                l.next_detect = b.t1;
                return;
            }
            l.blend = None;
        }
        let found = match (status, l.learner.last()) {
            (CycleStatus::Repeating, Some(c)) => *c,
            _ => {
                l.next_detect = t + 0.25 * prior;
                return;
            }
        };
        let (tasks, phase0) = canonical_phase(found.tasks, found.phase0());
        let new = TaskProvider::Fourier {
            params: tasks,
            phase0,
        };
        let Some(old) = self.reference_tasks.clone() else {
            return;
        };
        let keep_cycle = l.in_force
            && matches!(&old, TaskProvider::Fourier { params, .. } if tasks_close(params, &tasks));
        if keep_cycle {
            // the same technique: its solution serves, only the phase and the rate follow
            if let TaskProvider::Fourier { params, .. } = &old {
                let mut same = *params;
                same.stroke_rate = tasks.stroke_rate;
                self.reference_tasks = Some(TaskProvider::Fourier {
                    params: same,
                    phase0,
                });
            }
            self.start_blend(old, false, t, found.period);
            return;
        }
        // another technique: the solution in force becomes the previous one, and the new one
        // is resolved into the other storage, from the solution in force
        std::mem::swap(&mut self.cycle, &mut l.previous);
        std::mem::swap(&mut self.cycle_key, &mut l.previous_key);
        let warm = *self.ik.warm_start();
        let result = self
            .cycle
            .resolve_from(&self.model, &mut self.ik, &l.previous, &|b| {
                new.phase_tasks(b).unwrap_or_default()
            });
        self.ik.set_reference(None);
        self.ik.set_warm_start(warm);
        if let Ok(stats) = result {
            if stats.branch_changes > 0 {
                self.pending_warnings |= WARN_CYCLE_BRANCH;
            }
            self.cycle_key = CycleKey::of(&new);
            self.reference_tasks = Some(new);
            self.learning.as_mut().expect("learning").in_force = true;
            self.start_blend(old, true, t, found.period);
        } else {
            // the learned tasks could not be resolved: the reference in force stays
            let l = self.learning.as_mut().expect("learning");
            std::mem::swap(&mut self.cycle, &mut l.previous);
            std::mem::swap(&mut self.cycle_key, &mut l.previous_key);
            self.pending_warnings |= WARN_LEARNED_CYCLE;
        }
    }

    /// Starts the blend from the reference technique `from` (with its own whole-cycle solution,
    /// in the previous storage, when `own_cycle`) at `t`; its length is
    /// [`Simulation::set_blend_length`]'s.
    fn start_blend(&mut self, from: TaskProvider, own_cycle: bool, t: f64, period: f64) {
        self.learning.as_mut().expect("learning").blend = Some(BlendState {
            from,
            own_cycle,
            t0: t,
            t1: t,
        });
        self.set_blend_length(t, period);
    }

    /// The length of the blend that starts at `t` ([`BLEND_ACCELERATION`]): from the largest
    /// difference of the two references over the next period (256 instants), within a quarter
    /// and one period; the next detection at its end.
    fn set_blend_length(&mut self, t: f64, period: f64) {
        let mut delta: f64 = 0.0;
        let n = crate::inverse_kinematics::whole_cycle::N_CYCLE;
        for i in 0..n {
            let ti = t + period * i as f64 / n as f64;
            let (Some(a), Some(b)) = (self.unblended_reference(ti), self.previous_reference(ti))
            else {
                continue;
            };
            for k in 0..crate::multibody::model::NQ {
                delta = delta.max((a.q[k][0] - b.q[k][0]).abs());
            }
        }
        let d = (5.77 * delta / BLEND_ACCELERATION)
            .sqrt()
            .clamp(0.25 * period, period);
        let l = self.learning.as_mut().expect("learning");
        if let Some(b) = l.blend.as_mut() {
            b.t1 = t + d;
        }
        l.next_detect = t + d.max(period);
    }

    /// The reference of the technique in force at `t`, without a blend.
    fn unblended_reference(&self, t: f64) -> Option<Reference> {
        let periodic = self.reference_tasks.as_ref().unwrap_or(&self.provider);
        let (beta, omega) = periodic.phase(t)?;
        self.cycle
            .is_valid()
            .then(|| self.cycle.reference(beta, omega))
    }

    /// The reference of the previous technique at `t`, while a blend from it runs.
    fn previous_reference(&self, t: f64) -> Option<Reference> {
        let l = self.learning.as_ref()?;
        let b = l.blend.as_ref()?;
        let from = if b.own_cycle {
            &l.previous
        } else {
            &self.cycle
        };
        let (beta, omega) = b.from.phase(t)?;
        from.is_valid().then(|| from.reference(beta, omega))
    }

    /// The reference pose the instant solver follows at `t`: the whole-cycle solution in force
    /// at the reference technique's phase, blended from the previous one while a blend runs.
    fn current_reference(&self, t: f64) -> Option<Reference> {
        let r = self.unblended_reference(t)?;
        let Some(b) = self.learning.as_ref().and_then(|l| l.blend.as_ref()) else {
            return Some(r);
        };
        if t >= b.t1 {
            return Some(r);
        }
        let Some(r0) = self.previous_reference(t) else {
            return Some(r);
        };
        Some(blend_reference(&r0, &r, smoothstep(t, b.t0, b.t1)))
    }

    /// Brings the whole-cycle solution and the motion cache up to the tasks in force.
    ///
    /// With `ik.resolution` = 1 and periodic tasks (Fourier or Table) the whole cycle is resolved
    /// again when the tasks changed (the stroke rate does not matter: the solution is a function of
    /// the phase), from the default technique for this athlete
    /// ([`crate::inverse_kinematics::whole_cycle`]); a failure is logged (the next step's warnings)
    /// and the motion then follows the pointwise criterion. The cache, when it is on, is rebuilt
    /// when the tasks changed, following the whole-cycle solution where there is one. A cycle that
    /// does not close leaves the cache invalid and the IK warm start as it was: every node is then
    /// solved directly.
    fn refresh_cache(&mut self) {
        let periodic = self.reference_tasks.as_ref().unwrap_or(&self.provider);
        let key = CycleKey::of(periodic);
        let want_cycle = self.params.ik.resolution == Resolution::WholeCycle && key.is_some();
        let mut rebuilt_cycle = false;
        if !want_cycle {
            self.cycle.invalidate();
            self.cycle_key = None;
            self.cycle_failure = None;
        } else if self.cycle_key != key {
            let warm = *self.ik.warm_start();
            let start = TaskProvider::fourier(follow_athlete(
                &crate::params::TaskParams::default(),
                self.arm_ratio,
            ));
            let provider = self.reference_tasks.as_ref().unwrap_or(&self.provider);
            let result = self.cycle.resolve(
                &self.model,
                &mut self.ik,
                &|b| start.phase_tasks(b).unwrap_or_default(),
                &|b| provider.phase_tasks(b).unwrap_or_default(),
            );
            self.ik.set_reference(None);
            self.ik.set_warm_start(warm);
            self.cycle_key = key;
            rebuilt_cycle = true;
            match result {
                Ok(stats) => {
                    self.cycle_failure = None;
                    if stats.branch_changes > 0 {
                        self.pending_warnings |= WARN_CYCLE_BRANCH;
                    }
                }
                Err(e) => {
                    self.cycle.invalidate();
                    self.cycle_failure = Some(e);
                    self.pending_warnings |= WARN_CYCLE_FALLBACK;
                }
            }
        }
        let periodic = CycleKey::of(&self.provider).is_some();
        if !(self.params.solver.motion_cache && periodic) {
            self.cache.invalidate();
            return;
        }
        let holds = match &self.provider {
            TaskProvider::Fourier { params, .. } => self.cache.holds(params),
            TaskProvider::Table { table, .. } => self.cache.holds_table(table),
            TaskProvider::External { .. } => false,
        };
        if holds && !rebuilt_cycle {
            return;
        }
        let warm = *self.ik.warm_start();
        let cycle = self.cycle.is_valid().then_some(&self.cycle);
        if !self
            .cache
            .build_periodic(&self.model, &mut self.ik, &self.provider, cycle)
        {
            self.ik.set_warm_start(warm);
        }
    }

    /// Takes the warnings raised outside a step (at construction or at a parameter change:
    /// the whole-cycle resolution's fallback or branch change); the next step reports those
    /// not taken.
    pub fn take_pending_warnings(&mut self) -> u32 {
        std::mem::take(&mut self.pending_warnings)
    }

    /// Why the whole-cycle resolution failed, when it did (the motion then follows the
    /// pointwise criterion).
    pub fn cycle_failure(&self) -> Option<crate::inverse_kinematics::whole_cycle::Failure> {
        self.cycle_failure
    }

    /// External source with `ik.externalReference` = 1: the period [s] of the learned
    /// reference in force (`None` while the parameters' technique is the reference).
    pub fn learned_period(&self) -> Option<f64> {
        self.learning.as_ref().filter(|l| l.in_force)?;
        match &self.reference_tasks {
            Some(TaskProvider::Fourier { params, .. }) => Some(120.0 / params.stroke_rate),
            _ => None,
        }
    }

    /// The whole-cycle solution the motion follows, when there is one.
    pub fn whole_cycle(&self) -> Option<&WholeCycle> {
        self.cycle.is_valid().then_some(&self.cycle)
    }

    /// Exact kinematics at a node time: IK solve (statistics gathered), the node and the
    /// motion; from the motion cache when it holds the Fourier tasks or the table in force.
    fn solve_node(&mut self, t: f64) -> Result<(Kinematics, MotionNode, PaddlerMotion), SimError> {
        let tk = self.provider.tasks(t);
        let cached = match &self.provider {
            TaskProvider::Fourier { params, phase0 } if self.cache.holds(params) => {
                Some((*params, *phase0))
            }
            TaskProvider::Table {
                table,
                params,
                phase0,
                ..
            } if self.cache.holds_table(table) => Some((*params, *phase0)),
            _ => None,
        };
        if let Some((params, phase0)) = cached {
            let (k, node, m, warm) = self.cache.evaluate(&params, &tk, phase0);
            self.ik.set_warm_start(warm);
            let s = &mut self.stats;
            s.evaluations += 1;
            s.max_residual = s.max_residual.max(k.residual);
            s.record_accelerations(&k);
            return Ok((k, node, m));
        }
        let reference = self.current_reference(t);
        self.ik.set_reference(reference);
        let mut k = self.ik.solve(&self.model, &tk)?;
        if reference.is_some() {
            k.reduced_hessian_min = self.cycle.stats().conditioning;
        }
        let s = &mut self.stats;
        s.evaluations += 1;
        s.max_residual = s.max_residual.max(k.residual);
        s.unconverged += u64::from(!k.converged);
        s.jumps += u64::from(k.jumped);
        s.record_accelerations(&k);
        let (node, m) = MotionNode::of(&self.model, &mut self.ik, &k);
        Ok((k, node, m))
    }

    /// Ergometer quantities and inverse dynamics at the current time, from the exact
    /// kinematics `k` and motion `motion` solved at that time.
    fn evaluate_outputs(
        &mut self,
        k: &Kinematics,
        motion: &PaddlerMotion,
        info: &mut StepInfo,
    ) -> Result<(), SimError> {
        let t = self.state.t;
        let k = *k;
        let motion = *motion;
        let e = match self.role {
            Role::Monolith => self.ergo_model.evaluate(&self.state, &motion),
            Role::Paddler => {
                let f = self.response.tip_force;
                ErgoEval::imposed(
                    &self.state,
                    &motion,
                    self.response.acceleration,
                    [f[0].into(), f[1].into()],
                )
            }
        };
        let mut q = k.q;
        let mut qd = k.qd;
        let mut qdd = k.qdd;
        q[0] = self.state.q26;
        qd[0] = self.state.v26;
        qdd[0] = e.trolley_acc;
        let c = inverse_dynamics(
            &self.model,
            &mut self.data,
            &q,
            &qd,
            &qdd,
            &e.tip_force,
            &self.params.contact,
            &mut self.contact,
        );
        let (_, com, _, com_acc) = center_of_mass(&self.model, &self.data, 1);
        // relative to T: T translates along x with q̈26
        let com_acc_t = com_acc - nalgebra::Vector3::new(qdd[0], 0.0, 0.0);
        let was_singular = self.outputs.contact_singular;
        self.fill_outputs(&k, &motion, &e, &c, &q, &qd, &qdd, com);
        self.outputs.athlete_com_acceleration = com_acc_t.into();
        if c.singular && !was_singular {
            info.warnings |= WARN_CONTACT_SINGULAR;
        }
        let o = &self.outputs;
        let all_finite = [
            o.trolley_position,
            o.trolley_velocity,
            o.trolley_acceleration,
            o.shaft_speed,
            o.seat_force[2],
            o.joint_power,
        ]
        .iter()
        .all(|v| v.is_finite());
        if !all_finite {
            return Err(SimError::Integration {
                time: t,
                reason: "non-finite outputs".into(),
            });
        }
        let flags = [
            o.rope_slack,
            o.seat_lift,
            o.trolley_position < self.params.geometry.rail_min
                || o.trolley_position > self.params.geometry.rail_max,
        ];
        for (n, (&now, bit)) in flags
            .iter()
            .zip([WARN_ROPE_SLACK, WARN_SEAT_LIFT, WARN_RAIL])
            .enumerate()
        {
            if now && !self.excursions[n + 1] {
                info.warnings |= bit;
            }
            self.excursions[n + 1] = now;
        }
        self.last = Some(Evaluation {
            kinematics: k,
            motion,
            ergo: e,
            contacts: c,
        });
        Ok(())
    }

    #[allow(clippy::too_many_arguments)]
    fn fill_outputs(
        &mut self,
        k: &Kinematics,
        m: &PaddlerMotion,
        e: &ErgoEval,
        c: &ContactForces,
        q: &VecQ,
        qd: &VecQ,
        qdd: &VecQ,
        com: nalgebra::Vector3<f64>,
    ) {
        self.generation = next_generation();
        let s = &self.state;
        let o = &mut self.outputs;
        o.contact_singular = c.singular;
        fill_ergometer_outputs(o, s, e);
        o.trolley_acceleration = qdd[0];
        for side in 0..2 {
            o.foot_force[side] = c.foot[side].into();
            let mut tip = m.tip_pos[side];
            tip.x += s.q26;
            o.tip_position[side] = tip.into();
        }
        o.seat_force = c.seat.into();
        o.seat_moment = [c.seat_moment.x, c.seat_moment.z];
        o.contact_violation = c.violation;
        o.ik_conditioning = k.reduced_hessian_min;
        o.athlete_com = com.into();
        o.points = landmark_points(&self.model, &self.data);
        for j in 0..N_PADDLER {
            o.joint_angle[j] = q[j + 1];
            o.joint_velocity[j] = qd[j + 1];
            o.joint_acceleration[j] = qdd[j + 1];
        }
        o.joint_torque = c.torque;
        o.junction_force = c.junction_force.into();
        o.junction_moment = c.junction_moment.into();
        o.joint_power = (0..c.torque.len()).map(|i| c.torque[i] * qd[i + 2]).sum();
        o.task_residual = k.residual;
        o.seat_lift = c.seat.z < 0.0;
        o.ik_jumps = self.stats.jumps.min(i32::MAX as u64) as i32;
        o.ik_artefacts = self.stats.artefacts.min(i32::MAX as u64) as i32;
        let c = &mut o.coupling;
        for side in 0..2 {
            c.tip_position[side] = m.tip_pos[side].into();
            c.tip_velocity[side] = m.tip_vel[side].into();
            c.tip_acceleration[side] = m.tip_acc[side].into();
        }
        c.momentum_rate_x = m.mass_acc_x;
        c.total_mass = m.mass;
    }

    /// Inverse-kinematics statistics since the start (evaluations of the prescribed motion,
    /// solved or from the motion cache; the largest residual [m]; unconverged solves; jumps).
    pub fn ik_stats(&self) -> &crate::inverse_kinematics::paddler::IkStats {
        &self.stats
    }

    /// Outputs at the current time.
    pub fn outputs(&self) -> &Outputs {
        &self.outputs
    }

    /// Generation number of the outputs: it changes whenever they do, and no two
    /// evaluations in the process share one (a copy of the simulation shares its original's).
    pub fn outputs_generation(&self) -> u64 {
        self.generation
    }

    /// Complete state as plain data.
    pub fn snapshot(&self) -> Snapshot {
        Snapshot {
            version: SNAPSHOT_VERSION,
            params: self.params,
            start_time: self.start_time,
            initial_inputs: self.initial_inputs,
            ergo: self.state,
            warm: *self.ik.warm_start(),
            provider: self.provider.clone(),
            inputs: self.inputs,
            history: self.history,
            stats: self.stats,
            excursions: self.excursions,
            node: self.node,
            outputs: self.outputs,
            contact_hint: self.contact.qp.qp.active_hint().to_vec(),
            role: self.role,
            response: self.response,
            initial_response: self.initial_response,
            me_armed: self.me_armed,
            reference_tasks: self.reference_tasks.clone(),
            learned: self.learning.as_ref().map(|l| {
                let nodes = |c: &WholeCycle| -> Vec<[f64; crate::multibody::model::NQ]> {
                    c.nodes().iter().map(|q| (*q).into()).collect()
                };
                let previous = l
                    .blend
                    .as_ref()
                    .is_some_and(|b| b.own_cycle && l.previous.is_valid());
                LearnedState {
                    learner: l.learner.clone(),
                    next_detect: l.next_detect,
                    blend: l.blend.clone(),
                    in_force: l.in_force,
                    nodes: if l.in_force {
                        nodes(&self.cycle)
                    } else {
                        Vec::new()
                    },
                    stats: l.in_force.then(|| *self.cycle.stats()),
                    previous_nodes: if previous {
                        nodes(&l.previous)
                    } else {
                        Vec::new()
                    },
                    previous_stats: previous.then(|| *l.previous.stats()),
                }
            }),
        }
    }

    /// Restores a state taken by `snapshot` (of a simulation with any parameters).
    pub fn restore(&mut self, s: &Snapshot) -> Result<(), SimError> {
        if s.version != SNAPSHOT_VERSION {
            return Err(SimError::State(format!(
                "snapshot version {} is not supported (expected {SNAPSHOT_VERSION})",
                s.version
            )));
        }
        s.params.validate()?;
        if s.params != self.params || s.role != self.role {
            let fresh = Self::build(
                s.params,
                s.start_time,
                Some(&s.initial_inputs),
                s.role,
                &s.initial_response,
                s.provider.table(),
            )?;
            *self = fresh;
        }
        self.response = s.response;
        self.initial_response = s.initial_response;
        self.start_time = s.start_time;
        self.initial_inputs = s.initial_inputs;
        self.state = s.ergo;
        self.ik.set_warm_start(s.warm);
        self.provider = s.provider.clone();
        self.inputs = s.inputs;
        self.history = s.history;
        self.stats = s.stats;
        self.excursions = s.excursions;
        self.node = s.node;
        self.outputs = s.outputs;
        self.contact.qp.qp.set_active_hint(&s.contact_hint);
        if matches!(self.provider, TaskProvider::Table { .. }) {
            // the snapshot's table may be another one than the cache holds (same parameters)
            self.refresh_cache();
            self.ik.set_warm_start(s.warm);
        }
        self.me_armed = s.me_armed;
        if s.reference_tasks.is_some() {
            self.reference_tasks = s.reference_tasks.clone();
        }
        if let (Some(l), Some(ls)) = (self.learning.as_mut(), &s.learned) {
            l.learner = ls.learner.clone();
            l.learner.after_deserialize();
            l.next_detect = ls.next_detect;
            l.blend = ls.blend.clone();
            l.in_force = ls.in_force;
            // the solutions the blend and the reference use, as they were
            let restore = |c: &mut WholeCycle,
                           nodes: &[[f64; crate::multibody::model::NQ]],
                           stats: Option<crate::inverse_kinematics::whole_cycle::CycleStats>,
                           tasks: &TaskProvider| {
                let q: Vec<VecQ> = nodes.iter().map(|a| VecQ::from(*a)).collect();
                c.restore_solution(&q, stats.unwrap_or_default(), &|b| {
                    tasks.phase_tasks(b).unwrap_or_default()
                });
            };
            if let Some(BlendState {
                from,
                own_cycle: true,
                ..
            }) = &ls.blend
            {
                restore(&mut l.previous, &ls.previous_nodes, ls.previous_stats, from);
                l.previous_key = CycleKey::of(from);
            }
            if ls.in_force {
                if let Some(tasks) = &self.reference_tasks {
                    restore(&mut self.cycle, &ls.nodes, ls.stats, tasks);
                    self.cycle_key = CycleKey::of(tasks);
                }
            } else {
                self.refresh_cache();
            }
            self.ik.set_warm_start(s.warm);
        }
        self.me_motion = None;
        self.generation = next_generation();
        self.last = None;
        Ok(())
    }

    /// Back to the start time with the parameters in force.
    pub fn reset(&mut self) -> Result<(), SimError> {
        *self = Self::build(
            self.params,
            self.start_time,
            Some(&self.initial_inputs),
            self.role,
            &self.initial_response,
            self.provider.table(),
        )?;
        Ok(())
    }
}
