//! Plain-data results of the simulation at one communication point (`docs/MODEL.md`,
//! section 11 "The FMU").
//!
//! Vectors are in the world frame W (x forward towards the air brake, y to the paddler's
//! left, z up) unless named otherwise. Forces are those acting *on the paddler* (rope on tip,
//! seat on pelvis, footrest on foot), except `bungee_force` and `friction_force`, which act on
//! the trolley. Index 0 of two-element arrays is the paddler's right side.

use serde::{Deserialize, Serialize};

use crate::params::N_PADDLER;

/// Number of joint torques reported: q2..q22 (q1 is the unactuated seat rotation, balanced by
/// the contact forces).
pub const N_TORQUES: usize = N_PADDLER - 1;

/// Number of anatomical and paddle landmarks reported for drawing the paddler.
pub const N_POINTS: usize = 20;

/// Names of the landmark outputs `point.NAME.{x,y,z}` (W, m), in `Outputs::points` order.
pub const POINT_NAMES: [&str; N_POINTS] = [
    "seat",
    "hipRight",
    "kneeRight",
    "ankleRight",
    "hipLeft",
    "kneeLeft",
    "ankleLeft",
    "lumbar",
    "neck",
    "headTop",
    "shoulderRight",
    "elbowRight",
    "wristRight",
    "gripRight",
    "shoulderLeft",
    "elbowLeft",
    "wristLeft",
    "gripLeft",
    "paddleMiddle",
    "trolley",
];

/// Every output of the simulation at one instant.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Outputs {
    /// Time [s].
    pub time: f64,
    /// Trolley position q26 [m].
    pub trolley_position: f64,
    /// Trolley velocity [m/s].
    pub trolley_velocity: f64,
    /// Trolley acceleration [m/s²].
    pub trolley_acceleration: f64,
    /// Shaft angle q29 [rad].
    pub shaft_angle: f64,
    /// Shaft speed ω [rad/s].
    pub shaft_speed: f64,
    /// Shaft acceleration ω̇ [rad/s²] (τ29/I29 free, φ̈_i driving, 0 stopped).
    #[serde(default)]
    pub shaft_acceleration: f64,
    /// Pulley angles q30, q31 [rad], `[right, left]`.
    pub pulley_angle: [f64; 2],
    /// Pulley speeds [rad/s].
    pub pulley_speed: [f64; 2],
    /// Return-cord turns on each pulley, N_i = φ_i / 2π [turns], `[right, left]`.
    #[serde(default)]
    pub cord_turns: [f64; 2],
    /// Brake mode: 0 free, 1 right drives, 2 left drives, 3 shaft stopped.
    pub brake_mode: i32,
    /// Number of mode switches since the start.
    pub event_count: i32,
    /// Bungee force on the trolley, x [N].
    pub bungee_force: f64,
    /// Rail friction force on the trolley, x [N].
    pub friction_force: f64,
    /// Rope tensions [N].
    pub rope_tension: [f64; 2],
    /// Rope force on each paddle tip, W [N].
    pub tip_force: [[f64; 3]; 2],
    /// Seat force on the pelvis at the seat point S, W [N].
    pub seat_force: [f64; 3],
    /// Seat moment on the pelvis, roll (about x) and yaw (about z), W [N·m]; zero with the
    /// paper's pseudo-inverse (`contact.model` = 0).
    pub seat_moment: [f64; 2],
    /// Footrest force on each foot at the ankle joint centre, W [N].
    pub foot_force: [[f64; 3]; 2],
    /// Paddle-tip positions, W [m].
    pub tip_position: [[f64; 3]; 2],
    /// Centre of mass of the paddler and paddle, W [m].
    pub athlete_com: [f64; 3],
    /// Acceleration of that centre of mass relative to the trolley frame T (exact, from q̈)
    /// [m/s²].
    pub athlete_com_acceleration: [f64; 3],
    /// Landmarks of `POINT_NAMES`, W [m] (joint centres, grips, paddle middle, trolley
    /// origin), for drawing the paddler.
    pub points: [[f64; 3]; N_POINTS],
    /// Joint angles q1..q22 [rad].
    pub joint_angle: [f64; N_PADDLER],
    /// Joint velocities [rad/s].
    pub joint_velocity: [f64; N_PADDLER],
    /// Joint accelerations [rad/s²].
    pub joint_acceleration: [f64; N_PADDLER],
    /// Joint torques of q2..q22 [N·m] (index 0 is q2).
    pub joint_torque: [f64; N_TORQUES],
    /// Power delivered by each rope to its pulley, τ_i R φ̇_i [W].
    pub rope_power: [f64; 2],
    /// Power dissipated by the air brake, −τ29 ω ≥ 0 [W].
    pub brake_power: f64,
    /// Net mechanical power of the joint torques, Σ τ_j q̇_j [W].
    pub joint_power: f64,
    /// Norm of the inverse-kinematics task residual [m].
    pub task_residual: f64,
    /// True while a rope is slack: a negative tension with rigid ropes (the taut-rope
    /// assumption fails), no force with compliant ones.
    pub rope_slack: bool,
    /// True while the seat's vertical force is negative (the unilateral seat would lift off).
    pub seat_lift: bool,
    /// True while the pseudo-inverse's contact system is singular (the contact forces are the
    /// least-squares, minimum-norm distribution; see `ContactForces::singular`).
    #[serde(default)]
    pub contact_singular: bool,
    /// Number of inverse-kinematics branch jumps (folds) detected since the start.
    pub ik_jumps: i32,
    /// Number of excursions of a joint acceleration above
    /// [`crate::inverse_kinematics::paddler::JOINT_ACC_ARTEFACT`] since the start.
    #[serde(default)]
    pub ik_artefacts: i32,
    /// Smallest eigenvalue of the criterion's reduced Hessian on the task manifold (→ 0 at a
    /// fold) [-].
    pub ik_conditioning: f64,
    /// Largest violation of the contact constraints (constrained model; 0 when they all
    /// hold) [N].
    pub contact_violation: f64,
    /// Stretch s_i of each compliant rope [m] (0 with rigid ropes).
    #[serde(default)]
    pub rope_stretch: [f64; 2],
    /// Power each paddle tip delivers to its rope, τ_i ℓ̇_i [W] (= `rope_power` when rigid).
    #[serde(default)]
    pub tip_power: [f64; 2],
    /// Power dissipated in the compliant ropes, Σ D_i ≥ 0 [W].
    #[serde(default)]
    pub rope_damping_power: f64,
    /// Rigid paddle: force of the left half-paddle on the right one at the middle, W [N].
    #[serde(default)]
    pub junction_force: [f64; 3],
    /// Rigid paddle: moment of the left half-paddle on the right one about the middle, W
    /// [N·m].
    #[serde(default)]
    pub junction_moment: [f64; 3],
    /// The coupling signals of the split FMUs (KayakPaddler's outputs), filled by the
    /// monolith too.
    #[serde(default)]
    pub coupling: CouplingOutputs,
}

