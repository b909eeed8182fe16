//! KayakErgometer: simulation of paddling on a kayak ergometer with a sliding footrest-seat
//! trolley and an air brake (Begon & Sardain, "Simulation of Paddling on Ergometer").
//!
//! The paper's steps, one folder each:
//! 1. [`multibody`]: the 18-body tree of the paddler, the paddle and the trolley, with its
//!    rigid-body algorithms (kinematics, Jacobians, RNEA, CRBA);
//! 2. [`inverse_kinematics`]: the seven kinematic tasks (paddle middle, paddle azimuth and
//!    elevation, pelvis and thorax rotation) give the 22 joint angles of the paddler with their
//!    exact velocities and accelerations;
//! 3. [`forward_dynamics`]: the trolley surge and the air-brake shaft, with the freewheel mode
//!    switches located as events;
//! 4. [`inverse_dynamics`]: contact forces and joint torques.
//!
//! [`simulation`] orchestrates them (no FMI in it); [`params`] and [`outputs`] are its input
//! and output data, [`plausibility`] and [`study`] judge runs and families of runs. The same
//! code also builds the paddler and the ergometer as two separate models for co-simulation
//! ([`coupling`], with the SSP in [`ssp`]). [`variables`] is the one variable table that every
//! description and the dispatch come from. [`fmu_core`] is the FMU itself in Rust types (the
//! instance, its state machine, logger, parameters and saved states; safe code). The only
//! `unsafe` code lives in the two C layers, [`fmi2`] (FMI 2.0 Co-Simulation and Model
//! Exchange) and [`fmi3`] (FMI 3.0 Co-Simulation; its description is written by
//! [`description3`]), which only convert arguments, word their own log lines and return their
//! own status codes, and in the boundary module [`ffi`] that both share (the panic guard, the
//! small-stack runner, the unload registry, the pointer helpers); neither layer imports from
//! the other.
//!
//! **Imports between the top-level modules** (a DAG; `scripts/import-graph` prints it from the
//! code and fails on a cycle, and a test runs it):
//!
//! ```text
//! coupling -> error, forward_dynamics, inverse_kinematics, outputs, params, simulation
//! description3 -> ffi, variables
//! error -> (nothing)
//! ffi -> (nothing)
//! fmi2 -> coupling, ffi, fmu_core, params, variables
//! fmi3 -> coupling, description3, ffi, fmu_core, params, variables
//! fmu_core -> coupling, error, ffi, inverse_kinematics, outputs, params, simulation, variables
//! forward_dynamics -> error, inverse_kinematics, params
//! inverse_dynamics -> multibody, outputs, params
//! inverse_kinematics -> error, multibody, params
//! multibody -> error, params
//! outputs -> params
//! params -> error
//! plausibility -> outputs, params
//! simulation -> error, forward_dynamics, inverse_dynamics, inverse_kinematics, multibody, outputs, params
//! ssp -> coupling, inverse_kinematics, params, variables
//! study -> inverse_kinematics, params, plausibility, simulation
//! variables -> coupling, ffi, inverse_kinematics, outputs, params, simulation
//! ```
#![deny(unsafe_code)]
// Units are written in brackets ([m], [N·m]) in doc comments, not intra-doc links.
#![allow(rustdoc::broken_intra_doc_links)]
// Index loops over the two sides (right, left) and task rows read as the equations do.
#![allow(clippy::needless_range_loop)]

pub mod coupling;
pub mod description3;
pub mod error;
#[allow(unsafe_code)]
pub mod ffi;
#[allow(unsafe_code)]
pub mod fmi2;
#[allow(unsafe_code)]
pub mod fmi3;
pub mod fmu_core;
pub mod forward_dynamics;
pub mod inverse_dynamics;
pub mod inverse_kinematics;
pub mod multibody;
pub mod outputs;
pub mod params;
pub mod plausibility;
pub mod simulation;
pub mod ssp;
pub mod study;
pub mod variables;

pub use error::SimError;
pub use outputs::Outputs;
pub use params::Params;
pub use simulation::Simulation;
