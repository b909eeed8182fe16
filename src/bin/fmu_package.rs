//! Packages the FMUs: writes `fmu/KayakErgometer.fmu` (the monolith), the two sides of the
//! split system `fmu/KayakPaddler.fmu` and `fmu/AirBrakeErgometer.fmu`, and the system
//! package `fmu/KayakSplit.ssp` (`SystemStructure.ssd` and both FMUs under `resources/`, see
//! `kayak_ergometer::ssp`). Each FMU is a zip archive with
//!
//! - `modelDescription.xml` (generated from the variable table),
//! - `binaries/linux64/MODEL.so` (a copy of the release cdylib
//!   `$CARGO_TARGET_DIR/release/libkayak_ergometer.so`, `target/` when the variable is unset:
//!   the same library serves the three models, fmi2Instantiate chooses the model by its GUID),
//!   and the other platforms' libraries given with `--platform` (see [`Platform`]):
//!   `binaries/win64/MODEL.dll`, `binaries/darwin64/MODEL.dylib` (one universal Mach-O file
//!   with the x86_64 and arm64 slices, as FMI 2.0 has one name for 64-bit macOS) and
//!   `binaries/aarch64-linux/MODEL.so` (FMI 2.0 names no aarch64 folder: this is the FMI 3.0
//!   tuple, for the importers that look for it),
//! - `documentation/build.json` (with `--manifest`: how each binary was built, the toolchain
//!   and each file's SHA-256, as `scripts/build-fmu` recorded them),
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
//! functions beside the fmi2* ones) and each `--platform` library under its own tuple
//! (`aarch64-linux`, `x86_64-windows`, `x86_64-darwin`, `aarch64-darwin`), the same resources, its own `documentation/index.html`,
//! `documentation/licenses/license.txt` (the FMI 3.0 entry point of the licenses) and
//! `model.png`.
//!
//! Build the library first (`scripts/build-fmu` does both).
//!
//! Usage: `fmu_package [--lib PATH] [--platform TUPLE=PATH]... [--manifest PATH] [--out PATH]
//! [--png PATH]` (`--out`: the monolith's path; the other four files go to the same folder).

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use kayak_ergometer::description3;
use kayak_ergometer::ssp;
use kayak_ergometer::variables::{self, ModelKind};
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipWriter};

/// A platform the FMUs can carry a binary for, by its FMI 3.0 platform tuple.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum Platform {
    X86_64Linux,
    Aarch64Linux,
    X86_64Windows,
    X86_64Darwin,
    Aarch64Darwin,
}

impl Platform {
    const ALL: [Platform; 5] = [
        Platform::X86_64Linux,
        Platform::Aarch64Linux,
        Platform::X86_64Windows,
        Platform::X86_64Darwin,
        Platform::Aarch64Darwin,
    ];

    /// The FMI 3.0 platform tuple (the folder under `binaries/` of an FMI 3.0 FMU).
    fn tuple(self) -> &'static str {
        match self {
            Platform::X86_64Linux => description3::PLATFORM_TUPLE,
            Platform::Aarch64Linux => "aarch64-linux",
            Platform::X86_64Windows => "x86_64-windows",
            Platform::X86_64Darwin => "x86_64-darwin",
            Platform::Aarch64Darwin => "aarch64-darwin",
        }
    }

    /// The file name extension of the shared library.
    fn extension(self) -> &'static str {
        match self {
            Platform::X86_64Linux | Platform::Aarch64Linux => "so",
            Platform::X86_64Windows => "dll",
            Platform::X86_64Darwin | Platform::Aarch64Darwin => "dylib",
        }
    }

    /// The folder of an FMI 2.0 FMU: the standard's names (linux64, win64, darwin64, the
    /// last one holding both macOS slices), and the FMI 3.0 tuple for aarch64 Linux, which
    /// FMI 2.0 does not name.
    fn fmi2_folder(self) -> &'static str {
        match self {
            Platform::X86_64Linux => "linux64",
            Platform::Aarch64Linux => "aarch64-linux",
            Platform::X86_64Windows => "win64",
            Platform::X86_64Darwin | Platform::Aarch64Darwin => "darwin64",
        }
    }

    fn from_tuple(t: &str) -> Option<Platform> {
        Platform::ALL.into_iter().find(|p| p.tuple() == t)
    }

    fn is_darwin(self) -> bool {
        matches!(self, Platform::X86_64Darwin | Platform::Aarch64Darwin)
    }
}

