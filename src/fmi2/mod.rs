//! The FMI 2.0 Co-Simulation and Model Exchange C ABI: with [`crate::fmi3`], the only modules
//! with `unsafe` code.
//!
//! Every function of the FMI 2.0 common, Co-Simulation and Model Exchange API is exported unmangled with its
//! exact C signature (`fmi2Functions.h`), so the cdylib `libkayak_ergometer.so`, renamed
//! `KayakErgometer.so`, is the FMU's binary. The physics ([`crate::simulation`]) knows
//! nothing of FMI; this module maps its API to the FMI state machine, statuses and logs:
//!
//! - [`types`]: the C types. The instance (state machine, logger, get/set, stepping, FMU
//!   state and its byte format) is [`crate::fmu_core`]'s, in Rust types; this layer converts
//!   the C arguments, names its functions in the instance's log lines, gives the FMI 2.0 words
//!   for states and types, logs through the variadic `fmi2CallbackLogger`, and returns
//!   fmi2Status codes. The panic boundary, the resource URI, small host stacks and the release
//!   of the process-wide items at dlclose are [`crate::ffi`]'s, shared with the FMI 3.0 layer.
//!   The status queries (fmi2GetStatus …) and fmi2GetDirectionalDerivative, FMI 2.0 only, are
//!   answered here.
//! - Each exported body runs behind one panic boundary ([`crate::ffi::boundary::guard`]): a panic becomes
//!   fmi2Fatal (NULL for fmi2Instantiate), its message goes to the logger, the instance moves
//!   to the Fatal state (every later call but fmi2FreeInstance returns fmi2Error), and nothing
//!   unwinds into C or is printed to stderr.
//! - Pointers are checked before use: a NULL or foreign `fmi2Component` gives fmi2Error
//!   (nothing can be logged without an instance); NULL arrays with a non-zero length, and
//!   NULL output pointers, give fmi2Error with a log line; `fmi2FreeInstance(NULL)` is a no-op.
//! - Illegal calls for the current state (the standard's table, see [`crate::fmu_core::allowed`])
//!   return fmi2Error with a log line naming the function and the state, and change nothing.
//! - Logging: errors are always passed to the logger (the standard allows it, and a master
//!   that switched logging off still learns why a call failed); other messages only when
//!   logging is on and their category is enabled: `logEvents` (mode switches),
//!   `logStatusWarning` (warnings, fallbacks, discarded status queries), `logAll` (a trace of
//!   the main calls). fmi2SetDebugLogging with no category names, or naming `logAll`,
//!   switches every category; otherwise the named ones. All categories are on after
//!   fmi2Instantiate (so `loggingOn` alone decides) and again after fmi2Reset. The message
//!   is always passed as the argument of a `"%s"` format.
//! - One library, three models: fmi2Instantiate picks KayakErgometer, KayakPaddler or
//!   AirBrakeErgometer by the GUID it is given (each model's own, see
//!   [`crate::variables::guid_of`]) and refuses any other GUID with a log line listing the
//!   three; the instance then uses that model's variable table and engine
//!   ([`crate::coupling::Engine`]). The library is copied into each FMU under the model's
//!   identifier.
//! - The instance is built at fmi2Instantiate from the default parameter set read from
//!   `resources/parameters.json` (serde JSON of [`crate::Params`]); a NULL or unparsable
//!   resource location, or a missing or invalid file, falls back to `Params::default()` with
//!   a warning.
//! - Model Exchange (KayakErgometer only; fmi2Instantiate with fmi2ModelExchange): the
//!   standard's state machine (Instantiated → InitializationMode → EventMode ⇄
//!   ContinuousTimeMode → Terminated, see [`crate::fmu_core::allowed`]); the physics is
//!   [`crate::Simulation`]'s Model Exchange part (4 states, 3 event indicators, the event
//!   update and its arming rule). A function of the other interface is refused with a log
//!   line; so are nx ≠ 4, ni ≠ 3, NULL arrays and non-finite times or states.
//! - fmi2GetDirectionalDerivative returns fmi2Error (providesDirectionalDerivative=false);
//!   fmi2CancelStep returns fmi2Error (steps are synchronous, there is never a step in
//!   progress). The memory callbacks are not used (canNotUseMemoryManagementFunctions).
//!
//! Threads: instances share no mutable state (the only process-wide items are the read-only
//! variable table and GUID, built once and released at unload by [`crate::ffi::unload`], and the
//! allocation-free chaining panic hook of [`crate::ffi::boundary`]), so different instances may run on
//! different threads; one instance must not be called from two threads at once (as the
//! standard requires).
//!
//! Hosts: the instance and FMU states are `#[repr(C)]` with their tag first, so that a
//! foreign pointer is refused after reading 8 bytes; the simulations are boxed; a call whose
//! physics needs more stack than the calling thread has left runs on a helper thread
//! ([`crate::ffi::stack`]), so every function works on a 128 KiB stack.
//!
//! # Safety
//!
//! All exported functions are `unsafe extern "C"`: their callers (FMI masters) must pass
//! pointers as the FMI 2.0 standard requires: an `fmi2Component` returned by fmi2Instantiate
//! and not yet freed, arrays of at least the given length, NUL-terminated strings, and FMU
//! states returned by this FMU and not yet freed. NULL pointers are detected and refused.
#![allow(non_snake_case, non_upper_case_globals, clippy::missing_safety_doc)]

