//! Native command-line runs of the model (no FMI involved).
//!
//! ```text
//! kayak continuity [--task NAME|all] [--range F] [--steps N] [--duration S] [--set ...]
//!     the continuity sweep: each task signal's amplitude scaled over ±F (0.15) in N (31)
//!     steps; the largest joint torque and per-foot force and their largest change between
//!     neighbouring steps (a Markdown table)
//! kayak biomod [--output FILE] [--params FILE.json] [--set NAME=VALUE ...]
//!     the model in biorbd's .bioMod format (DoFs: q26, q1..q22)
//! kayak crba [--q V0,V1,...,V22] [--params FILE.json]
//!     the joint-space mass matrix at that configuration (23 values: q26, q1..q22; default:
//!     the default motion's pose at t = 0), as JSON
//! kayak kinematics [--cycles N] [--samples-per-cycle N] [--output FILE]
//!     q, q̇, q̈ of the default motion (time, then q1..q22 angles, velocities, accelerations)
//! kayak csv --output FILE
//!     a CSV from standard input: a header line (the column names, comma-separated), then
//!     the values as little-endian f64, row by row; each value written as `kayak simulate`
//!     writes it (the shortest text that reads back as the same double). scripts/simulate
//!     writes its default.csv with it, a tenth of the time of formatting in Python
//! kayak simulate [--duration S] [--step S] [--output FILE] [--params FILE.json]
//!                [--set NAME=VALUE ...] [--paper] [--inputs FILE.csv]
//!     every FMU output at every communication point (columns named as the FMU variables);
//!     --paper: the paper's configuration (equal-weight criterion, pseudo-inverse contacts);
//!     --inputs: External tasks (task.source = 1) from a CSV with a `time` column and columns
//!     named as the task inputs (task.paddle.x ...), interpolated linearly at each
//!     communication point and held beyond its ends, values only (as an FMI importer applies
//!     an input file: the FMU's differentiator estimates the derivatives)
//! kayak plausibility [--duration S] [--step S] [--params FILE.json] [--set ...] [--paper]
//!     the run's figures over its last whole cycles against the plausibility targets
//! kayak study [--variations N] [--seed S] [--duration S] [--perturbation P1,P2,..]
//!             [--family coefficients,technique] [--configs default,pointwise,paper,...]
//!             [--set NAME=VALUE ...] [--threads N] [--csv FILE]
//!     the robustness study: seeded families of task variations and athletes at levels p,
//!     each run with the configurations named, summarised side by side (a Markdown table per
//!     family: plausible share, artefact counts, quantiles) and classified run by run in the
//!     CSV (status, reasons)
//! ```

// Index loops over joints and coefficients read as the tables they print.
#![allow(clippy::needless_range_loop)]

use std::fmt::Write as _;
use std::fs::File;
use std::io::{BufWriter, Write};
use std::process::ExitCode;

use kayak_ergometer::inverse_kinematics::solver::IkSolver;
use kayak_ergometer::inverse_kinematics::tasks::fourier;
use kayak_ergometer::multibody::model::Model;
use kayak_ergometer::params::{
    CycleCriterion, Params, Resolution, TaskParams, TaskSource, JOINT_NAMES, N_PADDLER, TASK_NAMES,
};
use kayak_ergometer::plausibility::Figures;
use kayak_ergometer::simulation::{Simulation, TaskInputs};
use kayak_ergometer::study::{self, Family};
use kayak_ergometer::variables;

fn usage() -> &'static str {
    "usage:\n  kayak kinematics [--cycles N] [--samples-per-cycle N] [--output FILE]\n  \
     kayak biomod [--output FILE] [--params FILE.json] [--set NAME=VALUE ...]\n  \
     kayak crba [--q V0,...,V22] [--params FILE.json]\n  \
     kayak simulate [--duration S] [--step S] [--output FILE] [--params FILE.json] \
     [--set NAME=VALUE ...] [--paper] [--inputs FILE.csv]\n  \
     kayak csv --output FILE < header line + little-endian f64 rows"
}

/// The text of an output error; a closed pipe (`kayak crba | head`) ends the program quietly
/// instead: the reader has what it wanted.
fn io_error(e: std::io::Error) -> String {
    if e.kind() == std::io::ErrorKind::BrokenPipe {
        std::process::exit(0);
    }
    e.to_string()
}

struct Args {
    rest: Vec<String>,
}

