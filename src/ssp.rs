//! The split system as an SSP 1.0 package (`KayakSplit.ssp`): its `SystemStructure.ssd`,
//! written from the two variable tables, with
//!
//! - the components `paddler` (`resources/KayakPaddler.fmu`) and `ergometer`
//!   (`resources/AirBrakeErgometer.fmu`), each with its connectors (every input and output);
//! - the connections of [`connections`]: the 18 relative tip signals, the momentum rate and the
//!   mass check from the paddler to the ergometer, the trolley's motion and the six tip
//!   forces back;
//! - one parameter set per component, `default`, with every parameter at its default value
//!   (`athlete.totalMass` of the ergometer equal to the default paddler's mass);
//! - a default experiment of 10 s with a fixed step of 1 ms (SSP's DefaultExperiment plus the
//!   Open Simulation Platform's FixedStepAlgorithm annotation, which libcosim reads);
//! - the system's master algorithm for OMSimulator: an `org.openmodelica` annotation of the
//!   system with `oms:SimulationInformation` / `oms:FixedStepMaster` (1 ms). OMSimulator reads
//!   the kind of system (weakly coupled, one master for Co-Simulation FMUs) only from there and
//!   refuses a system without it ("[NewSystem] internal error").
//!
//! Both annotations are vendor annotations (`ssc:Annotation`, any content), so the package
//! stays valid against the SSP 1.0 schemas; a tool ignores the annotation of another vendor.

use std::io;

use crate::coupling::{ModelKind, ERGOMETER_INPUTS, MASS_SIGNAL};
use crate::inverse_kinematics::motion::TrolleyResponse;
use crate::params::Params;
use crate::variables::xml::{self, Xml};
use crate::variables::{self, Access, Causality, VarType, Variable};

/// Element name of the paddler side in the system.
pub const PADDLER: &str = "paddler";
/// Element name of the ergometer side in the system.
pub const ERGOMETER: &str = "ergometer";
/// Default experiment: stop time [s].
pub const STOP_TIME: f64 = 10.0;
/// Default experiment: communication step [s].
pub const STEP_SIZE: f64 = 0.001;

/// One connection: (start element, start connector, end element, end connector).
pub type Connection = (&'static str, &'static str, &'static str, &'static str);

/// The connections of the split system, outputs to inputs: each AirBrakeErgometer coupling
/// input from the KayakPaddler output of the same name (the mass check from
/// [`variables::TOTAL_MASS`]), each KayakPaddler coupling input from the AirBrakeErgometer
/// output of the same name.
pub fn connections() -> Vec<Connection> {
    let mut c = Vec::new();
    for (i, name) in ERGOMETER_INPUTS.iter().enumerate() {
        let from = if i == MASS_SIGNAL {
            variables::TOTAL_MASS
        } else {
            name
        };
        c.push((PADDLER, from, ERGOMETER, *name));
    }
    for name in TrolleyResponse::NAMES {
        c.push((ERGOMETER, name, PADDLER, name));
    }
    c
}

/// The file name of the FMU of `kind` inside the package.
pub fn fmu_source(kind: ModelKind) -> String {
    format!("resources/{}.fmu", kind.identifier())
}

fn type_tag(t: VarType) -> &'static str {
    match t {
        VarType::Real => "Real",
        VarType::Integer => "Integer",
        VarType::Boolean => "Boolean",
        VarType::String => "String",
    }
}

/// One component: its connectors (every input and output) and its default parameter set.
fn write_component(w: &mut Xml, name: &str, kind: ModelKind) -> io::Result<()> {
    let table = variables::table_of(kind);
    let source = fmu_source(kind);
    w.create_element("ssd:Component")
        .with_attributes([
            ("name", name),
            ("type", "application/x-fmu-sharedlibrary"),
            ("source", source.as_str()),
        ])
        .write_inner_content(|w| {
            write_connectors(w, table)?;
            write_parameter_bindings(w, table, &variables::default_params(kind))
        })?;
    Ok(())
}

