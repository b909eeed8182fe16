//! In-process tests of the FMI 2.0 C ABI: instantiation (GUID, type, resources), the
//! Co-Simulation state machine, NULL pointers, status queries, logging and the panic
//! boundary. The exported functions are called through their C signatures.

use crate::fmi2_common;

use std::ffi::{CStr, CString};
use std::ptr;

use fmi2_common::*;
use kayak_ergometer::ffi::boundary;
use kayak_ergometer::fmi2::*;
use kayak_ergometer::fmu_core::{Instance, State};
use kayak_ergometer::variables::ModelKind;
use kayak_ergometer::{variables, Params};

#[test]
fn platform_and_version() {
    unsafe {
        assert_eq!(
            CStr::from_ptr(fmi2GetTypesPlatform()).to_str().unwrap(),
            "default"
        );
        assert_eq!(CStr::from_ptr(fmi2GetVersion()).to_str().unwrap(), "2.0");
    }
}

#[test]
fn instantiate_with_the_right_guid_reads_the_resources() {
    let mut p = Params::default();
    p.athlete.mass = 81.5;
    let (_dir, uri) = custom_resources("mass with space", &p);
    let fmu = Fmu::with(Some(&uri), variables::guid(), fmi2CoSimulation, true).unwrap();
    assert!(!fmu.log.contains("built-in default"), "{}", fmu.log.text());
    unsafe { fmi2EnterInitializationMode(fmu.c) };
    assert_eq!(fmu.get_real(&[vr("athlete.mass")]).unwrap(), vec![81.5]);
    // fmi2Reset goes back to the resource defaults, not to Params::default().
    assert_eq!(fmu.set_real(&[vr("athlete.mass")], &[70.0]), fmi2OK);
    assert_eq!(unsafe { fmi2Reset(fmu.c) }, fmi2OK);
    unsafe { fmi2EnterInitializationMode(fmu.c) };
    assert_eq!(fmu.get_real(&[vr("athlete.mass")]).unwrap(), vec![81.5]);
}

#[test]
fn a_wrong_guid_gives_null_and_a_log_line() {
    let log = Fmu::with(
        None,
        "{00000000-0000-0000-0000-000000000000}",
        fmi2CoSimulation,
        false,
    )
    .err()
    .expect("NULL");
    assert!(log.contains("GUID"), "{}", log.text());
    assert_eq!(log.take()[0].status, fmi2Error);
}

#[test]
fn model_exchange_is_refused_by_the_split_models_and_other_types() {
    let (_dir, uri) = resources();
    for kind in [ModelKind::Paddler, ModelKind::Ergometer] {
        let log = Fmu::with(
            Some(&uri),
            variables::guid_of(kind),
            fmi2ModelExchange,
            true,
        )
        .err()
        .expect("NULL");
        assert!(log.contains("Co-Simulation only"), "{}", log.text());
    }
    let log = Fmu::with(Some(&uri), variables::guid(), 7, true)
        .err()
        .expect("NULL");
    assert!(log.contains("fmuType 7 is not supported"), "{}", log.text());
    // the monolith provides it
    assert!(Fmu::with(Some(&uri), variables::guid(), fmi2ModelExchange, true).is_ok());
}

#[test]
fn null_arguments_of_instantiate_give_null() {
    let log = Log::default();
    let cb = callbacks(&log);
    let guid = CString::new(variables::guid()).unwrap();
    unsafe {
        assert!(fmi2Instantiate(
            ptr::null(),
            fmi2CoSimulation,
            guid.as_ptr(),
            ptr::null(),
            &*cb,
            0,
            1
        )
        .is_null());
        assert!(log.contains("instanceName is NULL"));
        let name = CString::new("x").unwrap();
        assert!(fmi2Instantiate(
            name.as_ptr(),
            fmi2CoSimulation,
            ptr::null(),
            ptr::null(),
            &*cb,
            0,
            1
        )
        .is_null());
        assert!(log.contains("fmuGUID is NULL"));
        assert!(fmi2Instantiate(
            name.as_ptr(),
            fmi2CoSimulation,
            guid.as_ptr(),
            ptr::null(),
            ptr::null(),
            0,
            1
        )
        .is_null());
    }
}

