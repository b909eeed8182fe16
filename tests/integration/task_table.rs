//! The Table task source (`task.source` = 2, `task.file`): a table holding the default Fourier
//! motion reproduces the Fourier run through the FMU; bad files are refused at initialisation
//! with the file and the line; FMU state save/restore and reset; no allocation in the steps.

use std::sync::Arc;

use crate::alloc_counter::allocations;
use crate::common::TempDir;
use crate::fmi2_common::*;
use kayak_ergometer::fmi2::*;
use kayak_ergometer::inverse_kinematics::task_table::{format_table, TaskTable};
use kayak_ergometer::inverse_kinematics::tasks::fourier;
use kayak_ergometer::params::{TaskSource, TASK_NAMES};
use kayak_ergometer::simulation::Simulation;
use kayak_ergometer::{variables, Params};

/// The default Fourier tasks sampled at `n` equally spaced phases of one cycle (closing row
/// included): the phase u is β / 2π, so the table's time is the Fourier source's.
fn fourier_table_text(n: usize) -> String {
    let mut p = Params::default().task;
    // unit cycle: t = u when the rate is 120 strokes/min (T = 1 s)
    p.stroke_rate = 120.0;
    let phases: Vec<f64> = (0..=n).map(|i| i as f64 / n as f64).collect();
    let values: Vec<[f64; 7]> = phases
        .iter()
        .map(|&u| {
            let tk = fourier(&p, if u == 1.0 { 0.0 } else { u });
            tk.x.map(|j| j.v)
        })
        .collect();
    format_table(
        "the default Fourier tasks sampled at equal phases",
        &phases,
        &values,
    )
}

/// Instantiates an FMU whose resources hold `files`, with the resources kept (the table is
/// read at initialisation, from the resources directory).
fn fmu_with_files(files: &[(&str, &str)]) -> (TempDir, Fmu) {
    let (dir, uri) = custom_resources("table", &Params::default());
    for (name, text) in files {
        std::fs::write(dir.path().join(name), text).unwrap();
    }
    let fmu = Fmu::with(Some(&uri), variables::guid(), fmi2CoSimulation, true).expect("instance");
    (dir, fmu)
}

fn enter(fmu: &Fmu) {
    assert_eq!(fmu.setup(None, 0.0, None), fmi2OK, "{}", fmu.log.text());
    assert_eq!(unsafe { fmi2EnterInitializationMode(fmu.c) }, fmi2OK);
}

fn exit(fmu: &Fmu) -> fmi2Status {
    unsafe { fmi2ExitInitializationMode(fmu.c) }
}

fn use_table(fmu: &Fmu, file: &str) {
    assert_eq!(fmu.set_integer(&[vr("task.source")], &[2]), fmi2OK);
    assert_eq!(
        fmu.set_string(vr("task.file"), file),
        fmi2OK,
        "{}",
        fmu.log.text()
    );
}

/// Largest trolley difference between the Table source (a 1024-row table of the default
/// Fourier motion) and the Fourier source over 2.5 s with a stroke-rate change, through the
/// FMU, both with or both without the motion cache; and the trolley's travel.
fn table_against_fourier(cache: bool) -> (f64, f64) {
    let text = fourier_table_text(1024);
    let (_dir, table) = fmu_with_files(&[("fourier-tasks.csv", &text)]);
    let fourier = Fmu::new();
    let on = if cache { fmi2True } else { fmi2False };
    for f in [&table, &fourier] {
        enter(f);
        assert_eq!(f.set_boolean(&[vr("solver.motionCache")], &[on]), fmi2OK);
    }
    // a relative task.file is resolved against the resources directory
    use_table(&table, "fourier-tasks.csv");
    for f in [&table, &fourier] {
        assert_eq!(exit(f), fmi2OK, "{}", f.log.text());
    }
    assert_eq!(
        table.get_string(vr("task.file")).unwrap(),
        "fourier-tasks.csv"
    );
    let (h, steps) = (0.01, 250);
    let (pos, rate) = (vr("trolley.position"), vr("task.strokeRate"));
    let mut worst: f64 = 0.0;
    let mut moved: f64 = 0.0;
    let start = fourier.get_real(&[pos]).unwrap()[0];
    for k in 0..steps {
        if k == 150 {
            // a change of the stroke rate keeps the cycle phase continuous in both sources
            for f in [&table, &fourier] {
                assert_eq!(f.set_real(&[rate], &[100.0]), fmi2OK, "{}", f.log.text());
            }
        }
        let t = k as f64 * h;
        assert_eq!(table.step(t, h), fmi2OK, "{}", table.log.text());
        assert_eq!(fourier.step(t, h), fmi2OK, "{}", fourier.log.text());
        let (a, b) = (
            table.get_real(&[pos]).unwrap()[0],
            fourier.get_real(&[pos]).unwrap()[0],
        );
        worst = worst.max((a - b).abs());
        moved = moved.max((b - start).abs());
    }
    eprintln!(
        "Table vs Fourier source, {} s, motion cache {cache}: largest trolley difference {worst:.3e} m (trolley travel {moved:.3} m)",
        h * steps as f64
    );
    (worst, moved)
}