impl Args {
    fn take(&mut self, flag: &str) -> Result<Option<String>, String> {
        if let Some(i) = self.rest.iter().position(|a| a == flag) {
            if i + 1 >= self.rest.len() {
                return Err(format!("{flag} needs a value"));
            }
            let v = self.rest.remove(i + 1);
            self.rest.remove(i);
            return Ok(Some(v));
        }
        Ok(None)
    }
    fn flag(&mut self, flag: &str) -> bool {
        match self.rest.iter().position(|a| a == flag) {
            Some(i) => {
                self.rest.remove(i);
                true
            }
            None => false,
        }
    }
    fn take_all(&mut self, flag: &str) -> Result<Vec<String>, String> {
        let mut out = Vec::new();
        while let Some(v) = self.take(flag)? {
            out.push(v);
        }
        Ok(out)
    }
    fn number(&mut self, flag: &str, default: f64) -> Result<f64, String> {
        match self.take(flag)? {
            Some(v) => v
                .parse::<f64>()
                .map_err(|_| format!("{flag}: '{v}' is not a number")),
            None => Ok(default),
        }
    }
    fn finish(&self) -> Result<(), String> {
        if let Some(a) = self.rest.first() {
            return Err(format!("unknown argument '{a}'"));
        }
        Ok(())
    }
}

fn open(path: &Option<String>) -> Result<Box<dyn Write>, String> {
    Ok(match path {
        Some(p) => Box::new(BufWriter::new(
            File::create(p).map_err(|e| format!("cannot create {p}: {e}"))?,
        )),
        None => Box::new(BufWriter::new(std::io::stdout())),
    })
}

fn kinematics(mut a: Args) -> Result<(), String> {
    let cycles = a.number("--cycles", 3.0)?;
    let per_cycle = a.number("--samples-per-cycle", 200.0)?;
    let output = a.take("--output")?;
    a.finish()?;
    let p = Params::default();
    let (model, mut ik, cycle) = motion_solver(&p)?;
    let omega = kayak_ergometer::inverse_kinematics::tasks::cycle_frequency(&p.task);
    let mut w = open(&output)?;
    let mut header = vec!["time".to_string()];
    for suffix in ["angle", "velocity", "acceleration"] {
        for n in JOINT_NAMES {
            header.push(format!("joint.{n}.{suffix}"));
        }
    }
    header.push("diagnostics.taskResidual".into());
    writeln!(w, "{}", header.join(",")).map_err(io_error)?;
    let n = (cycles * per_cycle).round() as usize;
    let dt = p.cycle_period() / per_cycle;
    let mut worst: f64 = 0.0;
    for s in 0..=n {
        let t = s as f64 * dt;
        ik.set_reference(cycle.as_ref().map(|c| c.reference(omega * t, omega)));
        let k = ik
            .solve(&model, &fourier(&p.task, t))
            .map_err(|e| e.to_string())?;
        worst = worst.max(k.residual);
        let mut row = vec![format!("{t}")];
        for v in [&k.q, &k.qd, &k.qdd] {
            row.extend((1..23).map(|j| format!("{}", v[j])));
        }
        row.push(format!("{}", k.residual));
        writeln!(w, "{}", row.join(",")).map_err(io_error)?;
    }
    w.flush().map_err(io_error)?;
    eprintln!(
        "{} instants over {cycles} cycles, largest task residual {worst:.3e} m",
        n + 1
    );
    Ok(())
}

/// The model, an IK solver and, with `ik.resolution` = 1, the whole-cycle solution of the
/// Fourier tasks of `p` (the motion the simulation follows: set it as the solver's reference
/// at the phase of each instant).
fn motion_solver(
    p: &Params,
) -> Result<
    (
        Model,
        IkSolver,
        Option<kayak_ergometer::inverse_kinematics::whole_cycle::WholeCycle>,
    ),
    String,
> {
    let model = Model::new(p).map_err(|e| e.to_string())?;
    let mut ik = IkSolver::new(&model, &p.ik, p.geometry.paddle_length);
    if p.ik.resolution != Resolution::WholeCycle {
        return Ok((model, ik, None));
    }
    let ratio = if p.task.follow_athlete {
        kayak_ergometer::multibody::anthropometry::arm_ratio(&p.athlete)
    } else {
        1.0
    };
    let follow = |t: &kayak_ergometer::params::TaskParams| {
        kayak_ergometer::inverse_kinematics::tasks::follow_athlete(t, ratio)
    };
    let default_task = Params::default().task;
    let start =
        kayak_ergometer::inverse_kinematics::paddler::TaskProvider::fourier(follow(&default_task));
    let target =
        kayak_ergometer::inverse_kinematics::paddler::TaskProvider::fourier(follow(&p.task));
    let mut cycle = kayak_ergometer::inverse_kinematics::whole_cycle::WholeCycle::new(&p.ik);
    cycle
        .resolve(
            &model,
            &mut ik,
            &|b| start.phase_tasks(b).unwrap_or_default(),
            &|b| target.phase_tasks(b).unwrap_or_default(),
        )
        .map_err(|e| format!("whole-cycle resolution: {e}"))?;
    ik.clear_warm_start();
    Ok((model, ik, Some(cycle)))
}

/// Task inputs read from a CSV (`--inputs`): a `time` column and columns named as the task
/// inputs; the tasks without a column keep their start values.
struct InputTable {
    time: Vec<f64>,
    /// (task index, values) per column.
    columns: Vec<(usize, Vec<f64>)>,
}

