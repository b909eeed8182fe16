//! In-process tests of the FMI 3.0 C ABI (`kayak_ergometer::fmi3`), through the exported C
//! signatures: the FMI 3.0 run equals the FMI 2.0 run bit for bit (the same instance code
//! and physics), `time` at value reference 0, fmi3DoStep's out-arguments, FMU states
//! (get/set/serialise/deserialise, bit-identical replay), and misuse: calls in the wrong
//! state, NULL arrays and out-pointers, wrong nValues, unknown value references, wrong types,
//! wrong tokens, unsupported functions: fmi3Error with a log line, never a crash.

use crate::fmi2_common;
use crate::fmi3_common;

use std::ptr;

use fmi3_common::*;
use kayak_ergometer::description3;
use kayak_ergometer::fmi2::{self, fmi2OK};
use kayak_ergometer::fmi3::*;
use kayak_ergometer::variables::{self, VarType};

const H: f64 = 1e-3;

fn vr(name: &str) -> u32 {
    fmi2_common::vr(name)
}

fn bits(rows: &[Vec<f64>]) -> Vec<Vec<u64>> {
    rows.iter()
        .map(|r| r.iter().map(|x| x.to_bits()).collect())
        .collect()
}

fn run3(f: &Fmu3, t0: f64, n: usize) -> Vec<Vec<f64>> {
    (0..n)
        .map(|k| {
            assert_eq!(f.step(t0 + k as f64 * H, H), fmi3OK, "{}", f.log.text());
            f.all_outputs()
        })
        .collect()
}

#[test]
fn an_fmi3_run_equals_the_fmi2_run_bit_for_bit() {
    let f3 = Fmu3::new();
    let f2 = fmi2_common::Fmu::new();
    // a parameter of each type set through both APIs
    let (rate, harmonics, junction) = (
        vr("task.strokeRate"),
        vr("task.harmonics"),
        vr("paddle.junction"),
    );
    assert_eq!(f3.set_f64(&[rate], &[96.0]), fmi3OK);
    assert_eq!(f2.set_real(&[rate], &[96.0]), fmi2OK);
    assert_eq!(f3.set_i32(&[harmonics], &[2]), fmi3OK);
    assert_eq!(f2.set_integer(&[harmonics], &[2]), fmi2OK);
    let junction_is_bool = variables::lookup(junction).unwrap().var_type == VarType::Boolean;
    if junction_is_bool {
        assert_eq!(f3.set_bool(&[junction], &[true]), fmi3OK);
        assert_eq!(f2.set_boolean(&[junction], &[1]), fmi2OK);
    }
    f3.init();
    f2.init();
    assert_eq!(bits(&[f3.all_outputs()]), bits(&[f2.all_outputs()]));
    let n = 400;
    let rows3 = run3(&f3, 0.0, n);
    let rows2: Vec<Vec<f64>> = (0..n)
        .map(|k| {
            assert_eq!(f2.step(k as f64 * H, H), fmi2OK);
            f2.all_outputs()
        })
        .collect();
    assert_eq!(bits(&rows3), bits(&rows2));
    // the run is not trivial: the trolley moved and the brake switched modes
    let x = variables::outputs()
        .position(|v| v.name == "trolley.position")
        .unwrap();
    let moved = rows3
        .iter()
        .map(|r| r[x])
        .fold(0.0f64, |m, v| m.max(v.abs()));
    assert!(moved > 1e-4, "trolley moved {moved} m");
    assert!(f3.get_i32(&[vr("brake.eventCount")]).unwrap()[0] > 0);
}

#[test]
fn time_is_value_reference_0_read_only_and_do_step_sets_its_out_arguments() {
    let f = Fmu3::new();
    assert_eq!(f.enter_init(None, 0.25, Some(1.0)), fmi3OK);
    assert_eq!(f.get_f64(&[0]).unwrap(), vec![0.25]);
    assert_eq!(unsafe { fmi3ExitInitializationMode(f.c) }, fmi3OK);
    let out = f.step_out(0.25, H);
    assert_eq!(
        out,
        StepOut {
            status: fmi3OK,
            event_handling_needed: false,
            terminate: false,
            early_return: false,
            last_successful_time: 0.25 + H,
        }
    );
    // time among other variables, in any position
    let x = vr("trolley.position");
    let both = f.get_f64(&[x, 0, x]).unwrap();
    assert_eq!(both[1], 0.25 + H);
    assert_eq!(both[0].to_bits(), both[2].to_bits());
    assert_eq!(f.set_f64(&[0], &[3.0]), fmi3Error);
    assert!(f
        .log
        .contains("fmi3SetFloat64: time (value reference 0) is the independent variable"));
    assert_eq!(f.get_i32(&[0]), Err(fmi3Error));
    assert!(f
        .log
        .contains("value reference 0 (time) is of type Float64, not Int32"));
    // a step past the stop time: refused, lastSuccessfulTime stays
    let out = f.step_out(0.25 + H, 2.0);
    assert_eq!(out.status, fmi3Error);
    assert_eq!(out.last_successful_time, 0.25 + H);
    assert!(
        f.log.contains("fmi3DoStep: a step from"),
        "{}",
        f.log.text()
    );
}