pub mod types;

use std::ffi::{CStr, CString};
use std::fmt;
use std::ptr;

pub use types::*;

use crate::coupling::ModelKind;
use crate::ffi::pointers::tagged;
pub(crate) use crate::ffi::pointers::{c_str, slice, slice_mut};
use crate::ffi::{boundary, stack, uri};
use crate::fmu_core::{
    allowed, fmu_state, Category, Dialect, Flag, FmuState, Instance, LogSink, Logger, State,
    Status, INSTANCE_MAGIC, STATE_MAGIC,
};
use crate::params::Params;
use crate::variables;
use crate::variables::VarType;

// ---------------------------------------------------------------------------- helpers

/// The live instance behind `c`, or `None` for NULL or a pointer that is not an instance
/// (also the FMI 3.0 layer's: an `fmi3Instance` is the same pointer type).
pub(crate) unsafe fn live(c: fmi2Component) -> Option<*mut Instance> {
    tagged(c, INSTANCE_MAGIC)
}

/// The live FMU state behind `s`.
pub(crate) unsafe fn live_state<'a>(s: fmi2FMUstate) -> Option<&'a mut FmuState> {
    tagged::<FmuState>(s, STATE_MAGIC).map(|p| &mut *p)
}

/// Runs `f` on the instance behind `c` inside the panic boundary; its [`Status`] becomes the
/// fmi2Status of the same code.
pub(crate) unsafe fn call(
    c: fmi2Component,
    func: &str,
    f: impl FnOnce(&mut Instance) -> Status,
) -> fmi2Status {
    let Some(p) = live(c) else {
        return fmi2Error;
    };
    // SAFETY: `p` is a live instance (checked above); the master calls one instance from one
    // thread at a time, so this is the only reference.
    match boundary::guard(|| f(unsafe { &mut *p })) {
        Ok(s) => s as fmi2Status,
        Err(msg) => {
            let _ = boundary::guard(|| unsafe { &mut *p }.poison(func, &msg));
            fmi2Fatal
        }
    }
}

/// Logs that a pointer argument of `func` is NULL (or misaligned) and returns Error.
pub(crate) fn null_arg(inst: &Instance, func: &str, what: &str) -> Status {
    inst.logger.error(format_args!(
        "{func}: the argument {what} is NULL (or misaligned)"
    ));
    Status::Error
}

/// The messages of an FMI 2.0 instance go to the master's `fmi2CallbackLogger`.
struct Fmi2Sink {
    callbacks: fmi2CallbackFunctions,
    name: CString,
}

impl LogSink for Fmi2Sink {
    fn present(&self) -> bool {
        self.callbacks.logger.is_some()
    }

    fn emit(&self, status: Status, category: Category, message: &CStr) {
        let Some(logger) = self.callbacks.logger else {
            return;
        };
        // SAFETY: the callback is the master's fmi2CallbackLogger; every pointer passed is a
        // valid NUL-terminated string that outlives the call, and the variadic part receives
        // exactly one `char*` for the single `%s` of the format.
        unsafe {
            logger(
                self.callbacks.componentEnvironment,
                self.name.as_ptr(),
                status as fmi2Status,
                category.name().as_ptr(),
                c"%s".as_ptr(),
                message.as_ptr(),
            );
        }
    }
}

/// The FMI 2.0 names of the states and types in the instance's log lines.
static DIALECT: Dialect = Dialect {
    state_name: State::name,
    type_name: |t| match t {
        VarType::Real => "Real",
        VarType::Integer => "Integer",
        VarType::Boolean => "Boolean",
        VarType::String => "String",
    },
    do_step: "fmi2DoStep",
};

/// The logger of an FMI 2.0 instance named `name`, with the master's callbacks.
pub fn callback_logger(
    callbacks: fmi2CallbackFunctions,
    name: CString,
    logging_on: bool,
) -> Logger {
    Logger::new(Box::new(Fmi2Sink { callbacks, name }), &DIALECT, logging_on)
}

// the core's status codes are the FMI 2.0 ones (checked at compile time)
const _: () = assert!(
    Status::Ok as fmi2Status == fmi2OK
        && Status::Warning as fmi2Status == fmi2Warning
        && Status::Discard as fmi2Status == fmi2Discard
        && Status::Error as fmi2Status == fmi2Error
        && Status::Fatal as fmi2Status == fmi2Fatal
);

