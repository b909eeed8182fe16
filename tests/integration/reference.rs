//! Reference traces and artefacts: a guard for changes that must not change what a user gets
//! (a restructuring of the code, a faster algorithm that claims to be exact).
//!
//! `tests/data/reference_hashes.txt` holds, for each FMU interface, the FNV-1a 128-bit hash of
//! the bit patterns of every output after every communication point, in chunks of 0.5 s (so a
//! mismatch names the first chunk that differs), and the hash of every generated artefact
//! (the four model descriptions, the documentation pages, the SSP's system structure). The runs:
//! - FMI 2.0 Co-Simulation, default parameters, 10 s in steps of 1 ms;
//! - FMI 2.0 Co-Simulation, the paper's configuration (`Params::paper()`), 4 s;
//! - FMI 2.0 Model Exchange, default parameters, 2 s of the explicit midpoint master
//!   (steps of 1e-4 s, events located by bisection);
//! - FMI 3.0 Co-Simulation, default parameters, 10 s in steps of 1 ms.
//!
//! A change that is meant to change the physics or an artefact re-records the file
//! (`KAYAK_RECORD_REFERENCE=1 cargo test --release --test integration reference::`) and says
//! so in its commit; a change that is not meant to fails here with the chunk that moved.

use std::collections::BTreeMap;
use std::fmt::Write;

use kayak_ergometer::coupling::ModelKind;
use kayak_ergometer::{description3, ssp, variables, Params};

use crate::fmi2_common::{custom_resources, Fmu};
use crate::fmi3_common::Fmu3;
use kayak_ergometer::fmi2::{fmi2CoSimulation, fmi2OK};
use kayak_ergometer::fmi3::types::fmi3OK;

const FILE: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/tests/data/reference_hashes.txt"
);

/// Hashes the outputs of a run chunk by chunk: `sample(t)` gives every output at time `t`.
struct Trace {
    name: String,
    chunk: f64,
    bytes: Vec<u8>,
    chunk_end: f64,
    lines: Vec<(String, String)>,
}

impl Trace {
    fn new(name: &str, chunk: f64) -> Self {
        Self {
            name: name.into(),
            chunk,
            bytes: Vec::new(),
            chunk_end: chunk,
            lines: Vec::new(),
        }
    }

    fn push(&mut self, t: f64, outputs: &[f64]) {
        for v in outputs {
            self.bytes.extend_from_slice(&v.to_bits().to_le_bytes());
        }
        if t >= self.chunk_end - 1e-9 {
            self.close();
        }
    }

    fn close(&mut self) {
        if self.bytes.is_empty() {
            return;
        }
        let key = format!("{} t<={:.1}", self.name, self.chunk_end);
        let h = variables::fnv1a_128(&self.bytes);
        self.lines.push((key, format!("{h:032x}")));
        self.bytes.clear();
        self.chunk_end += self.chunk;
    }

    fn finish(mut self) -> Vec<(String, String)> {
        self.close();
        self.lines
    }
}

fn co_simulation_2(name: &str, p: &Params, t_end: f64) -> Vec<(String, String)> {
    let (_dir, uri) = custom_resources("reference", p);
    let f = Fmu::with(Some(&uri), variables::guid(), fmi2CoSimulation, false).expect("instantiate");
    f.init();
    let mut trace = Trace::new(name, 0.5);
    trace.push(0.0, &f.all_outputs());
    let h = 1e-3;
    let n = (t_end / h).round() as usize;
    for k in 0..n {
        let t = k as f64 * h;
        assert_eq!(f.step(t, h), fmi2OK, "{}", f.log.text());
        trace.push(t + h, &f.all_outputs());
    }
    trace.finish()
}

fn model_exchange(t_end: f64) -> Vec<(String, String)> {
    let f = crate::fmi2_me::running();
    let switches = crate::fmi2_me::midpoint_run(&f, t_end, 1e-4);
    // one chunk: the switch times, then every output at the end
    let mut trace = Trace::new("fmi2 ME", t_end);
    trace.push(0.0, &switches);
    trace.push(t_end, &f.all_outputs());
    trace.finish()
}