/// The paddler's side of the coupling interface at one instant: tip kinematics relative to
/// the trolley frame T and the paddler-and-paddle terms of the trolley equation. None of
/// them depends on the trolley's motion or the rope forces (the motion is prescribed).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct CouplingOutputs {
    /// Paddle-tip positions relative to T [m], `[right, left]`, each (x, y, z) in T's axes
    /// (parallel to W's).
    pub tip_position: [[f64; 3]; 2],
    /// Paddle-tip velocities relative to T [m/s].
    pub tip_velocity: [[f64; 3]; 2],
    /// Paddle-tip accelerations relative to T [m/s²].
    pub tip_acceleration: [[f64; 3]; 2],
    /// Σ_b m_b a_b,x of the paddler and paddle relative to T [N] (the root row of the tree's
    /// inverse dynamics: the x-force the trolley must give to move them as prescribed, less
    /// what its own acceleration needs).
    pub momentum_rate_x: f64,
    /// Mass of the paddler and paddle [kg].
    pub total_mass: f64,
}

impl Default for Outputs {
    fn default() -> Self {
        Self {
            time: 0.0,
            trolley_position: 0.0,
            trolley_velocity: 0.0,
            trolley_acceleration: 0.0,
            shaft_angle: 0.0,
            shaft_speed: 0.0,
            shaft_acceleration: 0.0,
            pulley_angle: [0.0; 2],
            cord_turns: [0.0; 2],
            pulley_speed: [0.0; 2],
            brake_mode: 0,
            event_count: 0,
            bungee_force: 0.0,
            friction_force: 0.0,
            rope_tension: [0.0; 2],
            tip_force: [[0.0; 3]; 2],
            seat_force: [0.0; 3],
            seat_moment: [0.0; 2],
            foot_force: [[0.0; 3]; 2],
            tip_position: [[0.0; 3]; 2],
            athlete_com: [0.0; 3],
            athlete_com_acceleration: [0.0; 3],
            points: [[0.0; 3]; N_POINTS],
            joint_angle: [0.0; N_PADDLER],
            joint_velocity: [0.0; N_PADDLER],
            joint_acceleration: [0.0; N_PADDLER],
            joint_torque: [0.0; N_TORQUES],
            rope_power: [0.0; 2],
            brake_power: 0.0,
            joint_power: 0.0,
            task_residual: 0.0,
            rope_slack: false,
            seat_lift: false,
            contact_singular: false,
            ik_jumps: 0,
            ik_artefacts: 0,
            ik_conditioning: 0.0,
            contact_violation: 0.0,
            rope_stretch: [0.0; 2],
            tip_power: [0.0; 2],
            rope_damping_power: 0.0,
            junction_force: [0.0; 3],
            junction_moment: [0.0; 3],
            coupling: CouplingOutputs::default(),
        }
    }
}