/// An `fmi2Boolean` (a C `int`).
impl Flag for fmi2Boolean {
    fn from_bool(b: bool) -> Self {
        if b {
            fmi2True
        } else {
            fmi2False
        }
    }

    fn is_true(self) -> bool {
        self != fmi2False
    }
}

// ---------------------------------------------------------------------------- common API

/// `const char* fmi2GetTypesPlatform(void)`: `"default"`.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetTypesPlatform() -> *const fmi2Char {
    c"default".as_ptr()
}

/// `const char* fmi2GetVersion(void)`: `"2.0"`.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetVersion() -> *const fmi2Char {
    c"2.0".as_ptr()
}

/// fmi2SetDebugLogging: with `nCategories == 0` `loggingOn` applies to every category;
/// otherwise to the named ones (unknown names: Status::Error, nothing changed).
#[no_mangle]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: fmi2Component,
    loggingOn: fmi2Boolean,
    nCategories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    const F: &str = "fmi2SetDebugLogging";
    call(c, F, |inst| {
        let Some(cats) = slice(categories, nCategories) else {
            return null_arg(inst, F, "categories");
        };
        inst.set_debug_logging(
            F,
            loggingOn != fmi2False,
            cats.iter().map(|p| unsafe { c_str(*p) }),
        )
    })
}

fn load_defaults(logger: &Logger, location: Option<&str>, kind: ModelKind) -> Params {
    const F: &str = "fmi2Instantiate";
    let warn = |args: fmt::Arguments<'_>| {
        logger.warning(format_args!(
            "{F}: {args}; using the built-in default parameters"
        ));
        variables::default_params(kind)
    };
    let Some(location) = location else {
        return warn(format_args!("fmuResourceLocation is NULL or not UTF-8"));
    };
    let Some(dir) = uri::resource_dir(location) else {
        return warn(format_args!(
            "fmuResourceLocation \"{location}\" is not a local file URI"
        ));
    };
    let file = dir.join("parameters.json");
    let text = match std::fs::read_to_string(&file) {
        Ok(t) => t,
        Err(e) => return warn(format_args!("cannot read {}: {e}", file.display())),
    };
    let params: Params = match serde_json::from_str(&text) {
        Ok(p) => p,
        Err(e) => return warn(format_args!("cannot parse {}: {e}", file.display())),
    };
    if let Err(e) = params.validate() {
        return warn(format_args!("{} is invalid: {e}", file.display()));
    }
    logger.log(
        Status::Ok,
        Category::All,
        format_args!("{F}: default parameters read from {}", file.display()),
    );
    params
}

/// fmi2Instantiate: Co-Simulation, or Model Exchange for KayakErgometer; checks the GUID; copies the name and callbacks;
/// reads the default parameters from the resources. NULL on failure (logged when possible).
#[no_mangle]
pub unsafe extern "C" fn fmi2Instantiate(
    instanceName: fmi2String,
    fmuType: fmi2Type,
    fmuGUID: fmi2String,
    fmuResourceLocation: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    loggingOn: fmi2Boolean,
) -> fmi2Component {
    const F: &str = "fmi2Instantiate";
    if functions.is_null() || !functions.is_aligned() {
        return ptr::null_mut();
    }
    let r = boundary::guard_with(stack::BUILD, || {
        // SAFETY: checked non-NULL and aligned; the struct is copied.
        let callbacks = unsafe { *functions };
        let name = if instanceName.is_null() {
            None
        } else {
            Some(CString::from(unsafe { CStr::from_ptr(instanceName) }))
        };
        let logger = callback_logger(
            callbacks,
            name.clone().unwrap_or_default(),
            loggingOn != fmi2False,
        );
        if name.is_none() {
            logger.error(format_args!("{F}: instanceName is NULL"));
            return ptr::null_mut();
        }
        if fmuType != fmi2CoSimulation && fmuType != fmi2ModelExchange {
            logger.error(format_args!(
                "{F}: fmuType {fmuType} is not supported: fmi2ModelExchange = 0 (KayakErgometer only) or fmi2CoSimulation = 1"
            ));
            return ptr::null_mut();
        }
        let kind = match unsafe { c_str(fmuGUID) } {
            Some(g) => match variables::kind_of_guid(g) {
                Some(k) => k,
                None => {
                    let known: Vec<String> = ModelKind::ALL
                        .iter()
                        .map(|k| format!("{} {}", k.identifier(), variables::guid_of(*k)))
                        .collect();
                    logger.error(format_args!(
                        "{F}: GUID {g} does not match the GUID of any model of this binary ({}): the modelDescription.xml does not belong to this binary",
                        known.join(", ")
                    ));
                    return ptr::null_mut();
                }
            },
            None => {
                logger.error(format_args!("{F}: fmuGUID is NULL or not UTF-8"));
                return ptr::null_mut();
            }
        };
        let me = fmuType == fmi2ModelExchange;
        if me && kind != ModelKind::Monolith {
            logger.error(format_args!(
                "{F}: {} provides Co-Simulation only; Model Exchange is provided by KayakErgometer",
                kind.identifier()
            ));
            return ptr::null_mut();
        }
        let location = unsafe { c_str(fmuResourceLocation) };
        let defaults = load_defaults(&logger, location, kind);
        let dir = location.and_then(uri::resource_dir);
        let inst = Instance::of_kind(logger, defaults, kind, dir).with_model_exchange(me);
        Box::into_raw(Box::new(inst)) as fmi2Component
    });
    r.unwrap_or(ptr::null_mut())
}

