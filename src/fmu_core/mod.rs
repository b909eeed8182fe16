//! The FMU itself in Rust types, below both C layers ([`crate::fmi2`], [`crate::fmi3`]):
//! one [`Instance`] with its state machine ([`machine`]), its logger ([`logger`]), its
//! parameters, inputs, stepping, Model Exchange part and saved states ([`fmu_state`]). It
//! speaks `Result`, `bool`, `f64` and the neutral [`Status`]; the layers convert the C
//! arguments, name their own functions (every call takes the C function's name, which starts
//! its log lines), give the words of their standard for states and types ([`Dialect`]) and
//! return their own status codes. Safe code only.

pub mod fmu_state;
pub mod instance;
pub mod logger;
pub mod machine;

pub use fmu_state::{FmuState, STATE_MAGIC};
pub use instance::{resolve_task_file, Instance, SavedState};
pub use logger::{Category, LogSink, Logger};
pub use machine::{allowed, State, INSTANCE_MAGIC};

use crate::variables::VarType;

/// The outcome of a call, as both standards grade it (`fmi2Status`, `fmi3Status`): the
/// discriminants are the standards' codes (`fmi2OK` = `fmi3OK` = 0, …).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Status {
    /// All well.
    Ok = 0,
    /// Things are not quite right, but the computation can continue.
    Warning = 1,
    /// The call was not (fully) carried out; the instance can go on.
    Discard = 2,
    /// The call failed.
    Error = 3,
    /// The instance is unusable.
    Fatal = 4,
}

impl Status {
    /// The status of a standard's code (a saved FMU state keeps the code); an unknown code
    /// reads as Error.
    pub fn from_code(code: i32) -> Self {
        match code {
            0 => Status::Ok,
            1 => Status::Warning,
            2 => Status::Discard,
            4 => Status::Fatal,
            _ => Status::Error,
        }
    }
}

/// A Boolean value as a C layer passes it (FMI 2.0's `int`, FMI 3.0's one-byte `bool`): the
/// getters and setters of Booleans are generic over it, so no layer converts arrays.
pub trait Flag: Copy {
    /// The C value of `b` (1 or 0).
    fn from_bool(b: bool) -> Self;
    /// Whether the C value means true (anything but 0).
    fn is_true(self) -> bool;
}

/// The words of one standard for what the core's log lines name: the states, the variable
/// types and the step function. Each layer has its own (the same facts, its standard's names).
pub struct Dialect {
    /// The name of a state.
    pub state_name: fn(State) -> &'static str,
    /// The name of a variable type.
    pub type_name: fn(VarType) -> &'static str,
    /// The function that steps (named by a warning of ExitInitializationMode).
    pub do_step: &'static str,
}
