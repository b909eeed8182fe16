//! The variable tables of the FMUs: names, value references, types, causality,
//! variability, initial, start values, units, descriptions and the accessors into
//! [`Params`], [`TaskInputs`], [`CouplingInputs`] and [`Outputs`].
//!
//! Contents:
//! - `lines`: the table's lines, one declarative line per variable or family (name, type,
//!   unit, causality, variability, start, range, description, accessor, split side,
//!   feedthrough, validation check), and why they are method calls;
//! - `split`: the split FMUs' tables, the monolith's lines of each [`Side`] plus the
//!   coupling signals;
//! - this module: the table's types, the lookups (value reference, name), the accessors'
//!   helpers, the per-dialect words ([`Dialect`], [`Api`], [`log_categories`]) and the GUIDs;
//! - `xml`: the FMI 2.0 `modelDescription.xml` and the elements the FMI 3.0 one
//!   ([`crate::description3`]) shares;
//! - `page`: the documentation pages, in the words of each standard.
//!
//! One builder makes the tables of the three models of the library ([`ModelKind`]): the
//! monolith KayakErgometer ([`table`]) and the two sides of the split system,
//! KayakPaddler and AirBrakeErgometer ([`table_of`]). A split table copies the monolith's
//! entries of its side (the [`Side`] column: same names, value references, units and
//! accessors) and adds the coupling signals (inputs from 100, the ergometer's parameters
//! from 1800, the paddler's outputs from 5900). Each model has its own description, GUID and
//! documentation page; the functions without `_of` are the monolith's.
//!
//! Everything public about the FMU's variables comes from [`table`]:
//! - the get/set dispatch of the FMI layer ([`crate::fmi2`]) looks value references up here
//!   and calls the entry's accessor (plain function pointers with an index: no allocation);
//! - `modelDescription.xml` ([`model_description_xml`]) is written from it with quick-xml,
//!   including the unit definitions and the ModelStructure;
//! - the GUID ([`guid`]) is a 128-bit FNV-1a hash of that XML written with an empty GUID;
//! - the HTML documentation pages ([`documentation_html`], [`documentation_page`]);
//! - the native CSV output of the command-line tools ([`output_names`], [`output_values`]).
//!
//! Value references are unique across types and grouped: inputs from 1, parameters from
//! 1000, outputs from 5000, and within those by topic (athlete 1000, geometry 1100, tasks
//! 1200, IK and joint ranges 1300, ergometer 1400, initial state 1500, solver 1600, contact
//! weights 1700, Fourier coefficients c6..c21 of harmonics 3..10 4000; trolley and brake
//! 5000, forces 5100, tips and centre of mass 5200, landmarks 5300, joints 5400, power 5600,
//! diagnostics 5700), each group numbered in table order, so that adding a variable to one
//! group leaves the others' references unchanged. The table is built once per process on
//! first use (lazily initialised, afterwards immutable, released at unload).
//!
//! Public names follow `docs/MODEL.md` section 11, "The FMU"
//! (`variableNamingConvention="structured"`). Each name is spelled once, in its line
//! (`lines`), except the names that [`Params::validate`] reports: the physics validates its
//! own parameters and must not import this table (the imports form a DAG, see the crate
//! docs), so `params` names them too, and a test holds the two together (every Real
//! parameter of the table, set to a value its [`Check`] column refuses, is refused under the
//! line's name).

use crate::ffi::unload::Releasable;
use crate::outputs::Outputs;
use crate::params::Params;
use crate::simulation::TaskInputs;

use crate::coupling::CouplingInputs;
pub use crate::coupling::ModelKind;
pub use split::{MAX_TIP_JUMP, TOTAL_MASS};

mod lines;
mod page;
mod split;
pub(crate) mod xml;

pub use page::documentation_page;

/// File name of the FMI 3.0 FMU (its description is written by [`crate::description3`]).
pub const FMU3_FILE: &str = "KayakErgometer3.fmu";

