//! One FMU instance: the state machine ([`super::machine`]), the logger, parameters and
//! inputs, and the [`Engine`] it drives (the monolith's or the paddler side's
//! [`crate::Simulation`], or the ergometer side). Everything here is safe Rust on plain
//! slices; the pointer handling lives in the FMI layers. Each function takes the name of the
//! calling C function (`func`), which starts its log lines; the statuses below are the
//! neutral [`Status`] (what FMI 2.0 calls fmi2Error is [`Status::Error`], and so on).
//!
//! The paddler side's inverse-dynamics outputs depend directly on its coupling inputs: the
//! coupling inputs set at a communication point are passed to the simulation before outputs
//! are read (and before the step), so that the outputs use them.
//!
//! Decisions (the FMI 2.0 and FMI 3.0 functions of the same name behave the same):
//! - A *usage* error (illegal call for the state, unknown value reference, wrong type,
//!   non-finite value, refused parameter, step past the stop time, mismatching communication
//!   point) returns Error with a log line and changes nothing: the state is unchanged and
//!   the instance keeps working.
//! - A *physics* failure inside DoStep (a [`crate::SimError`] from `Simulation::step`)
//!   returns Error and moves the instance to the Error state; from there the master may
//!   read values, restore a saved FMU state (SetFMUState), reset or free the instance.
//! - Warnings of a step (unreachable task, IK branch jump, rope slack, seat lift, rail travel)
//!   are logged with status Warning under `logStatusWarning`, but DoStep returns OK: the step
//!   was computed, and the outputs (`diagnostics.*`) carry the condition.
//! - ExitInitializationMode with an invalid parameter set returns Error naming the
//!   parameter and stays in InitializationMode, so that the master can correct it. In Model
//!   Exchange so do compliant ropes and the External task source (not supported there).
//! - Model Exchange (FMI 2.0 only): a physics failure of fmi2GetDerivatives,
//!   fmi2GetEventIndicators, fmi2CompletedIntegratorStep or fmi2NewDiscreteStates moves the
//!   instance to the Error state, as a failed step does; outputs are evaluated when read after
//!   the time, the states or the mode changed, and their warnings are logged then. Parameters
//!   cannot be set after initialisation (inputs can, and are unused: the Fourier and Table
//!   sources ignore them).

use std::ffi::{CStr, CString};
use std::fmt;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use serde::{Deserialize, Serialize};

mod model_exchange;
mod saved;
mod stepping;
mod values;

use super::logger::{Category, Logger};
use super::machine::{allowed, State, INSTANCE_MAGIC};
use super::{Flag, Status};
use crate::coupling::{CouplingInputs, Engine, EngineSnapshot, ModelKind};
use crate::error::SimError;
use crate::ffi::stack::{self, with_stack};
use crate::inverse_kinematics::task_table::{TaskTable, FILE_PARAMETER};
use crate::outputs::Outputs;
use crate::params::{Params, TaskSource};
use crate::simulation::{
    Simulation, TaskInputs, ME_NOMINALS, ME_NX, WARN_CONTACT_SINGULAR, WARN_CYCLE_BRANCH,
    WARN_CYCLE_FALLBACK, WARN_IK_ARTEFACT, WARN_IK_JUMP, WARN_LEARNED_CYCLE, WARN_RAIL,
    WARN_ROPE_SLACK, WARN_SEAT_LIFT, WARN_TASK_UNREACHABLE,
};
use crate::variables::{self, Access, Causality, VarType, Variability};

/// Everything of an instance that an FMU state saves (and the serialised payload).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SavedState {
    /// GUID of the FMU that saved it (a state of another model version is refused).
    pub guid: String,
    /// State-machine state.
    pub state: State,
    /// Parameters in force.
    pub params: Params,
    /// Task inputs and derivatives set for the coming step.
    pub inputs: TaskInputs,
    /// Start time [s] (fmi2SetupExperiment).
    pub start_time: f64,
    /// Stop time [s], when defined.
    pub stop_time: Option<f64>,
    /// Tolerance of fmi2SetupExperiment, when defined.
    pub tolerance: Option<f64>,
    /// Current communication point [s].
    pub time: f64,
    /// Time of the last successful step [s].
    pub last_successful_time: f64,
    /// Status of the last fmi2DoStep.
    pub last_step_status: i32,
    /// The simulation, once initialised.
    pub simulation: Option<EngineSnapshot>,
    /// Coupling inputs and derivatives set for the coming step (split FMUs).
    #[serde(default)]
    pub signals: CouplingInputs,
    /// `task.file` (the table itself is in the simulation's snapshot).
    #[serde(default)]
    pub task_file: String,
    /// Whether the instance was instantiated for Model Exchange (a state of the other
    /// interface is refused).
    #[serde(default)]
    pub model_exchange: bool,
}

