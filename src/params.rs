//! Model parameters: every number of the model (`docs/MODEL.md` sections 3–10), with its default and its
//! validation.
//!
//! All values are SI (m, kg, s, rad, N, N·m). Angles are stored in rad even where `docs/MODEL.md`
//! quotes degrees. Each group is a plain serde struct so that a parameter set can be
//! written to and read from `resources/` and the command line; `Params::validate` refuses an
//! invalid set with an error naming the parameter (by its public FMU name) and the reason.

use serde::{Deserialize, Serialize};

use crate::error::SimError;

/// Number of paddler degrees of freedom q1..q22.
pub const N_PADDLER: usize = 22;

/// Public names of q1..q22 (`docs/MODEL.md` section 11, "The FMU"), in model order.
pub const JOINT_NAMES: [&str; N_PADDLER] = [
    "pelvisRotation",
    "hipFlexionRight",
    "hipAbductionRight",
    "kneeFlexionRight",
    "hipFlexionLeft",
    "hipAbductionLeft",
    "kneeFlexionLeft",
    "thoraxFlexion",
    "thoraxLateralBending",
    "thoraxRotation",
    "shoulderFlexionRight",
    "shoulderAbductionRight",
    "shoulderRotationRight",
    "elbowFlexionRight",
    "forearmPronationRight",
    "wristFlexionRight",
    "shoulderFlexionLeft",
    "shoulderAbductionLeft",
    "shoulderRotationLeft",
    "elbowFlexionLeft",
    "forearmPronationLeft",
    "wristFlexionLeft",
];

/// Public names of the seven task signals (`docs/MODEL.md` section 4, "Kinematic tasks"), in task order.
pub const TASK_NAMES: [&str; 7] = [
    "task.paddle.x",
    "task.paddle.y",
    "task.paddle.z",
    "task.paddle.azimuth",
    "task.paddle.elevation",
    "task.pelvis.rotation",
    "task.thorax.rotation",
];

/// Athlete anthropometry inputs (`docs/MODEL.md` section 3, "Anthropometry").
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct AthleteParams {
    /// Body mass [kg] (default 75 kg, Begon's thesis p.49).
    pub mass: f64,
    /// Stature [m] (default 1.80 m).
    pub stature: f64,
    /// Sex used to select the de Leva column (false: male).
    pub female: bool,
    /// Segment-length overrides [m]; 0 means "de Leva mean length scaled by stature".
    pub lengths: SegmentLengths,
}

/// Segment lengths [m]; a value of 0 selects the scaled de Leva length.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct SegmentLengths {
    /// Head, VERT–MIDG.
    pub head: f64,
    /// Upper trunk, SUPR–XYPH.
    pub upper_trunk: f64,
    /// Middle trunk, XYPH–OMPH.
    pub middle_trunk: f64,
    /// Lower trunk (pelvis), OMPH–MIDH.
    pub lower_trunk: f64,
    /// Upper arm, SJC–EJC.
    pub upper_arm: f64,
    /// Forearm, EJC–WJC.
    pub forearm: f64,
    /// Hand, WJC–MET3.
    pub hand: f64,
    /// Thigh, HJC–KJC.
    pub thigh: f64,
    /// Shank, KJC–LMAL (knee to ankle joint centre).
    pub shank: f64,
    /// Foot, HEEL–TTIP.
    pub foot: f64,
}

impl SegmentLengths {
    /// Public names (`athlete.length.NAME`) in the order of [`Self::as_array`], which is also
    /// the order of `model::anthropometry::SEGMENTS`.
    pub const NAMES: [&'static str; 10] = [
        "head",
        "upperTrunk",
        "middleTrunk",
        "lowerTrunk",
        "upperArm",
        "forearm",
        "hand",
        "thigh",
        "shank",
        "foot",
    ];

    /// The ten lengths as an array [m].
    pub fn as_array(&self) -> [f64; 10] {
        [
            self.head,
            self.upper_trunk,
            self.middle_trunk,
            self.lower_trunk,
            self.upper_arm,
            self.forearm,
            self.hand,
            self.thigh,
            self.shank,
            self.foot,
        ]
    }

    /// Mutable access to length `i` of [`Self::as_array`] (`i` ≥ 9 gives the foot).
    pub fn get_mut(&mut self, i: usize) -> &mut f64 {
        match i {
            0 => &mut self.head,
            1 => &mut self.upper_trunk,
            2 => &mut self.middle_trunk,
            3 => &mut self.lower_trunk,
            4 => &mut self.upper_arm,
            5 => &mut self.forearm,
            6 => &mut self.hand,
            7 => &mut self.thigh,
            8 => &mut self.shank,
            _ => &mut self.foot,
        }
    }
}

/// Reference geometry of the paddler, paddle, trolley and ropes (`docs/MODEL.md` section 10, "Defaults and the default run"), all *estimated*
/// unless noted.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct GeometryParams {
    /// Half distance between the hip joint centres [m] (pelvis frame y).
    pub hip_half_width: f64,
    /// Height of the lumbar joint above the mid-hip point [m] (pelvis frame z).
    pub lumbar_height: f64,
    /// Half distance between the shoulder joint centres [m] (thorax frame y).
    pub shoulder_half_width: f64,
    /// Height of the shoulder joint centres above the lumbar joint [m] (thorax frame z).
    pub shoulder_height: f64,
    /// Height of the neck base (head's MIDG point) above the shoulder line [m].
    pub neck_height: f64,
    /// Seat contact point S below the mid-hip point [m] (pelvis frame z, negative down).
    pub seat_z: f64,
    /// Footrest: ankle joint centre x in T [m].
    pub footrest_x: f64,
    /// Footrest: ankle joint centre |y| in T [m].
    pub footrest_half_width: f64,
    /// Footrest: ankle joint centre z in T [m].
    pub footrest_z: f64,
    /// Heel position relative to the ankle joint centre along the foot's long axis [m]
    /// (negative: behind the ankle), used to place the foot's centre of mass.
    pub heel_x: f64,
    /// Heel position below the ankle joint centre [m] (negative: below).
    pub heel_z: f64,
    /// Paddle tip-to-tip length [m] (1.645 m, Begon's thesis Tab 2.1).
    pub paddle_length: f64,
    /// Distance of each grip from the paddle middle [m].
    pub grip_half_spacing: f64,
    /// Offset of the paddle shaft from the hand's long axis towards the palm [m].
    pub grip_palm_offset: f64,
    /// Paddle mass [kg], split evenly between the two half-paddles (uniform rods).
    pub paddle_mass: f64,
    /// Rope guide (pulley exit) point x in W [m].
    pub rope_guide_x: f64,
    /// Rope guide |y| in W [m] (right guide at -y).
    pub rope_guide_half_width: f64,
    /// Rope guide z in W [m].
    pub rope_guide_z: f64,
    /// Trolley mass [kg].
    pub trolley_mass: f64,
    /// Rail travel: lowest trolley position [m] (a warning is reported outside).
    pub rail_min: f64,
    /// Rail travel: highest trolley position [m].
    pub rail_max: f64,
}

