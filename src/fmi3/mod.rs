//! The FMI 3.0 Co-Simulation C ABI of the monolith KayakErgometer (`KayakErgometer3.fmu`):
//! with [`crate::fmi2`] the only modules with `unsafe` code.
//!
//! Every function of the FMI 3.0 API (`fmi3FunctionTypes.h`: the common functions, those of
//! Co-Simulation, and those of Model Exchange and Scheduled Execution, which the standard
//! requires to be present) is exported unmangled with its exact C signature from the same
//! cdylib as the fmi2* functions; the FMI 3.0 FMU ships that library under
//! `binaries/x86_64-linux/KayakErgometer.so` (and, built by `scripts/platforms`, under
//! `aarch64-linux`, `x86_64-windows`, `x86_64-darwin` and `aarch64-darwin`).
//!
//! A thin adapter: an FMI 3.0 instance is the core's [`crate::fmu_core::Instance`] (state
//! machine, get/set, stepping, FMU state, in Rust types), with a logger that calls the FMI 3.0
//! log-message callback. This module converts the C arguments, names the FMI 3.0 functions in
//! the instance's log lines (each call passes its own name), gives the FMI 3.0 words for
//! states and types (Step Mode, Float64, Int32) and returns fmi3Status codes; it imports
//! nothing from the FMI 2.0 layer. It maps the FMI 3.0 calls onto the core:
//!
//! - States: Instantiated, InitializationMode, StepMode (the instance's StepComplete),
//!   Terminated, Error (a failed step), Fatal (a caught panic). There is no Event Mode
//!   (`hasEventMode="false"`; `eventModeUsed` = true is refused at instantiation), no
//!   Configuration Mode, no Intermediate Update Mode.
//! - fmi3InstantiateCoSimulation checks the instantiation token
//!   ([`crate::description3::instantiation_token`]; the FMI 2.0 GUIDs are refused with a
//!   message saying so) and reads the default parameters from `parameters.json` in
//!   `resourcePath` (a directory path in FMI 3.0, not a URI); a missing or invalid file falls
//!   back to `Params::default()` with a warning. fmi3InstantiateModelExchange and
//!   fmi3InstantiateScheduledExecution return NULL with a log line.
//! - fmi3EnterInitializationMode takes the experiment (fmi2SetupExperiment +
//!   fmi2EnterInitializationMode); fmi3DoStep sets its out-arguments: `eventHandlingNeeded`,
//!   `terminateSimulation`, `earlyReturn` false, `lastSuccessfulTime` the FMU's time.
//! - Values: Float64 (the table's Reals and `time`, value reference 0, read-only), Int32,
//!   Boolean (C `bool`, read and written by the core's generic Boolean getter and setter
//!   through [`crate::fmu_core::Flag`]: no conversion, no allocation), String. `nValues` must equal `nValueReferences` (every
//!   variable is a scalar). The other types (Float32, Int8 … UInt64, Binary, Clock) have no
//!   variables: a call naming a value reference fails with a log line that names its type.
//! - The panic boundary and pointer helpers are [`crate::ffi`]'s, the state checks the core's:
//!   each body runs in [`crate::ffi::boundary::guard`]; a NULL or foreign instance gives
//!   fmi3Error; NULL arrays with a non-zero length, NULL out-pointers, wrong `nValues`,
//!   unknown value references and wrong types give fmi3Error with a log line and change
//!   nothing; `fmi3FreeInstance(NULL)` is a no-op.
//! - FMU state: the core's [`crate::fmu_core::FmuState`] and byte format (the same as FMI 2.0's);
//!   fmi3DeserializeFMUState refuses a state of another model.
//! - Functions of capabilities the FMU does not declare (event mode, clocks, configuration
//!   mode, directional and adjoint derivatives, variable dependencies, Model Exchange and
//!   Scheduled Execution) return fmi3Error with a log line naming the function and why.
//!
//! # Safety
//!
//! All exported functions are `unsafe extern "C"`: their callers must pass pointers as the
//! FMI 3.0 standard requires (an `fmi3Instance` returned by fmi3InstantiateCoSimulation and
//! not yet freed, arrays of at least the given length, NUL-terminated strings, FMU states of
//! this FMU not yet freed). NULL pointers are detected and refused.
#![allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]

pub mod types;

use std::ffi::{CStr, CString};
use std::fmt;
use std::path::{Path, PathBuf};
use std::ptr;

pub use types::*;

use crate::coupling::ModelKind;
use crate::description3::{self, VR_TIME};
use crate::ffi::pointers::{c_str, slice, slice_mut, tagged};
use crate::ffi::{boundary, stack};
use crate::fmu_core::{
    allowed, fmu_state, Category, Dialect, Flag, FmuState, Instance, LogSink, Logger, State,
    Status, INSTANCE_MAGIC, STATE_MAGIC,
};
use crate::params::Params;
use crate::variables;

// ---------------------------------------------------------------------------- helpers

/// The live instance behind `instance`, or `None` for NULL or a pointer that is not one.
unsafe fn live(instance: fmi3Instance) -> Option<*mut Instance> {
    tagged(instance, INSTANCE_MAGIC)
}

/// The live FMU state behind `s`.
unsafe fn live_state<'a>(s: fmi3FMUState) -> Option<&'a mut FmuState> {
    tagged::<FmuState>(s, STATE_MAGIC).map(|p| &mut *p)
}

/// Runs `f` on the instance behind `instance` inside the panic boundary; its [`Status`]
/// becomes the fmi3Status of the same code (a caught panic: fmi3Fatal, the instance Fatal).
unsafe fn call(
    instance: fmi3Instance,
    func: &str,
    f: impl FnOnce(&mut Instance) -> Status,
) -> fmi3Status {
    let Some(p) = live(instance) else {
        return fmi3Error;
    };
    // SAFETY: `p` is a live instance (checked above); the importer calls one instance from
    // one thread at a time, so this is the only reference.
    match boundary::guard(|| f(unsafe { &mut *p })) {
        Ok(s) => s as fmi3Status,
        Err(msg) => {
            let _ = boundary::guard(|| unsafe { &mut *p }.poison(func, &msg));
            fmi3Fatal
        }
    }
}

/// Logs that a pointer argument of `func` is NULL (or misaligned) and returns Error.
fn null_arg(inst: &Instance, func: &str, what: &str) -> Status {
    inst.logger.error(format_args!(
        "{func}: the argument {what} is NULL (or misaligned)"
    ));
    Status::Error
}

/// The messages of an FMI 3.0 instance go to the importer's `fmi3LogMessageCallback`.
struct Fmi3Sink {
    environment: fmi3InstanceEnvironment,
    log: fmi3LogMessageCallback,
}

