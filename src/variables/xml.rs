//! `modelDescription.xml` of the FMI 2.0 FMUs, written from the tables with quick-xml, and
//! the elements that the FMI 3.0 description ([`crate::description3`]) shares with it (unit
//! definitions, log categories in each standard's words, default experiment).

use std::io;

use quick_xml::events::{BytesDecl, BytesText, Event};
use quick_xml::Writer;

use super::{
    fmt_f64, log_categories, model_text, table_of, Causality, Dialect, Initial, ModelKind, Start,
    VarType, Variability, Variable, DEFAULT_START_TIME, DEFAULT_STEP_SIZE, DEFAULT_STOP_TIME,
    DEFAULT_TOLERANCE, UNITS,
};

/// The XML writer of the descriptions (two-space indent).
pub(crate) type Xml = Writer<Vec<u8>>;

/// A writer with the XML declaration written.
pub(crate) fn new_writer() -> io::Result<Xml> {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    Ok(w)
}

/// The written text, with a final newline.
pub(crate) fn finish(w: Xml) -> io::Result<String> {
    let mut s = String::from_utf8(w.into_inner()).map_err(io::Error::other)?;
    s.push('\n');
    Ok(s)
}

/// The FMI attribute value of a causality.
pub(crate) fn causality_name(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::Input => "input",
        Causality::Output => "output",
    }
}

/// The FMI attribute value of a variability.
pub(crate) fn variability_name(v: Variability) -> &'static str {
    match v {
        Variability::Fixed => "fixed",
        Variability::Tunable => "tunable",
        Variability::Discrete => "discrete",
        Variability::Continuous => "continuous",
    }
}

/// The FMI attribute value of `initial`.
pub(crate) fn initial_name(i: Initial) -> &'static str {
    match i {
        Initial::Exact => "exact",
        Initial::Calculated => "calculated",
    }
}

/// `<UnitDefinitions>`: every unit of [`UNITS`] (the same in both standards).
pub(crate) fn write_units(w: &mut Xml) -> io::Result<()> {
    w.create_element("UnitDefinitions")
        .write_inner_content(|w| {
            for u in UNITS.iter() {
                w.create_element("Unit")
                    .with_attribute(("name", u.name))
                    .write_inner_content(|w| {
                        let mut e = w.create_element("BaseUnit");
                        let exps = [("kg", u.kg), ("m", u.m), ("s", u.s), ("rad", u.rad)];
                        let strs: Vec<(&str, String)> = exps
                            .iter()
                            .filter(|(_, x)| *x != 0)
                            .map(|(n, x)| (*n, x.to_string()))
                            .collect();
                        for (n, x) in &strs {
                            e = e.with_attribute((*n, x.as_str()));
                        }
                        let f = fmt_f64(u.factor);
                        if u.factor != 1.0 {
                            e = e.with_attribute(("factor", f.as_str()));
                        }
                        e.write_empty()?;
                        if let Some((dn, df)) = u.display {
                            let f = fmt_f64(df);
                            w.create_element("DisplayUnit")
                                .with_attributes([("name", dn), ("factor", f.as_str())])
                                .write_empty()?;
                        }
                        Ok(())
                    })?;
            }
            Ok(())
        })?;
    Ok(())
}

/// `<LogCategories>` in the words of `dialect`.
pub(crate) fn write_log_categories(w: &mut Xml, dialect: Dialect) -> io::Result<()> {
    w.create_element("LogCategories").write_inner_content(|w| {
        for (n, d) in log_categories(dialect) {
            w.create_element("Category")
                .with_attributes([("name", n), ("description", d)])
                .write_empty()?;
        }
        Ok(())
    })?;
    Ok(())
}

/// `<DefaultExperiment>` (the same in both standards).
pub(crate) fn write_default_experiment(w: &mut Xml) -> io::Result<()> {
    let (t0, t1, h, tol) = (
        fmt_f64(DEFAULT_START_TIME),
        fmt_f64(DEFAULT_STOP_TIME),
        fmt_f64(DEFAULT_STEP_SIZE),
        fmt_f64(DEFAULT_TOLERANCE),
    );
    w.create_element("DefaultExperiment")
        .with_attributes([
            ("startTime", t0.as_str()),
            ("stopTime", t1.as_str()),
            ("tolerance", tol.as_str()),
            ("stepSize", h.as_str()),
        ])
        .write_empty()?;
    Ok(())
}

