//! In-process tests of the FMI 2.0 value interface: parameters (before initialisation,
//! tunable ones at communication points, refusals), inputs, input and output derivatives,
//! fmi2SetupExperiment (tolerance, stop time) and the communication-point checks.

use crate::fmi2_common;

use std::ptr;

use fmi2_common::*;
use kayak_ergometer::fmi2::*;
use kayak_ergometer::{variables, Params};

#[test]
fn parameters_round_trip_before_initialisation() {
    let fmu = Fmu::new();
    assert_eq!(
        fmu.set_real(&[vr("athlete.mass"), vr("task.strokeRate")], &[68.0, 88.0]),
        fmi2OK
    );
    assert_eq!(
        fmu.set_integer(&[vr("task.source"), vr("ik.maxIterations")], &[1, 40]),
        fmi2OK
    );
    assert_eq!(
        fmu.set_boolean(&[vr("athlete.female")], &[fmi2True]),
        fmi2OK
    );
    unsafe { fmi2EnterInitializationMode(fmu.c) };
    assert_eq!(
        fmu.get_real(&[vr("athlete.mass"), vr("task.strokeRate")])
            .unwrap(),
        vec![68.0, 88.0]
    );
    assert_eq!(
        fmu.get_integer(&[vr("task.source"), vr("ik.maxIterations")])
            .unwrap(),
        vec![1, 40]
    );
    assert_eq!(
        fmu.get_boolean(&[vr("athlete.female")]).unwrap(),
        vec![fmi2True]
    );
    // Still settable in InitializationMode.
    assert_eq!(fmu.set_real(&[vr("trolley.mass")], &[25.0]), fmi2OK);
    assert_eq!(unsafe { fmi2ExitInitializationMode(fmu.c) }, fmi2OK);
    assert_eq!(fmu.get_real(&[vr("trolley.mass")]).unwrap(), vec![25.0]);
}

#[test]
fn every_parameter_reads_its_start_value() {
    let fmu = Fmu::new();
    unsafe { fmi2EnterInitializationMode(fmu.c) };
    for v in variables::table()
        .iter()
        .filter(|v| v.causality != variables::Causality::Output)
    {
        let got = match v.var_type {
            variables::VarType::Real => variables::Start::Real(fmu.get_real(&[v.vr]).unwrap()[0]),
            variables::VarType::Integer => {
                variables::Start::Integer(fmu.get_integer(&[v.vr]).unwrap()[0])
            }
            variables::VarType::Boolean => {
                variables::Start::Boolean(fmu.get_boolean(&[v.vr]).unwrap()[0] != 0)
            }
            variables::VarType::String => {
                let text = fmu.get_string(v.vr).unwrap();
                assert!(
                    matches!(v.start, variables::Start::String(s) if s == text),
                    "{}",
                    v.name
                );
                continue;
            }
        };
        assert_eq!(got, v.start, "{}", v.name);
    }
}

#[test]
fn refused_values_change_nothing_and_are_logged() {
    let fmu = Fmu::new();
    let mass = vr("athlete.mass");
    let stature = vr("athlete.stature");
    // NaN, then a value Params::validate refuses, then an all-or-nothing batch.
    assert_eq!(fmu.set_real(&[mass], &[f64::NAN]), fmi2Error);
    assert!(
        fmu.log.contains("athlete.mass = NaN refused"),
        "{}",
        fmu.log.text()
    );
    assert_eq!(fmu.set_real(&[mass], &[-3.0]), fmi2Error);
    assert!(
        fmu.log.contains("invalid parameter athlete.mass"),
        "{}",
        fmu.log.text()
    );
    assert_eq!(
        fmu.set_real(&[stature, mass], &[1.9, f64::INFINITY]),
        fmi2Error
    );
    assert_eq!(fmu.set_integer(&[vr("task.source")], &[3]), fmi2Error);
    assert!(fmu.log.contains("task.source = 3 refused"));
    assert_eq!(fmu.set_integer(&[vr("task.harmonics")], &[11]), fmi2Error);
    assert!(fmu.log.contains("task.harmonics = 11 refused"));
    assert_eq!(fmu.set_integer(&[vr("ik.maxIterations")], &[0]), fmi2Error);
    // Unknown value references and wrong types.
    assert_eq!(fmu.set_real(&[999_999], &[1.0]), fmi2Error);
    assert!(fmu.log.contains("unknown value reference 999999"));
    assert_eq!(fmu.set_integer(&[mass], &[1]), fmi2Error);
    assert!(fmu.log.contains("is of type Real, not Integer"));
    // Outputs cannot be set.
    assert_eq!(fmu.set_real(&[vr("trolley.position")], &[1.0]), fmi2Error);
    assert!(fmu.log.contains("is an output"));
    // A Real is not a String (wrong type: refused).
    let vrs = [mass];
    let mut s: [fmi2String; 1] = [ptr::null()];
    unsafe {
        assert_eq!(fmi2SetString(fmu.c, vrs.as_ptr(), 1, s.as_ptr()), fmi2Error);
        assert_eq!(fmi2SetString(fmu.c, vrs.as_ptr(), 0, s.as_ptr()), fmi2OK);
    }
    unsafe { fmi2EnterInitializationMode(fmu.c) };
    unsafe {
        assert_eq!(
            fmi2GetString(fmu.c, vrs.as_ptr(), 1, s.as_mut_ptr()),
            fmi2Error
        )
    };
    let d = Params::default();
    assert_eq!(
        fmu.get_real(&[mass, stature]).unwrap(),
        vec![d.athlete.mass, d.athlete.stature]
    );
    assert_eq!(fmu.get_real(&[999_999]), Err(fmi2Error));
    assert_eq!(
        unsafe { fmi2ExitInitializationMode(fmu.c) },
        fmi2OK,
        "the instance keeps working"
    );
}