#[test]
fn fmu_state_get_set_serialise_deserialise_replays_bit_identically() {
    let f = Fmu3::new();
    f.init();
    run3(&f, 0.0, 30);
    let s = f.get_state();
    let t_saved = f.get_f64(&[0]).unwrap();
    let first = run3(&f, 30.0 * H, 40);
    let t_end = f.get_f64(&[0]).unwrap();
    assert_eq!(unsafe { fmi3SetFMUState(f.c, s) }, fmi3OK);
    assert_eq!(f.get_f64(&[0]).unwrap(), t_saved);
    let second = run3(&f, 30.0 * H, 40);
    assert_eq!(bits(&first), bits(&second));
    // serialised, deserialised into another instance, continued there
    let bytes = f.serialize(s);
    f.free_state(s);
    let g = Fmu3::new();
    let mut t: fmi3FMUState = ptr::null_mut();
    assert_eq!(
        unsafe { fmi3DeserializeFMUState(g.c, bytes.as_ptr(), bytes.len(), &mut t) },
        fmi3OK
    );
    assert_eq!(unsafe { fmi3SetFMUState(g.c, t) }, fmi3OK);
    let third = run3(&g, 30.0 * H, 40);
    assert_eq!(bits(&first), bits(&third));
    // fmi3GetFMUState into an existing state overwrites it
    let mut again = t;
    assert_eq!(unsafe { fmi3GetFMUState(g.c, &mut again) }, fmi3OK);
    assert_eq!(again, t);
    assert_eq!(g.get_f64(&[0]).unwrap(), t_end);
    g.free_state(t);
    // corrupt bytes are refused with a log line
    let mut u: fmi3FMUState = ptr::null_mut();
    assert_eq!(
        unsafe { fmi3DeserializeFMUState(g.c, bytes.as_ptr(), 10, &mut u) },
        fmi3Error
    );
    assert!(u.is_null());
    assert!(g
        .log
        .contains("fmi3DeserializeFMUState: not a serialised KayakErgometer FMU state"));
    // too small a buffer
    let s = g.get_state();
    let mut small = [0u8; 8];
    assert_eq!(
        unsafe { fmi3SerializeFMUState(g.c, s, small.as_mut_ptr(), small.len()) },
        fmi3Error
    );
    assert!(g.log.contains("is smaller than the serialised state"));
    g.free_state(s);
}

#[test]
fn reset_and_rerun_is_identical() {
    let f = Fmu3::new();
    f.init();
    let first = run3(&f, 0.0, 50);
    assert_eq!(unsafe { fmi3Terminate(f.c) }, fmi3OK);
    assert_eq!(unsafe { fmi3Reset(f.c) }, fmi3OK);
    f.init();
    let second = run3(&f, 0.0, 50);
    assert_eq!(bits(&first), bits(&second));
}

#[test]
fn calls_in_the_wrong_state_are_refused_with_a_log_line() {
    let f = Fmu3::new();
    assert_eq!(f.step(0.0, H), fmi3Error);
    assert!(
        f.log
            .contains("fmi3DoStep: not allowed in state Instantiated"),
        "{}",
        f.log.text()
    );
    assert_eq!(unsafe { fmi3ExitInitializationMode(f.c) }, fmi3Error);
    assert!(f
        .log
        .contains("fmi3ExitInitializationMode: not allowed in state Instantiated"));
    assert_eq!(f.get_f64(&[vr("trolley.position")]), Err(fmi3Error));
    assert!(f
        .log
        .contains("fmi3GetFloat64: not allowed in state Instantiated"));
    assert_eq!(unsafe { fmi3Terminate(f.c) }, fmi3Error);
    f.init();
    assert_eq!(f.enter_init(None, 0.0, None), fmi3Error);
    assert!(f
        .log
        .contains("fmi3EnterInitializationMode: not allowed in state StepMode"));
    assert_eq!(unsafe { fmi3EnterStepMode(f.c) }, fmi3Error);
    assert!(f
        .log
        .contains("fmi3EnterStepMode: not allowed in state StepMode"));
    assert_eq!(f.set_f64(&[vr("athlete.mass")], &[70.0]), fmi3Error);
    assert!(f.log.contains("athlete.mass is a fixed parameter"));
    assert_eq!(f.step(0.0, H), fmi3OK);
    assert_eq!(unsafe { fmi3Terminate(f.c) }, fmi3OK);
    assert_eq!(f.step(H, H), fmi3Error);
    assert!(f
        .log
        .contains("fmi3DoStep: not allowed in state Terminated"));
    // the log lines name FMI 3.0 functions and states only
    let text = f.log.text();
    assert!(
        !text.contains("fmi2") && !text.contains("StepComplete"),
        "{text}"
    );
    assert!(f
        .log
        .take()
        .iter()
        .all(|l| l.status != fmi3Error || l.category == "logStatusError"));
}