fn co_simulation_3(t_end: f64) -> Vec<(String, String)> {
    let f = Fmu3::new();
    f.init();
    let mut trace = Trace::new("fmi3 CS", 0.5);
    trace.push(0.0, &f.all_outputs());
    let h = 1e-3;
    let n = (t_end / h).round() as usize;
    for k in 0..n {
        let t = k as f64 * h;
        assert_eq!(f.step(t, h), fmi3OK, "{}", f.log.text());
        trace.push(t + h, &f.all_outputs());
    }
    trace.finish()
}

fn artefacts() -> Vec<(String, String)> {
    let mut out = Vec::new();
    let mut add = |name: &str, text: String| {
        out.push((
            format!("artefact {name}"),
            format!("{:032x}", variables::fnv1a_128(text.as_bytes())),
        ));
    };
    for (kind, tag) in [
        (ModelKind::Monolith, "monolith"),
        (ModelKind::Paddler, "paddler"),
        (ModelKind::Ergometer, "ergometer"),
    ] {
        add(
            &format!("fmi2 description {tag}"),
            variables::model_description_xml_of(kind),
        );
        add(
            &format!("fmi2 documentation {tag}"),
            variables::documentation_html_of(kind),
        );
    }
    add("fmi3 description", description3::model_description_xml());
    add("fmi3 documentation", description3::documentation_html());
    add("ssp system structure", ssp::system_structure());
    out
}

fn parse(text: &str) -> BTreeMap<String, String> {
    text.lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
        .filter_map(|l| l.rsplit_once(' '))
        .map(|(k, v)| (k.to_string(), v.to_string()))
        .collect()
}

/// Compares the hashes of one section with the file, or records them (the tests run in
/// parallel: the file is re-read and rewritten under a lock).
fn compare(section: &str, got: Vec<(String, String)>) {
    assert!(!got.is_empty());
    let in_section = |k: &str| k.strip_prefix(section).is_some_and(|r| r.starts_with(' '));
    if std::env::var_os("KAYAK_RECORD_REFERENCE").is_some() {
        let _g = LOCK.lock().unwrap();
        let mut all = parse(&std::fs::read_to_string(FILE).unwrap_or_default());
        all.retain(|k, _| !in_section(k));
        all.extend(got);
        let mut s = String::from(
            "# Reference hashes (tests/integration/reference.rs); re-record with\n\
             # KAYAK_RECORD_REFERENCE=1 cargo test --release --test integration reference::\n",
        );
        for (k, v) in &all {
            writeln!(s, "{k} {v}").unwrap();
        }
        std::fs::write(FILE, s).unwrap();
        return;
    }
    let all = parse(&std::fs::read_to_string(FILE).expect("tests/data/reference_hashes.txt"));
    for (k, v) in &got {
        let want = all
            .get(k)
            .unwrap_or_else(|| panic!("{k}: no reference recorded in {FILE}"));
        assert_eq!(
            v, want,
            "{k} differs from the recorded reference (the first chunk that moved); if the \
             change is meant, re-record it (see tests/integration/reference.rs)"
        );
    }
    let recorded = all.keys().filter(|k| in_section(k)).count();
    assert_eq!(
        recorded,
        got.len(),
        "{section}: the number of chunks changed"
    );
}

static LOCK: std::sync::Mutex<()> = std::sync::Mutex::new(());

#[test]
fn the_default_co_simulation_run_is_unchanged() {
    compare(
        "fmi2 CS default",
        co_simulation_2("fmi2 CS default", &Params::default(), 10.0),
    );
}

#[test]
fn the_papers_configuration_is_unchanged() {
    compare(
        "fmi2 CS paper",
        co_simulation_2("fmi2 CS paper", &Params::default().paper(), 4.0),
    );
}

#[test]
fn the_model_exchange_run_is_unchanged() {
    compare("fmi2 ME", model_exchange(2.0));
}

#[test]
fn the_fmi3_run_is_unchanged() {
    compare("fmi3 CS", co_simulation_3(10.0));
}

#[test]
fn the_generated_artefacts_are_unchanged() {
    compare("artefact", artefacts());
}