/// The FMU's model identifier (name of the shared library and of the `.fmu`).
pub const MODEL_IDENTIFIER: &str = "KayakErgometer";
/// The FMU's model name.
pub const MODEL_NAME: &str = "KayakErgometer";
/// Log categories declared in modelDescription.xml, in index order (see [`crate::fmi2`]).
pub const LOG_CATEGORIES: [(&str, &str); 4] = [
    (
        "logEvents",
        "Air-brake mode switches located inside fmi2DoStep or applied by fmi2NewDiscreteStates (time, modes)",
    ),
    (
        "logStatusWarning",
        "Warnings: unreachable task, inverse-kinematics branch jump, rope slack, seat lift, rail travel, fallbacks",
    ),
    (
        "logStatusError",
        "Errors: illegal calls, invalid values, failed steps (always reported)",
    ),
    ("logAll", "A trace of the main FMI calls; naming it in fmi2SetDebugLogging switches every category"),
];
/// The log categories in the words of `dialect` (FMI 3.0 has no Model Exchange, and its
/// functions are fmi3*), in the order of [`LOG_CATEGORIES`].
pub fn log_categories(dialect: Dialect) -> [(&'static str, &'static str); 4] {
    match dialect {
        Dialect::Fmi2 => LOG_CATEGORIES,
        Dialect::Fmi3 => [
            (
                "logEvents",
                "Air-brake mode switches located inside fmi3DoStep (time, modes)",
            ),
            LOG_CATEGORIES[1],
            LOG_CATEGORIES[2],
            ("logAll", "A trace of the main FMI calls; naming it in fmi3SetDebugLogging switches every category"),
        ],
    }
}
/// Default experiment: start time [s].
pub const DEFAULT_START_TIME: f64 = 0.0;
/// Default experiment: stop time [s].
pub const DEFAULT_STOP_TIME: f64 = 10.0;
/// Default experiment: communication step size [s].
pub const DEFAULT_STEP_SIZE: f64 = 0.001;
/// Default experiment: tolerance [-].
pub const DEFAULT_TOLERANCE: f64 = 1e-6;

/// First value reference of the inputs.
pub const VR_INPUT_BASE: u32 = 1;
/// First value reference of the parameters.
pub const VR_PARAMETER_BASE: u32 = 1000;
/// First value reference of the outputs.
pub const VR_OUTPUT_BASE: u32 = 5000;
/// First value reference of the Fourier coefficients c6..c21 (harmonics 3..10).
pub const VR_HIGHER_HARMONICS_BASE: u32 = 4000;
/// Index of `task.file` among the String parameters.
pub const STRING_TASK_FILE: usize = 0;
/// Start value of `task.file`.
pub const DEFAULT_TASK_FILE: &str = "";

/// FMI base type of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VarType {
    /// fmi2Real (f64).
    Real,
    /// fmi2Integer (i32).
    Integer,
    /// fmi2Boolean.
    Boolean,
    /// fmi2String (held by the FMU instance, not by [`Params`]).
    String,
}

/// FMI causality.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    /// A parameter (set before initialisation; tunable ones also at communication points).
    Parameter,
    /// An input (the seven task signals).
    Input,
    /// An output.
    Output,
}

/// FMI variability.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    /// Fixed after initialisation.
    Fixed,
    /// Changeable at communication points.
    Tunable,
    /// Discrete-time (changes only at events or communication points).
    Discrete,
    /// Continuous-time.
    Continuous,
}

/// FMI `initial` attribute (absent for inputs).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Initial {
    /// The start value is used.
    Exact,
    /// Computed by the FMU during initialisation.
    Calculated,
}

/// How an entry reads and writes its value. Accessors are plain function pointers called
/// with the entry's index (an array slot, a task number, a coefficient number…).
#[derive(Clone, Copy)]
pub enum Access {
    /// Task input `index` of [`TaskInputs::value`].
    Input(usize),
    /// Coupling input `index` of [`CouplingInputs::value`] (the split FMUs).
    Signal(usize),
    /// A Real parameter.
    ParamReal(fn(&Params, usize) -> f64, fn(&mut Params, usize, f64)),
    /// An Integer parameter; the setter refuses out-of-range values with a reason.
    ParamInteger(
        fn(&Params, usize) -> i32,
        fn(&mut Params, usize, i32) -> Result<(), &'static str>,
    ),
    /// A Boolean parameter.
    ParamBoolean(fn(&Params, usize) -> bool, fn(&mut Params, usize, bool)),
    /// A String parameter, held by the caller (the FMU instance): `index` numbers the
    /// String parameters ([`STRING_TASK_FILE`]).
    ParamString,
    /// A Real output.
    OutReal(fn(&Outputs, usize) -> f64),
    /// An Integer output.
    OutInteger(fn(&Outputs, usize) -> i32),
    /// A Boolean output.
    OutBoolean(fn(&Outputs, usize) -> bool),
}