/// fmi2FreeInstance: frees the instance (any state, also Fatal); NULL is a no-op.
#[no_mangle]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    let Some(p) = live(c) else {
        return;
    };
    let _ = boundary::guard(|| unsafe {
        (*p).magic = 0;
        drop(Box::from_raw(p));
    });
}

/// fmi2SetupExperiment: tolerance (→ `solver.tolerance` when defined), start and stop time.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: fmi2Component,
    toleranceDefined: fmi2Boolean,
    tolerance: fmi2Real,
    startTime: fmi2Real,
    stopTimeDefined: fmi2Boolean,
    stopTime: fmi2Real,
) -> fmi2Status {
    call(c, "fmi2SetupExperiment", |inst| {
        inst.setup_experiment(
            "fmi2SetupExperiment",
            (toleranceDefined != fmi2False).then_some(tolerance),
            startTime,
            (stopTimeDefined != fmi2False).then_some(stopTime),
        )
    })
}

/// fmi2EnterInitializationMode.
#[no_mangle]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    call(c, "fmi2EnterInitializationMode", |inst| {
        inst.enter_initialization_mode("fmi2EnterInitializationMode")
    })
}

/// fmi2ExitInitializationMode: builds the simulation; an invalid parameter set gives
/// Status::Error naming the parameter (the instance stays in InitializationMode).
#[no_mangle]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    call(c, "fmi2ExitInitializationMode", |inst| {
        inst.exit_initialization_mode("fmi2ExitInitializationMode")
    })
}

/// fmi2Terminate.
#[no_mangle]
pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    call(c, "fmi2Terminate", |inst| inst.terminate("fmi2Terminate"))
}

/// fmi2Reset: back to the state right after fmi2Instantiate.
#[no_mangle]
pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    call(c, "fmi2Reset", |inst| inst.reset("fmi2Reset"))
}