/// Which task source drives the inverse kinematics (`docs/MODEL.md` section 4, "Kinematic tasks").
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum TaskSource {
    /// Fourier series of eq. 2 with the coefficients of `TaskParams::coefficients`.
    Fourier = 0,
    /// Seven values (and derivatives) supplied by the caller at every instant.
    External = 1,
    /// A periodic table of one cycle read from the file named by the FMU parameter
    /// `task.file` (see [`crate::inverse_kinematics::task_table`]).
    Table = 2,
}

/// Kinematic task parameters (`docs/MODEL.md` section 4, "Kinematic tasks").
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct TaskParams {
    /// Task source selector.
    pub source: TaskSource,
    /// Stroke rate [strokes/min]; one cycle (right + left stroke) lasts 120 / rate seconds.
    pub stroke_rate: f64,
    /// Fourier coefficients c1..c5 of eq. 2 for the seven tasks, in `TASK_NAMES` order
    /// (m for the paddle position, rad for the angles).
    pub coefficients: [[f64; 5]; 7],
    /// Number N of harmonics of the Fourier series (0..=[`MAX_HARMONICS`]; 2 is eq. 2):
    /// harmonic k uses c(2k) cos kβ + c(2k+1) sin kβ; coefficients above c(2N+1) are ignored.
    #[serde(default = "default_harmonics")]
    pub harmonics: u32,
    /// Coefficients c6..c21 (harmonics 3..=10: c(2k) of cos kβ, c(2k+1) of sin kβ), rows in
    /// `TASK_NAMES` order; `higher[i][j]` is c(j + 6) of task i.
    #[serde(default)]
    pub higher: [[f64; N_HIGHER]; 7],
    /// Whether the paddle positions of the Fourier and Table tasks are those of the reference
    /// athlete (1.80 m, male) and follow this athlete's arm length (`task.followAthlete`):
    /// the cycle's mean paddle position in T is scaled about T's origin by the ratio of the
    /// arm lengths (upper arm + forearm + hand); amplitudes and angles are unchanged.
    #[serde(default = "default_follow_athlete")]
    pub follow_athlete: bool,
}

fn default_follow_athlete() -> bool {
    true
}

/// Largest number of harmonics of the Fourier task series.
pub const MAX_HARMONICS: u32 = 10;
/// Number of coefficients beyond c5 per task signal (harmonics 3..=[`MAX_HARMONICS`]).
pub const N_HIGHER: usize = 2 * (MAX_HARMONICS as usize - 2);

fn default_harmonics() -> u32 {
    2
}

impl TaskParams {
    /// Fourier coefficient c`n` (1-based, 1..=2·MAX_HARMONICS+1) of task `i`.
    pub fn coefficient(&self, i: usize, n: usize) -> f64 {
        if n <= 5 {
            self.coefficients[i][n - 1]
        } else {
            self.higher[i][n - 6]
        }
    }
    /// Sets Fourier coefficient c`n` (1-based) of task `i`.
    pub fn set_coefficient(&mut self, i: usize, n: usize, v: f64) {
        if n <= 5 {
            self.coefficients[i][n - 1] = v;
        } else {
            self.higher[i][n - 6] = v;
        }
    }
}

/// Joint range of one paddler DoF [rad].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct JointRange {
    /// Lower limit [rad].
    pub min: f64,
    /// Upper limit [rad].
    pub max: f64,
}

/// Inverse-kinematics settings (`docs/MODEL.md` section 5, "Inverse kinematics").
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct IkParams {
    /// Damping λ of the damped pseudo-inverse [-] (relative to the Jacobian's scale, m).
    pub damping: f64,
    /// Convergence tolerance on the task residual [m] and on the projected gradient [-].
    pub tolerance: f64,
    /// Maximum iterations per solve.
    pub max_iterations: u32,
    /// A converged joint step beyond this, relative to the warm-start prediction, is counted
    /// as a branch jump (fold) [rad].
    pub jump_threshold: f64,
    /// Joint ranges of q1..q22 (defaults of `docs/MODEL.md` section 10).
    pub ranges: [JointRange; N_PADDLER],
    /// Weights w_i of the criterion H = Σ w_i ((q_i − q̄_i)/Δq_i)² for the 14 free upper-body
    /// joints, in `IK_WEIGHT_JOINTS` order (`ik.weight.NAME`; all 1: the paper's criterion) [-].
    pub weights: [f64; N_IK_WEIGHTS],
    /// Weight κ of the range barrier κ Σ ((q_i − q̄_i)/(Δq_i/2))⁸ over the same joints
    /// (`ik.term.rangeBarrier`; 0: off, the paper's criterion) [-].
    pub range_barrier: f64,
    /// How the redundancy is resolved (`ik.resolution`): over the whole cycle for periodic
    /// tasks (the default) or instant by instant (the paper's).
    #[serde(default)]
    pub resolution: Resolution,
    /// Weight μ of the whole-cycle smoothing term μ Σ ‖D Q″(β)‖² (`ik.wholeCycle.smoothing`;
    /// Q″ the phase acceleration [rad/rad²], D = diag(1/Δq)) [-].
    #[serde(default = "default_smoothing")]
    pub smoothing: f64,
    /// Weight τ of the whole-cycle hard range barrier τ Σ −ln(1 − x²), x the joint's
    /// position in its range from −1 to 1 (`ik.wholeCycle.boundBarrier`) [-].
    #[serde(default = "default_bound_barrier")]
    pub bound_barrier: f64,
    /// The criterion of the whole-cycle problem (`ik.wholeCycle.criterion`).
    #[serde(default)]
    pub cycle_criterion: CycleCriterion,
    /// The technique whose whole-cycle solution External tasks follow
    /// (`ik.externalReference`).
    #[serde(default)]
    pub external_reference: ExternalReference,
}