/// Model Exchange (the monolith): the continuous states in state order as (table position,
/// position of its derivative); empty unless every state is declared.
fn me_states(table: &[Variable]) -> Vec<(usize, usize)> {
    let mut states: Vec<(usize, usize)> = Vec::new();
    for k in 0..crate::simulation::ME_NX {
        let s = table.iter().position(|v| v.state == Some(k));
        let d = s
            .and_then(|i| table[i].derivative_vr)
            .and_then(|vr| table.iter().position(|u| u.vr == vr));
        if let (Some(s), Some(d)) = (s, d) {
            states.push((s, d));
        }
    }
    if states.len() != crate::simulation::ME_NX {
        states.clear();
    }
    states
}

/// The FMI 2.0 modelDescription.xml of model `kind` with the given GUID.
pub(super) fn write_model_description(kind: ModelKind, guid: &str) -> io::Result<String> {
    let mut w = new_writer()?;
    let table = table_of(kind);
    let states = me_states(table);
    let me = !states.is_empty();
    let n_indicators = if me { crate::simulation::ME_NZ } else { 0 }.to_string();
    w.create_element("fmiModelDescription")
        .with_attributes([
            ("fmiVersion", "2.0"),
            ("modelName", kind.identifier()),
            ("guid", guid),
            ("description", model_text(kind)),
            (
                "generationTool",
                concat!("kayak_ergometer ", env!("CARGO_PKG_VERSION")),
            ),
            ("version", env!("CARGO_PKG_VERSION")),
            ("variableNamingConvention", "structured"),
            ("numberOfEventIndicators", n_indicators.as_str()),
        ])
        .write_inner_content(|w| {
            write_interfaces(w, kind, me)?;
            write_units(w)?;
            write_log_categories(w, Dialect::Fmi2)?;
            write_default_experiment(w)?;
            write_model_variables(w, table, &states)?;
            write_model_structure(w, table, &states)
        })?;
    finish(w)
}

/// `<ModelExchange>` (when `me`) and `<CoSimulation>`.
fn write_interfaces(w: &mut Xml, kind: ModelKind, me: bool) -> io::Result<()> {
    if me {
        w.create_element("ModelExchange")
            .with_attributes([
                ("modelIdentifier", kind.identifier()),
                ("needsExecutionTool", "false"),
                ("completedIntegratorStepNotNeeded", "false"),
                ("canBeInstantiatedOnlyOncePerProcess", "false"),
                ("canNotUseMemoryManagementFunctions", "true"),
                ("canGetAndSetFMUstate", "true"),
                ("canSerializeFMUstate", "true"),
                ("providesDirectionalDerivative", "false"),
            ])
            .write_empty()?;
    }
    w.create_element("CoSimulation")
        .with_attributes([
            ("modelIdentifier", kind.identifier()),
            ("needsExecutionTool", "false"),
            ("canHandleVariableCommunicationStepSize", "true"),
            ("canInterpolateInputs", "true"),
            ("maxOutputDerivativeOrder", "1"),
            ("canRunAsynchronuously", "false"),
            ("canBeInstantiatedOnlyOncePerProcess", "false"),
            ("canNotUseMemoryManagementFunctions", "true"),
            ("canGetAndSetFMUstate", "true"),
            ("canSerializeFMUstate", "true"),
            ("providesDirectionalDerivative", "false"),
        ])
        .write_empty()?;
    Ok(())
}

/// `<ModelVariables>`: each entry after an `Index` comment; a state derivative names its
/// state (1-based position).
fn write_model_variables(
    w: &mut Xml,
    table: &[Variable],
    states: &[(usize, usize)],
) -> io::Result<()> {
    w.create_element("ModelVariables")
        .write_inner_content(|w| {
            for (i, v) in table.iter().enumerate() {
                w.write_event(Event::Comment(BytesText::new(&format!(
                    " Index {} ",
                    i + 1
                ))))?;
                let of = states.iter().find(|(_, d)| *d == i).map(|(s, _)| s + 1);
                write_variable(w, v, of)?;
            }
            Ok(())
        })?;
    Ok(())
}

/// `<ModelStructure>`: outputs, state derivatives (Model Exchange) and initial unknowns.
fn write_model_structure(
    w: &mut Xml,
    table: &[Variable],
    states: &[(usize, usize)],
) -> io::Result<()> {
    w.create_element("ModelStructure")
        .write_inner_content(|w| {
            write_outputs(w, table, states)?;
            if !states.is_empty() {
                write_derivatives(w, states)?;
            }
            // Initial values depend on the inputs and on (nearly) every parameter:
            // no dependencies attribute = depends on all knowns.
            w.create_element("InitialUnknowns")
                .write_inner_content(|w| {
                    for (i, v) in table.iter().enumerate() {
                        if v.causality == Causality::Output
                            && v.initial == Some(Initial::Calculated)
                        {
                            let idx = (i + 1).to_string();
                            w.create_element("Unknown")
                                .with_attribute(("index", idx.as_str()))
                                .write_empty()?;
                        }
                    }
                    Ok(())
                })?;
            Ok(())
        })?;
    Ok(())
}

