//! `HybridIntegrator::advance` does not allocate after warm-up (an allocation-counting global
//! allocator around the system one; only allocations of the test's own thread are counted).

use crate::ergometer_common as common;

use common::SineMotion;
use kayak_ergometer::forward_dynamics::ergometer::ErgometerModel;
use kayak_ergometer::forward_dynamics::integrator::HybridIntegrator;
use kayak_ergometer::inverse_kinematics::motion::MotionSource;
use kayak_ergometer::Params;

use crate::alloc_counter::count;

#[test]
fn advance_does_not_allocate_after_warm_up() {
    let model = ErgometerModel::new(&Params::default()).unwrap();
    let mut motion = SineMotion::paddling();
    let mut s = model.initial_state(&motion.motion(0.0).unwrap());
    let mut integ = HybridIntegrator::new();
    integ.advance(&model, &mut s, &mut motion, 0.01).unwrap();
    let before = count();
    let clock = std::time::Instant::now();
    let mut events = 0;
    let mut steps = 0;
    for k in 2..=400 {
        let r = integ
            .advance(&model, &mut s, &mut motion, 0.01 * k as f64)
            .unwrap();
        events += r.n_events;
        steps += r.steps;
        let _ = model.evaluate(&s, &motion.motion(s.t).unwrap());
    }
    let allocations = count() - before;
    let elapsed = clock.elapsed();
    println!(
        "{steps} steps, {events} events, {allocations} allocations, {:.1} µs per step",
        elapsed.as_secs_f64() * 1e6 / steps as f64
    );
    assert!(events >= 8, "the run must cross switches: {events}");
    assert_eq!(allocations, 0);
    // The counter works.
    let v = vec![1u8; 16];
    assert!(count() > before + allocations, "{v:?}");
}