#[test]
fn null_arrays_wrong_counts_unknown_references_and_wrong_types_are_refused() {
    let f = Fmu3::new();
    f.init();
    let x = vr("trolley.position");
    let mut out = [0.0f64; 2];
    let mut ints = [0i32; 2];
    let mut bools = [0u8; 2];
    unsafe {
        // NULL arrays with a length
        assert_eq!(
            fmi3GetFloat64(f.c, ptr::null(), 1, out.as_mut_ptr(), 1),
            fmi3Error
        );
        assert!(f
            .log
            .contains("fmi3GetFloat64: the argument valueReferences is NULL"));
        assert_eq!(fmi3GetFloat64(f.c, &x, 1, ptr::null_mut(), 1), fmi3Error);
        assert!(f
            .log
            .contains("fmi3GetFloat64: the argument values is NULL"));
        assert_eq!(fmi3SetFloat64(f.c, &x, 1, ptr::null(), 1), fmi3Error);
        assert_eq!(
            fmi3GetInt32(f.c, ptr::null(), 2, ints.as_mut_ptr(), 2),
            fmi3Error
        );
        assert_eq!(
            fmi3GetBoolean(f.c, ptr::null(), 2, bools.as_mut_ptr(), 2),
            fmi3Error
        );
        assert_eq!(
            fmi3SetBoolean(f.c, ptr::null(), 2, bools.as_ptr(), 2),
            fmi3Error
        );
        assert_eq!(
            fmi3GetString(f.c, ptr::null(), 1, ptr::null_mut(), 1),
            fmi3Error
        );
        assert_eq!(fmi3SetString(f.c, &x, 1, ptr::null(), 1), fmi3Error);
        assert_eq!(fmi3SetDebugLogging(f.c, 1, 2, ptr::null()), fmi3Error);
        // an empty request is fine with NULL arrays
        assert_eq!(
            fmi3GetFloat64(f.c, ptr::null(), 0, ptr::null_mut(), 0),
            fmi3OK
        );
        // wrong nValues
        assert_eq!(fmi3GetFloat64(f.c, &x, 1, out.as_mut_ptr(), 2), fmi3Error);
        assert!(f
            .log
            .contains("fmi3GetFloat64: nValues = 2 does not match nValueReferences = 1"));
        assert_eq!(fmi3SetInt32(f.c, &x, 1, ints.as_ptr(), 0), fmi3Error);
        assert_eq!(fmi3GetBoolean(f.c, &x, 1, bools.as_mut_ptr(), 2), fmi3Error);
        // NULL out-pointers of fmi3DoStep
        let (mut e, mut last) = (0u8, 0.0);
        assert_eq!(
            fmi3DoStep(f.c, 0.0, H, 1, ptr::null_mut(), &mut e, &mut e, &mut last),
            fmi3Error
        );
        assert!(f
            .log
            .contains("fmi3DoStep: the argument eventHandlingNeeded is NULL"));
        assert_eq!(
            fmi3DoStep(f.c, 0.0, H, 1, &mut e, &mut e, &mut e, ptr::null_mut()),
            fmi3Error
        );
        // NULL FMU-state pointers
        assert_eq!(fmi3GetFMUState(f.c, ptr::null_mut()), fmi3Error);
        assert_eq!(fmi3SetFMUState(f.c, ptr::null_mut()), fmi3Error);
        assert!(f.log.contains("fmi3SetFMUState: FMUState is NULL"));
        let mut n = 0usize;
        assert_eq!(
            fmi3SerializedFMUStateSize(f.c, ptr::null_mut(), &mut n),
            fmi3Error
        );
        assert_eq!(
            fmi3DeserializeFMUState(f.c, ptr::null(), 8, ptr::null_mut()),
            fmi3Error
        );
    }
    // unknown value references
    assert_eq!(f.get_f64(&[4242424]), Err(fmi3Error));
    assert!(f
        .log
        .contains("fmi3GetFloat64: unknown value reference 4242424 for type Float64"));
    assert_eq!(f.set_i32(&[4242424], &[1]), fmi3Error);
    assert!(f
        .log
        .contains("fmi3SetInt32: unknown value reference 4242424 for type Int32"));
    // wrong types
    assert_eq!(f.get_i32(&[x]), Err(fmi3Error));
    assert!(
        f.log
            .contains("(trolley.position) is of type Float64, not Int32"),
        "{}",
        f.log.text()
    );
    assert_eq!(f.get_bool(&[x]), Err(fmi3Error));
    assert!(f
        .log
        .contains("(trolley.position) is of type Float64, not Boolean"));
    let count = vr("brake.eventCount");
    assert_eq!(f.get_f64(&[count]), Err(fmi3Error));
    assert!(f
        .log
        .contains("(brake.eventCount) is of type Int32, not Float64"));
    let mut f32s = [0f32; 1];
    let status = unsafe { fmi3GetFloat32(f.c, &x, 1, f32s.as_mut_ptr(), 1) };
    assert_eq!(status, fmi3Error);
    assert!(f.log.contains("fmi3GetFloat32: value reference"));
    assert!(f
        .log
        .contains("(trolley.position) is of type Float64, not Float32"));
    let mut u64s = [0u64; 1];
    let status = unsafe { fmi3GetUInt64(f.c, &4242424, 1, u64s.as_mut_ptr(), 1) };
    assert_eq!(status, fmi3Error);
    assert!(f
        .log
        .contains("unknown value reference 4242424 for type UInt64"));
    let status = unsafe { fmi3SetInt8(f.c, ptr::null(), 0, ptr::null(), 0) };
    assert_eq!(
        status, fmi3OK,
        "an empty request of a type without variables"
    );
    let mut sizes = [0usize; 1];
    let status = unsafe { fmi3GetBinary(f.c, &x, 1, sizes.as_mut_ptr(), ptr::null_mut(), 1) };
    assert_eq!(status, fmi3Error);
    let mut clock = [0u8; 1];
    let status = unsafe { fmi3GetClock(f.c, &x, 1, clock.as_mut_ptr()) };
    assert_eq!(status, fmi3Error);
    assert!(f.log.contains("not Clock"));
    // non-finite values are refused and change nothing
    let task = vr("task.paddle.x");
    let before = f.get_f64(&[task]).unwrap();
    assert_eq!(f.set_f64(&[task], &[f64::NAN]), fmi3Error);
    assert!(f.log.contains("task.paddle.x = NaN refused"));
    assert_eq!(f.get_f64(&[task]).unwrap(), before);
    // still working
    assert_eq!(f.step(0.0, H), fmi3OK, "{}", f.log.text());
    assert!(!f.log.text().contains("fmi2"), "{}", f.log.text());
}

