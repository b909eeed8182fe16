//! The FMI 3.0 side of the variable table: `modelDescription.xml` of the FMI 3.0
//! Co-Simulation FMU `KayakErgometer3.fmu`, its instantiation token and its documentation
//! page, all written from the monolith's one table ([`variables::table`]); nothing about a
//! variable is declared here.
//!
//! The FMI 3.0 description differs from the FMI 2.0 one only where the standards differ:
//! - the element of each variable is its type (`<Float64>`, `<Int32>`, `<Boolean>`,
//!   `<String>` with a `<Start value=".."/>` child) instead of `<ScalarVariable>`;
//! - FMI 3.0 requires exactly one variable of causality `independent`: `time` [s] at value
//!   reference [`VR_TIME`] (0, unused by the table), served by the FMI 3 layer;
//! - `<ModelStructure>` lists `<Output>` and `<InitialUnknown>` by value reference;
//! - the capabilities are those of the FMI 3.0 `<CoSimulation>` element; `hasEventMode` is
//!   false (the air-brake mode switches stay internal events located inside fmi3DoStep to
//!   `solver.eventTolerance` (`docs/MODEL.md` section 11, "The FMU"): no input of the FMU changes at a switch, so
//!   a master has nothing to do there, and handing the switches to it would only stop every
//!   step at each catch and release), `providesIntermediateUpdate` false (no intermediate-update callback is
//!   ever called), `canGetAndSetFMUState` and `canSerializeFMUState` true (the FMI 2 layer's
//!   complete FMU state, see [`crate::fmi2::state`]).
//!
//! The texts (variable descriptions, log categories, the documentation page) are written in
//! the FMI 3.0 words ([`Dialect::Fmi3`]: `fmi3DoStep`, `fmi3EnterInitializationMode`…), not
//! made by rewriting the FMI 2.0 ones.
//!
//! The instantiation token is the 128-bit FNV-1a hash ([`variables::fnv1a_128`]) of this
//! description written with an empty token, formatted like a GUID; it differs from the FMI
//! 2.0 GUID because the descriptions differ.

use std::io;

use crate::ffi::unload::Releasable;
use crate::variables::xml::{self, Xml};
use crate::variables::{self, Causality, Dialect, Initial, ModelKind, Start, VarType, Variable};

/// Value reference of the independent variable `time` [s] of the FMI 3.0 description (not in
/// the table: FMI 2.0 has no such variable).
pub const VR_TIME: u32 = 0;
/// Name of the independent variable.
pub const TIME_NAME: &str = "time";
/// File name of the FMI 3.0 FMU.
pub const FMU_FILE: &str = variables::FMU3_FILE;
/// The FMI 3.0 platform tuple of the binary built on the build machine (the other platforms'
/// binaries, built by `scripts/platforms`, go under their own tuples).
pub const PLATFORM_TUPLE: &str = "x86_64-linux";

/// Storage of the instantiation token (built on first use, released at unload).
pub(crate) static TOKEN: Releasable<String> = Releasable::new();