impl InputTable {
    fn read(path: &str) -> Result<Self, String> {
        let text = std::fs::read_to_string(path).map_err(|e| format!("cannot read {path}: {e}"))?;
        let mut lines = text
            .lines()
            .filter(|l| !l.trim().is_empty() && !l.starts_with('#'));
        let header: Vec<&str> = lines
            .next()
            .ok_or_else(|| format!("{path}: empty"))?
            .split(',')
            .map(|h| h.trim().trim_matches('"'))
            .collect();
        if header.first() != Some(&"time") {
            return Err(format!("{path}: the first column must be 'time'"));
        }
        let mut index = Vec::new();
        for h in &header[1..] {
            let k = TASK_NAMES.iter().position(|n| n == h).ok_or_else(|| {
                format!(
                    "{path}: '{h}' is not a task input ({})",
                    TASK_NAMES.join(", ")
                )
            })?;
            index.push(k);
        }
        let mut time = Vec::new();
        let mut values = vec![Vec::new(); index.len()];
        for (row, line) in lines.enumerate() {
            let cells: Vec<&str> = line.split(',').collect();
            if cells.len() != header.len() {
                return Err(format!(
                    "{path}: row {} has {} cells, the header {}",
                    row + 2,
                    cells.len(),
                    header.len()
                ));
            }
            let num = |c: &str| {
                c.trim()
                    .parse::<f64>()
                    .ok()
                    .filter(|v| v.is_finite())
                    .ok_or_else(|| format!("{path}: row {}: '{c}' is not a finite number", row + 2))
            };
            let t = num(cells[0])?;
            if time.last().is_some_and(|&l| t <= l) {
                return Err(format!("{path}: row {}: time must increase", row + 2));
            }
            time.push(t);
            for (j, c) in cells[1..].iter().enumerate() {
                values[j].push(num(c)?);
            }
        }
        if time.is_empty() {
            return Err(format!("{path}: no rows"));
        }
        Ok(Self {
            time,
            columns: index.into_iter().zip(values).collect(),
        })
    }

    /// The values at `t`: linear between rows, the end rows held outside.
    fn fill(&self, t: f64, inputs: &mut TaskInputs) {
        let n = self.time.len();
        let i = self.time.partition_point(|&x| x <= t);
        for (k, v) in &self.columns {
            inputs.value[*k] = if i == 0 {
                v[0]
            } else if i == n {
                v[n - 1]
            } else {
                let (t0, t1) = (self.time[i - 1], self.time[i]);
                v[i - 1] + (v[i] - v[i - 1]) * (t - t0) / (t1 - t0)
            };
        }
    }
}

/// Applies `NAME=VALUE` to a parameter set through the FMU's variable table.
fn apply_set(p: &mut Params, spec: &str) -> Result<(), String> {
    let (name, value) = spec
        .split_once('=')
        .ok_or_else(|| format!("--set expects NAME=VALUE, got '{spec}'"))?;
    variables::set_parameter_by_name(p, name.trim(), value.trim())
}

fn simulate(mut a: Args) -> Result<(), String> {
    let duration = a.number("--duration", 10.0)?;
    let step = a.number("--step", 1e-3)?;
    let output = a.take("--output")?;
    let params_file = a.take("--params")?;
    let sets = a.take_all("--set")?;
    let paper = a.flag("--paper");
    let inputs_file = a.take("--inputs")?;
    a.finish()?;
    if !(duration > 0.0 && step > 0.0) {
        return Err("--duration and --step must be > 0".into());
    }
    let mut p = load_params(params_file)?;
    if paper {
        p = p.paper();
    }
    for s in &sets {
        apply_set(&mut p, s)?;
    }
    let table = match &inputs_file {
        Some(f) => {
            p.task.source = TaskSource::External;
            Some(InputTable::read(f)?)
        }
        None => None,
    };
    let inputs_at = |t: f64| -> TaskInputs {
        let mut i = variables::default_inputs();
        if let Some(tb) = &table {
            tb.fill(t, &mut i);
        }
        i
    };
    let first = table.as_ref().map(|_| inputs_at(0.0));
    let mut sim = Simulation::new(p, 0.0, first.as_ref()).map_err(|e| e.to_string())?;
    let mut w = open(&output)?;
    let names: Vec<&str> = variables::output_names().collect();
    writeln!(w, "time,{}", names.join(",")).map_err(io_error)?;
    let mut buf = vec![0.0; names.len()];
    let n = (duration / step).round() as usize;
    let mut write_row = |w: &mut Box<dyn Write>, sim: &Simulation| -> Result<(), String> {
        variables::output_values(sim.outputs(), &mut buf);
        let mut line = format!("{}", sim.time());
        for v in &buf {
            line.push(',');
            line.push_str(&format!("{v}"));
        }
        writeln!(w, "{line}").map_err(io_error)
    };
    write_row(&mut w, &sim)?;
    let mut warnings = 0;
    for i in 1..=n {
        // land exactly on i·step (no accumulation of rounding in the time grid)
        let h = i as f64 * step - sim.time();
        if table.is_some() {
            sim.set_inputs(&inputs_at(sim.time()))
                .map_err(|e| e.to_string())?;
        }
        let info = sim.step(h).map_err(|e| e.to_string())?;
        for text in info.warning_texts() {
            warnings += 1;
            eprintln!("warning at t = {:.4} s: {text}", sim.time());
        }
        write_row(&mut w, &sim)?;
    }
    w.flush().map_err(io_error)?;
    let o = sim.outputs();
    eprintln!(
        "simulated {duration} s in {n} steps: {} mode switches, {} warnings, IK jumps {}",
        o.event_count, warnings, o.ik_jumps
    );
    Ok(())
}

