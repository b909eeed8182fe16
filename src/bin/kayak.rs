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
//!                [--set NAME=VALUE ...]
//!     every FMU output at every communication point (columns named as the FMU variables)
//! ```

use std::fs::File;
use std::io::{BufWriter, Write};
use std::process::ExitCode;

use kayak_ergometer::ik::IkSolver;
use kayak_ergometer::model::Model;
use kayak_ergometer::params::{Params, JOINT_NAMES};
use kayak_ergometer::simulation::Simulation;
use kayak_ergometer::tasks::fourier;
use kayak_ergometer::variables;

fn usage() -> &'static str {
    "usage:\n  kayak kinematics [--cycles N] [--samples-per-cycle N] [--output FILE]\n  \
     kayak biomod [--output FILE] [--params FILE.json] [--set NAME=VALUE ...]\n  \
     kayak crba [--q V0,...,V22] [--params FILE.json]\n  \
     kayak simulate [--duration S] [--step S] [--output FILE] [--params FILE.json] \
     [--set NAME=VALUE ...]"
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
    a.finish()?;
    if !(duration > 0.0 && step > 0.0) {
        return Err("--duration and --step must be > 0".into());
    }
    let mut p = load_params(params_file)?;
    for s in &sets {
        apply_set(&mut p, s)?;
    }
    let mut sim = Simulation::new(p, 0.0, None).map_err(|e| e.to_string())?;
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
