//! In-process tests of the FMI 2.0 Model Exchange C ABI of KayakErgometer: the state
//! machine (instantiated → initialization → event mode ⇄ continuous-time mode), the
//! functions of the other interface, NULL arrays, wrong sizes, non-finite values, unknown
//! value references, the refused configurations, FMU states, a short run with event
//! handling, and no allocation on the solver's path. Every refusal is fmi2Error with a log
//! line, and the instance keeps working.

#![allow(non_upper_case_globals)]

use crate::fmi2_common;

use std::ptr;

use fmi2_common::*;
use kayak_ergometer::fmi2::*;
use kayak_ergometer::simulation::{ME_NOMINALS, ME_NX, ME_NZ};
use kayak_ergometer::variables;

use crate::alloc_counter::allocations;

/// A Model Exchange instance with the default resources.
fn me_fmu() -> Fmu {
    let (_dir, uri) = resources();
    Fmu::with(Some(&uri), variables::guid(), fmi2ModelExchange, true).expect("instantiate")
}

fn derivatives(f: &Fmu) -> Result<[f64; ME_NX], fmi2Status> {
    let mut d = [0.0; ME_NX];
    match unsafe { fmi2GetDerivatives(f.c, d.as_mut_ptr(), ME_NX) } {
        fmi2OK => Ok(d),
        s => Err(s),
    }
}

fn indicators(f: &Fmu) -> Result<[f64; ME_NZ], fmi2Status> {
    let mut z = [0.0; ME_NZ];
    match unsafe { fmi2GetEventIndicators(f.c, z.as_mut_ptr(), ME_NZ) } {
        fmi2OK => Ok(z),
        s => Err(s),
    }
}

fn states(f: &Fmu) -> Result<[f64; ME_NX], fmi2Status> {
    let mut x = [0.0; ME_NX];
    match unsafe { fmi2GetContinuousStates(f.c, x.as_mut_ptr(), ME_NX) } {
        fmi2OK => Ok(x),
        s => Err(s),
    }
}

fn set_states(f: &Fmu, x: &[f64]) -> fmi2Status {
    unsafe { fmi2SetContinuousStates(f.c, x.as_ptr(), x.len()) }
}

fn new_discrete_states(f: &Fmu) -> Result<fmi2EventInfo, fmi2Status> {
    let mut info = fmi2EventInfo::default();
    match unsafe { fmi2NewDiscreteStates(f.c, &mut info) } {
        fmi2OK => Ok(info),
        s => Err(s),
    }
}

fn completed(f: &Fmu) -> fmi2Status {
    let (mut ev, mut term) = (fmi2True, fmi2True);
    let s = unsafe { fmi2CompletedIntegratorStep(f.c, fmi2True, &mut ev, &mut term) };
    if s == fmi2OK {
        assert_eq!((ev, term), (fmi2False, fmi2False));
    }
    s
}

/// Asserts that `status` is fmi2Error and that a new log line contains `needle`.
fn refused(f: &Fmu, status: fmi2Status, needle: &str) {
    let lines = f.log.take();
    assert_eq!(
        status, fmi2Error,
        "expected fmi2Error for '{needle}': {lines:?}"
    );
    assert!(
        lines
            .iter()
            .any(|l| l.status == fmi2Error && l.message.contains(needle)),
        "no error line with '{needle}': {lines:?}"
    );
}

/// Initialised and in continuous-time mode.
pub(crate) fn running() -> Fmu {
    let f = me_fmu();
    f.init();
    let info = new_discrete_states(&f).unwrap();
    assert_eq!(
        info,
        fmi2EventInfo::default(),
        "no event at the consistent start"
    );
    assert_eq!(unsafe { fmi2EnterContinuousTimeMode(f.c) }, fmi2OK);
    f.log.take();
    f
}

