//! Packages the FMUs: writes `fmu/KayakErgometer.fmu` (the monolith), the two sides of the
//! split system `fmu/KayakPaddler.fmu` and `fmu/AirBrakeErgometer.fmu`, and the system
//! package `fmu/KayakSplit.ssp` (`SystemStructure.ssd` and both FMUs under `resources/`, see
//! `kayak_ergometer::ssp`). Each FMU is a zip archive with
//!
//! - `modelDescription.xml` (generated from the variable table),
//! - `binaries/linux64/MODEL.so` (a copy of the release cdylib
//!   `$CARGO_TARGET_DIR/release/libkayak_ergometer.so`, `target/` when the variable is unset:
//!   the same library serves the three models, fmi2Instantiate chooses the model by its GUID),
//! - `resources/parameters.json` (the model's default parameter set: serde JSON of
//!   `variables::default_params`, read by fmi2Instantiate),
//! - `resources/sample-tasks.csv` (the models with tasks: a task table for `task.source` = 2,
//!   the phase-wise fit of the project's synthetic sample,
//!   `data/synthetic-paddling/tasks-table.csv`),
//! - `documentation/index.html` (generated from the variable table),
//! - `documentation/licenses/LICENSE.txt` (the repository's `LICENSE`, MIT),
//! - `model.png` (the schematic `fmu/model.png`, made by `fmu/make_model_png.py`).
//!
//! It also writes `fmu/KayakErgometer3.fmu`, the FMI 3.0 Co-Simulation FMU of the monolith
//! (`kayak_ergometer::description3`): its `modelDescription.xml`, the same library under the
//! FMI 3.0 platform tuple `binaries/x86_64-linux/KayakErgometer.so` (it exports the fmi3*
//! functions beside the fmi2* ones), the same resources, its own `documentation/index.html`,
//! `documentation/licenses/license.txt` (the FMI 3.0 entry point of the licenses) and
//! `model.png`.
//!
//! Build the library first (`scripts/build-fmu` does both).
//!
//! Usage: `fmu_package [--lib PATH] [--out PATH] [--png PATH]` (`--out`: the monolith's
//! path; the other four files go to the same folder).

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use kayak_ergometer::description3;
use kayak_ergometer::ssp;
use kayak_ergometer::variables::{self, ModelKind};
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

fn zip_bytes(files: &[(String, Vec<u8>, u32)]) -> Result<Vec<u8>, String> {
    let mut zip = ZipWriter::new(std::io::Cursor::new(Vec::new()));
    for (name, bytes, mode) in files {
        let options = SimpleFileOptions::default()
            .compression_method(CompressionMethod::Deflated)
            .last_modified_time(DateTime::default())
            .unix_permissions(*mode);
        zip.start_file(name.as_str(), options)
            .map_err(|e| format!("{name}: {e}"))?;
        zip.write_all(bytes).map_err(|e| format!("{name}: {e}"))?;
    }
    let cursor = zip
        .finish()
        .map_err(|e| format!("cannot finish a zip archive: {e}"))?;
    Ok(cursor.into_inner())
}

/// Writes `bytes` to `path` through a per-process temporary name: concurrent packaging runs
/// never see a half-written file.
fn write_atomically(path: &Path, bytes: &[u8]) -> Result<(), String> {
    if let Some(dir) = path.parent() {
        std::fs::create_dir_all(dir)
            .map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    }
    let tmp = path.with_extension(format!("tmp{}", std::process::id()));
    let written = std::fs::File::create(&tmp)
        .and_then(|mut f| f.write_all(bytes))
        .and_then(|_| std::fs::rename(&tmp, path))
        .map_err(|e| format!("cannot write {}: {e}", path.display()));
    if written.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    written
}

