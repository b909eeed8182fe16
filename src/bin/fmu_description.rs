//! Writes the generated model descriptions, the checked-in copies that the drift tests
//! (`tests/integration/fmi2_model_description.rs`, `coupling_fmus.rs`) compare with the
//! variable tables: `modelDescription/modelDescription.xml` (KayakErgometer, the monolith),
//! `modelDescription/KayakPaddler.xml` and `modelDescription/AirBrakeErgometer.xml` (the two
//! sides of the split system), and `modelDescription/KayakErgometer3.xml` (the FMI 3.0
//! description of KayakErgometer, `kayak_ergometer::description3`, drift test in
//! `fmi3_model_description.rs`). With `--check` it only reports whether they are up to date
//! (exit code 1 when one drifted). With a PATH it writes (or checks) the monolith's FMI 2.0
//! description only.
//!
//! Usage: `cargo run --bin fmu_description [-- --check] [PATH]`

use std::path::PathBuf;
use std::process::ExitCode;

use kayak_ergometer::description3;
use kayak_ergometer::variables::{self, ModelKind};

/// Where the checked-in FMI 3.0 description lives, relative to the crate root.
const FMI3_CHECKED_IN: &str = "modelDescription/KayakErgometer3.xml";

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
    let mut targets: Vec<(Option<ModelKind>, PathBuf)> = ModelKind::ALL
        .iter()
        .map(|k| (Some(*k), root.join(checked_in(*k))))
        .collect();
    // None: the FMI 3.0 description of the monolith
    targets.push((None, root.join(FMI3_CHECKED_IN)));
    for a in std::env::args().skip(1) {
        match a.as_str() {
            "--check" => check = true,
            "-h" | "--help" => {
                println!("usage: fmu_description [--check] [PATH]");
                return ExitCode::SUCCESS;
            }
            p => targets = vec![(Some(ModelKind::Monolith), PathBuf::from(p))],
        }
    }
    let mut ok = true;
    for (kind, path) in targets {
        let (xml, guid, what, n) = match kind {
            Some(kind) => (
                variables::model_description_xml_of(kind),
                variables::guid_of(kind),
                kind.identifier().to_string(),
                variables::table_of(kind).len(),
            ),
            None => (
                description3::model_description_xml(),
                description3::instantiation_token(),
                format!("{} FMI 3.0", variables::MODEL_IDENTIFIER),
                variables::table().len() + 1,
            ),
        };
        if check {
            let current = std::fs::read_to_string(&path).unwrap_or_default();
            if current == xml {
                println!("{} is up to date (GUID or token {guid})", path.display());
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
                "wrote {} ({what}, GUID or token {guid}, {n} variables)",
                path.display(),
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
