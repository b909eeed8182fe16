//! The instance's state machine: its states and, for each function of the FMI 2.0 API (the
//! FMI 3.0 Co-Simulation functions map onto the same sets), the states in which it may be
//! called (FMI 2.0, sections 3.2.3 and 4.2.4).

use std::fmt;

use serde::{Deserialize, Serialize};

/// Marks a live instance (checked on every call: catches a pointer of another kind).
pub const INSTANCE_MAGIC: u64 = 0x4b41_5941_4b5f_494e; // "KAYAK_IN"

/// The states of an instance: the FMI 2.0 Co-Simulation (section 4.2.4) and Model Exchange
/// state machines; the FMI 3.0 layer uses the Co-Simulation subset (its Step Mode is
/// [`State::StepComplete`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum State {
    /// After fmi2Instantiate or fmi2Reset.
    Instantiated,
    /// Between fmi2EnterInitializationMode and fmi2ExitInitializationMode.
    InitializationMode,
    /// At a communication point.
    StepComplete,
    /// An asynchronous step runs (never entered: steps are synchronous).
    StepInProgress,
    /// After fmi2DoStep returned fmi2Discard (never entered: see the module docs).
    StepFailed,
    /// After fmi2CancelStep (never entered).
    StepCanceled,
    /// After fmi2Terminate.
    Terminated,
    /// After a failed step.
    Error,
    /// After an internal error (a caught panic): the instance is unusable.
    Fatal,
    /// Model Exchange: Event Mode (after fmi2ExitInitializationMode or fmi2EnterEventMode).
    EventMode,
    /// Model Exchange: Continuous-Time Mode (after fmi2EnterContinuousTimeMode).
    ContinuousTimeMode,
}

impl State {
    pub(super) const fn bit(self) -> u16 {
        1 << self as u16
    }

    /// The state's name in the FMI 2.0 state machine (each layer's [`super::Dialect`] names the
    /// states in its own standard's words).
    pub const fn name(self) -> &'static str {
        match self {
            State::Instantiated => "Instantiated",
            State::InitializationMode => "InitializationMode",
            State::StepComplete => "StepComplete",
            State::StepInProgress => "StepInProgress",
            State::StepFailed => "StepFailed",
            State::StepCanceled => "StepCanceled",
            State::Terminated => "Terminated",
            State::Error => "Error",
            State::Fatal => "Fatal",
            State::EventMode => "EventMode",
            State::ContinuousTimeMode => "ContinuousTimeMode",
        }
    }
}

impl fmt::Display for State {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// Allowed-state sets of the FMI functions (the standard's tables for Co-Simulation and for
/// Model Exchange; an instance is in the states of its interface only, and the functions of
/// the other interface are refused by [`Instance::check_interface`]).
pub mod allowed {
    use super::State::*;

    const fn set(states: &[super::State]) -> u16 {
        let mut m = 0;
        let mut i = 0;
        while i < states.len() {
            m |= states[i].bit();
            i += 1;
        }
        m
    }