/// `<Outputs>` with their dependencies (1-based positions).
///
/// No direct feedthrough: the outputs at a communication point are those computed by the
/// last fmi2DoStep (or at initialisation); inputs set at that point act only on the coming
/// step. So outputs depend on no input at the same instant (dependencies=""), and coupling
/// the task inputs to another model fed by these outputs creates no algebraic loop. The split
/// KayakPaddler is the exception: its inverse-dynamics outputs use the trolley motion and tip
/// forces set at the same instant (the [`super::Feedthrough`] column). In Model Exchange (the
/// monolith) every output is a function of the time and the continuous states: they are
/// listed (a superset: not every output uses the shaft angle).
fn write_outputs(w: &mut Xml, table: &[Variable], states: &[(usize, usize)]) -> io::Result<()> {
    let state_deps: Vec<String> = states.iter().map(|(s, _)| (s + 1).to_string()).collect();
    w.create_element("Outputs").write_inner_content(|w| {
        for (i, v) in table.iter().enumerate() {
            if v.causality != Causality::Output {
                continue;
            }
            let deps: Vec<String> = v
                .depends_on
                .iter()
                .filter_map(|n| table.iter().position(|u| u.name == *n))
                .map(|j| (j + 1).to_string())
                .chain(state_deps.iter().cloned())
                .collect();
            let (idx, deps) = ((i + 1).to_string(), deps.join(" "));
            w.create_element("Unknown")
                .with_attributes([("index", idx.as_str()), ("dependencies", deps.as_str())])
                .write_empty()?;
        }
        Ok(())
    })?;
    Ok(())
}

/// `<Derivatives>`: each state derivative and the states it depends on
/// ([`crate::simulation::ME_DERIVATIVE_DEPENDENCIES`]).
fn write_derivatives(w: &mut Xml, states: &[(usize, usize)]) -> io::Result<()> {
    w.create_element("Derivatives").write_inner_content(|w| {
        for (k, (_, d)) in states.iter().enumerate() {
            let idx = (d + 1).to_string();
            let deps: Vec<String> = crate::simulation::ME_DERIVATIVE_DEPENDENCIES[k]
                .iter()
                .map(|j| (states[*j].0 + 1).to_string())
                .collect();
            let deps = deps.join(" ");
            w.create_element("Unknown")
                .with_attributes([("index", idx.as_str()), ("dependencies", deps.as_str())])
                .write_empty()?;
        }
        Ok(())
    })?;
    Ok(())
}

/// The start attribute of `v` (None for outputs); Strings as they are.
pub(crate) fn start_text(v: &Variable) -> Option<String> {
    match v.start {
        Start::None => None,
        Start::Real(x) => Some(fmt_f64(x)),
        Start::Integer(x) => Some(x.to_string()),
        Start::Boolean(x) => Some(if x { "true" } else { "false" }.to_string()),
        Start::String(x) => Some(x.to_string()),
    }
}

/// Writes one ScalarVariable; `derivative_of` is the 1-based position of the state whose
/// derivative it is (Model Exchange).
fn write_variable(w: &mut Xml, v: &Variable, derivative_of: Option<usize>) -> io::Result<()> {
    let vr = v.vr.to_string();
    let mut attrs: Vec<(&str, &str)> = vec![
        ("name", v.name.as_str()),
        ("valueReference", vr.as_str()),
        ("description", v.description_in(Dialect::Fmi2)),
        ("causality", causality_name(v.causality)),
        ("variability", variability_name(v.variability)),
    ];
    if let Some(i) = v.initial {
        attrs.push(("initial", initial_name(i)));
    }
    let start = start_text(v);
    let (min, max) = (v.min.map(|m| m.to_string()), v.max.map(|m| m.to_string()));
    let derivative = derivative_of.map(|i| i.to_string());
    let tag = match v.var_type {
        VarType::Real => "Real",
        VarType::Integer => "Integer",
        VarType::Boolean => "Boolean",
        VarType::String => "String",
    };
    let optional = [
        ("unit", v.unit),
        ("displayUnit", v.display_unit),
        ("derivative", derivative.as_deref()),
        ("min", min.as_deref()),
        ("max", max.as_deref()),
        ("start", start.as_deref()),
    ];
    w.create_element("ScalarVariable")
        .with_attributes(attrs)
        .write_inner_content(|w| {
            let mut e = w.create_element(tag);
            for (n, x) in optional {
                if let Some(x) = x {
                    e = e.with_attribute((n, x));
                }
            }
            e.write_empty()?;
            Ok(())
        })?;
    Ok(())
}
