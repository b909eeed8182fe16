//! The table's lines: one declarative line per variable, or per family (the seven tasks,
//! the 14 joints, the two sides, the three axes), in value-reference order.
//!
//! Each line is one call of a [`Builder`] method whose arguments are the columns: the
//! split side ([`Side`]: the KayakPaddler or the AirBrakeErgometer FMU of the split pair),
//! the name, the unit (`""`: none), the variability, the check that [`Params::validate`]
//! applies ([`Check`], Real parameters), for outputs the feedthrough of the KayakPaddler side
//! ([`Feedthrough`]), the accessor and the description. Causality, `initial` and start follow
//! from the method (`real`, `int`, `boolean`, `out`…) and from [`Params::default`], so a
//! start value is never written twice. A description that names an FMI function names it
//! through [`Api`], which each standard ([`Dialect`]) words itself.
//!
//! The lines are method calls in plain functions (with `#[rustfmt::skip]` so that each stays
//! one line) rather than a `macro_rules!` table or a `const` array: families need loops and
//! formatted names, accessors are closures that must coerce to plain function pointers, and
//! ordinary calls keep the compiler's type errors and the editor's navigation; the two small
//! macros [`field!`] and [`output!`] only spell an accessor pair from a field path.

use super::{
    display_for, Access, Api, Causality, Check, Desc, Feedthrough, Initial, Side, Start, VarType,
    Variability, Variable, DEFAULT_TASK_FILE, STRING_TASK_FILE, VR_HIGHER_HARMONICS_BASE,
    VR_INPUT_BASE, VR_OUTPUT_BASE, VR_PARAMETER_BASE,
};
use crate::outputs::{Outputs, POINT_NAMES};
use crate::params::{
    ContactModel, CordReference, CycleCriterion, ExternalReference, PaddleJunction, Params,
    Resolution, RopeModel, TaskSource, IK_WEIGHT_JOINTS, JOINT_NAMES, MAX_HARMONICS, N_HIGHER,
    TASK_NAMES,
};

/// The accessor pair of a Real parameter and the index passed to it.
pub(super) type RealParam = (
    fn(&Params, usize) -> f64,
    fn(&mut Params, usize, f64),
    usize,
);
/// The accessor of a Real output and the index passed to it.
pub(super) type RealOut = (fn(&Outputs, usize) -> f64, usize);

/// The Real parameter stored at `field.path` (index 0), or at the place `expr` of an
/// indexed family (`field!(p, i => p.x[i], index)`).
macro_rules! field {
    ($($f:ident).+) => {
        (|p: &Params, _: usize| p.$($f).+, |p: &mut Params, _: usize, v: f64| p.$($f).+ = v, 0)
    };
    ($p:ident, $i:ident => $e:expr, $index:expr) => {
        (|$p: &Params, $i: usize| $e, |$p: &mut Params, $i: usize, v: f64| $e = v, $index)
    };
}
pub(super) use field;

/// The Real (or Integer, Boolean) output stored at `field.path` of [`Outputs`] (index 0), or
/// at the place `expr` of an indexed family (`output!(o, i => o.x[i], index)`).
macro_rules! output {
    ($($f:ident).+) => {
        (|o: &Outputs, _: usize| o.$($f).+, 0)
    };
    ($o:ident, $i:ident => $e:expr, $index:expr) => {
        (|$o: &Outputs, $i: usize| $e, $index)
    };
}
pub(super) use output;

pub(super) const P: Side = Side::Paddler;
pub(super) const E: Side = Side::Ergometer;
const FIXED: Variability = Variability::Fixed;
const TUNABLE: Variability = Variability::Tunable;
const FIN: Check = Check::Finite;
const GT0: Check = Check::Positive;
const GE0: Check = Check::NonNegative;
pub(super) const INDEP: Feedthrough = Feedthrough::None;
const POSITION: Feedthrough = Feedthrough::Position;
const RESPONSE: Feedthrough = Feedthrough::Response;

/// Collects the lines into a table, numbering the value references.
pub(super) struct Builder {
    pub(super) vars: Vec<Variable>,
    pub(super) next_vr: u32,
}