/// The technique whose whole-cycle solution External tasks follow (`ik.externalReference`;
/// `docs/MODEL.md`, "The cycle learned from the inputs").
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub enum ExternalReference {
    /// 0: the parameters' Fourier tasks (`task.*`, `task.strokeRate`).
    #[default]
    Parameters,
    /// 1: the cycle the inputs paddle, learned from them cycle by cycle
    /// ([`crate::inverse_kinematics::input_cycle`]); the parameters' tasks until a cycle is
    /// known and while the inputs do not repeat.
    Learned,
}

impl ExternalReference {
    /// The FMU's Integer code.
    pub fn code(self) -> i32 {
        match self {
            ExternalReference::Parameters => 0,
            ExternalReference::Learned => 1,
        }
    }
    /// The reference of an Integer code.
    pub fn from_code(v: i32) -> Option<Self> {
        match v {
            0 => Some(ExternalReference::Parameters),
            1 => Some(ExternalReference::Learned),
            _ => None,
        }
    }
}

/// How the redundancy of the upper body is resolved (`ik.resolution`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub enum Resolution {
    /// 0: instant by instant, the stationary point of H on the task manifold at each t (the
    /// paper's eq. 3 approach).
    Pointwise,
    /// 1: over the whole cycle: Σ H + smoothing, periodic, with hard joint bounds
    /// ([`crate::inverse_kinematics::whole_cycle`]), for the Fourier or Table tasks themselves; External tasks
    /// follow the whole-cycle solution of the parameters' Fourier tasks (the reference
    /// technique) as the pose closest to it on the inputs' task manifold.
    #[default]
    WholeCycle,
}

impl Resolution {
    /// The FMU's Integer code.
    pub fn code(self) -> i32 {
        match self {
            Resolution::Pointwise => 0,
            Resolution::WholeCycle => 1,
        }
    }
    /// The resolution of an Integer code.
    pub fn from_code(v: i32) -> Option<Self> {
        match v {
            0 => Some(Resolution::Pointwise),
            1 => Some(Resolution::WholeCycle),
            _ => None,
        }
    }
}

/// The criterion of the whole-cycle problem (`ik.wholeCycle.criterion`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub enum CycleCriterion {
    /// 0: the range criterion H (weights and range barrier) plus the smoothing term.
    #[default]
    Range,
    /// 1: minimum phase acceleration: the smoothing term (μ at least 1) with H weighted 0.01
    /// (it only fixes the modes the acceleration does not see).
    MinimumAcceleration,
}

impl CycleCriterion {
    /// The FMU's Integer code.
    pub fn code(self) -> i32 {
        match self {
            CycleCriterion::Range => 0,
            CycleCriterion::MinimumAcceleration => 1,
        }
    }
    /// The criterion of an Integer code.
    pub fn from_code(v: i32) -> Option<Self> {
        match v {
            0 => Some(CycleCriterion::Range),
            1 => Some(CycleCriterion::MinimumAcceleration),
            _ => None,
        }
    }
}

/// Default whole-cycle smoothing weight μ.
pub const DEFAULT_SMOOTHING: f64 = 1.0;
/// Default whole-cycle hard range barrier weight τ.
pub const DEFAULT_BOUND_BARRIER: f64 = 0.1;

fn default_smoothing() -> f64 {
    DEFAULT_SMOOTHING
}

fn default_bound_barrier() -> f64 {
    DEFAULT_BOUND_BARRIER
}

/// Number of criterion weights (the free upper-body joints q8, q9, q11–q22).
pub const N_IK_WEIGHTS: usize = 14;

/// Paddler coordinates (1-based q index) of the criterion weights, in `IkParams::weights`
/// order: q8, q9, q11..q22.
pub const IK_WEIGHT_JOINTS: [usize; N_IK_WEIGHTS] =
    [8, 9, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22];

/// Ergometer parameters (`docs/MODEL.md` section 7, "Ergometer").
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ErgometerParams {
    /// Bungee eq. 4 coefficient a1 [N/m].
    pub bungee_a1: f64,
    /// Bungee coefficient a2 [N/m²].
    pub bungee_a2: f64,
    /// Bungee coefficient a3 [N/m³].
    pub bungee_a3: f64,
    /// Coulomb rail friction F_c [N] (default measured, [`DEFAULT_FRICTION_COULOMB`]; 0: the
    /// paper's frictionless model).
    pub friction_coulomb: f64,
    /// Viscous rail friction c [N·s/m].
    pub friction_viscous: f64,
    /// Coulomb regularisation speed v_s [m/s].
    pub friction_speed: f64,
    /// Return-cord torque eq. 8, first Gaussian amplitude k1 [N·m].
    pub cord_k1: f64,
    /// First Gaussian centre n1 [turns].
    pub cord_n1: f64,
    /// First Gaussian width w1 [turns].
    pub cord_w1: f64,
    /// Second Gaussian amplitude k2 [N·m].
    pub cord_k2: f64,
    /// Second Gaussian centre n2 [turns].
    pub cord_n2: f64,
    /// Second Gaussian width w2 [turns].
    pub cord_w2: f64,
    /// Cord turns on each pulley at t = 0 [turns] (`cord.reference` = start, the paper's).
    pub cord_initial_turns: f64,
    /// Where the cord turns are counted from (`cord.reference`): the rope's length at rest
    /// (the default) or at t = 0 (the paper's).
    #[serde(default)]
    pub cord_reference: CordReference,
    /// Cord turns on each pulley with its rope at rest, fully wound [turns] (`cord.restTurns`).
    #[serde(default = "default_cord_rest_turns")]
    pub cord_rest_turns: f64,
    /// Rope length at rest [m] (`rope.restLength`): the guide-to-tip distance with the rope
    /// fully wound back on its pulley, the same for both sides.
    #[serde(default = "default_rope_rest_length")]
    pub rope_rest_length: f64,
    /// Air-brake torque eq. 9, p0 [N·m] (negative: resisting).
    pub brake_p0: f64,
    /// Air-brake torque p1 [N·m·s].
    pub brake_p1: f64,
    /// Air-brake torque p2 [N·m·s²].
    pub brake_p2: f64,
    /// Flywheel + fan inertia about the shaft I29 [kg·m²].
    pub shaft_inertia: f64,
    /// Inertia of each rope pulley I30 = I31 [kg·m²].
    pub pulley_inertia: f64,
    /// Radius of each rope pulley R30 = R31 [m].
    pub pulley_radius: f64,
    /// Rope model (`rope.model`): rigid (the paper's) or compliant.
    #[serde(default)]
    pub rope_model: RopeModel,
    /// Stiffness k of each compliant rope [N/m] (`rope.stiffness`).
    #[serde(default = "default_rope_stiffness")]
    pub rope_stiffness: f64,
    /// Damping c of each compliant rope [N·s/m] (`rope.damping`).
    #[serde(default = "default_rope_damping")]
    pub rope_damping: f64,
}