/// The libraries to package, one per platform.
struct Binaries(Vec<(Platform, Vec<u8>)>);

impl Binaries {
    /// The FMI 2.0 `binaries/` entries: one file per folder, the macOS slices joined into one
    /// universal file.
    fn fmi2_files(&self, identifier: &str) -> Result<Vec<(String, Vec<u8>, u32)>, String> {
        let mut files = Vec::new();
        let mut darwin = Vec::new();
        for (p, bytes) in &self.0 {
            if p.is_darwin() {
                darwin.push(bytes.as_slice());
                continue;
            }
            files.push((
                format!(
                    "binaries/{}/{identifier}.{}",
                    p.fmi2_folder(),
                    p.extension()
                ),
                bytes.clone(),
                0o755,
            ));
        }
        if !darwin.is_empty() {
            files.push((
                format!("binaries/darwin64/{identifier}.dylib"),
                universal_macho(&darwin)?,
                0o755,
            ));
        }
        Ok(files)
    }

    /// The FMI 3.0 `binaries/` entries: one file per platform tuple.
    fn fmi3_files(&self, identifier: &str) -> Vec<(String, Vec<u8>, u32)> {
        self.0
            .iter()
            .map(|(p, bytes)| {
                (
                    format!("binaries/{}/{identifier}.{}", p.tuple(), p.extension()),
                    bytes.clone(),
                    0o755,
                )
            })
            .collect()
    }
}

