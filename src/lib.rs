//! KayakErgometer: simulation of paddling on a kayak ergometer with a sliding footrest-seat
//! trolley and an air brake (Begon & Sardain, "Simulation of Paddling on Ergometer").
//!
//! Three steps, as in the paper:
//! 1. inverse kinematics: the seven kinematic tasks (paddle middle, paddle azimuth and
//!    elevation, pelvis and thorax rotation) give the 22 joint angles of the paddler with their
//!    exact velocities and accelerations ([`ik`]);
//! 2. forward dynamics: the trolley surge and the air-brake shaft, with the freewheel mode
//!    switches located as events ([`ergometer`], [`integrator`]);
//! 3. inverse dynamics: contact forces and joint torques ([`inverse_dynamics`]).
//!
//! The same code also builds the paddler and the ergometer as two separate models for
//! co-simulation ([`coupling`]). The physics knows nothing of FMI; the only `unsafe` code lives
//! in the FMI layers [`fmi2`] (FMI 2.0 Co-Simulation) and [`fmi3`] (FMI 3.0 Co-Simulation, a thin
//! adapter over the FMI 2.0 layer's instance; its description is written by [`description3`]).
#![deny(unsafe_code)]
// Units are written in brackets ([m], [N·m]) in doc comments, not intra-doc links.
#![allow(rustdoc::broken_intra_doc_links)]
// Index loops over the two sides (right, left) and task rows read as the equations do.
#![allow(clippy::needless_range_loop)]

pub mod algorithms;
pub mod biomod;
pub mod coupling;
pub mod description3;
pub mod ergometer;
pub mod error;
#[allow(unsafe_code)]
pub mod fmi2;
#[allow(unsafe_code)]
pub mod fmi3;
pub mod ik;
pub mod integrator;
pub mod inverse_dynamics;
pub mod model;
pub mod motion;
pub mod motion_cache;
pub mod outputs;
pub mod paddler;
pub mod params;
pub mod plausibility;
pub mod simulation;
pub mod spatial;
pub mod ssp;
pub mod study;
pub mod task_table;
pub mod tasks;
pub mod variables;
pub mod whole_cycle;

pub use error::SimError;
pub use outputs::Outputs;
pub use params::Params;
pub use simulation::Simulation;