impl LogSink for Fmi3Sink {
    fn present(&self) -> bool {
        self.log.is_some()
    }

    fn emit(&self, status: Status, category: Category, message: &CStr) {
        let Some(log) = self.log else {
            return;
        };
        // SAFETY: the callback is the importer's fmi3LogMessageCallback (not variadic); both
        // strings are valid NUL-terminated strings that outlive the call.
        unsafe {
            log(
                self.environment,
                status as fmi3Status,
                category.name().as_ptr(),
                message.as_ptr(),
            );
        }
    }
}

/// The FMI 3.0 names of the states (Step Mode) and types (Float64, Int32) in log lines.
static DIALECT: Dialect = Dialect {
    state_name: |s| match s {
        State::StepComplete => "StepMode",
        s => s.name(),
    },
    type_name: description3::type_name,
    do_step: "fmi3DoStep",
};

/// An `fmi3Boolean` (a C `bool`, read as a byte: anything but 0 is true).
impl Flag for fmi3Boolean {
    fn from_bool(b: bool) -> Self {
        if b {
            fmi3True
        } else {
            fmi3False
        }
    }

    fn is_true(self) -> bool {
        self != fmi3False
    }
}

/// Logs a usage error of `func` and returns fmi3Error.
fn fail(inst: &Instance, func: &str, args: fmt::Arguments<'_>) -> Status {
    inst.logger.error(format_args!("{func}: {args}"));
    Status::Error
}

/// Checks that `nValues` equals `nValueReferences` (every variable is a scalar).
/// The value references and the values to read of a getter: both arrays checked (NULL with a
/// non-zero length, nValues ≠ nValueReferences), with a log line naming what is wrong.
unsafe fn out_args<'a, T>(
    inst: &Instance,
    func: &str,
    vrs: *const fmi3ValueReference,
    n_vr: usize,
    values: *mut T,
    n_values: usize,
) -> Result<(&'a [fmi3ValueReference], &'a mut [T]), Status> {
    let vr = slice(vrs, n_vr).ok_or_else(|| null_arg(inst, func, "valueReferences"))?;
    check_n(inst, func, n_vr, n_values)?;
    let out = slice_mut(values, n_values).ok_or_else(|| null_arg(inst, func, "values"))?;
    Ok((vr, out))
}

/// The value references and the values of a setter, checked as in [`out_args`].
unsafe fn in_args<'a, T>(
    inst: &Instance,
    func: &str,
    vrs: *const fmi3ValueReference,
    n_vr: usize,
    values: *const T,
    n_values: usize,
) -> Result<(&'a [fmi3ValueReference], &'a [T]), Status> {
    let vr = slice(vrs, n_vr).ok_or_else(|| null_arg(inst, func, "valueReferences"))?;
    check_n(inst, func, n_vr, n_values)?;
    let v = slice(values, n_values).ok_or_else(|| null_arg(inst, func, "values"))?;
    Ok((vr, v))
}

fn check_n(inst: &Instance, func: &str, n_vr: usize, n_values: usize) -> Result<(), Status> {
    if n_vr == n_values {
        Ok(())
    } else {
        Err(fail(
            inst,
            func,
            format_args!(
                "nValues = {n_values} does not match nValueReferences = {n_vr}: every variable of this FMU is a scalar"
            ),
        ))
    }
}

/// Refuses value reference 0 (`time`, a Float64) in a call for another type `t`.
fn no_time(inst: &Instance, func: &str, vrs: &[u32], t: &str) -> Result<(), Status> {
    if vrs.contains(&VR_TIME) {
        Err(fail(
            inst,
            func,
            format_args!("value reference {VR_TIME} (time) is of type Float64, not {t}"),
        ))
    } else {
        Ok(())
    }
}

/// Logs through a bare callback (no instance yet) and returns nothing.
unsafe fn log_bare(
    log: fmi3LogMessageCallback,
    env: fmi3InstanceEnvironment,
    status: fmi3Status,
    args: fmt::Arguments<'_>,
) {
    let Some(log) = log else { return };
    let Ok(msg) = CString::new(fmt::format(args).replace('\0', " ")) else {
        return;
    };
    let category = if status >= fmi3Error {
        c"logStatusError"
    } else {
        c"logStatusWarning"
    };
    log(env, status, category.as_ptr(), msg.as_ptr());
}

// ---------------------------------------------------------------------------- common API

/// `const char* fmi3GetVersion(void)`: `"3.0"`.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetVersion() -> *const fmi3Char {
    c"3.0".as_ptr()
}

/// fmi3SetDebugLogging: with `nCategories == 0` `loggingOn` applies to every category;
/// otherwise to the named ones (unknown names: fmi3Error, nothing changed).
#[no_mangle]
pub unsafe extern "C" fn fmi3SetDebugLogging(
    instance: fmi3Instance,
    loggingOn: fmi3Boolean,
    nCategories: usize,
    categories: *const fmi3String,
) -> fmi3Status {
    const F: &str = "fmi3SetDebugLogging";
    call(instance, F, |inst| {
        let Some(cats) = slice(categories, nCategories) else {
            return null_arg(inst, F, "categories");
        };
        inst.set_debug_logging(F, loggingOn != 0, cats.iter().map(|p| unsafe { c_str(*p) }))
    })
}