#[test]
fn missing_or_bad_resources_fall_back_to_the_defaults_with_a_warning() {
    for res in [
        None,
        Some("http://example.org/resources"),
        Some("file:///nonexistent/resources"),
    ] {
        let fmu = Fmu::with(res, variables::guid(), fmi2CoSimulation, true).unwrap();
        let lines = fmu.log.take();
        assert!(
            lines.iter().any(|l| l.status == fmi2Warning
                && l.category == "logStatusWarning"
                && l.message.contains("built-in default")),
            "{res:?}: {lines:?}"
        );
        unsafe { fmi2EnterInitializationMode(fmu.c) };
        assert_eq!(
            fmu.get_real(&[vr("athlete.mass")]).unwrap(),
            vec![Params::default().athlete.mass]
        );
    }
    // An invalid parameter file is refused too.
    let mut p = Params::default();
    p.athlete.mass = -1.0;
    let (_d, uri) = custom_resources("invalid", &p);
    let fmu = Fmu::with(Some(&uri), variables::guid(), fmi2CoSimulation, true).unwrap();
    assert!(fmu.log.contains("athlete.mass"), "{}", fmu.log.text());
}

#[test]
fn illegal_calls_name_the_function_and_the_state() {
    let fmu = Fmu::new();
    let cases: [(&str, fmi2Status); 5] = [
        ("fmi2DoStep", fmu.step(0.0, 1e-3)),
        ("fmi2ExitInitializationMode", unsafe {
            fmi2ExitInitializationMode(fmu.c)
        }),
        ("fmi2Terminate", unsafe { fmi2Terminate(fmu.c) }),
        (
            "fmi2GetReal",
            fmu.get_real(&[vr("trolley.position")]).unwrap_err(),
        ),
        ("fmi2CancelStep", unsafe { fmi2CancelStep(fmu.c) }),
    ];
    for (f, s) in cases {
        assert_eq!(s, fmi2Error, "{f}");
        assert!(
            fmu.log
                .contains(&format!("{f}: not allowed in state Instantiated")),
            "{f}: {}",
            fmu.log.text()
        );
    }
    unsafe { fmi2EnterInitializationMode(fmu.c) };
    assert_eq!(fmu.setup(None, 0.0, None), fmi2Error);
    assert!(fmu
        .log
        .contains("fmi2SetupExperiment: not allowed in state InitializationMode"));
    assert_eq!(unsafe { fmi2EnterInitializationMode(fmu.c) }, fmi2Error);
    assert_eq!(unsafe { fmi2ExitInitializationMode(fmu.c) }, fmi2OK);
    assert_eq!(fmu.step(0.0, 1e-3), fmi2OK);
    assert_eq!(unsafe { fmi2Terminate(fmu.c) }, fmi2OK);
    assert_eq!(fmu.step(1e-3, 1e-3), fmi2Error);
    assert!(fmu
        .log
        .contains("fmi2DoStep: not allowed in state Terminated"));
    // Values stay readable after termination.
    assert!(fmu.get_real(&[vr("trolley.position")]).is_ok());
    assert_eq!(unsafe { fmi2Reset(fmu.c) }, fmi2OK);
    fmu.init();
}