/// One FMU instance. `#[repr(C)]` with the tag first, so that checking a pointer from the
/// host reads only its first 8 bytes; the simulations are boxed, so the instance is small
/// (a few kB) and no call moves a simulation by value.
#[repr(C)]
pub struct Instance {
    /// [`INSTANCE_MAGIC`] while alive (first field: see [`Instance`]).
    pub magic: u64,
    /// Logger.
    pub logger: Logger,
    /// Which model of the library this instance runs (chosen by the GUID).
    kind: ModelKind,
    state: State,
    resource_defaults: Params,
    /// The FMU's resources directory (from fmuResourceLocation), when it is a local file URI.
    resource_dir: Option<PathBuf>,
    /// `task.file`, NUL-terminated for fmi2GetString.
    task_file: CString,
    params: Params,
    inputs: TaskInputs,
    /// Coupling inputs (split FMUs).
    signals: CouplingInputs,
    /// Coupling inputs set since the simulation last received them: the paddler side's
    /// outputs depend on them directly, so they are passed on before outputs are read.
    signals_pending: bool,
    start_time: f64,
    stop_time: Option<f64>,
    tolerance: Option<f64>,
    time: f64,
    last_successful_time: f64,
    last_step_status: Status,
    sim: Option<Box<Engine>>,
    /// Simulation built on demand in InitializationMode to answer output requests; dropped
    /// whenever a parameter, an input or the start time changes.
    provisional: Option<Box<Engine>>,
    /// Every Real output of the simulation in force, copied once per change of its outputs.
    flat: FlatOutputs,
    /// Instantiated for Model Exchange (fmi2ModelExchange) rather than Co-Simulation.
    model_exchange: bool,
    /// The importer lets a step return early (FMI 3.0's earlyReturnAllowed): a step that
    /// reaches the bound on its work returns Ok at the time it reached instead of Discard.
    early_return_allowed: bool,
    /// The last step returned early (FMI 3.0's earlyReturn).
    returned_early: bool,
    /// Model Exchange: the outputs do not belong to the current (t, x, mode) (a time, state
    /// or mode changed since they were evaluated).
    me_stale: bool,
}

/// The Real outputs as one array, filled once for each generation of the outputs (a step, a
/// restore) and copied from by `fmi2GetReal`.
#[derive(Debug, Clone)]
struct FlatOutputs {
    /// The model whose table the slots follow.
    kind: ModelKind,
    /// Output values, in table order of the Real outputs.
    values: Vec<f64>,
    /// For each table position, the slot of its value in `values` (`u32::MAX`: not a Real
    /// output).
    slot: Vec<u32>,
    /// Generation of the outputs `values` holds (0: none).
    generation: u64,
}

impl FlatOutputs {
    fn new(kind: ModelKind) -> Self {
        let table = variables::table_of(kind);
        let mut slot = vec![u32::MAX; table.len()];
        let mut n = 0u32;
        for (i, v) in table.iter().enumerate() {
            if matches!(v.access, Access::OutReal(_)) {
                slot[i] = n;
                n += 1;
            }
        }
        Self {
            kind,
            values: vec![0.0; n as usize],
            slot,
            generation: 0,
        }
    }

    /// Copies the outputs of `sim` unless they are already those held.
    fn refresh(&mut self, sim: &Engine) {
        if self.generation == sim.outputs_generation() && self.generation != 0 {
            return;
        }
        let o = sim.outputs();
        let mut k = 0;
        for v in variables::table_of(self.kind) {
            if let Access::OutReal(g) = v.access {
                self.values[k] = g(o, v.index);
                k += 1;
            }
        }
        self.generation = sim.outputs_generation();
    }