impl std::fmt::Debug for Access {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let s = match self {
            Access::Input(_) => "Input",
            Access::Signal(_) => "Signal",
            Access::ParamReal(..) => "ParamReal",
            Access::ParamInteger(..) => "ParamInteger",
            Access::ParamBoolean(..) => "ParamBoolean",
            Access::ParamString => "ParamString",
            Access::OutReal(_) => "OutReal",
            Access::OutInteger(_) => "OutInteger",
            Access::OutBoolean(_) => "OutBoolean",
        };
        f.write_str(s)
    }
}

/// A start value as declared in modelDescription.xml.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Start {
    /// No start value (outputs with initial="calculated").
    None,
    /// A Real start value.
    Real(f64),
    /// An Integer start value.
    Integer(i32),
    /// A Boolean start value.
    Boolean(bool),
    /// A String start value.
    String(&'static str),
}

/// One scalar variable of the FMU.
#[derive(Debug, Clone)]
pub struct Variable {
    /// Public (structured) name.
    pub name: String,
    /// Value reference (unique across types).
    pub vr: u32,
    /// Base type.
    pub var_type: VarType,
    /// Causality.
    pub causality: Causality,
    /// Variability.
    pub variability: Variability,
    /// `initial` attribute (None for inputs).
    pub initial: Option<Initial>,
    /// Start value.
    pub start: Start,
    /// Unit (one of [`UNITS`]) for Reals.
    pub unit: Option<&'static str>,
    /// Display unit (`deg` for angles).
    pub display_unit: Option<&'static str>,
    /// Smallest allowed value (Integer parameters).
    pub min: Option<i32>,
    /// Largest allowed value (Integer parameters).
    pub max: Option<i32>,
    /// Human-readable description.
    pub description: String,
    /// Accessor.
    pub access: Access,
    /// Index passed to the accessor.
    pub index: usize,
    /// Value reference of the output holding this output's first time derivative (served by
    /// fmi2GetRealOutputDerivatives, order 1).
    pub derivative_vr: Option<u32>,
    /// Names of the inputs this output depends on directly (at the same instant); empty for
    /// every output of the monolith and the ergometer side.
    pub depends_on: &'static [&'static str],
    /// Model Exchange (the monolith only): the index of this variable in the continuous
    /// state vector x (see [`crate::simulation::ME_NX`]); its derivative is the output
    /// `derivative_vr`.
    pub state: Option<usize>,
    /// The FMU of the split pair that holds it (the split tables' own signals: theirs).
    pub side: Side,
    /// The check of a Real parameter ([`Params::validate`]); None for the others.
    pub check: Option<Check>,
    /// What it depends on at the same instant as a KayakPaddler output.
    pub feedthrough: Feedthrough,
    /// The FMI 3.0 words of the description when they differ (see [`Variable::description_in`]).
    fmi3_description: Option<String>,
}

impl Variable {
    /// The description in the words of `dialect` (the FMI function names it mentions).
    pub fn description_in(&self, dialect: Dialect) -> &str {
        match (dialect, &self.fmi3_description) {
            (Dialect::Fmi3, Some(d)) => d,
            _ => &self.description,
        }
    }

    /// Whether the variable may be set at a communication point (inputs, tunable parameters).
    pub fn settable_when_running(&self) -> bool {
        matches!(self.causality, Causality::Input)
            || (self.causality == Causality::Parameter && self.variability == Variability::Tunable)
    }
}