#[test]
fn an_inconsistent_parameter_set_is_reported_at_exit_initialisation() {
    let fmu = Fmu::new();
    // railMin above railMax: accepted for now (the master may set railMax next)...
    assert_eq!(fmu.set_real(&[vr("trolley.railMin")], &[1.5]), fmi2OK);
    unsafe { fmi2EnterInitializationMode(fmu.c) };
    // ...outputs cannot be computed from it...
    assert_eq!(fmu.get_real(&[vr("trolley.position")]), Err(fmi2Error));
    // ...and fmi2ExitInitializationMode names the parameter, staying in InitializationMode.
    assert_eq!(unsafe { fmi2ExitInitializationMode(fmu.c) }, fmi2Error);
    assert!(fmu.log.contains("trolley.railMax"), "{}", fmu.log.text());
    assert_eq!(fmu.set_real(&[vr("trolley.railMax")], &[2.0]), fmi2OK);
    assert_eq!(
        unsafe { fmi2ExitInitializationMode(fmu.c) },
        fmi2OK,
        "{}",
        fmu.log.text()
    );
}

#[test]
fn only_tunable_parameters_and_inputs_change_at_communication_points() {
    let fmu = Fmu::new();
    fmu.init();
    assert_eq!(fmu.step(0.0, 1e-3), fmi2OK);
    assert_eq!(fmu.set_real(&[vr("athlete.mass")], &[60.0]), fmi2Error);
    assert!(
        fmu.log.contains("athlete.mass is a fixed parameter"),
        "{}",
        fmu.log.text()
    );
    assert_eq!(fmu.set_integer(&[vr("task.source")], &[1]), fmi2Error);
    let tunable = [
        "task.strokeRate",
        "task.paddle.x.c1",
        "task.thorax.rotation.c5",
        "task.paddle.x.c6",
        "task.thorax.rotation.c21",
        "brake.p0",
        "brake.p1",
        "brake.p2",
        "bungee.a1",
        "bungee.a2",
        "bungee.a3",
    ];
    let vrs: Vec<u32> = tunable.iter().map(|n| vr(n)).collect();
    let values: Vec<f64> = (0..vrs.len()).map(|i| -1.0 - i as f64 * 0.01).collect();
    let mut values = values;
    values[0] = 95.0; // a positive stroke rate
    assert_eq!(fmu.set_real(&vrs, &values), fmi2OK, "{}", fmu.log.text());
    assert_eq!(fmu.get_real(&vrs).unwrap(), values);
    // A tunable value that validate refuses.
    assert_eq!(fmu.set_real(&[vr("task.strokeRate")], &[-1.0]), fmi2Error);
    assert_eq!(fmu.get_real(&[vr("task.strokeRate")]).unwrap(), vec![95.0]);
    // Inputs.
    assert_eq!(fmu.set_real(&[vr("task.paddle.x")], &[0.4]), fmi2OK);
    assert_eq!(fmu.set_real(&[vr("task.paddle.x")], &[f64::NAN]), fmi2Error);
    assert_eq!(fmu.get_real(&[vr("task.paddle.x")]).unwrap(), vec![0.4]);
    assert_eq!(fmu.step(1e-3, 1e-3), fmi2OK);
    // Tunability is declared as used.
    let declared: Vec<&str> = variables::table()
        .iter()
        .filter(|v| v.variability == variables::Variability::Tunable)
        .map(|v| v.name.as_str())
        .collect();
    // stroke rate, harmonics count, c1..c21 of the seven tasks, brake, bungee
    let coefficients = 7 * (2 * kayak_ergometer::params::MAX_HARMONICS as usize + 1);
    assert_eq!(declared.len(), 1 + 1 + coefficients + 3 + 3, "{declared:?}");
}

#[test]
fn input_derivatives_orders_one_and_two() {
    let fmu = Fmu::new();
    assert_eq!(fmu.set_integer(&[vr("task.source")], &[1]), fmi2OK);
    fmu.init();
    let vrs = [
        vr("task.paddle.x"),
        vr("task.paddle.x"),
        vr("task.pelvis.rotation"),
    ];
    let set = |orders: &[i32], values: &[f64]| unsafe {
        fmi2SetRealInputDerivatives(
            fmu.c,
            vrs.as_ptr(),
            orders.len(),
            orders.as_ptr(),
            values.as_ptr(),
        )
    };
    assert_eq!(set(&[1, 2, 1], &[0.1, -0.2, 0.3]), fmi2OK);
    assert_eq!(fmu.step(0.0, 1e-3), fmi2OK);
    assert_eq!(set(&[3], &[0.1]), fmi2Error);
    assert!(fmu.log.contains("orders 1 and 2 are supported"));
    assert_eq!(set(&[1], &[f64::NAN]), fmi2Error);
    let out = [vr("trolley.position")];
    let (o, x) = ([1], [0.0]);
    assert_eq!(
        unsafe { fmi2SetRealInputDerivatives(fmu.c, out.as_ptr(), 1, o.as_ptr(), x.as_ptr()) },
        fmi2Error
    );
    assert!(fmu.log.contains("is not an input"));
}