/// Default stiffness of a compliant rope [N/m]: a 3 m cord of 4 mm braid with an axial
/// stiffness EA ≈ 6·10⁴ N (between polyester, ≈ 2.4·10⁴ N from 2.5 % stretch at 600 N, and
/// Dyneema, ≈ 10⁵ N from 1 % at 1 kN), k = EA / L (estimated).
pub const DEFAULT_ROPE_STIFFNESS: f64 = 2e4;
/// Default damping of a compliant rope [N·s/m]. The rope stands for all the series
/// compliance between the prescribed tips and the shaft (cord, paddle shaft, grip), and with
/// prescribed tips it is the only damping of the catch: the shaft's and a pulley's inertia
/// seen through the rope, m = (I29 + I_p)/R² = 12.4 kg, oscillates on k at √(k/m) = 40 rad/s.
/// A cord's own loss factor (η ≈ 0.1, c ≈ 30 N·s/m) lets that ring through the whole drive
/// (peaks 65 % above the rigid model's), which measured paddle forces do not show; the default
/// damps the catch critically, c = 2√(k m) ≈ 1000 N·s/m (estimated).
pub const DEFAULT_ROPE_DAMPING: f64 = 1000.0;

/// Default Coulomb rail friction of the trolley [N] (measured): about 20 N on the
/// instrumented ergometer of Begon, Colloud & Lacouture (2009, Sports Eng 11:67) and Begon's
/// thesis. No viscous part was measured; the default viscous coefficient is 0 (estimated).
pub const DEFAULT_FRICTION_COULOMB: f64 = 20.0;

/// Default cord turns at the rope's rest length [turns]: the paper's 2 turns of preload
/// (estimated: the paper gives them at the start, not at rest).
pub const DEFAULT_CORD_REST_TURNS: f64 = 2.0;
/// Default rope length at rest [m] (estimated): 3 cm inside the shortest guide-to-tip
/// distance of the default run (0.98 m, at the catch), so that the cord keeps at least its
/// preload over the whole stroke.
pub const DEFAULT_ROPE_REST_LENGTH: f64 = 0.95;

fn default_cord_rest_turns() -> f64 {
    DEFAULT_CORD_REST_TURNS
}

fn default_rope_rest_length() -> f64 {
    DEFAULT_ROPE_REST_LENGTH
}

fn default_rope_stiffness() -> f64 {
    DEFAULT_ROPE_STIFFNESS
}

fn default_rope_damping() -> f64 {
    DEFAULT_ROPE_DAMPING
}

/// Where the return cords' turns are counted from (`cord.reference`). The `Default` of the
/// type is the paper's, for parameters serialised before the field existed; the model's
/// default parameter is [`CordReference::Rest`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub enum CordReference {
    /// 0: each pulley has `cord.initialTurns` at t = 0, whatever its rope's length then (the
    /// paper's; a rope paid out at the start is counted as wound).
    #[default]
    Start,
    /// 1: each pulley has `cord.restTurns` when its rope is at `rope.restLength`, the same for
    /// both sides; the turns follow the rope's length, N = N_rest + (ℓ − ℓ_rest) / (2π R).
    Rest,
}

impl CordReference {
    /// The code of `cord.reference`.
    pub fn code(self) -> i32 {
        match self {
            CordReference::Start => 0,
            CordReference::Rest => 1,
        }
    }

    /// The reference of a `cord.reference` code.
    pub fn from_code(v: i32) -> Option<Self> {
        match v {
            0 => Some(CordReference::Start),
            1 => Some(CordReference::Rest),
            _ => None,
        }
    }
}

/// Rope model selector (`rope.model`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub enum RopeModel {
    /// 0: inextensible ropes, the pulley angles follow the tips (the paper's model).
    #[default]
    Rigid,
    /// 1: each rope a damped linear spring between tip and pulley; the pulleys are states.
    Compliant,
}

impl RopeModel {
    /// The FMU's Integer code.
    pub fn code(self) -> i32 {
        match self {
            RopeModel::Rigid => 0,
            RopeModel::Compliant => 1,
        }
    }
    /// The model of an Integer code.
    pub fn from_code(v: i32) -> Option<Self> {
        match v {
            0 => Some(RopeModel::Rigid),
            1 => Some(RopeModel::Compliant),
            _ => None,
        }
    }
}

/// Initial state (`docs/MODEL.md` section 7, "Ergometer").
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct InitialParams {
    /// Trolley position q26 at t = 0 [m].
    pub trolley_position: f64,
    /// Trolley velocity at t = 0 [m/s].
    pub trolley_velocity: f64,
    /// Shaft angle q29 at t = 0 [rad].
    pub shaft_angle: f64,
    /// Requested shaft speed ω0 at t = 0 [rad/s]; the consistent start raises it to the
    /// fastest paying-out pulley.
    pub shaft_speed: f64,
}

/// Integrator settings (`docs/MODEL.md` section 8, "Integrator").
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SolverParams {
    /// Relative and absolute local error tolerance of the embedded Runge–Kutta method [-].
    pub tolerance: f64,
    /// Time tolerance of the event location [s].
    pub event_tolerance: f64,
    /// Largest internal step [s].
    pub max_step: f64,
    /// Largest distance between two exact kinematic nodes inside a communication step [s]
    /// (between nodes the prescribed motion is interpolated, see `paddler::InterpolatedSource`).
    pub kinematics_step: f64,
    /// Whether Fourier tasks use the motion cache (the IK solved once per cycle at phase
    /// nodes and interpolated, see `motion_cache`) instead of an IK solve at every node.
    pub motion_cache: bool,
}

