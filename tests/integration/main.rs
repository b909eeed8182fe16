//! The integration tests, one test binary (one compile and link instead of one per file).
//! Each module is one former `tests/*.rs` file; the test names are unchanged, prefixed by
//! the module path (`cargo test --release --test integration ik::`).
//!
//! Shared helpers: [`common`] (random poses), [`ergometer_common`] (prescribed motions),
//! [`fmi2_common`] (the in-process FMI wrapper), [`fmi3_common`] (its FMI 3.0 counterpart), [`alloc_counter`] (the binary's counting
//! global allocator, per thread).

mod alloc_counter;
mod common;
mod ergometer_common;
mod fmi2_common;
mod fmi3_common;

mod athletes;
mod cli;
mod contact;
mod cords;
mod coupling;
mod dynamics;
mod ergometer_alloc;
mod ergometer_coasting;
mod ergometer_convergence;
mod ergometer_energy;
mod ergometer_events;
mod ergometer_state;
mod fmi2_alloc;
mod fmi2_events;
mod fmi2_host;
mod fmi2_lifecycle;
mod fmi2_me;
mod fmi2_model_description;
mod fmi2_state;
mod fmi2_values;
mod fmi3_api;
mod fmi3_model_description;
mod ik;
mod junction;
mod kinematics;
mod learned_reference;
mod model_exchange;
mod motion_cache;
mod no_alloc;
mod promises;
mod reference;
mod ropes;
mod simulation;
mod task_table;
mod trolley_friction;
mod whole_cycle;
