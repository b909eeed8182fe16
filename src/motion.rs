//! The interface between the prescribed paddler motion and the ergometer dynamics.
//!
//! The paddler's motion is prescribed relative to the trolley frame T, and T only translates
//! along W's x axis by q26. Everything the trolley and air-brake equations need from the
//! paddler is therefore a function of time alone: the paddle-tip kinematics relative to T and
//! the x-component of the paddler's mass-weighted centre-of-mass acceleration relative to T
//! (the root row of the tree's inverse dynamics, the paper's M21 q̈1 + N2 q̇ + G2).
//! In W: T_W = T_T + (q26, 0, 0), Ṫ_W = Ṫ_T + (q̇26, 0, 0), T̈_W = T̈_T + (q̈26, 0, 0).

use nalgebra::Vector3;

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