#[test]
fn calls_in_the_wrong_state_are_refused() {
    let f = me_fmu();
    let mut d = [0.0; ME_NX];
    // Instantiated
    refused(
        &f,
        derivatives(&f).unwrap_err(),
        "fmi2GetDerivatives: not allowed in state Instantiated",
    );
    refused(
        &f,
        unsafe { fmi2SetTime(f.c, 0.1) },
        "fmi2SetTime: not allowed in state Instantiated",
    );
    refused(
        &f,
        new_discrete_states(&f).unwrap_err(),
        "not allowed in state Instantiated",
    );
    refused(
        &f,
        unsafe { fmi2EnterEventMode(f.c) },
        "fmi2EnterEventMode: not allowed",
    );
    refused(
        &f,
        completed(&f),
        "fmi2CompletedIntegratorStep: not allowed",
    );
    refused(
        &f,
        indicators(&f).unwrap_err(),
        "fmi2GetEventIndicators: not allowed",
    );
    assert_eq!(
        unsafe { fmi2GetNominalsOfContinuousStates(f.c, d.as_mut_ptr(), ME_NX) },
        fmi2OK
    );
    assert_eq!(d, ME_NOMINALS);
    // the Co-Simulation functions belong to the other interface
    refused(&f, f.step(0.0, 1e-3), "a Co-Simulation function");
    let (vr0, order, x) = (vr("task.paddle.x"), 1, 0.0);
    refused(
        &f,
        unsafe { fmi2SetRealInputDerivatives(f.c, &vr0, 1, &order, &x) },
        "a Co-Simulation function",
    );
    // InitializationMode: states and indicators of the provisional start, no derivatives
    assert_eq!(f.setup(None, 0.0, None), fmi2OK);
    assert_eq!(unsafe { fmi2EnterInitializationMode(f.c) }, fmi2OK);
    let x0 = states(&f).unwrap();
    assert_eq!(x0[0], f.get_real(&[vr("trolley.position")]).unwrap()[0]);
    // the consistent start: no indicator positive (the left pulley starts at the shaft
    // speed and lets go at once: its catch indicator is 0, not armed)
    let z = indicators(&f).unwrap();
    assert!(z.iter().all(|z| *z <= 0.0), "{z:?}");
    refused(
        &f,
        derivatives(&f).unwrap_err(),
        "not allowed in state InitializationMode",
    );
    refused(
        &f,
        set_states(&f, &x0),
        "not allowed in state InitializationMode",
    );
    assert_eq!(unsafe { fmi2ExitInitializationMode(f.c) }, fmi2OK);
    // EventMode
    refused(
        &f,
        set_states(&f, &x0),
        "fmi2SetContinuousStates: not allowed in state EventMode",
    );
    refused(&f, completed(&f), "not allowed in state EventMode");
    assert!(derivatives(&f).is_ok());
    assert_eq!(unsafe { fmi2EnterEventMode(f.c) }, fmi2OK);
    assert_eq!(unsafe { fmi2EnterContinuousTimeMode(f.c) }, fmi2OK);
    // ContinuousTimeMode
    refused(
        &f,
        new_discrete_states(&f).unwrap_err(),
        "not allowed in state ContinuousTimeMode",
    );
    refused(
        &f,
        unsafe { fmi2EnterContinuousTimeMode(f.c) },
        "not allowed in state ContinuousTimeMode",
    );
    let mut st = fmi2OK;
    refused(
        &f,
        unsafe { fmi2GetStatus(f.c, fmi2DoStepStatus, &mut st) },
        "a Co-Simulation function",
    );
    // parameters are fixed after initialisation; inputs may be set (and are unused)
    refused(
        &f,
        f.set_real(&[vr("athlete.mass")], &[80.0]),
        "athlete.mass is a parameter",
    );
    refused(
        &f,
        f.set_real(&[vr("brake.p1")], &[0.1]),
        "brake.p1 is a parameter",
    );
    assert_eq!(f.set_real(&[vr("task.paddle.x")], &[0.1]), fmi2OK);
    assert_eq!(completed(&f), fmi2OK);
    assert_eq!(unsafe { fmi2Terminate(f.c) }, fmi2OK);
    // Terminated: values can be read, nothing advanced
    assert!(derivatives(&f).is_ok() && states(&f).is_ok());
    refused(
        &f,
        unsafe { fmi2SetTime(f.c, 1.0) },
        "not allowed in state Terminated",
    );
    assert_eq!(unsafe { fmi2Reset(f.c) }, fmi2OK);
    refused(
        &f,
        derivatives(&f).unwrap_err(),
        "not allowed in state Instantiated",
    );
}

