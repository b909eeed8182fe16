//! A warm-started inverse-kinematics solve does not touch the heap (counting allocator).

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

use kayak_ergometer::ik::IkSolver;
use kayak_ergometer::model::Model;
use kayak_ergometer::params::Params;
use kayak_ergometer::tasks::fourier;

struct Counting;
static ALLOCS: AtomicUsize = AtomicUsize::new(0);

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, l: Layout) -> *mut u8 {
        ALLOCS.fetch_add(1, Ordering::SeqCst);
        System.alloc(l)
    }
    unsafe fn dealloc(&self, p: *mut u8, l: Layout) {
        System.dealloc(p, l)
    }
}

#[global_allocator]
static A: Counting = Counting;

#[test]
fn warm_started_solve_does_not_allocate() {
    let p = Params::default();
    let m = Model::new(&p).unwrap();
    let mut ik = IkSolver::new(&m, &p.ik, p.geometry.paddle_length);
    ik.solve(&m, &fourier(&p.task, 0.0)).unwrap();
    let before = ALLOCS.load(Ordering::SeqCst);
    for s in 1..200 {
        let k = ik.solve(&m, &fourier(&p.task, s as f64 * 1e-3)).unwrap();
        assert!(k.converged);
    }
    let after = ALLOCS.load(Ordering::SeqCst);
    assert_eq!(
        after - before,
        0,
        "heap allocations inside warm-started solves"
    );
}
