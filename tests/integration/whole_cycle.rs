//! The whole-cycle resolution of the redundancy (`docs/MODEL.md`, "Whole-cycle resolution"):
//! its solution is stationary and a minimum, its homotopy reaches the same solution from two
//! starts, the IK that follows it keeps every identity of the pointwise IK (residual, exact
//! rates against differences, J q̈ + J̇ q̇ = ẍ), the motion cache reproduces it, periodic tasks
//! give a periodic motion over a family, the default athlete does not change with the task
//! scaling, and a small seeded family and the stature extremes stay free of artefacts.

use kayak_ergometer::inverse_kinematics::motion_cache::MotionCache;
use kayak_ergometer::inverse_kinematics::paddler::TaskProvider;
use kayak_ergometer::inverse_kinematics::solver::{IkSolver, UPPER};
use kayak_ergometer::inverse_kinematics::tasks::{cycle_frequency, follow_athlete, fourier};
use kayak_ergometer::inverse_kinematics::whole_cycle::{WholeCycle, GRADIENT_TOL, N_CYCLE};
use kayak_ergometer::multibody::model::{Model, NQ};
use kayak_ergometer::params::{Params, Resolution};
use kayak_ergometer::study::{self, Family};
use kayak_ergometer::Simulation;

use crate::common::Rng;
use crate::ik::{rates_against_differences, task_identities};

/// The whole cycle of `p`'s tasks resolved from the default technique (as the simulation
/// does), with the model and a solver.
fn resolved(p: &Params) -> (Model, IkSolver, WholeCycle, TaskProvider) {
    let model = Model::new(p).unwrap();
    let mut ik = IkSolver::new(&model, &p.ik, p.geometry.paddle_length);
    let mut wc = WholeCycle::new(&p.ik);
    let target = TaskProvider::fourier(p.task);
    let start = TaskProvider::fourier(Params::default().task);
    wc.resolve(&model, &mut ik, &|b| start.phase_tasks(b).unwrap(), &|b| {
        target.phase_tasks(b).unwrap()
    })
    .unwrap();
    (model, ik, wc, target)
}

/// A variation of the technique family at level `p` (seed 11).
fn variation(p: f64, k: usize) -> Params {
    study::family(&Params::default(), Family::Technique, k + 1, 11, p)[k]
}

#[test]
fn the_solution_is_stationary_and_a_minimum() {
    for p in [Params::default(), variation(0.1, 3)] {
        let (model, mut ik, mut wc, _) = resolved(&p);
        let (phi, g, lmin) = wc.check(&model, &mut ik);
        let s = *wc.stats();
        println!(
            "objective {phi:.6}, reduced gradient {g:e}, smallest eigenvalue {lmin:.4}, {} Newton iterations, {} homotopy steps, neighbours {:.4} rad",
            s.newton_iterations, s.homotopy_steps, s.neighbour_step
        );
        assert!(g <= GRADIENT_TOL, "reduced gradient {g:e}");
        assert!(
            lmin > 1e-3,
            "a strict minimum: the exact reduced Hessian is positive definite ({lmin})"
        );
        assert!(
            s.neighbour_step < p.ik.jump_threshold,
            "no jump between neighbouring nodes: {}",
            s.neighbour_step
        );
        assert_eq!(s.branch_changes, 0);
        // every node on its task manifold
        for k in (0..N_CYCLE).step_by(17) {
            let beta = k as f64 * 2.0 * std::f64::consts::PI / N_CYCLE as f64;
            let tasks = TaskProvider::fourier(p.task).phase_tasks(beta).unwrap();
            let (f, _) = ik.upper_constraints_at(&model, wc.node(k), &tasks);
            assert!(ik.task_norm_of(&f) <= 1e-12, "node {k}: {:e}", f.amax());
        }
    }
}

#[test]
fn the_homotopy_reaches_the_same_solution_from_two_starts() {
    // the target: a variation at 10 %; the starts: the default technique, and a variation of
    // it at 5 % (another path of tasks, another start motion)
    let target = variation(0.1, 5);
    let other_start = variation(0.05, 2);
    let (model, mut ik, a, _) = resolved(&target);
    let mut b = WholeCycle::new(&target.ik);
    let (s, t) = (
        TaskProvider::fourier(other_start.task),
        TaskProvider::fourier(target.task),
    );
    b.resolve(&model, &mut ik, &|x| s.phase_tasks(x).unwrap(), &|x| {
        t.phase_tasks(x).unwrap()
    })
    .unwrap();
    // the upper body (the legs follow q1 and are solved by the IK, not here)
    let upper = |x: &WholeCycle, y: &WholeCycle| {
        (0..N_CYCLE)
            .map(|k| {
                UPPER
                    .iter()
                    .map(|&j| (x.node(k)[j] - y.node(k)[j]).abs())
                    .fold(0.0, f64::max)
            })
            .fold(0.0, f64::max)
    };
    let d = upper(&a, &b);
    println!("the two homotopies end {d:e} rad apart");
    assert!(d < 1e-7, "different solutions: {d} rad");
    // and neither is the start: the homotopy moved
    let (_, _, c, _) = resolved(&Params::default());
    let moved = upper(&a, &c);
    assert!(
        moved > 1e-3,
        "the target's solution is not the default's ({moved})"
    );
}