#[test]
fn model_exchange_functions_on_a_co_simulation_instance_are_refused() {
    let f = Fmu::new();
    f.init();
    f.log.take();
    let mut x = [0.0; ME_NX];
    refused(
        &f,
        unsafe { fmi2SetTime(f.c, 0.1) },
        "a Model Exchange function",
    );
    refused(
        &f,
        derivatives(&f).unwrap_err(),
        "a Model Exchange function",
    );
    refused(
        &f,
        unsafe { fmi2GetContinuousStates(f.c, x.as_mut_ptr(), ME_NX) },
        "a Model Exchange function",
    );
    refused(
        &f,
        new_discrete_states(&f).unwrap_err(),
        "a Model Exchange function",
    );
    refused(
        &f,
        unsafe { fmi2EnterEventMode(f.c) },
        "a Model Exchange function",
    );
    assert_eq!(f.step(0.0, 1e-3), fmi2OK, "{}", f.log.text());
}

#[test]
fn null_arrays_wrong_sizes_and_bad_values_are_refused() {
    let f = running();
    let mut d = [0.0; 8];
    unsafe {
        refused(
            &f,
            fmi2GetDerivatives(f.c, ptr::null_mut(), ME_NX),
            "derivatives is NULL",
        );
        refused(
            &f,
            fmi2GetDerivatives(f.c, d.as_mut_ptr(), 3),
            "nx = 3, but the model has 4",
        );
        refused(
            &f,
            fmi2GetDerivatives(f.c, ptr::null_mut(), 0),
            "nx = 0, but the model has 4",
        );
        refused(
            &f,
            fmi2GetEventIndicators(f.c, ptr::null_mut(), ME_NZ),
            "eventIndicators is NULL",
        );
        refused(
            &f,
            fmi2GetEventIndicators(f.c, d.as_mut_ptr(), 5),
            "ni = 5, but the model has 3",
        );
        refused(
            &f,
            fmi2GetContinuousStates(f.c, d.as_mut_ptr(), 2),
            "nx = 2",
        );
        refused(
            &f,
            fmi2GetContinuousStates(f.c, ptr::null_mut(), ME_NX),
            "x is NULL",
        );
        refused(
            &f,
            fmi2GetNominalsOfContinuousStates(f.c, d.as_mut_ptr(), 1),
            "nx = 1",
        );
        refused(
            &f,
            fmi2GetNominalsOfContinuousStates(f.c, ptr::null_mut(), ME_NX),
            "x_nominal is NULL",
        );
        refused(
            &f,
            fmi2SetContinuousStates(f.c, ptr::null(), ME_NX),
            "x is NULL",
        );
        refused(&f, fmi2SetContinuousStates(f.c, d.as_ptr(), 5), "nx = 5");
        let (mut a, mut b) = (0, 0);
        refused(
            &f,
            fmi2CompletedIntegratorStep(f.c, 1, ptr::null_mut(), &mut b),
            "enterEventMode is NULL",
        );
        refused(
            &f,
            fmi2CompletedIntegratorStep(f.c, 1, &mut a, ptr::null_mut()),
            "terminateSimulation is NULL",
        );
        refused(&f, fmi2SetTime(f.c, f64::NAN), "time NaN is not finite");
        refused(&f, fmi2SetTime(f.c, f64::INFINITY), "is not finite");
        assert_eq!(fmi2EnterEventMode(f.c), fmi2OK);
        refused(
            &f,
            fmi2NewDiscreteStates(f.c, ptr::null_mut()),
            "fmi2eventInfo is NULL",
        );
        assert_eq!(fmi2EnterContinuousTimeMode(f.c), fmi2OK);
    }
    let x0 = states(&f).unwrap();
    refused(
        &f,
        set_states(&f, &[x0[0], f64::NAN, x0[2], x0[3]]),
        "x[1] = NaN refused",
    );
    assert_eq!(states(&f).unwrap(), x0, "a refused call changes nothing");
    let mut v = [0.0];
    refused(
        &f,
        unsafe { fmi2GetReal(f.c, &99_999, 1, v.as_mut_ptr()) },
        "unknown value reference 99999",
    );
    // NULL component: fmi2Error, nothing to log to
    assert_eq!(
        unsafe { fmi2GetDerivatives(ptr::null_mut(), d.as_mut_ptr(), 4) },
        fmi2Error
    );
    assert_eq!(unsafe { fmi2SetTime(ptr::null_mut(), 0.0) }, fmi2Error);
    // still working
    assert!(derivatives(&f).is_ok());
    assert_eq!(completed(&f), fmi2OK);
}

