//! The monolith as an ODE with state events, for FMI 2.0 Model Exchange: the master's solver
//! integrates the trolley and the air-brake shaft, the FMU gives their derivatives, the mode
//! switch indicators and the mode switches at events. No FMI here (see [`crate::fmi2`]).
//!
//! **States** x = [q26, q̇26, q29, ω] (trolley position [m] and velocity [m/s] along W x, shaft
//! angle [rad] and shaft speed [rad/s]): the first four components of the hybrid integrator's y
//! ([`crate::forward_dynamics::integrator`]). With rigid ropes (the only rope model in Model
//! Exchange) the others are pulley and rope-work quadratures that no output uses; they are not
//! states here.
//!
//! **Derivatives**, in the mode m of the state, from the prescribed motion at t (the motion
//! cache where it holds the tasks, else the IK warm-started from the last call) and the
//! ergometer's right-hand side ([`crate::forward_dynamics::ergometer::ErgometerModel`]):
//!
//! ẋ = [q̇26, q̈26(t, q26, q̇26, m), ω_shaft, ω̇],
//!
//! ω_shaft = ω (free), φ̇_i (pulley i drives), 0 (stopped); ω̇ = τ29(ω)/I29 (free), φ̈_i
//! (driving), 0 (stopped): the same as the integrator's. In a driving mode the state ω
//! follows φ̇_i through ω̇ = φ̈_i and is reset to φ̇_i at every switch (the Co-Simulation
//! integrator re-synchronises it after each step; the right-hand side does not use it there).
//!
//! **Event indicators** z = the first three indicators of the mode
//! ([`crate::forward_dynamics::ergometer::modes`]): z_k rises through 0 where the switch k happens.
//! The stopped mode has two; its third is the constant −1.
//!
//! **Arming** (the rule of the Co-Simulation integrator): an indicator fires only once it
//! has been strictly negative in the current mode. Right after a switch the reverse
//! indicator of the new mode sits at zero (exactly, or within roundoff); a standard solver
//! (CVode) masks an indicator that is exactly zero at its restart, and sees a roundoff-sized
//! positive one fall through zero as a root, where nothing switches. An indicator is armed
//! when it is seen below −10⁻⁶ of its scale ([`ME_ARM_FRACTION`]) at a point of the
//! trajectory: at the state right after a switch (or at the start), and whenever the master
//! reads the indicators (fmi2GetEventIndicators) or completes a step
//! (fmi2CompletedIntegratorStep) in the mode; fmi2GetDerivatives, which solvers also call at
//! trial states, does not arm. The band (the integrator arms at any negative value) keeps the
//! master's integration error from arming the reverse indicator right after a release, where
//! it leaves zero tangentially (φ̈_i = τ29/I29 when the clutch torque vanishes): measured with
//! fmpy's CVode at its default relative tolerance 1e-5, without the band a release was
//! followed by a spurious catch and release 7 ps later; with it the switches are those of
//! Co-Simulation. A pulley that approaches the shaft speed to within 10⁻⁶ of the scale and
//! falls back without catching is the only case it changes. At an event
//! ([`Simulation::me_event`]) the first armed indicator that is ≥ 0 fires; then, like the
//! integrator's cascade, an indicator of the new mode that is already clearly positive
//! (beyond 1e-12 of its scale) fires at once, up to four times at one instant.
//!
//! **Restart away from zero** (hysteresis by the arming state): the indicator that the
//! master's solver sees is z_k = g_k when armed and z_k = g_k − b_k when not, b_k =
//! [`ME_ARM_FRACTION`] × its scale (10⁻⁶ of the shaft-speed or clutch-torque scale). Right
//! after an event (and at the start) every indicator that sits at zero is not armed, so the
//! master restarts with it at −b_k instead of 0: a root finder that refuses a root at its
//! starting point (CVode's "root found at and very near" the start, fmusim at its defaults)
//! starts clean, and one that re-detects a root leaving zero sees none. An indicator is armed
//! only below −b_k, so arming moves z_k from g_k − b_k < −2 b_k to g_k < −b_k: the sign never
//! changes there, and the armed indicator's root is g_k = 0 exactly, where the event update
//! fires it. An indicator that is not armed can still cross z_k = 0 (g_k = b_k, the pulley
//! that comes within the band and falls back): the master then calls an event in which nothing
//! switches, as before at g_k = 0.
//!
//! **Switch**: ω := the shaft speed of the old mode at the switch, then as the integrator
//! ([`crate::forward_dynamics::integrator`]): ω := φ̇_i in a new driving mode, 0 when stopped.

use super::*;
use crate::forward_dynamics::ergometer::modes::MAX_INDICATORS;
use crate::forward_dynamics::ergometer::BrakeMode;
use crate::forward_dynamics::integrator::{switched, CASCADE_THRESHOLD, MAX_CASCADE};
use crate::params::RopeModel;