/// A unit declared in UnitDefinitions: name, SI base-unit exponents
/// (kg, m, s, rad) and factor to the base units, and an optional display unit (name, factor).
pub struct UnitDef {
    /// Unit name as used in the `unit` attribute.
    pub name: &'static str,
    /// Exponent of kg.
    pub kg: i32,
    /// Exponent of m.
    pub m: i32,
    /// Exponent of s.
    pub s: i32,
    /// Exponent of rad.
    pub rad: i32,
    /// Factor to the base units (value_in_base = factor · value).
    pub factor: f64,
    /// Display unit: name and factor (display = factor · value).
    pub display: Option<(&'static str, f64)>,
}

const DEG: f64 = 180.0 / std::f64::consts::PI;

/// Every unit used by the table.
pub const UNITS: [UnitDef; 20] = [
    unit("s", 0, 0, 1, 0, 1.0, None),
    unit("1/min", 0, 0, -1, 0, 1.0 / 60.0, None),
    unit("m", 0, 1, 0, 0, 1.0, None),
    unit("m/s", 0, 1, -1, 0, 1.0, None),
    unit("m/s2", 0, 1, -2, 0, 1.0, None),
    unit("rad", 0, 0, 0, 1, 1.0, Some(("deg", DEG))),
    unit("rad/s", 0, 0, -1, 1, 1.0, Some(("deg/s", DEG))),
    unit("rad/s2", 0, 0, -2, 1, 1.0, Some(("deg/s2", DEG))),
    unit("kg", 1, 0, 0, 0, 1.0, None),
    unit("kg.m2", 1, 2, 0, 0, 1.0, None),
    unit("N", 1, 1, -2, 0, 1.0, None),
    unit("N/m", 1, 0, -2, 0, 1.0, None),
    unit("N/m2", 1, -1, -2, 0, 1.0, None),
    unit("N/m3", 1, -2, -2, 0, 1.0, None),
    unit("N.s/m", 1, 0, -1, 0, 1.0, None),
    unit("N.m", 1, 2, -2, 0, 1.0, None),
    unit("N.m.s", 1, 2, -1, 0, 1.0, None),
    unit("N.m.s2", 1, 2, 0, 0, 1.0, None),
    unit("W", 1, 2, -3, 0, 1.0, None),
    unit("rev", 0, 0, 0, 1, 2.0 * std::f64::consts::PI, None),
];

const fn unit(
    name: &'static str,
    kg: i32,
    m: i32,
    s: i32,
    rad: i32,
    factor: f64,
    display: Option<(&'static str, f64)>,
) -> UnitDef {
    UnitDef {
        name,
        kg,
        m,
        s,
        rad,
        factor,
        display,
    }
}

/// Storage of the variable tables of the three models (index: `ModelKind as usize`): built
/// on first use, released when the library is unloaded ([`crate::ffi::unload`]).
pub(crate) static TABLES: [Releasable<Vec<Variable>>; 3] = [const { Releasable::new() }; 3];

/// The monolith's variable table (built once, then immutable), in modelDescription order.
pub fn table() -> &'static [Variable] {
    table_of(ModelKind::Monolith)
}

/// The variable table of model `kind`.
pub fn table_of(kind: ModelKind) -> &'static [Variable] {
    TABLES[kind as usize].get_or_init(|| match kind {
        ModelKind::Monolith => lines::build_table(),
        _ => split::build_split_table(kind),
    })
}

/// Storage of the dense value-reference indexes (`vr` → 1 + table position, 0: none), built
/// with the tables and released with them.
pub(crate) static VR_INDEXES: [Releasable<Vec<u16>>; 3] = [const { Releasable::new() }; 3];

fn vr_index(kind: ModelKind) -> &'static [u16] {
    VR_INDEXES[kind as usize].get_or_init(|| {
        let t = table_of(kind);
        let max = t.iter().map(|v| v.vr).max().unwrap_or(0) as usize;
        let mut index = vec![0u16; max + 1];
        for (i, v) in t.iter().enumerate() {
            index[v.vr as usize] = u16::try_from(i + 1).expect("fewer than 65535 variables");
        }
        index
    })
}

/// Position in the monolith's table of the entry with value reference `vr`, in O(1).
pub fn position(vr: u32) -> Option<usize> {
    position_of(ModelKind::Monolith, vr)
}

/// Position in the table of `kind` of the entry with value reference `vr`, in O(1) (a dense
/// index).
pub fn position_of(kind: ModelKind, vr: u32) -> Option<usize> {
    match vr_index(kind).get(vr as usize) {
        Some(&i) if i > 0 => Some(usize::from(i) - 1),
        _ => None,
    }
}