#[test]
fn unsupported_configurations_are_refused_at_exit_initialization() {
    for (name, value) in [("rope.model", 1), ("task.source", 1)] {
        let f = me_fmu();
        assert_eq!(f.setup(None, 0.0, None), fmi2OK);
        assert_eq!(unsafe { fmi2EnterInitializationMode(f.c) }, fmi2OK);
        assert_eq!(f.set_integer(&[vr(name)], &[value]), fmi2OK);
        refused(&f, unsafe { fmi2ExitInitializationMode(f.c) }, name);
        // the master can correct it
        assert_eq!(f.set_integer(&[vr(name)], &[0]), fmi2OK);
        assert_eq!(
            unsafe { fmi2ExitInitializationMode(f.c) },
            fmi2OK,
            "{}",
            f.log.text()
        );
        assert!(new_discrete_states(&f).is_ok());
    }
}

#[test]
fn outputs_follow_the_time_and_states_set() {
    let f = running();
    let x = [0.25, 0.5, 10.0, states(&f).unwrap()[3]];
    assert_eq!(unsafe { fmi2SetTime(f.c, 0.05) }, fmi2OK);
    assert_eq!(set_states(&f, &x), fmi2OK);
    let d = derivatives(&f).unwrap();
    let names = [
        "trolley.position",
        "trolley.velocity",
        "trolley.acceleration",
        "brake.shaft.angle",
        "brake.shaft.speed",
        "brake.shaft.acceleration",
    ];
    let vrs: Vec<u32> = names.iter().map(|n| vr(n)).collect();
    let o = f.get_real(&vrs).unwrap();
    assert_eq!(o, vec![x[0], x[1], d[1], x[2], d[2], d[3]]);
}

/// A small master: explicit midpoint steps of `h`, event handling on a sign change of an
/// indicator (located by bisection to 1e-10 s). Returns the switch times.
pub(crate) fn midpoint_run(f: &Fmu, t_end: f64, h: f64) -> Vec<f64> {
    midpoint_run_observed(f, t_end, h, |_, _| {})
}