/// How the two half-paddles are joined (`paddle.junction`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub enum PaddleJunction {
    /// 0: the loop is cut at the paddle middle, no force between the halves (the paper's).
    #[default]
    Cut,
    /// 1: a rigid paddle: the halves exchange a wrench at the middle, chosen to minimise the
    /// sum of the squared arm joint torques.
    Rigid,
}

impl PaddleJunction {
    /// The FMU's Integer code.
    pub fn code(self) -> i32 {
        match self {
            PaddleJunction::Cut => 0,
            PaddleJunction::Rigid => 1,
        }
    }
    /// The junction of an Integer code.
    pub fn from_code(v: i32) -> Option<Self> {
        match v {
            0 => Some(PaddleJunction::Cut),
            1 => Some(PaddleJunction::Rigid),
            _ => None,
        }
    }
}

/// Contact model selector (`contact.model`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum ContactModel {
    /// 0: the paper's weighted pseudo-inverse (eq. 19): seat force and two foot forces.
    PseudoInverse,
    /// 1: the constrained distribution: seat force with roll and yaw moments, two foot forces,
    /// unilateral seat, friction pyramids, strap limit, seat moment capacities.
    Constrained,
}

impl ContactModel {
    /// The FMU's Integer code.
    pub fn code(self) -> i32 {
        match self {
            ContactModel::PseudoInverse => 0,
            ContactModel::Constrained => 1,
        }
    }
    /// The model of an Integer code.
    pub fn from_code(v: i32) -> Option<Self> {
        match v {
            0 => Some(ContactModel::PseudoInverse),
            1 => Some(ContactModel::Constrained),
            _ => None,
        }
    }
}

/// Contact-force distribution (`docs/MODEL.md` section 9, "Inverse dynamics"): the weights of eq. 19 and the constrained model.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ContactParams {
    /// Which distribution (`contact.model`).
    pub model: ContactModel,
    /// Weights of the seat force components x, y, z [1/N²] (relative).
    pub seat: [f64; 3],
    /// Weights of each foot force's components x, y, z [1/N²] (relative).
    pub foot: [f64; 3],
    /// Weight of the seat's roll (x) moment, constrained model only [1/(N·m)²].
    pub seat_roll_weight: f64,
    /// Friction coefficient seat–buttocks μ_seat [-].
    pub mu_seat: f64,
    /// Friction coefficient footrest–foot μ_foot [-].
    pub mu_foot: f64,
    /// Largest pull of each foot on its strap, along the footrest normal, F_strap [N].
    pub strap_force: f64,
    /// Effective radius of the seat's friction torque r_seat: M_z = −μ_seat r_seat F_z
    /// tanh(q̇1/ω_s) [m] (0: no yaw moment).
    pub seat_yaw_radius: f64,
    /// Regularisation speed ω_s of the seat's yaw friction [rad/s].
    pub seat_yaw_speed: f64,
    /// Lateral reach of the seat's centre of pressure: |M_x| ≤ F_z · this [m].
    pub seat_roll_arm: f64,
    /// Inclination of the footrest plate from the vertical, its normal on the foot being
    /// n = (−cos α, 0, sin α) in T [rad].
    pub footrest_angle: f64,
    /// How the half-paddles are joined (`paddle.junction`).
    #[serde(default)]
    pub junction: PaddleJunction,
}

/// The complete parameter set.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Params {
    /// Anthropometry.
    pub athlete: AthleteParams,
    /// Geometry.
    pub geometry: GeometryParams,
    /// Kinematic tasks.
    pub task: TaskParams,
    /// Inverse kinematics.
    pub ik: IkParams,
    /// Ergometer.
    pub ergometer: ErgometerParams,
    /// Initial state.
    pub initial: InitialParams,
    /// Integrator.
    pub solver: SolverParams,
    /// Contact weights.
    pub contact: ContactParams,
    /// Coupling of the split FMUs (used by AirBrakeErgometer only).
    #[serde(default)]
    pub coupling: CouplingParams,
}

/// Parameters of the ergometer side of the split system (AirBrakeErgometer): what it must
/// know of the paddler, which it does not model.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct CouplingParams {
    /// Mass of the paddler and paddle carried by the trolley, `athlete.totalMass` [kg]
    /// (0: not set; AirBrakeErgometer requires > 0).
    pub total_mass: f64,
    /// Largest distance a tip position input may lie from where the previous step's
    /// extension of the tip motion put it, `coupling.maxTipJump` [m] (> 0).
    pub max_tip_jump: f64,
}

impl Default for CouplingParams {
    fn default() -> Self {
        Self {
            total_mass: 0.0,
            max_tip_jump: 0.01,
        }
    }
}

const fn deg(x: f64) -> f64 {
    x * std::f64::consts::PI / 180.0
}

const fn range_deg(min: f64, max: f64) -> JointRange {
    JointRange {
        min: deg(min),
        max: deg(max),
    }
}

/// Default criterion weights `ik.weight.*` (q8, q9, q11..q22; the model document gives the
/// reasoning): lateral bending is weighted so that the soft direction of the paper's
/// criterion stiffens.
pub const DEFAULT_IK_WEIGHTS: [f64; N_IK_WEIGHTS] = [
    1.0, 6.0, 1.0, 1.0, 3.0, 1.0, 1.0, 1.0, 1.0, 1.0, 3.0, 1.0, 1.0, 1.0,
];

/// Default weight of the range barrier `ik.term.rangeBarrier`.
pub const DEFAULT_RANGE_BARRIER: f64 = 0.2;

