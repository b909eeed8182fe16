//! AirBrakeErgometer: the trolley and air brake of the monolith, driven by the tip motion that
//! another model gives at the communication points.
//!
//! One communication step [t0, t0 + h]:
//! 1. the inputs at t0 are checked: finite; `coupling.paddlerMass` (when connected, ≠ 0)
//!    equal to the parameter `athlete.totalMass` to 1e-9 relative; every tip position within
//!    `coupling.maxTipJump` of where the previous step's extension put it at t0 (a larger jump
//!    is a wiring error or a motion the rope cannot follow in one step);
//! 2. [`TaylorSource`] extends the tip motion and Σ m a_x over the step (module
//!    [`super`]);
//! 3. the freewheels are made consistent with the motion at t0
//!    ([`ErgometerModel::make_consistent`]): the inputs at t0 differ from the previous step's
//!    extension by the coupling error, and a switch crossed in that jump (a pulley now faster
//!    than the shaft, a clutch torque now negative) happens at t0;
//! 4. the monolith's [`HybridIntegrator`] advances q26, q̇26, q29, ω to t0 + h with the mode
//!    switches located inside the step, exactly as in the monolith;
//! 5. the outputs at t0 + h come from [`ErgometerModel::evaluate`] with the extension at
//!    t0 + h: they depend on the inputs at the step start only (no direct feedthrough).
//!
//! The initial state is the monolith's consistent start ([`ErgometerModel::initial_state`])
//! for the tip motion of the inputs at the start time.

use serde::{Deserialize, Serialize};

use nalgebra::Vector3;

use super::{tip_signal, CouplingInputs, ERGOMETER_INPUTS, MASS_SIGNAL, MOMENTUM_SIGNAL};
use crate::error::SimError;
use crate::forward_dynamics::ergometer::{ErgoState, ErgometerModel};
use crate::forward_dynamics::integrator::HybridIntegrator;
use crate::inverse_kinematics::motion::{MotionSource, PaddlerMotion};
use crate::outputs::Outputs;
use crate::params::Params;
use crate::simulation::{
    fill_ergometer_outputs, first_fixed_difference, next_generation, ModeSwitch, StepInfo,
    WARN_RAIL, WARN_ROPE_SLACK,
};

/// Relative tolerance of the mass consistency check.
pub const MASS_TOLERANCE: f64 = 1e-9;

/// The tip motion and Σ m a_x extended from their values (and derivatives) at `t0` by Taylor
/// polynomials (module [`super`]); relative to T, W's axes.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct TaylorSource {
    /// Time of the inputs [s].
    pub t0: f64,
    /// Tip positions [m], `[right, left]`.
    pub pos: [[f64; 3]; 2],
    /// Tip velocities [m/s].
    pub vel: [[f64; 3]; 2],
    /// Tip accelerations [m/s²].
    pub acc: [[f64; 3]; 2],
    /// Tip jerks (first derivative of the acceleration inputs, 0 when not given) [m/s³].
    pub jerk: [[f64; 3]; 2],
    /// Tip snaps (second derivative of the acceleration inputs) [m/s⁴].
    pub snap: [[f64; 3]; 2],
    /// Paddler-and-paddle mass [kg].
    pub mass: f64,
    /// Σ m a_x and its first two time derivatives [N, N/s, N/s²].
    pub momentum: [f64; 3],
}

impl TaylorSource {
    /// The extension of the inputs `u` (ERGOMETER_INPUTS order) at `t0` [s], with the mass
    /// `mass` [kg].
    pub fn new(t0: f64, u: &CouplingInputs, mass: f64) -> Self {
        let mut s = Self {
            t0,
            mass,
            ..Self::default()
        };
        for side in 0..2 {
            for k in 0..3 {
                let i = tip_signal(side, k);
                s.pos[side][k] = u.value[i];
                s.vel[side][k] = u.value[i + 3];
                s.acc[side][k] = u.value[i + 6];
                if u.has_d1[i + 6] {
                    s.jerk[side][k] = u.d1[i + 6];
                }
                if u.has_d2[i + 6] {
                    s.snap[side][k] = u.d2[i + 6];
                }
            }
        }
        let m = MOMENTUM_SIGNAL;
        s.momentum = [
            u.value[m],
            if u.has_d1[m] { u.d1[m] } else { 0.0 },
            if u.has_d2[m] { u.d2[m] } else { 0.0 },
        ];
        s
    }