fn unit_of(unit: &'static str) -> Option<&'static str> {
    (!unit.is_empty()).then_some(unit)
}

impl Builder {
    pub(super) fn new() -> Self {
        Builder {
            vars: Vec::with_capacity(512),
            next_vr: VR_INPUT_BASE,
        }
    }

    /// Starts a group of value references at `base` (groups keep the value references of
    /// later groups stable when a variable is added to an earlier one).
    pub(super) fn group(&mut self, base: u32) {
        assert!(
            base >= self.next_vr,
            "value-reference group {base} overlaps the previous one"
        );
        self.next_vr = base;
    }

    pub(super) fn take_vr(&mut self) -> u32 {
        let vr = self.next_vr;
        self.next_vr += 1;
        vr
    }

    /// Pushes an entry with the columns every variable has; the rest is filled by the caller.
    #[allow(clippy::too_many_arguments)]
    pub(super) fn push(
        &mut self,
        side: Side,
        name: &str,
        var_type: VarType,
        causality: Causality,
        variability: Variability,
        start: Start,
        unit: &'static str,
        desc: Desc,
        access: Access,
        index: usize,
    ) -> &mut Variable {
        let vr = self.take_vr();
        let unit = unit_of(unit);
        self.vars.push(Variable {
            name: name.to_string(),
            vr,
            var_type,
            causality,
            variability,
            initial: match causality {
                Causality::Input => None,
                Causality::Parameter => Some(Initial::Exact),
                Causality::Output => Some(Initial::Calculated),
            },
            start,
            unit,
            display_unit: display_for(unit),
            min: None,
            max: None,
            description: desc.fmi2,
            fmi3_description: desc.fmi3,
            access,
            index,
            derivative_vr: None,
            depends_on: &[],
            state: None,
            side,
            check: None,
            feedthrough: Feedthrough::None,
        });
        self.vars.last_mut().expect("just pushed")
    }

    /// Task input `i` (Real, continuous), started at [`super::default_inputs`].
    fn input(&mut self, side: Side, name: &str, i: usize, desc: Desc) {
        let start = Start::Real(super::default_inputs().value[i]);
        let (ty, c, v) = (VarType::Real, Causality::Input, Variability::Continuous);
        self.push(
            side,
            name,
            ty,
            c,
            v,
            start,
            task_unit(i),
            desc,
            Access::Input(i),
            i,
        );
    }

    /// A Real parameter checked by `check`, started at its [`Params::default`] value.
    #[allow(clippy::too_many_arguments)]
    pub(super) fn real(
        &mut self,
        side: Side,
        name: &str,
        unit: &'static str,
        variability: Variability,
        check: Check,
        (get, set, index): RealParam,
        desc: impl Into<Desc>,
    ) -> &mut Variable {
        let start = Start::Real(get(&Params::default(), index));
        let (ty, c, access) = (
            VarType::Real,
            Causality::Parameter,
            Access::ParamReal(get, set),
        );
        let v = self.push(
            side,
            name,
            ty,
            c,
            variability,
            start,
            unit,
            desc.into(),
            access,
            index,
        );
        v.check = Some(check);
        v
    }

    /// An Integer parameter in `min..=max` (the setter refuses the others with a reason).
    #[allow(clippy::too_many_arguments)]
    fn int(
        &mut self,
        side: Side,
        name: &str,
        variability: Variability,
        (min, max): (i32, Option<i32>),
        get: fn(&Params, usize) -> i32,
        set: fn(&mut Params, usize, i32) -> Result<(), &'static str>,
        desc: impl Into<Desc>,
    ) {
        let start = Start::Integer(get(&Params::default(), 0));
        let (ty, c, access) = (
            VarType::Integer,
            Causality::Parameter,
            Access::ParamInteger(get, set),
        );
        let v = self.push(
            side,
            name,
            ty,
            c,
            variability,
            start,
            "",
            desc.into(),
            access,
            0,
        );
        (v.min, v.max) = (Some(min), max);
    }

    /// A fixed Boolean parameter.
    fn boolean(
        &mut self,
        side: Side,
        name: &str,
        get: fn(&Params, usize) -> bool,
        set: fn(&mut Params, usize, bool),
        desc: impl Into<Desc>,
    ) {
        let start = Start::Boolean(get(&Params::default(), 0));
        let (ty, c, access) = (
            VarType::Boolean,
            Causality::Parameter,
            Access::ParamBoolean(get, set),
        );
        self.push(side, name, ty, c, FIXED, start, "", desc.into(), access, 0);
    }

    /// A Real output (continuous); returns its value reference.
    #[allow(clippy::too_many_arguments)]
    pub(super) fn out(
        &mut self,
        side: Side,
        name: &str,
        unit: &'static str,
        feedthrough: Feedthrough,
        (get, index): RealOut,
        desc: impl Into<Desc>,
    ) -> u32 {
        let (ty, c, v) = (VarType::Real, Causality::Output, Variability::Continuous);
        let e = self.push(
            side,
            name,
            ty,
            c,
            v,
            Start::None,
            unit,
            desc.into(),
            Access::OutReal(get),
            index,
        );
        e.feedthrough = feedthrough;
        e.vr
    }

    /// An Integer output (discrete).
    fn out_int(
        &mut self,
        side: Side,
        name: &str,
        feedthrough: Feedthrough,
        (get, index): (fn(&Outputs, usize) -> i32, usize),
        desc: &str,
    ) {
        let (ty, c, v) = (VarType::Integer, Causality::Output, Variability::Discrete);
        let e = self.push(
            side,
            name,
            ty,
            c,
            v,
            Start::None,
            "",
            desc.into(),
            Access::OutInteger(get),
            index,
        );
        e.feedthrough = feedthrough;
    }

    /// A Boolean output (discrete).
    fn out_bool(
        &mut self,
        side: Side,
        name: &str,
        feedthrough: Feedthrough,
        (get, index): (fn(&Outputs, usize) -> bool, usize),
        desc: &str,
    ) {
        let (ty, c, v) = (VarType::Boolean, Causality::Output, Variability::Discrete);
        let e = self.push(
            side,
            name,
            ty,
            c,
            v,
            Start::None,
            "",
            desc.into(),
            Access::OutBoolean(get),
            index,
        );
        e.feedthrough = feedthrough;
    }

    /// Declares that output `of` has its first derivative in output `d`.
    pub(super) fn derivative(&mut self, of: u32, d: u32) {
        if let Some(v) = self.vars.iter_mut().find(|v| v.vr == of) {
            v.derivative_vr = Some(d);
        }
    }

    /// Declares output `of` the Model Exchange continuous state `index` (the order of
    /// [`crate::Simulation::me_states`]) with its derivative in output `d`.
    fn state(&mut self, of: u32, d: u32, index: usize) {
        self.derivative(of, d);
        if let Some(v) = self.vars.iter_mut().find(|v| v.vr == of) {
            v.state = Some(index);
        }
    }
}

pub(super) const AXES: [&str; 3] = ["x", "y", "z"];
pub(super) const SIDES: [&str; 2] = ["Right", "Left"];

/// Unit of the task signal `i` (the first three are positions).
fn task_unit(i: usize) -> &'static str {
    if i < 3 {
        "m"
    } else {
        "rad"
    }
}

const TASK_DESCRIPTIONS: [&str; 7] = [
    "Paddle middle position x in the trolley frame T",
    "Paddle middle position y in the trolley frame T",
    "Paddle middle position z in the trolley frame T",
    "Paddle azimuth psi (positive: right tip forward)",
    "Paddle elevation theta (positive: right tip up)",
    "Pelvis axial rotation q1 (positive about +z)",
    "Thorax axial rotation q10 (positive about +z)",
];

const LENGTH_NAMES: [(&str, &str); 10] = [
    ("head", "Head length VERT-MIDG"),
    ("upperTrunk", "Upper trunk length SUPR-XYPH"),
    ("middleTrunk", "Middle trunk length XYPH-OMPH"),
    ("lowerTrunk", "Lower trunk (pelvis) length OMPH-MIDH"),
    ("upperArm", "Upper arm length SJC-EJC"),
    ("forearm", "Forearm length EJC-WJC"),
    ("hand", "Hand length WJC-MET3"),
    ("thigh", "Thigh length HJC-KJC"),
    ("shank", "Shank length KJC-LMAL"),
    ("foot", "Foot length HEEL-TTIP"),
];