/// Runs a simulation and gathers its plausibility figures.
fn run_figures(p: Params, duration: f64, step: f64) -> Result<Figures, String> {
    let mut sim = Simulation::new(p, 0.0, None).map_err(|e| e.to_string())?;
    let mut fig = Figures::new(&p, duration);
    fig.add(sim.outputs());
    let n = (duration / step).round() as usize;
    for i in 1..=n {
        let h = i as f64 * step - sim.time();
        sim.step(h).map_err(|e| e.to_string())?;
        fig.add(sim.outputs());
    }
    Ok(fig)
}

/// Prints the plausibility figures of a run against their targets.
fn plausibility(mut a: Args) -> Result<(), String> {
    let duration = a.number("--duration", 10.0)?;
    let step = a.number("--step", 1e-3)?;
    let params_file = a.take("--params")?;
    let sets = a.take_all("--set")?;
    let paper = a.flag("--paper");
    a.finish()?;
    let mut p = load_params(params_file)?;
    if paper {
        p = p.paper();
    }
    for s in &sets {
        apply_set(&mut p, s)?;
    }
    let f = run_figures(p, duration, step)?;
    print!("{}", figures_table(&p, &f));
    Ok(())
}

/// The figures as a text table.
fn figures_table(p: &Params, f: &Figures) -> String {
    let mut s = String::new();
    let (w, split) = f.positive_work_per_cycle();
    let (tmax, jmax) = f.largest_torque();
    let deg = 180.0 / std::f64::consts::PI;
    let _ = writeln!(s, "window from {:.3} s, {} cycles", f.t_start, f.cycles);
    let _ = writeln!(
        s,
        "CoM acceleration rel. T: lateral {:.2} m/s2 (<= 3), total {:.2} m/s2 (<= 6)",
        f.com_acc_lateral, f.com_acc_total
    );
    let _ = writeln!(
        s,
        "per-foot force: x {:.0}..{:.0}, y {:.0}..{:.0}, z {:.0}..{:.0} N (|.| <= 900)",
        f.foot_force[0][0],
        f.foot_force[0][1],
        f.foot_force[1][0],
        f.foot_force[1][1],
        f.foot_force[2][0],
        f.foot_force[2][1]
    );
    let _ = writeln!(
        s,
        "seat Fz {:.0}..{:.0} N (>= 0); seat moments |Mx| {:.0}, |Mz| {:.0} N.m",
        f.seat_fz_min, f.seat_fz_max, f.seat_moment[0], f.seat_moment[1]
    );
    let _ = writeln!(
        s,
        "largest torque {:.0} N.m at {} (<= 300); hip flexion {:.0}/{:.0}, knee {:.0}/{:.0}, thorax flex {:.0} lat {:.0} rot {:.0}",
        tmax,
        JOINT_NAMES[jmax + 1],
        f.torque_max[0],
        f.torque_max[3],
        f.torque_max[2],
        f.torque_max[5],
        f.torque_max[6],
        f.torque_max[7],
        f.torque_max[8]
    );
    let _ = writeln!(
        s,
        "positive joint work {:.0} J/cycle, legs/trunk/arms {:.0}/{:.0}/{:.0} % (thesis 467 +- 71 J, 8/39/53); net {:.1} J, rope {:.1} J per cycle",
        w,
        split[0],
        split[1],
        split[2],
        f.net_work / f.cycles,
        f.rope_work / f.cycles
    );
    let _ = writeln!(
        s,
        "rope peaks {:.0}/{:.0} N; mode switches/cycle {:.1}; max |qdd| {:.0} rad/s2",
        f.rope_peak[0],
        f.rope_peak[1],
        f.mode_switches as f64 / f.cycles,
        f.joint_acc_max
    );
    let _ = writeln!(
        s,
        "IK conditioning min {:.4}, jumps {}, residual max {:.1e}; contact violation max {:.3} N ({} samples)",
        f.ik_conditioning_min,
        f.ik_jumps,
        f.task_residual_max,
        f.contact_violation_max,
        f.infeasible_samples
    );
    for j in 0..N_PADDLER {
        let r = p.ik.ranges[j];
        let _ = writeln!(
            s,
            "  {:24} {:7.1} .. {:7.1} deg  (range {:6.1} .. {:6.1}){}",
            JOINT_NAMES[j],
            f.joint_min[j] * deg,
            f.joint_max[j] * deg,
            r.min * deg,
            r.max * deg,
            if f.joint_min[j] < r.min || f.joint_max[j] > r.max {
                "  OUTSIDE"
            } else {
                ""
            }
        );
    }
    let missed = f.missed_targets();
    let _ = writeln!(
        s,
        "targets missed: {}",
        if missed.is_empty() {
            "none".to_string()
        } else {
            missed.join(", ")
        }
    );
    s
}