    /// The extended motion at `t` [s] (any t: the polynomials extend both ways).
    pub fn at(&self, t: f64) -> PaddlerMotion {
        let s = t - self.t0;
        let (s2, s3, s4) = (s * s / 2.0, s * s * s / 6.0, s * s * s * s / 24.0);
        let mut m = PaddlerMotion {
            t,
            tip_pos: [Vector3::zeros(); 2],
            tip_vel: [Vector3::zeros(); 2],
            tip_acc: [Vector3::zeros(); 2],
            mass: self.mass,
            mass_acc_x: self.momentum[0] + self.momentum[1] * s + self.momentum[2] * s2,
        };
        for side in 0..2 {
            for k in 0..3 {
                let (p, v, a, j, n) = (
                    self.pos[side][k],
                    self.vel[side][k],
                    self.acc[side][k],
                    self.jerk[side][k],
                    self.snap[side][k],
                );
                m.tip_pos[side][k] = p + v * s + a * s2 + j * s3 + n * s4;
                m.tip_vel[side][k] = v + a * s + j * s2 + n * s3;
                m.tip_acc[side][k] = a + j * s + n * s2;
            }
        }
        m
    }
}

impl MotionSource for TaylorSource {
    fn motion(&mut self, t: f64) -> Result<PaddlerMotion, SimError> {
        if !t.is_finite() {
            return Err(SimError::Integration {
                time: t,
                reason: "motion requested at a non-finite time".into(),
            });
        }
        Ok(self.at(t))
    }
}

/// Complete, plain state of an [`ErgometerSimulation`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ErgoSnapshot {
    /// Format version ([`ERGO_SNAPSHOT_VERSION`]).
    pub ergo_version: u32,
    /// Parameters in force.
    pub params: Params,
    /// Start time [s].
    pub start_time: f64,
    /// Inputs at the start.
    pub initial_inputs: CouplingInputs,
    /// Latest inputs.
    pub inputs: CouplingInputs,
    /// Trolley and air-brake state.
    pub state: ErgoState,
    /// Extension used by the last step.
    pub extension: Option<TaylorSource>,
    /// Excursion flags (rope slack, rail).
    pub excursions: [bool; 2],
    /// Outputs at the current time.
    pub outputs: Outputs,
}

/// Version of [`ErgoSnapshot`].
pub const ERGO_SNAPSHOT_VERSION: u32 = 1;

/// The ergometer side of the split system (the AirBrakeErgometer FMU's physics).
#[derive(Debug, Clone)]
pub struct ErgometerSimulation {
    params: Params,
    model: ErgometerModel,
    integrator: HybridIntegrator,
    start_time: f64,
    initial_inputs: CouplingInputs,
    inputs: CouplingInputs,
    state: ErgoState,
    extension: Option<TaylorSource>,
    excursions: [bool; 2],
    outputs: Outputs,
    generation: u64,
}

impl ErgometerSimulation {
    /// Builds the ergometer at `t0` [s] with validated parameters (`athlete.totalMass` > 0)
    /// and the inputs `inputs` at `t0` (ERGOMETER_INPUTS order, finite). The consistency of
    /// the inputs with this side (the mass) is checked by [`ErgometerSimulation::set_inputs`]
    /// and before every step, not here: outputs can be computed (for a master's
    /// initialisation) while the inputs are still being connected.
    pub fn new(params: Params, t0: f64, inputs: &CouplingInputs) -> Result<Self, SimError> {
        params.validate()?;
        if params.coupling.total_mass.is_nan() || params.coupling.total_mass <= 0.0 {
            return Err(SimError::InvalidParameter {
                name: "athlete.totalMass".into(),
                reason: format!(
                    "the mass of the paddler and paddle carried by the trolley must be > 0, got {}",
                    params.coupling.total_mass
                ),
            });
        }
        if !t0.is_finite() {
            return Err(SimError::InvalidInput {
                name: "startTime".into(),
                value: t0,
            });
        }
        let model = ErgometerModel::new(&params)?;
        let mut sim = Self {
            params,
            model,
            integrator: HybridIntegrator::new(),
            start_time: t0,
            initial_inputs: *inputs,
            inputs: *inputs,
            state: ErgoState::default(),
            extension: None,
            excursions: [false; 2],
            outputs: Outputs::default(),
            generation: 0,
        };
        sim.state.t = t0;
        inputs.check(&ERGOMETER_INPUTS)?;
        let m0 = TaylorSource::new(t0, inputs, params.coupling.total_mass).at(t0);
        sim.state = sim.model.initial_state(&m0);
        sim.state.t = t0;
        let mut info = StepInfo::default();
        sim.evaluate_outputs(&m0, &mut info);
        Ok(sim)
    }

