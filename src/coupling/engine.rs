//! One running model of the three, behind one API for the FMI layer: build, set inputs,
//! step, read outputs, snapshot and restore. The monolith and KayakPaddler are a
//! [`Simulation`] (in its two roles), AirBrakeErgometer an [`ErgometerSimulation`].

use std::sync::Arc;

use serde::{Deserialize, Serialize};

use super::{CouplingInputs, ErgoSnapshot, ErgometerSimulation, ModelKind};
use crate::error::SimError;
use crate::inverse_kinematics::motion::TrolleyResponse;
use crate::inverse_kinematics::task_table::TaskTable;
use crate::outputs::Outputs;
use crate::params::Params;
use crate::simulation::{Role, Simulation, Snapshot, StepInfo, TaskInputs};

/// A running model.
// The FMI layer keeps its engine in a Box: boxing the large variant too would add an
// indirection to every call for nothing.
#[allow(clippy::large_enum_variant)]
#[derive(Debug, Clone)]
pub enum Engine {
    /// The monolith or the paddler side.
    Kayak(Simulation),
    /// The ergometer side.
    Ergometer(ErgometerSimulation),
}

/// The state of an [`Engine`] as plain data (untagged: a monolith's is a [`Snapshot`]).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum EngineSnapshot {
    /// Of a [`Simulation`].
    Kayak(Box<Snapshot>),
    /// Of an [`ErgometerSimulation`].
    Ergometer(Box<ErgoSnapshot>),
}

/// The first nine coupling inputs as the paddler side's trolley response.
fn response_of(u: &CouplingInputs) -> TrolleyResponse {
    let mut v = [0.0; 9];
    v.copy_from_slice(&u.value[..9]);
    TrolleyResponse::from_array(&v)
}

impl Engine {
    /// Builds model `kind` at `t0` [s] with the task inputs `tasks` and the task table of the
    /// Table source (monolith, paddler) and the coupling inputs `signals` (paddler,
    /// ergometer).
    pub fn new(
        kind: ModelKind,
        params: Params,
        t0: f64,
        tasks: &TaskInputs,
        signals: &CouplingInputs,
        table: Option<Arc<TaskTable>>,
    ) -> Result<Self, SimError> {
        Ok(match kind {
            ModelKind::Monolith => {
                Engine::Kayak(Simulation::with_table(params, t0, Some(tasks), table)?)
            }
            ModelKind::Paddler => Engine::Kayak(Simulation::new_paddler_with_table(
                params,
                t0,
                Some(tasks),
                &response_of(signals),
                table,
            )?),
            ModelKind::Ergometer => {
                Engine::Ergometer(ErgometerSimulation::new(params, t0, signals)?)
            }
        })
    }

    /// Which model this is.
    pub fn kind(&self) -> ModelKind {
        match self {
            Engine::Kayak(s) if s.role() == Role::Paddler => ModelKind::Paddler,
            Engine::Kayak(_) => ModelKind::Monolith,
            Engine::Ergometer(_) => ModelKind::Ergometer,
        }
    }

    /// The inputs for the coming step (and, for the paddler, the outputs at the current time
    /// re-evaluated with the new trolley motion and tip forces). Nothing changes on error.
    pub fn set_inputs(
        &mut self,
        tasks: &TaskInputs,
        signals: &CouplingInputs,
    ) -> Result<StepInfo, SimError> {
        match self {
            Engine::Kayak(s) if s.role() == Role::Paddler => {
                let r = response_of(signals);
                r.check()?;
                s.set_inputs(tasks)?;
                s.set_response(&r)
            }
            Engine::Kayak(s) => s.set_inputs(tasks).map(|_| StepInfo::default()),
            Engine::Ergometer(e) => e.set_inputs(signals).map(|_| StepInfo::default()),
        }
    }

    /// The monolith's simulation (Model Exchange runs on it), `None` for the split models.
    pub fn simulation_mut(&mut self) -> Option<&mut Simulation> {
        match self {
            Engine::Kayak(s) if s.role() == Role::Monolith => Some(s),
            _ => None,
        }
    }

    /// Takes the warnings raised at the simulation's construction (the whole-cycle
    /// resolution's fallback or branch change), which are otherwise reported by the next step.
    pub fn take_pending_warnings(&mut self) -> u32 {
        match self {
            Engine::Kayak(s) => s.take_pending_warnings(),
            _ => 0,
        }
    }

    /// Whether outputs at the current time depend on the coupling inputs set there.
    pub fn has_feedthrough(&self) -> bool {
        self.kind() == ModelKind::Paddler
    }

    /// The longest communication step [s] either side takes:
    /// [`crate::simulation::MAX_NODES_PER_STEP`] times `solver.kinematicsStep`.
    pub fn max_step(&self) -> f64 {
        match self {
            Engine::Kayak(s) => s.max_step(),
            Engine::Ergometer(e) => e.max_step(),
        }
    }

    /// Advances by one communication step `h` [s].
    pub fn step(&mut self, h: f64) -> Result<StepInfo, SimError> {
        match self {
            Engine::Kayak(s) => s.step(h),
            Engine::Ergometer(e) => e.step(h),
        }
    }

    /// Replaces the parameters at a communication point (tunable ones only).
    pub fn set_params(&mut self, params: Params) -> Result<(), SimError> {
        match self {
            Engine::Kayak(s) => s.set_params(params),
            Engine::Ergometer(e) => e.set_params(params),
        }
    }

    /// Current time [s].
    pub fn time(&self) -> f64 {
        match self {
            Engine::Kayak(s) => s.time(),
            Engine::Ergometer(e) => e.time(),
        }
    }

    /// Outputs at the current time.
    pub fn outputs(&self) -> &Outputs {
        match self {
            Engine::Kayak(s) => s.outputs(),
            Engine::Ergometer(e) => e.outputs(),
        }
    }

    /// Generation number of the outputs.
    pub fn outputs_generation(&self) -> u64 {
        match self {
            Engine::Kayak(s) => s.outputs_generation(),
            Engine::Ergometer(e) => e.outputs_generation(),
        }
    }

    /// Complete state as plain data.
    pub fn snapshot(&self) -> EngineSnapshot {
        match self {
            Engine::Kayak(s) => EngineSnapshot::Kayak(Box::new(s.snapshot())),
            Engine::Ergometer(e) => EngineSnapshot::Ergometer(Box::new(e.snapshot())),
        }
    }

    /// Restores a state of the same model.
    pub fn restore(&mut self, s: &EngineSnapshot) -> Result<(), SimError> {
        match (self, s) {
            (Engine::Kayak(sim), EngineSnapshot::Kayak(snap)) => sim.restore(snap),
            (Engine::Ergometer(e), EngineSnapshot::Ergometer(snap)) => e.restore(snap),
            _ => Err(SimError::State(
                "the snapshot belongs to another model".into(),
            )),
        }
    }

    /// The parameters of a snapshot.
    pub fn snapshot_params(s: &EngineSnapshot) -> &Params {
        match s {
            EngineSnapshot::Kayak(s) => &s.params,
            EngineSnapshot::Ergometer(s) => &s.params,
        }
    }

    /// The task table a snapshot holds (Table source), if any.
    pub fn snapshot_table(s: &EngineSnapshot) -> Option<Arc<TaskTable>> {
        match s {
            EngineSnapshot::Kayak(s) => s.provider.table(),
            EngineSnapshot::Ergometer(_) => None,
        }
    }
}