/// A configuration of the study by name, applied to a variation (tasks and athlete drawn).
fn study_config(name: &str, p: Params) -> Result<Params, String> {
    let mut p = p;
    match name {
        "default" => {}
        "pointwise" => p.ik.resolution = Resolution::Pointwise,
        "paper" => p = p.paper(),
        "min-acceleration" => p.ik.cycle_criterion = CycleCriterion::MinimumAcceleration,
        // the External source fed the variation's tasks, with the default technique (at the
        // variation's stroke rate) as its reference, resolved pointwise, or with the
        // reference learned from the inputs (ik.externalReference = 1)
        "external" | "external-pointwise" | "external-learned" => {
            p.task.coefficients = Params::default().task.coefficients;
            if name == "external-pointwise" {
                p.ik.resolution = Resolution::Pointwise;
            }
            if name == "external-learned" {
                p.ik.external_reference = kayak_ergometer::params::ExternalReference::Learned;
            }
        }
        other => {
            return Err(format!(
                "--configs: unknown configuration '{other}' (default, pointwise, paper, \
                 min-acceleration, external, external-pointwise, external-learned)"
            ))
        }
    }
    Ok(p)
}

/// The robustness study (`scripts/robustness-study`): seeded families of variations of the
/// tasks and athletes at one or more levels p, each run with one or more configurations;
/// a Markdown table per family and a CSV row per run (see `kayak_ergometer::study`).
/// One run of the study: family, level, variation index, configuration index, its
/// parameters and, for the External configurations, the tasks it is fed.
type StudyJob = (Family, f64, usize, usize, Params, Option<TaskParams>);

fn study(mut a: Args) -> Result<(), String> {
    let n = a.number("--variations", 200.0)? as usize;
    let seed = a.number("--seed", 1.0)? as u64;
    let duration = a.number("--duration", 6.0)?;
    let levels = numbers(
        "--perturbation",
        &a.take("--perturbation")?
            .unwrap_or_else(|| "0,0.05,0.1,0.2".into()),
    )?;
    let families: Vec<Family> = a
        .take("--family")?
        .unwrap_or_else(|| "coefficients,technique".into())
        .split(',')
        .map(|f| {
            Family::from_name(f.trim())
                .ok_or_else(|| format!("--family: unknown family '{f}' (coefficients, technique)"))
        })
        .collect::<Result<_, _>>()?;
    let configs: Vec<String> = a
        .take("--configs")?
        .unwrap_or_else(|| "default".into())
        .split(',')
        .map(|c| c.trim().to_string())
        .collect();
    let threads = a.number("--threads", 2.0)?.max(1.0) as usize;
    let csv = a.take("--csv")?;
    let mut base = Params::default();
    for set in a.take_all("--set")? {
        apply_set(&mut base, &set)?;
    }
    a.finish()?;
    for c in &configs {
        study_config(c, base)?;
    }
    let jobs = study_jobs(&base, &families, &levels, &configs, n, seed)?;
    eprintln!(
        "kayak study: {} runs ({} families x {} levels x {n} variations x {} configurations) on {threads} threads",
        jobs.len(),
        families.len(),
        levels.len(),
        configs.len()
    );
    let results = run_study_jobs(&jobs, threads, duration);
    if let Some(path) = csv {
        let mut rows = String::from(study::CSV_HEADER);
        rows.push('\n');
        for (job, r) in jobs.iter().zip(&results) {
            rows.push_str(&study::csv_row(job.0, job.1, job.2, &configs[job.3], r));
            rows.push('\n');
        }
        if let Some(dir) = std::path::Path::new(&path).parent() {
            std::fs::create_dir_all(dir).map_err(|e| format!("{path}: {e}"))?;
        }
        std::fs::write(&path, rows).map_err(|e| format!("{path}: {e}"))?;
    }
    for &fam in &families {
        println!(
            "\nRobustness study, family '{}': {n} variations (seed {seed}), athletes 1.62-1.95 m, \
             female or male, BMI 21-25; {duration} s runs, figures over the last whole cycles.\n",
            fam.name()
        );
        let mut cols = Vec::new();
        for (c, name) in configs.iter().enumerate() {
            for &p in &levels {
                let runs: Vec<study::Run> = jobs
                    .iter()
                    .zip(&results)
                    .filter(|(j, _)| j.0 == fam && j.1 == p && j.3 == c)
                    .map(|(_, r)| r.clone())
                    .collect();
                cols.push((
                    format!("{name} p={:.0}%", 100.0 * p),
                    study::summarise(&runs),
                ));
            }
        }
        print_summary_table(&cols);
    }
    let count = |st: &str| results.iter().filter(|r| r.status() == st).count();
    println!(
        "\nkayak study: {} runs: {} ok, {} warning, {} failed",
        results.len(),
        count("ok"),
        count("warning"),
        count("failed")
    );
    let mut reasons: Vec<(&str, usize)> = Vec::new();
    for r in &results {
        for why in r.reasons() {
            match reasons.iter_mut().find(|(w, _)| *w == why) {
                Some(e) => e.1 += 1,
                None => reasons.push((why, 1)),
            }
        }
    }
    if !reasons.is_empty() {
        let list: Vec<String> = reasons.iter().map(|(w, n)| format!("{w} {n}")).collect();
        println!(
            "warnings by reason (a run may have several): {}",
            list.join(", ")
        );
    }
    Ok(())
}