/// `ssd:Connectors`: a connector per input and output, with its type and unit.
fn write_connectors(w: &mut Xml, table: &[Variable]) -> io::Result<()> {
    w.create_element("ssd:Connectors")
        .write_inner_content(|w| {
            for v in table {
                let kind = match v.causality {
                    Causality::Input => "input",
                    Causality::Output => "output",
                    Causality::Parameter => continue,
                };
                w.create_element("ssd:Connector")
                    .with_attributes([("name", v.name.as_str()), ("kind", kind)])
                    .write_inner_content(|w| {
                        let tag = format!("ssc:{}", type_tag(v.var_type));
                        let mut e = w.create_element(tag.as_str());
                        if let Some(u) = v.unit {
                            e = e.with_attribute(("unit", u));
                        }
                        e.write_empty()?;
                        Ok(())
                    })?;
            }
            Ok(())
        })?;
    Ok(())
}

/// `ssd:ParameterBindings` with one parameter set, `default`: every parameter at its value
/// in `params`.
fn write_parameter_bindings(w: &mut Xml, table: &[Variable], params: &Params) -> io::Result<()> {
    w.create_element("ssd:ParameterBindings")
        .write_inner_content(|w| {
            w.create_element("ssd:ParameterBinding")
                .write_inner_content(|w| {
                    w.create_element("ssd:ParameterValues")
                        .write_inner_content(|w| {
                            w.create_element("ssv:ParameterSet")
                                .with_attributes([("version", "1.0"), ("name", "default")])
                                .write_inner_content(|w| write_parameters(w, table, params))?;
                            Ok(())
                        })?;
                    Ok(())
                })?;
            Ok(())
        })?;
    Ok(())
}

/// `ssv:Parameters`: each Real, Integer and Boolean parameter with its value (String
/// parameters, `task.file`, keep the FMU default).
fn write_parameters(w: &mut Xml, table: &[Variable], params: &Params) -> io::Result<()> {
    w.create_element("ssv:Parameters")
        .write_inner_content(|w| {
            for v in table.iter().filter(|v| v.causality == Causality::Parameter) {
                let value = match v.access {
                    Access::ParamReal(g, _) => format!("{:?}", g(params, v.index)),
                    Access::ParamInteger(g, _) => g(params, v.index).to_string(),
                    Access::ParamBoolean(g, _) => g(params, v.index).to_string(),
                    _ => continue,
                };
                let tag = format!("ssv:{}", type_tag(v.var_type));
                w.create_element("ssv:Parameter")
                    .with_attribute(("name", v.name.as_str()))
                    .write_inner_content(|w| {
                        w.create_element(tag.as_str())
                            .with_attribute(("value", value.as_str()))
                            .write_empty()?;
                        Ok(())
                    })?;
            }
            Ok(())
        })?;
    Ok(())
}

/// The `SystemStructure.ssd` of `KayakSplit.ssp`.
pub fn system_structure() -> String {
    write_ssd().expect("writing XML into a Vec cannot fail")
}

fn write_ssd() -> io::Result<String> {
    let mut w = xml::new_writer()?;
    w.create_element("ssd:SystemStructureDescription")
        .with_attributes([
            (
                "xmlns:ssc",
                "http://ssp-standard.org/SSP1/SystemStructureCommon",
            ),
            (
                "xmlns:ssd",
                "http://ssp-standard.org/SSP1/SystemStructureDescription",
            ),
            (
                "xmlns:ssv",
                "http://ssp-standard.org/SSP1/SystemStructureParameterValues",
            ),
            (
                "xmlns:osp",
                "http://opensimulationplatform.com/SSP/OSPAnnotations",
            ),
            ("xmlns:oms", OMS_NAMESPACE),
            ("version", "1.0"),
            ("name", "KayakSplit"),
            (
                "generationTool",
                concat!("kayak_ergometer ", env!("CARGO_PKG_VERSION")),
            ),
        ])
        .write_inner_content(|w| {
            write_system(w)?;
            write_default_experiment(w)
        })?;
    xml::finish(w)
}