/// The monolith's table: the lines of every group in value-reference order.
pub(super) fn build_table() -> Vec<Variable> {
    let mut b = Builder::new();
    inputs(&mut b);
    b.group(VR_PARAMETER_BASE);
    athlete(&mut b);
    b.group(1100);
    geometry(&mut b);
    b.group(1200);
    tasks(&mut b);
    b.group(1300);
    inverse_kinematics(&mut b);
    b.group(1400);
    ergometer(&mut b);
    b.group(1500);
    initial_state(&mut b);
    b.group(1600);
    solver(&mut b);
    b.group(1700);
    contact(&mut b);
    b.group(VR_HIGHER_HARMONICS_BASE);
    higher_harmonics(&mut b);
    b.group(VR_OUTPUT_BASE);
    ergometer_state(&mut b);
    b.group(5100);
    forces(&mut b);
    b.group(5200);
    tips_and_centre_of_mass(&mut b);
    b.group(5300);
    landmarks(&mut b);
    b.group(5400);
    joints(&mut b);
    b.group(5600);
    power(&mut b);
    b.group(5700);
    diagnostics(&mut b);
    b.group(5800);
    contact_extras(&mut b);
    debug_assert!(b.next_vr > VR_OUTPUT_BASE);
    b.vars
}

/// The seven task inputs (value references from 1).
#[rustfmt::skip]
fn inputs(b: &mut Builder) {
    for (i, name) in TASK_NAMES.iter().enumerate() {
        b.input(P, name, i, Desc::mention(&format!("{} (used when task.source = 1, External", TASK_DESCRIPTIONS[i]), Api::InputDerivatives, ")"));
    }
}

/// Athlete (1000).
#[rustfmt::skip]
fn athlete(b: &mut Builder) {
    b.real(P, "athlete.mass", "kg", FIXED, GT0, field!(athlete.mass), "Body mass (de Leva 1996 segment masses scale with it)");
    b.real(P, "athlete.stature", "m", FIXED, GT0, field!(athlete.stature), "Stature (de Leva segment lengths scale with stature / reference stature)");
    b.boolean(P, "athlete.female", |p, _| p.athlete.female, |p, _, v| p.athlete.female = v, "Sex selecting the de Leva column (false: male)");
    for (i, (n, d)) in LENGTH_NAMES.iter().enumerate() {
        b.real(P, &format!("athlete.length.{n}"), "m", FIXED, GE0, (|p: &Params, i: usize| p.athlete.lengths.as_array()[i], |p: &mut Params, i: usize, v: f64| *p.athlete.lengths.get_mut(i) = v, i), format!("{d} (0: de Leva mean length scaled by stature)"));
    }
}

/// Paddler, paddle, rope-guide and trolley geometry (1100).
#[rustfmt::skip]
fn geometry(b: &mut Builder) {
    b.real(P, "geometry.hipHalfWidth", "m", FIXED, GT0, field!(geometry.hip_half_width), "Half distance between the hip joint centres (pelvis frame y)");
    b.real(P, "geometry.lumbarHeight", "m", FIXED, GT0, field!(geometry.lumbar_height), "Height of the lumbar joint above the mid-hip point (pelvis frame z)");
    b.real(P, "geometry.shoulderHalfWidth", "m", FIXED, GT0, field!(geometry.shoulder_half_width), "Half distance between the shoulder joint centres (thorax frame y)");
    b.real(P, "geometry.shoulderHeight", "m", FIXED, GT0, field!(geometry.shoulder_height), "Height of the shoulder joint centres above the lumbar joint (thorax frame z)");
    b.real(P, "geometry.neckHeight", "m", FIXED, GE0, field!(geometry.neck_height), "Height of the neck base (head MIDG point) above the shoulder line");
    b.real(P, "geometry.seatZ", "m", FIXED, FIN, field!(geometry.seat_z), "Seat contact point S below the mid-hip point (pelvis frame z, negative down)");
    b.real(P, "geometry.footrest.x", "m", FIXED, FIN, field!(geometry.footrest_x), "Footrest: ankle joint centre x in T");
    b.real(P, "geometry.footrest.halfWidth", "m", FIXED, GT0, field!(geometry.footrest_half_width), "Footrest: ankle joint centre |y| in T");
    b.real(P, "geometry.footrest.z", "m", FIXED, FIN, field!(geometry.footrest_z), "Footrest: ankle joint centre z in T");
    b.real(P, "geometry.heelX", "m", FIXED, FIN, field!(geometry.heel_x), "Heel position relative to the ankle joint centre along the foot (negative: behind)");
    b.real(P, "geometry.heelZ", "m", FIXED, FIN, field!(geometry.heel_z), "Heel position below the ankle joint centre (negative: below)");
    b.real(P, "paddle.length", "m", FIXED, GT0, field!(geometry.paddle_length), "Paddle tip-to-tip length (Begon's thesis Tab 2.1)");
    b.real(P, "paddle.gripHalfSpacing", "m", FIXED, GT0, field!(geometry.grip_half_spacing), "Distance of each grip from the paddle middle");
    b.real(P, "paddle.gripPalmOffset", "m", FIXED, FIN, field!(geometry.grip_palm_offset), "Offset of the paddle shaft from the hand's long axis towards the palm");
    b.real(P, "paddle.mass", "kg", FIXED, GT0, field!(geometry.paddle_mass), "Paddle mass, split evenly between the half-paddles (uniform rods)");
    b.real(E, "rope.guide.x", "m", FIXED, FIN, field!(geometry.rope_guide_x), "Rope guide (pulley exit) point x in W");
    b.real(E, "rope.guide.halfWidth", "m", FIXED, GE0, field!(geometry.rope_guide_half_width), "Rope guide |y| in W (right guide at -y)");
    b.real(E, "rope.guide.z", "m", FIXED, FIN, field!(geometry.rope_guide_z), "Rope guide z in W");
    b.real(E, "trolley.mass", "kg", FIXED, GT0, field!(geometry.trolley_mass), "Trolley (seat + footrest) mass");
    b.real(E, "trolley.railMin", "m", FIXED, FIN, field!(geometry.rail_min), "Rail travel: lowest trolley position (a warning is logged outside)");
    b.real(E, "trolley.railMax", "m", FIXED, FIN, field!(geometry.rail_max), "Rail travel: highest trolley position");
}