/// Every (family, level, variation, configuration) of the study.
fn study_jobs(
    base: &Params,
    families: &[Family],
    levels: &[f64],
    configs: &[String],
    n: usize,
    seed: u64,
) -> Result<Vec<StudyJob>, String> {
    let mut jobs = Vec::new();
    for &fam in families {
        for &p in levels {
            for (v, var) in study::family(base, fam, n, seed, p).into_iter().enumerate() {
                for (c, name) in configs.iter().enumerate() {
                    // the tasks the External configurations are fed: the variation's tasks
                    // as its Fourier run follows them (mapped to the athlete), in metres
                    let fed = name.starts_with("external").then(|| {
                        let r = kayak_ergometer::multibody::anthropometry::arm_ratio(&var.athlete);
                        kayak_ergometer::inverse_kinematics::tasks::follow_athlete(&var.task, r)
                    });
                    jobs.push((fam, p, v, c, study_config(name, var)?, fed));
                }
            }
        }
    }
    Ok(jobs)
}

/// Runs the jobs on `threads` threads (each takes the next job), with a progress line on
/// stderr at every percent; the results in the jobs' order.
fn run_study_jobs(jobs: &[StudyJob], threads: usize, duration: f64) -> Vec<study::Run> {
    let total = jobs.len();
    let results = std::sync::Mutex::new(vec![None; total]);
    let next = std::sync::atomic::AtomicUsize::new(0);
    let done = std::sync::atomic::AtomicUsize::new(0);
    let clock = std::time::Instant::now();
    std::thread::scope(|s| {
        for _ in 0..threads {
            s.spawn(|| loop {
                let i = next.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                if i >= total {
                    break;
                }
                let r = match &jobs[i].5 {
                    Some(fed) => study::run_external(jobs[i].4, fed, duration, 1e-3),
                    None => study::run(jobs[i].4, duration, 1e-3),
                };
                results.lock().unwrap()[i] = Some(r);
                let k = done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1;
                if k * 100 / total != (k - 1) * 100 / total || k == total {
                    let el = clock.elapsed().as_secs_f64();
                    eprintln!(
                        "  {k}/{total} runs, {:.0} s elapsed, about {:.0} s left",
                        el,
                        el / k as f64 * (total - k) as f64
                    );
                }
            });
        }
    });
    results
        .into_inner()
        .unwrap()
        .into_iter()
        .map(|r| r.expect("every job ran"))
        .collect()
}