/// The default parameters of `parameters.json` in the resource directory `dir`.
fn load_defaults(logger: &Logger, dir: Option<&Path>) -> Params {
    const F: &str = "fmi3InstantiateCoSimulation";
    let warn = |args: fmt::Arguments<'_>| {
        logger.warning(format_args!(
            "{F}: {args}; using the built-in default parameters"
        ));
        variables::default_params(ModelKind::Monolith)
    };
    let Some(dir) = dir else {
        return warn(format_args!("resourcePath is NULL or not UTF-8"));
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

/// The resource directory of `resourcePath`: a directory path (FMI 3.0). A `file:` URI, as
/// some FMI 2-era importers still pass, is accepted too.
fn resource_dir(path: &str) -> PathBuf {
    if path.starts_with("file:") {
        if let Some(p) = crate::ffi::uri::resource_dir(path) {
            return p;
        }
    }
    PathBuf::from(path)
}

/// fmi3InstantiateCoSimulation: checks the instantiation token, copies the name and the
/// callback, reads the default parameters from `resourcePath`. NULL on failure (logged when
/// there is a callback).
#[no_mangle]
pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    resourcePath: fmi3String,
    _visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    eventModeUsed: fmi3Boolean,
    earlyReturnAllowed: fmi3Boolean,
    _requiredIntermediateVariables: *const fmi3ValueReference,
    _nRequiredIntermediateVariables: usize,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
    _intermediateUpdate: fmi3IntermediateUpdateCallback,
) -> fmi3Instance {
    const F: &str = "fmi3InstantiateCoSimulation";
    let r = boundary::guard_with(stack::BUILD, || {
        let name = if instanceName.is_null() {
            None
        } else {
            Some(CString::from(unsafe { CStr::from_ptr(instanceName) }))
        };
        let sink = Fmi3Sink {
            environment: instanceEnvironment,
            log: logMessage,
        };
        let logger = Logger::new(Box::new(sink), &DIALECT, loggingOn != 0);
        if name.is_none() {
            logger.error(format_args!("{F}: instanceName is NULL"));
            return ptr::null_mut();
        }
        let token = description3::instantiation_token();
        match unsafe { c_str(instantiationToken) } {
            Some(t) if t == token => {}
            Some(t) => {
                let fmi2 = variables::kind_of_guid(t)
                    .map(|k| {
                        format!(
                            " (it is the FMI 2.0 GUID of {}: use the FMI 2.0 FMU with the fmi2 functions)",
                            k.identifier()
                        )
                    })
                    .unwrap_or_default();
                logger.error(format_args!(
                    "{F}: instantiationToken {t} does not match this binary's FMI 3.0 KayakErgometer token {token}{fmi2}: the modelDescription.xml does not belong to this binary"
                ));
                return ptr::null_mut();
            }
            None => {
                logger.error(format_args!("{F}: instantiationToken is NULL or not UTF-8"));
                return ptr::null_mut();
            }
        }
        if eventModeUsed != 0 {
            logger.error(format_args!(
                "{F}: eventModeUsed = true refused: this FMU has no Event Mode (hasEventMode=\"false\"; the air-brake mode switches are internal events located inside fmi3DoStep)"
            ));
            return ptr::null_mut();
        }
        let dir = unsafe { c_str(resourcePath) }.map(resource_dir);
        let defaults = load_defaults(&logger, dir.as_deref());
        Box::into_raw(Box::new(
            Instance::of_kind(logger, defaults, ModelKind::Monolith, dir)
                .with_early_return(earlyReturnAllowed != 0),
        )) as fmi3Instance
    });
    r.unwrap_or(ptr::null_mut())
}

/// fmi3InstantiateModelExchange: not provided (Co-Simulation only): NULL with a log line.
#[no_mangle]
pub unsafe extern "C" fn fmi3InstantiateModelExchange(
    _instanceName: fmi3String,
    _instantiationToken: fmi3String,
    _resourcePath: fmi3String,
    _visible: fmi3Boolean,
    _loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
) -> fmi3Instance {
    let _ = boundary::guard(|| unsafe {
        log_bare(
            logMessage,
            instanceEnvironment,
            fmi3Error,
            format_args!("fmi3InstantiateModelExchange: this FMU provides Co-Simulation only (fmi3InstantiateCoSimulation)"),
        )
    });
    ptr::null_mut()
}

/// fmi3InstantiateScheduledExecution: not provided: NULL with a log line.
#[no_mangle]
pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
    _instanceName: fmi3String,
    _instantiationToken: fmi3String,
    _resourcePath: fmi3String,
    _visible: fmi3Boolean,
    _loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
    _clockUpdate: fmi3ClockUpdateCallback,
    _lockPreemption: fmi3LockPreemptionCallback,
    _unlockPreemption: fmi3UnlockPreemptionCallback,
) -> fmi3Instance {
    let _ = boundary::guard(|| unsafe {
        log_bare(
            logMessage,
            instanceEnvironment,
            fmi3Error,
            format_args!("fmi3InstantiateScheduledExecution: this FMU provides Co-Simulation only (fmi3InstantiateCoSimulation)"),
        )
    });
    ptr::null_mut()
}

/// fmi3FreeInstance: frees the instance (any state, also Fatal); NULL is a no-op.
#[no_mangle]
pub unsafe extern "C" fn fmi3FreeInstance(instance: fmi3Instance) {
    let Some(p) = live(instance) else {
        return;
    };
    let _ = boundary::guard(|| unsafe {
        (*p).magic = 0;
        drop(Box::from_raw(p));
    });
}

/// fmi3EnterInitializationMode: the experiment (tolerance → `solver.tolerance` when defined,
/// start and stop time [s]), then InitializationMode.
#[no_mangle]
pub unsafe extern "C" fn fmi3EnterInitializationMode(
    instance: fmi3Instance,
    toleranceDefined: fmi3Boolean,
    tolerance: fmi3Float64,
    startTime: fmi3Float64,
    stopTimeDefined: fmi3Boolean,
    stopTime: fmi3Float64,
) -> fmi3Status {
    const F: &str = "fmi3EnterInitializationMode";
    call(instance, F, |inst| {
        if let Err(s) = inst.check(F, allowed::ENTER_INITIALIZATION_MODE) {
            return s;
        }
        let s = inst.setup_experiment(
            F,
            (toleranceDefined != 0).then_some(tolerance),
            startTime,
            (stopTimeDefined != 0).then_some(stopTime),
        );
        if s != Status::Ok {
            return s;
        }
        inst.enter_initialization_mode(F)
    })
}

/// fmi3ExitInitializationMode: builds the simulation and enters Step Mode; an invalid
/// parameter set gives fmi3Error naming the parameter (the instance stays in
/// InitializationMode).
#[no_mangle]
pub unsafe extern "C" fn fmi3ExitInitializationMode(instance: fmi3Instance) -> fmi3Status {
    const F: &str = "fmi3ExitInitializationMode";
    call(instance, F, |inst| inst.exit_initialization_mode(F))
}

/// fmi3Terminate.
#[no_mangle]
pub unsafe extern "C" fn fmi3Terminate(instance: fmi3Instance) -> fmi3Status {
    call(instance, "fmi3Terminate", |inst| {
        inst.terminate("fmi3Terminate")
    })
}

/// fmi3Reset: back to the state right after fmi3InstantiateCoSimulation.
#[no_mangle]
pub unsafe extern "C" fn fmi3Reset(instance: fmi3Instance) -> fmi3Status {
    call(instance, "fmi3Reset", |inst| inst.reset("fmi3Reset"))
}

// ---------------------------------------------------------------------------- values