macro_rules! getter {
    ($(#[$doc:meta])* $name:ident, $t:ty, $method:ident) => {
        $(#[$doc])*
        #[no_mangle]
        pub unsafe extern "C" fn $name(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            value: *mut $t,
        ) -> fmi2Status {
            const F: &str = stringify!($name);
            call(c, F, |inst| {
                let Some(vr) = slice(vr, nvr) else {
                    return null_arg(inst, F, "vr");
                };
                let Some(value) = slice_mut(value, nvr) else {
                    return null_arg(inst, F, "value");
                };
                inst.$method(F, vr, value)
            })
        }
    };
}

macro_rules! setter {
    ($(#[$doc:meta])* $name:ident, $t:ty, $method:ident) => {
        $(#[$doc])*
        #[no_mangle]
        pub unsafe extern "C" fn $name(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            value: *const $t,
        ) -> fmi2Status {
            const F: &str = stringify!($name);
            call(c, F, |inst| {
                let Some(vr) = slice(vr, nvr) else {
                    return null_arg(inst, F, "vr");
                };
                let Some(value) = slice(value, nvr) else {
                    return null_arg(inst, F, "value");
                };
                inst.$method(F, vr, value)
            })
        }
    };
}

getter!(
    /// fmi2GetReal: parameters and inputs (any state of the table), outputs (from
    /// InitializationMode on; there from a provisional simulation).
    fmi2GetReal, fmi2Real, get_real
);
getter!(
    /// fmi2GetInteger.
    fmi2GetInteger, fmi2Integer, get_integer
);
getter!(
    /// fmi2GetBoolean.
    fmi2GetBoolean, fmi2Boolean, get_boolean
);
setter!(
    /// fmi2SetReal: all or nothing; non-finite values, fixed parameters after
    /// initialisation and values refused by `Params::validate` give Status::Error.
    fmi2SetReal, fmi2Real, set_real
);
setter!(
    /// fmi2SetInteger.
    fmi2SetInteger, fmi2Integer, set_integer
);
setter!(
    /// fmi2SetBoolean.
    fmi2SetBoolean, fmi2Boolean, set_boolean
);

/// fmi2GetString: `task.file` (pointers valid until it is set again or the instance freed).
#[no_mangle]
pub unsafe extern "C" fn fmi2GetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    const F: &str = "fmi2GetString";
    call(c, F, |inst| {
        let (Some(vr), Some(value)) = (slice(vr, nvr), slice_mut(value, nvr)) else {
            return null_arg(inst, F, "vr or value");
        };
        inst.get_string(F, vr, |i, s| value[i] = s.as_ptr())
    })
}

/// fmi2SetString: `task.file` (before initialisation); a NULL or non-UTF-8 value is refused.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    const F: &str = "fmi2SetString";
    call(c, F, |inst| {
        let (Some(vr), Some(value)) = (slice(vr, nvr), slice(value, nvr)) else {
            return null_arg(inst, F, "vr or value");
        };
        // SAFETY: each entry is NULL or a NUL-terminated string of the master, valid for the
        // call (the standard); the text is copied by the instance.
        let texts: Vec<Option<&str>> = value.iter().map(|p| unsafe { c_str(*p) }).collect();
        inst.set_string(F, vr, &texts)
    })
}

/// fmi2GetFMUstate: saves the complete instance state (a new state if `*FMUstate` is NULL,
/// otherwise overwrites the given one).
#[no_mangle]
pub unsafe extern "C" fn fmi2GetFMUstate(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    const F: &str = "fmi2GetFMUstate";
    call(c, F, |inst| {
        if FMUstate.is_null() || !FMUstate.is_aligned() {
            return null_arg(inst, F, "FMUstate");
        }
        if let Err(s) = inst.check(F, allowed::FMU_STATE) {
            return s;
        }
        let saved = inst.save();
        let current = unsafe { *FMUstate };
        if current.is_null() {
            unsafe { *FMUstate = Box::into_raw(Box::new(FmuState::new(saved))) as fmi2FMUstate };
        } else {
            let Some(s) = (unsafe { live_state(current) }) else {
                inst.logger.error(format_args!(
                    "{F}: *FMUstate is not an FMU state of this FMU"
                ));
                return Status::Error;
            };
            s.saved = saved;
            s.bytes = None;
        }
        Status::Ok
    })
}

/// fmi2SetFMUstate: restores a state saved by this FMU (any instance or, after
/// deserialisation, any process).
#[no_mangle]
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, FMUstate: fmi2FMUstate) -> fmi2Status {
    const F: &str = "fmi2SetFMUstate";
    call(c, F, |inst| {
        if let Err(s) = inst.check(F, allowed::FMU_STATE) {
            return s;
        }
        let Some(s) = (unsafe { live_state(FMUstate) }) else {
            inst.logger.error(format_args!(
                "{F}: FMUstate is NULL or not an FMU state of this FMU"
            ));
            return Status::Error;
        };
        match inst.restore(F, &s.saved) {
            Ok(()) => Status::Ok,
            Err(st) => st,
        }
    })
}

/// fmi2FreeFMUstate: frees `*FMUstate` and sets it to NULL (a NULL `*FMUstate` is a no-op).
#[no_mangle]
pub unsafe extern "C" fn fmi2FreeFMUstate(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    const F: &str = "fmi2FreeFMUstate";
    call(c, F, |inst| {
        if FMUstate.is_null() || !FMUstate.is_aligned() {
            return null_arg(inst, F, "FMUstate");
        }
        if let Err(s) = inst.check(F, allowed::FMU_STATE) {
            return s;
        }
        let current = unsafe { *FMUstate };
        if current.is_null() {
            return Status::Ok;
        }
        let Some(s) = (unsafe { live_state(current) }) else {
            inst.logger.error(format_args!(
                "{F}: *FMUstate is not an FMU state of this FMU"
            ));
            return Status::Error;
        };
        s.magic = 0;
        drop(unsafe { Box::from_raw(s as *mut FmuState) });
        unsafe { *FMUstate = ptr::null_mut() };
        Status::Ok
    })
}

/// fmi2SerializedFMUstateSize: the size of the serialised form (see [`crate::fmu_core::fmu_state`]).
#[no_mangle]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    const F: &str = "fmi2SerializedFMUstateSize";
    call(c, F, |inst| {
        if size.is_null() || !size.is_aligned() {
            return null_arg(inst, F, "size");
        }
        if let Err(s) = inst.check(F, allowed::FMU_STATE) {
            return s;
        }
        let Some(s) = (unsafe { live_state(FMUstate) }) else {
            inst.logger.error(format_args!(
                "{F}: FMUstate is NULL or not an FMU state of this FMU"
            ));
            return Status::Error;
        };
        match s.bytes() {
            Ok(b) => {
                unsafe { *size = b.len() };
                Status::Ok
            }
            Err(e) => {
                inst.logger.error(format_args!("{F}: {e}"));
                Status::Error
            }
        }
    })
}

