//! The split FMUs' tables: the monolith's entries of each side (the [`Side`] column of the
//! line: same names, value references, units and accessors) plus the coupling signals (inputs
//! from 100, the ergometer's parameters from 1800, the paddler's outputs from 5900), after
//! `docs/MODEL.md` section 11, "The FMU".

use super::lines::{field, output, Builder, AXES, E, INDEP, P, SIDES};
use super::{
    default_paddler_motion, default_params, table, Access, Api, Causality, Desc, ModelKind, Side,
    Start, VarType, Variability, Variable, VR_COUPLING_INPUT_BASE, VR_COUPLING_OUTPUT_BASE,
    VR_COUPLING_PARAMETER_BASE, VR_OUTPUT_BASE, VR_PARAMETER_BASE,
};
use crate::inverse_kinematics::motion::TrolleyResponse;
use crate::outputs::Outputs;
use crate::params::Params;

pub use crate::params::{MAX_TIP_JUMP, TOTAL_MASS};

/// A start value rounded to 1e-9 of its unit (start values are a default, and the rounding
/// keeps the description independent of the last bits of the inverse kinematics).
fn rounded(x: f64) -> f64 {
    (x * 1e9).round() / 1e9
}

const KIND_SUFFIX: [&str; 3] = ["position", "velocity", "acceleration"];
const KIND_UNIT: [&str; 3] = ["m", "m/s", "m/s2"];

/// Name of a relative tip signal: `tip.right.relative.x`, `tip.left.relative.velocity.z`…
fn tip_name(side: usize, kind: usize, axis: usize) -> String {
    let s = if side == 0 { "right" } else { "left" };
    match kind {
        0 => format!("tip.{s}.relative.{}", AXES[axis]),
        _ => format!("tip.{s}.relative.{}.{}", KIND_SUFFIX[kind], AXES[axis]),
    }
}

impl Builder {
    /// Copies an entry of the monolith's table (keeping its value reference).
    fn copy(&mut self, v: &Variable) {
        assert!(
            v.vr >= self.next_vr,
            "copied entries must come in table order"
        );
        self.next_vr = v.vr + 1;
        // the split models are Co-Simulation only: no continuous states
        self.vars.push(Variable {
            state: None,
            ..v.clone()
        });
    }

    /// A coupling input (Real, continuous) of slot `index` with start value `start`.
    fn signal(
        &mut self,
        side: Side,
        name: &str,
        unit: &'static str,
        start: f64,
        desc: Desc,
        index: usize,
    ) {
        let (ty, c, v) = (VarType::Real, Causality::Input, Variability::Continuous);
        self.push(
            side,
            name,
            ty,
            c,
            v,
            Start::Real(start),
            unit,
            desc,
            Access::Signal(index),
            index,
        );
    }
}

/// The table of a split model (`kind` is Paddler or Ergometer).
pub(super) fn build_split_table(kind: ModelKind) -> Vec<Variable> {
    let side = if kind == ModelKind::Ergometer {
        Side::Ergometer
    } else {
        Side::Paddler
    };
    let mono = table();
    let mut b = Builder::new();
    let of = |c: Causality| {
        mono.iter()
            .filter(move |v| v.causality == c && v.side == side)
    };
    of(Causality::Input).for_each(|v| b.copy(v));
    b.group(VR_COUPLING_INPUT_BASE);
    match side {
        Side::Ergometer => ergometer_inputs(&mut b),
        Side::Paddler => paddler_inputs(&mut b),
    }
    b.group(VR_PARAMETER_BASE);
    of(Causality::Parameter).for_each(|v| b.copy(v));
    if side == Side::Ergometer {
        b.group(VR_COUPLING_PARAMETER_BASE);
        ergometer_parameters(&mut b, kind);
    }
    b.group(VR_OUTPUT_BASE);
    for v in of(Causality::Output) {
        b.copy(v);
        let last = b.vars.last_mut().expect("just pushed");
        last.depends_on = last.feedthrough.inputs();
    }
    if side == Side::Paddler {
        b.group(VR_COUPLING_OUTPUT_BASE);
        paddler_outputs(&mut b);
    }
    b.vars
}

