//! `Simulation::step` does not allocate after warm-up (counting global allocator).

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

use kayak_ergometer::params::Params;
use kayak_ergometer::simulation::Simulation;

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
fn step_does_not_allocate_after_warm_up() {
    let mut sim = Simulation::new(Params::default(), 0.0, None).unwrap();
    for _ in 0..50 {
        sim.step(1e-3).unwrap();
    }
    let before = ALLOCS.load(Ordering::SeqCst);
    let mut events = 0;
    for _ in 0..1500 {
        events += sim.step(1e-3).unwrap().n_switches;
    }
    let after = ALLOCS.load(Ordering::SeqCst);
    assert!(events > 0, "the run crossed mode switches");
    assert_eq!(after - before, 0, "allocations inside step");
}