#[test]
fn the_reference_motion_keeps_the_identities_of_the_inverse_kinematics() {
    let p = variation(0.1, 7);
    let (model, _, wc, _) = resolved(&p);
    let omega = cycle_frequency(&p.task);
    let mut ik = IkSolver::new(&model, &p.ik, p.geometry.paddle_length);
    let mut fd = IkSolver::new(&model, &p.ik, p.geometry.paddle_length);
    let period = p.cycle_period();
    let mut worst = [0.0f64; 5];
    for s in 0..40 {
        let t = period * s as f64 / 40.0;
        ik.set_reference(Some(wc.reference(omega * t, omega)));
        let k = ik.solve(&model, &fourier(&p.task, t)).unwrap();
        assert!(k.converged && !k.jumped, "t = {t}");
        let (ev, ea) = task_identities(&model, &ik, &k);
        // the identities hold to the solve's residual times the rates (a solve stops once
        // its residual is below ik.tolerance = 1e-12, and the shaft-axis rows compare
        // directions that are aligned only to that residual): 1e-11 with the rates of 3 rad/s
        assert!(ev < 1e-11, "|J q̇ − ẋ| = {ev} at {t}");
        assert!(ea < 1e-10, "|J q̈ + J̇ q̇ − ẍ| = {ea} at {t}");
        worst[0] = worst[0].max(k.residual);
        worst[1] = worst[1].max(ev);
        worst[2] = worst[2].max(ea);
        // Richardson-extrapolated central differences of q and q̇ along the reference
        let (ev, ea) = rates_against_differences(
            |tt| {
                fd.set_reference(Some(wc.reference(omega * tt, omega)));
                fd.solve(&model, &fourier(&p.task, tt)).unwrap()
            },
            &k,
            t,
        );
        assert!(ev < 1e-6, "q̇ vs differences: {ev} at {t}");
        assert!(ea < 1e-6, "q̈ vs differences: {ea} at {t}");
        worst[3] = worst[3].max(ev);
        worst[4] = worst[4].max(ea);
    }
    assert!(worst[0] <= 1e-12, "task residual {}", worst[0]);
    println!(
        "residual {:e}, velocity identity {:e}, acceleration identity {:e}, q̇ vs FD {:e}, q̈ vs FD {:e}",
        worst[0], worst[1], worst[2], worst[3], worst[4]
    );
}

#[test]
fn the_motion_cache_reproduces_the_whole_cycle_motion() {
    let p = Params::default();
    let (model, mut ik, wc, provider) = resolved(&p);
    let mut cache = MotionCache::new();
    assert!(cache.build_periodic(&model, &mut ik, &provider, Some(&wc)));
    let omega = cycle_frequency(&p.task);
    let mut exact = IkSolver::new(&model, &p.ik, p.geometry.paddle_length);
    let mut rng = Rng::new(5);
    let (mut dq, mut dqd, mut dqdd) = (0.0f64, 0.0f64, 0.0f64);
    for _ in 0..5000 {
        let beta = rng.uniform(0.0, 2.0 * std::f64::consts::PI);
        let t = beta / omega;
        let tasks = fourier(&p.task, t);
        let (kc, _, _, warm) = cache.evaluate(&p.task, &tasks, 0.0);
        exact.set_warm_start(warm);
        exact.set_reference(Some(wc.reference(beta, omega)));
        let ke = exact.solve(&model, &tasks).unwrap();
        assert!(ke.converged && !ke.jumped);
        for j in 1..NQ {
            dq = dq.max((kc.q[j] - ke.q[j]).abs());
            dqd = dqd.max((kc.qd[j] - ke.qd[j]).abs());
            dqdd = dqdd.max((kc.qdd[j] - ke.qdd[j]).abs());
        }
        // the conditioning the cache reports is the whole-cycle problem's
        assert_eq!(kc.reduced_hessian_min, wc.stats().conditioning);
    }
    println!("cache vs exact: {dq:e} rad, {dqd:e} rad/s, {dqdd:e} rad/s2");
    // the bounds of the pointwise cache (MODEL.md section 6)
    assert!(dq <= 1e-10, "|dq| {dq:e}");
    assert!(dqd <= 1e-8, "|dqd| {dqd:e}");
    assert!(dqdd <= 1e-6, "|dqdd| {dqdd:e}");
}

#[test]
fn periodic_tasks_give_a_periodic_motion_over_a_family() {
    for k in 0..4 {
        let p = variation(0.1, k);
        let period = p.cycle_period();
        let mut sim = Simulation::new(p, 0.0, None).unwrap();
        assert!(sim.whole_cycle().is_some(), "variation {k} resolved");
        let t1 = 0.3;
        sim.step(t1).unwrap();
        let a = *sim.outputs();
        sim.step(period).unwrap();
        let b = *sim.outputs();
        let mut worst = [0.0f64; 3];
        for j in 0..22 {
            worst[0] = worst[0].max((a.joint_angle[j] - b.joint_angle[j]).abs());
            worst[1] = worst[1].max((a.joint_velocity[j] - b.joint_velocity[j]).abs());
            worst[2] = worst[2].max((a.joint_acceleration[j] - b.joint_acceleration[j]).abs());
        }
        println!("variation {k}: q, q̇, q̈ one period apart differ by {worst:?}");
        // the cache's interpolation error (rates), bounds of the cache's accuracy
        assert!(worst[0] <= 1e-10, "q {worst:?}");
        assert!(worst[1] <= 1e-8, "q̇ {worst:?}");
        assert!(worst[2] <= 1e-6, "q̈ {worst:?}");
    }
}

