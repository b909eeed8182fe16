//! Ergometer dynamics (the paper's section 5; `docs/MODEL.md`, section 7 "Ergometer"): bungee,
//! rail friction, ropes, pulleys, return cords, air-brake shaft and freewheel modes.
//!
//! - [`trolley`]: bungee λ1(q26) (eq. 4) and rail friction on the trolley;
//! - [`rope`]: rope length, direction, pulley angle, speed and acceleration φ̈ = A + B q̈26
//!   (eqs. 10–12);
//! - [`brake`]: air-brake torque τ29(ω) (eq. 9), return-cord torque τE(N) (eq. 8) and its
//!   potential energy;
//! - [`modes`]: the four freewheel modes and their switching indicators;
//! - [`model`]: tensions τ_i = O_i + P_i q̈26 (eqs. 13–14), the trolley equation (eqs. 15–17)
//!   and the shaft equation in each mode, the state and the evaluated outputs;
//! - [`special`]: the error function for the cord energy.
//!
//! The integration with located mode switches is in [`crate::forward_dynamics::integrator`].

pub mod brake;
pub mod model;
pub mod modes;
pub mod rope;
pub mod special;
pub mod trolley;

pub use model::{ErgoEval, ErgoState, ErgometerModel};
pub use modes::{BrakeMode, Indicators};