/// The monolith's entry with value reference `vr`, in O(1).
pub fn lookup(vr: u32) -> Option<&'static Variable> {
    lookup_of(ModelKind::Monolith, vr)
}

/// The entry of model `kind` with value reference `vr`, in O(1).
pub fn lookup_of(kind: ModelKind, vr: u32) -> Option<&'static Variable> {
    position_of(kind, vr).map(|i| &table_of(kind)[i])
}

/// The monolith's entry named `name`.
pub fn by_name(name: &str) -> Option<&'static Variable> {
    by_name_of(ModelKind::Monolith, name)
}

/// The entry of model `kind` named `name`.
pub fn by_name_of(kind: ModelKind, name: &str) -> Option<&'static Variable> {
    table_of(kind).iter().find(|v| v.name == name)
}

/// 1-based index of the variable in the ModelVariables list.
pub fn index_of(vr: u32) -> Option<usize> {
    position(vr).map(|i| i + 1)
}

/// The output variables, in table order.
pub fn outputs() -> impl Iterator<Item = &'static Variable> {
    table().iter().filter(|v| v.causality == Causality::Output)
}

/// Names of the outputs in table order: the columns after `time` of the native CSV output.
pub fn output_names() -> impl Iterator<Item = &'static str> {
    outputs().map(|v| v.name.as_str())
}

/// Number of outputs.
pub fn n_outputs() -> usize {
    outputs().count()
}

/// Writes every output value of `o` in table order into `buf` (Integer and Boolean as f64:
/// true = 1); stops at the shorter of the two.
pub fn output_values(o: &Outputs, buf: &mut [f64]) {
    for (slot, v) in buf.iter_mut().zip(outputs()) {
        *slot = match v.access {
            Access::OutReal(g) => g(o, v.index),
            Access::OutInteger(g) => f64::from(g(o, v.index)),
            Access::OutBoolean(g) => {
                if g(o, v.index) {
                    1.0
                } else {
                    0.0
                }
            }
            _ => f64::NAN,
        };
    }
}

/// Start values of the seven task inputs: the default Fourier tasks at t = 0
/// (c1 + c2 + c4), so that switching `task.source` to External with constant inputs starts
/// from the same pose.
pub fn default_inputs() -> TaskInputs {
    let p = Params::default();
    let mut inputs = TaskInputs::default();
    for (i, c) in p.task.coefficients.iter().enumerate() {
        inputs.value[i] = c[0] + c[1] + c[3];
    }
    inputs
}

/// Start values of the coupling inputs of model `kind` (zeros for the monolith).
pub fn default_signals(kind: ModelKind) -> CouplingInputs {
    let mut u = CouplingInputs::default();
    for v in table_of(kind) {
        if let (Access::Signal(i), Start::Real(x)) = (v.access, v.start) {
            u.value[i] = x;
        }
    }
    u
}

/// The default parameter set of model `kind`: [`Params::default`], with `athlete.totalMass`
/// the default paddler's mass for the ergometer side.
pub fn default_params(kind: ModelKind) -> Params {
    let mut p = Params::default();
    if kind == ModelKind::Ergometer {
        p.coupling.total_mass = default_paddler_motion().mass;
    }
    p
}

/// Reads the Real value of `v` from the parameters, inputs or outputs.
pub fn get_real(v: &Variable, p: &Params, inputs: &TaskInputs, o: Option<&Outputs>) -> Option<f64> {
    match v.access {
        Access::Input(i) => Some(inputs.value[i]),
        Access::ParamReal(g, _) => Some(g(p, v.index)),
        Access::OutReal(g) => o.map(|o| g(o, v.index)),
        _ => None,
    }
}

fn display_for(unit: Option<&'static str>) -> Option<&'static str> {
    unit.and_then(|u| UNITS.iter().find(|d| d.name == u))
        .and_then(|d| d.display.map(|x| x.0))
}

// ----------------------------------------------------------------------------------------
// The columns of a line that are not FMI attributes.

/// Which FMU of the split pair holds a monolith variable (a column of its line).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Side {
    /// KayakPaddler: tasks, inverse kinematics, inverse dynamics.
    Paddler,
    /// AirBrakeErgometer: trolley, bungee, friction, ropes, pulleys, air brake.
    Ergometer,
}

