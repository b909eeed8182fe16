//! Air-brake mode switches are internal events of fmi2DoStep: each is logged under
//! `logEvents` with its time and modes, and counted in `brake.eventCount`; step warnings are
//! logged under `logStatusWarning` while fmi2DoStep still returns fmi2OK.

use crate::fmi2_common;

use fmi2_common::*;
use kayak_ergometer::fmi2::*;

#[test]
fn every_mode_switch_is_logged_with_its_time() {
    let fmu = Fmu::new();
    fmu.init();
    let count0 = fmu.get_integer(&[vr("brake.eventCount")]).unwrap()[0];
    fmu.log.take();
    let h = 1e-3;
    let n = 1500;
    for k in 0..n {
        assert_eq!(fmu.step(k as f64 * h, h), fmi2OK, "{}", fmu.log.text());
    }
    let count = fmu.get_integer(&[vr("brake.eventCount")]).unwrap()[0] - count0;
    let events: Vec<Line> = fmu
        .log
        .take()
        .into_iter()
        .filter(|l| l.category == "logEvents")
        .collect();
    assert_eq!(events.len() as i32, count, "{events:?}");
    assert!(
        count >= 2,
        "a 1.5 s default run has catches and releases, got {count}"
    );
    let mut last = 0.0;
    for e in &events {
        assert!(e.message.contains("air-brake mode"), "{}", e.message);
        let t: f64 = e.message["t = ".len()..e.message.find(" s:").unwrap()]
            .parse()
            .unwrap();
        assert!(t >= last && t <= n as f64 * h, "{}", e.message);
        last = t;
    }
    let mode = fmu.get_integer(&[vr("brake.mode")]).unwrap()[0];
    assert!((0..=3).contains(&mode));
}

#[test]
fn events_are_silent_when_their_category_is_off() {
    let fmu = Fmu::new();
    let cat = std::ffi::CString::new("logEvents").unwrap();
    let cats = [cat.as_ptr()];
    assert_eq!(
        unsafe { fmi2SetDebugLogging(fmu.c, fmi2False, 1, cats.as_ptr()) },
        fmi2OK
    );
    fmu.init();
    fmu.log.take();
    for k in 0..1500 {
        assert_eq!(fmu.step(k as f64 * 1e-3, 1e-3), fmi2OK);
    }
    assert!(fmu.get_integer(&[vr("brake.eventCount")]).unwrap()[0] > 0);
    assert!(fmu.log.take().iter().all(|l| l.category != "logEvents"));
}

#[test]
fn an_unreachable_task_is_a_logged_warning_not_a_failure() {
    let fmu = Fmu::new();
    fmu.init();
    let h = 1e-3;
    for k in 0..10 {
        assert_eq!(fmu.step(k as f64 * h, h), fmi2OK);
    }
    // Push the paddle out of reach (a tunable parameter, at a communication point: a jump of
    // the prescribed motion).
    assert_eq!(fmu.set_real(&[vr("task.paddle.x.c1")], &[1.0]), fmi2OK);
    fmu.log.take();
    // the documented outcome (MODEL.md §5, "Unreachable tasks"): every step succeeds, one
    // warning is logged for the excursion, and the residual is an output
    for k in 10..15 {
        assert_eq!(fmu.step(k as f64 * h, h), fmi2OK, "{}", fmu.log.text());
    }
    let lines = fmu.log.take();
    let warnings = lines
        .iter()
        .filter(|l| {
            l.status == fmi2Warning
                && l.category == "logStatusWarning"
                && l.message.contains("unreachable")
        })
        .count();
    assert_eq!(warnings, 1, "one warning per excursion: {lines:?}");
    assert!(lines.iter().all(|l| l.status != fmi2Error), "{lines:?}");
    let r = fmu.get_real(&[vr("diagnostics.taskResidual")]).unwrap()[0];
    assert!(
        r.is_finite() && r > 0.1,
        "the paddle is 1 m out of reach: residual {r} m"
    );
}