/// fmi3GetFloat64: the table's Reals (parameters, inputs, outputs from InitializationMode
/// on) and `time` (value reference 0).
#[no_mangle]
pub unsafe extern "C" fn fmi3GetFloat64(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Float64,
    nValues: usize,
) -> fmi3Status {
    const F: &str = "fmi3GetFloat64";
    call(instance, F, |inst| {
        let (vr, out) = match out_args(inst, F, valueReferences, nValueReferences, values, nValues)
        {
            Ok(a) => a,
            Err(s) => return s,
        };
        if !vr.contains(&VR_TIME) {
            return inst.get_real(F, vr, out);
        }
        if let Err(s) = inst.check(F, allowed::GET) {
            return s;
        }
        // `time` is not in the table: the others one by one (no allocation)
        for (k, r) in vr.iter().enumerate() {
            if *r == VR_TIME {
                out[k] = inst.time();
            } else {
                let s = inst.get_real(F, &vr[k..k + 1], &mut out[k..k + 1]);
                if s != Status::Ok {
                    return s;
                }
            }
        }
        Status::Ok
    })
}

/// fmi3SetFloat64: parameters and inputs, all or nothing (`time` cannot be set).
#[no_mangle]
pub unsafe extern "C" fn fmi3SetFloat64(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Float64,
    nValues: usize,
) -> fmi3Status {
    const F: &str = "fmi3SetFloat64";
    call(instance, F, |inst| {
        let (vr, v) = match in_args(inst, F, valueReferences, nValueReferences, values, nValues) {
            Ok(a) => a,
            Err(s) => return s,
        };
        if vr.contains(&VR_TIME) {
            if let Err(s) = inst.check(F, allowed::SET) {
                return s;
            }
            return fail(
                inst,
                F,
                format_args!(
                    "time (value reference 0) is the independent variable and cannot be set"
                ),
            );
        }
        inst.set_real(F, vr, v)
    })
}

/// fmi3GetInt32.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetInt32(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Int32,
    nValues: usize,
) -> fmi3Status {
    const F: &str = "fmi3GetInt32";
    call(instance, F, |inst| {
        let (vr, out) = match out_args(inst, F, valueReferences, nValueReferences, values, nValues)
        {
            Ok(a) => a,
            Err(s) => return s,
        };
        if let Err(s) = no_time(inst, F, vr, "Int32") {
            return s;
        }
        inst.get_integer(F, vr, out)
    })
}

/// fmi3SetInt32: Integer parameters, all or nothing.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetInt32(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Int32,
    nValues: usize,
) -> fmi3Status {
    const F: &str = "fmi3SetInt32";
    call(instance, F, |inst| {
        let (vr, v) = match in_args(inst, F, valueReferences, nValueReferences, values, nValues) {
            Ok(a) => a,
            Err(s) => return s,
        };
        if let Err(s) = no_time(inst, F, vr, "Int32") {
            return s;
        }
        inst.set_integer(F, vr, v)
    })
}

/// fmi3GetBoolean: C `bool` values (0 or 1).
#[no_mangle]
pub unsafe extern "C" fn fmi3GetBoolean(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Boolean,
    nValues: usize,
) -> fmi3Status {
    const F: &str = "fmi3GetBoolean";
    call(instance, F, |inst| {
        let (vr, out) = match out_args(inst, F, valueReferences, nValueReferences, values, nValues)
        {
            Ok(a) => a,
            Err(s) => return s,
        };
        if let Err(s) = no_time(inst, F, vr, "Boolean") {
            return s;
        }
        inst.get_boolean(F, vr, out)
    })
}

/// fmi3SetBoolean: Boolean parameters, all or nothing.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetBoolean(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Boolean,
    nValues: usize,
) -> fmi3Status {
    const F: &str = "fmi3SetBoolean";
    call(instance, F, |inst| {
        let (vr, v) = match in_args(inst, F, valueReferences, nValueReferences, values, nValues) {
            Ok(a) => a,
            Err(s) => return s,
        };
        if let Err(s) = no_time(inst, F, vr, "Boolean") {
            return s;
        }
        inst.set_boolean(F, vr, v)
    })
}

/// fmi3GetString: `task.file` (pointers valid until it is set again or the instance freed).
#[no_mangle]
pub unsafe extern "C" fn fmi3GetString(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3String,
    nValues: usize,
) -> fmi3Status {
    const F: &str = "fmi3GetString";
    call(instance, F, |inst| {
        let (vr, out) = match out_args(inst, F, valueReferences, nValueReferences, values, nValues)
        {
            Ok(a) => a,
            Err(s) => return s,
        };
        if let Err(s) = no_time(inst, F, vr, "String") {
            return s;
        }
        inst.get_string(F, vr, |i, s| out[i] = s.as_ptr())
    })
}

/// fmi3SetString: `task.file` (before initialisation); a NULL or non-UTF-8 value is refused.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetString(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3String,
    nValues: usize,
) -> fmi3Status {
    const F: &str = "fmi3SetString";
    call(instance, F, |inst| {
        let (vr, v) = match in_args(inst, F, valueReferences, nValueReferences, values, nValues) {
            Ok(a) => a,
            Err(s) => return s,
        };
        if let Err(s) = no_time(inst, F, vr, "String") {
            return s;
        }
        // SAFETY: each entry is NULL or a NUL-terminated string of the importer, valid for
        // the call; the text is copied by the instance.
        let texts: Vec<Option<&str>> = v.iter().map(|p| unsafe { c_str(*p) }).collect();
        inst.set_string(F, vr, &texts)
    })
}

/// The common part of the getters and setters of the types without variables: the state
/// check, the pointer and count checks, then fmi3Error naming the first value reference's
/// real type (or that it is unknown); OK for an empty request.
fn no_variables_of_type(
    inst: &Instance,
    func: &str,
    t: &str,
    set: bool,
    vr: Option<&[u32]>,
    values_ok: bool,
    counts: Option<(usize, usize)>,
) -> Status {
    if let Err(s) = inst.check(func, if set { allowed::SET } else { allowed::GET }) {
        return s;
    }
    let Some(vr) = vr else {
        return null_arg(inst, func, "valueReferences");
    };
    if let Some((a, b)) = counts {
        if let Err(s) = check_n(inst, func, a, b) {
            return s;
        }
    }
    if !values_ok {
        return null_arg(inst, func, "values");
    }
    let Some(first) = vr.first() else {
        return Status::Ok;
    };
    if *first == VR_TIME {
        return fail(
            inst,
            func,
            format_args!("value reference {VR_TIME} (time) is of type Float64, not {t}"),
        );
    }
    match variables::lookup(*first) {
        Some(v) => fail(
            inst,
            func,
            format_args!(
                "value reference {first} ({}) is of type {}, not {t}",
                v.name,
                description3::type_name(v.var_type)
            ),
        ),
        None => fail(
            inst,
            func,
            format_args!(
                "unknown value reference {first} for type {t}: this FMU has no {t} variables"
            ),
        ),
    }
}