/// The FMU archive of model `kind`.
fn fmu_bytes(
    kind: ModelKind,
    so: &[u8],
    png: &[u8],
    license: &[u8],
    sample_tasks: &[u8],
) -> Result<Vec<u8>, String> {
    let params = serde_json::to_string_pretty(&variables::default_params(kind))
        .map_err(|e| e.to_string())?;
    let mut files: Vec<(String, Vec<u8>, u32)> = vec![
        (
            "modelDescription.xml".into(),
            variables::model_description_xml_of(kind).into_bytes(),
            0o644,
        ),
        (
            format!("binaries/linux64/{}.so", kind.identifier()),
            so.to_vec(),
            0o755,
        ),
        (
            "resources/parameters.json".into(),
            (params + "\n").into_bytes(),
            0o644,
        ),
        (
            "documentation/index.html".into(),
            variables::documentation_html_of(kind).into_bytes(),
            0o644,
        ),
        // the FMI 3 place for licenses, which FMI 2 tools accept
        (
            "documentation/licenses/LICENSE.txt".into(),
            license.to_vec(),
            0o644,
        ),
        ("model.png".into(), png.to_vec(), 0o644),
    ];
    if kind != ModelKind::Ergometer {
        files.push((
            "resources/sample-tasks.csv".into(),
            sample_tasks.to_vec(),
            0o644,
        ));
    }
    zip_bytes(&files)
}

/// The FMI 3.0 FMU archive of the monolith.
fn fmu3_bytes(
    so: &[u8],
    png: &[u8],
    license: &[u8],
    sample_tasks: &[u8],
) -> Result<Vec<u8>, String> {
    let kind = ModelKind::Monolith;
    let params = serde_json::to_string_pretty(&variables::default_params(kind))
        .map_err(|e| e.to_string())?;
    let files: Vec<(String, Vec<u8>, u32)> = vec![
        (
            "modelDescription.xml".into(),
            description3::model_description_xml().into_bytes(),
            0o644,
        ),
        (
            format!(
                "binaries/{}/{}.so",
                description3::PLATFORM_TUPLE,
                kind.identifier()
            ),
            so.to_vec(),
            0o755,
        ),
        (
            "resources/parameters.json".into(),
            (params + "\n").into_bytes(),
            0o644,
        ),
        (
            "resources/sample-tasks.csv".into(),
            sample_tasks.to_vec(),
            0o644,
        ),
        (
            "documentation/index.html".into(),
            description3::documentation_html().into_bytes(),
            0o644,
        ),
        (
            "documentation/licenses/license.txt".into(),
            license.to_vec(),
            0o644,
        ),
        ("model.png".into(), png.to_vec(), 0o644),
    ];
    zip_bytes(&files)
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
    let dir = out.parent().map(Path::to_path_buf).unwrap_or_default();
    write_atomically(
        &out,
        &fmu_bytes(ModelKind::Monolith, &so, &png, &license, &sample_tasks)?,
    )?;
    let mut ssp_files = vec![(
        "SystemStructure.ssd".to_string(),
        ssp::system_structure().into_bytes(),
        0o644,
    )];
    for kind in [ModelKind::Paddler, ModelKind::Ergometer] {
        let bytes = fmu_bytes(kind, &so, &png, &license, &sample_tasks)?;
        let path = dir.join(format!("{}.fmu", kind.identifier()));
        write_atomically(&path, &bytes)?;
        println!(
            "wrote {} (GUID {})",
            path.display(),
            variables::guid_of(kind)
        );
        ssp_files.push((ssp::fmu_source(kind), bytes, 0o644));
    }
    let fmu3 = dir.join(description3::FMU_FILE);
    write_atomically(&fmu3, &fmu3_bytes(&so, &png, &license, &sample_tasks)?)?;
    println!(
        "wrote {} (FMI 3.0, instantiation token {})",
        fmu3.display(),
        description3::instantiation_token()
    );
    let ssp_path = dir.join("KayakSplit.ssp");
    write_atomically(&ssp_path, &zip_bytes(&ssp_files)?)?;
    println!("wrote {}", ssp_path.display());
    Ok(out)
}