/// What a KayakPaddler output depends on at the same instant (a column of an output's line;
/// the monolith and AirBrakeErgometer have no direct feedthrough).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Feedthrough {
    /// On no input (the prescribed motion, the joint angles…).
    None,
    /// On `trolley.position` only (positions in W).
    Position,
    /// On the trolley's motion and the tip forces (the inverse dynamics).
    Response,
}

impl Feedthrough {
    /// The KayakPaddler inputs the output depends on at the same instant.
    pub fn inputs(self) -> &'static [&'static str] {
        use crate::inverse_kinematics::motion::TrolleyResponse;
        const POSITION: [&str; 1] = ["trolley.position"];
        match self {
            Feedthrough::None => &[],
            Feedthrough::Position => &POSITION,
            Feedthrough::Response => &TrolleyResponse::NAMES,
        }
    }
}

pub use crate::params::Check;

/// The FMI standard a text is written for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Dialect {
    /// FMI 2.0 (`fmi2GetReal`, `Real`, `Integer`).
    Fmi2,
    /// FMI 3.0 (`fmi3GetFloat64`, `Float64`, `Int32`).
    Fmi3,
}

/// The FMI functions that descriptions and documentation pages name, worded by each
/// [`Dialect`] (FMI 3.0 Co-Simulation has no input derivatives: its words say so).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Api {
    /// How the task inputs' derivatives are given, after "External".
    InputDerivatives,
    /// The call that sets the tolerance.
    SetupExperiment,
    /// The co-simulation step.
    DoStep,
    /// The output-derivative getter.
    GetOutputDerivatives,
}

impl Api {
    /// The words of `self` in `dialect`.
    pub fn words(self, dialect: Dialect) -> &'static str {
        use Dialect::{Fmi2, Fmi3};
        match (self, dialect) {
            (Api::InputDerivatives, Fmi2) => {
                "; derivatives of order 1 and 2 via fmi2SetRealInputDerivatives"
            }
            (Api::InputDerivatives, Fmi3) => {
                "; FMI 3.0 has no input derivatives: the FMU estimates them from the input history"
            }
            (Api::SetupExperiment, Fmi2) => "fmi2SetupExperiment",
            (Api::SetupExperiment, Fmi3) => "fmi3EnterInitializationMode",
            (Api::DoStep, Fmi2) => "fmi2DoStep",
            (Api::DoStep, Fmi3) => "fmi3DoStep",
            (Api::GetOutputDerivatives, Fmi2) => "fmi2GetRealOutputDerivatives",
            (Api::GetOutputDerivatives, Fmi3) => "fmi3GetOutputDerivatives",
        }
    }
}

/// The description column of a line: the FMI 2.0 words and, when it names an FMI
/// function, the FMI 3.0 words.
pub struct Desc {
    fmi2: String,
    fmi3: Option<String>,
}

impl Desc {
    /// `before`, the words of `api`, `after`, in each dialect.
    pub fn mention(before: &str, api: Api, after: &str) -> Desc {
        Desc {
            fmi2: format!("{before}{}{after}", api.words(Dialect::Fmi2)),
            fmi3: Some(format!("{before}{}{after}", api.words(Dialect::Fmi3))),
        }
    }
}

impl From<&str> for Desc {
    fn from(s: &str) -> Desc {
        Desc {
            fmi2: s.to_string(),
            fmi3: None,
        }
    }
}

impl From<String> for Desc {
    fn from(fmi2: String) -> Desc {
        Desc { fmi2, fmi3: None }
    }
}

/// First value reference of the coupling inputs of the split FMUs.
pub const VR_COUPLING_INPUT_BASE: u32 = 100;
/// First value reference of the coupling parameters (AirBrakeErgometer).
pub const VR_COUPLING_PARAMETER_BASE: u32 = 1800;
/// First value reference of the coupling outputs (KayakPaddler).
pub const VR_COUPLING_OUTPUT_BASE: u32 = 5900;

/// Whether the monolith's parameter or output `name` belongs to the ergometer side
/// (AirBrakeErgometer, the [`Side`] column of its line); every other one belongs to the
/// paddler side (KayakPaddler).
pub fn on_ergometer_side(name: &str) -> bool {
    by_name(name).is_some_and(|v| v.side == Side::Ergometer)
}

