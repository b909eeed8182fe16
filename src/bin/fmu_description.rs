//! Writes the generated `modelDescription/modelDescription.xml` (the checked-in copy that the
//! drift test `tests/fmi2_model_description.rs` compares with the variable table), or with
//! `--check` only reports whether it is up to date (exit code 1 when it drifted).
//!
//! Usage: `cargo run --bin fmu_description [-- --check] [PATH]`

use std::path::PathBuf;
use std::process::ExitCode;

use kayak_ergometer::variables;

fn main() -> ExitCode {
    let mut check = false;
    let mut path =
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("modelDescription/modelDescription.xml");
    for a in std::env::args().skip(1) {
        match a.as_str() {
            "--check" => check = true,
            "-h" | "--help" => {
                println!("usage: fmu_description [--check] [PATH]");
                return ExitCode::SUCCESS;
            }
            p => path = PathBuf::from(p),
        }
    }
    let xml = variables::model_description_xml();
    if check {
        let current = std::fs::read_to_string(&path).unwrap_or_default();
        if current == xml {
            println!(
                "{} is up to date (GUID {})",
                path.display(),
                variables::guid()
            );
            return ExitCode::SUCCESS;
        }
        eprintln!(
            "{} drifted from the variable table; regenerate with `cargo run --bin fmu_description`",
            path.display()
        );
        return ExitCode::FAILURE;
    }
    if let Some(dir) = path.parent() {
        if let Err(e) = std::fs::create_dir_all(dir) {
            eprintln!("cannot create {}: {e}", dir.display());
            return ExitCode::FAILURE;
        }
    }
    match std::fs::write(&path, xml) {
        Ok(()) => {
            println!(
                "wrote {} (GUID {}, {} variables)",
                path.display(),
                variables::guid(),
                variables::table().len()
            );
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("cannot write {}: {e}", path.display());
            ExitCode::FAILURE
        }
    }
}