#[test]
fn a_table_of_the_fourier_motion_reproduces_the_fourier_run() {
    // 1024 knots. The spline's error in the second derivative of harmonic k is
    // O((2πk h)²) pointwise but oscillates about zero from knot to knot, so the trolley (the
    // tasks' accelerations integrated twice) converges faster: measured largest differences
    // without the cache 5.4e-6 m (32 knots), 4.0e-8 m (128), 3.6e-10 m (512), 4.7e-11 m
    // (1024), 9.4e-13 m (4096)
    for cache in [false, true] {
        let (worst, moved) = table_against_fourier(cache);
        assert!(moved > 0.01, "the trolley moved ({moved} m)");
        assert!(
            worst <= 1e-8,
            "motion cache {cache}: trolley difference {worst:e} m"
        );
    }
}

#[test]
fn bad_task_files_are_refused_at_initialisation_naming_the_file_and_the_line() {
    let good = fourier_table_text(16);
    let lines: Vec<&str> = good.lines().collect();
    let header = lines[1];
    let wrong_column = good.replacen(TASK_NAMES[2], "task.paddle.height", 1);
    let replace_field = |line: usize, field: usize, new: &str| -> String {
        let mut rows: Vec<String> = lines.iter().map(|l| l.to_string()).collect();
        let mut f: Vec<&str> = lines[line].split(',').collect();
        f[field] = new;
        rows[line] = f.join(",");
        rows.join("\n")
    };
    // the closing row (phase 1) does not repeat the first row
    let non_periodic = replace_field(lines.len() - 1, 1, "0.5");
    let non_finite = replace_field(5, 4, "inf");
    let cases: [(&str, &str, &[&str]); 4] = [
        (
            "columns.csv",
            &wrong_column,
            &["columns.csv, line 2", "unknown column 'task.paddle.height'"],
        ),
        (
            "open.csv",
            &non_periodic,
            &["open.csv, line", "non-periodic", "task.paddle.x"],
        ),
        (
            "inf.csv",
            &non_finite,
            &["inf.csv, line 6", "task.paddle.azimuth", "not finite"],
        ),
        ("header.csv", header, &["header.csv", "at least 4"]),
    ];
    for (name, text, needles) in cases {
        let (dir, fmu) = fmu_with_files(&[(name, text)]);
        enter(&fmu);
        use_table(&fmu, name);
        assert_eq!(exit(&fmu), fmi2Error, "{name}");
        let log = fmu.log.text();
        let path = dir.path().join(name).display().to_string();
        assert!(log.contains(&path), "{name}: the log names {path}: {log}");
        assert!(log.contains("invalid parameter task.file"), "{log}");
        for n in needles {
            assert!(log.contains(n), "{name}: '{n}' in {log}");
        }
        // the instance stays in InitializationMode and accepts a corrected file
        std::fs::write(dir.path().join(name), &good).unwrap();
        assert_eq!(exit(&fmu), fmi2OK, "{}", fmu.log.text());
    }
    // a missing file, an empty name, a relative name without a resource location
    let (dir, fmu) = fmu_with_files(&[]);
    enter(&fmu);
    use_table(&fmu, "missing.csv");
    assert_eq!(exit(&fmu), fmi2Error);
    let missing = dir.path().join("missing.csv").display().to_string();
    assert!(
        fmu.log.contains(&missing) && fmu.log.contains("cannot read"),
        "{}",
        fmu.log.text()
    );
    use_table(&fmu, "");
    assert_eq!(exit(&fmu), fmi2Error);
    assert!(
        fmu.log.contains("task.file: no file given"),
        "{}",
        fmu.log.text()
    );
    let nowhere = Fmu::with(None, variables::guid(), fmi2CoSimulation, true).unwrap();
    enter(&nowhere);
    use_table(&nowhere, "tasks.csv");
    assert_eq!(exit(&nowhere), fmi2Error);
    assert!(
        nowhere.log.contains("is relative"),
        "{}",
        nowhere.log.text()
    );
    // an absolute path needs no resource location
    let abs = dir.path().join("abs.csv");
    std::fs::write(&abs, &good).unwrap();
    use_table(&nowhere, abs.to_str().unwrap());
    assert_eq!(exit(&nowhere), fmi2OK, "{}", nowhere.log.text());
    // task.file is fixed after initialisation
    assert_eq!(nowhere.set_string(vr("task.file"), "other.csv"), fmi2Error);
    assert!(
        nowhere.log.contains("fixed parameter"),
        "{}",
        nowhere.log.text()
    );
}