#[test]
fn null_pointers_never_crash() {
    let n = ptr::null_mut();
    let mut x = 0.0;
    let mut i = 0;
    let mut st = fmi2OK;
    let vr = [vr("trolley.position")];
    unsafe {
        fmi2FreeInstance(n);
        assert_eq!(fmi2SetDebugLogging(n, 1, 0, ptr::null()), fmi2Error);
        assert_eq!(fmi2SetupExperiment(n, 0, 0.0, 0.0, 0, 0.0), fmi2Error);
        assert_eq!(fmi2EnterInitializationMode(n), fmi2Error);
        assert_eq!(fmi2ExitInitializationMode(n), fmi2Error);
        assert_eq!(fmi2Terminate(n), fmi2Error);
        assert_eq!(fmi2Reset(n), fmi2Error);
        assert_eq!(fmi2GetReal(n, vr.as_ptr(), 1, &mut x), fmi2Error);
        assert_eq!(fmi2SetReal(n, vr.as_ptr(), 1, &x), fmi2Error);
        assert_eq!(fmi2GetInteger(n, vr.as_ptr(), 1, &mut i), fmi2Error);
        assert_eq!(fmi2SetInteger(n, vr.as_ptr(), 1, &i), fmi2Error);
        assert_eq!(fmi2GetBoolean(n, vr.as_ptr(), 1, &mut i), fmi2Error);
        assert_eq!(fmi2SetBoolean(n, vr.as_ptr(), 1, &i), fmi2Error);
        assert_eq!(fmi2GetString(n, vr.as_ptr(), 0, ptr::null_mut()), fmi2Error);
        assert_eq!(fmi2SetString(n, vr.as_ptr(), 0, ptr::null()), fmi2Error);
        assert_eq!(fmi2GetFMUstate(n, ptr::null_mut()), fmi2Error);
        assert_eq!(fmi2SetFMUstate(n, ptr::null_mut()), fmi2Error);
        assert_eq!(fmi2FreeFMUstate(n, ptr::null_mut()), fmi2Error);
        assert_eq!(
            fmi2SerializedFMUstateSize(n, ptr::null_mut(), ptr::null_mut()),
            fmi2Error
        );
        assert_eq!(
            fmi2SerializeFMUstate(n, ptr::null_mut(), ptr::null_mut(), 0),
            fmi2Error
        );
        assert_eq!(
            fmi2DeSerializeFMUstate(n, ptr::null(), 0, ptr::null_mut()),
            fmi2Error
        );
        assert_eq!(
            fmi2GetDirectionalDerivative(
                n,
                ptr::null(),
                0,
                ptr::null(),
                0,
                ptr::null(),
                ptr::null_mut()
            ),
            fmi2Error
        );
        assert_eq!(
            fmi2SetRealInputDerivatives(n, ptr::null(), 0, ptr::null(), ptr::null()),
            fmi2Error
        );
        assert_eq!(
            fmi2GetRealOutputDerivatives(n, ptr::null(), 0, ptr::null(), ptr::null_mut()),
            fmi2Error
        );
        assert_eq!(fmi2DoStep(n, 0.0, 1e-3, 0), fmi2Error);
        assert_eq!(fmi2CancelStep(n), fmi2Error);
        assert_eq!(fmi2GetStatus(n, fmi2DoStepStatus, &mut st), fmi2Error);
        assert_eq!(
            fmi2GetRealStatus(n, fmi2LastSuccessfulTime, &mut x),
            fmi2Error
        );
        assert_eq!(fmi2GetIntegerStatus(n, fmi2DoStepStatus, &mut i), fmi2Error);
        assert_eq!(fmi2GetBooleanStatus(n, fmi2Terminated, &mut i), fmi2Error);
        assert_eq!(
            fmi2GetStringStatus(n, fmi2PendingStatus, ptr::null_mut()),
            fmi2Error
        );
    }
    // With a live instance: NULL arrays with a non-zero length, NULL output pointers.
    let fmu = Fmu::new();
    fmu.init();
    unsafe {
        assert_eq!(fmi2GetReal(fmu.c, ptr::null(), 1, &mut x), fmi2Error);
        assert_eq!(
            fmi2GetReal(fmu.c, vr.as_ptr(), 1, ptr::null_mut()),
            fmi2Error
        );
        assert!(
            fmu.log.contains("fmi2GetReal: the argument value is NULL"),
            "{}",
            fmu.log.text()
        );
        assert_eq!(fmi2GetReal(fmu.c, ptr::null(), 0, ptr::null_mut()), fmi2OK);
        assert_eq!(fmi2SetReal(fmu.c, ptr::null(), 2, ptr::null()), fmi2Error);
        assert_eq!(fmi2GetFMUstate(fmu.c, ptr::null_mut()), fmi2Error);
        assert_eq!(fmi2SetFMUstate(fmu.c, ptr::null_mut()), fmi2Error);
        assert_eq!(
            fmi2SerializedFMUstateSize(fmu.c, ptr::null_mut(), ptr::null_mut()),
            fmi2Error
        );
        assert_eq!(
            fmi2DeSerializeFMUstate(fmu.c, ptr::null(), 10, ptr::null_mut()),
            fmi2Error
        );
        assert_eq!(
            fmi2GetRealStatus(fmu.c, fmi2LastSuccessfulTime, ptr::null_mut()),
            fmi2Error
        );
        assert_eq!(fmi2SetDebugLogging(fmu.c, 1, 3, ptr::null()), fmi2Error);
        let mut s: fmi2FMUstate = ptr::null_mut();
        assert_eq!(
            fmi2FreeFMUstate(fmu.c, &mut s),
            fmi2OK,
            "freeing a NULL state is a no-op"
        );
        // A foreign pointer is not taken for an FMU state.
        let mut junk = [0u64; 8];
        assert_eq!(
            fmi2SetFMUstate(fmu.c, junk.as_mut_ptr() as fmi2FMUstate),
            fmi2Error
        );
    }
    assert_eq!(fmu.step(0.0, 1e-3), fmi2OK, "the instance keeps working");
}

#[test]
fn status_queries_after_steps() {
    let fmu = Fmu::new();
    fmu.init();
    assert_eq!(fmu.step(0.0, 0.01), fmi2OK);
    let (mut st, mut b, mut i, mut s) = (fmi2Fatal, 7, 7, ptr::null());
    unsafe {
        assert_eq!(fmi2GetStatus(fmu.c, fmi2DoStepStatus, &mut st), fmi2OK);
        assert_eq!(st, fmi2OK);
        assert_eq!(fmi2GetBooleanStatus(fmu.c, fmi2Terminated, &mut b), fmi2OK);
        assert_eq!(b, fmi2False);
        assert_eq!(
            fmi2GetIntegerStatus(fmu.c, fmi2DoStepStatus, &mut i),
            fmi2Discard
        );
        assert_eq!(
            fmi2GetStringStatus(fmu.c, fmi2PendingStatus, &mut s),
            fmi2Discard
        );
        assert_eq!(
            fmi2GetStatus(fmu.c, fmi2PendingStatus, &mut st),
            fmi2Discard
        );
    }
    assert_eq!(fmu.last_successful_time(), 0.01);
}