#[test]
fn instantiation_checks_the_token_the_name_and_event_mode() {
    let (_dir, path) = resources();
    let err = Fmu3::with(
        Some(&path),
        "{12345678-0000-0000-0000-000000000000}",
        false,
        true,
    )
    .err()
    .expect("wrong token refused");
    assert!(
        err.contains("instantiationToken {12345678-0000-0000-0000-000000000000} does not match")
    );
    let err = Fmu3::with(Some(&path), variables::guid(), false, true)
        .err()
        .expect("FMI 2 GUID refused");
    assert!(
        err.contains("it is the FMI 2.0 GUID of KayakErgometer"),
        "{}",
        err.text()
    );
    let err = Fmu3::with(Some(&path), description3::instantiation_token(), true, true)
        .err()
        .expect("eventModeUsed refused");
    assert!(err.contains("eventModeUsed = true refused"));
    // a missing resource directory falls back to the defaults with a warning
    let f = Fmu3::with(
        Some("/nonexistent/kayak/"),
        description3::instantiation_token(),
        false,
        true,
    )
    .expect("instantiated with defaults");
    assert!(f
        .log
        .contains("cannot read /nonexistent/kayak/parameters.json"));
    assert!(f.log.contains("fmi3InstantiateCoSimulation"));
    drop(f);
    // NULL name, NULL token, NULL callback: NULL, no crash
    let token = std::ffi::CString::new(description3::instantiation_token()).unwrap();
    unsafe {
        let c = fmi3InstantiateCoSimulation(
            ptr::null(),
            token.as_ptr(),
            ptr::null(),
            0,
            0,
            0,
            0,
            ptr::null(),
            0,
            ptr::null_mut(),
            None,
            None,
        );
        assert!(c.is_null());
        let name = c"x".as_ptr();
        let c = fmi3InstantiateCoSimulation(
            name,
            ptr::null(),
            ptr::null(),
            0,
            0,
            0,
            0,
            ptr::null(),
            0,
            ptr::null_mut(),
            None,
            None,
        );
        assert!(c.is_null());
        // no logger, no resources: an instance all the same
        let c = fmi3InstantiateCoSimulation(
            name,
            token.as_ptr(),
            ptr::null(),
            0,
            0,
            0,
            0,
            ptr::null(),
            0,
            ptr::null_mut(),
            None,
            None,
        );
        assert!(!c.is_null());
        fmi3FreeInstance(c);
    }
    // Model Exchange and Scheduled Execution: NULL with a log line
    let log = Box::<fmi2_common::Log>::default();
    let env = &*log as *const fmi2_common::Log as *mut std::ffi::c_void;
    unsafe {
        let c = fmi3InstantiateModelExchange(
            c"m".as_ptr(),
            token.as_ptr(),
            ptr::null(),
            0,
            1,
            env,
            logger(),
        );
        assert!(c.is_null());
        let c = fmi3InstantiateScheduledExecution(
            c"s".as_ptr(),
            token.as_ptr(),
            ptr::null(),
            0,
            1,
            env,
            logger(),
            None,
            None,
            None,
        );
        assert!(c.is_null());
    }
    assert!(log.contains("fmi3InstantiateModelExchange: this FMU provides Co-Simulation only"));
    assert!(log.contains("fmi3InstantiateScheduledExecution: this FMU provides Co-Simulation only"));
}

