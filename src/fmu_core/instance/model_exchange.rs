//! Model Exchange (FMI 2.0, KayakErgometer only): the modes, time, continuous states,
//! derivatives, event indicators and the event update.

use super::*;

impl Instance {
    /// The monolith's simulation for a Model Exchange call `func` in a state of `allowed`:
    /// the running one, or in InitializationMode the provisional one (built on demand).
    pub(super) fn me_sim(&mut self, func: &str, allowed: u16) -> Res<&mut Simulation> {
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
    pub(super) fn check_len(&self, func: &str, what: &str, n: usize, want: usize) -> Res<()> {
        if n == want {
            Ok(())
        } else {
            self.fail(func, format_args!("{what} = {n}, but the model has {want}"))
        }
    }

    /// A physics failure in Model Exchange: Status::Error and the Error state.
    pub(super) fn me_failed<T>(&mut self, func: &str, e: SimError) -> Res<T> {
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
    pub(super) fn me_read<const N: usize>(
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
}
