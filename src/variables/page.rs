//! The documentation pages (`documentation/index.html`) of the FMUs, written from the
//! tables in the words of each standard ([`Dialect`]): the monolith's page of the FMI 2.0
//! FMU and of the FMI 3.0 FMU (which adds a section on what differs), and the pages of the
//! two split FMUs (FMI 2.0 only).

use std::fmt::Write as _;

use super::{
    fmt_f64, guid, guid_of, log_categories, lookup_of, table_of, Api, Dialect, ModelKind, Start,
    MODEL_NAME,
};

pub(super) fn html_escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

fn bool_str(b: bool) -> &'static str {
    if b {
        "true"
    } else {
        "false"
    }
}

/// The log categories' names as a list of `<code>` items.
fn category_list(dialect: Dialect) -> String {
    log_categories(dialect)
        .iter()
        .map(|c| format!("<code>{}</code>", c.0))
        .collect::<Vec<_>>()
        .join(", ")
}

/// The documentation page of model `kind` in the words of `dialect` (the split FMUs exist
/// in FMI 2.0 only: their page is the same in both). `token` is the FMI 3.0 FMU's
/// instantiation token, which its page names (given by [`crate::description3`], which
/// computes it; unused in FMI 2.0, whose pages name the GUID).
pub fn documentation_page(kind: ModelKind, dialect: Dialect, token: &str) -> String {
    let mut h = match kind {
        ModelKind::Monolith => monolith_head(dialect, token),
        _ => split_documentation_head(kind),
    };
    variable_rows(&mut h, kind, dialect);
    h.push_str("</table>\n</body>\n</html>\n");
    h
}

/// The monolith's page up to its variable table.
fn monolith_head(dialect: Dialect, token: &str) -> String {
    let mut h = intro(dialect, token);
    if dialect == Dialect::Fmi3 {
        h.push_str(&fmi3_section(token));
    }
    h.push_str(CONVENTIONS_AND_METHODS);
    h.push_str(&capabilities(dialect));
    h.push_str(VARIABLES_HEAD);
    h
}