/// [`midpoint_run`], calling `observe(t, after_event)` at every accepted point (after the
/// event update and the return to continuous-time mode when there was an event).
pub(crate) fn midpoint_run_observed(
    f: &Fmu,
    t_end: f64,
    h: f64,
    mut observe: impl FnMut(f64, bool),
) -> Vec<f64> {
    let mut t = 0.0;
    let mut switches = Vec::new();
    let mut z0 = indicators(f).unwrap();
    let step = |t: f64, x: &[f64; ME_NX], h: f64| {
        assert_eq!(unsafe { fmi2SetTime(f.c, t) }, fmi2OK);
        assert_eq!(set_states(f, x), fmi2OK);
        let d = derivatives(f).unwrap();
        let xm: [f64; ME_NX] = std::array::from_fn(|k| x[k] + 0.5 * h * d[k]);
        assert_eq!(unsafe { fmi2SetTime(f.c, t + 0.5 * h) }, fmi2OK);
        assert_eq!(set_states(f, &xm), fmi2OK);
        let dm = derivatives(f).unwrap();
        let x1: [f64; ME_NX] = std::array::from_fn(|k| x[k] + h * dm[k]);
        assert_eq!(unsafe { fmi2SetTime(f.c, t + h) }, fmi2OK);
        assert_eq!(set_states(f, &x1), fmi2OK);
        x1
    };
    while t < t_end - 1e-12 {
        let x = states(f).unwrap();
        step(t, &x, h);
        let z1 = indicators(f).unwrap();
        let crossed = (0..ME_NZ).any(|k| (z0[k] < 0.0) != (z1[k] < 0.0));
        let mut t1 = t + h;
        if crossed {
            let (mut a, mut b) = (0.0, h);
            while b - a > 1e-10 {
                let m = 0.5 * (a + b);
                step(t, &x, m);
                let z = indicators(f).unwrap();
                if (0..ME_NZ).any(|k| (z0[k] < 0.0) != (z[k] < 0.0)) {
                    b = m;
                } else {
                    a = m;
                }
            }
            step(t, &x, b);
            t1 = t + b;
        }
        assert_eq!(completed(f), fmi2OK);
        if crossed {
            assert_eq!(unsafe { fmi2EnterEventMode(f.c) }, fmi2OK);
            let info = new_discrete_states(f).unwrap();
            if info.valuesOfContinuousStatesChanged == fmi2True {
                switches.push(t1);
            }
            assert_eq!(info.newDiscreteStatesNeeded, fmi2False);
            assert_eq!(unsafe { fmi2EnterContinuousTimeMode(f.c) }, fmi2OK);
        }
        t = t1;
        observe(t, crossed);
        z0 = indicators(f).unwrap();
    }
    switches
}

#[test]
fn a_small_master_finds_the_co_simulation_switches() {
    let f = running();
    let me = midpoint_run(&f, 1.5, 1e-4);
    assert!(
        f.log.contains("air-brake mode"),
        "switches are logged under logEvents"
    );
    let cs = Fmu::new();
    cs.init();
    let mut t = 0.0;
    while t < 1.5 - 1e-12 {
        assert_eq!(cs.step(t, 1e-3), fmi2OK);
        t += 1e-3;
    }
    let cs_times: Vec<f64> = cs
        .log
        .take()
        .iter()
        .filter_map(|l| {
            let m = l.message.strip_prefix("t = ")?;
            m.contains("air-brake mode")
                .then(|| m.split(' ').next()?.parse().ok())?
        })
        .collect();
    assert!(cs_times.len() >= 4, "{cs_times:?}");
    assert_eq!(me.len(), cs_times.len(), "ME {me:?} CS {cs_times:?}");
    // explicit midpoint steps of 0.1 ms and bisection to 1e-10 s: measured 2.9e-9 s from
    // the Co-Simulation switch times; 1e-7 s leaves a factor 35 for another platform's
    // roundoff
    for (a, b) in me.iter().zip(&cs_times) {
        assert!((a - b).abs() < 1e-7, "ME {a} CS {b}");
    }
}

#[test]
fn fmu_states_round_trip_and_the_other_interface_is_refused() {
    let f = running();
    midpoint_run(&f, 0.2, 1e-3);
    let mut s: fmi2FMUstate = ptr::null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(f.c, &mut s) }, fmi2OK);
    let (x0, d0, z0) = (
        states(&f).unwrap(),
        derivatives(&f).unwrap(),
        indicators(&f).unwrap(),
    );
    let o0 = f.get_real(&[vr("joint.hipFlexionRight.torque")]).unwrap();
    midpoint_run(&f, 0.7, 1e-3);
    assert_ne!(states(&f).unwrap(), x0);
    assert_eq!(
        unsafe { fmi2SetFMUstate(f.c, s) },
        fmi2OK,
        "{}",
        f.log.text()
    );
    assert_eq!(states(&f).unwrap(), x0);
    assert_eq!(derivatives(&f).unwrap(), d0);
    assert_eq!(indicators(&f).unwrap(), z0);
    assert_eq!(
        f.get_real(&[vr("joint.hipFlexionRight.torque")]).unwrap(),
        o0
    );
    // serialised and restored into another Model Exchange instance
    let mut size = 0;
    assert_eq!(
        unsafe { fmi2SerializedFMUstateSize(f.c, s, &mut size) },
        fmi2OK
    );
    let mut bytes = vec![0 as fmi2Byte; size];
    assert_eq!(
        unsafe { fmi2SerializeFMUstate(f.c, s, bytes.as_mut_ptr(), size) },
        fmi2OK
    );
    let g = running();
    let mut s2: fmi2FMUstate = ptr::null_mut();
    assert_eq!(
        unsafe { fmi2DeSerializeFMUstate(g.c, bytes.as_ptr(), size, &mut s2) },
        fmi2OK
    );
    assert_eq!(
        unsafe { fmi2SetFMUstate(g.c, s2) },
        fmi2OK,
        "{}",
        g.log.text()
    );
    assert_eq!(derivatives(&g).unwrap(), d0);
    // a Co-Simulation instance refuses it
    let cs = Fmu::new();
    cs.init();
    cs.log.take();
    refused(
        &cs,
        unsafe { fmi2SetFMUstate(cs.c, s) },
        "the other interface (Model Exchange)",
    );
    unsafe {
        assert_eq!(fmi2FreeFMUstate(f.c, &mut s), fmi2OK);
        assert_eq!(fmi2FreeFMUstate(g.c, &mut s2), fmi2OK);
    }
}