/// fmi2SerializeFMUstate: writes the serialised form into `serializedState` (`size` bytes,
/// at least fmi2SerializedFMUstateSize).
#[no_mangle]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    serializedState: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    const F: &str = "fmi2SerializeFMUstate";
    call(c, F, |inst| {
        if let Err(s) = inst.check(F, allowed::FMU_STATE) {
            return s;
        }
        let Some(s) = (unsafe { live_state(FMUstate) }) else {
            inst.logger.error(format_args!(
                "{F}: FMUstate is NULL or not an FMU state of this FMU"
            ));
            return Status::Error;
        };
        let Some(out) = (unsafe { slice_mut(serializedState as *mut u8, size) }) else {
            return null_arg(inst, F, "serializedState");
        };
        match s.bytes() {
            Ok(b) if b.len() <= out.len() => {
                out[..b.len()].copy_from_slice(b);
                Status::Ok
            }
            Ok(b) => {
                inst.logger.error(format_args!(
                    "{F}: size {size} is smaller than the serialised state ({} bytes)",
                    b.len()
                ));
                Status::Error
            }
            Err(e) => {
                inst.logger.error(format_args!("{F}: {e}"));
                Status::Error
            }
        }
    })
}

/// fmi2DeSerializeFMUstate: parses a serialised state into a new FMU state.
#[no_mangle]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    serializedState: *const fmi2Byte,
    size: usize,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    const F: &str = "fmi2DeSerializeFMUstate";
    call(c, F, |inst| {
        if FMUstate.is_null() || !FMUstate.is_aligned() {
            return null_arg(inst, F, "FMUstate");
        }
        if let Err(s) = inst.check(F, allowed::FMU_STATE) {
            return s;
        }
        let Some(bytes) = (unsafe { slice(serializedState as *const u8, size) }) else {
            return null_arg(inst, F, "serializedState");
        };
        // the derived deserialiser keeps several copies of the large parts of the state on the
        // stack: parsed on the helper thread when this one has little stack left, boxed there
        let parsed = stack::with_stack(stack::BUILD, || {
            fmu_state::deserialize(bytes).map(|s| Box::new(FmuState::new(s)))
        });
        match parsed {
            Ok(saved) if saved.saved.guid == variables::guid_of(inst.kind()) => {
                unsafe { *FMUstate = Box::into_raw(saved) as fmi2FMUstate };
                Status::Ok
            }
            Ok(saved) => {
                inst.logger.error(format_args!(
                    "{F}: the serialised state belongs to another model (GUID {})",
                    saved.saved.guid
                ));
                Status::Error
            }
            Err(e) => {
                inst.logger.error(format_args!("{F}: {e}"));
                Status::Error
            }
        }
    })
}

/// fmi2GetDirectionalDerivative: not provided (providesDirectionalDerivative=false):
/// Status::Error with a log line.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: fmi2Component,
    _vUnknown_ref: *const fmi2ValueReference,
    _nUnknown: usize,
    _vKnown_ref: *const fmi2ValueReference,
    _nKnown: usize,
    _dvKnown: *const fmi2Real,
    _dvUnknown: *mut fmi2Real,
) -> fmi2Status {
    const F: &str = "fmi2GetDirectionalDerivative";
    call(c, F, |inst| {
        if let Err(s) = inst.check(F, allowed::DIRECTIONAL_DERIVATIVE) {
            return s;
        }
        inst.logger.error(format_args!(
            "{F}: not provided (providesDirectionalDerivative=false)"
        ));
        Status::Error
    })
}

// ---------------------------------------------------------------------------- Co-Simulation

/// fmi2SetRealInputDerivatives: orders 1 and 2 of the task inputs, for the coming step.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *const fmi2Real,
) -> fmi2Status {
    const F: &str = "fmi2SetRealInputDerivatives";
    call(c, F, |inst| {
        let (Some(vr), Some(order), Some(value)) =
            (slice(vr, nvr), slice(order, nvr), slice(value, nvr))
        else {
            return null_arg(inst, F, "vr, order or value");
        };
        inst.set_real_input_derivatives(F, vr, order, value)
    })
}

/// fmi2GetRealOutputDerivatives: order 1 of the outputs whose derivative is an output
/// (trolley position and velocity, shaft and pulley angles, joint angles and velocities).
#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *mut fmi2Real,
) -> fmi2Status {
    const F: &str = "fmi2GetRealOutputDerivatives";
    call(c, F, |inst| {
        let (Some(vr), Some(order), Some(value)) =
            (slice(vr, nvr), slice(order, nvr), slice_mut(value, nvr))
        else {
            return null_arg(inst, F, "vr, order or value");
        };
        inst.get_real_output_derivatives(F, vr, order, value)
    })
}

/// fmi2DoStep: advances from `currentCommunicationPoint` (which must be the FMU's time) by
/// `communicationStepSize` > 0 (variable sizes allowed), locating the air-brake mode switches
/// inside the step. A step longer than the bound on one step's cost is refused (fmi2Error,
/// nothing computed, the instance goes on); a step whose integrator steps reach their bound
/// ends at a kinematic node before its end with fmi2Discard (state StepFailed), and
/// `fmi2GetRealStatus(fmi2LastSuccessfulTime)` gives the time reached.
#[no_mangle]
pub unsafe extern "C" fn fmi2DoStep(
    c: fmi2Component,
    currentCommunicationPoint: fmi2Real,
    communicationStepSize: fmi2Real,
    _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
) -> fmi2Status {
    call(c, "fmi2DoStep", |inst| {
        inst.do_step(
            "fmi2DoStep",
            currentCommunicationPoint,
            communicationStepSize,
        )
    })
}

