//! Values: get and set by value reference (parameters, inputs, coupling signals, outputs),
//! input and output derivatives.

use super::*;

impl Instance {
    /// Outputs at the current time: in InitializationMode from a provisional simulation built
    /// on demand.
    pub(super) fn outputs(&mut self, func: &str) -> Res<&Outputs> {
        self.prepare_outputs(func)?;
        self.current_outputs(func)
    }

    /// Builds the provisional simulation of InitializationMode if outputs are asked for, and
    /// passes coupling inputs set since the last step to a simulation whose outputs depend on
    /// them directly (the paddler side).
    pub(super) fn prepare_outputs(&mut self, func: &str) -> Res<()> {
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
    pub(super) fn current_outputs(&self, func: &str) -> Res<&Outputs> {
        self.current_simulation(func).map(|s| s.outputs())
    }

    /// The simulation whose outputs are in force (after [`Instance::prepare_outputs`]).
    pub(super) fn current_simulation(&self, func: &str) -> Res<&Engine> {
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

    pub(super) fn var(&self, func: &str, vr: u32, t: VarType) -> Res<&'static variables::Variable> {
        self.var_at(func, vr, t).map(|(_, v)| v)
    }

    /// The table position and the entry of value reference `vr`, which must be of type `t`.
    pub(super) fn var_at(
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
    pub(super) fn load_table(&self) -> Result<Option<Arc<TaskTable>>, SimError> {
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
    pub(super) fn check_settable(&self, func: &str, v: &variables::Variable) -> Res<()> {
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
    pub(super) fn commit(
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
}