#[test]
fn the_solver_path_allocates_nothing() {
    let f = running();
    assert_eq!(
        unsafe { fmi2SetDebugLogging(f.c, fmi2False, 0, ptr::null()) },
        fmi2OK
    );
    let x0 = states(&f).unwrap();
    let vrs: Vec<u32> = variables::outputs()
        .filter(|v| v.var_type == variables::VarType::Real)
        .map(|v| v.vr)
        .collect();
    let mut out = vec![0.0; vrs.len()];
    // warm up: the first evaluation away from the start
    assert_eq!(unsafe { fmi2SetTime(f.c, 1e-3) }, fmi2OK);
    assert!(derivatives(&f).is_ok());
    let n = allocations(|| {
        for k in 2..100 {
            let t = k as f64 * 1e-3;
            let x = [x0[0] + 1e-3 * t, x0[1], x0[2] + t, x0[3]];
            let mut d = [0.0; ME_NX];
            let mut z = [0.0; ME_NZ];
            let (mut ev, mut term) = (0, 0);
            unsafe {
                assert_eq!(fmi2SetTime(f.c, t), fmi2OK);
                assert_eq!(fmi2SetContinuousStates(f.c, x.as_ptr(), ME_NX), fmi2OK);
                assert_eq!(fmi2GetDerivatives(f.c, d.as_mut_ptr(), ME_NX), fmi2OK);
                assert_eq!(fmi2GetEventIndicators(f.c, z.as_mut_ptr(), ME_NZ), fmi2OK);
                assert_eq!(
                    fmi2CompletedIntegratorStep(f.c, 1, &mut ev, &mut term),
                    fmi2OK
                );
                assert_eq!(
                    fmi2GetReal(f.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()),
                    fmi2OK
                );
            }
        }
    });
    assert_eq!(n, 0);
}

/// The indicators' documented meaning (docs/MODEL.md sections 7 and 11), from the outputs:
/// per mode the values g_k of the speed indicators, and the band b_k = ME_ARM_FRACTION · s
/// of each (s = 1 + |φ̇_R| + |φ̇_L| + |ω|).
fn speed_indicators(mode: i32, r: f64, l: f64, w: f64) -> [Option<(f64, f64)>; ME_NZ] {
    use kayak_ergometer::simulation::ME_ARM_FRACTION;
    let b = ME_ARM_FRACTION * (1.0 + r.abs() + l.abs() + w.abs());
    match mode {
        0 => [Some((r - w, b)), Some((l - w, b)), Some((-w, b))],
        1 => [None, Some((-r, b)), Some((l - r, b))],
        2 => [None, Some((-l, b)), Some((r - l, b))],
        3 => [Some((r, b)), Some((l, b)), None],
        m => panic!("mode {m}"),
    }
}