/// `ssd:System`: the two components and their connections.
fn write_system(w: &mut Xml) -> io::Result<()> {
    w.create_element("ssd:System")
        .with_attributes([
            ("name", "KayakSplit"),
            (
                "description",
                "The kayak ergometer split into the paddler (KayakPaddler) and the air-brake ergometer (AirBrakeErgometer); equal to the monolithic KayakErgometer up to a coupling error of first order in the communication step",
            ),
        ])
        .write_inner_content(|w| {
            w.create_element("ssd:Elements").write_inner_content(|w| {
                write_component(w, PADDLER, ModelKind::Paddler)?;
                write_component(w, ERGOMETER, ModelKind::Ergometer)?;
                Ok(())
            })?;
            w.create_element("ssd:Connections")
                .write_inner_content(|w| {
                    for (a, ac, b, bc) in connections() {
                        w.create_element("ssd:Connection")
                            .with_attributes([
                                ("startElement", a),
                                ("startConnector", ac),
                                ("endElement", b),
                                ("endConnector", bc),
                            ])
                            .write_empty()?;
                    }
                    Ok(())
                })?;
            write_openmodelica_master(w)
        })?;
    Ok(())
}

/// Namespace of OMSimulator's annotations (the one OMSimulator writes itself).
pub const OMS_NAMESPACE: &str =
    "https://raw.githubusercontent.com/OpenModelica/OMSimulator/master/schema/oms.xsd";

/// The system's `ssd:Annotations` for OMSimulator: a weakly coupled system whose master takes
/// fixed communication steps of [`STEP_SIZE`] (`oms:FixedStepMaster`, the master called
/// `oms-ma`). It is the last child of `ssd:System`, where SSP 1.0 puts a system's annotations.
fn write_openmodelica_master(w: &mut Xml) -> io::Result<()> {
    let step = format!("{STEP_SIZE:?}");
    write_vendor_annotation(
        w,
        "org.openmodelica",
        &["oms:Annotations", "oms:SimulationInformation"],
        "oms:FixedStepMaster",
        &[("description", "oms-ma"), ("stepSize", step.as_str())],
    )
}

/// `ssd:DefaultExperiment`: [`STOP_TIME`] and, for libcosim, the Open Simulation Platform's
/// fixed step [`STEP_SIZE`].
fn write_default_experiment(w: &mut Xml) -> io::Result<()> {
    let (stop, step) = (format!("{STOP_TIME:?}"), format!("{STEP_SIZE:?}"));
    w.create_element("ssd:DefaultExperiment")
        .with_attributes([("startTime", "0.0"), ("stopTime", stop.as_str())])
        .write_inner_content(|w| {
            write_vendor_annotation(
                w,
                "com.opensimulationplatform",
                &["osp:Algorithm"],
                "osp:FixedStepAlgorithm",
                &[("baseStepSize", step.as_str())],
            )
        })?;
    Ok(())
}

/// `ssd:Annotations` holding one vendor annotation (`ssc:Annotation` of `vendor`, whose
/// content SSP 1.0 leaves to the vendor): the elements `path`, each inside the one before,
/// around the empty element `leaf` with `attributes`.
fn write_vendor_annotation(
    w: &mut Xml,
    vendor: &str,
    path: &[&str],
    leaf: &str,
    attributes: &[(&str, &str)],
) -> io::Result<()> {
    fn nest(w: &mut Xml, path: &[&str], leaf: &str, attributes: &[(&str, &str)]) -> io::Result<()> {
        match path.split_first() {
            Some((outer, rest)) => {
                w.create_element(*outer)
                    .write_inner_content(|w| nest(w, rest, leaf, attributes))?;
            }
            None => {
                w.create_element(leaf)
                    .with_attributes(attributes.iter().copied())
                    .write_empty()?;
            }
        }
        Ok(())
    }
    w.create_element("ssd:Annotations")
        .write_inner_content(|w| {
            w.create_element("ssc:Annotation")
                .with_attribute(("type", vendor))
                .write_inner_content(|w| nest(w, path, leaf, attributes))?;
            Ok(())
        })?;
    Ok(())
}