/// The continuity sweep (`kayak continuity`): the amplitude of each task signal (or of the
/// one named) scaled over ±range in fine steps; the largest change of the largest joint
/// torque and of the largest per-foot force between neighbouring steps.
fn continuity(mut a: Args) -> Result<(), String> {
    let range = a.number("--range", 0.15)?;
    let steps = a.number("--steps", 31.0)? as usize;
    let duration = a.number("--duration", 6.0)?;
    let task = a.take("--task")?;
    let threads = a.number("--threads", 2.0)?.max(1.0) as usize;
    let mut base = Params::default();
    for set in a.take_all("--set")? {
        apply_set(&mut base, &set)?;
    }
    a.finish()?;
    let tasks: Vec<usize> = match task.as_deref() {
        None | Some("all") => (0..TASK_NAMES.len()).collect(),
        Some(n) => vec![TASK_NAMES
            .iter()
            .position(|t| *t == n)
            .ok_or_else(|| format!("--task: unknown task '{n}' ({})", TASK_NAMES.join(", ")))?],
    };
    eprintln!(
        "kayak continuity: {} tasks x {steps} amplitudes from -{:.0} % to +{:.0} %, {duration} s runs",
        tasks.len(),
        100.0 * range,
        100.0 * range
    );
    let results = std::sync::Mutex::new(vec![None; tasks.len()]);
    let next = std::sync::atomic::AtomicUsize::new(0);
    std::thread::scope(|s| {
        for _ in 0..threads.min(tasks.len()) {
            s.spawn(|| loop {
                let i = next.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                if i >= tasks.len() {
                    break;
                }
                let sweep = study::amplitude_sweep(&base, tasks[i], range, steps, duration);
                eprintln!("  {} done", TASK_NAMES[tasks[i]]);
                results.lock().unwrap()[i] = Some(sweep);
            });
        }
    });
    println!("| task | largest torque N.m (min..max) | neighbour change | largest per-foot force N (min..max) | neighbour change | runs not ok |");
    println!("|---|---|---|---|---|---|");
    for (i, sweep) in results.into_inner().unwrap().into_iter().enumerate() {
        let sweep = sweep.expect("every sweep ran");
        let figs: Vec<_> = sweep.iter().filter_map(|(_, r)| r.figures).collect();
        let span = |f: &dyn Fn(&Figures) -> f64| {
            let v: Vec<f64> = figs.iter().map(f).collect();
            (
                v.iter().cloned().fold(f64::INFINITY, f64::min),
                v.iter().cloned().fold(f64::NEG_INFINITY, f64::max),
            )
        };
        let (t0, t1) = span(&|f| f.largest_torque().0);
        let (f0, f1) = span(&|f| f.largest_foot_force());
        let dt = study::largest_neighbour_change(&sweep, |f| f.largest_torque().0);
        let df = study::largest_neighbour_change(&sweep, |f| f.largest_foot_force());
        let bad = sweep.iter().filter(|(_, r)| r.status() != "ok").count();
        println!(
            "| `{}` | {t0:.0}..{t1:.0} | {:.1} % | {f0:.0}..{f1:.0} | {:.1} % | {bad} |",
            TASK_NAMES[tasks[i]],
            100.0 * dt,
            100.0 * df
        );
    }
    Ok(())
}

/// The summaries side by side, one column each (a Markdown table).
fn print_summary_table(cols: &[(String, study::Summary)]) {
    let mut head = String::from("| |");
    let mut rule = String::from("|---|");
    for (name, _) in cols {
        let _ = write!(head, " {name} |");
        rule.push_str("---|");
    }
    println!("{head}\n{rule}");
    let row = |label: &str, f: &dyn Fn(&study::Summary) -> String| {
        let mut line = format!("| {label} |");
        for (_, s) in cols {
            let _ = write!(line, " {} |", f(s));
        }
        println!("{line}");
    };
    let q = |v: [f64; 4], d: usize| {
        format!("{:.d$} / {:.d$} / {:.d$} / {:.d$}", v[0], v[1], v[2], v[3])
    };
    row("runs: ok / warning / failed", &|s| {
        format!("{} / {} / {}", s.ok, s.warning, s.failed)
    });
    row("plausible (every target)", &|s| {
        format!("{:.1} %", 100.0 * s.plausible as f64 / s.runs.max(1) as f64)
    });
    row("whole-cycle fallbacks / branch changes", &|s| {
        format!("{} / {}", s.fallbacks, s.branch_changes)
    });
    row("runs with IK jumps / folds", &|s| {
        format!("{} / {}", s.jumps, s.folds)
    });
    row(
        &format!(
            "runs with a joint acc. > {:.0} rad/s2",
            study::JOINT_ACC_ARTEFACT
        ),
        &|s| s.joint_acc_artefacts.to_string(),
    );
    row(
        &format!("runs with a CoM acc. > {:.0} m/s2", study::COM_ACC_ARTEFACT),
        &|s| s.com_acc_artefacts.to_string(),
    );
    row("runs with a range excursion (largest, deg)", &|s| {
        format!("{} ({:.1})", s.range_excursions, s.range_excess_max)
    });
    row("runs violating a contact limit", &|s| {
        s.contact_violations.to_string()
    });
    row("runs with a slack rope / a task residual", &|s| {
        format!("{} / {}", s.slack, s.task_residual)
    });
    row("largest joint torque N.m: median / 90 / 99 % / max", &|s| {
        q(s.torque, 0)
    });
    row("largest per-foot force N", &|s| q(s.foot, 0));
    row("largest CoM acc. m/s2", &|s| q(s.com, 2));
    row("largest joint acc. rad/s2", &|s| q(s.joint_acc, 0));
    row("initialisation s: median / max", &|s| {
        format!("{:.2} / {:.2}", s.init[0], s.init[1])
    });
}

/// A comma-separated list of numbers given to `flag`.
fn numbers(flag: &str, list: &str) -> Result<Vec<f64>, String> {
    list.split(',')
        .map(|v| {
            v.trim()
                .parse::<f64>()
                .map_err(|_| format!("{flag}: '{v}' is not a number"))
        })
        .collect()
}