/// Task source, stroke rate and the Fourier coefficients c1..c5 (1200).
#[rustfmt::skip]
fn tasks(b: &mut Builder) {
    b.int(P, "task.source", FIXED, (0, Some(2)), |p, _| p.task.source as i32, |p, _, v| { p.task.source = match v { 0 => TaskSource::Fourier, 1 => TaskSource::External, 2 => TaskSource::Table, _ => return Err("must be 0 (Fourier), 1 (External) or 2 (Table)") }; Ok(()) }, "Task source: 0 Fourier series of eq. 2 (task.*.c1..c5, up to c21 with task.harmonics), 1 External (the seven task inputs), 2 Table (a periodic C2 cubic spline of the cycle phase read from task.file)");
    b.real(P, "task.strokeRate", "1/min", TUNABLE, GT0, field!(task.stroke_rate), "Stroke rate in strokes per minute; one cycle (right + left stroke) lasts 120 / rate seconds");
    const TERMS: [&str; 5] = ["constant", "cos(beta)", "sin(beta)", "cos(2 beta)", "sin(2 beta)"];
    for (i, task) in TASK_NAMES.iter().enumerate() {
        for (k, term) in TERMS.iter().enumerate() {
            b.real(P, &format!("{task}.c{}", k + 1), task_unit(i), TUNABLE, FIN, field!(p, j => p.task.coefficients[j / 5][j % 5], 5 * i + k), format!("Fourier coefficient c{} ({term}) of {task} (eq. 2)", k + 1));
        }
    }
    b.int(P, "task.harmonics", TUNABLE, (0, Some(MAX_HARMONICS as i32)), |p, _| p.task.harmonics as i32, |p, _, v| { if !(0..=MAX_HARMONICS as i32).contains(&v) { return Err("must be 0..=10"); } p.task.harmonics = v as u32; Ok(()) }, format!("Number N of harmonics of the Fourier task series (task.source = 0): x = c1 + sum over k = 1..N of c(2k) cos(k beta) + c(2k+1) sin(k beta); 2 is eq. 2 (c1..c5), up to {MAX_HARMONICS} (c1..c{}); coefficients above c(2N+1) are ignored", 2 * MAX_HARMONICS + 1));
    b.push(P, "task.file", VarType::String, Causality::Parameter, FIXED, Start::String(DEFAULT_TASK_FILE), "", "Task table of task.source = 2 (Table): a path, resolved against the FMU's resources directory when relative (the FMU ships sample-tasks.csv there). Text file: '#' comment lines, a header 'phase' + the seven task input names, rows of the phase u in [0, 1] (fraction of a cycle, strictly increasing from 0 to 1, the last row repeating the first) and the seven values (m, rad); the FMU uses the periodic cubic spline through the rows (C2), at u = frac(beta / 2 pi) with the cycle phase of task.strokeRate. Read and checked at initialisation; errors name the file and the line".into(), Access::ParamString, STRING_TASK_FILE);
}

/// Inverse kinematics: solver, joint ranges, criterion weights, whole-cycle resolution (1300).
#[rustfmt::skip]
fn inverse_kinematics(b: &mut Builder) {
    b.real(P, "ik.damping", "", FIXED, GE0, field!(ik.damping), "Damping lambda of the upper-limb damped pseudo-inverse");
    b.real(P, "ik.tolerance", "m", FIXED, GT0, field!(ik.tolerance), "Inverse-kinematics convergence tolerance on the task residual and projected gradient");
    b.int(P, "ik.maxIterations", FIXED, (1, None), |p, _| i32::try_from(p.ik.max_iterations).unwrap_or(i32::MAX), |p, _, v| { if v < 1 { return Err("must be at least 1"); } p.ik.max_iterations = v as u32; Ok(()) }, "Maximum iterations per inverse-kinematics solve");
    b.real(P, "ik.jumpThreshold", "rad", FIXED, GT0, field!(ik.jump_threshold), "A converged joint step beyond this, relative to the warm-start prediction, counts as a branch jump");
    for (j, name) in JOINT_NAMES.iter().enumerate() {
        b.real(P, &format!("joint.{name}.min"), "rad", FIXED, FIN, field!(p, j => p.ik.ranges[j].min, j), format!("Lower limit of the {name} joint range (null-space criterion H)"));
        b.real(P, &format!("joint.{name}.max"), "rad", FIXED, FIN, field!(p, j => p.ik.ranges[j].max, j), format!("Upper limit of the {name} joint range"));
    }
    for (i, &k) in IK_WEIGHT_JOINTS.iter().enumerate() {
        let name = JOINT_NAMES[k - 1];
        b.real(P, &format!("ik.weight.{name}"), "", FIXED, GT0, field!(p, i => p.ik.weights[i], i), format!("Weight w of the {name} term w ((q - mid-range) / range)^2 of the inverse-kinematics criterion H (1: the paper's criterion)"));
    }
    b.real(P, "ik.term.rangeBarrier", "", FIXED, GE0, field!(ik.range_barrier), "Weight kappa of the range barrier term kappa sum ((q - mid-range) / half-range)^8 of the criterion H, over the 14 free upper-body joints (0: off, the paper's criterion)");
    b.int(P, "ik.resolution", FIXED, (0, Some(1)), |p, _| p.ik.resolution.code(), |p, _, v| { p.ik.resolution = Resolution::from_code(v).ok_or("must be 0 (pointwise) or 1 (whole cycle)")?; Ok(()) }, "How the upper body's redundancy is resolved: 0 pointwise (the stationary point of the criterion H on the task manifold at each instant, the paper's eq. 3 approach), 1 over the whole cycle (sum of H over the cycle plus a smoothing term, periodic, joint ranges as hard bounds, solved at initialisation from the default technique by a homotopy; on failure the pointwise criterion, logged). Fourier and Table tasks follow their own whole-cycle solution; External tasks follow that of the parameter tasks (task.*, task.strokeRate: the reference technique), as the pose closest to it on the inputs' task manifold");
    b.real(P, "ik.wholeCycle.smoothing", "", FIXED, GT0, field!(ik.smoothing), "Weight mu of the whole-cycle smoothing term mu sum ||D Q''(phase)||^2 (Q'' the joint accelerations per rad^2 of cycle phase, D = diag(1/range)) against the criterion H (ik.resolution = 1)");
    b.real(P, "ik.wholeCycle.boundBarrier", "", FIXED, GE0, field!(ik.bound_barrier), "Weight tau of the whole-cycle hard range barrier tau sum -ln(1 - x^2), x the joint's place in its range from -1 to 1: the joint ranges are hard bounds of the whole-cycle problem (0: off)");
    b.int(P, "ik.wholeCycle.criterion", FIXED, (0, Some(1)), |p, _| p.ik.cycle_criterion.code(), |p, _, v| { p.ik.cycle_criterion = CycleCriterion::from_code(v).ok_or("must be 0 (range criterion) or 1 (minimum acceleration)")?; Ok(()) }, "Criterion of the whole-cycle problem: 0 the range criterion H plus the smoothing term (the default), 1 minimum phase acceleration (the smoothing term with mu >= 1, H weighted 0.01)");
    b.boolean(P, "task.followAthlete", |p, _| p.task.follow_athlete, |p, _, v| p.task.follow_athlete = v, "Fourier and Table tasks are the reference athlete's (1.80 m, male) and follow this athlete: the cycle's mean paddle position in T is scaled by the ratio of the arm lengths (upper arm + forearm + hand); amplitudes and angles unchanged (false: the tasks in absolute metres, the paper's; set it false for tasks measured on the athlete)");
    b.int(P, "ik.externalReference", FIXED, (0, Some(1)), |p, _| p.ik.external_reference.code(), |p, _, v| { p.ik.external_reference = ExternalReference::from_code(v).ok_or("must be 0 (the parameters' technique) or 1 (the cycle learned from the inputs)")?; Ok(()) }, "External tasks (task.source = 1) with ik.resolution = 1: the technique whose whole-cycle solution the motion follows, as the pose closest to it on the inputs' task manifold: 0 the parameters' (task.*, task.strokeRate), 1 the cycle the inputs paddle, learned from them cycle by cycle (period from the signals, Fourier tasks of the last period, resolved over the whole cycle, blended in over one period; the parameters' technique until a cycle is known and while the inputs do not repeat)");
}