macro_rules! no_type_getter {
    ($name:ident, $t:ty, $tn:literal) => {
        #[doc = concat!("`", stringify!($name), "`: this FMU has no ", $tn, " variables (fmi3Error with a log line naming the type of the value reference; OK for none).")]
        #[no_mangle]
        pub unsafe extern "C" fn $name(
            instance: fmi3Instance,
            valueReferences: *const fmi3ValueReference,
            nValueReferences: usize,
            values: *mut $t,
            nValues: usize,
        ) -> fmi3Status {
            const F: &str = stringify!($name);
            call(instance, F, |inst| {
                let vr = slice(valueReferences, nValueReferences);
                let ok = slice_mut(values, nValues).is_some();
                no_variables_of_type(inst, F, $tn, false, vr, ok, Some((nValueReferences, nValues)))
            })
        }
    };
}

macro_rules! no_type_setter {
    ($name:ident, $t:ty, $tn:literal) => {
        #[doc = concat!("`", stringify!($name), "`: this FMU has no ", $tn, " variables (fmi3Error with a log line naming the type of the value reference; OK for none).")]
        #[no_mangle]
        pub unsafe extern "C" fn $name(
            instance: fmi3Instance,
            valueReferences: *const fmi3ValueReference,
            nValueReferences: usize,
            values: *const $t,
            nValues: usize,
        ) -> fmi3Status {
            const F: &str = stringify!($name);
            call(instance, F, |inst| {
                let vr = slice(valueReferences, nValueReferences);
                let ok = slice(values, nValues).is_some();
                no_variables_of_type(inst, F, $tn, true, vr, ok, Some((nValueReferences, nValues)))
            })
        }
    };
}

no_type_getter!(fmi3GetFloat32, fmi3Float32, "Float32");
no_type_getter!(fmi3GetInt8, fmi3Int8, "Int8");
no_type_getter!(fmi3GetUInt8, fmi3UInt8, "UInt8");
no_type_getter!(fmi3GetInt16, fmi3Int16, "Int16");
no_type_getter!(fmi3GetUInt16, fmi3UInt16, "UInt16");
no_type_getter!(fmi3GetUInt32, fmi3UInt32, "UInt32");
no_type_getter!(fmi3GetInt64, fmi3Int64, "Int64");
no_type_getter!(fmi3GetUInt64, fmi3UInt64, "UInt64");
no_type_setter!(fmi3SetFloat32, fmi3Float32, "Float32");
no_type_setter!(fmi3SetInt8, fmi3Int8, "Int8");
no_type_setter!(fmi3SetUInt8, fmi3UInt8, "UInt8");
no_type_setter!(fmi3SetInt16, fmi3Int16, "Int16");
no_type_setter!(fmi3SetUInt16, fmi3UInt16, "UInt16");
no_type_setter!(fmi3SetUInt32, fmi3UInt32, "UInt32");
no_type_setter!(fmi3SetInt64, fmi3Int64, "Int64");
no_type_setter!(fmi3SetUInt64, fmi3UInt64, "UInt64");

/// fmi3GetBinary: no Binary variables.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetBinary(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    valueSizes: *mut usize,
    values: *mut fmi3Binary,
    nValues: usize,
) -> fmi3Status {
    const F: &str = "fmi3GetBinary";
    call(instance, F, |inst| {
        let vr = slice(valueReferences, nValueReferences);
        let ok = slice_mut(values, nValues).is_some() && slice_mut(valueSizes, nValues).is_some();
        no_variables_of_type(
            inst,
            F,
            "Binary",
            false,
            vr,
            ok,
            Some((nValueReferences, nValues)),
        )
    })
}

/// fmi3SetBinary: no Binary variables.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetBinary(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    valueSizes: *const usize,
    values: *const fmi3Binary,
    nValues: usize,
) -> fmi3Status {
    const F: &str = "fmi3SetBinary";
    call(instance, F, |inst| {
        let vr = slice(valueReferences, nValueReferences);
        let ok = slice(values, nValues).is_some() && slice(valueSizes, nValues).is_some();
        no_variables_of_type(
            inst,
            F,
            "Binary",
            true,
            vr,
            ok,
            Some((nValueReferences, nValues)),
        )
    })
}

/// fmi3GetClock: no clocks.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetClock(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Clock,
) -> fmi3Status {
    const F: &str = "fmi3GetClock";
    call(instance, F, |inst| {
        let vr = slice(valueReferences, nValueReferences);
        let ok = slice_mut(values, nValueReferences).is_some();
        no_variables_of_type(inst, F, "Clock", false, vr, ok, None)
    })
}

/// fmi3SetClock: no clocks.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetClock(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Clock,
) -> fmi3Status {
    const F: &str = "fmi3SetClock";
    call(instance, F, |inst| {
        let vr = slice(valueReferences, nValueReferences);
        let ok = slice(values, nValueReferences).is_some();
        no_variables_of_type(inst, F, "Clock", true, vr, ok, None)
    })
}

// ---------------------------------------------------------------------------- FMU state

/// fmi3GetFMUState: saves the complete instance state (a new state if `*FMUState` is NULL,
/// otherwise overwrites the given one).
#[no_mangle]
pub unsafe extern "C" fn fmi3GetFMUState(
    instance: fmi3Instance,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    const F: &str = "fmi3GetFMUState";
    call(instance, F, |inst| {
        if FMUState.is_null() || !FMUState.is_aligned() {
            return null_arg(inst, F, "FMUState");
        }
        if let Err(s) = inst.check(F, allowed::FMU_STATE) {
            return s;
        }
        let saved = inst.save();
        let current = unsafe { *FMUState };
        if current.is_null() {
            unsafe { *FMUState = Box::into_raw(Box::new(FmuState::new(saved))) as fmi3FMUState };
        } else {
            let Some(s) = (unsafe { live_state(current) }) else {
                inst.logger.error(format_args!(
                    "{F}: *FMUState is not an FMU state of this FMU"
                ));
                return Status::Error;
            };
            s.saved = saved;
            s.bytes = None;
        }
        Status::Ok
    })
}

/// fmi3SetFMUState: restores a state saved by this FMU (any instance or, after
/// deserialisation, any process).
#[no_mangle]
pub unsafe extern "C" fn fmi3SetFMUState(
    instance: fmi3Instance,
    FMUState: fmi3FMUState,
) -> fmi3Status {
    const F: &str = "fmi3SetFMUState";
    call(instance, F, |inst| {
        if let Err(s) = inst.check(F, allowed::FMU_STATE) {
            return s;
        }
        let Some(s) = (unsafe { live_state(FMUState) }) else {
            inst.logger.error(format_args!(
                "{F}: FMUState is NULL or not an FMU state of this FMU"
            ));
            return Status::Error;
        };
        match inst.restore(F, &s.saved) {
            Ok(()) => Status::Ok,
            Err(st) => st,
        }
    })
}

