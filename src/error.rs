//! Typed errors of the physics layer. None of them is a panic; the FMI layer maps them to
//! fmi2Status values and log lines.

use std::fmt;

/// An error of the simulation library.
#[derive(Debug, Clone, PartialEq)]
pub enum SimError {
    /// A parameter was refused: `name` is its public (FMU) name.
    InvalidParameter {
        /// Public name of the parameter.
        name: String,
        /// Why it was refused.
        reason: String,
    },
    /// An input (task signal or its derivative) was not finite.
    InvalidInput {
        /// Public name of the input.
        name: String,
        /// The refused value.
        value: f64,
    },
    /// The inverse kinematics produced non-finite numbers or could not make progress at all.
    Kinematics {
        /// Time of the failure [s].
        time: f64,
        /// What went wrong.
        reason: String,
    },
    /// The integrator could not advance (step size underflow, non-finite state).
    Integration {
        /// Time of the failure [s].
        time: f64,
        /// What went wrong.
        reason: String,
    },
    /// A state snapshot could not be restored.
    State(String),
    /// The two sides of the split system do not fit together (inconsistent parameters, or
    /// inputs that jump): the message names the variables.
    Coupling {
        /// Time [s].
        time: f64,
        /// What does not fit.
        reason: String,
    },
}

impl fmt::Display for SimError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SimError::InvalidParameter { name, reason } => {
                write!(f, "invalid parameter {name}: {reason}")
            }
            SimError::InvalidInput { name, value } => {
                write!(f, "invalid input {name}: {value} is not finite")
            }
            SimError::Kinematics { time, reason } => {
                write!(f, "inverse kinematics failed at t = {time} s: {reason}")
            }
            SimError::Integration { time, reason } => {
                write!(f, "integration failed at t = {time} s: {reason}")
            }
            SimError::State(reason) => write!(f, "invalid state: {reason}"),
            SimError::Coupling { time, reason } => {
                write!(f, "inconsistent coupling at t = {time} s: {reason}")
            }
        }
    }
}

impl std::error::Error for SimError {}