/// Default joint ranges (`docs/MODEL.md` section 10, "Defaults and the default run"),
/// q1..q22.
pub const DEFAULT_RANGES: [JointRange; N_PADDLER] = [
    range_deg(-35.0, 35.0),  // pelvis rotation
    range_deg(40.0, 140.0),  // hip flexion R
    range_deg(-20.0, 45.0),  // hip abduction R
    range_deg(0.0, 150.0),   // knee flexion R
    range_deg(40.0, 140.0),  // hip flexion L
    range_deg(-20.0, 45.0),  // hip abduction L
    range_deg(0.0, 150.0),   // knee flexion L
    range_deg(-30.0, 60.0),  // thorax flexion
    range_deg(-35.0, 35.0),  // thorax lateral bending
    range_deg(-50.0, 50.0),  // thorax axial rotation
    range_deg(-50.0, 180.0), // shoulder flexion R
    range_deg(-30.0, 150.0), // shoulder abduction R
    range_deg(-90.0, 90.0),  // shoulder internal rotation R
    range_deg(0.0, 150.0),   // elbow flexion R
    range_deg(-90.0, 90.0),  // pronation R
    range_deg(-70.0, 80.0),  // wrist flexion R
    range_deg(-50.0, 180.0), // shoulder flexion L
    range_deg(-30.0, 150.0), // shoulder abduction L
    range_deg(-90.0, 90.0),  // shoulder internal rotation L
    range_deg(0.0, 150.0),   // elbow flexion L
    range_deg(-90.0, 90.0),  // pronation L
    range_deg(-70.0, 80.0),  // wrist flexion L
];

/// Default Fourier coefficients (`docs/MODEL.md` section 4, "Kinematic tasks"), rows in `TASK_NAMES` order.
pub const DEFAULT_COEFFICIENTS: [[f64; 5]; 7] = [
    [0.35, 0.0, 0.0, 0.06, 0.0],   // Px
    [0.0, 0.0, 0.08, 0.0, 0.0],    // Py
    [0.42, 0.0, 0.0, 0.04, 0.0],   // Pz
    [0.0, 0.60, 0.0, 0.0, 0.0],    // azimuth
    [0.0, -0.20, -0.55, 0.0, 0.0], // elevation
    [0.0, 0.17, 0.0, 0.0, 0.0],    // pelvis rotation
    [0.0, 0.35, 0.0, 0.0, 0.0],    // thorax rotation
];

impl Default for AthleteParams {
    fn default() -> Self {
        Self {
            mass: 75.0,
            stature: 1.80,
            female: false,
            lengths: SegmentLengths::default(),
        }
    }
}

impl Default for GeometryParams {
    fn default() -> Self {
        Self {
            hip_half_width: 0.085,
            lumbar_height: 0.15,
            shoulder_half_width: 0.19,
            shoulder_height: 0.40,
            neck_height: 0.05,
            seat_z: -0.08,
            footrest_x: 0.72,
            footrest_half_width: 0.12,
            footrest_z: -0.12,
            heel_x: -0.05,
            heel_z: -0.06,
            paddle_length: 1.645,
            grip_half_spacing: 0.32,
            grip_palm_offset: 0.02,
            paddle_mass: 0.8,
            rope_guide_x: 2.2,
            rope_guide_half_width: 0.30,
            rope_guide_z: -0.05,
            trolley_mass: 20.0,
            rail_min: 0.0,
            rail_max: 1.2,
        }
    }
}

impl Default for TaskParams {
    fn default() -> Self {
        Self {
            source: TaskSource::Fourier,
            stroke_rate: 92.0,
            coefficients: DEFAULT_COEFFICIENTS,
            harmonics: 2,
            higher: [[0.0; N_HIGHER]; 7],
            follow_athlete: true,
        }
    }
}

impl Default for IkParams {
    fn default() -> Self {
        Self {
            damping: 1e-3,
            tolerance: 1e-12,
            max_iterations: 60,
            jump_threshold: 0.15,
            ranges: DEFAULT_RANGES,
            weights: DEFAULT_IK_WEIGHTS,
            range_barrier: DEFAULT_RANGE_BARRIER,
            resolution: Resolution::WholeCycle,
            smoothing: DEFAULT_SMOOTHING,
            bound_barrier: DEFAULT_BOUND_BARRIER,
            cycle_criterion: CycleCriterion::Range,
            external_reference: ExternalReference::Parameters,
        }
    }
}

impl Default for ErgometerParams {
    fn default() -> Self {
        Self {
            bungee_a1: -300.0,
            bungee_a2: 0.0,
            bungee_a3: -50.0,
            friction_coulomb: DEFAULT_FRICTION_COULOMB,
            friction_viscous: 0.0,
            friction_speed: 0.01,
            cord_k1: 0.6,
            cord_n1: 6.0,
            cord_w1: 4.0,
            cord_k2: 0.4,
            cord_n2: 12.0,
            cord_w2: 6.0,
            cord_initial_turns: 2.0,
            cord_reference: CordReference::Rest,
            cord_rest_turns: DEFAULT_CORD_REST_TURNS,
            rope_rest_length: DEFAULT_ROPE_REST_LENGTH,
            brake_p0: -0.05,
            brake_p1: -1e-3,
            brake_p2: -2e-3,
            shaft_inertia: 0.015,
            pulley_inertia: 2e-4,
            pulley_radius: 0.035,
            rope_model: RopeModel::Rigid,
            rope_stiffness: DEFAULT_ROPE_STIFFNESS,
            rope_damping: DEFAULT_ROPE_DAMPING,
        }
    }
}

impl Default for InitialParams {
    fn default() -> Self {
        Self {
            trolley_position: 0.35,
            trolley_velocity: 0.0,
            shaft_angle: 0.0,
            shaft_speed: 0.0,
        }
    }
}

impl Default for SolverParams {
    fn default() -> Self {
        Self {
            tolerance: 1e-6,
            event_tolerance: 1e-12,
            max_step: 0.01,
            kinematics_step: 0.002,
            motion_cache: true,
        }
    }
}

impl Default for ContactParams {
    fn default() -> Self {
        Self {
            model: ContactModel::Constrained,
            seat: [100.0, 100.0, 1.0],
            foot: [1.0, 1.0, 1.0],
            seat_roll_weight: 1.0,
            mu_seat: 0.5,
            mu_foot: 0.8,
            strap_force: 300.0,
            seat_yaw_radius: 0.1,
            seat_yaw_speed: 0.05,
            seat_roll_arm: 0.1,
            footrest_angle: 0.6,
            junction: PaddleJunction::Cut,
        }
    }
}

/// The check [`Params::validate`] applies to a Real parameter (a column of its line).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Check {
    /// A finite number.
    Finite,
    /// A finite number > 0.
    Positive,
    /// A finite number >= 0.
    NonNegative,
}

/// Name of the paddler-and-paddle mass: a parameter of AirBrakeErgometer, an output of
/// KayakPaddler.
pub const TOTAL_MASS: &str = "athlete.totalMass";
/// Name of the ergometer's largest accepted tip jump.
pub const MAX_TIP_JUMP: &str = "coupling.maxTipJump";