    /// The value of the Real output at table position `pos`, when outputs are held.
    fn at(&self, pos: usize) -> Option<f64> {
        if self.generation == 0 {
            return None;
        }
        let k = *self.slot.get(pos)?;
        self.values.get(k as usize).copied()
    }
}

/// Short form of `Err(Status::Error)` after a logged error.
type Res<T> = Result<T, Status>;

fn status_of<T>(r: Res<T>) -> Status {
    match r {
        Ok(_) => Status::Ok,
        Err(s) => s,
    }
}

fn mode_name(m: i32) -> &'static str {
    match m {
        0 => "free",
        1 => "right drives",
        2 => "left drives",
        3 => "shaft stopped",
        _ => "unknown",
    }
}

/// Builds a boxed simulation of model `kind` (on a helper thread if this thread's stack is
/// small), with the task table of the Table source.
fn build(
    kind: ModelKind,
    params: Params,
    t0: f64,
    inputs: &TaskInputs,
    signals: &CouplingInputs,
    table: Option<Arc<TaskTable>>,
) -> Result<Box<Engine>, SimError> {
    with_stack(stack::BUILD, || {
        Engine::new(kind, params, t0, inputs, signals, table).map(Box::new)
    })
}

/// The path named by `task.file`: as given when absolute, else below the resources directory.
pub fn resolve_task_file(file: &str, resource_dir: Option<&Path>) -> Result<PathBuf, SimError> {
    let err = |reason: String| SimError::InvalidParameter {
        name: FILE_PARAMETER.into(),
        reason,
    };
    if file.is_empty() {
        return Err(err(
            "no file given: task.source = 2 (Table) needs the path of a task table file".into(),
        ));
    }
    let path = Path::new(file);
    if path.is_absolute() {
        return Ok(path.to_path_buf());
    }
    match resource_dir {
        Some(dir) => Ok(dir.join(path)),
        None => Err(err(format!(
            "'{file}' is relative, and the FMU has no local resource location to resolve it \
             against: give an absolute path"
        ))),
    }
}

/// Text of an optional time or tolerance for a log line.
fn opt(v: Option<f64>, unit: &str) -> String {
    match v {
        Some(x) => format!("{x}{unit}"),
        None => "undefined".to_string(),
    }
}

impl Instance {
    /// A new instance in state Instantiated, with `defaults` as the parameter set that
    /// fmi2Reset returns to.
    pub fn new(logger: Logger, defaults: Params) -> Self {
        Self::of_kind(logger, defaults, ModelKind::Monolith, None)
    }

    /// A new instance of model `kind` (see [`Instance::new`]), with the resources directory
    /// that a relative `task.file` is resolved against.
    pub fn of_kind(
        logger: Logger,
        defaults: Params,
        kind: ModelKind,
        resource_dir: Option<PathBuf>,
    ) -> Self {
        Self {
            magic: INSTANCE_MAGIC,
            logger,
            kind,
            state: State::Instantiated,
            resource_defaults: defaults,
            resource_dir,
            task_file: CString::new(variables::DEFAULT_TASK_FILE).unwrap_or_default(),
            params: defaults,
            inputs: variables::default_inputs(),
            signals: variables::default_signals(kind),
            signals_pending: false,
            start_time: variables::DEFAULT_START_TIME,
            stop_time: None,
            tolerance: None,
            time: variables::DEFAULT_START_TIME,
            last_successful_time: variables::DEFAULT_START_TIME,
            last_step_status: Status::Ok,
            sim: None,
            provisional: None,
            flat: FlatOutputs::new(kind),
            model_exchange: false,
            early_return_allowed: false,
            returned_early: false,
            me_stale: false,
        }
    }

    /// Lets a step that reaches the bound on its work return early with Ok (FMI 3.0's
    /// earlyReturnAllowed) rather than with Discard.
    pub fn with_early_return(mut self, allowed: bool) -> Self {
        self.early_return_allowed = allowed;
        self
    }

    /// Whether the last step returned early, before its end time (FMI 3.0's earlyReturn);
    /// [`Instance::time`] is where it ended.
    pub fn returned_early(&self) -> bool {
        self.returned_early
    }

    /// The instance for Model Exchange (`true`) or Co-Simulation (`false`, the default).
    pub fn with_model_exchange(mut self, model_exchange: bool) -> Self {
        self.model_exchange = model_exchange;
        self
    }

