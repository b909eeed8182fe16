//! Stepping (Co-Simulation): DoStep, its warnings and mode-switch events, and the status of
//! the last step.

use super::*;

impl Instance {
    pub(super) fn clear_input_derivatives(&mut self) {
        self.inputs.has_d1 = [false; 7];
        self.inputs.has_d2 = [false; 7];
        self.signals.clear_derivatives();
    }

    /// fmi2DoStep / fmi3DoStep. The cost of a step is bounded (README, "Bounded steps"): a
    /// step longer than the simulation's `max_step` is refused with Error before any work
    /// (nothing changes); a step whose integrator steps reach their bound ends early at a
    /// kinematic node: Ok with [`Instance::returned_early`] when the importer allows early
    /// returns, otherwise Discard (state StepFailed) with the last successful time there.
    pub fn do_step(&mut self, func: &str, t: f64, h: f64) -> Status {
        self.returned_early = false;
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
            let max = sim.max_step();
            if h > max {
                return self.fail(
                    func,
                    format_args!(
                        "communicationStepSize {h} s is refused: one step covers at most {max} s ({} kinematic nodes of solver.kinematicsStep, a bound on the cost of a step); nothing was computed, the instance is still at t = {t} s: take steps of at most {max} s (is the step given in the right unit?)",
                        crate::simulation::MAX_NODES_PER_STEP
                    ),
                );
            }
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
                    if info.ended_early {
                        return self.end_early(func, t + h);
                    }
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

    /// The step ended before `t_end` at the bound on its integrator steps (the simulation's
    /// time is where it ended): an early return, or Discard.
    fn end_early(&mut self, func: &str, t_end: f64) -> Res<()> {
        let why = format!(
            "the step ended at t = {} s, before {t_end} s: its integrator steps reached the bound of {} per communication step",
            self.time,
            crate::simulation::MAX_INTEGRATOR_STEPS_PER_STEP
        );
        if self.early_return_allowed {
            self.returned_early = true;
            self.logger.log(
                Status::Ok,
                Category::All,
                format_args!("{func}: {why} (early return: go on from there)"),
            );
            return Ok(());
        }
        self.last_step_status = Status::Discard;
        self.state = State::StepFailed;
        self.logger.warning(format_args!(
            "{func}: {why}; Discard: the last successful time is {} s",
            self.time
        ));
        Err(Status::Discard)
    }

    pub(super) fn log_warnings(&self, bits: u32) {
        const TEXT: [(u32, &str); 10] = [
            (WARN_CYCLE_FALLBACK, "the whole-cycle resolution of the redundancy failed: the motion follows the pointwise criterion (as with ik.resolution = 0)"),
            (WARN_CYCLE_BRANCH, "the whole-cycle homotopy from the default technique crossed a fold: the motion is a whole-cycle solution of the tasks on another branch, not the continuation of the default technique's"),
            (WARN_TASK_UNREACHABLE, "the kinematic task became unreachable (see diagnostics.taskResidual)"),
            (WARN_IK_JUMP, "inverse-kinematics branch jump (fold) detected (see diagnostics.ikJumps)"),
            (WARN_LEARNED_CYCLE, "the whole-cycle resolution of the tasks learned from the inputs failed: the motion keeps following the reference in force (ik.externalReference = 1)"),
            (WARN_IK_ARTEFACT, "a joint acceleration went above 300 rad/s^2, which no paddler reaches: an artefact of the motion's resolution (see diagnostics.ikArtefacts)"),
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
}