/// Number of continuous states in Model Exchange.
pub const ME_NX: usize = 4;
/// Number of event indicators in Model Exchange.
pub const ME_NZ: usize = 3;
/// For each state derivative (state order), the states it depends on (indices into x).
/// q̈26 depends on q26 (bungee, rope geometry) and q̇26 (friction, rope speeds); the shaft's
/// rates on ω (free) and on the pulley speeds (driving), which depend on q26 and q̇26.
pub const ME_DERIVATIVE_DEPENDENCIES: [&[usize]; ME_NX] = [&[1], &[0, 1], &[0, 1, 3], &[0, 1, 3]];
/// An indicator is armed once it is below −`ME_ARM_FRACTION` × its scale (module header:
/// the hysteresis that keeps the solver's integration error from re-arming the reverse
/// indicator right after a switch).
pub const ME_ARM_FRACTION: f64 = 1e-6;
/// Nominal values of the states (m, m/s, rad, rad/s).
pub const ME_NOMINALS: [f64; ME_NX] = [0.1, 1.0, 100.0, 10.0];

/// One mode switch applied at an event.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct MeSwitch {
    /// Time [s].
    pub time: f64,
    /// Mode before.
    pub from: BrakeMode,
    /// Mode after.
    pub to: BrakeMode,
}

/// What [`Simulation::me_event`] did: the switches, first `n` valid.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct MeEvent {
    /// The switches in order (a cascade has several at one instant).
    pub switches: [MeSwitch; MAX_CASCADE + 1],
    /// Number of valid entries.
    pub n: usize,
}

impl MeEvent {
    /// The switches applied.
    pub fn switches(&self) -> &[MeSwitch] {
        &self.switches[..self.n]
    }
}

/// The prescribed motion at the last time it was asked for (the derivatives, indicators and
/// outputs at one time share one IK solve).
#[derive(Debug, Clone, Copy)]
pub(crate) struct MeMotion {
    t: f64,
    kinematics: Kinematics,
    motion: PaddlerMotion,
}

impl Simulation {
    /// Whether this simulation can run as Model Exchange: the monolith, rigid ropes, and a
    /// task source that is a function of time (Fourier or Table; External inputs are refused,
    /// their differentiator needs a history that advances with the communication points).
    pub fn me_supported(&self) -> Result<(), SimError> {
        if self.role != Role::Monolith {
            return Err(SimError::State(
                "Model Exchange is provided by the monolith KayakErgometer only".into(),
            ));
        }
        if self.params.ergometer.rope_model != RopeModel::Rigid {
            return Err(SimError::InvalidParameter {
                name: "rope.model".into(),
                reason: "Model Exchange supports rigid ropes only (rope.model = 0); compliant \
                         ropes need Co-Simulation"
                    .into(),
            });
        }
        if self.params.task.source == TaskSource::External {
            return Err(SimError::InvalidParameter {
                name: "task.source".into(),
                reason: "Model Exchange needs tasks that are a function of time (task.source = \
                         0 Fourier or 2 Table); the External task inputs (1) need Co-Simulation"
                    .into(),
            });
        }
        Ok(())
    }

    /// The continuous states x = [q26, q̇26, q29, ω] (m, m/s, rad, rad/s).
    pub fn me_states(&self) -> [f64; ME_NX] {
        let s = &self.state;
        [s.q26, s.v26, s.q29, s.omega]
    }

    /// Sets the time [s] of the state (the prescribed motion follows it).
    pub fn me_set_time(&mut self, t: f64) {
        self.state.t = t;
    }

    /// Sets the continuous states (see [`Simulation::me_states`]).
    pub fn me_set_states(&mut self, x: &[f64; ME_NX]) {
        let s = &mut self.state;
        [s.q26, s.v26, s.q29, s.omega] = *x;
    }

    /// The freewheel mode in force.
    pub fn me_mode(&self) -> BrakeMode {
        self.state.mode
    }

    /// The prescribed motion at the state's time (solved once per time).
    fn me_motion(&mut self) -> Result<(Kinematics, PaddlerMotion), SimError> {
        let t = self.state.t;
        if !t.is_finite() {
            return Err(SimError::Integration {
                time: t,
                reason: "the time is not finite".into(),
            });
        }
        if let Some(m) = self.me_motion.filter(|m| m.t == t) {
            return Ok((m.kinematics, m.motion));
        }
        let (k, _, m) = self.solve_node(t)?;
        self.me_motion = Some(MeMotion {
            t,
            kinematics: k,
            motion: m,
        });
        Ok((k, m))
    }

