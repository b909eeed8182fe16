//! The FMI 3.0 description is written from the one variable table: the checked-in
//! `modelDescription/KayakErgometer3.xml` equals the generated one (regenerate with
//! `cargo run --bin fmu_description`), the instantiation token is the hash of the description
//! written without it and differs from every FMI 2.0 GUID, every table variable appears once
//! with its name, value reference, FMI 3.0 type, causality and unit, and the documentation
//! page names FMI 3.0 functions only.

use std::collections::BTreeMap;

use kayak_ergometer::description3;
use kayak_ergometer::variables::{self, Causality, ModelKind};
use quick_xml::events::Event;

#[test]
fn the_checked_in_fmi3_description_matches_the_table() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/modelDescription/KayakErgometer3.xml"
    );
    let checked_in = std::fs::read_to_string(path).expect("modelDescription/KayakErgometer3.xml");
    assert!(
        checked_in == description3::model_description_xml(),
        "modelDescription/KayakErgometer3.xml drifted from the variable table: run `cargo run --bin fmu_description`"
    );
}

#[test]
fn the_token_is_the_hash_of_the_description_without_it_and_no_fmi2_guid() {
    let blank = description3::model_description_with_token("");
    let h = variables::fnv1a_128(blank.as_bytes());
    let token = description3::instantiation_token();
    let hex: String = token.chars().filter(|c| c.is_ascii_hexdigit()).collect();
    assert_eq!(token.len(), 38);
    assert_eq!(u128::from_str_radix(&hex, 16).unwrap(), h);
    assert!(
        description3::model_description_xml().contains(&format!("instantiationToken=\"{token}\""))
    );
    for k in ModelKind::ALL {
        assert_ne!(token, variables::guid_of(k), "{k:?}");
    }
    // a content hash: another description gives another token
    let other = description3::model_description_with_token("x");
    assert_ne!(variables::fnv1a_128(other.as_bytes()), h);
}

/// An element's name and attributes.
type Element = (String, BTreeMap<String, String>);

/// (element, attributes) of every variable (a String's `<Start value>` folded in as
/// `Start`), and (element, value reference) of every ModelStructure entry.
fn elements(xml: &str) -> (Vec<Element>, Vec<(String, u32)>) {
    let mut reader = quick_xml::Reader::from_str(xml);
    let (mut vars, mut structure) = (Vec::new(), Vec::new());
    let (mut in_vars, mut in_structure, mut depth) = (false, false, 0);
    loop {
        let ev = reader.read_event().expect("well-formed XML");
        let (e, empty) = match &ev {
            Event::Eof => break,
            Event::Start(e) => (e.clone(), false),
            Event::Empty(e) => (e.clone(), true),
            Event::End(e) => {
                match e.name().as_ref() {
                    b"ModelVariables" => in_vars = false,
                    b"ModelStructure" => in_structure = false,
                    _ => {}
                }
                if in_vars {
                    depth -= 1;
                }
                continue;
            }
            _ => continue,
        };
        let name = String::from_utf8(e.name().as_ref().to_vec()).unwrap();
        let attrs: BTreeMap<String, String> = e
            .attributes()
            .map(|a| {
                let a = a.unwrap();
                (
                    String::from_utf8(a.key.as_ref().to_vec()).unwrap(),
                    a.unescape_value().unwrap().into_owned(),
                )
            })
            .collect();
        match name.as_str() {
            "ModelVariables" => in_vars = true,
            "ModelStructure" => in_structure = true,
            _ if in_vars => {
                if depth == 0 {
                    vars.push((name, attrs));
                } else if name == "Start" {
                    let last = vars.last_mut().unwrap();
                    last.1.insert("Start".into(), attrs["value"].clone());
                }
                if !empty {
                    depth += 1;
                }
            }
            _ if in_structure => structure.push((name, attrs["valueReference"].parse().unwrap())),
            _ => {}
        }
    }
    (vars, structure)
}

#[test]
fn every_table_variable_appears_once_with_its_fmi3_type_and_time_is_the_independent_one() {
    let xml = description3::model_description_xml();
    let (vars, structure) = elements(&xml);
    let table = variables::table();
    assert_eq!(vars.len(), table.len() + 1);
    let (tag, time) = &vars[0];
    assert_eq!(tag, "Float64");
    assert_eq!(time["name"], "time");
    assert_eq!(time["valueReference"], "0");
    assert_eq!(time["causality"], "independent");
    assert!(variables::lookup(0).is_none(), "vr 0 is free in the table");
    for ((tag, a), v) in vars[1..].iter().zip(table) {
        assert_eq!(a["name"], v.name);
        assert_eq!(a["valueReference"], v.vr.to_string(), "{}", v.name);
        assert_eq!(tag, description3::type_name(v.var_type), "{}", v.name);
        assert_eq!(a.get("unit").map(String::as_str), v.unit, "{}", v.name);
        let causality = match v.causality {
            Causality::Parameter => "parameter",
            Causality::Input => "input",
            Causality::Output => "output",
        };
        assert_eq!(a["causality"], causality, "{}", v.name);
        if tag == "String" {
            assert!(
                a.contains_key("Start"),
                "{}: a String's start is a child",
                v.name
            );
        }
    }
    let outputs: Vec<u32> = structure
        .iter()
        .filter(|(t, _)| t == "Output")
        .map(|(_, vr)| *vr)
        .collect();
    let initial: Vec<u32> = structure
        .iter()
        .filter(|(t, _)| t == "InitialUnknown")
        .map(|(_, vr)| *vr)
        .collect();
    let expected: Vec<u32> = variables::outputs().map(|v| v.vr).collect();
    assert_eq!(outputs, expected);
    assert_eq!(initial, expected);
    for cap in [
        "hasEventMode=\"false\"",
        "providesIntermediateUpdate=\"false\"",
        "canGetAndSetFMUState=\"true\"",
        "canSerializeFMUState=\"true\"",
        "fmiVersion=\"3.0\"",
    ] {
        assert!(xml.contains(cap), "{cap}");
    }
    // FMI 3.0 names only in the texts of the description
    assert!(
        !xml.contains("fmi2"),
        "an fmi2 name in the FMI 3.0 description"
    );
}

#[test]
fn the_fmi3_documentation_names_fmi3_functions_and_says_what_differs() {
    let html = description3::documentation_html();
    let leftover: Vec<&str> = html
        .match_indices("fmi2")
        .map(|(i, _)| &html[i..(i + 40).min(html.len())])
        .collect();
    assert!(leftover.is_empty(), "fmi2 names left: {leftover:?}");
    assert!(html.contains("<h2>FMI 3.0</h2>"));
    assert!(html.contains(description3::instantiation_token()));
    assert!(html.contains("hasEventMode"));
    assert!(html.contains("FMI 3.0 Co-Simulation FMU"));
    // every variable is listed, as in the FMI 2.0 page
    for v in variables::table() {
        assert!(
            html.contains(&format!("<code>{}</code>", v.name)),
            "{}",
            v.name
        );
    }
}