/// fmi2CancelStep: never a step in progress: Status::Error.
#[no_mangle]
pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    const F: &str = "fmi2CancelStep";
    call(c, F, |inst| {
        match inst
            .check_interface(F, false)
            .and_then(|_| inst.check(F, allowed::CANCEL_STEP))
        {
            Ok(()) => Status::Ok,
            Err(s) => s,
        }
    })
}

/// The common checks of the status queries (Co-Simulation, in a state that has a status).
fn status_query(inst: &Instance, func: &str) -> Result<(), Status> {
    inst.check_interface(func, false)?;
    inst.check(func, allowed::GET_STATUS)
}

/// A status kind the query does not provide: fmi2Discard with a log line.
fn discard<T>(inst: &Instance, func: &str, kind: fmi2StatusKind) -> Result<T, Status> {
    inst.logger.log(
        Status::Discard,
        Category::Warning,
        format_args!("{func}: status kind {kind} is not provided"),
    );
    Err(Status::Discard)
}

/// fmi2GetStatus: fmi2DoStepStatus, the status of the last fmi2DoStep.
fn get_status(inst: &Instance, func: &str, kind: fmi2StatusKind) -> Result<fmi2Status, Status> {
    status_query(inst, func)?;
    match kind {
        fmi2DoStepStatus => Ok(inst.last_step_status() as fmi2Status),
        _ => discard(inst, func, kind),
    }
}

/// fmi2GetRealStatus: fmi2LastSuccessfulTime.
fn get_real_status(inst: &Instance, func: &str, kind: fmi2StatusKind) -> Result<f64, Status> {
    status_query(inst, func)?;
    match kind {
        fmi2LastSuccessfulTime => Ok(inst.last_successful_time()),
        _ => discard(inst, func, kind),
    }
}

/// fmi2GetIntegerStatus (no integer status kinds exist).
fn get_integer_status(inst: &Instance, func: &str, kind: fmi2StatusKind) -> Result<i32, Status> {
    status_query(inst, func)?;
    discard(inst, func, kind)
}

/// fmi2GetBooleanStatus: fmi2Terminated is always false (the FMU never asks to stop).
fn get_boolean_status(inst: &Instance, func: &str, kind: fmi2StatusKind) -> Result<bool, Status> {
    status_query(inst, func)?;
    match kind {
        fmi2Terminated => Ok(false),
        _ => discard(inst, func, kind),
    }
}

/// fmi2GetStringStatus (fmi2PendingStatus: never pending).
fn get_string_status(inst: &Instance, func: &str, kind: fmi2StatusKind) -> Result<(), Status> {
    status_query(inst, func)?;
    discard(inst, func, kind)
}