/// Bungee, rail friction, return cord, air brake and ropes (1400).
#[rustfmt::skip]
fn ergometer(b: &mut Builder) {
    b.real(E, "bungee.a1", "N/m", TUNABLE, FIN, field!(ergometer.bungee_a1), "Bungee force eq. 4, linear coefficient a1 (force on the trolley for q26 > 0)");
    b.real(E, "bungee.a2", "N/m2", TUNABLE, FIN, field!(ergometer.bungee_a2), "Bungee force eq. 4, quadratic coefficient a2");
    b.real(E, "bungee.a3", "N/m3", TUNABLE, FIN, field!(ergometer.bungee_a3), "Bungee force eq. 4, cubic coefficient a3");
    b.real(E, "friction.coulomb", "N", FIXED, GE0, field!(ergometer.friction_coulomb), "Coulomb rail friction F_c, regularised over friction.speed; default measured, about 20 N (Begon, Colloud & Lacouture 2009; 0: the paper's frictionless rail)");
    b.real(E, "friction.viscous", "N.s/m", FIXED, GE0, field!(ergometer.friction_viscous), "Viscous rail friction c; default estimated, 0 (none was measured)");
    b.real(E, "friction.speed", "m/s", FIXED, GT0, field!(ergometer.friction_speed), "Coulomb friction regularisation speed v_s");
    b.real(E, "cord.k1", "N.m", FIXED, FIN, field!(ergometer.cord_k1), "Return-cord torque eq. 8, first Gaussian amplitude k1");
    b.real(E, "cord.n1", "rev", FIXED, FIN, field!(ergometer.cord_n1), "Return-cord torque, first Gaussian centre n1 [turns]");
    b.real(E, "cord.w1", "rev", FIXED, GT0, field!(ergometer.cord_w1), "Return-cord torque, first Gaussian width w1 [turns]");
    b.real(E, "cord.k2", "N.m", FIXED, FIN, field!(ergometer.cord_k2), "Return-cord torque, second Gaussian amplitude k2");
    b.real(E, "cord.n2", "rev", FIXED, FIN, field!(ergometer.cord_n2), "Return-cord torque, second Gaussian centre n2 [turns]");
    b.real(E, "cord.w2", "rev", FIXED, GT0, field!(ergometer.cord_w2), "Return-cord torque, second Gaussian width w2 [turns]");
    b.real(E, "cord.initialTurns", "rev", FIXED, FIN, field!(ergometer.cord_initial_turns), "Cord turns on each pulley at the start, whatever its rope's length (cord.reference = 0, the paper's) [turns]");
    b.real(E, "brake.p0", "N.m", TUNABLE, FIN, field!(ergometer.brake_p0), "Air-brake torque eq. 9, constant term p0 (negative: resisting)");
    b.real(E, "brake.p1", "N.m.s", TUNABLE, FIN, field!(ergometer.brake_p1), "Air-brake torque eq. 9, linear term p1");
    b.real(E, "brake.p2", "N.m.s2", TUNABLE, FIN, field!(ergometer.brake_p2), "Air-brake torque eq. 9, quadratic term p2");
    b.real(E, "brake.shaft.inertia", "kg.m2", FIXED, GT0, field!(ergometer.shaft_inertia), "Flywheel + fan inertia about the shaft I29");
    b.real(E, "brake.pulley.inertia", "kg.m2", FIXED, GT0, field!(ergometer.pulley_inertia), "Inertia of each rope pulley I30 = I31");
    b.real(E, "brake.pulleyRadius", "m", FIXED, GT0, field!(ergometer.pulley_radius), "Radius of each rope pulley R30 = R31");
    b.int(E, "rope.model", FIXED, (0, Some(1)), |p, _| p.ergometer.rope_model.code(), |p, _, v| { p.ergometer.rope_model = RopeModel::from_code(v).ok_or("must be 0 (rigid) or 1 (compliant)")?; Ok(()) }, "Rope model: 0 rigid (inextensible, the paper's), 1 compliant (each rope a damped linear spring between its tip and its pulley, tension max(0, k s + c ds/dt), the pulleys as states, taut/slack switches located as events)");
    b.real(E, "rope.stiffness", "N/m", FIXED, GT0, field!(ergometer.rope_stiffness), "Stiffness k of each compliant rope (rope.model = 1); default estimated for a 3 m cord of 4 mm braid, EA about 6e4 N");
    b.real(E, "rope.damping", "N.s/m", FIXED, GE0, field!(ergometer.rope_damping), "Damping c of each compliant rope (rope.model = 1); default estimated: the catch (shaft and pulley inertia seen through the rope, 12.4 kg, on the default stiffness) critically damped");
    b.int(E, "cord.reference", FIXED, (0, Some(1)), |p, _| p.ergometer.cord_reference.code(), |p, _, v| { p.ergometer.cord_reference = CordReference::from_code(v).ok_or("must be 0 (start) or 1 (rest length)")?; Ok(()) }, "Where the return cords' turns are counted from: 0 the start, cord.initialTurns on both pulleys whatever the ropes' lengths (the paper's); 1 the rope's rest length, cord.restTurns at rope.restLength on both sides, N = N_rest + (l - l_rest) / (2 pi R)");
    b.real(E, "cord.restTurns", "rev", FIXED, FIN, field!(ergometer.cord_rest_turns), "Cord turns on each pulley with its rope at rope.restLength, fully wound (cord.reference = 1); default estimated, the paper's 2 turns of preload [turns]");
    b.real(E, "rope.restLength", "m", FIXED, GT0, field!(ergometer.rope_rest_length), "Guide-to-tip length of each rope at rest, fully wound on its pulley (cord.reference = 1); default estimated, 3 cm inside the default run's shortest rope (0.98 m at the catch)");
}

