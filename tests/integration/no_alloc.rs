//! No heap allocation in the hot paths after warm-up: a warm-started IK solve and
//! `Simulation::step` (counting global allocator, the test's own thread only).

use crate::alloc_counter::count;
use kayak_ergometer::inverse_kinematics::solver::IkSolver;
use kayak_ergometer::inverse_kinematics::tasks::fourier;
use kayak_ergometer::multibody::model::Model;
use kayak_ergometer::params::Params;
use kayak_ergometer::simulation::Simulation;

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

#[test]
fn contact_solve_does_not_allocate() {
    use crate::common;
    use kayak_ergometer::inverse_dynamics::ContactSolver;
    use nalgebra::{SVector, Vector3};
    let p = Params::default().contact;
    let mut s = ContactSolver::new();
    let (seat, ankle) = common::contact_points();
    let before = count();
    let mut infeasible = 0;
    for k in 0..200 {
        // feasible and infeasible (least-violation) problems alike
        let fz = 700.0 - 20.0 * k as f64;
        let f = Vector3::new(50.0, -30.0, fz);
        let n = seat.cross(&f) + Vector3::new(10.0, 0.0, 5.0);
        let rhs = SVector::<f64, 6>::new(n.x, n.y, n.z, f.x, f.y, f.z);
        infeasible += usize::from(!s.solve(&rhs, &seat, &ankle, &p, 0.2, 75.8).feasible);
    }
    let after = count();
    assert!(infeasible > 0, "the least-violation path was exercised");
    assert_eq!(after - before, 0, "heap allocations inside contact solves");
}
