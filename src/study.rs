//! The robustness study (`scripts/robustness-study`, `kayak study`): seeded families of task
//! variations and athletes, each run natively with one or more configurations, with every
//! run classified and the family summarised by counts and quantiles (`docs/MODEL.md`,
//! "Robustness over the family").
//!
//! **Families**, with the same meaning of the level p (a fraction) in both:
//! - *coefficients*: every Fourier coefficient c_ij of the default tasks perturbed uniformly by
//!   up to ±p A_i, A_i = |c_i2, c_i3| + |c_i4, c_i5| the amplitude of signal i (the study of the
//!   first releases);
//! - *technique*: what a paddler varies. Each signal x_i(β) = c_i1 + a_i(β) becomes
//!   c_i1 + p u₁ A_i + (1 + p u₂) a_i(β + p u₃ π/2): its mean moved by up to ±p A_i, its
//!   amplitude scaled by up to ±p and its timing shifted by up to ±p of a quarter cycle
//!   (harmonic m of a shift δ: (c_2m, c_2m+1) rotated by mδ); and the stroke rate 92 (1 + p u₄);
//!   every u uniform in [−1, 1].
//!
//! In both, the athlete is drawn: stature uniform in 1.62–1.95 m, female or male, body-mass
//! index uniform in 21–25. p = 0 varies the athlete alone.
//!
//! **Artefacts** (a motion no paddler makes, whatever the tasks): an IK branch jump, a fold
//! (conditioning below [`crate::plausibility::FOLD_CONDITIONING`]), a joint acceleration above
//! [`JOINT_ACC_ARTEFACT`] or a CoM acceleration (relative to T) above [`COM_ACC_ARTEFACT`].
//! A run that misses a plausibility target is explained by its artefacts, if it has any, and
//! otherwise by the demand of its tasks: which target, by how much, at which joint or contact
//! limit.

use crate::inverse_kinematics::tasks::fourier;
use crate::params::{Params, TaskParams, TaskSource, JOINT_NAMES};
use crate::plausibility::{Figures, CONTACT_LIMITS, TARGET_TORQUE};
use crate::simulation::Simulation;
use crate::simulation::TaskInputs;

/// Joint acceleration above which a run has an artefact [rad/s²] (the bound of
/// `diagnostics.ikArtefacts`).
pub use crate::inverse_kinematics::paddler::JOINT_ACC_ARTEFACT;
/// CoM acceleration relative to T above which a run has an artefact [m/s²]: 2.5 times the
/// plausibility target of a seated paddler (6 m/s²).
pub const COM_ACC_ARTEFACT: f64 = 15.0;
/// Task residual above which a run gets a warning [m]: a task the IK could not reach to a
/// micrometre (the default run's largest residual is about 5e-16 m).
pub const TASK_RESIDUAL_WARNING: f64 = 1e-6;

/// A family of variations.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Family {
    /// Every Fourier coefficient perturbed.
    Coefficients,
    /// Each signal's mean, amplitude and timing, and the stroke rate.
    Technique,
}

impl Family {
    /// The family's name on the command line and in the CSV.
    pub fn name(self) -> &'static str {
        match self {
            Family::Coefficients => "coefficients",
            Family::Technique => "technique",
        }
    }
    /// The family of a name.
    pub fn from_name(s: &str) -> Option<Self> {
        match s {
            "coefficients" => Some(Family::Coefficients),
            "technique" => Some(Family::Technique),
            _ => None,
        }
    }
}

/// SplitMix64: a small, seedable generator (reproducible families).
#[derive(Debug, Clone)]
pub struct SplitMix(pub u64);

impl SplitMix {
    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// Uniform in [lo, hi).
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * ((self.next_u64() >> 11) as f64 / (1u64 << 53) as f64)
    }
}

