//! The interface between the prescribed paddler motion and the ergometer dynamics.
//!
//! The paddler's motion is prescribed relative to the trolley frame T, and T only translates
//! along W's x axis by q26. Everything the trolley and air-brake equations need from the
//! paddler is therefore a function of time alone: the paddle-tip kinematics relative to T and
//! the x-component of the paddler's mass-weighted centre-of-mass acceleration relative to T
//! (the root row of the tree's inverse dynamics, the paper's M21 q̈1 + N2 q̇ + G2).
//! In W: T_W = T_T + (q26, 0, 0), Ṫ_W = Ṫ_T + (q̇26, 0, 0), T̈_W = T̈_T + (q̈26, 0, 0).

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

use crate::error::SimError;

/// Index of the right side in two-element arrays.
pub const RIGHT: usize = 0;
/// Index of the left side in two-element arrays.
pub const LEFT: usize = 1;

/// Paddler kinematics at one instant, relative to the trolley frame T.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PaddlerMotion {
    /// Time [s].
    pub t: f64,
    /// Paddle-tip positions in T [m], `[RIGHT, LEFT]`.
    pub tip_pos: [Vector3<f64>; 2],
    /// Paddle-tip velocities relative to T [m/s].
    pub tip_vel: [Vector3<f64>; 2],
    /// Paddle-tip accelerations relative to T [m/s²].
    pub tip_acc: [Vector3<f64>; 2],
    /// Total mass of the paddler and paddle [kg] (the trolley excluded).
    pub mass: f64,
    /// Σ_b m_b a_b,x: mass-weighted x-acceleration of the paddler-and-paddle centre of mass
    /// relative to T [N].
    pub mass_acc_x: f64,
}

/// Something that gives the prescribed paddler motion at any instant (the IK of the
/// simulation, or an analytic motion in tests). Calls may come in any time order (Runge–Kutta
/// stages, event location); an implementation may keep a warm start but the result must
/// depend on `t` alone.
pub trait MotionSource {
    /// Paddler kinematics at time `t` [s].
    fn motion(&mut self, t: f64) -> Result<PaddlerMotion, SimError>;
}

/// What the ergometer gives back to the paddler at one instant, when the two are separate
/// models (the KayakPaddler FMU's inputs): the motion of the trolley frame T along W's x and
/// the rope forces on the tips.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct TrolleyResponse {
    /// Trolley position q26 along W x [m].
    pub position: f64,
    /// Trolley velocity q̇26 [m/s].
    pub velocity: f64,
    /// Trolley acceleration q̈26 [m/s²].
    pub acceleration: f64,
    /// Rope force on each tip, W [N], `[RIGHT, LEFT]` (the force acting on the paddle).
    pub tip_force: [[f64; 3]; 2],
}

impl TrolleyResponse {
    /// Public (FMU) names of the values in [`TrolleyResponse::to_array`] order.
    pub const NAMES: [&'static str; 9] = [
        "trolley.position",
        "trolley.velocity",
        "trolley.acceleration",
        "force.tipRight.x",
        "force.tipRight.y",
        "force.tipRight.z",
        "force.tipLeft.x",
        "force.tipLeft.y",
        "force.tipLeft.z",
    ];

    /// The nine values: position, velocity, acceleration, right tip force x, y, z, left.
    pub fn to_array(&self) -> [f64; 9] {
        let f = &self.tip_force;
        [
            self.position,
            self.velocity,
            self.acceleration,
            f[0][0],
            f[0][1],
            f[0][2],
            f[1][0],
            f[1][1],
            f[1][2],
        ]
    }

    /// The inverse of [`TrolleyResponse::to_array`].
    pub fn from_array(v: &[f64; 9]) -> Self {
        Self {
            position: v[0],
            velocity: v[1],
            acceleration: v[2],
            tip_force: [[v[3], v[4], v[5]], [v[6], v[7], v[8]]],
        }
    }

    /// Refuses a non-finite value, naming it.
    pub fn check(&self) -> Result<(), SimError> {
        for (name, v) in Self::NAMES.iter().zip(self.to_array()) {
            if !v.is_finite() {
                return Err(SimError::InvalidInput {
                    name: (*name).into(),
                    value: v,
                });
            }
        }
        Ok(())
    }
}
