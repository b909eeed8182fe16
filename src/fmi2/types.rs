//! The C types of the FMI 2.0 API (`fmi2TypesPlatform.h`, `fmi2FunctionTypes.h`), with the
//! standard's names.
#![allow(non_camel_case_types, non_upper_case_globals)]

use std::os::raw::{c_char, c_int, c_uint, c_void};

/// `fmi2Component`: an opaque pointer to an instance.
pub type fmi2Component = *mut c_void;
/// `fmi2ComponentEnvironment`: the master's pointer handed back to the logger.
pub type fmi2ComponentEnvironment = *mut c_void;
/// `fmi2FMUstate`: an opaque pointer to a saved FMU state.
pub type fmi2FMUstate = *mut c_void;
/// `fmi2ValueReference`.
pub type fmi2ValueReference = c_uint;
/// `fmi2Real`.
pub type fmi2Real = f64;
/// `fmi2Integer`.
pub type fmi2Integer = c_int;
/// `fmi2Boolean` (an int: 0 false, anything else true).
pub type fmi2Boolean = c_int;
/// `fmi2Char`.
pub type fmi2Char = c_char;
/// `fmi2String`: a NUL-terminated C string.
pub type fmi2String = *const fmi2Char;
/// `fmi2Byte`.
pub type fmi2Byte = c_char;

/// `fmi2True`.
pub const fmi2True: fmi2Boolean = 1;
/// `fmi2False`.
pub const fmi2False: fmi2Boolean = 0;

/// `fmi2Status` (a C enum: an int).
pub type fmi2Status = c_int;
/// All well.
pub const fmi2OK: fmi2Status = 0;
/// Things are not quite right, but the computation can continue.
pub const fmi2Warning: fmi2Status = 1;
/// The step was not (fully) done.
pub const fmi2Discard: fmi2Status = 2;
/// The instance is in error; only reset, free, setting a saved state or getting values are possible.
pub const fmi2Error: fmi2Status = 3;
/// The instance is unusable.
pub const fmi2Fatal: fmi2Status = 4;
/// An asynchronous step is in progress (not used: no asynchronous steps).
pub const fmi2Pending: fmi2Status = 5;

/// `fmi2Type` (a C enum).
pub type fmi2Type = c_int;
/// Model Exchange (refused).
pub const fmi2ModelExchange: fmi2Type = 0;
/// Co-Simulation.
pub const fmi2CoSimulation: fmi2Type = 1;

/// `fmi2StatusKind` (a C enum).
pub type fmi2StatusKind = c_int;
/// Status of the last fmi2DoStep.
pub const fmi2DoStepStatus: fmi2StatusKind = 0;
/// Status string of a pending step.
pub const fmi2PendingStatus: fmi2StatusKind = 1;
/// Time of the last successful step.
pub const fmi2LastSuccessfulTime: fmi2StatusKind = 2;
/// Whether the FMU asks the master to terminate.
pub const fmi2Terminated: fmi2StatusKind = 3;

/// `fmi2CallbackLogger`: C-variadic; the FMU always calls it with the format `"%s"` and one
/// string argument.
pub type fmi2CallbackLogger = Option<
    unsafe extern "C" fn(
        fmi2ComponentEnvironment,
        fmi2String,
        fmi2Status,
        fmi2String,
        fmi2String,
        ...
    ),
>;
/// `fmi2CallbackAllocateMemory` (not used: canNotUseMemoryManagementFunctions="true").
pub type fmi2CallbackAllocateMemory = Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>;
/// `fmi2CallbackFreeMemory` (not used).
pub type fmi2CallbackFreeMemory = Option<unsafe extern "C" fn(*mut c_void)>;
/// `fmi2StepFinished` (not used: no asynchronous steps).
pub type fmi2StepFinished = Option<unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2Status)>;

/// `fmi2CallbackFunctions`, copied by fmi2Instantiate.
#[repr(C)]
#[derive(Clone, Copy)]
pub struct fmi2CallbackFunctions {
    /// Logger (may be NULL: nothing is logged).
    pub logger: fmi2CallbackLogger,
    /// Memory allocation (ignored).
    pub allocateMemory: fmi2CallbackAllocateMemory,
    /// Memory release (ignored).
    pub freeMemory: fmi2CallbackFreeMemory,
    /// Asynchronous step notification (ignored).
    pub stepFinished: fmi2StepFinished,
    /// Passed back as the logger's first argument.
    pub componentEnvironment: fmi2ComponentEnvironment,
}

/// `fmi2EventInfo`, filled by fmi2NewDiscreteStates (Model Exchange).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct fmi2EventInfo {
    /// Another fmi2NewDiscreteStates call is needed (never: a cascade is resolved in one).
    pub newDiscreteStatesNeeded: fmi2Boolean,
    /// The FMU asks to stop (never).
    pub terminateSimulation: fmi2Boolean,
    /// The nominal values of the states changed (never).
    pub nominalsOfContinuousStatesChanged: fmi2Boolean,
    /// The continuous states changed (a mode switch resets ω).
    pub valuesOfContinuousStatesChanged: fmi2Boolean,
    /// A time event is scheduled (never).
    pub nextEventTimeDefined: fmi2Boolean,
    /// Time of the next time event [s] (unused).
    pub nextEventTime: fmi2Real,
}
