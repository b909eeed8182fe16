//! The split system: the paddler and the ergometer as two models that a co-simulation master
//! couples, equal to the monolith up to a coupling error of first order in the communication
//! step.
//!
//! - **KayakPaddler** ([`ModelKind::Paddler`]): tasks → inverse kinematics → inverse
//!   dynamics, the [`crate::Simulation`] in its paddler role. It gives the paddle-tip
//!   kinematics relative to the trolley frame T and Σ_b m_b a_b,x (the paddler-and-paddle term
//!   of the trolley equation), which depend on no input (the motion is prescribed); it takes
//!   the trolley's motion q26, q̇26, q̈26 and the rope forces on the tips, which its inverse
//!   dynamics uses at once (direct feedthrough).
//! - **AirBrakeErgometer** ([`ModelKind::Ergometer`]): the trolley, bungee, rail friction,
//!   ropes, pulleys, freewheels and air brake, [`ErgometerSimulation`]: the same
//!   [`crate::forward_dynamics::ergometer::ErgometerModel`] and [`crate::forward_dynamics::integrator::HybridIntegrator`] as the
//!   monolith, driven by [`TaylorSource`], the tip motion extended over the step from the
//!   inputs at its start:
//!
//!   T_i(t0 + s) = p_i + v_i s + a_i s²/2 (+ j_i s³/6 + ȷ̇_i s⁴/24 when the master gives the
//!   first and second derivatives j_i, ȷ̇_i of the acceleration inputs),
//!   Σ m a_x(t0 + s) = F + Ḟ s + F̈ s²/2 (Ḟ, F̈: input derivatives, else 0).
//!
//!   The acceleration is thus held (the monolith's is exact), an error of ȧ·s over the step
//!   whose mean ȧ h/2 lags the forcing by half a step: the coupling error is of first order
//!   in the communication step h.
//!
//! There is no algebraic loop: paddler tips → ergometer → trolley motion and tip forces →
//! paddler inverse dynamics. The interface (names, frames, units, dependencies) is the
//! contract of `docs/COUPLING.md`.

pub mod engine;
pub mod ergometer;

pub use engine::{Engine, EngineSnapshot};
pub use ergometer::{ErgoSnapshot, ErgometerSimulation, TaylorSource};

use serde::{Deserialize, Serialize};

use crate::error::SimError;

/// Which of the three models of the crate.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
pub enum ModelKind {
    /// The monolith KayakErgometer: paddler, trolley and air brake.
    #[default]
    Monolith,
    /// KayakPaddler: tasks, inverse kinematics and inverse dynamics.
    Paddler,
    /// AirBrakeErgometer: trolley, bungee, ropes, freewheels and air brake.
    Ergometer,
}

impl ModelKind {
    /// The three models.
    pub const ALL: [ModelKind; 3] = [
        ModelKind::Monolith,
        ModelKind::Paddler,
        ModelKind::Ergometer,
    ];

    /// The FMU's model identifier (and model name).
    pub const fn identifier(self) -> &'static str {
        match self {
            ModelKind::Monolith => "KayakErgometer",
            ModelKind::Paddler => "KayakPaddler",
            ModelKind::Ergometer => "AirBrakeErgometer",
        }
    }
}

/// Largest number of coupling signals of one side (AirBrakeErgometer's 20).
pub const MAX_SIGNALS: usize = 20;

/// AirBrakeErgometer's inputs in [`CouplingInputs`] order: for the right then the left tip,
/// position, velocity and acceleration relative to T (x, y, z each), then Σ m a_x and the
/// paddler-side mass for the consistency check.
pub const ERGOMETER_INPUTS: [&str; 20] = [
    "tip.right.relative.x",
    "tip.right.relative.y",
    "tip.right.relative.z",
    "tip.right.relative.velocity.x",
    "tip.right.relative.velocity.y",
    "tip.right.relative.velocity.z",
    "tip.right.relative.acceleration.x",
    "tip.right.relative.acceleration.y",
    "tip.right.relative.acceleration.z",
    "tip.left.relative.x",
    "tip.left.relative.y",
    "tip.left.relative.z",
    "tip.left.relative.velocity.x",
    "tip.left.relative.velocity.y",
    "tip.left.relative.velocity.z",
    "tip.left.relative.acceleration.x",
    "tip.left.relative.acceleration.y",
    "tip.left.relative.acceleration.z",
    "athlete.momentumRate.x",
    "coupling.paddlerMass",
];

/// Index in [`ERGOMETER_INPUTS`] of the position of tip `side` (0 right, 1 left), axis `k`;
/// velocity and acceleration follow at +3 and +6.
pub const fn tip_signal(side: usize, k: usize) -> usize {
    9 * side + k
}
/// Index of `athlete.momentumRate.x` in [`ERGOMETER_INPUTS`].
pub const MOMENTUM_SIGNAL: usize = 18;
/// Index of `coupling.paddlerMass` in [`ERGOMETER_INPUTS`].
pub const MASS_SIGNAL: usize = 19;

/// The coupling inputs of one side with optional time derivatives (KayakPaddler: the nine
/// values of [`crate::inverse_kinematics::motion::TrolleyResponse::NAMES`]; AirBrakeErgometer:
/// [`ERGOMETER_INPUTS`]). Unused slots stay 0.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct CouplingInputs {
    /// Values (units of the signal).
    pub value: [f64; MAX_SIGNALS],
    /// First time derivatives (used when `has_d1`).
    pub d1: [f64; MAX_SIGNALS],
    /// Second time derivatives (used when `has_d2`).
    pub d2: [f64; MAX_SIGNALS],
    /// Whether `d1` was given for the coming step.
    pub has_d1: [bool; MAX_SIGNALS],
    /// Whether `d2` was given for the coming step.
    pub has_d2: [bool; MAX_SIGNALS],
}

impl CouplingInputs {
    /// Refuses a non-finite value or derivative among the first `names.len()`, naming it.
    pub fn check(&self, names: &[&str]) -> Result<(), SimError> {
        for (i, name) in names.iter().enumerate() {
            for v in [self.value[i], self.d1[i], self.d2[i]] {
                if !v.is_finite() {
                    return Err(SimError::InvalidInput {
                        name: (*name).into(),
                        value: v,
                    });
                }
            }
        }
        Ok(())
    }

    /// The derivatives are for one step only.
    pub fn clear_derivatives(&mut self) {
        self.has_d1 = [false; MAX_SIGNALS];
        self.has_d2 = [false; MAX_SIGNALS];
    }
}