/// fmi3FreeFMUState: frees `*FMUState` and sets it to NULL (a NULL `*FMUState` is a no-op).
#[no_mangle]
pub unsafe extern "C" fn fmi3FreeFMUState(
    instance: fmi3Instance,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    const F: &str = "fmi3FreeFMUState";
    call(instance, F, |inst| {
        if FMUState.is_null() || !FMUState.is_aligned() {
            return null_arg(inst, F, "FMUState");
        }
        if let Err(s) = inst.check(F, allowed::FMU_STATE) {
            return s;
        }
        let current = unsafe { *FMUState };
        if current.is_null() {
            return Status::Ok;
        }
        let Some(s) = (unsafe { live_state(current) }) else {
            inst.logger.error(format_args!(
                "{F}: *FMUState is not an FMU state of this FMU"
            ));
            return Status::Error;
        };
        s.magic = 0;
        drop(unsafe { Box::from_raw(s as *mut FmuState) });
        unsafe { *FMUState = ptr::null_mut() };
        Status::Ok
    })
}

/// fmi3SerializedFMUStateSize: the size of the serialised form (see [`crate::fmu_core::fmu_state`]).
#[no_mangle]
pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
    instance: fmi3Instance,
    FMUState: fmi3FMUState,
    size: *mut usize,
) -> fmi3Status {
    const F: &str = "fmi3SerializedFMUStateSize";
    call(instance, F, |inst| {
        if size.is_null() || !size.is_aligned() {
            return null_arg(inst, F, "size");
        }
        if let Err(s) = inst.check(F, allowed::FMU_STATE) {
            return s;
        }
        let Some(s) = (unsafe { live_state(FMUState) }) else {
            inst.logger.error(format_args!(
                "{F}: FMUState is NULL or not an FMU state of this FMU"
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

/// fmi3SerializeFMUState: writes the serialised form into `serializedState` (`size` bytes,
/// at least fmi3SerializedFMUStateSize).
#[no_mangle]
pub unsafe extern "C" fn fmi3SerializeFMUState(
    instance: fmi3Instance,
    FMUState: fmi3FMUState,
    serializedState: *mut fmi3Byte,
    size: usize,
) -> fmi3Status {
    const F: &str = "fmi3SerializeFMUState";
    call(instance, F, |inst| {
        if let Err(s) = inst.check(F, allowed::FMU_STATE) {
            return s;
        }
        let Some(s) = (unsafe { live_state(FMUState) }) else {
            inst.logger.error(format_args!(
                "{F}: FMUState is NULL or not an FMU state of this FMU"
            ));
            return Status::Error;
        };
        let Some(out) = (unsafe { slice_mut(serializedState, size) }) else {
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

/// fmi3DeserializeFMUState: parses a serialised state into a new FMU state.
#[no_mangle]
pub unsafe extern "C" fn fmi3DeserializeFMUState(
    instance: fmi3Instance,
    serializedState: *const fmi3Byte,
    size: usize,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    const F: &str = "fmi3DeserializeFMUState";
    call(instance, F, |inst| {
        if FMUState.is_null() || !FMUState.is_aligned() {
            return null_arg(inst, F, "FMUState");
        }
        if let Err(s) = inst.check(F, allowed::FMU_STATE) {
            return s;
        }
        let Some(bytes) = (unsafe { slice(serializedState, size) }) else {
            return null_arg(inst, F, "serializedState");
        };
        // the derived deserialiser keeps several copies of the large parts of the state on the
        // stack: parsed on the helper thread when this one has little stack left, boxed there
        let parsed = stack::with_stack(stack::BUILD, || {
            fmu_state::deserialize(bytes).map(|s| Box::new(FmuState::new(s)))
        });
        match parsed {
            Ok(saved) if saved.saved.guid == variables::guid_of(inst.kind()) => {
                unsafe { *FMUState = Box::into_raw(saved) as fmi3FMUState };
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

// ---------------------------------------------------------------------------- Co-Simulation

/// fmi3GetOutputDerivatives: order 1 of the outputs whose derivative is an output
/// (maxOutputDerivativeOrder = 1).
#[no_mangle]
pub unsafe extern "C" fn fmi3GetOutputDerivatives(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    orders: *const fmi3Int32,
    values: *mut fmi3Float64,
    nValues: usize,
) -> fmi3Status {
    const F: &str = "fmi3GetOutputDerivatives";
    call(instance, F, |inst| {
        let (Some(vr), Some(order)) = (
            slice(valueReferences, nValueReferences),
            slice(orders, nValueReferences),
        ) else {
            return null_arg(inst, F, "valueReferences or orders");
        };
        if let Err(s) = check_n(inst, F, nValueReferences, nValues) {
            return s;
        }
        let Some(out) = slice_mut(values, nValues) else {
            return null_arg(inst, F, "values");
        };
        if vr.contains(&VR_TIME) {
            return fail(
                inst,
                F,
                format_args!("time (value reference 0) is not an output"),
            );
        }
        inst.get_real_output_derivatives(F, vr, order, out)
    })
}

/// fmi3DoStep: advances from `currentCommunicationPoint` (which must be the FMU's time) by
/// `communicationStepSize` > 0 [s] (variable sizes allowed), locating the air-brake mode
/// switches inside the step; `eventHandlingNeeded` and `terminateSimulation` are false,
/// `lastSuccessfulTime` [s] the FMU's time after the call. A step longer than the bound on
/// one step's cost is refused (fmi3Error, nothing computed); a step whose integrator steps
/// reach their bound ends at a kinematic node before its end: `earlyReturn` true with
/// fmi3OK when the instance was created with `earlyReturnAllowed`, fmi3Discard otherwise,
/// `lastSuccessfulTime` the time reached in both cases.
#[no_mangle]
pub unsafe extern "C" fn fmi3DoStep(
    instance: fmi3Instance,
    currentCommunicationPoint: fmi3Float64,
    communicationStepSize: fmi3Float64,
    _noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
    eventHandlingNeeded: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
    earlyReturn: *mut fmi3Boolean,
    lastSuccessfulTime: *mut fmi3Float64,
) -> fmi3Status {
    const F: &str = "fmi3DoStep";
    call(instance, F, |inst| {
        for (p, what) in [
            (eventHandlingNeeded, "eventHandlingNeeded"),
            (terminateSimulation, "terminateSimulation"),
            (earlyReturn, "earlyReturn"),
        ] {
            if p.is_null() {
                return null_arg(inst, F, what);
            }
        }
        if lastSuccessfulTime.is_null() || !lastSuccessfulTime.is_aligned() {
            return null_arg(inst, F, "lastSuccessfulTime");
        }
        let s = inst.do_step(F, currentCommunicationPoint, communicationStepSize);
        // SAFETY: the four out-pointers were checked non-NULL (and aligned) above.
        unsafe {
            *eventHandlingNeeded = fmi3False;
            *terminateSimulation = fmi3False;
            *earlyReturn = if inst.returned_early() {
                fmi3True
            } else {
                fmi3False
            };
            *lastSuccessfulTime = inst.time();
        }
        s
    })
}

/// fmi3EnterStepMode: only from Event Mode, which this FMU does not have.
#[no_mangle]
pub unsafe extern "C" fn fmi3EnterStepMode(instance: fmi3Instance) -> fmi3Status {
    const F: &str = "fmi3EnterStepMode";
    call(instance, F, |inst| {
        let state = inst.state_name();
        fail(
            inst,
            F,
            format_args!(
                "not allowed in state {state}: there is no Event Mode to leave (hasEventMode=\"false\"); fmi3ExitInitializationMode enters Step Mode"
            ),
        )
    })
}

// ---------------------------------------------------------------------------- not provided

/// The body of a function of a capability this FMU does not declare.
unsafe fn unsupported(instance: fmi3Instance, func: &str, why: &str) -> fmi3Status {
    call(instance, func, |inst| {
        fail(
            inst,
            func,
            format_args!("not supported by this FMU ({why})"),
        )
    })
}

const NO_EVENTS: &str = "hasEventMode=\"false\": the air-brake mode switches are internal events located inside fmi3DoStep";
const NO_CLOCKS: &str = "the FMU has no clocks";
const CS_ONLY: &str = "Co-Simulation only, no Model Exchange";

/// fmi3EnterEventMode: no Event Mode.
#[no_mangle]
pub unsafe extern "C" fn fmi3EnterEventMode(instance: fmi3Instance) -> fmi3Status {
    unsupported(instance, "fmi3EnterEventMode", NO_EVENTS)
}

/// fmi3UpdateDiscreteStates: no Event Mode.
#[no_mangle]
pub unsafe extern "C" fn fmi3UpdateDiscreteStates(
    instance: fmi3Instance,
    _discreteStatesNeedUpdate: *mut fmi3Boolean,
    _terminateSimulation: *mut fmi3Boolean,
    _nominalsOfContinuousStatesChanged: *mut fmi3Boolean,
    _valuesOfContinuousStatesChanged: *mut fmi3Boolean,
    _nextEventTimeDefined: *mut fmi3Boolean,
    _nextEventTime: *mut fmi3Float64,
) -> fmi3Status {
    unsupported(instance, "fmi3UpdateDiscreteStates", NO_EVENTS)
}

/// fmi3EvaluateDiscreteStates: not provided (providesEvaluateDiscreteStates="false").
#[no_mangle]
pub unsafe extern "C" fn fmi3EvaluateDiscreteStates(instance: fmi3Instance) -> fmi3Status {
    unsupported(
        instance,
        "fmi3EvaluateDiscreteStates",
        "providesEvaluateDiscreteStates=\"false\"",
    )
}

/// fmi3EnterConfigurationMode: no structural parameters.
#[no_mangle]
pub unsafe extern "C" fn fmi3EnterConfigurationMode(instance: fmi3Instance) -> fmi3Status {
    unsupported(
        instance,
        "fmi3EnterConfigurationMode",
        "the FMU has no structural parameters",
    )
}

/// fmi3ExitConfigurationMode: no structural parameters.
#[no_mangle]
pub unsafe extern "C" fn fmi3ExitConfigurationMode(instance: fmi3Instance) -> fmi3Status {
    unsupported(
        instance,
        "fmi3ExitConfigurationMode",
        "the FMU has no structural parameters",
    )
}

/// fmi3GetNumberOfVariableDependencies: not provided (the ModelStructure states them).
#[no_mangle]
pub unsafe extern "C" fn fmi3GetNumberOfVariableDependencies(
    instance: fmi3Instance,
    _valueReference: fmi3ValueReference,
    _nDependencies: *mut usize,
) -> fmi3Status {
    unsupported(
        instance,
        "fmi3GetNumberOfVariableDependencies",
        "providesPerElementDependencies=\"false\"; see the ModelStructure",
    )
}

/// fmi3GetVariableDependencies: not provided.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetVariableDependencies(
    instance: fmi3Instance,
    _dependent: fmi3ValueReference,
    _elementIndicesOfDependent: *mut usize,
    _independents: *mut fmi3ValueReference,
    _elementIndicesOfIndependents: *mut usize,
    _dependencyKinds: *mut fmi3DependencyKind,
    _nDependencies: usize,
) -> fmi3Status {
    unsupported(
        instance,
        "fmi3GetVariableDependencies",
        "providesPerElementDependencies=\"false\"; see the ModelStructure",
    )
}

/// fmi3GetDirectionalDerivative: not provided (providesDirectionalDerivatives="false").
#[no_mangle]
pub unsafe extern "C" fn fmi3GetDirectionalDerivative(
    instance: fmi3Instance,
    _unknowns: *const fmi3ValueReference,
    _nUnknowns: usize,
    _knowns: *const fmi3ValueReference,
    _nKnowns: usize,
    _seed: *const fmi3Float64,
    _nSeed: usize,
    _sensitivity: *mut fmi3Float64,
    _nSensitivity: usize,
) -> fmi3Status {
    unsupported(
        instance,
        "fmi3GetDirectionalDerivative",
        "providesDirectionalDerivatives=\"false\"",
    )
}

/// fmi3GetAdjointDerivative: not provided (providesAdjointDerivatives="false").
#[no_mangle]
pub unsafe extern "C" fn fmi3GetAdjointDerivative(
    instance: fmi3Instance,
    _unknowns: *const fmi3ValueReference,
    _nUnknowns: usize,
    _knowns: *const fmi3ValueReference,
    _nKnowns: usize,
    _seed: *const fmi3Float64,
    _nSeed: usize,
    _sensitivity: *mut fmi3Float64,
    _nSensitivity: usize,
) -> fmi3Status {
    unsupported(
        instance,
        "fmi3GetAdjointDerivative",
        "providesAdjointDerivatives=\"false\"",
    )
}

/// fmi3GetIntervalDecimal: no clocks.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetIntervalDecimal(
    instance: fmi3Instance,
    _valueReferences: *const fmi3ValueReference,
    _nValueReferences: usize,
    _intervals: *mut fmi3Float64,
    _qualifiers: *mut fmi3IntervalQualifier,
) -> fmi3Status {
    unsupported(instance, "fmi3GetIntervalDecimal", NO_CLOCKS)
}

/// fmi3GetIntervalFraction: no clocks.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetIntervalFraction(
    instance: fmi3Instance,
    _valueReferences: *const fmi3ValueReference,
    _nValueReferences: usize,
    _counters: *mut fmi3UInt64,
    _resolutions: *mut fmi3UInt64,
    _qualifiers: *mut fmi3IntervalQualifier,
) -> fmi3Status {
    unsupported(instance, "fmi3GetIntervalFraction", NO_CLOCKS)
}

/// fmi3GetShiftDecimal: no clocks.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetShiftDecimal(
    instance: fmi3Instance,
    _valueReferences: *const fmi3ValueReference,
    _nValueReferences: usize,
    _shifts: *mut fmi3Float64,
) -> fmi3Status {
    unsupported(instance, "fmi3GetShiftDecimal", NO_CLOCKS)
}

/// fmi3GetShiftFraction: no clocks.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetShiftFraction(
    instance: fmi3Instance,
    _valueReferences: *const fmi3ValueReference,
    _nValueReferences: usize,
    _counters: *mut fmi3UInt64,
    _resolutions: *mut fmi3UInt64,
) -> fmi3Status {
    unsupported(instance, "fmi3GetShiftFraction", NO_CLOCKS)
}

/// fmi3SetIntervalDecimal: no clocks.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetIntervalDecimal(
    instance: fmi3Instance,
    _valueReferences: *const fmi3ValueReference,
    _nValueReferences: usize,
    _intervals: *const fmi3Float64,
) -> fmi3Status {
    unsupported(instance, "fmi3SetIntervalDecimal", NO_CLOCKS)
}

/// fmi3SetIntervalFraction: no clocks.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetIntervalFraction(
    instance: fmi3Instance,
    _valueReferences: *const fmi3ValueReference,
    _nValueReferences: usize,
    _counters: *const fmi3UInt64,
    _resolutions: *const fmi3UInt64,
) -> fmi3Status {
    unsupported(instance, "fmi3SetIntervalFraction", NO_CLOCKS)
}

/// fmi3SetShiftDecimal: no clocks.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetShiftDecimal(
    instance: fmi3Instance,
    _valueReferences: *const fmi3ValueReference,
    _nValueReferences: usize,
    _shifts: *const fmi3Float64,
) -> fmi3Status {
    unsupported(instance, "fmi3SetShiftDecimal", NO_CLOCKS)
}

/// fmi3SetShiftFraction: no clocks.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetShiftFraction(
    instance: fmi3Instance,
    _valueReferences: *const fmi3ValueReference,
    _nValueReferences: usize,
    _counters: *const fmi3UInt64,
    _resolutions: *const fmi3UInt64,
) -> fmi3Status {
    unsupported(instance, "fmi3SetShiftFraction", NO_CLOCKS)
}

/// fmi3ActivateModelPartition: no Scheduled Execution.
#[no_mangle]
pub unsafe extern "C" fn fmi3ActivateModelPartition(
    instance: fmi3Instance,
    _clockReference: fmi3ValueReference,
    _activationTime: fmi3Float64,
) -> fmi3Status {
    unsupported(
        instance,
        "fmi3ActivateModelPartition",
        "Co-Simulation only, no Scheduled Execution",
    )
}

/// fmi3EnterContinuousTimeMode: Model Exchange only.
#[no_mangle]
pub unsafe extern "C" fn fmi3EnterContinuousTimeMode(instance: fmi3Instance) -> fmi3Status {
    unsupported(instance, "fmi3EnterContinuousTimeMode", CS_ONLY)
}

/// fmi3CompletedIntegratorStep: Model Exchange only.
#[no_mangle]
pub unsafe extern "C" fn fmi3CompletedIntegratorStep(
    instance: fmi3Instance,
    _noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
    _enterEventMode: *mut fmi3Boolean,
    _terminateSimulation: *mut fmi3Boolean,
) -> fmi3Status {
    unsupported(instance, "fmi3CompletedIntegratorStep", CS_ONLY)
}

/// fmi3SetTime: Model Exchange only.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetTime(instance: fmi3Instance, _time: fmi3Float64) -> fmi3Status {
    unsupported(instance, "fmi3SetTime", CS_ONLY)
}

/// fmi3SetContinuousStates: Model Exchange only.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetContinuousStates(
    instance: fmi3Instance,
    _continuousStates: *const fmi3Float64,
    _nContinuousStates: usize,
) -> fmi3Status {
    unsupported(instance, "fmi3SetContinuousStates", CS_ONLY)
}

/// fmi3GetContinuousStateDerivatives: Model Exchange only.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetContinuousStateDerivatives(
    instance: fmi3Instance,
    _derivatives: *mut fmi3Float64,
    _nContinuousStates: usize,
) -> fmi3Status {
    unsupported(instance, "fmi3GetContinuousStateDerivatives", CS_ONLY)
}

/// fmi3GetEventIndicators: Model Exchange only.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetEventIndicators(
    instance: fmi3Instance,
    _eventIndicators: *mut fmi3Float64,
    _nEventIndicators: usize,
) -> fmi3Status {
    unsupported(instance, "fmi3GetEventIndicators", CS_ONLY)
}

/// fmi3GetContinuousStates: Model Exchange only.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetContinuousStates(
    instance: fmi3Instance,
    _continuousStates: *mut fmi3Float64,
    _nContinuousStates: usize,
) -> fmi3Status {
    unsupported(instance, "fmi3GetContinuousStates", CS_ONLY)
}

/// fmi3GetNominalsOfContinuousStates: Model Exchange only.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetNominalsOfContinuousStates(
    instance: fmi3Instance,
    _nominals: *mut fmi3Float64,
    _nContinuousStates: usize,
) -> fmi3Status {
    unsupported(instance, "fmi3GetNominalsOfContinuousStates", CS_ONLY)
}

/// fmi3GetNumberOfEventIndicators: Model Exchange only.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetNumberOfEventIndicators(
    instance: fmi3Instance,
    _nEventIndicators: *mut usize,
) -> fmi3Status {
    unsupported(instance, "fmi3GetNumberOfEventIndicators", CS_ONLY)
}

/// fmi3GetNumberOfContinuousStates: Model Exchange only.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetNumberOfContinuousStates(
    instance: fmi3Instance,
    _nContinuousStates: *mut usize,
) -> fmi3Status {
    unsupported(instance, "fmi3GetNumberOfContinuousStates", CS_ONLY)
}

// the core's status codes are the FMI 3.0 ones (checked at compile time)
const _: () = assert!(
    Status::Ok as fmi3Status == fmi3OK
        && Status::Warning as fmi3Status == fmi3Warning
        && Status::Discard as fmi3Status == fmi3Discard
        && Status::Error as fmi3Status == fmi3Error
        && Status::Fatal as fmi3Status == fmi3Fatal
);
