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
//! Decisions (see also the module documentation of [`super`]):
//! - A *usage* error (illegal call for the state, unknown value reference, wrong type,
//!   non-finite value, refused parameter, step past the stop time, mismatching communication
//!   point) returns fmi2Error with a log line and changes nothing: the state is unchanged and
//!   the instance keeps working.
//! - A *physics* failure inside fmi2DoStep (a [`crate::SimError`] from `Simulation::step`)
//!   returns fmi2Error and moves the instance to the Error state; from there the master may
//!   read values, restore a saved FMU state (fmi2SetFMUstate), reset or free the instance.
//! - Warnings of a step (unreachable task, IK branch jump, rope slack, seat lift, rail travel)
//!   are logged with status fmi2Warning under `logStatusWarning`, but fmi2DoStep returns
//!   fmi2OK: the step was computed, and the outputs (`diagnostics.*`) carry the condition.
//! - fmi2ExitInitializationMode with an invalid parameter set returns fmi2Error naming the
//!   parameter and stays in InitializationMode, so that the master can correct it. In Model
//!   Exchange so do compliant ropes and the External task source (not supported there).
//! - Model Exchange: a physics failure of fmi2GetDerivatives, fmi2GetEventIndicators,
//!   fmi2CompletedIntegratorStep or fmi2NewDiscreteStates moves the instance to the Error
//!   state, as a failed step does; outputs are evaluated when read after the time, the states
//!   or the mode changed, and their warnings are logged then. Parameters cannot be set after
//!   initialisation (inputs can, and are unused: the Fourier and Table sources ignore them).

