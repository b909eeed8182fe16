//! The variable table is the single source of truth: the checked-in
//! `modelDescription/modelDescription.xml` must equal the generated one (regenerate with
//! `cargo run --bin fmu_description`), the GUID is the hash of the description, every field
//! of `Params` and `Outputs` has exactly one variable, and the public names of
//! `docs/MODEL.md` section 11 ("The FMU") are all there.

use std::collections::BTreeMap;

use kayak_ergometer::params::{JOINT_NAMES, TASK_NAMES};
use kayak_ergometer::variables::{self, Causality, VarType, Variability};
use kayak_ergometer::{Outputs, Params};
use quick_xml::events::Event;
use serde_json::Value;

#[test]
fn the_checked_in_model_description_matches_the_table() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/modelDescription/modelDescription.xml"
    );
    let checked_in = std::fs::read_to_string(path).expect("modelDescription/modelDescription.xml");
    let generated = variables::model_description_xml();
    assert!(
        checked_in == generated,
        "modelDescription/modelDescription.xml drifted from the variable table: run `cargo run --bin fmu_description`"
    );
}

#[test]
fn the_guid_is_the_hash_of_the_description_without_it() {
    let blank = variables::model_description_with_guid("");
    let h = variables::fnv1a_128(blank.as_bytes());
    let hex: String = variables::guid()
        .chars()
        .filter(|c| c.is_ascii_hexdigit())
        .collect();
    assert_eq!(u128::from_str_radix(&hex, 16).unwrap(), h);
    assert!(variables::model_description_xml().contains(&format!("guid=\"{}\"", variables::guid())));
}

#[test]
fn the_xml_is_well_formed_and_lists_every_variable_once() {
    let xml = variables::model_description_xml();
    let mut reader = quick_xml::Reader::from_str(&xml);
    let (mut scalars, mut outputs, mut initial, mut in_outputs, mut in_initial) =
        (0, 0, 0, false, false);
    loop {
        match reader.read_event().expect("well-formed XML") {
            Event::Eof => break,
            Event::Start(e) | Event::Empty(e) => match e.name().as_ref() {
                b"ScalarVariable" => scalars += 1,
                b"Outputs" => in_outputs = true,
                b"InitialUnknowns" => in_initial = true,
                b"Unknown" if in_outputs => outputs += 1,
                b"Unknown" if in_initial => initial += 1,
                _ => {}
            },
            Event::End(e) => match e.name().as_ref() {
                b"Outputs" => in_outputs = false,
                b"InitialUnknowns" => in_initial = false,
                _ => {}
            },
            _ => {}
        }
    }
    assert_eq!(scalars, variables::table().len());
    assert_eq!(outputs, variables::n_outputs());
    assert_eq!(initial, variables::n_outputs());
}

fn leaves(prefix: &str, v: &Value, out: &mut BTreeMap<String, Value>) {
    match v {
        Value::Object(m) => m
            .iter()
            .for_each(|(k, x)| leaves(&format!("{prefix}/{k}"), x, out)),
        Value::Array(a) => a
            .iter()
            .enumerate()
            .for_each(|(i, x)| leaves(&format!("{prefix}/{i}"), x, out)),
        x => {
            out.insert(prefix.to_string(), x.clone());
        }
    }
}

fn changed(a: &Value, b: &Value) -> Vec<String> {
    let (mut la, mut lb) = (BTreeMap::new(), BTreeMap::new());
    leaves("", a, &mut la);
    leaves("", b, &mut lb);
    la.iter()
        .filter(|(k, v)| lb.get(*k) != Some(v))
        .map(|(k, _)| k.clone())
        .collect()
}

/// The variables of the three models (the monolith, KayakPaddler, AirBrakeErgometer), each
/// name and causality once: a variable shared by two models is the same entry (same
/// accessor); a name may be an output of one side and an input or parameter of the other.
fn all_models() -> Vec<&'static variables::Variable> {
    let mut out: Vec<&'static variables::Variable> = Vec::new();
    for kind in variables::ModelKind::ALL {
        for v in variables::table_of(kind) {
            if !out
                .iter()
                .any(|u| u.name == v.name && u.causality == v.causality)
            {
                out.push(v);
            }
        }
    }
    out
}