/// The default paddler's motion at t = 0 (the start values of AirBrakeErgometer's inputs and
/// of its `athlete.totalMass`): that of a default simulation at its start (the whole-cycle
/// resolution of the default tasks, as the KayakPaddler FMU computes it).
pub fn default_paddler_motion() -> crate::inverse_kinematics::motion::PaddlerMotion {
    let fallback = crate::inverse_kinematics::motion::PaddlerMotion {
        t: 0.0,
        tip_pos: [nalgebra::Vector3::zeros(); 2],
        tip_vel: [nalgebra::Vector3::zeros(); 2],
        tip_acc: [nalgebra::Vector3::zeros(); 2],
        mass: 0.0,
        mass_acc_x: 0.0,
    };
    match crate::simulation::Simulation::new(Params::default(), 0.0, None) {
        Ok(sim) => sim.evaluation().map(|e| e.motion).unwrap_or(fallback),
        Err(_) => fallback,
    }
}

// ----------------------------------------------------------------------------------------
// modelDescription.xml, GUID, documentation.

fn fmt_f64(v: f64) -> String {
    // Debug gives the shortest representation that round-trips, e.g. "0.35", "1e-12".
    format!("{v:?}")
}

/// The monolith's modelDescription.xml text with the given GUID.
pub fn model_description_with_guid(guid: &str) -> String {
    model_description_of_with_guid(ModelKind::Monolith, guid)
}

/// The modelDescription.xml text of model `kind` with the given GUID.
pub fn model_description_of_with_guid(kind: ModelKind, guid: &str) -> String {
    xml::write_model_description(kind, guid).expect("writing XML into a Vec cannot fail")
}

/// Storage of the GUIDs (as [`TABLES`]).
pub(crate) static GUIDS: [Releasable<String>; 3] = [const { Releasable::new() }; 3];

/// The monolith's GUID.
pub fn guid() -> &'static str {
    guid_of(ModelKind::Monolith)
}

/// The GUID of model `kind`: a 128-bit FNV-1a hash of its modelDescription.xml written with
/// an empty GUID, formatted `{xxxxxxxx-xxxx-xxxx-xxxx-xxxxxxxxxxxx}`.
pub fn guid_of(kind: ModelKind) -> &'static str {
    GUIDS[kind as usize].get_or_init(|| {
        // fmi2Instantiate asks for the GUID first: the value-reference index is built here
        // too, so that no later call allocates it
        vr_index(kind);
        let h = fnv1a_128(model_description_of_with_guid(kind, "").as_bytes());
        let s = format!("{h:032x}");
        format!(
            "{{{}-{}-{}-{}-{}}}",
            &s[0..8],
            &s[8..12],
            &s[12..16],
            &s[16..20],
            &s[20..32]
        )
    })
}

/// The monolith's complete modelDescription.xml (with the GUID).
pub fn model_description_xml() -> String {
    model_description_xml_of(ModelKind::Monolith)
}

/// The complete modelDescription.xml of model `kind` (with its GUID).
pub fn model_description_xml_of(kind: ModelKind) -> String {
    model_description_of_with_guid(kind, guid_of(kind))
}

/// The model whose GUID is `guid`.
pub fn kind_of_guid(guid: &str) -> Option<ModelKind> {
    ModelKind::ALL.into_iter().find(|k| guid_of(*k) == guid)
}

/// The description attribute of model `kind`.
pub(crate) fn model_text(kind: ModelKind) -> &'static str {
    match kind {
        ModelKind::Monolith => "Paddling on a kayak ergometer with a sliding seat-footrest trolley and an air brake (Begon & Sardain): prescribed kinematic tasks, inverse kinematics, trolley and air-brake dynamics with freewheel mode switches, inverse dynamics",
        ModelKind::Paddler => "The paddler of the kayak ergometer (Begon & Sardain) as one side of a coupled system: prescribed kinematic tasks, inverse kinematics, inverse dynamics against the trolley motion and rope forces given as inputs; outputs the paddle-tip kinematics relative to the trolley and the paddler's momentum rate",
        ModelKind::Ergometer => "The air-brake ergometer of the kayak ergometer (Begon & Sardain) as one side of a coupled system: trolley, bungee, rail friction, ropes, freewheel pulleys and air brake with located mode switches, driven by the paddle-tip kinematics relative to the trolley and the paddler's momentum rate given as inputs",
    }
}