/// The error of a Real parameter `name` of value `v` that fails `check`.
pub(crate) fn invalid(name: &str, check: Check, v: f64) -> SimError {
    let reason = match check {
        _ if !v.is_finite() => format!("must be finite, got {v}"),
        Check::Positive => format!("must be > 0, got {v}"),
        Check::NonNegative => format!("must be >= 0, got {v}"),
        Check::Finite => format!("must be finite, got {v}"),
    };
    SimError::InvalidParameter {
        name: name.to_string(),
        reason,
    }
}

/// The error of parameter `name` for `reason`.
fn refuse(name: impl Into<String>, reason: impl Into<String>) -> SimError {
    SimError::InvalidParameter {
        name: name.into(),
        reason: reason.into(),
    }
}

fn positive(name: &str, v: f64) -> Result<(), SimError> {
    check(name, Check::Positive, v)
}

fn non_negative(name: &str, v: f64) -> Result<(), SimError> {
    check(name, Check::NonNegative, v)
}

fn finite(name: &str, v: f64) -> Result<(), SimError> {
    check(name, Check::Finite, v)
}

fn check(name: &str, check: Check, v: f64) -> Result<(), SimError> {
    let ok = v.is_finite()
        && match check {
            Check::Finite => true,
            Check::Positive => v > 0.0,
            Check::NonNegative => v >= 0.0,
        };
    if ok {
        Ok(())
    } else {
        Err(invalid(name, check, v))
    }
}

impl Params {
    /// Checks every parameter; the error names the first invalid one by its public name (the
    /// name of its line in the variable table, `crate::variables`: a test sets each Real
    /// parameter of the table to a value its check column refuses and reads the name back).
    pub fn validate(&self) -> Result<(), SimError> {
        self.check_body()?;
        self.check_task_and_ik()?;
        self.check_ergometer()?;
        self.check_contacts()?;
        self.check_relations()
    }

    /// The athlete and the geometry of the paddler, the paddle and the trolley.
    fn check_body(&self) -> Result<(), SimError> {
        let a = &self.athlete;
        positive("athlete.mass", a.mass)?;
        positive("athlete.stature", a.stature)?;
        for (i, v) in a.lengths.as_array().into_iter().enumerate() {
            if !(v.is_finite() && v >= 0.0) {
                non_negative(&format!("athlete.length.{}", SegmentLengths::NAMES[i]), v)?;
            }
        }
        let g = &self.geometry;
        positive("geometry.hipHalfWidth", g.hip_half_width)?;
        positive("geometry.lumbarHeight", g.lumbar_height)?;
        positive("geometry.shoulderHalfWidth", g.shoulder_half_width)?;
        positive("geometry.shoulderHeight", g.shoulder_height)?;
        non_negative("geometry.neckHeight", g.neck_height)?;
        finite("geometry.seatZ", g.seat_z)?;
        finite("geometry.footrest.x", g.footrest_x)?;
        positive("geometry.footrest.halfWidth", g.footrest_half_width)?;
        finite("geometry.footrest.z", g.footrest_z)?;
        finite("geometry.heelX", g.heel_x)?;
        finite("geometry.heelZ", g.heel_z)?;
        positive("paddle.length", g.paddle_length)?;
        positive("paddle.gripHalfSpacing", g.grip_half_spacing)?;
        finite("paddle.gripPalmOffset", g.grip_palm_offset)?;
        positive("paddle.mass", g.paddle_mass)?;
        finite("rope.guide.x", g.rope_guide_x)?;
        non_negative("rope.guide.halfWidth", g.rope_guide_half_width)?;
        finite("rope.guide.z", g.rope_guide_z)?;
        positive("trolley.mass", g.trolley_mass)?;
        finite("trolley.railMin", g.rail_min)?;
        finite("trolley.railMax", g.rail_max)
    }

    /// The tasks and the inverse kinematics (names are built only for an error: validation
    /// runs at tunable changes, which must not allocate).
    fn check_task_and_ik(&self) -> Result<(), SimError> {
        let t = &self.task;
        positive("task.strokeRate", t.stroke_rate)?;
        for (i, row) in t.coefficients.iter().enumerate() {
            for (k, c) in row.iter().enumerate() {
                if !c.is_finite() {
                    finite(&format!("{}.c{}", TASK_NAMES[i], k + 1), *c)?;
                }
            }
        }
        for (i, row) in t.higher.iter().enumerate() {
            for (k, c) in row.iter().enumerate() {
                if !c.is_finite() {
                    finite(&format!("{}.c{}", TASK_NAMES[i], k + 6), *c)?;
                }
            }
        }
        let ik = &self.ik;
        non_negative("ik.damping", ik.damping)?;
        positive("ik.tolerance", ik.tolerance)?;
        positive("ik.jumpThreshold", ik.jump_threshold)?;
        for (i, r) in ik.ranges.iter().enumerate() {
            if !r.min.is_finite() {
                finite(&format!("joint.{}.min", JOINT_NAMES[i]), r.min)?;
            }
            if !r.max.is_finite() {
                finite(&format!("joint.{}.max", JOINT_NAMES[i]), r.max)?;
            }
        }
        for (i, &w) in ik.weights.iter().enumerate() {
            if !(w.is_finite() && w > 0.0) {
                let name = format!("ik.weight.{}", JOINT_NAMES[IK_WEIGHT_JOINTS[i] - 1]);
                positive(&name, w)?;
            }
        }
        non_negative("ik.term.rangeBarrier", ik.range_barrier)?;
        positive("ik.wholeCycle.smoothing", ik.smoothing)?;
        non_negative("ik.wholeCycle.boundBarrier", ik.bound_barrier)
    }