/// Initial state of the ergometer (1500).
#[rustfmt::skip]
fn initial_state(b: &mut Builder) {
    b.real(E, "initial.trolley.position", "m", FIXED, FIN, field!(initial.trolley_position), "Trolley position q26 at the start time");
    b.real(E, "initial.trolley.velocity", "m/s", FIXED, FIN, field!(initial.trolley_velocity), "Trolley velocity at the start time");
    b.real(E, "initial.shaft.angle", "rad", FIXED, FIN, field!(initial.shaft_angle), "Shaft angle q29 at the start time");
    b.real(E, "initial.shaft.speed", "rad/s", FIXED, GE0, field!(initial.shaft_speed), "Requested shaft speed at the start (raised to the fastest paying-out pulley)");
}

/// Integrator settings (1600).
#[rustfmt::skip]
fn solver(b: &mut Builder) {
    b.real(E, "solver.tolerance", "", FIXED, GT0, field!(solver.tolerance), Desc::mention("Local error tolerance of the embedded Runge-Kutta method (set by ", Api::SetupExperiment, " when toleranceDefined)"));
    b.real(E, "solver.eventTolerance", "s", FIXED, GT0, field!(solver.event_tolerance), "Time tolerance of the mode-switch event location");
    b.real(E, "solver.maxStep", "s", FIXED, GT0, field!(solver.max_step), "Largest internal integration step");
    b.real(P, "solver.kinematicsStep", "s", FIXED, GT0, field!(solver.kinematics_step), "Largest distance between two exact kinematic nodes inside a communication step (the prescribed motion is interpolated between them)");
    b.boolean(P, "solver.motionCache", |p, _| p.solver.motion_cache, |p, _, v| p.solver.motion_cache = v, "Fourier tasks: solve the inverse kinematics once per cycle at 8192 phase nodes and interpolate (quintic Hermite) instead of solving at every kinematic node (false: solve at every node)");
}

/// Contact-force distribution and the half-paddle junction (1700).
#[rustfmt::skip]
fn contact(b: &mut Builder) {
    for (k, axis) in AXES.iter().enumerate() {
        b.real(P, &format!("contact.seat.weight.{axis}"), "", FIXED, GT0, field!(p, k => p.contact.seat[k], k), format!("Weight of the seat force {axis} component in the weighted pseudo-inverse (eq. 19)"));
    }
    for (k, axis) in AXES.iter().enumerate() {
        b.real(P, &format!("contact.foot.weight.{axis}"), "", FIXED, GT0, field!(p, k => p.contact.foot[k], k), format!("Weight of each foot force {axis} component in the weighted pseudo-inverse (eq. 19)"));
    }
    b.int(P, "contact.model", FIXED, (0, Some(1)), |p, _| p.contact.model.code(), |p, _, v| { p.contact.model = ContactModel::from_code(v).ok_or("must be 0 (pseudo-inverse) or 1 (constrained)")?; Ok(()) }, "Contact-force distribution: 0 the paper's weighted pseudo-inverse (eq. 19), 1 constrained (seat roll moment, seat yaw friction, unilateral seat, friction pyramids, foot strap, exact root equations)");
    b.real(P, "contact.seat.weight.momentX", "", FIXED, GT0, field!(contact.seat_roll_weight), "Weight of the seat's roll (x) moment in the constrained distribution (contact.model = 1)");
    b.real(P, "contact.seat.friction", "", FIXED, GE0, field!(contact.mu_seat), "Seat friction coefficient mu_seat (constrained model: |F_x|, |F_y| <= mu F_z; yaw friction torque M_z = -mu r_seat F_z tanh(q1 rate / yawSpeed))");
    b.real(P, "contact.seat.yawRadius", "m", FIXED, GE0, field!(contact.seat_yaw_radius), "Effective radius r_seat of the seat's yaw friction torque (constrained model; 0: no yaw moment)");
    b.real(P, "contact.seat.yawSpeed", "rad/s", FIXED, GT0, field!(contact.seat_yaw_speed), "Regularisation speed of the seat's yaw friction torque (constrained model)");
    b.real(P, "contact.seat.rollArm", "m", FIXED, GE0, field!(contact.seat_roll_arm), "Lateral reach d of the seat's centre of pressure: |M_x| <= d F_z (constrained model)");
    b.real(P, "contact.foot.friction", "", FIXED, GE0, field!(contact.mu_foot), "Footrest friction coefficient mu_foot (constrained model)");
    b.real(P, "contact.foot.strapForce", "N", FIXED, GE0, field!(contact.strap_force), "Largest pull F_strap of each foot on its strap along the footrest normal (constrained model)");
    b.real(P, "contact.footrest.angle", "rad", FIXED, FIN, field!(contact.footrest_angle), "Inclination alpha of the footrest plate from the vertical; its normal on the foot is (-cos alpha, 0, sin alpha) (constrained model)");
    b.int(P, "paddle.junction", FIXED, (0, Some(1)), |p, _| p.contact.junction.code(), |p, _, v| { p.contact.junction = PaddleJunction::from_code(v).ok_or("must be 0 (cut at the middle) or 1 (rigid paddle)")?; Ok(()) }, "Half-paddle junction: 0 the loop cut at the paddle middle, no force between the halves (the paper's); 1 a rigid paddle, the halves exchanging the wrench at the middle that minimises the sum of the squared arm joint torques (force.paddleJunction, moment.paddleJunction)");
}