/// A universal ("fat") Mach-O file of thin 64-bit Mach-O slices, as `lipo -create` writes it:
/// the big-endian fat header (magic 0xcafebabe, the slice count), one `fat_arch` record per
/// slice (CPU type and subtype read from the slice's own header, offset, size, alignment as a
/// power of two) and the slices at offsets aligned to 16 KiB (the arm64 page size, which also
/// serves x86_64).
fn universal_macho(slices: &[&[u8]]) -> Result<Vec<u8>, String> {
    const ALIGN_LOG2: u32 = 14;
    const ALIGN: usize = 1 << ALIGN_LOG2;
    if slices.len() == 1 {
        return Ok(slices[0].to_vec());
    }
    let mut header = Vec::new();
    header.extend_from_slice(&0xcafe_babe_u32.to_be_bytes());
    header.extend_from_slice(&(slices.len() as u32).to_be_bytes());
    let mut offset = ALIGN;
    let mut body = Vec::new();
    for s in slices {
        // a thin 64-bit little-endian Mach-O file: magic 0xfeedfacf, then cputype, cpusubtype
        if s.len() < 32 || s[..4] != 0xfeed_facf_u32.to_le_bytes() {
            return Err("a macOS library is not a thin 64-bit Mach-O file".into());
        }
        let cputype = u32::from_le_bytes([s[4], s[5], s[6], s[7]]);
        let cpusubtype = u32::from_le_bytes([s[8], s[9], s[10], s[11]]) & 0x00ff_ffff;
        for v in [
            cputype,
            cpusubtype,
            offset as u32,
            s.len() as u32,
            ALIGN_LOG2,
        ] {
            header.extend_from_slice(&v.to_be_bytes());
        }
        body.resize(offset - ALIGN, 0);
        body.extend_from_slice(s);
        offset = (ALIGN + body.len()).div_ceil(ALIGN) * ALIGN;
    }
    if header.len() > ALIGN {
        return Err("too many slices for a universal file".into());
    }
    header.resize(ALIGN, 0);
    header.extend_from_slice(&body);
    Ok(header)
}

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
    binaries: &Binaries,
    extra: &[(String, Vec<u8>, u32)],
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
    files.splice(1..1, binaries.fmi2_files(kind.identifier())?);
    files.extend(extra.iter().cloned());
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
    binaries: &Binaries,
    extra: &[(String, Vec<u8>, u32)],
    png: &[u8],
    license: &[u8],
    sample_tasks: &[u8],
) -> Result<Vec<u8>, String> {
    let kind = ModelKind::Monolith;
    let params = serde_json::to_string_pretty(&variables::default_params(kind))
        .map_err(|e| e.to_string())?;
    let mut files: Vec<(String, Vec<u8>, u32)> = vec![
        (
            "modelDescription.xml".into(),
            description3::model_description_xml().into_bytes(),
            0o644,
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
    files.splice(1..1, binaries.fmi3_files(kind.identifier()));
    files.extend(extra.iter().cloned());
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
    let mut manifest: Option<PathBuf> = None;
    let mut others: Vec<(Platform, PathBuf)> = Vec::new();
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
            "--manifest" => manifest = Some(value()?),
            "--platform" => {
                let v = value()?;
                let v = v.to_string_lossy();
                let (tuple, path) = v
                    .split_once('=')
                    .ok_or(format!("--platform {v}: expected TUPLE=PATH"))?;
                let p = Platform::from_tuple(tuple)
                    .filter(|p| *p != Platform::X86_64Linux)
                    .ok_or(format!(
                        "--platform {tuple}: not one of aarch64-linux, x86_64-windows, \
                         x86_64-darwin, aarch64-darwin (x86_64-linux is --lib)"
                    ))?;
                if others.iter().any(|(q, _)| *q == p) {
                    return Err(format!("--platform {tuple} given twice"));
                }
                others.push((p, PathBuf::from(path)));
            }
            "-h" | "--help" => {
                println!(
                    "usage: fmu_package [--lib PATH] [--platform TUPLE=PATH]... \
                     [--manifest PATH] [--out PATH] [--png PATH]"
                );
                std::process::exit(0);
            }
            _ => return Err(format!("unknown argument {a}")),
        }
    }
    let read = |p: &Path| std::fs::read(p).map_err(|e| format!("cannot read {}: {e}", p.display()));
    let mut binaries = vec![(Platform::X86_64Linux, read(&lib)?)];
    // in the order of Platform::ALL, whatever the order of the arguments
    for p in Platform::ALL {
        if let Some((_, path)) = others.iter().find(|(q, _)| *q == p) {
            binaries.push((p, read(path)?));
        }
    }
    let binaries = Binaries(binaries);
    let extra = match &manifest {
        Some(m) => vec![("documentation/build.json".to_string(), read(m)?, 0o644)],
        None => Vec::new(),
    };
    let png = read(&png)?;
    let license = read(&root.join("LICENSE"))?;
    let sample_tasks = read(&root.join("data/synthetic-paddling/tasks-table.csv"))?;
    let dir = out.parent().map(Path::to_path_buf).unwrap_or_default();
    write_atomically(
        &out,
        &fmu_bytes(
            ModelKind::Monolith,
            &binaries,
            &extra,
            &png,
            &license,
            &sample_tasks,
        )?,
    )?;
    let mut ssp_files = vec![(
        "SystemStructure.ssd".to_string(),
        ssp::system_structure().into_bytes(),
        0o644,
    )];
    for kind in [ModelKind::Paddler, ModelKind::Ergometer] {
        let bytes = fmu_bytes(kind, &binaries, &extra, &png, &license, &sample_tasks)?;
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
    write_atomically(
        &fmu3,
        &fmu3_bytes(&binaries, &extra, &png, &license, &sample_tasks)?,
    )?;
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
