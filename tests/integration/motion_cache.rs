//! The motion cache of Fourier tasks against exact inverse-kinematics solves: at random
//! phases its pose, rates, task residual, tip kinematics and centre of mass agree with a
//! converged solve; a run with the cache equals a run without it to the interpolation error;
//! stepping and a tunable change that rebuilds it allocate nothing; a cycle that crosses a fold
//! is refused.

use crate::alloc_counter::count;
use crate::common::Rng;
use kayak_ergometer::inverse_kinematics::motion_cache::MotionCache;
use kayak_ergometer::inverse_kinematics::paddler::MotionNode;
use kayak_ergometer::inverse_kinematics::solver::IkSolver;
use kayak_ergometer::inverse_kinematics::tasks::{cycle_frequency, fourier};
use kayak_ergometer::multibody::kinematics::{forward_placements, point_position};
use kayak_ergometer::multibody::model::{Model, NQ};
use kayak_ergometer::params::Params;
use kayak_ergometer::simulation::Simulation;
use kayak_ergometer::variables;

#[test]
fn cache_matches_exact_solves_at_random_phases() {
    let p = Params::default();
    let model = Model::new(&p).unwrap();
    let mut ik = IkSolver::new(&model, &p.ik, p.geometry.paddle_length);
    let mut cache = MotionCache::new();
    assert!(
        cache.build(&model, &mut ik, &p.task),
        "the default cycle closes"
    );
    assert!(cache.holds(&p.task));
    let omega = cycle_frequency(&p.task);
    let mut exact = IkSolver::new(&model, &p.ik, p.geometry.paddle_length);
    let mut rng = Rng::new(99);
    let half = 0.5 * p.geometry.paddle_length;
    let (mut dq, mut dqd, mut dqdd, mut res) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
    // tip and CoM errors: position [m], velocity [m/s], acceleration [m/s²]
    let (mut dp, mut dv, mut da) = (0.0f64, 0.0f64, 0.0f64);
    for _ in 0..10_000 {
        let t = rng.uniform(0.0, 2.0 * std::f64::consts::PI) / omega;
        let tasks = fourier(&p.task, t);
        let (kc, nc, _, warm) = cache.evaluate(&p.task, &tasks, 0.0);
        // the exact solve, warm-started from the cache's instant (the same branch)
        exact.set_warm_start(warm);
        let ke = exact.solve(&model, &tasks).unwrap();
        assert!(ke.converged && !ke.jumped);
        let (ne, _) = MotionNode::of(&model, &mut exact, &ke);
        for j in 1..NQ {
            dq = dq.max((kc.q[j] - ke.q[j]).abs());
            dqd = dqd.max((kc.qd[j] - ke.qd[j]).abs());
            dqdd = dqdd.max((kc.qdd[j] - ke.qdd[j]).abs());
        }
        for s in 0..2 {
            for i in 0..3 {
                dp = dp.max((nc.tip_pos[s][i] - ne.tip_pos[s][i]).abs());
                dv = dv.max((nc.tip_vel[s][i] - ne.tip_vel[s][i]).abs());
                da = da.max((nc.tip_acc[s][i] - ne.tip_acc[s][i]).abs());
            }
        }
        dp = dp.max((nc.com_x - ne.com_x).abs());
        dv = dv.max((nc.com_v - ne.com_v).abs());
        da = da.max((nc.com_a - ne.com_a).abs());
        // task residual of the interpolated pose: the hands on the paddle, the feet on the
        // footrest
        let lam = nalgebra::SVector::<f64, 12>::from_column_slice(&warm.lambda);
        let f = exact.upper_system_at(&model, &kc.q, &lam, &tasks).f;
        for (r, v) in f.iter().enumerate() {
            let scale = if matches!(r, 3 | 4 | 8 | 9) {
                half
            } else {
                1.0
            };
            res = res.max(v.abs() * scale);
        }
        let mut data = kayak_ergometer::multibody::Data::new();
        forward_placements(&model, &mut data, &kc.q);
        let lm = &model.landmarks;
        for s in 0..2 {
            let a = point_position(&data, lm.shank_joint[s], &lm.ankle[s]);
            res = res.max((a - lm.footrest[s]).amax());
        }
    }
    assert!(dq <= 1e-10, "|dq| {dq:e} rad");
    assert!(dqd <= 1e-8, "|dqd| {dqd:e} rad/s");
    assert!(dqdd <= 1e-6, "|dqdd| {dqdd:e} rad/s2");
    assert!(res <= 1e-9, "task residual {res:e} m");
    assert!(dp <= 1e-10, "tip and CoM positions {dp:e} m");
    assert!(dv <= 1e-8, "tip and CoM velocities {dv:e} m/s");
    assert!(da <= 1e-6, "tip and CoM accelerations {da:e} m/s²");
}