/// The Fourier coefficients c6..c21 of harmonics 3..10 (4000, after the other parameters).
#[rustfmt::skip]
fn higher_harmonics(b: &mut Builder) {
    for (i, task) in TASK_NAMES.iter().enumerate() {
        for j in 0..N_HIGHER {
            let (n, term) = (j + 6, if j % 2 == 0 { "cos" } else { "sin" });
            b.real(P, &format!("{task}.c{n}"), task_unit(i), TUNABLE, FIN, field!(p, j => p.task.higher[j / N_HIGHER][j % N_HIGHER], N_HIGHER * i + j), format!("Fourier coefficient c{n} ({term}({} beta)) of {task}; used when task.harmonics >= {}", n / 2, n / 2));
        }
    }
}

/// Trolley, shaft and pulleys: the ergometer's states and modes (5000).
#[rustfmt::skip]
fn ergometer_state(b: &mut Builder) {
    let x = b.out(E, "trolley.position", "m", INDEP, output!(trolley_position), "Trolley position q26 (0: bungee unstretched)");
    let v = b.out(E, "trolley.velocity", "m/s", INDEP, output!(trolley_velocity), "Trolley velocity");
    let a = b.out(E, "trolley.acceleration", "m/s2", INDEP, output!(trolley_acceleration), "Trolley acceleration");
    let sa = b.out(E, "brake.shaft.angle", "rad", INDEP, output!(shaft_angle), "Air-brake shaft angle q29");
    let ss = b.out(E, "brake.shaft.speed", "rad/s", INDEP, output!(shaft_speed), "Air-brake shaft speed omega");
    b.state(x, v, 0);
    b.state(v, a, 1);
    b.state(sa, ss, 2);
    for (s, side) in SIDES.iter().enumerate() {
        let pa = b.out(E, &format!("brake.pulley{side}.angle"), "rad", INDEP, output!(o, s => o.pulley_angle[s], s), format!("{side} rope pulley angle"));
        let ps = b.out(E, &format!("brake.pulley{side}.speed"), "rad/s", INDEP, output!(o, s => o.pulley_speed[s], s), format!("{side} rope pulley speed"));
        b.derivative(pa, ps);
    }
    b.out_int(E, "brake.mode", INDEP, output!(brake_mode), "Freewheel mode: 0 free, 1 right pulley drives, 2 left pulley drives, 3 shaft stopped");
    b.out_int(E, "brake.eventCount", INDEP, output!(event_count), "Number of air-brake mode switches since the start");
    let sacc = b.out(E, "brake.shaft.acceleration", "rad/s2", INDEP, output!(shaft_acceleration), "Air-brake shaft acceleration (tau29/I29 free, the driving pulley's acceleration when one drives, 0 stopped)");
    for (s, side) in SIDES.iter().enumerate() {
        b.out(E, &format!("cord.turns{side}"), "rev", INDEP, output!(o, s => o.cord_turns[s], s), format!("Return-cord turns on the {} pulley, N = phi / (2 pi): the cord's torque follows them (counted from the rope's rest length, or from the start with cord.reference = 0)", side.to_lowercase()));
    }
    b.state(ss, sacc, 3);
}

/// Forces on the trolley, the ropes, the tips, the seat and the feet; rope stretch and the
/// paddle junction (5100).
#[rustfmt::skip]
fn forces(b: &mut Builder) {
    b.out(E, "force.bungee", "N", INDEP, output!(bungee_force), "Bungee force on the trolley, x");
    b.out(E, "force.friction", "N", INDEP, output!(friction_force), "Rail friction force on the trolley, x");
    for (s, side) in SIDES.iter().enumerate() {
        b.out(E, &format!("force.rope{side}.tension"), "N", INDEP, output!(o, s => o.rope_tension[s], s), format!("{side} rope tension (negative: the taut-rope assumption fails)"));
    }
    for (s, side) in SIDES.iter().enumerate() {
        for (k, axis) in AXES.iter().enumerate() {
            b.out(E, &format!("force.tip{side}.{axis}"), "N", INDEP, output!(o, i => o.tip_force[i / 3][i % 3], 3 * s + k), format!("Rope force on the {} paddle tip, {axis} in W", side.to_lowercase()));
        }
    }
    for (k, axis) in AXES.iter().enumerate() {
        b.out(P, &format!("force.seat.{axis}"), "N", RESPONSE, output!(o, k => o.seat_force[k], k), format!("Seat force on the pelvis at the seat point S, {axis} in W"));
    }
    for (s, side) in SIDES.iter().enumerate() {
        for (k, axis) in AXES.iter().enumerate() {
            b.out(P, &format!("force.foot{side}.{axis}"), "N", RESPONSE, output!(o, i => o.foot_force[i / 3][i % 3], 3 * s + k), format!("Footrest force on the {} foot at the ankle joint centre, {axis} in W (depends on the contact model)", side.to_lowercase()));
        }
    }
    for (s, side) in SIDES.iter().enumerate() {
        b.out(E, &format!("rope.stretch{side}"), "m", INDEP, output!(o, s => o.rope_stretch[s], s), format!("Stretch of the {} compliant rope, s = l - l0 - R (phi - phi0) (0 with rigid ropes)", side.to_lowercase()));
    }
    for (k, axis) in AXES.iter().enumerate() {
        b.out(P, &format!("force.paddleJunction.{axis}"), "N", INDEP, output!(o, k => o.junction_force[k], k), format!("Force of the left half-paddle on the right one at the paddle middle, {axis} in W (paddle.junction = 1; 0 when the loop is cut)"));
    }
    for (k, axis) in AXES.iter().enumerate() {
        b.out(P, &format!("moment.paddleJunction.{axis}"), "N.m", INDEP, output!(o, k => o.junction_moment[k], k), format!("Moment of the left half-paddle on the right one about the paddle middle, {axis} in W (paddle.junction = 1)"));
    }
}

