//! Native command-line runs of the model (no FMI involved).
//!
//! ```text
//! kayak biomod [--output FILE] [--params FILE.json] [--set NAME=VALUE ...]
//!     the model in biorbd's .bioMod format (DoFs: q26, q1..q22)
//! kayak crba [--q V0,V1,...,V22] [--params FILE.json]
//!     the joint-space mass matrix at that configuration (23 values: q26, q1..q22; default:
//!     the default motion's pose at t = 0), as JSON
//! kayak kinematics [--cycles N] [--samples-per-cycle N] [--output FILE]
//!     q, q̇, q̈ of the default motion (time, then q1..q22 angles, velocities, accelerations)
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
//! kayak study [--variations N] [--seed S] [--duration S] [--perturbation F] [--threads N]
//!             [--csv FILE]
//!     the robustness study: seeded task variations and athletes, the default configuration
//!     against the paper's, counted side by side (a Markdown table)
//! ```

// Index loops over joints and coefficients read as the tables they print.
#![allow(clippy::needless_range_loop)]

use std::fmt::Write as _;
use std::fs::File;
use std::io::{BufWriter, Write};
use std::process::ExitCode;

use kayak_ergometer::ik::IkSolver;
use kayak_ergometer::model::Model;
use kayak_ergometer::params::{Params, TaskSource, JOINT_NAMES, N_PADDLER, TASK_NAMES};
use kayak_ergometer::plausibility::Figures;
use kayak_ergometer::simulation::{Simulation, TaskInputs};
use kayak_ergometer::tasks::fourier;
use kayak_ergometer::variables;

fn usage() -> &'static str {
    "usage:\n  kayak kinematics [--cycles N] [--samples-per-cycle N] [--output FILE]\n  \
     kayak biomod [--output FILE] [--params FILE.json] [--set NAME=VALUE ...]\n  \
     kayak crba [--q V0,...,V22] [--params FILE.json]\n  \
     kayak simulate [--duration S] [--step S] [--output FILE] [--params FILE.json] \
     [--set NAME=VALUE ...] [--paper] [--inputs FILE.csv]"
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
    let model = Model::new(&p).map_err(|e| e.to_string())?;
    let mut ik = IkSolver::new(&model, &p.ik, p.geometry.paddle_length);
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

/// SplitMix64: a small, seedable generator for the robustness study (reproducible runs).
struct SplitMix(u64);

impl SplitMix {
    fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// Uniform in [lo, hi).
    fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * ((self.next_u64() >> 11) as f64 / (1u64 << 53) as f64)
    }
}

/// One variation of the robustness study: tasks perturbed and an athlete drawn.
fn study_variation(base: &Params, rng: &mut SplitMix, perturbation: f64) -> Params {
    let mut p = *base;
    for (i, c) in base.task.coefficients.iter().enumerate() {
        // amplitude of the signal: the largest deviation from its mean, |c2,c3| + |c4,c5|
        let amp = c[1].hypot(c[2]) + c[3].hypot(c[4]);
        for k in 0..5 {
            p.task.coefficients[i][k] = c[k] + rng.uniform(-perturbation, perturbation) * amp;
        }
    }
    let stature = rng.uniform(1.62, 1.95);
    let female = rng.uniform(0.0, 1.0) < 0.5;
    let bmi = rng.uniform(21.0, 25.0);
    p.athlete.stature = stature;
    p.athlete.female = female;
    p.athlete.mass = bmi * stature * stature;
    p
}

/// Counts of the robustness study for one configuration.
#[derive(Default, Clone, Copy)]
struct StudyCounts {
    runs: usize,
    failed: usize,
    folds: usize,
    jumps: usize,
    range: usize,
    missed: usize,
    infeasible: usize,
}