/// Amplitude A of a task signal's first two harmonics, |c2, c3| + |c4, c5| (the largest
/// deviation from its mean they can make).
pub fn amplitude(c: &[f64; 5]) -> f64 {
    c[1].hypot(c[2]) + c[3].hypot(c[4])
}

/// One variation of `family` at level `p` from `base` (its tasks and athlete replaced).
pub fn variation(base: &Params, family: Family, rng: &mut SplitMix, p: f64) -> Params {
    let mut v = *base;
    match family {
        Family::Coefficients => {
            for (i, c) in base.task.coefficients.iter().enumerate() {
                let amp = amplitude(c);
                for k in 0..5 {
                    v.task.coefficients[i][k] = c[k] + rng.uniform(-p, p) * amp;
                }
            }
        }
        Family::Technique => {
            for (i, c) in base.task.coefficients.iter().enumerate() {
                let amp = amplitude(c);
                let mean = rng.uniform(-p, p) * amp;
                let scale = 1.0 + rng.uniform(-p, p);
                let shift = rng.uniform(-p, p) * 0.5 * std::f64::consts::PI;
                let out = &mut v.task.coefficients[i];
                out[0] = c[0] + mean;
                for m in 1..=2 {
                    let (a, b) = (c[2 * m - 1], c[2 * m]);
                    let (s, co) = (m as f64 * shift).sin_cos();
                    out[2 * m - 1] = scale * (a * co + b * s);
                    out[2 * m] = scale * (b * co - a * s);
                }
            }
            v.task.stroke_rate = base.task.stroke_rate * (1.0 + rng.uniform(-p, p));
        }
    }
    let stature = rng.uniform(1.62, 1.95);
    let female = rng.uniform(0.0, 1.0) < 0.5;
    let bmi = rng.uniform(21.0, 25.0);
    v.athlete.stature = stature;
    v.athlete.female = female;
    v.athlete.mass = bmi * stature * stature;
    v
}

/// The seeded family: `n` variations of `family` at level `p` (the same seed gives the same
/// athletes at every p).
pub fn family(base: &Params, family: Family, n: usize, seed: u64, p: f64) -> Vec<Params> {
    let mut rng = SplitMix(seed);
    (0..n)
        .map(|_| variation(base, family, &mut rng, p))
        .collect()
}

/// How the redundancy of a run was resolved.
#[derive(Debug, Clone, PartialEq)]
pub enum Resolved {
    /// Over the whole cycle.
    WholeCycle,
    /// Instant by instant (selected).
    Pointwise,
    /// Instant by instant, after the whole-cycle resolution failed (why).
    Fallback(String),
}

impl std::fmt::Display for Resolved {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Resolved::WholeCycle => write!(f, "whole cycle"),
            Resolved::Pointwise => write!(f, "pointwise"),
            Resolved::Fallback(why) => write!(f, "pointwise fallback: {why}"),
        }
    }
}

/// One run of the study, classified.
#[derive(Debug, Clone)]
pub struct Run {
    /// The parameters.
    pub params: Params,
    /// The run's figures (`None`: it failed, with `error`).
    pub figures: Option<Figures>,
    /// Why the run failed.
    pub error: Option<String>,
    /// How the redundancy was resolved.
    pub resolved: Resolved,
    /// The artefacts found (empty: none).
    pub artefacts: Vec<String>,
    /// The joints outside their ranges, with the excess [rad].
    pub range_excursions: Vec<(usize, f64)>,
    /// The missed plausibility targets, each with its reason.
    pub missed: Vec<String>,
    /// The contact limits violated beyond 1e-6 N, with the largest excess [N].
    pub contact_violations: Vec<(&'static str, f64)>,
    /// Wall time of the initialisation (the simulation's construction, the whole-cycle
    /// resolution and the motion cache included) [s].
    pub init_seconds: f64,
    /// Homotopy steps of the whole-cycle resolution at which the followed branch ended (the
    /// motion is then not the continuation of the default technique; logged).
    pub branch_changes: usize,
}

impl Run {
    /// `ok`, `warning` (something to look at: see [`Run::reasons`]) or `failed` (the
    /// simulation refused the parameters or stopped with an error).
    pub fn status(&self) -> &'static str {
        if self.figures.is_none() {
            "failed"
        } else if self.reasons().is_empty() {
            "ok"
        } else {
            "warning"
        }
    }

