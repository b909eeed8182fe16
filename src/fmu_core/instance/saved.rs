//! The complete state of an instance: saved into a [`SavedState`] and restored from one.

use super::*;

impl Instance {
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