#[test]
fn output_derivatives_where_declared() {
    let fmu = Fmu::new();
    fmu.init();
    assert_eq!(fmu.step(0.0, 1e-3), fmi2OK);
    let get = |name: &str, order: i32| {
        let (v, o, mut x) = ([vr(name)], [order], [f64::NAN]);
        let s = unsafe {
            fmi2GetRealOutputDerivatives(fmu.c, v.as_ptr(), 1, o.as_ptr(), x.as_mut_ptr())
        };
        (s, x[0])
    };
    for (of, d) in [
        ("trolley.position", "trolley.velocity"),
        ("trolley.velocity", "trolley.acceleration"),
        ("brake.shaft.angle", "brake.shaft.speed"),
        (
            "joint.elbowFlexionRight.angle",
            "joint.elbowFlexionRight.velocity",
        ),
        (
            "joint.elbowFlexionRight.velocity",
            "joint.elbowFlexionRight.acceleration",
        ),
    ] {
        let (s, x) = get(of, 1);
        assert_eq!(s, fmi2OK, "{of}");
        assert_eq!(
            x.to_bits(),
            fmu.get_real(&[vr(d)]).unwrap()[0].to_bits(),
            "{of}"
        );
    }
    assert_eq!(get("trolley.position", 2).0, fmi2Error);
    assert!(fmu.log.contains("maxOutputDerivativeOrder = 1"));
    assert_eq!(get("force.bungee", 1).0, fmi2Error);
    assert!(fmu
        .log
        .contains("no time derivative is available for force.bungee"));
}

#[test]
fn setup_experiment_tolerance_and_stop_time() {
    let fmu = Fmu::new();
    assert_eq!(fmu.setup(Some(1e-8), 0.5, Some(0.503)), fmi2OK);
    unsafe { fmi2EnterInitializationMode(fmu.c) };
    assert_eq!(fmu.get_real(&[vr("solver.tolerance")]).unwrap(), vec![1e-8]);
    assert_eq!(unsafe { fmi2ExitInitializationMode(fmu.c) }, fmi2OK);
    assert_eq!(fmu.step(0.5, 1e-3), fmi2OK);
    // Past the stop time: refused, nothing changes, the instance keeps working.
    assert_eq!(fmu.step(0.501, 0.01), fmi2Error);
    assert!(
        fmu.log.contains("passes the stop time"),
        "{}",
        fmu.log.text()
    );
    assert_eq!(fmu.step(0.501, 2e-3), fmi2OK);
    assert!((fmu.last_successful_time() - 0.503).abs() < 1e-12);
    // An invalid tolerance is refused.
    let other = Fmu::new();
    assert_eq!(other.setup(Some(-1.0), 0.0, None), fmi2Error);
    assert!(other.log.contains("solver.tolerance"));
    assert_eq!(other.setup(None, 0.0, Some(-1.0)), fmi2Error);
}

#[test]
fn communication_points_must_match_and_steps_must_be_positive() {
    let fmu = Fmu::new();
    fmu.init();
    assert_eq!(fmu.step(0.1, 1e-3), fmi2Error);
    assert!(fmu.log.contains("does not match the FMU time"));
    for h in [0.0, -1e-3, f64::NAN, f64::INFINITY] {
        assert_eq!(fmu.step(0.0, h), fmi2Error, "{h}");
    }
    assert_eq!(fmu.step(0.0, 1e-3), fmi2OK);
}

#[test]
fn variable_communication_step_sizes() {
    let fmu = Fmu::new();
    fmu.init();
    let mut t = 0.0;
    for h in [1e-3, 5e-3, 2.5e-4, 0.02, 1e-3, 0.1] {
        assert_eq!(fmu.step(t, h), fmi2OK);
        t += h;
        assert!((fmu.last_successful_time() - t).abs() < 1e-12);
    }
}

#[test]
fn outputs_in_initialisation_mode_equal_those_after_it() {
    let fmu = Fmu::new();
    assert_eq!(fmu.setup(None, 0.25, None), fmi2OK);
    unsafe { fmi2EnterInitializationMode(fmu.c) };
    let during = fmu.all_outputs();
    assert_eq!(unsafe { fmi2ExitInitializationMode(fmu.c) }, fmi2OK);
    let after = fmu.all_outputs();
    assert_eq!(during.len(), variables::n_outputs());
    for (a, b) in during.iter().zip(&after) {
        assert_eq!(a.to_bits(), b.to_bits());
    }
}