#[test]
fn every_params_field_has_exactly_one_parameter_variable() {
    let d = Params::default();
    let base = serde_json::to_value(d).unwrap();
    let mut all = BTreeMap::new();
    leaves("", &base, &mut all);
    let mut seen = BTreeMap::new();
    for v in all_models()
        .into_iter()
        .filter(|v| v.causality == Causality::Parameter)
    {
        let mut p = d;
        match v.access {
            variables::Access::ParamReal(g, s) => s(&mut p, v.index, g(&d, v.index) + 1.25),
            variables::Access::ParamInteger(g, s) => {
                // another accepted value: one more, or one less
                s(&mut p, v.index, g(&d, v.index) + 1)
                    .or_else(|_| s(&mut p, v.index, g(&d, v.index) - 1))
                    .unwrap()
            }
            variables::Access::ParamBoolean(g, s) => s(&mut p, v.index, !g(&d, v.index)),
            // task.file is held by the instance, not by Params
            variables::Access::ParamString => continue,
            _ => panic!("{} has a parameter access", v.name),
        }
        let diff = changed(&base, &serde_json::to_value(p).unwrap());
        assert_eq!(diff.len(), 1, "{} changes {diff:?}", v.name);
        if let Some(other) = seen.insert(diff[0].clone(), v.name.clone()) {
            panic!("{} and {other} both map to {}", v.name, diff[0]);
        }
    }
    let missing: Vec<_> = all.keys().filter(|k| !seen.contains_key(*k)).collect();
    assert!(
        missing.is_empty(),
        "Params fields without a variable: {missing:?}"
    );
}

#[test]
fn every_parameter_name_is_the_one_validate_reports() {
    // Making each Real parameter non-finite must give an error naming that very variable
    // (except when validate reports an earlier cross-check first, which the defaults avoid).
    let d = Params::default();
    for v in variables::table()
        .iter()
        .filter(|v| v.causality == Causality::Parameter)
    {
        if let variables::Access::ParamReal(get, s) = v.access {
            // NaN, and the first value the line's check column refuses: Params::validate
            // (which names the parameters itself, the physics not importing the table)
            // refuses it under the line's name, and accepts the first value it allows
            let refused = match v.check {
                Some(variables::Check::Positive) => vec![f64::NAN, 0.0],
                Some(variables::Check::NonNegative) => vec![f64::NAN, -1e-300],
                _ => vec![f64::NAN, f64::INFINITY],
            };
            for x in refused {
                let mut p = d;
                s(&mut p, v.index, x);
                let e = p
                    .validate()
                    .expect_err(&format!("{} = {x}", v.name))
                    .to_string();
                assert!(
                    e.contains(&format!("parameter {}:", v.name))
                        || e.contains(&format!("parameter {} ", v.name)),
                    "{} = {x}: {e}",
                    v.name
                );
            }
            if v.check == Some(variables::Check::NonNegative) && get(&d, v.index) > 0.0 {
                let mut p = d;
                s(&mut p, v.index, 0.0);
                // 0 is allowed (a cross-check may still refuse it under another name)
                if let Err(e) = p.validate() {
                    assert!(
                        !e.to_string().contains(&format!("parameter {}:", v.name)),
                        "{e}"
                    );
                }
            }
        }
    }
}

#[test]
fn every_outputs_field_has_exactly_one_output_variable() {
    let base = Outputs::default();
    let base_v = serde_json::to_value(base).unwrap();
    let mut all = BTreeMap::new();
    leaves("", &base_v, &mut all);
    all.remove("/time");
    // Give every leaf a distinct value and check the table reads each exactly once.
    let mut json = base_v.clone();
    let mut k = 0.0;
    fn fill(v: &mut Value, k: &mut f64) {
        match v {
            Value::Object(m) => m.values_mut().for_each(|x| fill(x, k)),
            Value::Array(a) => a.iter_mut().for_each(|x| fill(x, k)),
            Value::Number(_) => {
                *k += 1.0;
                *v = serde_json::json!(*k as i64);
            }
            Value::Bool(_) => *v = Value::Bool(true),
            _ => {}
        }
    }
    fill(&mut json, &mut k);
    json["time"] = serde_json::json!(-5);
    let o: Outputs = serde_json::from_value(json).unwrap();
    let outputs: Vec<&variables::Variable> = all_models()
        .into_iter()
        .filter(|v| v.causality == Causality::Output)
        .collect();
    let reals: Vec<f64> = outputs
        .iter()
        .filter_map(|v| match v.access {
            variables::Access::OutReal(g) => Some(g(&o, v.index)),
            variables::Access::OutInteger(g) => Some(f64::from(g(&o, v.index))),
            _ => None,
        })
        .collect();
    let mut sorted = reals.clone();
    sorted.sort_by(f64::total_cmp);
    sorted.dedup();
    assert_eq!(sorted.len(), reals.len(), "two outputs read the same field");
    let bools = outputs
        .iter()
        .filter(|v| v.var_type == VarType::Boolean)
        .count();
    assert_eq!(
        reals.len() + bools,
        all.len(),
        "Outputs fields and output variables differ in number"
    );
    assert!(!reals.contains(&-5.0), "the time is not an output variable");
}