/// 128-bit FNV-1a.
pub fn fnv1a_128(data: &[u8]) -> u128 {
    const OFFSET: u128 = 0x6c62272e07bb014262b821756295c58d;
    const PRIME: u128 = 0x0000000001000000000000000000013B;
    let mut h = OFFSET;
    for &b in data {
        h ^= u128::from(b);
        h = h.wrapping_mul(PRIME);
    }
    h
}

/// The monolith's documentation page (documentation/index.html) of the FMI 2.0 FMU,
/// generated from the table.
pub fn documentation_html() -> String {
    documentation_html_of(ModelKind::Monolith)
}

/// The documentation page (documentation/index.html) of the FMI 2.0 FMU of model `kind`,
/// generated from its table.
pub fn documentation_html_of(kind: ModelKind) -> String {
    documentation_page(kind, Dialect::Fmi2, "")
}

/// Sets the parameter `name` (its FMU variable name) from its text `value` ("0.5", "-3e-3";
/// Integers as whole numbers; Booleans as true/false/1/0, in any case), for the command-line tools. The set
/// is not validated as a whole here: [`Params::validate`] does that when the simulation is
/// built, naming the offending parameter.
pub fn set_parameter_by_name(p: &mut Params, name: &str, value: &str) -> Result<(), String> {
    let Some(v) = by_name(name) else {
        let last = name.rsplit('.').next().unwrap_or(name).to_lowercase();
        let close: Vec<&str> = table()
            .iter()
            .filter(|v| v.causality == Causality::Parameter)
            .map(|v| v.name.as_str())
            .filter(|n| n.to_lowercase().contains(&last))
            .take(8)
            .collect();
        return Err(if close.is_empty() {
            format!("unknown parameter '{name}'")
        } else {
            format!(
                "unknown parameter '{name}'; did you mean {}?",
                close.join(", ")
            )
        });
    };
    let bad = |what: &str| format!("{name}: '{value}' is not {what}");
    match v.access {
        Access::ParamReal(_, set) => {
            let x: f64 = value.parse().map_err(|_| bad("a number"))?;
            if !x.is_finite() {
                return Err(bad("finite"));
            }
            set(p, v.index, x);
        }
        Access::ParamInteger(_, set) => {
            let x: i32 = value.parse().map_err(|_| bad("a whole number"))?;
            set(p, v.index, x).map_err(|r| format!("{name}: {r}"))?;
        }
        Access::ParamBoolean(_, set) => {
            let x = match value.trim().to_ascii_lowercase().as_str() {
                "true" | "1" => true,
                "false" | "0" => false,
                _ => return Err(bad("true or false")),
            };
            set(p, v.index, x);
        }
        Access::ParamString => {
            return Err(format!(
                "'{name}' is a String parameter of the FMU; this command does not take it"
            ))
        }
        _ => return Err(format!("'{name}' is not a parameter")),
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn value_references_increase_and_names_are_unique() {
        let t = table();
        for w in t.windows(2) {
            assert!(w[0].vr < w[1].vr, "{} / {}", w[0].name, w[1].name);
        }
        let mut names: Vec<&str> = t.iter().map(|v| v.name.as_str()).collect();
        names.sort_unstable();
        let n = names.len();
        names.dedup();
        assert_eq!(n, names.len());
    }

    #[test]
    fn guid_has_the_expected_shape() {
        let g = guid();
        assert_eq!(g.len(), 38);
        assert!(g.starts_with('{') && g.ends_with('}'));
    }

    #[test]
    fn fnv1a_128_known_value() {
        // FNV-1a 128 of the empty string is the offset basis.
        assert_eq!(fnv1a_128(b""), 0x6c62272e07bb014262b821756295c58d);
        // FNV-1a 128 of "a" (published test vector).
        assert_eq!(fnv1a_128(b"a"), 0xd228cb696f1a8caf78912b704e4a8964);
    }
}