/// The instantiation token of the FMI 3.0 FMU: the hash of its description written with an
/// empty token, `{xxxxxxxx-xxxx-xxxx-xxxx-xxxxxxxxxxxx}`.
pub fn instantiation_token() -> &'static str {
    TOKEN.get_or_init(|| {
        // the value-reference index is built with the token, as the FMI 2 GUID does, so
        // that no later call allocates it
        variables::position_of(ModelKind::Monolith, 0);
        let h = variables::fnv1a_128(model_description_with_token("").as_bytes());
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

/// The complete FMI 3.0 modelDescription.xml (with its instantiation token).
pub fn model_description_xml() -> String {
    model_description_with_token(instantiation_token())
}

/// The FMI 3.0 modelDescription.xml with the given instantiation token.
pub fn model_description_with_token(token: &str) -> String {
    write(token).expect("writing XML into a Vec cannot fail")
}

/// The FMI 3.0 element name of a table type.
pub fn type_name(t: VarType) -> &'static str {
    match t {
        VarType::Real => "Float64",
        VarType::Integer => "Int32",
        VarType::Boolean => "Boolean",
        VarType::String => "String",
    }
}

fn write(token: &str) -> io::Result<String> {
    let table = variables::table();
    let mut w = xml::new_writer()?;
    w.create_element("fmiModelDescription")
        .with_attributes([
            ("fmiVersion", "3.0"),
            ("modelName", variables::MODEL_NAME),
            ("instantiationToken", token),
            ("description", variables::model_text(ModelKind::Monolith)),
            (
                "generationTool",
                concat!("kayak_ergometer ", env!("CARGO_PKG_VERSION")),
            ),
            ("version", env!("CARGO_PKG_VERSION")),
            ("license", "MIT (documentation/licenses/license.txt)"),
            ("variableNamingConvention", "structured"),
        ])
        .write_inner_content(|w| {
            write_co_simulation(w)?;
            xml::write_units(w)?;
            xml::write_log_categories(w, Dialect::Fmi3)?;
            xml::write_default_experiment(w)?;
            write_model_variables(w, table)?;
            write_model_structure(w, table)
        })?;
    xml::finish(w)
}

/// The `<CoSimulation>` element: the FMI 3.0 capabilities.
fn write_co_simulation(w: &mut Xml) -> io::Result<()> {
    w.create_element("CoSimulation")
        .with_attributes([
            ("modelIdentifier", variables::MODEL_IDENTIFIER),
            ("needsExecutionTool", "false"),
            ("canBeInstantiatedOnlyOncePerProcess", "false"),
            ("canGetAndSetFMUState", "true"),
            ("canSerializeFMUState", "true"),
            ("providesDirectionalDerivatives", "false"),
            ("providesAdjointDerivatives", "false"),
            ("providesPerElementDependencies", "false"),
            ("canHandleVariableCommunicationStepSize", "true"),
            ("maxOutputDerivativeOrder", "1"),
            ("providesIntermediateUpdate", "false"),
            ("mightReturnEarlyFromDoStep", "false"),
            ("canReturnEarlyAfterIntermediateUpdate", "false"),
            ("hasEventMode", "false"),
            ("providesEvaluateDiscreteStates", "false"),
        ])
        .write_empty()?;
    Ok(())
}

/// `<ModelVariables>`: the independent variable `time`, then the table.
fn write_model_variables(w: &mut Xml, table: &[Variable]) -> io::Result<()> {
    w.create_element("ModelVariables")
        .write_inner_content(|w| {
            w.create_element("Float64")
                .with_attributes([
                    ("name", TIME_NAME),
                    ("valueReference", "0"),
                    ("description", "Simulation time"),
                    ("causality", "independent"),
                    ("variability", "continuous"),
                    ("unit", "s"),
                ])
                .write_empty()?;
            for v in table {
                write_variable(w, v)?;
            }
            Ok(())
        })?;
    Ok(())
}

/// `<ModelStructure>` by value reference. No direct feedthrough (as in the FMI 2.0
/// description): the outputs at a communication point are those of the last step, so each
/// output depends on no input at the same instant (dependencies=""); initial values depend
/// on the inputs and on (nearly) every parameter: no dependencies attribute = depends on all
/// knowns.
fn write_model_structure(w: &mut Xml, table: &[Variable]) -> io::Result<()> {
    w.create_element("ModelStructure")
        .write_inner_content(|w| {
            for v in table.iter().filter(|v| v.causality == Causality::Output) {
                let vr = v.vr.to_string();
                let deps: Vec<String> = v
                    .depends_on
                    .iter()
                    .filter_map(|n| variables::by_name(n))
                    .map(|u| u.vr.to_string())
                    .collect();
                let deps = deps.join(" ");
                w.create_element("Output")
                    .with_attributes([
                        ("valueReference", vr.as_str()),
                        ("dependencies", deps.as_str()),
                    ])
                    .write_empty()?;
            }
            for v in table.iter().filter(|v| {
                v.causality == Causality::Output && v.initial == Some(Initial::Calculated)
            }) {
                let vr = v.vr.to_string();
                w.create_element("InitialUnknown")
                    .with_attribute(("valueReference", vr.as_str()))
                    .write_empty()?;
            }
            Ok(())
        })?;
    Ok(())
}

/// One variable: its type element with the attributes; a String's start value is a child.
fn write_variable(w: &mut Xml, v: &Variable) -> io::Result<()> {
    let vr = v.vr.to_string();
    let mut attrs: Vec<(&str, &str)> = vec![
        ("name", v.name.as_str()),
        ("valueReference", vr.as_str()),
        ("description", v.description_in(Dialect::Fmi3)),
        ("causality", xml::causality_name(v.causality)),
        ("variability", xml::variability_name(v.variability)),
    ];
    if let Some(i) = v.initial {
        attrs.push(("initial", xml::initial_name(i)));
    }
    if let Some(u) = v.unit {
        attrs.push(("unit", u));
    }
    if let Some(d) = v.display_unit {
        attrs.push(("displayUnit", d));
    }
    let (min, max) = (v.min.map(|m| m.to_string()), v.max.map(|m| m.to_string()));
    if let Some(m) = &min {
        attrs.push(("min", m.as_str()));
    }
    if let Some(m) = &max {
        attrs.push(("max", m.as_str()));
    }
    let start = match v.start {
        Start::String(_) => None,
        _ => xml::start_text(v),
    };
    if let Some(s) = &start {
        attrs.push(("start", s.as_str()));
    }
    let e = w
        .create_element(type_name(v.var_type))
        .with_attributes(attrs);
    match v.start {
        // an FMI 3.0 String's start value is a child element
        Start::String(s) => {
            e.write_inner_content(|w| {
                w.create_element("Start")
                    .with_attribute(("value", s))
                    .write_empty()?;
                Ok(())
            })?;
        }
        _ => {
            e.write_empty()?;
        }
    }
    Ok(())
}

/// The documentation page (documentation/index.html) of the FMI 3.0 FMU: the page of the
/// monolith written in the FMI 3.0 words ([`variables::documentation_page`]), with a
/// section on what differs from the FMI 2.0 FMU.
pub fn documentation_html() -> String {
    variables::documentation_page(ModelKind::Monolith, Dialect::Fmi3, instantiation_token())
}

/// Whether `vr` is a value reference of the FMI 3.0 FMU (the table's, or `time`).
pub fn is_known(vr: u32) -> bool {
    vr == VR_TIME || variables::lookup(vr).is_some()
}