/// The page's head, title and introduction.
fn intro(dialect: Dialect, token: &str) -> String {
    let (title, identity) = match dialect {
        Dialect::Fmi2 => (
            format!("{MODEL_NAME} FMU"),
            format!("FMI 2.0 Co-Simulation FMU (GUID <code>{}</code>)", guid()),
        ),
        Dialect::Fmi3 => (
            format!("{MODEL_NAME} FMI 3.0 FMU"),
            format!(
                "FMI 3.0 Co-Simulation FMU (instantiation token <code>{}</code>)",
                token
            ),
        ),
    };
    format!(
        r#"<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<title>{title}</title>
<style>
body {{ font-family: sans-serif; max-width: 70em; margin: 2em auto; line-height: 1.4; }}
table {{ border-collapse: collapse; font-size: 0.9em; }}
th, td {{ border: 1px solid #bbb; padding: 0.2em 0.5em; text-align: left; vertical-align: top; }}
th {{ background: #eee; }}
code {{ font-size: 0.95em; }}
</style>
</head>
<body>
<h1>{MODEL_NAME}: paddling on a kayak ergometer</h1>
<p><img src="../model.png" alt="Schematic of the kayak ergometer" style="max-width: 100%"></p>
<p>An {identity} after Begon &amp; Sardain,
"Simulation of Paddling on Ergometer". A kayaker sits on a trolley (seat + footrest) that slides
fore-aft on the ergometer's rail, held back by a bungee cord. Two ropes run from the paddle tips
to two pulleys that drive an air-brake flywheel through freewheels. The paddler's motion is
prescribed by seven kinematic tasks (paddle middle position, paddle azimuth and elevation,
pelvis and thorax axial rotation), as the paper's Fourier series (parameter
<code>task.source</code> = 0, with <code>task.harmonics</code> harmonics), as FMU inputs
(<code>task.source</code> = 1) or as a periodic table of one cycle read from a file
(<code>task.source</code> = 2, <code>task.file</code>; <code>scripts/fit-tasks</code> of the
project writes one from measured task signals). The FMU computes
the joint angles by inverse kinematics, the trolley and air-brake motion by forward dynamics
(freewheel mode switches are located as internal events inside <code>{do_step}</code>) and the
contact forces and joint torques by inverse dynamics.</p>
"#,
        do_step = Api::DoStep.words(dialect),
    )
}

/// The conventions and the sections on the inverse kinematics and the contact forces (the
/// same in both standards).
const CONVENTIONS_AND_METHODS: &str = r#"<h2>Conventions</h2>
<ul>
<li>SI units; angles in rad (display unit deg).</li>
<li>World frame W: x forward (towards the air brake), y to the paddler's left, z up. The
kinematic tasks are expressed in the trolley frame T (parallel to W, origin at the seat point).</li>
<li>Forces are those acting on the paddler (rope on tip, seat on pelvis, footrest on foot),
except <code>force.bungee</code> and <code>force.friction</code>, which act on the trolley.</li>
</ul>
<h2>Inverse kinematics and contact forces</h2>
<ul>
<li>The redundant upper body is resolved over the whole paddling cycle
(<code>ik.resolution</code> = 1, the default): the periodic motion that minimises the criterion
H = &Sigma; w<sub>i</sub> ((q<sub>i</sub> &minus; mid<sub>i</sub>)/range<sub>i</sub>)<sup>2</sup>
+ &kappa; &Sigma; ((q<sub>i</sub> &minus; mid<sub>i</sub>)/half-range<sub>i</sub>)<sup>8</sup>
(<code>ik.weight.*</code>, <code>ik.term.rangeBarrier</code>) summed over 256 phase nodes,
plus the smoothing term &mu; &Sigma; |D Q''|<sup>2</sup> (<code>ik.wholeCycle.smoothing</code>)
and a barrier that makes the joint ranges hard bounds (<code>ik.wholeCycle.boundBarrier</code>),
solved at initialisation by a homotopy from the default technique; at every instant the pose is
the one of the task manifold closest to that cycle. External tasks follow the whole-cycle motion
of the parameter tasks (<code>task.*</code>, <code>task.strokeRate</code>). A failure of the
resolution is logged and the motion then follows the pointwise criterion. The default run:
centre-of-mass acceleration relative to the trolley 1.8 m/s&sup2; sideways and 2.6 m/s&sup2; in
all, every joint inside its range, largest joint torque 237 N&middot;m.
<code>ik.resolution</code> = 0 resolves it instant by instant, the paper's approach: the minimum
of H at each instant, which folds and jumps between branches away from the tasks its weights
were tuned for. The paper's criterion (every weight 1, &kappa; = 0, pointwise) is softer still:
about 0.3 s after each catch its thorax swings sideways and the centre of mass accelerates at
about 12 m/s&sup2;. <code>diagnostics.ikConditioning</code> is the smallest eigenvalue of the
criterion's reduced Hessian (of the whole-cycle problem by default), which goes to 0 at a fold.
The Fourier and Table tasks follow the athlete (<code>task.followAthlete</code>): the mean paddle
position scales with the arm length.</li>
<li>Contact forces (<code>contact.model</code>): 1, the default, is a constrained distribution
of the seat force, a seat roll moment and the two foot forces: the six root equations hold
exactly, the weighted norm of the forces is least, the seat is unilateral, friction pyramids
hold at the seat (<code>contact.seat.friction</code>) and the feet
(<code>contact.foot.friction</code>), each foot pulls at most <code>contact.foot.strapForce</code>
on its strap, and the seat's roll moment stays within <code>contact.seat.rollArm</code> times its
vertical force. The seat's yaw moment is its friction torque opposing the pelvis rotation,
&minus;&mu; r<sub>seat</sub> F<sub>z</sub> tanh(q&#775;<sub>1</sub>/&omega;<sub>s</sub>). When no
distribution meets every constraint the least-violation one is used and
<code>diagnostics.contactViolation</code> reports the violation in N. 0 is the paper's weighted
pseudo-inverse (eq. 19, weights <code>contact.*.weight.*</code>), which the paper reports does
not reproduce measured forces; with it the per-foot forces and leg torques depend on the
weights, and <code>diagnostics.contactViolation</code> tells how far it is from the constraints
of model 1. A negative seat vertical force is reported by <code>diagnostics.seatLift</code>.</li>
<li>The paper's configuration: every <code>ik.weight.*</code> = 1,
<code>ik.term.rangeBarrier</code> = 0, <code>ik.resolution</code> = 0,
<code>task.followAthlete</code> = false, <code>contact.model</code> = 0.</li>
<li>Ropes (<code>rope.model</code>): 0, the default and the paper's, inextensible; 1 compliant,
each rope a damped linear spring between its tip and its pulley (after Hiley &amp; Yeadon 2003):
stretch s = l &minus; l<sub>0</sub> &minus; R (&phi; &minus; &phi;<sub>0</sub>), tension
k s + c &#7661; while taut and 0 while slack (both switches located as events), the pulley angles
and speeds become states. <code>rope.stiffness</code> 2e4 N/m and <code>rope.damping</code>
1000 N&middot;s/m are estimated (a 3 m cord of 4 mm braid; the catch critically damped). The
catch's force step becomes a rise over about 23 ms, but its height stays: the prescribed tips
must still accelerate the shaft.</li>
<li>Half-paddles (<code>paddle.junction</code>): 0, the default and the paper's, the loop cut
at the paddle middle with no force between the hands; 1 a rigid paddle, the halves exchanging
the wrench at the middle of least sum of squared arm torques (outputs
<code>force.paddleJunction.*</code>, <code>moment.paddleJunction.*</code>). It is internal: the
contacts and every torque outside the arms are unchanged; on the default run it divides the
mean squared arm torque by 3.</li>
</ul>
"#;

/// The header of the variable table.
const VARIABLES_HEAD: &str = r#"<h2>Variables</h2>
<table>
<tr><th>#</th><th>Name</th><th>VR</th><th>Type</th><th>Causality</th><th>Variability</th><th>Start</th><th>Unit</th><th>Description</th></tr>
"#;

/// The capabilities, in the function names of `dialect`.
fn capabilities(dialect: Dialect) -> String {
    let (set_input_derivatives, reset, exit_initialization, error, early, model_exchange) =
        match dialect {
        Dialect::Fmi2 => (
            "fmi2SetRealInputDerivatives",
            "fmi2Reset",
            "fmi2ExitInitializationMode",
            "fmi2Error",
            "<code>fmi2Discard</code> (state StepFailed: outputs, status and \
             <code>fmi2Terminate</code>), with <code>fmi2GetRealStatus(fmi2LastSuccessfulTime)</code> \
             the time reached",
            MODEL_EXCHANGE,
        ),
        Dialect::Fmi3 => (
            "input derivatives (FMI 2.0 only)",
            "fmi3Reset",
            "fmi3ExitInitializationMode",
            "fmi3Error",
            "<code>earlyReturn</code> true with fmi3OK and <code>lastSuccessfulTime</code> the \
             time reached, from which the importer goes on, when it instantiated with \
             <code>earlyReturnAllowed</code>; fmi3Discard with that <code>lastSuccessfulTime</code> \
             otherwise",
            "<li>Model Exchange: in the FMI 2.0 FMU <code>KayakErgometer.fmu</code> only (this \
             FMU is Co-Simulation).</li>",
        ),
    };
    format!(
        r#"<h2>Capabilities</h2>
<ul>
<li>Variable communication step size; input derivatives of order 1 and 2 through
<code>{set_input_derivatives}</code> (used for the coming step only; without them the FMU
estimates the derivatives from the input history).</li>
<li><code>{get_output_derivatives}</code> (order 1) for the outputs whose derivative is
also an output (marked below).</li>
<li>FMU state get/set/free and serialisation (versioned, portable byte format);
<code>{reset}</code>.</li>
<li>Log categories: {cats}.</li>
<li>Tunable parameters (settable at communication points): <code>task.strokeRate</code>,
<code>task.harmonics</code>, the Fourier coefficients, <code>brake.p0..p2</code>,
<code>bungee.a1..a3</code>.</li>
<li>Task table (<code>task.source</code> = 2): <code>task.file</code> names a text file, relative
paths resolved against the FMU's <code>resources</code> directory. Lines starting with
<code>#</code> are comments; the header is <code>phase</code> and the seven task input names (any
order); each row holds the phase u (fraction of a cycle; strictly increasing from 0 to 1, the
last row repeating the first) and the seven values (m, rad). The FMU uses the periodic cubic
spline through the rows (continuous second derivatives, exact derivatives) at
u = frac(&beta;/2&pi;), &beta; the cycle phase of <code>task.strokeRate</code> (u = 0 at t = 0).
The file is read and checked at <code>{exit_initialization}</code>: a missing file, wrong
columns, a cycle that does not close and non-finite values give {error} with a message
naming the file and the line. The table is part of a saved FMU state.</li>
<li>Bounded steps: one communication step covers at most 250 000 kinematic nodes (500 s at the
default <code>solver.kinematicsStep</code> of 2 ms, about 8 s of CPU). A longer step is
refused before any work with {error} and a log line; the instance stays at its time and goes
on. A step whose integrator takes more than 10<sup>6</sup> internal steps (a tiny
<code>solver.maxStep</code>) ends early at the last kinematic node reached: {early}.</li>
{model_exchange}
</ul>
"#,
        get_output_derivatives = Api::GetOutputDerivatives.words(dialect),
        cats = category_list(dialect),
    )
}

/// The Model Exchange item of the FMI 2.0 page.
const MODEL_EXCHANGE: &str = r#"<li>Model Exchange (instantiate with fmi2ModelExchange): 4 continuous states
(<code>trolley.position</code>, <code>trolley.velocity</code>, <code>brake.shaft.angle</code>,
<code>brake.shaft.speed</code>) whose derivatives are <code>trolley.velocity</code>,
<code>trolley.acceleration</code>, <code>brake.shaft.speed</code> and
<code>brake.shaft.acceleration</code>; 3 event indicators, the freewheel switch indicators of
the current mode (a switch happens where one rises through zero after it has been below
&minus;10<sup>&minus;6</sup> of its scale in the mode: the arming rule);
<code>fmi2NewDiscreteStates</code> switches the mode and resets the shaft speed. Rigid ropes
and the Fourier or Table task sources only (<code>rope.model</code> = 1 and
<code>task.source</code> = 1 are refused at <code>fmi2ExitInitializationMode</code>);
parameters are fixed after initialisation. Outputs are evaluated when read, at the time and
states last set.</li>"#;

/// The FMI 3.0 page's section on what differs from the FMI 2.0 FMU.
fn fmi3_section(token: &str) -> String {
    format!(
        r#"<h2>FMI 3.0</h2>
<p>This is the FMI 3.0 Co-Simulation FMU <code>{fmu}</code> (instantiation token
<code>{token}</code>). It runs the same physics with the same variables, names, value references,
units and start values as the FMI 2.0 FMU <code>KayakErgometer.fmu</code> (GUID
<code>{guid}</code>), from the same library; on a 2 s run at the default 1 ms step both give every
output equal within 1e-9 (measured: identical). What differs:</p>
<ul>
<li>Types: Real variables are <code>Float64</code>, Integer ones <code>Int32</code>; Booleans are
C <code>bool</code>. The independent variable <code>time</code> [s] has value reference 0
(fmi3GetFloat64 returns the FMU's time; it cannot be set).</li>
<li><code>fmi3EnterInitializationMode</code> takes the tolerance, start and stop time (in FMI 2.0 a
separate call). <code>fmi3DoStep</code> returns <code>eventHandlingNeeded</code> and
<code>terminateSimulation</code> false and <code>lastSuccessfulTime</code> the FMU's time after
the step; <code>earlyReturn</code> is true only after a step that reached the bound on its work
(see Bounded steps) when the importer allowed early returns.</li>
<li>No event mode (<code>hasEventMode</code> false; <code>eventModeUsed</code> = true is refused at
instantiation): the air-brake mode switches are located inside <code>fmi3DoStep</code> as
internal events, as in the FMI 2.0 Co-Simulation FMU, located to <code>solver.eventTolerance</code>
and reported under <code>logEvents</code>: no input changes at a switch, so an importer has
nothing to do there (<code>brake.mode</code> shows it at the next communication point), and
handing the switches to the importer would only stop every step at each catch and release.
<code>fmi3EnterEventMode</code>, <code>fmi3EnterStepMode</code> and
<code>fmi3UpdateDiscreteStates</code> return fmi3Error.</li>
<li>No intermediate update (<code>providesIntermediateUpdate</code> false), no
clocks, no configuration mode, no directional or adjoint derivatives: those functions exist and
return fmi3Error with a log line.</li>
<li>Input derivatives: FMI 3.0 Co-Simulation has no fmi3SetInputDerivatives; with External tasks
(<code>task.source</code> = 1) the FMU estimates the input derivatives from the input history.
<code>fmi3GetOutputDerivatives</code> gives order 1 of the outputs marked below.</li>
<li>FMU state: <code>fmi3GetFMUState</code>, <code>fmi3SetFMUState</code>,
<code>fmi3FreeFMUState</code>, <code>fmi3SerializedFMUStateSize</code>,
<code>fmi3SerializeFMUState</code>, <code>fmi3DeserializeFMUState</code>; the byte format is the
FMI 2.0 FMU's, and a restored state continues bit-identically.</li>
<li><code>resourcePath</code> is a directory path (FMI 2.0: a URI); the default parameter set is
read from <code>parameters.json</code> there.</li>
</ul>
"#,
        fmu = super::FMU3_FILE,
        guid = guid(),
    )
}

/// The documentation page of a split FMU, up to its variable table.
fn split_documentation_head(kind: ModelKind) -> String {
    let name = kind.identifier();
    let (title, body) = match kind {
        ModelKind::Paddler => (
            "the paddler of the kayak ergometer, one side of a coupled system",
            r#"<p>The paddler of KayakErgometer (Begon &amp; Sardain, "Simulation of Paddling on
Ergometer") without the ergometer: the seven kinematic tasks (Fourier series, or inputs when
<code>task.source</code> = 1) give the joint angles by inverse kinematics; the inverse dynamics
gives the seat and footrest forces and the joint torques against the trolley motion
(<code>trolley.position</code>, <code>.velocity</code>, <code>.acceleration</code>, along W x)
and the rope forces on the paddle tips (<code>force.tipRight/Left.{x,y,z}</code>, in W) given
as inputs.</p>
<ul>
<li>Outputs for the ergometer side: the paddle-tip position, velocity and acceleration
relative to the trolley frame T (<code>tip.right.relative.*</code>,
<code>tip.left.relative.*</code>), <code>athlete.momentumRate.x</code> (the sum of
m<sub>b</sub> a<sub>b,x</sub> of the paddler and paddle relative to T) and
<code>athlete.totalMass</code>. The motion is prescribed, so none of them depends on an input:
coupling them to an ergometer creates no algebraic loop.</li>
<li>The inverse-dynamics outputs (contact forces, joint torques, joint power, contact
violation, seat lift) use the inputs set at the same communication point (direct feedthrough,
declared in ModelStructure); the positions in W use <code>trolley.position</code>.</li>
<li>Derivatives of the trolley and force inputs (fmi2SetRealInputDerivatives) are accepted and
not used; those of the task inputs are used as in KayakErgometer.</li>
<li>The per-foot forces and the leg torques depend on the contact model; the paper reports
that its pseudo-inverse does not reproduce measured forces.</li>
</ul>"#,
        ),
        _ => (
            "the air-brake ergometer, one side of a coupled system",
            r#"<p>The ergometer of KayakErgometer (Begon &amp; Sardain, "Simulation of Paddling on
Ergometer") without the paddler: the trolley on its rail (bungee, optional rail friction), the
two ropes, the freewheel pulleys with their return cords and the air-brake shaft. Inputs: the
paddle-tip position, velocity and acceleration relative to the trolley frame T
(<code>tip.right.relative.*</code>, <code>tip.left.relative.*</code>) and
<code>athlete.momentumRate.x</code>, the sum of m<sub>b</sub> a<sub>b,x</sub> of the paddler and
paddle relative to T; parameter <code>athlete.totalMass</code>, the mass the trolley carries.</p>
<ul>
<li>Inside a communication step the tip motion is extended from its value, velocity and
acceleration at the step start (T(t0+s) = p + v s + a s&sup2;/2, plus the derivatives of the
acceleration inputs when the master gives them), and the momentum rate is held (or extended by
its derivatives). The error this makes, against the monolith, is the coupling error: first
order in the communication step.</li>
<li>The freewheel mode switches (catch and release of each pulley, shaft stop) are events
located inside fmi2DoStep by root finding, as in KayakErgometer.</li>
<li>The outputs at the end of a step use the inputs at its start only: no direct
feedthrough.</li>
<li>Wiring checks: <code>coupling.paddlerMass</code> (connect it to the paddler's
<code>athlete.totalMass</code>; 0 = not connected) must equal <code>athlete.totalMass</code>;
a tip position input farther than <code>coupling.maxTipJump</code> from where the previous
step's extension put it is refused by fmi2DoStep with an error naming the input.</li>
</ul>"#,
        ),
    };
    format!(
        r#"<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<title>{name} FMU</title>
<style>
body {{ font-family: sans-serif; max-width: 70em; margin: 2em auto; line-height: 1.4; }}
table {{ border-collapse: collapse; font-size: 0.9em; }}
th, td {{ border: 1px solid #bbb; padding: 0.2em 0.5em; text-align: left; vertical-align: top; }}
th {{ background: #eee; }}
code {{ font-size: 0.95em; }}
</style>
</head>
<body>
<h1>{name}: {title}</h1>
<p>An FMI 2.0 Co-Simulation FMU (GUID <code>{guid}</code>), one of the two sides of the split
KayakErgometer system (KayakPaddler + AirBrakeErgometer, packaged together as
<code>KayakSplit.ssp</code>), whose coupled run equals the monolithic KayakErgometer FMU up to
a coupling error of first order in the communication step.</p>
{body}
<h2>Conventions</h2>
<ul>
<li>SI units; angles in rad (display unit deg).</li>
<li>World frame W: x forward (towards the air brake), y to the paddler's left, z up. The
trolley frame T is parallel to W and translates along x by <code>trolley.position</code>.</li>
<li>Forces are those acting on the paddler (rope on tip, seat on pelvis, footrest on foot),
except <code>force.bungee</code> and <code>force.friction</code>, which act on the trolley.</li>
<li>Log categories: {cats}. Variable communication step size; FMU state get/set and
serialisation; <code>fmi2Reset</code>.</li>
</ul>
<h2>Variables</h2>
<table>
<tr><th>#</th><th>Name</th><th>VR</th><th>Type</th><th>Causality</th><th>Variability</th><th>Start</th><th>Unit</th><th>Description</th></tr>
"#,
        guid = guid_of(kind),
        cats = category_list(Dialect::Fmi2),
    )
}

/// The rows of the variable table of the documentation page.
fn variable_rows(h: &mut String, kind: ModelKind, dialect: Dialect) {
    for (i, v) in table_of(kind).iter().enumerate() {
        let start = match v.start {
            Start::None => String::new(),
            Start::Real(x) => fmt_f64(x),
            Start::Integer(x) => x.to_string(),
            Start::Boolean(x) => bool_str(x).to_string(),
            Start::String(x) => format!("\"{}\"", html_escape(x)),
        };
        let mut desc = html_escape(v.description_in(dialect));
        if let Some(d) = v.derivative_vr.and_then(|vr| lookup_of(kind, vr)) {
            let _ = write!(
                desc,
                " (time derivative: <code>{}</code>, also via {})",
                html_escape(&d.name),
                Api::GetOutputDerivatives.words(dialect)
            );
        }
        let _ = writeln!(
            h,
            "<tr><td>{}</td><td><code>{}</code></td><td>{}</td><td>{:?}</td><td>{:?}</td><td>{:?}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
            i + 1,
            html_escape(&v.name),
            v.vr,
            v.var_type,
            v.causality,
            v.variability,
            start,
            v.unit.unwrap_or(""),
            desc
        );
    }
}