    /// The ergometer at the current (t, x, mode), checked finite.
    fn me_eval(&mut self) -> Result<ErgoEval, SimError> {
        let (_, m) = self.me_motion()?;
        let s = &self.state;
        let finite = [s.q26, s.v26, s.q29, s.omega].iter().all(|v| v.is_finite());
        let e = self.ergo_model.evaluate_core(s, &m);
        let ok = [e.trolley_acc, e.shaft_speed, e.shaft_acc, e.clutch_torque]
            .iter()
            .all(|v| v.is_finite());
        if finite && ok {
            Ok(e)
        } else {
            Err(SimError::Integration {
                time: s.t,
                reason: "non-finite state or ergometer dynamics".into(),
            })
        }
    }

    /// The state derivatives ẋ = [q̇26, q̈26, ω_shaft, ω̇] at the current (t, x, mode) (m/s,
    /// m/s², rad/s, rad/s²).
    pub fn me_derivatives(&mut self) -> Result<[f64; ME_NX], SimError> {
        let e = self.me_eval()?;
        Ok([self.state.v26, e.trolley_acc, e.shaft_speed, e.shaft_acc])
    }

    /// The event indicators at the current (t, x, mode) (rad/s or N·m): arms those below the
    /// band, and reports an indicator not yet armed one band lower, so that none is at zero
    /// where the master restarts after an event (module header).
    pub fn me_indicators(&mut self) -> Result<[f64; ME_NZ], SimError> {
        let e = self.me_eval()?;
        let g = self.ergo_model.indicators_of(&e);
        let mut z = [-1.0; ME_NZ];
        for (k, zk) in z.iter_mut().enumerate().take(g.len.min(ME_NZ)) {
            let band = ME_ARM_FRACTION * g.scale[k];
            if g.value[k] < -band {
                self.me_armed[k] = true;
            }
            // an indicator not yet armed is reported one band lower (module header, "Restart
            // away from zero"); arming happens only below −band, so the jump keeps the sign
            *zk = if self.me_armed[k] {
                g.value[k]
            } else {
                g.value[k] - band
            };
        }
        if z.iter().any(|v| v.is_nan()) {
            return Err(SimError::Integration {
                time: self.state.t,
                reason: "non-finite switching indicator".into(),
            });
        }
        Ok(z)
    }

    /// Whether each indicator of the mode is armed (module header).
    pub fn me_armed(&self) -> [bool; ME_NZ] {
        let mut a = [false; ME_NZ];
        a.copy_from_slice(&self.me_armed[..ME_NZ]);
        a
    }

    /// Arms the indicators of the mode from their values at the current (t, x).
    fn me_arm_all(&mut self) -> Result<(), SimError> {
        self.me_armed = [false; MAX_INDICATORS];
        self.me_indicators().map(|_| ())
    }

    /// Called at initialisation: arms the indicators at the start.
    pub fn me_start(&mut self) -> Result<(), SimError> {
        self.me_supported()?;
        self.me_motion = None;
        self.me_arm_all()
    }

    /// The event update at the current (t, x): the first armed indicator that is ≥ 0 fires
    /// (none: nothing changes), then the cascade (module header).
    pub fn me_event(&mut self) -> Result<MeEvent, SimError> {
        let mut report = MeEvent::default();
        let e = self.me_eval()?;
        let g = self.ergo_model.indicators_of(&e);
        let fire = (0..g.len.min(ME_NZ)).find(|&k| self.me_armed[k] && g.value[k] >= 0.0);
        let Some(mut k) = fire else {
            return Ok(report);
        };
        let (mut e, mut g) = (e, g);
        loop {
            if report.n > MAX_CASCADE {
                return Err(SimError::Integration {
                    time: self.state.t,
                    reason: "air-brake mode chattering".into(),
                });
            }
            let mut before = self.state;
            before.omega = e.shaft_speed;
            let after = switched(&before, &e, g.target[k]);
            report.switches[report.n] = MeSwitch {
                time: before.t,
                from: before.mode,
                to: after.mode,
            };
            report.n += 1;
            self.state = ErgoState {
                h_next: self.state.h_next,
                ..after
            };
            e = self.me_eval()?;
            g = self.ergo_model.indicators_of(&e);
            match (0..g.len.min(ME_NZ)).find(|&j| g.value[j] > CASCADE_THRESHOLD * g.scale[j]) {
                Some(j) => k = j,
                None => break,
            }
        }
        self.me_arm_all()?;
        Ok(report)
    }

    /// The outputs at the current (t, x, mode): kinematics, ergometer and inverse dynamics.
    pub fn me_evaluate_outputs(&mut self) -> Result<StepInfo, SimError> {
        let (k, m) = self.me_motion()?;
        let mut info = StepInfo::default();
        self.evaluate_outputs(&k, &m, &mut info)?;
        Ok(info)
    }
}