    /// Why a run that completed is a `warning`, one short label each, in a fixed order:
    /// `slack rope`, `IK jump`, `fold`, `artefact` (a joint or CoM acceleration no paddler
    /// makes), `missed plausibility target`, `contact violation`, `task residual`, `range
    /// excursion`, `whole-cycle fallback`. Empty for an `ok` run and for a failed one.
    pub fn reasons(&self) -> Vec<&'static str> {
        let Some(f) = &self.figures else {
            return Vec::new();
        };
        let mut r = Vec::new();
        if f.slack_samples > 0 {
            r.push("slack rope");
        }
        if f.ik_jumps > 0 {
            r.push("IK jump");
        }
        if f.folded() {
            r.push("fold");
        }
        if self.artefacts.len() > usize::from(f.ik_jumps > 0) + usize::from(f.folded()) {
            r.push("artefact");
        }
        if !self.missed.is_empty() {
            r.push("missed plausibility target");
        }
        if !self.contact_violations.is_empty() {
            r.push("contact violation");
        }
        if f.task_residual_max > TASK_RESIDUAL_WARNING {
            r.push("task residual");
        }
        if !self.range_excursions.is_empty() {
            r.push("range excursion");
        }
        if matches!(self.resolved, Resolved::Fallback(_)) {
            r.push("whole-cycle fallback");
        }
        r
    }

    /// Whether every plausibility target is met (the joint ranges are counted apart).
    pub fn plausible(&self) -> bool {
        self.figures.is_some() && self.missed.is_empty()
    }
}

/// Runs `params` natively for `duration` [s] at communication step `step` [s] and classifies
/// the run.
pub fn run(params: Params, duration: f64, step: f64) -> Run {
    run_fed(params, None, duration, step)
}

/// As [`run`], with the External source fed the Fourier tasks `fed` through its inputs at
/// every communication point (values and exact first and second derivatives, as a master
/// that sets input derivatives does); `params.task` is then the reference technique.
pub fn run_external(params: Params, fed: &TaskParams, duration: f64, step: f64) -> Run {
    let mut p = params;
    p.task.source = TaskSource::External;
    run_fed(p, Some(fed), duration, step)
}

fn inputs_of(fed: &TaskParams, t: f64) -> TaskInputs {
    TaskInputs::with_derivatives(&fourier(fed, t))
}

fn run_fed(params: Params, fed: Option<&TaskParams>, duration: f64, step: f64) -> Run {
    let mut out = Run {
        params,
        figures: None,
        error: None,
        resolved: Resolved::Pointwise,
        artefacts: Vec::new(),
        range_excursions: Vec::new(),
        missed: Vec::new(),
        contact_violations: Vec::new(),
        init_seconds: 0.0,
        branch_changes: 0,
    };
    let clock = std::time::Instant::now();
    let first = fed.map(|f| inputs_of(f, 0.0));
    let built = Simulation::new(params, 0.0, first.as_ref());
    out.init_seconds = clock.elapsed().as_secs_f64();
    let mut sim = match built {
        Ok(s) => s,
        Err(e) => {
            out.error = Some(e.to_string());
            return out;
        }
    };
    out.resolved = if let Some(f) = sim.cycle_failure() {
        Resolved::Fallback(f.to_string())
    } else if let Some(c) = sim.whole_cycle() {
        out.branch_changes = c.stats().branch_changes;
        Resolved::WholeCycle
    } else {
        Resolved::Pointwise
    };
    let mut fig = Figures::new(&params, duration);
    fig.add(sim.outputs());
    let n = (duration / step).round() as usize;
    for i in 1..=n {
        let h = i as f64 * step - sim.time();
        if let Some(f) = fed {
            if let Err(e) = sim.set_inputs(&inputs_of(f, sim.time())) {
                out.error = Some(e.to_string());
                return out;
            }
        }
        if let Err(e) = sim.step(h) {
            out.error = Some(e.to_string());
            return out;
        }
        fig.add(sim.outputs());
    }
    classify(&mut out, fig);
    out
}