    /// fmi2SetDebugLogging.
    pub const SET_DEBUG_LOGGING: u16 = set(&[
        Instantiated,
        InitializationMode,
        StepComplete,
        StepInProgress,
        StepFailed,
        StepCanceled,
        Terminated,
        Error,
        EventMode,
        ContinuousTimeMode,
    ]);
    /// fmi2SetupExperiment.
    pub const SETUP_EXPERIMENT: u16 = set(&[Instantiated]);
    /// fmi2EnterInitializationMode.
    pub const ENTER_INITIALIZATION_MODE: u16 = set(&[Instantiated]);
    /// fmi2ExitInitializationMode.
    pub const EXIT_INITIALIZATION_MODE: u16 = set(&[InitializationMode]);
    /// fmi2Terminate.
    pub const TERMINATE: u16 = set(&[
        StepComplete,
        StepFailed,
        StepCanceled,
        EventMode,
        ContinuousTimeMode,
    ]);
    /// fmi2Reset.
    pub const RESET: u16 = set(&[
        Instantiated,
        InitializationMode,
        StepComplete,
        StepFailed,
        StepCanceled,
        Terminated,
        Error,
        EventMode,
        ContinuousTimeMode,
    ]);
    /// fmi2GetReal/Integer/Boolean/String.
    pub const GET: u16 = set(&[
        InitializationMode,
        StepComplete,
        StepFailed,
        StepCanceled,
        Terminated,
        Error,
        EventMode,
        ContinuousTimeMode,
    ]);
    /// fmi2SetReal/Integer/Boolean/String (in StepComplete, EventMode and ContinuousTimeMode
    /// only inputs, and tunable parameters in StepComplete).
    pub const SET: u16 = set(&[
        Instantiated,
        InitializationMode,
        StepComplete,
        EventMode,
        ContinuousTimeMode,
    ]);
    /// fmi2GetFMUstate, fmi2SetFMUstate, fmi2FreeFMUstate, serialisation.
    pub const FMU_STATE: u16 = set(&[
        Instantiated,
        InitializationMode,
        StepComplete,
        StepFailed,
        StepCanceled,
        Terminated,
        Error,
        EventMode,
        ContinuousTimeMode,
    ]);
    /// fmi2GetDirectionalDerivative.
    pub const DIRECTIONAL_DERIVATIVE: u16 = set(&[
        InitializationMode,
        StepComplete,
        StepFailed,
        StepCanceled,
        Terminated,
        Error,
        EventMode,
        ContinuousTimeMode,
    ]);
    /// fmi2EnterEventMode (Model Exchange).
    pub const ENTER_EVENT_MODE: u16 = set(&[EventMode, ContinuousTimeMode]);
    /// fmi2NewDiscreteStates.
    pub const NEW_DISCRETE_STATES: u16 = set(&[EventMode]);
    /// fmi2EnterContinuousTimeMode.
    pub const ENTER_CONTINUOUS_TIME_MODE: u16 = set(&[EventMode]);
    /// fmi2CompletedIntegratorStep.
    pub const COMPLETED_INTEGRATOR_STEP: u16 = set(&[ContinuousTimeMode]);
    /// fmi2SetTime.
    pub const SET_TIME: u16 = set(&[EventMode, ContinuousTimeMode]);
    /// fmi2SetContinuousStates.
    pub const SET_CONTINUOUS_STATES: u16 = set(&[ContinuousTimeMode]);
    /// fmi2GetEventIndicators, fmi2GetContinuousStates.
    pub const GET_EVENT_INDICATORS: u16 = set(&[
        InitializationMode,
        EventMode,
        ContinuousTimeMode,
        Terminated,
        Error,
    ]);
    /// fmi2GetDerivatives.
    pub const GET_DERIVATIVES: u16 = set(&[EventMode, ContinuousTimeMode, Terminated, Error]);
    /// fmi2GetNominalsOfContinuousStates.
    pub const GET_NOMINALS: u16 = set(&[
        Instantiated,
        EventMode,
        ContinuousTimeMode,
        Terminated,
        Error,
    ]);
    /// fmi2SetRealInputDerivatives.
    pub const SET_INPUT_DERIVATIVES: u16 = set(&[Instantiated, InitializationMode, StepComplete]);
    /// fmi2GetRealOutputDerivatives.
    pub const GET_OUTPUT_DERIVATIVES: u16 =
        set(&[StepComplete, StepFailed, StepCanceled, Terminated, Error]);
    /// fmi2DoStep.
    pub const DO_STEP: u16 = set(&[StepComplete]);
    /// fmi2CancelStep.
    pub const CANCEL_STEP: u16 = set(&[StepInProgress]);
    /// fmi2GetStatus, fmi2GetRealStatus, fmi2GetIntegerStatus, fmi2GetBooleanStatus,
    /// fmi2GetStringStatus.
    pub const GET_STATUS: u16 = set(&[
        StepComplete,
        StepInProgress,
        StepFailed,
        StepCanceled,
        Terminated,
    ]);
}