    /// The ergometer, the initial state, the solver and the split ergometer's own parameters.
    fn check_ergometer(&self) -> Result<(), SimError> {
        let e = &self.ergometer;
        finite("bungee.a1", e.bungee_a1)?;
        finite("bungee.a2", e.bungee_a2)?;
        finite("bungee.a3", e.bungee_a3)?;
        non_negative("friction.coulomb", e.friction_coulomb)?;
        non_negative("friction.viscous", e.friction_viscous)?;
        positive("friction.speed", e.friction_speed)?;
        finite("cord.k1", e.cord_k1)?;
        finite("cord.n1", e.cord_n1)?;
        positive("cord.w1", e.cord_w1)?;
        finite("cord.k2", e.cord_k2)?;
        finite("cord.n2", e.cord_n2)?;
        positive("cord.w2", e.cord_w2)?;
        finite("cord.initialTurns", e.cord_initial_turns)?;
        finite("cord.restTurns", e.cord_rest_turns)?;
        positive("rope.restLength", e.rope_rest_length)?;
        finite("brake.p0", e.brake_p0)?;
        finite("brake.p1", e.brake_p1)?;
        finite("brake.p2", e.brake_p2)?;
        positive("brake.shaft.inertia", e.shaft_inertia)?;
        positive("brake.pulley.inertia", e.pulley_inertia)?;
        positive("brake.pulleyRadius", e.pulley_radius)?;
        positive("rope.stiffness", e.rope_stiffness)?;
        non_negative("rope.damping", e.rope_damping)?;
        let i = &self.initial;
        finite("initial.trolley.position", i.trolley_position)?;
        finite("initial.trolley.velocity", i.trolley_velocity)?;
        finite("initial.shaft.angle", i.shaft_angle)?;
        non_negative("initial.shaft.speed", i.shaft_speed)?;
        let s = &self.solver;
        positive("solver.tolerance", s.tolerance)?;
        positive("solver.eventTolerance", s.event_tolerance)?;
        positive("solver.maxStep", s.max_step)?;
        positive("solver.kinematicsStep", s.kinematics_step)?;
        non_negative(TOTAL_MASS, self.coupling.total_mass)?;
        positive(MAX_TIP_JUMP, self.coupling.max_tip_jump)
    }

    /// The contact distribution.
    fn check_contacts(&self) -> Result<(), SimError> {
        let c = &self.contact;
        for (k, axis) in ["x", "y", "z"].iter().enumerate() {
            if !(c.seat[k].is_finite() && c.seat[k] > 0.0) {
                positive(&format!("contact.seat.weight.{axis}"), c.seat[k])?;
            }
            if !(c.foot[k].is_finite() && c.foot[k] > 0.0) {
                positive(&format!("contact.foot.weight.{axis}"), c.foot[k])?;
            }
        }
        positive("contact.seat.weight.momentX", c.seat_roll_weight)?;
        non_negative("contact.seat.friction", c.mu_seat)?;
        non_negative("contact.foot.friction", c.mu_foot)?;
        non_negative("contact.foot.strapForce", c.strap_force)?;
        non_negative("contact.seat.yawRadius", c.seat_yaw_radius)?;
        positive("contact.seat.yawSpeed", c.seat_yaw_speed)?;
        non_negative("contact.seat.rollArm", c.seat_roll_arm)?;
        finite("contact.footrest.angle", c.footrest_angle)
    }

    /// The checks that relate parameters (or concern the Integer ones, which the table's
    /// setters check but a deserialised set may break); names are built only for an error.
    fn check_relations(&self) -> Result<(), SimError> {
        let g = &self.geometry;
        if 2.0 * g.grip_half_spacing >= g.paddle_length {
            let name = "paddle.gripHalfSpacing";
            return Err(refuse(name, "the grips must lie between the paddle tips"));
        }
        if g.rail_max <= g.rail_min {
            return Err(refuse("trolley.railMax", "must exceed trolley.railMin"));
        }
        if self.task.harmonics > MAX_HARMONICS {
            let reason = format!("must be 0..={MAX_HARMONICS}, got {}", self.task.harmonics);
            return Err(refuse("task.harmonics", reason));
        }
        if self.ik.max_iterations == 0 {
            return Err(refuse("ik.maxIterations", "must be at least 1"));
        }
        for (i, r) in self.ik.ranges.iter().enumerate() {
            if r.max <= r.min {
                let reason = format!("must exceed joint.{}.min", JOINT_NAMES[i]);
                return Err(refuse(format!("joint.{}.max", JOINT_NAMES[i]), reason));
            }
        }
        let angle = self.contact.footrest_angle;
        if angle.abs() >= 0.5 * std::f64::consts::PI {
            let reason = format!("must lie strictly between -pi/2 and pi/2 rad, got {angle}");
            return Err(refuse("contact.footrest.angle", reason));
        }
        Ok(())
    }

    /// The paper's configuration: every other parameter as in `self`, the equal-weight
    /// criterion (every `ik.weight.*` 1, every `ik.term.*` 0) resolved instant by instant
    /// (`ik.resolution` 0), tasks in absolute metres (`task.followAthlete` false), the
    /// weighted pseudo-inverse (`contact.model` 0), a frictionless rail (`friction.coulomb` and
    /// `friction.viscous` 0) and the cord turns counted from t = 0 (`cord.reference` 0).
    pub fn paper(mut self) -> Self {
        self.ergometer.friction_coulomb = 0.0;
        self.ergometer.friction_viscous = 0.0;
        self.ergometer.cord_reference = CordReference::Start;
        self.ik.weights = [1.0; N_IK_WEIGHTS];
        self.ik.range_barrier = 0.0;
        self.ik.resolution = Resolution::Pointwise;
        self.task.follow_athlete = false;
        self.contact.model = ContactModel::PseudoInverse;
        self
    }

    /// Duration of one paddling cycle (a right and a left stroke) [s].
    pub fn cycle_period(&self) -> f64 {
        120.0 / self.task.stroke_rate
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_valid() {
        Params::default().validate().unwrap();
    }

    #[test]
    fn invalid_values_name_the_parameter() {
        let mut p = Params::default();
        p.athlete.mass = f64::NAN;
        let e = p.validate().unwrap_err().to_string();
        assert!(e.contains("athlete.mass"), "{e}");
        let mut p = Params::default();
        p.ergometer.pulley_radius = 0.0;
        let e = p.validate().unwrap_err().to_string();
        assert!(e.contains("brake.pulleyRadius"), "{e}");
        let mut p = Params::default();
        p.ergometer.shaft_inertia = -1.0;
        let e = p.validate().unwrap_err().to_string();
        assert!(e.contains("brake.shaft.inertia"), "{e}");
        let mut p = Params::default();
        p.ik.ranges[3].max = p.ik.ranges[3].min;
        let e = p.validate().unwrap_err().to_string();
        assert!(e.contains("kneeFlexionRight"), "{e}");
    }
}