#[test]
fn null_and_foreign_instances_are_refused_without_a_crash() {
    let mut x = 0.0;
    let mut e = 0u8;
    let mut s: fmi3FMUState = ptr::null_mut();
    let foreign = Box::into_raw(Box::new([0u64; 64])) as fmi3Instance;
    for c in [ptr::null_mut(), foreign] {
        unsafe {
            assert_eq!(fmi3SetDebugLogging(c, 1, 0, ptr::null()), fmi3Error);
            assert_eq!(
                fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 0, 0.0),
                fmi3Error
            );
            assert_eq!(fmi3ExitInitializationMode(c), fmi3Error);
            assert_eq!(fmi3GetFloat64(c, ptr::null(), 0, &mut x, 1), fmi3Error);
            assert_eq!(
                fmi3DoStep(c, 0.0, H, 1, &mut e, &mut e, &mut e, &mut x),
                fmi3Error
            );
            assert_eq!(fmi3GetFMUState(c, &mut s), fmi3Error);
            assert_eq!(fmi3Terminate(c), fmi3Error);
            assert_eq!(fmi3Reset(c), fmi3Error);
            assert_eq!(fmi3EnterEventMode(c), fmi3Error);
            assert_eq!(
                fmi3GetInt8(c, ptr::null(), 0, ptr::null_mut(), 0),
                fmi3Error
            );
            fmi3FreeInstance(c);
        }
    }
    drop(unsafe { Box::from_raw(foreign as *mut [u64; 64]) });
    assert_eq!(
        unsafe { std::ffi::CStr::from_ptr(fmi3GetVersion()) }.to_str(),
        Ok("3.0")
    );
}