fn classify(run: &mut Run, f: Figures) {
    let p = &run.params;
    if f.ik_jumps > 0 {
        run.artefacts
            .push(format!("{} IK branch jumps", f.ik_jumps));
    }
    if f.folded() {
        run.artefacts
            .push(format!("fold (conditioning {:.2e})", f.ik_conditioning_min));
    }
    let (acc, j) = f
        .joint_acc
        .iter()
        .enumerate()
        .map(|(j, &a)| (a, j))
        .fold((0.0, 0), |m, x| if x.0 > m.0 { x } else { m });
    if acc > JOINT_ACC_ARTEFACT {
        run.artefacts.push(format!(
            "joint acceleration {acc:.0} rad/s2 at {}",
            JOINT_NAMES[j]
        ));
    }
    if f.com_acc_total > COM_ACC_ARTEFACT {
        run.artefacts
            .push(format!("CoM acceleration {:.1} m/s2", f.com_acc_total));
    }
    run.range_excursions = f.range_excursions(p).collect();
    for (k, &e) in f.contact_excess.iter().enumerate() {
        if e > 1e-6 {
            run.contact_violations.push((CONTACT_LIMITS[k], e));
        }
    }
    let cause = if run.artefacts.is_empty() {
        "demand".to_string()
    } else {
        format!("artefact: {}", run.artefacts.join(", "))
    };
    let contacts = if run.contact_violations.is_empty() {
        String::new()
    } else {
        let names: Vec<String> = run
            .contact_violations
            .iter()
            .map(|(n, e)| format!("{n} +{e:.0} N"))
            .collect();
        format!("; contact limits exceeded: {}", names.join(", "))
    };
    for target in f.missed_targets() {
        let detail = match target {
            "joint torque" => {
                let (t, j) = f.largest_torque();
                format!(
                    "{:.0} N.m at {} (limit {TARGET_TORQUE:.0})",
                    t,
                    JOINT_NAMES[j + 1]
                )
            }
            "lateral CoM acceleration" => format!("{:.2} m/s2", f.com_acc_lateral),
            "CoM acceleration" => format!("{:.2} m/s2", f.com_acc_total),
            "per-foot force" => {
                let axis = (0..3)
                    .max_by(|&a, &b| {
                        let m = |k: usize| f.foot_force[k][0].abs().max(f.foot_force[k][1].abs());
                        m(a).total_cmp(&m(b))
                    })
                    .unwrap_or(0);
                format!(
                    "{:.0} N along {}{contacts}",
                    f.largest_foot_force(),
                    ["x", "y", "z"][axis]
                )
            }
            "seat vertical force" => format!("{:.0} N{contacts}", f.seat_fz_min),
            _ => String::new(),
        };
        run.missed.push(format!("{target} {detail} ({cause})"));
    }
    run.figures = Some(f);
}

/// The q-th quantile (0..1) of `v` by linear interpolation between order statistics (NaN
/// for an empty set).
pub fn quantile(v: &[f64], q: f64) -> f64 {
    if v.is_empty() {
        return f64::NAN;
    }
    let mut s: Vec<f64> = v.to_vec();
    s.sort_by(f64::total_cmp);
    let x = q.clamp(0.0, 1.0) * (s.len() - 1) as f64;
    let (i, frac) = (x.floor() as usize, x - x.floor());
    if i + 1 < s.len() {
        s[i] + frac * (s[i + 1] - s[i])
    } else {
        s[i]
    }
}