/// Every output of a 10 s default run, by row.
fn run(p: Params) -> Vec<Vec<f64>> {
    let mut sim = Simulation::new(p, 0.0, None).unwrap();
    let mut buf = vec![0.0; variables::n_outputs()];
    let mut rows = Vec::new();
    for i in 1..=10_000 {
        sim.step(i as f64 * 1e-3 - sim.time()).unwrap();
        variables::output_values(sim.outputs(), &mut buf);
        rows.push(buf.clone());
    }
    rows
}

#[test]
fn default_run_with_the_cache_equals_the_run_without() {
    let on = run(Params::default());
    let mut p = Params::default();
    p.solver.motion_cache = false;
    let off = run(p);
    let names: Vec<&str> = variables::output_names().collect();
    let mut worst = (0.0f64, "");
    for (c, name) in names.iter().enumerate() {
        if *name == "diagnostics.taskResidual" {
            continue; // both are rounding (1e-15 m), of a different evaluation
        }
        let scale = off.iter().map(|r| r[c].abs()).fold(0.0, f64::max).max(1.0);
        let d = on
            .iter()
            .zip(&off)
            .map(|(a, b)| (a[c] - b[c]).abs())
            .fold(0.0, f64::max);
        if d / scale > worst.0 {
            worst = (d / scale, name);
        }
    }
    // measured 2.6e-7 (the knee accelerations, whose scale is 1.4 rad/s²: the cache's O(h⁴)
    // error on the second derivative); the bound keeps a factor of 4
    assert!(worst.0 <= 1e-6, "{}: {:e} relative", worst.1, worst.0);
}

#[test]
fn stepping_and_rebuilding_the_cache_allocate_nothing() {
    let p = Params::default();
    let mut sim = Simulation::new(p, 0.0, None).unwrap();
    for _ in 0..20 {
        sim.step(1e-3).unwrap();
    }
    let mut changed = p;
    changed.task.coefficients[0][3] += 0.005;
    let before = count();
    for _ in 0..200 {
        sim.step(1e-3).unwrap();
    }
    // a tunable coefficient change rebuilds the cache (in place), then stepping goes on
    sim.set_params(changed).unwrap();
    for _ in 0..200 {
        sim.step(1e-3).unwrap();
    }
    let after = count();
    assert_eq!(
        after - before,
        0,
        "allocations while stepping or rebuilding the cache"
    );
}

#[test]
fn a_cycle_crossing_a_fold_is_not_cached() {
    // lateral bending 10 with pronation 3 (shoulder rotation 1, no barrier) crosses folds:
    // the cache must refuse the cycle, and the simulation then solves every node, exactly as
    // with the cache off
    let mut p = Params::default();
    p.ik.weights = [1.0; 14];
    p.ik.weights[1] = 10.0;
    p.ik.weights[6] = 3.0;
    p.ik.weights[12] = 3.0;
    p.ik.range_barrier = 0.0;
    let model = Model::new(&p).unwrap();
    let mut ik = IkSolver::new(&model, &p.ik, p.geometry.paddle_length);
    let mut cache = MotionCache::new();
    assert!(
        !cache.build(&model, &mut ik, &p.task),
        "the cycle crosses a fold"
    );
    assert!(!cache.holds(&p.task));
    let mut direct = p;
    direct.solver.motion_cache = false;
    let mut a = Simulation::new(p, 0.0, None).unwrap();
    let mut b = Simulation::new(direct, 0.0, None).unwrap();
    for _ in 0..1000 {
        let (ra, rb) = (a.step(1e-3), b.step(1e-3));
        assert_eq!(ra.is_ok(), rb.is_ok());
        if ra.is_err() {
            break;
        }
        assert_eq!(a.outputs(), b.outputs());
    }
    assert!(
        a.outputs().ik_jumps > 0,
        "the direct solves report the fold"
    );
}