#[test]
fn the_default_athlete_is_bit_identical_with_and_without_the_task_scaling() {
    let run = |follow: bool| {
        let mut p = Params::default();
        p.task.follow_athlete = follow;
        let mut sim = Simulation::new(p, 0.0, None).unwrap();
        let mut out = Vec::new();
        for _ in 0..300 {
            sim.step(1e-3).unwrap();
            out.push(*sim.outputs());
        }
        out
    };
    assert!(
        run(true) == run(false),
        "the reference athlete's tasks are unchanged"
    );
}

#[test]
fn the_tasks_follow_the_athlete_by_the_arm_length() {
    let mut p = Params::default();
    p.athlete.stature = 1.62;
    p.athlete.female = true;
    let r = kayak_ergometer::multibody::anthropometry::arm_ratio(&p.athlete);
    assert!(r < 0.93 && r > 0.8, "arm ratio {r}");
    let mapped = follow_athlete(&p.task, r);
    for (i, (a, b)) in mapped
        .coefficients
        .iter()
        .zip(&p.task.coefficients)
        .enumerate()
    {
        let c1 = if i < 3 { b[0] * r } else { b[0] };
        assert_eq!(
            a[0], c1,
            "task {i}: the mean paddle position scales, nothing else"
        );
        assert_eq!(a[1..], b[1..]);
    }
    // the simulation's tasks are the mapped ones
    let sim = Simulation::new(p, 0.0, None).unwrap();
    let px = sim.outputs().tip_position;
    let mut q = p;
    q.task.follow_athlete = false;
    let fixed = Simulation::new(q, 0.0, None).unwrap();
    let dx = px[0][0] - fixed.outputs().tip_position[0][0];
    assert!(
        (dx - (r - 1.0) * p.task.coefficients[0][0]).abs() < 1e-12,
        "tip moved by {dx}"
    );
}

#[test]
fn a_small_family_and_the_stature_extremes_are_free_of_artefacts() {
    // 10 variations of each family at 10 %, and the shortest female and tallest male athletes
    // with the default technique; 3 s runs (figures over the last cycle)
    let base = Params::default();
    let mut runs = Vec::new();
    for fam in [Family::Technique, Family::Coefficients] {
        for v in study::family(&base, fam, 10, 3, 0.1) {
            runs.push(study::run(v, 3.0, 1e-3));
        }
    }
    for (stature, female, mass) in [(1.62, true, 55.0), (1.95, false, 95.0)] {
        let mut p = base;
        p.athlete.stature = stature;
        p.athlete.female = female;
        p.athlete.mass = mass;
        runs.push(study::run(p, 3.0, 1e-3));
    }
    let s = study::summarise(&runs);
    for r in &runs {
        println!(
            "{} {:.2} m: {} {}",
            r.status(),
            r.params.athlete.stature,
            r.resolved,
            r.missed.join("; ")
        );
    }
    assert_eq!(s.failed, 0);
    assert_eq!(s.fallbacks, 0, "every run resolved over the whole cycle");
    assert_eq!(s.jumps, 0);
    assert_eq!(s.folds, 0);
    assert_eq!(
        s.joint_acc_artefacts, 0,
        "joint accelerations {:?}",
        s.joint_acc
    );
    assert_eq!(s.com_acc_artefacts, 0);
    // the two stature extremes meet every target
    assert!(runs[runs.len() - 2..].iter().all(|r| r.plausible()));
    // measured 20 of 22 (the two misses: hip flexion torque just over 300 N·m, a demand of
    // the tasks)
    assert!(s.plausible >= 19, "{} of {} plausible", s.plausible, s.runs);
}

#[test]
fn the_pointwise_criterion_stays_selectable() {
    let mut p = Params::default();
    p.ik.resolution = Resolution::Pointwise;
    let sim = Simulation::new(p, 0.0, None).unwrap();
    assert!(sim.whole_cycle().is_none());
    assert!(sim.cycle_failure().is_none());
    let d = Simulation::new(Params::default(), 0.0, None).unwrap();
    assert!(d.whole_cycle().is_some());
    // the two motions differ (the whole cycle is another motion), the tasks do not
    let (a, b) = (sim.outputs(), d.outputs());
    for s in 0..2 {
        for i in 0..3 {
            assert!((a.tip_position[s][i] - b.tip_position[s][i]).abs() < 1e-12);
        }
    }
    assert!((0..22).any(|j| (a.joint_angle[j] - b.joint_angle[j]).abs() > 1e-4));
}