/// The robustness study (`scripts/robustness-study`): seeded task variations and athletes,
/// run with the default configuration and with the paper's, counted side by side.
fn study(mut a: Args) -> Result<(), String> {
    let n = a.number("--variations", 200.0)? as usize;
    let seed = a.number("--seed", 1.0)? as u64;
    let duration = a.number("--duration", 6.0)?;
    let perturbation = a.number("--perturbation", 0.2)?;
    let threads = a.number("--threads", 2.0)?.max(1.0) as usize;
    let csv = a.take("--csv")?;
    a.finish()?;
    let base = Params::default();
    let mut rng = SplitMix(seed);
    let variations: Vec<Params> = (0..n)
        .map(|_| study_variation(&base, &mut rng, perturbation))
        .collect();
    type Config = (&'static str, fn(Params) -> Params);
    let configs: [Config; 2] = [("default", |p| p), ("paper", |p: Params| p.paper())];
    // (variation, config) → figures or error, in parallel over `threads`
    let jobs: Vec<(usize, usize)> = (0..n).flat_map(|v| [(v, 0), (v, 1)]).collect();
    let results = std::sync::Mutex::new(vec![None; jobs.len()]);
    let next = std::sync::atomic::AtomicUsize::new(0);
    std::thread::scope(|s| {
        for _ in 0..threads {
            s.spawn(|| loop {
                let i = next.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                if i >= jobs.len() {
                    break;
                }
                let (v, c) = jobs[i];
                let p = configs[c].1(variations[v]);
                let r = run_figures(p, duration, 1e-3);
                results.lock().unwrap()[i] = Some((p, r));
            });
        }
    });
    let results = results.into_inner().unwrap();
    let mut counts = [StudyCounts::default(); 2];
    let mut rows = String::from(
        "variation,config,stature,female,mass,failed,fold,jumps,range_excess_deg,missed,infeasible,com_lateral,com_total,foot_max,seat_fz_min,torque_max,positive_work\n",
    );
    for (i, &(v, c)) in jobs.iter().enumerate() {
        let (p, r) = results[i].as_ref().expect("every job ran");
        let k = &mut counts[c];
        k.runs += 1;
        let a = &p.athlete;
        match r {
            Err(e) => {
                k.failed += 1;
                let _ = writeln!(
                    rows,
                    "{v},{},{:.4},{},{:.2},\"{}\",,,,,,,,,,,",
                    configs[c].0,
                    a.stature,
                    a.female,
                    a.mass,
                    e.replace('"', "'")
                );
            }
            Ok(f) => {
                let fold = f.folded();
                let jumped = f.ik_jumps > 0;
                let excess = f.range_excursions(p).map(|(_, e)| e).fold(0.0, f64::max);
                let missed = f.missed_targets();
                // both distributions judged against the same contact constraints
                let infeasible = f.infeasible_samples > 0;
                k.folds += usize::from(fold);
                k.jumps += usize::from(jumped);
                k.range += usize::from(excess > 0.0);
                k.missed += usize::from(!missed.is_empty());
                k.infeasible += usize::from(infeasible);
                let _ = writeln!(
                    rows,
                    "{v},{},{:.4},{},{:.2},,{},{},{:.2},\"{}\",{},{:.3},{:.3},{:.1},{:.1},{:.1},{:.1}",
                    configs[c].0,
                    a.stature,
                    a.female,
                    a.mass,
                    fold,
                    f.ik_jumps,
                    excess.to_degrees(),
                    missed.join("; "),
                    infeasible,
                    f.com_acc_lateral,
                    f.com_acc_total,
                    f.largest_foot_force(),
                    f.seat_fz_min,
                    f.largest_torque().0,
                    f.positive_work_per_cycle().0
                );
            }
        }
    }
    if let Some(path) = csv {
        std::fs::write(&path, rows).map_err(|e| format!("{path}: {e}"))?;
    }
    println!(
        "Robustness study: {n} variations (seed {seed}), every Fourier coefficient perturbed by up to \
         ±{:.0} % of its signal's amplitude, athletes 1.62-1.95 m, female or male, BMI 21-25; \
         {duration} s runs, figures over the last whole cycles.\n",
        100.0 * perturbation
    );
    println!("| count (runs with …) | new default | paper's configuration |");
    println!("|---|---|---|");
    let line = |label: &str, f: fn(&StudyCounts) -> usize| {
        println!("| {label} | {} | {} |", f(&counts[0]), f(&counts[1]));
    };
    line("runs", |k| k.runs);
    line("failed runs (error)", |k| k.failed);
    line("folds (conditioning < 1e-3)", |k| k.folds);
    line("IK branch jumps", |k| k.jumps);
    line("joint-range excursions", |k| k.range);
    line("plausibility targets missed", |k| k.missed);
    line(
        "contact constraints violated (unilateral seat, friction, strap)",
        |k| k.infeasible,
    );
    Ok(())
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
    w.write_all(kayak_ergometer::biomod::to_biomod(&model, &p).as_bytes())
        .and_then(|_| w.flush())
        .map_err(io_error)
}

fn crba(mut a: Args) -> Result<(), String> {
    let qs = a.take("--q")?;
    let p = load_params(a.take("--params")?)?;
    a.finish()?;
    let Some(qs) = qs else {
        // the default pose: the default motion at t = 0 (q26 = 0)
        let model = Model::new(&p).map_err(|e| e.to_string())?;
        let mut ik = IkSolver::new(&model, &p.ik, p.geometry.paddle_length);
        let k = ik
            .solve(&model, &fourier(&p.task, 0.0))
            .map_err(|e| e.to_string())?;
        return print_crba(&model, &k.q);
    };
    let vals: Vec<f64> = qs
        .split(',')
        .map(|v| {
            v.trim()
                .parse::<f64>()
                .map_err(|_| format!("--q: '{v}' is not a number"))
        })
        .collect::<Result<_, _>>()?;
    if vals.len() != kayak_ergometer::model::NQ {
        return Err(format!(
            "--q needs {} values, got {}",
            kayak_ergometer::model::NQ,
            vals.len()
        ));
    }
    let model = Model::new(&p).map_err(|e| e.to_string())?;
    let q = kayak_ergometer::algorithms::VecQ::from_column_slice(&vals);
    print_crba(&model, &q)
}

/// Prints the mass matrix at `q` as JSON.
fn print_crba(model: &Model, q: &kayak_ergometer::algorithms::VecQ) -> Result<(), String> {
    let mut data = kayak_ergometer::algorithms::Data::new();
    kayak_ergometer::algorithms::crba::crba(model, &mut data, q);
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
        "biomod" => biomod(args),
        "crba" => crba(args),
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