#[test]
fn the_public_names_of_model_section_11_exist_with_their_types() {
    let mut names: Vec<(String, VarType, Causality)> = Vec::new();
    let mut add = |n: &str, t: VarType, c: Causality| names.push((n.to_string(), t, c));
    for t in TASK_NAMES {
        add(t, VarType::Real, Causality::Input);
        for k in 1..=5 {
            add(&format!("{t}.c{k}"), VarType::Real, Causality::Parameter);
        }
    }
    use Causality::{Output as O, Parameter as P};
    use VarType::{Boolean as B, Integer as I, Real as R};
    for n in [
        "trolley.position",
        "trolley.velocity",
        "trolley.acceleration",
        "brake.shaft.angle",
        "brake.shaft.speed",
        "brake.pulleyRight.angle",
        "brake.pulleyRight.speed",
        "brake.pulleyLeft.angle",
        "brake.pulleyLeft.speed",
        "force.bungee",
        "force.ropeRight.tension",
        "force.ropeLeft.tension",
        "force.friction",
        "power.ropeRight",
        "power.ropeLeft",
        "power.brake",
        "power.joints",
        "diagnostics.taskResidual",
    ] {
        add(n, R, O);
    }
    for base in [
        "force.tipRight",
        "force.tipLeft",
        "force.seat",
        "force.footRight",
        "force.footLeft",
        "tip.right",
        "tip.left",
        "athlete.com",
    ] {
        for a in ["x", "y", "z"] {
            add(&format!("{base}.{a}"), R, O);
        }
    }
    for (j, n) in JOINT_NAMES.iter().enumerate() {
        for q in ["angle", "velocity", "acceleration"] {
            add(&format!("joint.{n}.{q}"), R, O);
        }
        if j > 0 {
            add(&format!("joint.{n}.torque"), R, O);
        }
        add(&format!("joint.{n}.min"), R, P);
        add(&format!("joint.{n}.max"), R, P);
    }
    add("brake.mode", I, O);
    add("brake.eventCount", I, O);
    add("diagnostics.ikJumps", I, O);
    add("diagnostics.ropeSlack", B, O);
    add("diagnostics.seatLift", B, O);
    for n in [
        "athlete.mass",
        "athlete.stature",
        "trolley.mass",
        "bungee.a1",
        "bungee.a2",
        "bungee.a3",
        "brake.shaft.inertia",
        "brake.pulley.inertia",
        "brake.p0",
        "brake.p1",
        "brake.p2",
        "brake.pulleyRadius",
        "task.strokeRate",
    ] {
        add(n, R, P);
    }
    add("athlete.female", B, P);
    add("task.source", I, P);
    for (n, t, c) in names {
        let v = variables::by_name(&n).unwrap_or_else(|| panic!("missing {n}"));
        assert_eq!((v.var_type, v.causality), (t, c), "{n}");
        if c == Causality::Output {
            let expected = if t == R {
                Variability::Continuous
            } else {
                Variability::Discrete
            };
            assert_eq!(v.variability, expected, "{n}");
        }
    }
    assert_eq!(JOINT_NAMES.len(), 22);
    assert_eq!(
        variables::outputs()
            .filter(|v| v.name.ends_with(".torque"))
            .count(),
        21
    );
}

#[test]
fn the_documentation_lists_every_variable_and_the_figure() {
    let html = variables::documentation_html();
    assert!(html.contains("model.png"));
    for v in variables::table() {
        assert!(
            html.contains(&format!("<code>{}</code>", v.name)),
            "{}",
            v.name
        );
    }
}

#[test]
fn output_names_follow_the_table() {
    let names: Vec<&str> = variables::output_names().collect();
    assert_eq!(names.first(), Some(&"trolley.position"));
    assert_eq!(names.last(), Some(&"diagnostics.contactViolation"));
    assert_eq!(names.len(), variables::n_outputs());
}

#[test]
fn every_value_reference_resolves_to_its_entry_and_no_other() {
    let t = variables::table();
    for (i, v) in t.iter().enumerate() {
        let found = variables::lookup(v.vr).expect("every vr resolves");
        assert_eq!(found.name, v.name);
        assert_eq!(variables::index_of(v.vr), Some(i + 1));
    }
    let known: std::collections::BTreeSet<u32> = t.iter().map(|v| v.vr).collect();
    for vr in (0..=known.iter().max().unwrap() + 2).chain([u32::MAX, 65_536, 1 << 20]) {
        if !known.contains(&vr) {
            assert!(variables::lookup(vr).is_none(), "vr {vr} is unknown");
            assert_eq!(variables::index_of(vr), None);
        }
    }
}