/// The summary of a set of runs.
#[derive(Debug, Clone, Default)]
pub struct Summary {
    /// Runs.
    pub runs: usize,
    /// Runs with status `ok`.
    pub ok: usize,
    /// Runs with status `warning`.
    pub warning: usize,
    /// Failed runs.
    pub failed: usize,
    /// Runs with a slack rope.
    pub slack: usize,
    /// Runs with a task residual above [`TASK_RESIDUAL_WARNING`].
    pub task_residual: usize,
    /// Runs that meet every plausibility target.
    pub plausible: usize,
    /// Runs whose whole-cycle resolution fell back to the pointwise criterion.
    pub fallbacks: usize,
    /// Runs whose whole-cycle homotopy changed branch.
    pub branch_changes: usize,
    /// Runs with an IK branch jump.
    pub jumps: usize,
    /// Runs with a fold.
    pub folds: usize,
    /// Runs with a joint acceleration above [`JOINT_ACC_ARTEFACT`].
    pub joint_acc_artefacts: usize,
    /// Runs with a CoM acceleration above [`COM_ACC_ARTEFACT`].
    pub com_acc_artefacts: usize,
    /// Runs with a joint outside its range.
    pub range_excursions: usize,
    /// Largest range excess over the runs [deg].
    pub range_excess_max: f64,
    /// Runs that violate a contact limit.
    pub contact_violations: usize,
    /// Quantiles (median, 90th, 99th, max) of the largest joint torque [N·m].
    pub torque: [f64; 4],
    /// Quantiles of the largest per-foot force component [N].
    pub foot: [f64; 4],
    /// Quantiles of the largest CoM acceleration relative to T [m/s²].
    pub com: [f64; 4],
    /// Quantiles of the largest joint acceleration [rad/s²].
    pub joint_acc: [f64; 4],
    /// Median and largest initialisation time [s].
    pub init: [f64; 2],
}

/// Counts and quantiles of `runs`.
pub fn summarise(runs: &[Run]) -> Summary {
    let mut s = Summary {
        runs: runs.len(),
        ..Default::default()
    };
    let (mut torque, mut foot, mut com, mut acc) = (vec![], vec![], vec![], vec![]);
    let init: Vec<f64> = runs.iter().map(|r| r.init_seconds).collect();
    s.init = [quantile(&init, 0.5), quantile(&init, 1.0)];
    for r in runs {
        let Some(f) = &r.figures else {
            s.failed += 1;
            continue;
        };
        let reasons = r.reasons();
        if reasons.is_empty() {
            s.ok += 1;
        } else {
            s.warning += 1;
        }
        s.slack += usize::from(reasons.contains(&"slack rope"));
        s.task_residual += usize::from(reasons.contains(&"task residual"));
        s.plausible += usize::from(r.plausible());
        s.fallbacks += usize::from(matches!(r.resolved, Resolved::Fallback(_)));
        s.branch_changes += usize::from(r.branch_changes > 0);
        s.jumps += usize::from(f.ik_jumps > 0);
        s.folds += usize::from(f.folded());
        s.joint_acc_artefacts += usize::from(f.joint_acc_max > JOINT_ACC_ARTEFACT);
        s.com_acc_artefacts += usize::from(f.com_acc_total > COM_ACC_ARTEFACT);
        s.range_excursions += usize::from(!r.range_excursions.is_empty());
        for &(_, e) in &r.range_excursions {
            s.range_excess_max = s.range_excess_max.max(e.to_degrees());
        }
        s.contact_violations += usize::from(!r.contact_violations.is_empty());
        torque.push(f.largest_torque().0);
        foot.push(f.largest_foot_force());
        com.push(f.com_acc_total);
        acc.push(f.joint_acc_max);
    }
    let q = |v: &[f64]| [0.5, 0.9, 0.99, 1.0].map(|x| quantile(v, x));
    s.torque = q(&torque);
    s.foot = q(&foot);
    s.com = q(&com);
    s.joint_acc = q(&acc);
    s
}