#[test]
fn functions_of_undeclared_capabilities_return_an_error_with_a_log_line() {
    let f = Fmu3::new();
    f.init();
    let c = f.c;
    let mut b = 0u8;
    let mut x = 0.0;
    let mut n = 0usize;
    let results: Vec<(&str, fmi3Status)> = unsafe {
        vec![
            ("fmi3EnterEventMode", fmi3EnterEventMode(c)),
            (
                "fmi3UpdateDiscreteStates",
                fmi3UpdateDiscreteStates(c, &mut b, &mut b, &mut b, &mut b, &mut b, &mut x),
            ),
            ("fmi3EvaluateDiscreteStates", fmi3EvaluateDiscreteStates(c)),
            ("fmi3EnterConfigurationMode", fmi3EnterConfigurationMode(c)),
            ("fmi3ExitConfigurationMode", fmi3ExitConfigurationMode(c)),
            (
                "fmi3GetNumberOfVariableDependencies",
                fmi3GetNumberOfVariableDependencies(c, 5000, &mut n),
            ),
            (
                "fmi3GetVariableDependencies",
                fmi3GetVariableDependencies(
                    c,
                    5000,
                    ptr::null_mut(),
                    ptr::null_mut(),
                    ptr::null_mut(),
                    ptr::null_mut(),
                    0,
                ),
            ),
            (
                "fmi3GetDirectionalDerivative",
                fmi3GetDirectionalDerivative(
                    c,
                    ptr::null(),
                    0,
                    ptr::null(),
                    0,
                    ptr::null(),
                    0,
                    ptr::null_mut(),
                    0,
                ),
            ),
            (
                "fmi3GetAdjointDerivative",
                fmi3GetAdjointDerivative(
                    c,
                    ptr::null(),
                    0,
                    ptr::null(),
                    0,
                    ptr::null(),
                    0,
                    ptr::null_mut(),
                    0,
                ),
            ),
            (
                "fmi3GetIntervalDecimal",
                fmi3GetIntervalDecimal(c, ptr::null(), 0, ptr::null_mut(), ptr::null_mut()),
            ),
            (
                "fmi3GetIntervalFraction",
                fmi3GetIntervalFraction(
                    c,
                    ptr::null(),
                    0,
                    ptr::null_mut(),
                    ptr::null_mut(),
                    ptr::null_mut(),
                ),
            ),
            (
                "fmi3GetShiftDecimal",
                fmi3GetShiftDecimal(c, ptr::null(), 0, ptr::null_mut()),
            ),
            (
                "fmi3GetShiftFraction",
                fmi3GetShiftFraction(c, ptr::null(), 0, ptr::null_mut(), ptr::null_mut()),
            ),
            (
                "fmi3SetIntervalDecimal",
                fmi3SetIntervalDecimal(c, ptr::null(), 0, ptr::null()),
            ),
            (
                "fmi3SetIntervalFraction",
                fmi3SetIntervalFraction(c, ptr::null(), 0, ptr::null(), ptr::null()),
            ),
            (
                "fmi3SetShiftDecimal",
                fmi3SetShiftDecimal(c, ptr::null(), 0, ptr::null()),
            ),
            (
                "fmi3SetShiftFraction",
                fmi3SetShiftFraction(c, ptr::null(), 0, ptr::null(), ptr::null()),
            ),
            (
                "fmi3ActivateModelPartition",
                fmi3ActivateModelPartition(c, 0, 0.0),
            ),
            (
                "fmi3EnterContinuousTimeMode",
                fmi3EnterContinuousTimeMode(c),
            ),
            (
                "fmi3CompletedIntegratorStep",
                fmi3CompletedIntegratorStep(c, 1, &mut b, &mut b),
            ),
            ("fmi3SetTime", fmi3SetTime(c, 0.0)),
            (
                "fmi3SetContinuousStates",
                fmi3SetContinuousStates(c, ptr::null(), 0),
            ),
            (
                "fmi3GetContinuousStateDerivatives",
                fmi3GetContinuousStateDerivatives(c, ptr::null_mut(), 0),
            ),
            (
                "fmi3GetEventIndicators",
                fmi3GetEventIndicators(c, ptr::null_mut(), 0),
            ),
            (
                "fmi3GetContinuousStates",
                fmi3GetContinuousStates(c, ptr::null_mut(), 0),
            ),
            (
                "fmi3GetNominalsOfContinuousStates",
                fmi3GetNominalsOfContinuousStates(c, ptr::null_mut(), 0),
            ),
            (
                "fmi3GetNumberOfEventIndicators",
                fmi3GetNumberOfEventIndicators(c, &mut n),
            ),
            (
                "fmi3GetNumberOfContinuousStates",
                fmi3GetNumberOfContinuousStates(c, &mut n),
            ),
        ]
    };
    for (name, status) in results {
        assert_eq!(status, fmi3Error, "{name}");
        assert!(
            f.log
                .contains(&format!("{name}: not supported by this FMU")),
            "{name}: {}",
            f.log.text()
        );
    }
    // the instance still works
    assert_eq!(f.step(0.0, H), fmi3OK);
}