    /// Parameters in force.
    pub fn params(&self) -> &Params {
        &self.params
    }

    /// Current time [s].
    pub fn time(&self) -> f64 {
        self.state.t
    }

    /// Trolley and air-brake state.
    pub fn ergo_state(&self) -> &ErgoState {
        &self.state
    }

    /// Outputs at the current time.
    pub fn outputs(&self) -> &Outputs {
        &self.outputs
    }

    /// Generation number of the outputs (as [`crate::Simulation::outputs_generation`]).
    pub fn outputs_generation(&self) -> u64 {
        self.generation
    }

    /// The inputs in force.
    pub fn inputs(&self) -> &CouplingInputs {
        &self.inputs
    }

    /// Checks the inputs at the current time (module header, step 1) without keeping them.
    pub fn check_inputs(&self, u: &CouplingInputs) -> Result<(), SimError> {
        u.check(&ERGOMETER_INPUTS)?;
        let t = self.state.t;
        let m_in = u.value[MASS_SIGNAL];
        let m = self.params.coupling.total_mass;
        if m_in != 0.0 && (m_in - m).abs() > MASS_TOLERANCE * m {
            return Err(SimError::Coupling {
                time: t,
                reason: format!(
                    "the input coupling.paddlerMass = {m_in} kg (the paddler side's \
                     athlete.totalMass) differs from this side's parameter athlete.totalMass \
                     = {m} kg: both sides must carry the same paddler-and-paddle mass"
                ),
            });
        }
        if let Some(ext) = &self.extension {
            let pred = ext.at(t);
            let limit = self.params.coupling.max_tip_jump;
            for side in 0..2 {
                for k in 0..3 {
                    let i = tip_signal(side, k);
                    let d = u.value[i] - pred.tip_pos[side][k];
                    if d.abs() > limit {
                        return Err(SimError::Coupling {
                            time: t,
                            reason: format!(
                                "the input {} = {} m lies {d:.6} m from where the tip motion \
                                 of the previous step put it ({} m), more than \
                                 coupling.maxTipJump = {limit} m: the tip inputs jump (a \
                                 wrong connection, or a motion the rope cannot follow in one \
                                 communication step)",
                                ERGOMETER_INPUTS[i], u.value[i], pred.tip_pos[side][k]
                            ),
                        });
                    }
                }
            }
        }
        Ok(())
    }

    /// Sets the inputs for the coming step after checking them; nothing changes on error.
    pub fn set_inputs(&mut self, u: &CouplingInputs) -> Result<(), SimError> {
        self.check_inputs(u)?;
        self.inputs = *u;
        Ok(())
    }

    /// Replaces the parameters at a communication point: only the tunable ones (brake
    /// p0..p2, bungee a1..a3) may differ; any other change is refused naming it.
    pub fn set_params(&mut self, params: Params) -> Result<(), SimError> {
        params.validate()?;
        if let Some(name) = first_fixed_difference(&self.params, &params) {
            return Err(SimError::InvalidParameter {
                name: name.into(),
                reason: "fixed after initialisation; only brake.p0..p2 and bungee.a1..a3 are \
                         tunable"
                    .into(),
            });
        }
        self.model = ErgometerModel::new(&params)?;
        self.params = params;
        Ok(())
    }

    /// The longest communication step [s]: the monolith's bound
    /// ([`crate::simulation::max_step_for`] of `solver.kinematicsStep`), so that both sides of
    /// the split system take the same steps.
    pub fn max_step(&self) -> f64 {
        crate::simulation::max_step_for(self.params.solver.kinematics_step)
    }