use std::ffi::{CStr, CString};
use std::fmt;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use serde::{Deserialize, Serialize};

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
    WARN_CYCLE_FALLBACK, WARN_IK_JUMP, WARN_RAIL, WARN_ROPE_SLACK, WARN_SEAT_LIFT,
    WARN_TASK_UNREACHABLE,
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
            me_stale: false,
        }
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

    // ------------------------------------------------------------------ values

    /// Outputs at the current time: in InitializationMode from a provisional simulation built
    /// on demand.
    fn outputs(&mut self, func: &str) -> Res<&Outputs> {
        self.prepare_outputs(func)?;
        self.current_outputs(func)
    }

    /// Builds the provisional simulation of InitializationMode if outputs are asked for, and
    /// passes coupling inputs set since the last step to a simulation whose outputs depend on
    /// them directly (the paddler side).
    fn prepare_outputs(&mut self, func: &str) -> Res<()> {
        if self.state == State::InitializationMode && self.provisional.is_none() {
            match self.load_table().and_then(|t| {
                build(
                    self.kind,
                    self.params,
                    self.start_time,
                    &self.inputs,
                    &self.signals,
                    t,
                )
            }) {
                Ok(s) => self.provisional = Some(s),
                Err(e) => return self.fail(func, format_args!("cannot compute the outputs: {e}")),
            }
        }
        if self.me_stale && self.state != State::InitializationMode {
            let Some(sim) = self.sim.as_mut().and_then(|s| s.simulation_mut()) else {
                return self.fail(func, format_args!("no simulation"));
            };
            match with_stack(stack::STEP, || sim.me_evaluate_outputs()) {
                Ok(info) => {
                    self.me_stale = false;
                    if info.warnings != 0 {
                        self.log_warnings(info.warnings);
                    }
                }
                Err(e) => return self.fail(func, format_args!("cannot compute the outputs: {e}")),
            }
        }
        if self.signals_pending && self.state != State::InitializationMode {
            if let Some(sim) = self.sim.as_mut().filter(|s| s.has_feedthrough()) {
                let (inputs, signals) = (self.inputs, self.signals);
                match with_stack(stack::STEP, || sim.set_inputs(&inputs, &signals)) {
                    Ok(info) => {
                        self.signals_pending = false;
                        if info.warnings != 0 {
                            self.log_warnings(info.warnings);
                        }
                    }
                    Err(e) => {
                        return self.fail(func, format_args!("cannot compute the outputs: {e}"))
                    }
                }
            }
        }
        Ok(())
    }

    /// The outputs in force (after [`Instance::prepare_outputs`]).
    fn current_outputs(&self, func: &str) -> Res<&Outputs> {
        self.current_simulation(func).map(|s| s.outputs())
    }

    /// The simulation whose outputs are in force (after [`Instance::prepare_outputs`]).
    fn current_simulation(&self, func: &str) -> Res<&Engine> {
        if let (State::InitializationMode, Some(p)) = (self.state, &self.provisional) {
            return Ok(p);
        }
        match &self.sim {
            Some(s) => Ok(s),
            None => self.fail(
                func,
                format_args!("no outputs available in state {}", self.state_name()),
            ),
        }
    }

    fn var(&self, func: &str, vr: u32, t: VarType) -> Res<&'static variables::Variable> {
        self.var_at(func, vr, t).map(|(_, v)| v)
    }

    /// The table position and the entry of value reference `vr`, which must be of type `t`.
    fn var_at(
        &self,
        func: &str,
        vr: u32,
        t: VarType,
    ) -> Res<(usize, &'static variables::Variable)> {
        let kind = self.kind;
        let found = variables::position_of(kind, vr).map(|i| (i, &variables::table_of(kind)[i]));
        match found {
            Some((i, v)) if v.var_type == t => Ok((i, v)),
            Some((_, v)) => self.fail(
                func,
                format_args!(
                    "value reference {vr} ({}) is of type {}, not {}",
                    v.name,
                    (self.logger.dialect.type_name)(v.var_type),
                    (self.logger.dialect.type_name)(t)
                ),
            ),
            None => self.fail(
                func,
                format_args!(
                    "unknown value reference {vr} for type {}",
                    (self.logger.dialect.type_name)(t)
                ),
            ),
        }
    }

    /// fmi2GetReal.
    pub fn get_real(&mut self, func: &str, vrs: &[u32], values: &mut [f64]) -> Status {
        let r = (|| {
            self.check(func, allowed::GET)?;
            // value references resolve in O(1); the Real outputs are copied into one array
            // once per change of the outputs (a step, a restore) and read from it
            let kind = self.kind;
            if (self.state == State::InitializationMode || self.signals_pending || self.me_stale)
                && vrs.iter().any(|vr| {
                    variables::lookup_of(kind, *vr)
                        .is_some_and(|v| matches!(v.access, Access::OutReal(_)))
                })
            {
                self.prepare_outputs(func)?;
            }
            {
                let Instance {
                    state,
                    provisional,
                    sim,
                    flat,
                    ..
                } = self;
                match (*state, provisional.as_deref(), sim.as_deref()) {
                    (State::InitializationMode, Some(p), _) => flat.refresh(p),
                    (_, _, Some(s)) => flat.refresh(s),
                    _ => flat.generation = 0,
                }
            }
            let this = &*self;
            for (vr, out) in vrs.iter().zip(values.iter_mut()) {
                let (pos, v) = this.var_at(func, *vr, VarType::Real)?;
                *out = match v.access {
                    Access::Input(i) => this.inputs.value[i],
                    Access::Signal(i) => this.signals.value[i],
                    Access::ParamReal(g, _) => g(&this.params, v.index),
                    Access::OutReal(_) => match this.flat.at(pos) {
                        Some(x) => x,
                        None => {
                            return this.fail(
                                func,
                                format_args!("no outputs available in state {}", this.state_name()),
                            )
                        }
                    },
                    _ => {
                        return this
                            .fail(func, format_args!("value reference {vr} is not readable"))
                    }
                };
            }
            Ok(())
        })();
        status_of(r)
    }

    /// fmi2GetInteger.
    pub fn get_integer(&mut self, func: &str, vrs: &[u32], values: &mut [i32]) -> Status {
        let r = (|| {
            self.check(func, allowed::GET)?;
            for (vr, out) in vrs.iter().zip(values.iter_mut()) {
                let v = self.var(func, *vr, VarType::Integer)?;
                *out = match v.access {
                    Access::ParamInteger(g, _) => g(&self.params, v.index),
                    Access::OutInteger(g) => g(self.outputs(func)?, v.index),
                    _ => {
                        return self
                            .fail(func, format_args!("value reference {vr} is not readable"))
                    }
                };
            }
            Ok(())
        })();
        status_of(r)
    }

    /// fmi2GetBoolean.
    pub fn get_boolean<B: Flag>(&mut self, func: &str, vrs: &[u32], values: &mut [B]) -> Status {
        let r = (|| {
            self.check(func, allowed::GET)?;
            for (vr, out) in vrs.iter().zip(values.iter_mut()) {
                let v = self.var(func, *vr, VarType::Boolean)?;
                let b = match v.access {
                    Access::ParamBoolean(g, _) => g(&self.params, v.index),
                    Access::OutBoolean(g) => g(self.outputs(func)?, v.index),
                    _ => {
                        return self
                            .fail(func, format_args!("value reference {vr} is not readable"))
                    }
                };
                *out = B::from_bool(b);
            }
            Ok(())
        })();
        status_of(r)
    }

    /// The table of the Table task source (`task.file`), read and checked now; `None` for
    /// the other sources.
    fn load_table(&self) -> Result<Option<Arc<TaskTable>>, SimError> {
        if self.params.task.source != TaskSource::Table {
            return Ok(None);
        }
        let file = self.task_file.to_str().unwrap_or_default();
        let path = resolve_task_file(file, self.resource_dir.as_deref())?;
        TaskTable::load(&path).map(|t| Some(Arc::new(t)))
    }

    /// `task.file` as set.
    pub fn task_file(&self) -> &str {
        self.task_file.to_str().unwrap_or_default()
    }

    /// fmi2GetString: `out[i]` receives a pointer to the value, valid until the string is set
    /// again or the instance is freed.
    pub fn get_string(
        &mut self,
        func: &str,
        vrs: &[u32],
        mut put: impl FnMut(usize, &CStr),
    ) -> Status {
        let r = (|| {
            self.check(func, allowed::GET)?;
            for (i, vr) in vrs.iter().enumerate() {
                let v = self.var(func, *vr, VarType::String)?;
                match v.access {
                    Access::ParamString => put(i, &self.task_file),
                    _ => {
                        return self
                            .fail(func, format_args!("value reference {vr} is not readable"))
                    }
                }
            }
            Ok(())
        })();
        status_of(r)
    }

    /// fmi2SetString: `task.file` (before initialisation). `values[i]` is `None` for a NULL or
    /// non-UTF-8 string, which is refused; all or nothing.
    pub fn set_string(&mut self, func: &str, vrs: &[u32], values: &[Option<&str>]) -> Status {
        let r = (|| {
            self.check(func, allowed::SET)?;
            let mut file = None;
            for (vr, x) in vrs.iter().zip(values) {
                let v = self.var(func, *vr, VarType::String)?;
                self.check_settable(func, v)?;
                let Some(x) = x else {
                    return self.fail(func, format_args!("{}: NULL or not UTF-8 refused", v.name));
                };
                match v.access {
                    Access::ParamString => file = Some(*x),
                    _ => return self.fail(func, format_args!("{} cannot be set", v.name)),
                }
            }
            if let Some(x) = file {
                let Ok(c) = CString::new(x) else {
                    return self.fail(func, format_args!("task.file contains a NUL character"));
                };
                if self.logger.enabled(Status::Ok, Category::All) {
                    self.trace(format_args!("{func}: task.file = \"{x}\""));
                }
                self.task_file = c;
                self.provisional = None;
            }
            Ok(())
        })();
        status_of(r)
    }

    /// Common part of the setters: checks causality and state for `v`.
    fn check_settable(&self, func: &str, v: &variables::Variable) -> Res<()> {
        match v.causality {
            Causality::Output => self.fail(
                func,
                format_args!("{} is an output and cannot be set", v.name),
            ),
            Causality::Parameter
                if matches!(self.state, State::EventMode | State::ContinuousTimeMode) =>
            {
                self.fail(
                    func,
                    format_args!(
                        "{} is a parameter and cannot be set after initialisation in Model Exchange (state {})",
                        v.name, self.state_name()
                    ),
                )
            }
            Causality::Parameter
                if self.state == State::StepComplete && v.variability != Variability::Tunable =>
            {
                self.fail(
                    func,
                    format_args!(
                        "{} is a fixed parameter and cannot be set after initialisation (state {})",
                        v.name, self.state_name()
                    ),
                )
            }
            _ => Ok(()),
        }
    }

    /// Validates and commits a candidate parameter and input set (all or nothing).
    fn commit(
        &mut self,
        func: &str,
        vrs: &[u32],
        params: Params,
        inputs: TaskInputs,
        signals: CouplingInputs,
        params_changed: bool,
    ) -> Res<()> {
        if params_changed {
            if let Some(sim) = self
                .sim
                .as_mut()
                .filter(|_| self.state == State::StepComplete)
            {
                if let Err(e) = with_stack(stack::STEP, || sim.set_params(params)) {
                    return self.fail(func, format_args!("{e}"));
                }
            } else if let Err(e) = params.validate() {
                // Refuse when the value just set is the one refused; an inconsistency between
                // two parameters that names another one is accepted for now (the master may be
                // about to set that one) and reported by fmi2ExitInitializationMode.
                let named_here = match &e {
                    SimError::InvalidParameter { name, .. } => vrs
                        .iter()
                        .filter_map(|vr| variables::lookup_of(self.kind, *vr))
                        .any(|v| v.name == *name),
                    _ => true,
                };
                if named_here {
                    return self.fail(func, format_args!("{e}"));
                }
            }
            self.params = params;
        }
        self.inputs = inputs;
        if signals != self.signals {
            self.signals = signals;
            self.signals_pending = true;
        }
        self.provisional = None;
        Ok(())
    }

    /// fmi2SetReal: parameters (before initialisation; tunable ones also at communication
    /// points) and inputs. Non-finite values are refused; all or nothing.
    pub fn set_real(&mut self, func: &str, vrs: &[u32], values: &[f64]) -> Status {
        let r = (|| {
            self.check(func, allowed::SET)?;
            let (mut params, mut inputs, mut signals, mut changed) =
                (self.params, self.inputs, self.signals, false);
            for (vr, x) in vrs.iter().zip(values) {
                let v = self.var(func, *vr, VarType::Real)?;
                self.check_settable(func, v)?;
                if !x.is_finite() {
                    return self.fail(func, format_args!("{} = {x} refused: not finite", v.name));
                }
                match v.access {
                    Access::Input(i) => inputs.value[i] = *x,
                    Access::Signal(i) => signals.value[i] = *x,
                    Access::ParamReal(_, s) => {
                        s(&mut params, v.index, *x);
                        changed = true;
                    }
                    _ => return self.fail(func, format_args!("{} cannot be set", v.name)),
                }
            }
            self.commit(func, vrs, params, inputs, signals, changed)
        })();
        status_of(r)
    }

    /// fmi2SetInteger.
    pub fn set_integer(&mut self, func: &str, vrs: &[u32], values: &[i32]) -> Status {
        let r = (|| {
            self.check(func, allowed::SET)?;
            let mut params = self.params;
            for (vr, x) in vrs.iter().zip(values) {
                let v = self.var(func, *vr, VarType::Integer)?;
                self.check_settable(func, v)?;
                match v.access {
                    Access::ParamInteger(_, s) => {
                        if let Err(reason) = s(&mut params, v.index, *x) {
                            return self
                                .fail(func, format_args!("{} = {x} refused: {reason}", v.name));
                        }
                    }
                    _ => return self.fail(func, format_args!("{} cannot be set", v.name)),
                }
            }
            let (inputs, signals) = (self.inputs, self.signals);
            self.commit(func, vrs, params, inputs, signals, !vrs.is_empty())
        })();
        status_of(r)
    }

    /// fmi2SetBoolean.
    pub fn set_boolean<B: Flag>(&mut self, func: &str, vrs: &[u32], values: &[B]) -> Status {
        let r = (|| {
            self.check(func, allowed::SET)?;
            let mut params = self.params;
            for (vr, x) in vrs.iter().zip(values) {
                let v = self.var(func, *vr, VarType::Boolean)?;
                self.check_settable(func, v)?;
                match v.access {
                    Access::ParamBoolean(_, s) => s(&mut params, v.index, x.is_true()),
                    _ => return self.fail(func, format_args!("{} cannot be set", v.name)),
                }
            }
            let (inputs, signals) = (self.inputs, self.signals);
            self.commit(func, vrs, params, inputs, signals, !vrs.is_empty())
        })();
        status_of(r)
    }

    /// fmi2SetRealInputDerivatives: derivatives of order 1 or 2 of the task inputs for the
    /// coming step (cleared after each fmi2DoStep).
    pub fn set_real_input_derivatives(
        &mut self,
        func: &str,
        vrs: &[u32],
        orders: &[i32],
        values: &[f64],
    ) -> Status {
        let r = (|| {
            self.check_interface(func, false)?;
            self.check(func, allowed::SET_INPUT_DERIVATIVES)?;
            let (mut inputs, mut signals) = (self.inputs, self.signals);
            for ((vr, order), x) in vrs.iter().zip(orders).zip(values) {
                let v = self.var(func, *vr, VarType::Real)?;
                let (d1, d2, has_d1, has_d2, i) = match v.access {
                    Access::Input(i) => (
                        &mut inputs.d1[..],
                        &mut inputs.d2[..],
                        &mut inputs.has_d1[..],
                        &mut inputs.has_d2[..],
                        i,
                    ),
                    Access::Signal(i) => (
                        &mut signals.d1[..],
                        &mut signals.d2[..],
                        &mut signals.has_d1[..],
                        &mut signals.has_d2[..],
                        i,
                    ),
                    _ => return self.fail(func, format_args!("{} is not an input", v.name)),
                };
                if !x.is_finite() {
                    return self.fail(
                        func,
                        format_args!(
                            "derivative of order {order} of {} = {x} refused: not finite",
                            v.name
                        ),
                    );
                }
                match order {
                    1 => {
                        d1[i] = *x;
                        has_d1[i] = true;
                    }
                    2 => {
                        d2[i] = *x;
                        has_d2[i] = true;
                    }
                    _ => {
                        return self.fail(
                            func,
                            format_args!(
                                "order {order} of {} refused: orders 1 and 2 are supported",
                                v.name
                            ),
                        )
                    }
                }
            }
            self.inputs = inputs;
            self.signals = signals;
            self.provisional = None;
            Ok(())
        })();
        status_of(r)
    }

    /// fmi2GetRealOutputDerivatives: order 1 of the outputs whose derivative is an output.
    pub fn get_real_output_derivatives(
        &mut self,
        func: &str,
        vrs: &[u32],
        orders: &[i32],
        values: &mut [f64],
    ) -> Status {
        let r = (|| {
            self.check_interface(func, false)?;
            self.check(func, allowed::GET_OUTPUT_DERIVATIVES)?;
            for ((vr, order), out) in vrs.iter().zip(orders).zip(values.iter_mut()) {
                let v = self.var(func, *vr, VarType::Real)?;
                if *order != 1 {
                    return self.fail(
                        func,
                        format_args!(
                            "order {order} of {} is not available (maxOutputDerivativeOrder = 1)",
                            v.name
                        ),
                    );
                }
                let kind = self.kind;
                let Some(d) = v
                    .derivative_vr
                    .and_then(|vr| variables::lookup_of(kind, vr))
                else {
                    return self.fail(
                        func,
                        format_args!("no time derivative is available for {}", v.name),
                    );
                };
                let Access::OutReal(g) = d.access else {
                    return self.fail(
                        func,
                        format_args!("no time derivative is available for {}", v.name),
                    );
                };
                *out = g(self.outputs(func)?, d.index);
            }
            Ok(())
        })();
        status_of(r)
    }

    // ------------------------------------------------------------------ stepping

    fn clear_input_derivatives(&mut self) {
        self.inputs.has_d1 = [false; 7];
        self.inputs.has_d2 = [false; 7];
        self.signals.clear_derivatives();
    }

    /// fmi2DoStep.
    pub fn do_step(&mut self, func: &str, t: f64, h: f64) -> Status {
        let r = (|| {
            self.check_interface(func, false)?;
            self.check(func, allowed::DO_STEP)?;
            if !(h.is_finite() && h > 0.0) {
                return self.fail(
                    func,
                    format_args!("communicationStepSize {h} must be finite and > 0"),
                );
            }
            let tol = 1e-9 * self.time.abs().max(1.0);
            let off = (t - self.time).abs();
            if off.is_nan() || off > tol {
                return self.fail(
                    func,
                    format_args!(
                        "currentCommunicationPoint {t} s does not match the FMU time {} s",
                        self.time
                    ),
                );
            }
            if let Some(stop) = self.stop_time {
                if t + h > stop + 1e-9 * stop.abs().max(1.0) {
                    return self.fail(
                        func,
                        format_args!("a step from {t} s by {h} s passes the stop time {stop} s"),
                    );
                }
            }
            self.trace(format_args!("{func}: t = {t} s, h = {h} s"));
            let Some(sim) = self.sim.as_mut() else {
                return self.fail(func, format_args!("no simulation"));
            };
            let (inputs, signals) = (self.inputs, self.signals);
            match with_stack(stack::STEP, || sim.set_inputs(&inputs, &signals)) {
                Ok(info) => {
                    self.signals_pending = false;
                    if info.warnings != 0 {
                        self.log_warnings(info.warnings);
                    }
                }
                Err(e) => return self.fail(func, format_args!("{e}")),
            }
            let Some(sim) = self.sim.as_mut() else {
                return self.fail(func, format_args!("no simulation"));
            };
            match with_stack(stack::STEP, || sim.step(h)) {
                Ok(info) => {
                    self.time = sim.time();
                    self.last_successful_time = self.time;
                    self.last_step_status = Status::Ok;
                    for s in &info.switches[..info.n_switches.min(info.switches.len())] {
                        self.logger.log(
                            Status::Ok,
                            Category::Events,
                            format_args!(
                                "t = {} s: air-brake mode {} ({}) -> {} ({})",
                                s.time,
                                s.from,
                                mode_name(s.from),
                                s.to,
                                mode_name(s.to)
                            ),
                        );
                    }
                    if info.switches_dropped > 0 {
                        self.logger.log(
                            Status::Ok,
                            Category::Events,
                            format_args!(
                                "{} more mode switches in the step to {} s",
                                info.switches_dropped, self.time
                            ),
                        );
                    }
                    if info.warnings != 0 {
                        self.log_warnings(info.warnings);
                    }
                    self.clear_input_derivatives();
                    Ok(())
                }
                Err(e) => {
                    self.last_step_status = Status::Error;
                    self.state = State::Error;
                    self.fail(func, format_args!("step from {t} s by {h} s failed: {e}"))
                }
            }
        })();
        status_of(r)
    }

    fn log_warnings(&self, bits: u32) {
        const TEXT: [(u32, &str); 8] = [
            (WARN_CYCLE_FALLBACK, "the whole-cycle resolution of the redundancy failed: the motion follows the pointwise criterion (as with ik.resolution = 0)"),
            (WARN_CYCLE_BRANCH, "the whole-cycle homotopy from the default technique crossed a fold: the motion is a whole-cycle solution of the tasks on another branch, not the continuation of the default technique's"),
            (WARN_TASK_UNREACHABLE, "the kinematic task became unreachable (see diagnostics.taskResidual)"),
            (WARN_IK_JUMP, "inverse-kinematics branch jump (fold) detected (see diagnostics.ikJumps)"),
            (WARN_ROPE_SLACK, "a rope went slack: a rigid rope's tension went negative (the taut-rope assumption fails) or a compliant rope carries no force (see diagnostics.ropeSlack)"),
            (WARN_SEAT_LIFT, "the seat's vertical force went negative (see diagnostics.seatLift)"),
            (WARN_RAIL, "the trolley left the rail travel"),
            (WARN_CONTACT_SINGULAR, "the contact system is singular (seat point and ankles collinear): the contact forces are the least-squares distribution"),
        ];
        for (bit, text) in TEXT {
            if bits & bit != 0 {
                self.logger
                    .warning(format_args!("t = {} s: {text}", self.time));
            }
        }
    }

    /// The status of the last step (FMI 2.0's fmi2GetStatus(fmi2DoStepStatus)).
    pub fn last_step_status(&self) -> Status {
        self.last_step_status
    }

    /// The time of the last successful step [s].
    pub fn last_successful_time(&self) -> f64 {
        self.last_successful_time
    }

    // ------------------------------------------------------------------ Model Exchange

    /// The monolith's simulation for a Model Exchange call `func` in a state of `allowed`:
    /// the running one, or in InitializationMode the provisional one (built on demand).
    fn me_sim(&mut self, func: &str, allowed: u16) -> Res<&mut Simulation> {
        self.check_interface(func, true)?;
        self.check(func, allowed)?;
        let init = self.state == State::InitializationMode;
        if init {
            self.prepare_outputs(func)?;
        }
        let present = if init {
            self.provisional.as_mut().and_then(|s| s.simulation_mut())
        } else {
            self.sim.as_mut().and_then(|s| s.simulation_mut())
        }
        .is_some();
        if !present {
            return self.fail(
                func,
                format_args!("no simulation in state {}", self.state_name()),
            );
        }
        let engine = if init {
            self.provisional.as_mut()
        } else {
            self.sim.as_mut()
        };
        engine.and_then(|s| s.simulation_mut()).ok_or(Status::Error)
    }

    /// Refuses an array length other than `want` (`what` names it: nx or ni).
    fn check_len(&self, func: &str, what: &str, n: usize, want: usize) -> Res<()> {
        if n == want {
            Ok(())
        } else {
            self.fail(func, format_args!("{what} = {n}, but the model has {want}"))
        }
    }

    /// A physics failure in Model Exchange: Status::Error and the Error state.
    fn me_failed<T>(&mut self, func: &str, e: SimError) -> Res<T> {
        self.state = State::Error;
        self.fail(func, format_args!("{e}"))
    }

    /// fmi2EnterEventMode.
    pub fn enter_event_mode(&mut self, func: &str) -> Status {
        let r = self
            .check_interface(func, true)
            .and_then(|_| self.check(func, allowed::ENTER_EVENT_MODE));
        if r.is_ok() {
            self.state = State::EventMode;
        }
        status_of(r)
    }

    /// fmi2EnterContinuousTimeMode.
    pub fn enter_continuous_time_mode(&mut self, func: &str) -> Status {
        let r = self
            .check_interface(func, true)
            .and_then(|_| self.check(func, allowed::ENTER_CONTINUOUS_TIME_MODE));
        if r.is_ok() {
            self.state = State::ContinuousTimeMode;
        }
        status_of(r)
    }

    /// fmi2NewDiscreteStates: switches the freewheel mode where an armed indicator reached
    /// zero (see [`crate::simulation`]'s Model Exchange part); the states change then (ω is
    /// reset).
    pub fn new_discrete_states(&mut self, func: &str, changed_states: &mut bool) -> Status {
        let r = (|| {
            let sim = self.me_sim(func, allowed::NEW_DISCRETE_STATES)?;
            let ev = match with_stack(stack::STEP, || sim.me_event()) {
                Ok(ev) => ev,
                Err(e) => return self.me_failed(func, e),
            };
            for s in ev.switches() {
                self.logger.log(
                    Status::Ok,
                    Category::Events,
                    format_args!(
                        "t = {} s: air-brake mode {} ({}) -> {} ({})",
                        s.time,
                        s.from.code(),
                        mode_name(s.from.code()),
                        s.to.code(),
                        mode_name(s.to.code())
                    ),
                );
            }
            let changed = ev.n > 0;
            if changed {
                self.me_stale = true;
            }
            *changed_states = changed;
            Ok(())
        })();
        status_of(r)
    }

    /// fmi2CompletedIntegratorStep: arms the indicators that are negative at the accepted
    /// point; never asks for an event or termination.
    pub fn completed_integrator_step(&mut self, func: &str) -> Res<(bool, bool)> {
        let sim = self.me_sim(func, allowed::COMPLETED_INTEGRATOR_STEP)?;
        match with_stack(stack::STEP, || sim.me_indicators()) {
            Ok(_) => Ok((false, false)),
            Err(e) => self.me_failed(func, e),
        }
    }

    /// fmi2SetTime.
    pub fn set_time(&mut self, func: &str, t: f64) -> Status {
        let r = (|| {
            self.check_interface(func, true)?;
            self.check(func, allowed::SET_TIME)?;
            if !t.is_finite() {
                return self.fail(func, format_args!("time {t} is not finite"));
            }
            let sim = self.me_sim(func, allowed::SET_TIME)?;
            sim.me_set_time(t);
            self.time = t;
            self.me_stale = true;
            Ok(())
        })();
        status_of(r)
    }

    /// fmi2SetContinuousStates: x = [trolley.position, trolley.velocity, brake.shaft.angle,
    /// brake.shaft.speed] (m, m/s, rad, rad/s); non-finite values are refused.
    pub fn set_continuous_states(&mut self, func: &str, x: &[f64]) -> Status {
        let r = (|| {
            self.check_interface(func, true)?;
            self.check(func, allowed::SET_CONTINUOUS_STATES)?;
            self.check_len(func, "nx", x.len(), ME_NX)?;
            if let Some(i) = x.iter().position(|v| !v.is_finite()) {
                return self.fail(func, format_args!("x[{i}] = {} refused: not finite", x[i]));
            }
            let mut v = [0.0; ME_NX];
            v.copy_from_slice(x);
            let sim = self.me_sim(func, allowed::SET_CONTINUOUS_STATES)?;
            sim.me_set_states(&v);
            self.me_stale = true;
            Ok(())
        })();
        status_of(r)
    }

    /// fmi2GetContinuousStates.
    pub fn get_continuous_states(&mut self, func: &str, x: &mut [f64]) -> Status {
        let r = (|| {
            self.check_interface(func, true)?;
            self.check(func, allowed::GET_EVENT_INDICATORS)?;
            self.check_len(func, "nx", x.len(), ME_NX)?;
            let sim = self.me_sim(func, allowed::GET_EVENT_INDICATORS)?;
            x.copy_from_slice(&sim.me_states());
            Ok(())
        })();
        status_of(r)
    }

    /// fmi2GetDerivatives at the current (t, x, mode).
    pub fn get_derivatives(&mut self, func: &str, dx: &mut [f64]) -> Status {
        self.me_read(
            func,
            allowed::GET_DERIVATIVES,
            "nx",
            dx,
            Simulation::me_derivatives,
        )
    }

    /// fmi2GetEventIndicators at the current (t, x, mode).
    pub fn get_event_indicators(&mut self, func: &str, z: &mut [f64]) -> Status {
        self.me_read(
            func,
            allowed::GET_EVENT_INDICATORS,
            "ni",
            z,
            Simulation::me_indicators,
        )
    }

    /// An evaluation of the Model Exchange simulation at the current (t, x, mode), `N`
    /// values, copied into `out` (of length `what` = N, checked); a physics failure moves the
    /// instance to the Error state.
    fn me_read<const N: usize>(
        &mut self,
        func: &str,
        allowed: u16,
        what: &str,
        out: &mut [f64],
        eval: fn(&mut Simulation) -> Result<[f64; N], SimError>,
    ) -> Status {
        let r = (|| {
            self.check_interface(func, true)?;
            self.check(func, allowed)?;
            self.check_len(func, what, out.len(), N)?;
            let sim = self.me_sim(func, allowed)?;
            match with_stack(stack::STEP, || eval(sim)) {
                Ok(v) => {
                    out.copy_from_slice(&v);
                    Ok(())
                }
                Err(e) => self.me_failed(func, e),
            }
        })();
        status_of(r)
    }

    /// fmi2GetNominalsOfContinuousStates: [0.1 m, 1 m/s, 100 rad, 10 rad/s].
    pub fn get_nominals(&mut self, func: &str, x: &mut [f64]) -> Status {
        let r = (|| {
            self.check_interface(func, true)?;
            self.check(func, allowed::GET_NOMINALS)?;
            self.check_len(func, "nx", x.len(), ME_NX)?;
            x.copy_from_slice(&ME_NOMINALS);
            Ok(())
        })();
        status_of(r)
    }

    // ------------------------------------------------------------------ FMU state

    /// The complete state of the instance.
    pub fn save(&self) -> SavedState {
        SavedState {
            guid: variables::guid_of(self.kind).to_string(),
            state: self.state,
            params: self.params,
            inputs: self.inputs,
            start_time: self.start_time,
            stop_time: self.stop_time,
            tolerance: self.tolerance,
            time: self.time,
            last_successful_time: self.last_successful_time,
            last_step_status: self.last_step_status as i32,
            simulation: self.sim.as_ref().map(|s| s.snapshot()),
            signals: self.signals,
            task_file: self.task_file().to_string(),
            model_exchange: self.model_exchange,
        }
    }

    /// Restores a state saved by [`Instance::save`] (possibly of another instance or
    /// process); nothing is changed on failure.
    pub fn restore(&mut self, func: &str, s: &SavedState) -> Res<()> {
        if s.guid != variables::guid_of(self.kind) {
            return self.fail(
                func,
                format_args!("the FMU state belongs to another model (GUID {})", s.guid),
            );
        }
        if s.model_exchange != self.model_exchange {
            return self.fail(
                func,
                format_args!(
                    "the FMU state was saved by an instance of the other interface ({})",
                    if s.model_exchange {
                        "Model Exchange"
                    } else {
                        "Co-Simulation"
                    }
                ),
            );
        }
        if matches!(s.state, State::Fatal | State::StepInProgress) {
            return self.fail(
                func,
                format_args!(
                    "an FMU state in state {} cannot be restored",
                    (self.logger.dialect.state_name)(s.state)
                ),
            );
        }
        if let Err(e) = s.params.validate() {
            return self.fail(func, format_args!("the FMU state is invalid: {e}"));
        }
        let kind = self.kind;
        let Ok(task_file) = CString::new(s.task_file.as_str()) else {
            return self.fail(
                func,
                format_args!("the FMU state is invalid: task.file holds NUL"),
            );
        };
        let sim = match &s.simulation {
            None => None,
            Some(snap) => {
                // a copy is restored (all or nothing), boxed: nothing large on the stack
                let base = match &self.sim {
                    // the clone is built on the stack before it moves into its box
                    Some(sim) => Ok(with_stack(stack::BUILD, || sim.clone())),
                    None => build(
                        kind,
                        *Engine::snapshot_params(snap),
                        s.start_time,
                        &s.inputs,
                        &s.signals,
                        Engine::snapshot_table(snap),
                    ),
                };
                let restored = base.and_then(|mut sim| {
                    with_stack(stack::BUILD, || sim.restore(snap)).map(|_| sim)
                });
                match restored {
                    Ok(sim) => Some(sim),
                    Err(e) => {
                        return self
                            .fail(func, format_args!("the FMU state cannot be restored: {e}"))
                    }
                }
            }
        };
        self.state = s.state;
        self.params = s.params;
        self.inputs = s.inputs;
        self.signals = s.signals;
        // coupling inputs set before the state was taken may not have reached its simulation
        self.signals_pending = sim.is_some();
        self.start_time = s.start_time;
        self.stop_time = s.stop_time;
        self.tolerance = s.tolerance;
        self.time = s.time;
        self.last_successful_time = s.last_successful_time;
        self.last_step_status = Status::from_code(s.last_step_status);
        self.sim = sim;
        self.task_file = task_file;
        self.provisional = None;
        self.me_stale = self.model_exchange && self.sim.is_some();
        Ok(())
    }
}