macro_rules! status_getter {
    ($(#[$doc:meta])* $name:ident, $t:ty, $method:ident, $conv:expr) => {
        $(#[$doc])*
        #[no_mangle]
        pub unsafe extern "C" fn $name(
            c: fmi2Component,
            s: fmi2StatusKind,
            value: *mut $t,
        ) -> fmi2Status {
            const F: &str = stringify!($name);
            call(c, F, |inst| {
                if value.is_null() || !value.is_aligned() {
                    return null_arg(inst, F, "value");
                }
                match $method(inst, F, s) {
                    Ok(v) => {
                        unsafe { *value = $conv(v) };
                        Status::Ok
                    }
                    Err(st) => st,
                }
            })
        }
    };
}

status_getter!(
    /// fmi2GetStatus: fmi2DoStepStatus (the last step's status); other kinds fmi2Discard.
    fmi2GetStatus, fmi2Status, get_status, |v| v
);
status_getter!(
    /// fmi2GetRealStatus: fmi2LastSuccessfulTime; other kinds fmi2Discard.
    fmi2GetRealStatus, fmi2Real, get_real_status, |v| v
);
status_getter!(
    /// fmi2GetIntegerStatus: no kind is provided (fmi2Discard).
    fmi2GetIntegerStatus, fmi2Integer, get_integer_status, |v| v
);
status_getter!(
    /// fmi2GetBooleanStatus: fmi2Terminated (always false); other kinds fmi2Discard.
    fmi2GetBooleanStatus, fmi2Boolean, get_boolean_status, |v: bool| if v { fmi2True } else { fmi2False }
);
status_getter!(
    /// fmi2GetStringStatus: no kind is provided (fmi2Discard: never a pending step).
    fmi2GetStringStatus, fmi2String, get_string_status, |_: ()| c"".as_ptr()
);

// ---------------------------------------------------------------------------- Model Exchange

/// fmi2EnterEventMode (Model Exchange).
#[no_mangle]
pub unsafe extern "C" fn fmi2EnterEventMode(c: fmi2Component) -> fmi2Status {
    call(c, "fmi2EnterEventMode", |inst| {
        inst.enter_event_mode("fmi2EnterEventMode")
    })
}

/// fmi2NewDiscreteStates: applies the air-brake mode switch whose indicator reached zero
/// (and any cascade at the same instant) and fills `fmi2eventInfo`.
#[no_mangle]
pub unsafe extern "C" fn fmi2NewDiscreteStates(
    c: fmi2Component,
    fmi2eventInfo: *mut fmi2EventInfo,
) -> fmi2Status {
    const F: &str = "fmi2NewDiscreteStates";
    call(c, F, |inst| {
        if fmi2eventInfo.is_null() || !fmi2eventInfo.is_aligned() {
            return null_arg(inst, F, "fmi2eventInfo");
        }
        let mut changed = false;
        let st = inst.new_discrete_states(F, &mut changed);
        let info = fmi2EventInfo {
            valuesOfContinuousStatesChanged: fmi2Boolean::from_bool(changed),
            ..fmi2EventInfo::default()
        };
        if st == Status::Ok {
            // SAFETY: checked non-NULL and aligned; the master's struct.
            unsafe { *fmi2eventInfo = info };
        }
        st
    })
}

/// fmi2EnterContinuousTimeMode.
#[no_mangle]
pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: fmi2Component) -> fmi2Status {
    call(c, "fmi2EnterContinuousTimeMode", |inst| {
        inst.enter_continuous_time_mode("fmi2EnterContinuousTimeMode")
    })
}

/// fmi2CompletedIntegratorStep: arms the indicators at the accepted point; never asks for an
/// event or for termination.
#[no_mangle]
pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
    c: fmi2Component,
    _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
    enterEventMode: *mut fmi2Boolean,
    terminateSimulation: *mut fmi2Boolean,
) -> fmi2Status {
    const F: &str = "fmi2CompletedIntegratorStep";
    call(c, F, |inst| {
        for (p, what) in [
            (enterEventMode, "enterEventMode"),
            (terminateSimulation, "terminateSimulation"),
        ] {
            if p.is_null() || !p.is_aligned() {
                return null_arg(inst, F, what);
            }
        }
        match inst.completed_integrator_step(F) {
            Ok((event, terminate)) => {
                // SAFETY: both checked non-NULL and aligned above.
                unsafe {
                    *enterEventMode = if event { fmi2True } else { fmi2False };
                    *terminateSimulation = if terminate { fmi2True } else { fmi2False };
                }
                Status::Ok
            }
            Err(st) => st,
        }
    })
}

/// fmi2SetTime [s].
#[no_mangle]
pub unsafe extern "C" fn fmi2SetTime(c: fmi2Component, time: fmi2Real) -> fmi2Status {
    call(c, "fmi2SetTime", |inst| inst.set_time("fmi2SetTime", time))
}

/// fmi2SetContinuousStates: `nx` must be 4 (trolley position and velocity, shaft angle and
/// speed).
#[no_mangle]
pub unsafe extern "C" fn fmi2SetContinuousStates(
    c: fmi2Component,
    x: *const fmi2Real,
    nx: usize,
) -> fmi2Status {
    const F: &str = "fmi2SetContinuousStates";
    call(c, F, |inst| {
        let Some(x) = slice(x, nx) else {
            return null_arg(inst, F, "x");
        };
        inst.set_continuous_states(F, x)
    })
}

macro_rules! me_array {
    ($(#[$doc:meta])* $name:ident, $arg:literal, $method:ident) => {
        $(#[$doc])*
        #[no_mangle]
        pub unsafe extern "C" fn $name(c: fmi2Component, v: *mut fmi2Real, n: usize) -> fmi2Status {
            const F: &str = stringify!($name);
            call(c, F, |inst| {
                let Some(v) = slice_mut(v, n) else {
                    return null_arg(inst, F, $arg);
                };
                inst.$method(F, v)
            })
        }
    };
}

me_array!(
    /// fmi2GetDerivatives: the state derivatives at the current (t, x, mode) (`nx` = 4).
    fmi2GetDerivatives, "derivatives", get_derivatives
);
me_array!(
    /// fmi2GetEventIndicators: the three switch indicators of the mode (`ni` = 3).
    fmi2GetEventIndicators, "eventIndicators", get_event_indicators
);
me_array!(
    /// fmi2GetContinuousStates (`nx` = 4).
    fmi2GetContinuousStates, "x", get_continuous_states
);
me_array!(
    /// fmi2GetNominalsOfContinuousStates (`nx` = 4).
    fmi2GetNominalsOfContinuousStates, "x_nominal", get_nominals
);
