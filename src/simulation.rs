//! The simulation API, with no FMI in it: build from parameters, step, read outputs,
//! snapshot/restore, reset.
//!
//! NOTE: the body of this module is provisional while the kinematics and dynamics are being
//! written; the signatures are the contract the FMI layer and the command-line tools use.

use serde::{Deserialize, Serialize};

use crate::error::SimError;
use crate::outputs::Outputs;
use crate::params::{Params, TASK_NAMES};

/// Maximum number of mode switches reported by one `step` (more are counted in
/// `StepInfo::switches_dropped`).
pub const MAX_SWITCHES_PER_STEP: usize = 32;

/// Warning bit: the task became unreachable (residual above tolerance) in this step.
pub const WARN_TASK_UNREACHABLE: u32 = 1;
/// Warning bit: an inverse-kinematics branch jump (fold) was detected in this step.
pub const WARN_IK_JUMP: u32 = 2;
/// Warning bit: a rope went slack (negative tension) in this step.
pub const WARN_ROPE_SLACK: u32 = 4;
/// Warning bit: the seat's vertical force went negative in this step.
pub const WARN_SEAT_LIFT: u32 = 8;
/// Warning bit: the trolley left the rail travel in this step.
pub const WARN_RAIL: u32 = 16;

/// One air-brake mode switch located inside a step.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ModeSwitch {
    /// Time of the switch [s].
    pub time: f64,
    /// Mode before (0 free, 1 right drives, 2 left drives, 3 stopped).
    pub from: i32,
    /// Mode after.
    pub to: i32,
}

/// What happened during one `step`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct StepInfo {
    /// Mode switches in time order (the first `n_switches` entries are valid).
    pub switches: [ModeSwitch; MAX_SWITCHES_PER_STEP],
    /// Number of valid entries of `switches`.
    pub n_switches: usize,
    /// Mode switches beyond the capacity of `switches`.
    pub switches_dropped: usize,
    /// Warning bits (`WARN_*`) of excursions that started in this step.
    pub warnings: u32,
}

/// Task input values with optional time derivatives, for the External task source.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct TaskInputs {
    /// The seven task values in `TASK_NAMES` order (m, rad).
    pub value: [f64; 7],
    /// First time derivatives (used when `has_d1`).
    pub d1: [f64; 7],
    /// Second time derivatives (used when `has_d2`).
    pub d2: [f64; 7],
    /// Whether `d1` was supplied by the caller for the coming step.
    pub has_d1: [bool; 7],
    /// Whether `d2` was supplied by the caller for the coming step.
    pub has_d2: [bool; 7],
}

/// Complete, plain, serde-serialisable state of a simulation.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Snapshot {
    /// Parameters in force.
    pub params: Params,
    /// Time [s].
    pub time: f64,
    /// Outputs at `time`.
    pub outputs: Outputs,
}

/// A running simulation.
#[derive(Debug, Clone)]
pub struct Simulation {
    params: Params,
    start_time: f64,
    time: f64,
    inputs: TaskInputs,
    outputs: Outputs,
}

impl Simulation {
    /// Builds a simulation at start time `t0` [s] with validated parameters and, for the
    /// External task source, the initial task inputs.
    pub fn new(params: Params, t0: f64, inputs: Option<&TaskInputs>) -> Result<Self, SimError> {
        params.validate()?;
        if !t0.is_finite() {
            return Err(SimError::InvalidInput {
                name: "startTime".into(),
                value: t0,
            });
        }
        let outputs = Outputs {
            time: t0,
            ..Outputs::default()
        };
        Ok(Self {
            params,
            start_time: t0,
            time: t0,
            inputs: inputs.copied().unwrap_or_default(),
            outputs,
        })
    }

    /// Parameters in force.
    pub fn params(&self) -> &Params {
        &self.params
    }

    /// Current time [s].
    pub fn time(&self) -> f64 {
        self.time
    }

    /// Replaces the parameters at a communication point. Only tunable parameters (stroke
    /// rate, task coefficients, brake p0..p2, bungee a1..a3) may differ from those in force;
    /// any other change is refused with an error naming the parameter.
    pub fn set_params(&mut self, params: Params) -> Result<(), SimError> {
        params.validate()?;
        self.params = params;
        Ok(())
    }

    /// Sets the task inputs (External source) for the coming step; non-finite values are
    /// refused with the input's name and nothing is changed.
    pub fn set_inputs(&mut self, inputs: &TaskInputs) -> Result<(), SimError> {
        for i in 0..7 {
            for v in [inputs.value[i], inputs.d1[i], inputs.d2[i]] {
                if !v.is_finite() {
                    return Err(SimError::InvalidInput {
                        name: TASK_NAMES[i].into(),
                        value: v,
                    });
                }
            }
        }
        self.inputs = *inputs;
        Ok(())
    }

    /// Advances by one communication step `h` [s] > 0.
    pub fn step(&mut self, h: f64) -> Result<StepInfo, SimError> {
        if !(h.is_finite() && h > 0.0) {
            return Err(SimError::Integration {
                time: self.time,
                reason: format!("communication step must be finite and > 0, got {h}"),
            });
        }
        self.time += h;
        self.outputs.time = self.time;
        Ok(StepInfo::default())
    }

    /// Outputs at the current time.
    pub fn outputs(&self) -> &Outputs {
        &self.outputs
    }

    /// Complete state as plain data.
    pub fn snapshot(&self) -> Snapshot {
        Snapshot {
            params: self.params,
            time: self.time,
            outputs: self.outputs,
        }
    }

    /// Restores a state taken by `snapshot` (of a simulation with any parameters).
    pub fn restore(&mut self, s: &Snapshot) -> Result<(), SimError> {
        s.params.validate()?;
        self.params = s.params;
        self.time = s.time;
        self.outputs = s.outputs;
        Ok(())
    }

    /// Back to the start time with the parameters in force.
    pub fn reset(&mut self) -> Result<(), SimError> {
        *self = Self::new(self.params, self.start_time, Some(&self.inputs))?;
        Ok(())
    }
}
