//! fmi2DoStep allocates nothing beyond what the physics' own `Simulation::step` allocates
//! (with logging off: a message that is emitted is formatted, and that allocates). A counting
//! global allocator compares the FMU's steps with the same steps of a bare `Simulation`.

use crate::fmi2_common;

use fmi2_common::*;
use kayak_ergometer::fmi2::*;
use kayak_ergometer::simulation::Simulation;
use kayak_ergometer::{variables, Params};

use crate::alloc_counter::allocations;

#[test]
fn do_step_allocates_no_more_than_the_physics() {
    let h = 1e-3;
    let (warm, n) = (20, 300);
    let fmu = Fmu::new();
    assert_eq!(
        unsafe { fmi2SetDebugLogging(fmu.c, fmi2False, 0, std::ptr::null()) },
        fmi2OK
    );
    fmu.init();
    let mut sim =
        Simulation::new(Params::default(), 0.0, Some(&variables::default_inputs())).unwrap();
    for k in 0..warm {
        assert_eq!(fmu.step(k as f64 * h, h), fmi2OK);
        sim.step(h).unwrap();
    }
    let in_fmu = allocations(|| {
        for k in warm..warm + n {
            assert_eq!(fmu.step(k as f64 * h, h), fmi2OK);
        }
    });
    let in_sim = allocations(|| {
        for _ in 0..n {
            sim.step(h).unwrap();
        }
    });
    assert!(
        in_fmu <= in_sim,
        "fmi2DoStep: {in_fmu} allocations, Simulation::step: {in_sim}"
    );
    // Getting values does not allocate either.
    let vrs: Vec<u32> = variables::outputs()
        .filter(|v| v.var_type == variables::VarType::Real)
        .map(|v| v.vr)
        .collect();
    let mut buf = vec![0.0; vrs.len()];
    let in_get = allocations(|| unsafe {
        assert_eq!(
            fmi2GetReal(fmu.c, vrs.as_ptr(), vrs.len(), buf.as_mut_ptr()),
            fmi2OK
        );
    });
    assert_eq!(in_get, 0);
}