#[test]
fn output_derivatives_debug_logging_and_mode_switch_events() {
    let f = Fmu3::new();
    f.init();
    run3(&f, 0.0, 600);
    let (x, v) = (vr("trolley.position"), vr("trolley.velocity"));
    let mut d = [0.0; 1];
    let order = [1i32];
    assert_eq!(
        unsafe { fmi3GetOutputDerivatives(f.c, &x, 1, order.as_ptr(), d.as_mut_ptr(), 1) },
        fmi3OK
    );
    assert_eq!(d[0].to_bits(), f.get_f64(&[v]).unwrap()[0].to_bits());
    let order2 = [2i32];
    assert_eq!(
        unsafe { fmi3GetOutputDerivatives(f.c, &x, 1, order2.as_ptr(), d.as_mut_ptr(), 1) },
        fmi3Error
    );
    assert!(f
        .log
        .contains("fmi3GetOutputDerivatives: order 2 of trolley.position"));
    assert_eq!(
        unsafe { fmi3GetOutputDerivatives(f.c, &x, 1, ptr::null(), d.as_mut_ptr(), 1) },
        fmi3Error
    );
    // the air-brake mode switches of the run were logged under logEvents
    let events: Vec<_> = f
        .log
        .take()
        .into_iter()
        .filter(|l| l.category == "logEvents")
        .collect();
    assert!(!events.is_empty() && events.iter().all(|l| l.message.contains("air-brake mode")));
    // logging off for every category: no more events, errors still reported
    assert_eq!(
        unsafe { fmi3SetDebugLogging(f.c, 0, 0, ptr::null()) },
        fmi3OK
    );
    for k in 600..1200 {
        assert_eq!(f.step(k as f64 * H, H), fmi3OK);
    }
    assert!(f.log.take().is_empty());
    assert_eq!(f.get_f64(&[4242424]), Err(fmi3Error));
    let lines = f.log.take();
    assert_eq!(lines.len(), 1);
    assert_eq!(lines[0].category, "logStatusError");
    // an unknown category is refused
    let bad = c"logNothing".as_ptr();
    assert_eq!(unsafe { fmi3SetDebugLogging(f.c, 1, 1, &bad) }, fmi3Error);
    assert!(f.log.contains("unknown log category \"logNothing\""));
}

#[test]
fn a_serialised_fmi2_state_continues_in_an_fmi3_instance() {
    // the byte format is shared: a state of the FMI 2.0 FMU of the same model restores here
    let f2 = fmi2_common::Fmu::new();
    f2.init();
    for k in 0..25 {
        assert_eq!(f2.step(k as f64 * H, H), fmi2OK);
    }
    let mut s2: fmi2::fmi2FMUstate = ptr::null_mut();
    let mut n = 0usize;
    let bytes = unsafe {
        assert_eq!(fmi2::fmi2GetFMUstate(f2.c, &mut s2), fmi2OK);
        assert_eq!(fmi2::fmi2SerializedFMUstateSize(f2.c, s2, &mut n), fmi2OK);
        let mut buf = vec![0u8; n];
        assert_eq!(
            fmi2::fmi2SerializeFMUstate(f2.c, s2, buf.as_mut_ptr() as *mut fmi2::fmi2Byte, n),
            fmi2OK
        );
        assert_eq!(fmi2::fmi2FreeFMUstate(f2.c, &mut s2), fmi2OK);
        buf
    };
    let rows2: Vec<Vec<f64>> = (25..60)
        .map(|k| {
            assert_eq!(f2.step(k as f64 * H, H), fmi2OK);
            f2.all_outputs()
        })
        .collect();
    let f3 = Fmu3::new();
    let mut s3: fmi3FMUState = ptr::null_mut();
    assert_eq!(
        unsafe { fmi3DeserializeFMUState(f3.c, bytes.as_ptr(), bytes.len(), &mut s3) },
        fmi3OK,
        "{}",
        f3.log.text()
    );
    assert_eq!(unsafe { fmi3SetFMUState(f3.c, s3) }, fmi3OK);
    let rows3 = run3(&f3, 25.0 * H, 35);
    assert_eq!(bits(&rows3), bits(&rows2));
    f3.free_state(s3);
}