    /// Whether the instance runs Model Exchange.
    pub fn is_model_exchange(&self) -> bool {
        self.model_exchange
    }

    /// Refuses a function of the other interface: `me` is whether `func` belongs to Model
    /// Exchange (otherwise to Co-Simulation).
    pub fn check_interface(&self, func: &str, me: bool) -> Res<()> {
        if me == self.model_exchange {
            return Ok(());
        }
        let (this, other) = if self.model_exchange {
            ("Model Exchange", "Co-Simulation")
        } else {
            ("Co-Simulation", "Model Exchange")
        };
        self.fail(
            func,
            format_args!("a {other} function, but the instance was instantiated for {this}"),
        )
    }

    /// Which model the instance runs.
    pub fn kind(&self) -> ModelKind {
        self.kind
    }

    /// Current state.
    pub fn state(&self) -> State {
        self.state
    }

    /// The current state's name in the standard of the instance's layer, for log lines.
    pub fn state_name(&self) -> &'static str {
        (self.logger.dialect.state_name)(self.state)
    }

    /// The FMU's time [s]: the current communication point (the start time before the first
    /// step).
    pub fn time(&self) -> f64 {
        self.time
    }

    /// Moves to Fatal after a caught panic and reports it.
    pub fn poison(&mut self, func: &str, msg: &str) {
        self.state = State::Fatal;
        self.logger.log(
            Status::Fatal,
            Category::Error,
            format_args!("{func}: internal error, the instance is unusable: {msg}"),
        );
    }

    /// Refuses a call that the state machine does not allow in the current state.
    pub fn check(&self, func: &str, allowed: u16) -> Res<()> {
        if self.state.bit() & allowed != 0 {
            Ok(())
        } else {
            self.logger.error(format_args!(
                "{func}: not allowed in state {}",
                self.state_name()
            ));
            Err(Status::Error)
        }
    }

    /// Logs a usage error of `func` and returns Status::Error.
    fn fail<T>(&self, func: &str, args: fmt::Arguments<'_>) -> Res<T> {
        self.logger.error(format_args!("{func}: {args}"));
        Err(Status::Error)
    }

    fn trace(&self, args: fmt::Arguments<'_>) {
        self.logger.log(Status::Ok, Category::All, args);
    }

    // ------------------------------------------------------------------ life cycle

    /// fmi2SetDebugLogging.
    pub fn set_debug_logging<'a>(
        &mut self,
        func: &str,
        on: bool,
        categories: impl Iterator<Item = Option<&'a str>>,
    ) -> Status {
        let r = self.check(func, allowed::SET_DEBUG_LOGGING).and_then(|_| {
            self.logger
                .set_debug_logging(on, categories)
                .or_else(|e| self.fail(func, format_args!("{e}")))
        });
        status_of(r)
    }

    /// fmi2SetupExperiment.
    pub fn setup_experiment(
        &mut self,
        func: &str,
        tolerance: Option<f64>,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Status {
        let r = (|| {
            self.check(func, allowed::SETUP_EXPERIMENT)?;
            if !start_time.is_finite() {
                return self.fail(func, format_args!("startTime {start_time} is not finite"));
            }
            if let Some(stop) = stop_time {
                if !(stop.is_finite() && stop >= start_time) {
                    return self.fail(
                        func,
                        format_args!(
                            "stopTime {stop} must be finite and >= startTime {start_time}"
                        ),
                    );
                }
            }
            let mut params = self.params;
            if let Some(tol) = tolerance {
                params.solver.tolerance = tol;
                if let Err(e) = params.validate() {
                    return self.fail(func, format_args!("tolerance {tol} refused: {e}"));
                }
            }
            self.params = params;
            self.tolerance = tolerance;
            self.start_time = start_time;
            self.stop_time = stop_time;
            self.time = start_time;
            self.last_successful_time = start_time;
            self.provisional = None;
            if self.logger.enabled(Status::Ok, Category::All) {
                self.trace(format_args!(
                    "{func}: tolerance {}, start {start_time} s, stop {}",
                    opt(tolerance, ""),
                    opt(stop_time, " s")
                ));
            }
            Ok(())
        })();
        status_of(r)
    }

    /// fmi2EnterInitializationMode.
    pub fn enter_initialization_mode(&mut self, func: &str) -> Status {
        let r = self.check(func, allowed::ENTER_INITIALIZATION_MODE);
        if r.is_ok() {
            self.state = State::InitializationMode;
        }
        status_of(r)
    }

    /// fmi2ExitInitializationMode: builds the simulation (or adopts the provisional one).
    pub fn exit_initialization_mode(&mut self, func: &str) -> Status {
        let mut warned = false;
        let r = (|| {
            self.check(func, allowed::EXIT_INITIALIZATION_MODE)?;
            let mut sim = match self.provisional.take() {
                Some(s) => s,
                None => match self.load_table().and_then(|t| {
                    build(
                        self.kind,
                        self.params,
                        self.start_time,
                        &self.inputs,
                        &self.signals,
                        t,
                    )
                }) {
                    Ok(s) => s,
                    Err(e) => return self.fail(func, format_args!("{e}")),
                },
            };
            // the coupling inputs must fit this side (the split FMUs: the masses); that they
            // do not is a warning here and an error of fmi2DoStep, so that a master that
            // cannot recover from a failed initialisation (libcosim 0.11 aborts the process)
            // reports it cleanly
            let (inputs, signals) = (self.inputs, self.signals);
            match with_stack(stack::STEP, || sim.set_inputs(&inputs, &signals)) {
                Ok(_) => {}
                Err(e @ SimError::Coupling { .. }) => {
                    self.logger.warning(format_args!(
                        "{func}: {e}; {} refuses to step until the inputs fit",
                        self.logger.dialect.do_step
                    ));
                    warned = true;
                }
                Err(e) => {
                    self.provisional = Some(sim);
                    return self.fail(func, format_args!("{e}"));
                }
            }
            if self.model_exchange {
                let r = match sim.simulation_mut() {
                    Some(s) => with_stack(stack::STEP, || s.me_start()),
                    None => Err(SimError::State(
                        "Model Exchange is provided by the monolith only".into(),
                    )),
                };
                if let Err(e) = r {
                    self.provisional = Some(sim);
                    return self.fail(func, format_args!("{e}"));
                }
                self.me_stale = false;
            }
            let pending = sim.take_pending_warnings();
            self.sim = Some(sim);
            self.signals_pending = false;
            self.time = self.start_time;
            if pending != 0 {
                self.log_warnings(pending);
                if let Some(why) = self
                    .sim
                    .as_mut()
                    .and_then(|s| s.simulation_mut())
                    .and_then(|s| s.cycle_failure())
                {
                    self.logger.warning(format_args!(
                        "{func}: the whole-cycle resolution failed: {why}"
                    ));
                }
            }
            self.last_successful_time = self.start_time;
            self.last_step_status = Status::Ok;
            self.clear_input_derivatives();
            self.state = if self.model_exchange {
                State::EventMode
            } else {
                State::StepComplete
            };
            Ok(())
        })();
        match r {
            Ok(()) if warned => Status::Warning,
            r => status_of(r),
        }
    }

    /// fmi2Terminate.
    pub fn terminate(&mut self, func: &str) -> Status {
        let r = self.check(func, allowed::TERMINATE);
        if r.is_ok() {
            self.state = State::Terminated;
        }
        status_of(r)
    }

    /// fmi2Reset: back to "just instantiated" (resource default parameters, default inputs,
    /// default experiment, logging settings of fmi2Instantiate).
    pub fn reset(&mut self, func: &str) -> Status {
        let r = self.check(func, allowed::RESET);
        if r.is_ok() {
            let defaults = self.resource_defaults;
            self.state = State::Instantiated;
            self.params = defaults;
            self.task_file = CString::new(variables::DEFAULT_TASK_FILE).unwrap_or_default();
            self.inputs = variables::default_inputs();
            self.signals = variables::default_signals(self.kind);
            self.signals_pending = false;
            self.start_time = variables::DEFAULT_START_TIME;
            self.stop_time = None;
            self.tolerance = None;
            self.time = variables::DEFAULT_START_TIME;
            self.last_successful_time = variables::DEFAULT_START_TIME;
            self.last_step_status = Status::Ok;
            self.sim = None;
            self.provisional = None;
            self.me_stale = false;
            self.logger.reset();
        }
        status_of(r)
    }
}