    /// Advances by one communication step `h` [s] > 0, at most [`Self::max_step`], with the
    /// inputs in force (checked first: nothing changes when they do not fit).
    pub fn step(&mut self, h: f64) -> Result<StepInfo, SimError> {
        if !(h.is_finite() && h > 0.0) {
            return Err(SimError::Integration {
                time: self.state.t,
                reason: format!("communication step must be finite and > 0, got {h}"),
            });
        }
        let max = self.max_step();
        if h > max {
            return Err(SimError::Integration {
                time: self.state.t,
                reason: format!(
                    "a communication step of {h} s is longer than the {max} s of one step"
                ),
            });
        }
        self.check_inputs(&self.inputs)?;
        let t_end = self.state.t + h;
        let mut source =
            TaylorSource::new(self.state.t, &self.inputs, self.params.coupling.total_mass);
        let mut info = StepInfo::default();
        // The inputs at the step start differ from the previous step's extension by the
        // coupling error: a freewheel constraint may have been crossed in that jump (a pulley
        // now faster than the shaft, a clutch torque now negative), which the integrator's
        // event location, looking for crossings inside the step, would miss.
        let before = self.state.mode;
        let x = &self.state;
        let x = [x.q26, x.v26, x.q29, x.omega];
        let m0 = source.at(self.state.t);
        if self.model.make_consistent(&mut self.state, &m0) {
            info.switches[0] = ModeSwitch {
                time: self.state.t,
                from: before.code(),
                to: self.state.mode.code(),
                state: x,
            };
            info.n_switches = 1;
        }
        let report = self
            .integrator
            .advance(&self.model, &mut self.state, &mut source, t_end)?;
        info.record_switches(&report);
        self.extension = Some(source);
        self.evaluate_outputs(&source.at(t_end), &mut info);
        if !self.outputs.trolley_acceleration.is_finite() {
            return Err(SimError::Integration {
                time: t_end,
                reason: "non-finite outputs".into(),
            });
        }
        Ok(info)
    }

    fn evaluate_outputs(&mut self, m: &PaddlerMotion, info: &mut StepInfo) {
        let e = self.model.evaluate(&self.state, m);
        self.generation = next_generation();
        let o = &mut self.outputs;
        fill_ergometer_outputs(o, &self.state, &e);
        for side in 0..2 {
            o.tip_position[side] = e.tip_position[side].into();
        }
        o.coupling.total_mass = m.mass;
        o.coupling.momentum_rate_x = m.mass_acc_x;
        let g = &self.params.geometry;
        let flags = [
            o.rope_slack,
            o.trolley_position < g.rail_min || o.trolley_position > g.rail_max,
        ];
        for (n, (&now, bit)) in flags.iter().zip([WARN_ROPE_SLACK, WARN_RAIL]).enumerate() {
            if now && !self.excursions[n] {
                info.warnings |= bit;
            }
            self.excursions[n] = now;
        }
    }

    /// Complete state as plain data.
    pub fn snapshot(&self) -> ErgoSnapshot {
        ErgoSnapshot {
            ergo_version: ERGO_SNAPSHOT_VERSION,
            params: self.params,
            start_time: self.start_time,
            initial_inputs: self.initial_inputs,
            inputs: self.inputs,
            state: self.state,
            extension: self.extension,
            excursions: self.excursions,
            outputs: self.outputs,
        }
    }

    /// Restores a state taken by [`ErgometerSimulation::snapshot`].
    pub fn restore(&mut self, s: &ErgoSnapshot) -> Result<(), SimError> {
        if s.ergo_version != ERGO_SNAPSHOT_VERSION {
            return Err(SimError::State(format!(
                "ergometer snapshot version {} is not supported (expected {ERGO_SNAPSHOT_VERSION})",
                s.ergo_version
            )));
        }
        if s.params != self.params {
            *self = Self::new(s.params, s.start_time, &s.initial_inputs)?;
        }
        self.start_time = s.start_time;
        self.initial_inputs = s.initial_inputs;
        self.inputs = s.inputs;
        self.state = s.state;
        self.extension = s.extension;
        self.excursions = s.excursions;
        self.outputs = s.outputs;
        self.generation = next_generation();
        Ok(())
    }
}