/// AirBrakeErgometer's inputs: the tip kinematics relative to T, the momentum rate and the
/// paddler's mass, started at the default paddler's motion at t = 0.
#[rustfmt::skip]
fn ergometer_inputs(b: &mut Builder) {
    let m0 = default_paddler_motion();
    for side in 0..2 {
        for (k, motion) in [m0.tip_pos, m0.tip_vel, m0.tip_acc].iter().enumerate() {
            for axis in 0..3 {
                let i = crate::coupling::tip_signal(side, axis) + 3 * k;
                b.signal(E, &tip_name(side, k, axis), KIND_UNIT[k], rounded(motion[side][axis]), format!("{} paddle-tip {} relative to the trolley frame T, {} (connect to KayakPaddler's output of the same name; the derivatives of the accelerations, when given, extend the motion inside the step)", SIDES[side], KIND_SUFFIX[k], AXES[axis]).into(), i);
            }
        }
    }
    b.signal(E, "athlete.momentumRate.x", "N", rounded(m0.mass_acc_x), "Sum of m_b a_b,x of the paddler and paddle relative to T (connect to KayakPaddler's athlete.momentumRate.x; its derivatives, when given, extend it inside the step, else it is held)".into(), crate::coupling::MOMENTUM_SIGNAL);
    b.signal(E, "coupling.paddlerMass", "kg", 0.0, format!("Paddler-and-paddle mass reported by the paddler side (connect to KayakPaddler's {TOTAL_MASS}): it must equal the parameter {TOTAL_MASS}; 0 = not connected, no check").into(), crate::coupling::MASS_SIGNAL);
}

/// KayakPaddler's inputs: the trolley's motion and the rope forces on the tips
/// ([`TrolleyResponse::NAMES`]), used at once (direct feedthrough).
#[rustfmt::skip]
fn paddler_inputs(b: &mut Builder) {
    let d = Params::default();
    for (i, name) in TrolleyResponse::NAMES.iter().enumerate() {
        let (unit, start, desc) = match i {
            0 => ("m", d.initial.trolley_position, "Trolley position q26 along W x (connect to the ergometer's trolley.position)".to_string()),
            1 => ("m/s", 0.0, "Trolley velocity (connect to the ergometer's trolley.velocity)".to_string()),
            2 => ("m/s2", 0.0, "Trolley acceleration (connect to the ergometer's trolley.acceleration)".to_string()),
            _ => ("N", 0.0, format!("Rope force on the {} paddle tip, {} in W (connect to the ergometer's output of the same name)", if i < 6 { "right" } else { "left" }, AXES[(i - 3) % 3])),
        };
        b.signal(P, name, unit, start, format!("{desc}; used by the inverse dynamics at once (direct feedthrough)").into(), i);
    }
}

/// AirBrakeErgometer's coupling parameters (1800).
#[rustfmt::skip]
fn ergometer_parameters(b: &mut Builder, kind: ModelKind) {
    let total = default_params(kind).coupling.total_mass;
    b.real(E, TOTAL_MASS, "kg", Variability::Fixed, super::Check::NonNegative, field!(coupling.total_mass), format!("Mass of the paddler and paddle carried by the trolley (must equal KayakPaddler's output {TOTAL_MASS})")).start = Start::Real(total);
    b.real(E, MAX_TIP_JUMP, "m", Variability::Fixed, super::Check::Positive, field!(coupling.max_tip_jump), Desc::mention("Largest distance between a tip position input and where the previous step's extension of the tip motion put it; beyond it ", Api::DoStep, " refuses the inputs"));
}

/// KayakPaddler's coupling outputs (5900): the tip kinematics relative to T, the momentum
/// rate and the mass, none of which depends on an input (prescribed motion).
#[rustfmt::skip]
fn paddler_outputs(b: &mut Builder) {
    for side in 0..2 {
        for axis in 0..3 {
            let mut vrs = [0; 3];
            for (k, vr) in vrs.iter_mut().enumerate() {
                let get: fn(&Outputs, usize) -> f64 = match k {
                    0 => |o, i| o.coupling.tip_position[i / 3][i % 3],
                    1 => |o, i| o.coupling.tip_velocity[i / 3][i % 3],
                    _ => |o, i| o.coupling.tip_acceleration[i / 3][i % 3],
                };
                *vr = b.out(P, &tip_name(side, k, axis), KIND_UNIT[k], INDEP, (get, 3 * side + axis), format!("{} paddle-tip {} relative to the trolley frame T, {} (prescribed motion: depends on no input)", SIDES[side], KIND_SUFFIX[k], AXES[axis]));
            }
            b.derivative(vrs[0], vrs[1]);
            b.derivative(vrs[1], vrs[2]);
        }
    }
    b.out(P, "athlete.momentumRate.x", "N", INDEP, output!(coupling.momentum_rate_x), "Sum of m_b a_b,x of the paddler and paddle relative to T: the root row of the tree's inverse dynamics, the paddler's term of the trolley equation (prescribed motion: depends on no input)");
    b.out(P, TOTAL_MASS, "kg", INDEP, output!(coupling.total_mass), "Mass of the paddler and paddle (from the anthropometry and paddle.mass; the ergometer side's parameter athlete.totalMass must equal it)");
    if let Some(v) = b.vars.last_mut() {
        v.variability = Variability::Discrete;
    }
}