fn load_params(file: Option<String>) -> Result<Params, String> {
    match file {
        Some(f) => {
            let text = std::fs::read_to_string(&f).map_err(|e| format!("{f}: {e}"))?;
            serde_json::from_str(&text).map_err(|e| format!("{f}: {e}"))
        }
        None => Ok(Params::default()),
    }
}

fn biomod(mut a: Args) -> Result<(), String> {
    let output = a.take("--output")?;
    let mut p = load_params(a.take("--params")?)?;
    for s in a.take_all("--set")? {
        apply_set(&mut p, &s)?;
    }
    a.finish()?;
    let model = Model::new(&p).map_err(|e| e.to_string())?;
    let mut w = open(&output)?;
    w.write_all(kayak_ergometer::multibody::biomod::to_biomod(&model, &p).as_bytes())
        .and_then(|_| w.flush())
        .map_err(io_error)
}

fn crba(mut a: Args) -> Result<(), String> {
    let qs = a.take("--q")?;
    let p = load_params(a.take("--params")?)?;
    a.finish()?;
    let Some(qs) = qs else {
        // the default pose: the default motion at t = 0 (q26 = 0)
        let (model, mut ik, cycle) = motion_solver(&p)?;
        ik.set_reference(cycle.as_ref().map(|c| c.reference(0.0, 1.0)));
        let k = ik
            .solve(&model, &fourier(&p.task, 0.0))
            .map_err(|e| e.to_string())?;
        return print_crba(&model, &k.q);
    };
    let vals = numbers("--q", &qs)?;
    if vals.len() != kayak_ergometer::multibody::model::NQ {
        return Err(format!(
            "--q needs {} values, got {}",
            kayak_ergometer::multibody::model::NQ,
            vals.len()
        ));
    }
    let model = Model::new(&p).map_err(|e| e.to_string())?;
    let q = kayak_ergometer::multibody::VecQ::from_column_slice(&vals);
    print_crba(&model, &q)
}

/// `kayak csv`: the CSV of a header line and little-endian f64 rows from standard input.
fn csv(mut a: Args) -> Result<(), String> {
    let output = a.take("--output")?;
    a.finish()?;
    let mut input = Vec::new();
    std::io::Read::read_to_end(&mut std::io::stdin().lock(), &mut input).map_err(io_error)?;
    let Some(end) = input.iter().position(|&b| b == b'\n') else {
        return Err("csv: standard input has no header line".into());
    };
    let header = std::str::from_utf8(&input[..end]).map_err(|e| format!("csv: header: {e}"))?;
    let columns = header.split(',').count();
    let body = &input[end + 1..];
    if body.len() % (8 * columns) != 0 {
        return Err(format!(
            "csv: {} bytes of values are not whole rows of {columns} f64",
            body.len()
        ));
    }
    let mut w = open(&output)?;
    writeln!(w, "{header}").map_err(io_error)?;
    let mut line = String::new();
    for row in body.chunks_exact(8 * columns) {
        line.clear();
        for (j, v) in row.chunks_exact(8).enumerate() {
            if j > 0 {
                line.push(',');
            }
            let v = f64::from_le_bytes(v.try_into().expect("8 bytes"));
            let _ = write!(line, "{v}");
        }
        writeln!(w, "{line}").map_err(io_error)?;
    }
    w.flush().map_err(io_error)
}

/// Prints the mass matrix at `q` as JSON.
fn print_crba(model: &Model, q: &kayak_ergometer::multibody::VecQ) -> Result<(), String> {
    let mut data = kayak_ergometer::multibody::Data::new();
    kayak_ergometer::multibody::crba::crba(model, &mut data, q);
    let rows: Vec<Vec<f64>> = (0..q.len())
        .map(|i| (0..q.len()).map(|j| data.mass[(i, j)]).collect())
        .collect();
    let total: f64 = model.paddler_mass + model.trolley_mass;
    let mut out = std::io::stdout().lock();
    writeln!(
        out,
        "{}",
        serde_json::json!({"mass_matrix": rows, "total_mass": total})
    )
    .and_then(|_| out.flush())
    .map_err(io_error)
}

fn main() -> ExitCode {
    let mut argv: Vec<String> = std::env::args().skip(1).collect();
    if argv.is_empty() || argv[0] == "--help" || argv[0] == "-h" {
        println!("{}", usage());
        return ExitCode::SUCCESS;
    }
    let cmd = argv.remove(0);
    let args = Args { rest: argv };
    let r = match cmd.as_str() {
        "kinematics" => kinematics(args),
        "simulate" => simulate(args),
        "plausibility" => plausibility(args),
        "study" => study(args),
        "continuity" => continuity(args),
        "biomod" => biomod(args),
        "crba" => crba(args),
        "csv" => csv(args),
        other => Err(format!("unknown command '{other}'\n{}", usage())),
    };
    match r {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("kayak: {e}");
            ExitCode::FAILURE
        }
    }
}