#[test]
fn stepping_and_reading_every_output_allocates_no_more_than_the_fmi2_layer() {
    use crate::alloc_counter::allocations;
    let (warm, n) = (20, 300);
    let f3 = Fmu3::new();
    let f2 = fmi2_common::Fmu::new();
    assert_eq!(
        unsafe { fmi3SetDebugLogging(f3.c, 0, 0, ptr::null()) },
        fmi3OK
    );
    assert_eq!(
        unsafe { fmi2::fmi2SetDebugLogging(f2.c, 0, 0, ptr::null()) },
        fmi2OK
    );
    f3.init();
    f2.init();
    for k in 0..warm {
        assert_eq!(f3.step(k as f64 * H, H), fmi3OK);
        assert_eq!(f2.step(k as f64 * H, H), fmi2OK);
    }
    let in3 = allocations(|| {
        for k in warm..warm + n {
            assert_eq!(f3.step(k as f64 * H, H), fmi3OK);
        }
    });
    let in2 = allocations(|| {
        for k in warm..warm + n {
            assert_eq!(f2.step(k as f64 * H, H), fmi2OK);
        }
    });
    assert!(
        in3 <= in2,
        "fmi3DoStep: {in3} allocations, fmi2DoStep: {in2}"
    );
    let of = |t: VarType| -> Vec<u32> {
        variables::outputs()
            .filter(|v| v.var_type == t)
            .map(|v| v.vr)
            .collect()
    };
    let (reals, ints, bools) = (
        of(VarType::Real),
        of(VarType::Integer),
        of(VarType::Boolean),
    );
    let mut r = vec![0.0; reals.len() + 1];
    let mut i = vec![0; ints.len()];
    let mut b = vec![0u8; bools.len()];
    let mut with_time = reals.clone();
    with_time.push(0);
    let in_get = allocations(|| unsafe {
        assert_eq!(
            fmi3GetFloat64(
                f3.c,
                reals.as_ptr(),
                reals.len(),
                r.as_mut_ptr(),
                reals.len()
            ),
            fmi3OK
        );
        assert_eq!(
            fmi3GetFloat64(
                f3.c,
                with_time.as_ptr(),
                with_time.len(),
                r.as_mut_ptr(),
                r.len()
            ),
            fmi3OK
        );
        assert_eq!(
            fmi3GetInt32(f3.c, ints.as_ptr(), ints.len(), i.as_mut_ptr(), i.len()),
            fmi3OK
        );
        assert_eq!(
            fmi3GetBoolean(f3.c, bools.as_ptr(), bools.len(), b.as_mut_ptr(), b.len()),
            fmi3OK
        );
    });
    assert_eq!(in_get, 0);
}

#[test]
fn the_time_is_kept_exactly_through_steps_refusals_states_and_reset() {
    // FMI 3.0's time bookkeeping, independently of the test above: `time` (value reference
    // 0) and lastSuccessfulTime agree after every call and advance by exactly t + h
    let f = Fmu3::new();
    let now = |f: &Fmu3| f.get_f64(&[0]).unwrap()[0];
    assert_eq!(f.enter_init(None, 2.5, None), fmi3OK);
    assert_eq!(now(&f), 2.5);
    assert_eq!(unsafe { fmi3ExitInitializationMode(f.c) }, fmi3OK);
    assert_eq!(now(&f), 2.5);
    let mut t = 2.5;
    for h in [1e-3, 3.7e-3, 5e-4, 1e-2, 2e-3, 1e-3 / 3.0] {
        let out = f.step_out(t, h);
        assert_eq!(out.status, fmi3OK);
        assert!(!out.early_return);
        assert_eq!(out.last_successful_time.to_bits(), (t + h).to_bits());
        t += h;
        assert_eq!(now(&f).to_bits(), t.to_bits());
    }
    // refusals change nothing and report the time as it is
    for (from, h, why) in [
        (t + 1e-3, 1e-3, "does not match the FMU time"),
        (t, -1e-3, "must be finite and > 0"),
        (t, f64::NAN, "must be finite and > 0"),
        (t, 1e15, "is refused: one step covers at most"),
    ] {
        let out = f.step_out(from, h);
        assert_eq!(out.status, fmi3Error, "{why}");
        assert_eq!(out.last_successful_time.to_bits(), t.to_bits(), "{why}");
        assert_eq!(now(&f).to_bits(), t.to_bits(), "{why}");
        assert!(f.log.contains(why), "{why}: {}", f.log.text());
    }
    // a saved state carries its time; the master goes on from there
    let saved = f.get_state();
    let t_saved = t;
    let out = f.step_out(t, 0.05);
    assert_eq!(
        out.last_successful_time.to_bits(),
        (t_saved + 0.05).to_bits()
    );
    assert_eq!(unsafe { fmi3SetFMUState(f.c, saved) }, fmi3OK);
    assert_eq!(now(&f).to_bits(), t_saved.to_bits());
    let late = f.step_out(t_saved + 0.05, 1e-3);
    assert_eq!(
        late.status, fmi3Error,
        "the restored instance is at the saved time"
    );
    let out = f.step_out(t_saved, 1e-3);
    assert_eq!(out.status, fmi3OK);
    assert_eq!(
        out.last_successful_time.to_bits(),
        (t_saved + 1e-3).to_bits()
    );
    f.free_state(saved);
    // reset: back to instantiated, and a new start time
    assert_eq!(unsafe { fmi3Reset(f.c) }, fmi3OK);
    assert_eq!(f.enter_init(None, 0.0, Some(1.0)), fmi3OK);
    assert_eq!(now(&f), 0.0);
    assert_eq!(unsafe { fmi3ExitInitializationMode(f.c) }, fmi3OK);
    let out = f.step_out(0.0, 0.25);
    assert_eq!(out.last_successful_time, 0.25);
    assert_eq!(now(&f), 0.25);
}
