//! No heap allocation in the hot paths after warm-up: a warm-started IK solve and
//! `Simulation::step` (counting global allocator, the test's own thread only).

use crate::alloc_counter::count;
use kayak_ergometer::ik::IkSolver;
use kayak_ergometer::model::Model;
use kayak_ergometer::params::Params;
use kayak_ergometer::simulation::Simulation;
use kayak_ergometer::tasks::fourier;

#[test]
fn step_does_not_allocate_after_warm_up() {
    let mut sim = Simulation::new(Params::default(), 0.0, None).unwrap();
    for _ in 0..50 {
        sim.step(1e-3).unwrap();
    }
    let before = count();
    let mut events = 0;
    for _ in 0..1500 {
        events += sim.step(1e-3).unwrap().n_switches;
    }
    let after = count();
    assert!(events > 0, "the run crossed mode switches");
    assert_eq!(after - before, 0, "allocations inside step");
}

#[test]
fn warm_started_solve_does_not_allocate() {
    let p = Params::default();
    let m = Model::new(&p).unwrap();
    let mut ik = IkSolver::new(&m, &p.ik, p.geometry.paddle_length);
    ik.solve(&m, &fourier(&p.task, 0.0)).unwrap();
    let before = count();
    for s in 1..200 {
        let k = ik.solve(&m, &fourier(&p.task, s as f64 * 1e-3)).unwrap();
        assert!(k.converged);
    }
    let after = count();
    assert_eq!(
        after - before,
        0,
        "heap allocations inside warm-started solves"
    );
}