/// Paddle tips and the centre of mass in W (5200).
#[rustfmt::skip]
fn tips_and_centre_of_mass(b: &mut Builder) {
    for (s, side) in SIDES.iter().enumerate() {
        for (k, axis) in AXES.iter().enumerate() {
            b.out(P, &format!("tip.{}.{axis}", side.to_lowercase()), "m", POSITION, output!(o, i => o.tip_position[i / 3][i % 3], 3 * s + k), format!("{side} paddle-tip position, {axis} in W"));
        }
    }
    for (k, axis) in AXES.iter().enumerate() {
        b.out(P, &format!("athlete.com.{axis}"), "m", POSITION, output!(o, k => o.athlete_com[k], k), format!("Centre of mass of the paddler and paddle, {axis} in W"));
    }
}

/// Landmarks for drawing the paddler (5300).
#[rustfmt::skip]
fn landmarks(b: &mut Builder) {
    for (p, point) in POINT_NAMES.iter().enumerate() {
        for (k, axis) in AXES.iter().enumerate() {
            b.out(P, &format!("point.{point}.{axis}"), "m", POSITION, output!(o, i => o.points[i / 3][i % 3], 3 * p + k), format!("Landmark {point} (for drawing the paddler), {axis} in W"));
        }
    }
}

/// The 22 joints: angle, velocity, acceleration and (q2..q22) torque (5400).
#[rustfmt::skip]
fn joints(b: &mut Builder) {
    for (j, name) in JOINT_NAMES.iter().enumerate() {
        let q = b.out(P, &format!("joint.{name}.angle"), "rad", INDEP, output!(o, j => o.joint_angle[j], j), format!("Joint angle q{} ({name})", j + 1));
        let qd = b.out(P, &format!("joint.{name}.velocity"), "rad/s", INDEP, output!(o, j => o.joint_velocity[j], j), format!("Joint velocity of q{} ({name})", j + 1));
        let qdd = b.out(P, &format!("joint.{name}.acceleration"), "rad/s2", INDEP, output!(o, j => o.joint_acceleration[j], j), format!("Joint acceleration of q{} ({name})", j + 1));
        b.derivative(q, qd);
        b.derivative(qd, qdd);
        if j > 0 {
            b.out(P, &format!("joint.{name}.torque"), "N.m", RESPONSE, output!(o, j => o.joint_torque[j - 1], j), format!("Joint torque of q{} ({name}), recursive Newton-Euler", j + 1));
        }
    }
}

/// Powers of the ropes, the brake, the joints and the tips (5600).
#[rustfmt::skip]
fn power(b: &mut Builder) {
    for (s, side) in SIDES.iter().enumerate() {
        b.out(E, &format!("power.rope{side}"), "W", INDEP, output!(o, s => o.rope_power[s], s), format!("Power delivered by the {} rope to its pulley", side.to_lowercase()));
    }
    b.out(E, "power.brake", "W", INDEP, output!(brake_power), "Power dissipated by the air brake (>= 0)");
    b.out(P, "power.joints", "W", RESPONSE, output!(joint_power), "Net mechanical power of the joint torques");
    for (s, side) in SIDES.iter().enumerate() {
        b.out(E, &format!("power.tip{side}"), "W", INDEP, output!(o, s => o.tip_power[s], s), format!("Power the {} paddle tip delivers to its rope, tension times the rate of the rope length (equals power.rope{side} with rigid ropes)", side.to_lowercase()));
    }
    b.out(E, "power.ropeDamping", "W", INDEP, output!(rope_damping_power), "Power dissipated in the compliant ropes (>= 0; 0 with rigid ropes)");
}

/// Diagnostics (5700).
#[rustfmt::skip]
fn diagnostics(b: &mut Builder) {
    b.out(P, "diagnostics.taskResidual", "m", INDEP, output!(task_residual), "Norm of the inverse-kinematics task residual");
    b.out_bool(E, "diagnostics.ropeSlack", INDEP, output!(rope_slack), "True while a rope is slack: with rigid ropes a negative tension (the taut-rope assumption fails), with compliant ropes a rope that carries no force");
    b.out_bool(P, "diagnostics.seatLift", RESPONSE, output!(seat_lift), "True while the seat's vertical force is negative (the unilateral seat would lift off)");
    b.out_int(P, "diagnostics.ikJumps", INDEP, output!(ik_jumps), "Number of inverse-kinematics branch jumps (folds) detected since the start");
    b.out_bool(P, "diagnostics.contactSingular", RESPONSE, output!(contact_singular), "True while the contact system of contact.model = 0 is singular (seat point and ankles collinear): the contact forces are then the least-squares distribution");
    b.out_int(P, "diagnostics.ikArtefacts", INDEP, output!(ik_artefacts), "Number of excursions of a joint acceleration (q1...q22) above 300 rad/s^2 since the start, whatever the task source: no paddler's joint accelerates so fast, so each is an artefact of the motion's resolution (a snapped joint), logged once per excursion");
}

/// Centre-of-mass acceleration, seat moments, conditioning and contact violation (5800).
#[rustfmt::skip]
fn contact_extras(b: &mut Builder) {
    for (k, axis) in AXES.iter().enumerate() {
        b.out(P, &format!("athlete.com.acceleration.{axis}"), "m/s2", INDEP, output!(o, k => o.athlete_com_acceleration[k], k), format!("Acceleration of the paddler-and-paddle centre of mass relative to the trolley frame T, {axis} (exact, from the joint accelerations)"));
    }
    for (k, axis) in ["X", "Z"].iter().enumerate() {
        b.out(P, &format!("force.seat.moment{axis}"), "N.m", RESPONSE, output!(o, k => o.seat_moment[k], k), format!("Seat {} moment on the pelvis, W (constrained contact model; 0 with the pseudo-inverse)", if k == 0 { "roll (about x)" } else { "yaw (about z)" }));
    }
    b.out(P, "diagnostics.ikConditioning", "", INDEP, output!(ik_conditioning), "Smallest eigenvalue of the inverse-kinematics criterion's reduced Hessian on the task manifold (goes to 0 at a fold): of the whole-cycle problem, the same at every instant (ik.resolution = 1), or of the pointwise criterion at this instant (ik.resolution = 0)");
    b.out(P, "diagnostics.contactViolation", "N", RESPONSE, output!(contact_violation), "Largest violation of the contact constraints (unilateral seat, friction pyramids, strap, seat roll capacity) by the distribution in use: 0 when they all hold; with the pseudo-inverse (contact.model = 0), which ignores them, how far it is from admissible");
}