#[test]
fn directional_derivatives_are_not_provided() {
    let fmu = Fmu::new();
    fmu.init();
    let s = unsafe {
        fmi2GetDirectionalDerivative(
            fmu.c,
            ptr::null(),
            0,
            ptr::null(),
            0,
            ptr::null(),
            ptr::null_mut(),
        )
    };
    assert_eq!(s, fmi2Error);
    assert!(fmu.log.contains("providesDirectionalDerivative=false"));
}

#[test]
fn debug_logging_categories() {
    let fmu = Fmu::new();
    fmu.log.take();
    let all = CString::new("logAll").unwrap();
    let bad = CString::new("logNothing").unwrap();
    unsafe {
        // Everything off: a warning-level message is not emitted, errors still are.
        assert_eq!(
            fmi2SetDebugLogging(fmu.c, fmi2False, 0, ptr::null()),
            fmi2OK
        );
        assert_eq!(fmu.setup(None, 0.0, None), fmi2OK);
        assert_eq!(fmu.step(0.0, 1e-3), fmi2Error);
        let lines = fmu.log.take();
        assert_eq!(lines.len(), 1, "{lines:?}");
        assert_eq!(lines[0].category, "logStatusError");
        // logAll on: the trace of the calls appears.
        let cats = [all.as_ptr()];
        assert_eq!(
            fmi2SetDebugLogging(fmu.c, fmi2True, 1, cats.as_ptr()),
            fmi2OK
        );
        fmi2EnterInitializationMode(fmu.c);
        fmi2ExitInitializationMode(fmu.c);
        assert_eq!(fmu.step(0.0, 1e-3), fmi2OK);
        assert!(fmu
            .log
            .take()
            .iter()
            .any(|l| l.category == "logAll" && l.message.contains("fmi2DoStep")));
        // An unknown category is refused.
        let cats = [bad.as_ptr()];
        assert_eq!(
            fmi2SetDebugLogging(fmu.c, fmi2True, 1, cats.as_ptr()),
            fmi2Error
        );
        assert!(fmu.log.contains("logNothing"));
    }
}

#[test]
fn the_panic_boundary_turns_a_panic_into_an_error_message() {
    let r: Result<(), String> = boundary::guard(|| panic!("deliberate panic {}", 1));
    let msg = r.unwrap_err();
    assert!(msg.contains("deliberate panic 1"), "{msg}");
    // Outside the boundary the previous hook is in force again (nothing to assert but that a
    // second guard still works).
    assert_eq!(boundary::guard(|| 3), Ok(3));
}

#[test]
fn a_poisoned_instance_refuses_every_call_but_free() {
    let log = Box::<Log>::default();
    let cb = callbacks(&log);
    let logger = callback_logger(*cb, CString::new("poisoned").unwrap(), true);
    let mut inst = Box::new(Instance::new(logger, Params::default()));
    inst.poison("fmi2DoStep", "simulated internal error");
    assert_eq!(inst.state(), State::Fatal);
    assert!(log
        .lines
        .lock()
        .unwrap()
        .iter()
        .any(|l| l.status == fmi2Fatal && l.message.contains("simulated internal error")));
    let c = Box::into_raw(inst) as fmi2Component;
    unsafe {
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), fmi2Error);
        assert_eq!(fmi2Reset(c), fmi2Error);
        assert_eq!(fmi2DoStep(c, 0.0, 1e-3, 0), fmi2Error);
        assert!(log.contains("not allowed in state Fatal"));
        fmi2FreeInstance(c);
    }
}

/// Runs only as the child of `a_caught_panic_prints_nothing_to_stderr`.
#[test]
fn panic_boundary_child() {
    if std::env::var_os("KAYAK_PANIC_CHILD").is_none() {
        return;
    }
    let r: Result<(), String> = boundary::guard(|| panic!("deliberate child panic"));
    assert!(r.unwrap_err().contains("deliberate child panic"));
    eprintln!("child done");
}

#[test]
fn a_caught_panic_prints_nothing_to_stderr() {
    let out = std::process::Command::new(std::env::current_exe().unwrap())
        .args([
            "--exact",
            "fmi2_lifecycle::panic_boundary_child",
            "--nocapture",
            "--test-threads=1",
        ])
        .env("KAYAK_PANIC_CHILD", "1")
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{stderr}");
    assert!(stderr.contains("child done"), "{stderr}");
    assert!(
        !stderr.contains("deliberate child panic"),
        "the panic was printed: {stderr}"
    );
}