#[test]
fn table_state_restores_bit_for_bit_and_reset_clears_the_file() {
    let text = fourier_table_text(64);
    let (_dir, fmu) = fmu_with_files(&[("t.csv", &text)]);
    enter(&fmu);
    use_table(&fmu, "t.csv");
    assert_eq!(exit(&fmu), fmi2OK, "{}", fmu.log.text());
    let h = 0.01;
    for k in 0..20 {
        assert_eq!(fmu.step(k as f64 * h, h), fmi2OK);
    }
    let mut state: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(fmu.c, &mut state) }, fmi2OK);
    let mut size = 0usize;
    assert_eq!(
        unsafe { fmi2SerializedFMUstateSize(fmu.c, state, &mut size) },
        fmi2OK
    );
    let mut bytes = vec![0 as fmi2Byte; size];
    assert_eq!(
        unsafe { fmi2SerializeFMUstate(fmu.c, state, bytes.as_mut_ptr(), size) },
        fmi2OK
    );
    let run = |f: &Fmu, from: usize| -> Vec<f64> {
        (from..from + 30)
            .flat_map(|k| {
                assert_eq!(f.step(k as f64 * h, h), fmi2OK, "{}", f.log.text());
                f.all_outputs()
            })
            .collect()
    };
    let first = run(&fmu, 20);
    assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, state) }, fmi2OK);
    let again = run(&fmu, 20);
    assert!(
        first
            .iter()
            .zip(&again)
            .all(|(a, b)| a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan())),
        "restored run differs"
    );
    // a fresh instance, never given the file, continues from the serialised state: the
    // state holds the table
    let other = Fmu::new();
    let mut restored: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(
        unsafe { fmi2DeSerializeFMUstate(other.c, bytes.as_ptr(), size, &mut restored) },
        fmi2OK,
        "{}",
        other.log.text()
    );
    assert_eq!(
        unsafe { fmi2SetFMUstate(other.c, restored) },
        fmi2OK,
        "{}",
        other.log.text()
    );
    assert_eq!(other.get_string(vr("task.file")).unwrap(), "t.csv");
    let third = run(&other, 20);
    assert!(
        first
            .iter()
            .zip(&third)
            .all(|(a, b)| a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan())),
        "deserialised run differs"
    );
    unsafe {
        fmi2FreeFMUstate(fmu.c, &mut state);
        fmi2FreeFMUstate(other.c, &mut restored);
    }
    assert_eq!(unsafe { fmi2Reset(fmu.c) }, fmi2OK);
    enter(&fmu);
    assert_eq!(
        fmu.get_string(vr("task.file")).unwrap(),
        variables::DEFAULT_TASK_FILE
    );
    assert_eq!(fmu.get_integer(&[vr("task.source")]).unwrap(), vec![0]);
}

#[test]
fn table_steps_do_not_allocate() {
    let table = Arc::new(TaskTable::parse(&fourier_table_text(256), "memory").unwrap());
    let mut p = Params::default();
    p.task.source = TaskSource::Table;
    assert!(
        Simulation::new(p, 0.0, None).is_err(),
        "Table without a table is refused"
    );
    // with the motion cache (the default) and with an IK solve at every node
    for cache in [true, false] {
        p.solver.motion_cache = cache;
        let mut sim = Simulation::with_table(p, 0.0, None, Some(table.clone())).unwrap();
        for _ in 0..20 {
            sim.step(1e-3).unwrap();
        }
        let n = allocations(|| {
            for _ in 0..200 {
                sim.step(1e-3).unwrap();
            }
        });
        assert_eq!(
            n, 0,
            "allocations in Simulation::step, Table source, cache {cache}"
        );
        // a reset keeps the table: the run repeats bit for bit
        let at = sim.ergo_state().q26;
        sim.reset().unwrap();
        for _ in 0..220 {
            sim.step(1e-3).unwrap();
        }
        assert_eq!(sim.ergo_state().q26.to_bits(), at.to_bits());
    }
}
