//! Packages the FMU: writes `fmu/KayakErgometer.fmu` (a zip archive) with
//!
//! - `modelDescription.xml` (generated from the variable table),
//! - `binaries/linux64/KayakErgometer.so` (a copy of the release cdylib
//!   `$CARGO_TARGET_DIR/release/libkayak_ergometer.so`, `target/` when the variable is unset),
//! - `resources/parameters.json` (the default parameter set: serde JSON of `Params::default()`,
//!   read by fmi2Instantiate),
//! - `resources/sample-tasks.csv` (a task table for `task.source` = 2: the phase-wise fit of
//!   the project's synthetic sample, `data/synthetic-paddling/tasks-table.csv`),
//! - `documentation/index.html` (generated from the variable table),
//! - `documentation/licenses/LICENSE.txt` (the repository's `LICENSE`, MIT),
//! - `model.png` (the schematic `fmu/model.png`, made by `fmu/make_model_png.py`).
//!
//! Build the library first (`scripts/build-fmu` does both).
//!
//! Usage: `fmu_package [--lib PATH] [--out PATH] [--png PATH]`

use std::fs::File;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use kayak_ergometer::{variables, Params};
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipWriter};

fn main() -> ExitCode {
    match run() {
        Ok(out) => {
            println!("wrote {} (GUID {})", out.display(), variables::guid());
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("fmu_package: {e}");
            ExitCode::FAILURE
        }
    }
}

fn write_zip(path: &Path, files: &[(String, Vec<u8>, u32)]) -> Result<(), String> {
    let file = File::create(path).map_err(|e| format!("cannot create {}: {e}", path.display()))?;
    let mut zip = ZipWriter::new(file);
    for (name, bytes, mode) in files {
        let options = SimpleFileOptions::default()
            .compression_method(CompressionMethod::Deflated)
            .last_modified_time(DateTime::default())
            .unix_permissions(*mode);
        zip.start_file(name.as_str(), options)
            .map_err(|e| format!("{name}: {e}"))?;
        zip.write_all(bytes).map_err(|e| format!("{name}: {e}"))?;
    }
    zip.finish()
        .map_err(|e| format!("cannot finish {}: {e}", path.display()))?;
    Ok(())
}

fn run() -> Result<PathBuf, String> {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let target = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .map(|t| if t.is_absolute() { t } else { root.join(t) })
        .unwrap_or_else(|| root.join("target"));
    let mut lib = target.join("release").join("libkayak_ergometer.so");
    let mut out = root
        .join("fmu")
        .join(format!("{}.fmu", variables::MODEL_IDENTIFIER));
    let mut png = root.join("fmu").join("model.png");
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        let mut value = || {
            args.next()
                .map(PathBuf::from)
                .ok_or(format!("{a} needs a value"))
        };
        match a.as_str() {
            "--lib" => lib = value()?,
            "--out" => out = value()?,
            "--png" => png = value()?,
            "-h" | "--help" => {
                println!("usage: fmu_package [--lib PATH] [--out PATH] [--png PATH]");
                std::process::exit(0);
            }
            _ => return Err(format!("unknown argument {a}")),
        }
    }
    let read = |p: &Path| std::fs::read(p).map_err(|e| format!("cannot read {}: {e}", p.display()));
    let so = read(&lib)?;
    let png = read(&png)?;
    let license = read(&root.join("LICENSE"))?;
    let sample_tasks = read(&root.join("data/synthetic-paddling/tasks-table.csv"))?;
    let params = serde_json::to_string_pretty(&Params::default()).map_err(|e| e.to_string())?;
    let files: [(String, Vec<u8>, u32); 7] = [
        (
            "modelDescription.xml".into(),
            variables::model_description_xml().into_bytes(),
            0o644,
        ),
        (
            format!("binaries/linux64/{}.so", variables::MODEL_IDENTIFIER),
            so,
            0o755,
        ),
        (
            "resources/parameters.json".into(),
            (params + "\n").into_bytes(),
            0o644,
        ),
        ("resources/sample-tasks.csv".into(), sample_tasks, 0o644),
        (
            "documentation/index.html".into(),
            variables::documentation_html().into_bytes(),
            0o644,
        ),
        // the FMI 3 place for licenses, which FMI 2 tools accept
        ("documentation/licenses/LICENSE.txt".into(), license, 0o644),
        ("model.png".into(), png, 0o644),
    ];
    if let Some(dir) = out.parent() {
        std::fs::create_dir_all(dir)
            .map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    }
    // A per-process temporary name: concurrent packaging runs never see a half-written file.
    let tmp = out.with_extension(format!("fmu.{}.tmp", std::process::id()));
    let written = write_zip(&tmp, &files).and_then(|_| {
        std::fs::rename(&tmp, &out).map_err(|e| format!("cannot write {}: {e}", out.display()))
    });
    if written.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    written?;
    Ok(out)
}