#[test]
fn each_indicator_has_its_documented_sign_and_arms_only_below_its_band() {
    // An independent check through the C API of what `model_exchange.rs` checks on the
    // physics: a midpoint master over 1.5 s (the switches of the run above), and at every
    // accepted point the indicators against their definitions from the outputs.
    let f = running();
    let (vm, vr_, vl, vw) = (
        vr("brake.mode"),
        vr("brake.pulleyRight.speed"),
        vr("brake.pulleyLeft.speed"),
        vr("brake.shaft.speed"),
    );
    // per indicator: Some(true) armed (z = g), Some(false) not armed (z = g − b)
    let mut armed: [Option<bool>; ME_NZ] = [None; ME_NZ];
    let (mut armings, mut checked) = (0, 0);
    let observe = |t: f64, armed: &mut [Option<bool>; ME_NZ], after_event: bool| -> usize {
        let z = indicators(&f).unwrap();
        let mode = f.get_integer(&[vm]).unwrap()[0];
        let o = f.get_real(&[vr_, vl, vw]).unwrap();
        let x = states(&f).unwrap();
        if mode == 0 {
            assert_eq!(o[2], x[3], "free: the output shaft speed is the state");
        }
        let mut newly = 0;
        for (k, want) in speed_indicators(mode, o[0], o[1], o[2])
            .into_iter()
            .enumerate()
        {
            let Some((g, b)) = want else {
                if mode == 3 {
                    assert!(
                        z[k] <= -1.0 + 1e-12,
                        "stopped: the third indicator is -1: {z:?}"
                    );
                } else {
                    // the clutch indicator −(I29 φ̈_i − τ29): negative while the pulley drives
                    assert!(z[k] < 0.0, "t = {t}: clutch indicator {z:?}");
                }
                armed[k] = None;
                continue;
            };
            let tol = 1e-9 * (1.0 + o[0].abs() + o[1].abs() + o[2].abs());
            let is_armed = if (z[k] - g).abs() <= tol {
                true
            } else if (z[k] - (g - b)).abs() <= tol {
                false
            } else {
                panic!(
                    "t = {t}, mode {mode}: indicator {k} = {} is neither g = {g} nor g - b = {}",
                    z[k],
                    g - b
                )
            };
            if after_event {
                // restart away from zero: every indicator at least half a band below it
                assert!(
                    z[k] <= -0.5 * b,
                    "t = {t}: indicator {k} = {} after the event",
                    z[k]
                );
            } else if g < -b - tol {
                // a value below the band seen on the trajectory arms the indicator
                assert!(
                    is_armed,
                    "t = {t}: indicator {k} at g = {g} < -b = {} not armed",
                    -b
                );
                if armed[k] == Some(false) {
                    newly += 1;
                }
            } else if let Some(prev) = armed[k] {
                // between events an indicator only ever arms, and only below −b
                assert!(
                    !prev || is_armed,
                    "t = {t}: indicator {k} disarmed without an event"
                );
                if !prev && is_armed {
                    assert!(
                        g < -b,
                        "t = {t}: indicator {k} armed at g = {g} > -b = {}",
                        -b
                    );
                    newly += 1;
                }
            }
            armed[k] = Some(is_armed);
        }
        newly
    };
    observe(0.0, &mut armed, true);
    let switches = midpoint_run_observed(&f, 1.5, 1e-4, |t, after_event| {
        if after_event {
            observe(t, &mut armed, true);
            // a second event update at the same point switches nothing (nothing is armed
            // that sits at zero)
            assert_eq!(unsafe { fmi2EnterEventMode(f.c) }, fmi2OK);
            let again = new_discrete_states(&f).unwrap();
            assert_eq!(again.valuesOfContinuousStatesChanged, fmi2False, "t = {t}");
            assert_eq!(unsafe { fmi2EnterContinuousTimeMode(f.c) }, fmi2OK);
        } else {
            armings += observe(t, &mut armed, false);
        }
        checked += 1;
    });
    let events = switches.len();
    assert!(events >= 4, "{events} switches");
    // indicators that restarted unarmed did arm later in the run
    assert!(armings >= 1, "{armings} armings for {events} switches");
    println!("{events} switches, {armings} armings seen, {checked} points checked");
    assert!(checked > 10_000);
}