/// Header of the per-run CSV.
pub const CSV_HEADER: &str = "family,p,variation,config,status,reasons,stature,female,mass,stroke_rate,init_seconds,resolution,branch_changes,jumps,fold,joint_acc_max,com_lateral,com_total,foot_max,seat_fz_min,torque_max,torque_joint,positive_work,range_excess_deg,contact_limits,artefacts,missed,slack_samples,task_residual_max";

/// One CSV row of a run.
pub fn csv_row(family: Family, p: f64, variation: usize, config: &str, r: &Run) -> String {
    let a = &r.params.athlete;
    let quote = |s: &str| format!("\"{}\"", s.replace('"', "'"));
    let head = format!(
        "{},{p},{variation},{config},{},{},{:.4},{},{:.2},{:.2},{:.3},{},{}",
        family.name(),
        r.status(),
        quote(&r.reasons().join("; ")),
        a.stature,
        a.female,
        a.mass,
        r.params.task.stroke_rate,
        r.init_seconds,
        quote(&r.resolved.to_string()),
        r.branch_changes,
    );
    let Some(f) = &r.figures else {
        return format!(
            "{head},,,,,,,,,,,,,,{},,",
            quote(r.error.as_deref().unwrap_or(""))
        );
    };
    let (t, tj) = f.largest_torque();
    let ranges: Vec<String> = r
        .range_excursions
        .iter()
        .map(|&(j, e)| format!("{} {:.2}", JOINT_NAMES[j], e.to_degrees()))
        .collect();
    let contacts: Vec<String> = r
        .contact_violations
        .iter()
        .map(|(n, e)| format!("{n} {e:.1} N"))
        .collect();
    format!(
        "{head},{},{},{:.1},{:.3},{:.3},{:.1},{:.1},{:.1},{},{:.1},{},{},{},{},{},{:.3e}",
        f.ik_jumps,
        f.folded(),
        f.joint_acc_max,
        f.com_acc_lateral,
        f.com_acc_total,
        f.largest_foot_force(),
        f.seat_fz_min,
        t,
        JOINT_NAMES[tj + 1],
        f.positive_work_per_cycle().0,
        quote(&ranges.join("; ")),
        quote(&contacts.join("; ")),
        quote(&r.artefacts.join("; ")),
        quote(&r.missed.join("; ")),
        f.slack_samples,
        f.task_residual_max,
    )
}

/// The continuity sweep: the amplitude of task signal `task` (its c2…c5) scaled by 1 + x
/// for `steps` values of x evenly from −`range` to `range`, every other parameter as in
/// `base`; each run classified.
pub fn amplitude_sweep(
    base: &Params,
    task: usize,
    range: f64,
    steps: usize,
    duration: f64,
) -> Vec<(f64, Run)> {
    (0..steps)
        .map(|i| {
            let x = if steps > 1 {
                -range + 2.0 * range * i as f64 / (steps - 1) as f64
            } else {
                0.0
            };
            let mut p = *base;
            for c in p.task.coefficients[task][1..].iter_mut() {
                *c *= 1.0 + x;
            }
            (x, run(p, duration, 1e-3))
        })
        .collect()
}

/// The largest relative change of `f` between neighbouring runs of a sweep (relative to the
/// larger of the two).
pub fn largest_neighbour_change(sweep: &[(f64, Run)], f: impl Fn(&Figures) -> f64) -> f64 {
    sweep
        .windows(2)
        .filter_map(|w| {
            let (a, b) = (w[0].1.figures.as_ref()?, w[1].1.figures.as_ref()?);
            let (x, y) = (f(a), f(b));
            Some((x - y).abs() / x.abs().max(y.abs()).max(1e-12))
        })
        .fold(0.0, f64::max)
}
