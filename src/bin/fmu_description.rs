//! Writes the generated model descriptions, the checked-in copies that the drift tests
//! (`tests/integration/fmi2_model_description.rs`, `coupling_fmus.rs`) compare with the
//! variable tables: `modelDescription/modelDescription.xml` (KayakErgometer, the monolith),
//! `modelDescription/KayakPaddler.xml` and `modelDescription/AirBrakeErgometer.xml` (the two
//! sides of the split system). With `--check` it only reports whether they are up to date
//! (exit code 1 when one drifted). With a PATH it writes (or checks) the monolith's only.
//!
//! Usage: `cargo run --bin fmu_description [-- --check] [PATH]`

use std::path::PathBuf;
use std::process::ExitCode;

use kayak_ergometer::variables::{self, ModelKind};

/// Where the checked-in description of `kind` lives, relative to the crate root.
fn checked_in(kind: ModelKind) -> String {
    match kind {
        ModelKind::Monolith => "modelDescription/modelDescription.xml".into(),
        k => format!("modelDescription/{}.xml", k.identifier()),
    }
}

fn main() -> ExitCode {
    let mut check = false;
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let mut targets: Vec<(ModelKind, PathBuf)> = ModelKind::ALL
        .iter()
        .map(|k| (*k, root.join(checked_in(*k))))
        .collect();
    for a in std::env::args().skip(1) {
        match a.as_str() {
            "--check" => check = true,
            "-h" | "--help" => {
                println!("usage: fmu_description [--check] [PATH]");
                return ExitCode::SUCCESS;
            }
            p => targets = vec![(ModelKind::Monolith, PathBuf::from(p))],
        }
    }
    let mut ok = true;
    for (kind, path) in targets {
        let xml = variables::model_description_xml_of(kind);
        let guid = variables::guid_of(kind);
        if check {
            let current = std::fs::read_to_string(&path).unwrap_or_default();
            if current == xml {
                println!("{} is up to date (GUID {guid})", path.display());
            } else {
                eprintln!(
                    "{} drifted from the variable table; regenerate with `cargo run --bin fmu_description`",
                    path.display()
                );
                ok = false;
            }
            continue;
        }
        if let Some(dir) = path.parent() {
            if let Err(e) = std::fs::create_dir_all(dir) {
                eprintln!("cannot create {}: {e}", dir.display());
                return ExitCode::FAILURE;
            }
        }
        match std::fs::write(&path, xml) {
            Ok(()) => println!(
                "wrote {} ({}, GUID {guid}, {} variables)",
                path.display(),
                kind.identifier(),
                variables::table_of(kind).len()
            ),
            Err(e) => {
                eprintln!("cannot write {}: {e}", path.display());
                return ExitCode::FAILURE;
            }
        }
    }
    if ok {
        ExitCode::SUCCESS
    } else {
        ExitCode::FAILURE
    }
}
