//! The integration state: bit-identical restore from a copy (and from its JSON form), and
//! errors instead of NaN state.

use crate::ergometer_common as common;

use common::SineMotion;
use kayak_ergometer::forward_dynamics::ergometer::{ErgoState, ErgometerModel};
use kayak_ergometer::forward_dynamics::integrator::HybridIntegrator;
use kayak_ergometer::inverse_kinematics::motion::{MotionSource, PaddlerMotion};
use kayak_ergometer::{Params, SimError};

fn trajectory(model: &ErgometerModel, mut s: ErgoState, t_end: f64, dt: f64) -> Vec<ErgoState> {
    // A fresh workspace and a fresh motion: nothing but the state carries over.
    let mut integ = HybridIntegrator::new();
    let mut motion = SineMotion::paddling();
    let mut out = Vec::new();
    while s.t < t_end {
        let t = (s.t + dt).min(t_end);
        integ.advance(model, &mut s, &mut motion, t).unwrap();
        out.push(s);
    }
    out
}

#[test]
fn a_copy_of_the_state_restores_the_integration_bit_identically() {
    let model = ErgometerModel::new(&Params::default()).unwrap();
    let s0 = model.initial_state(&SineMotion::paddling().motion(0.0).unwrap());
    let full = trajectory(&model, s0, 4.0, 0.05);
    // Restore at a communication point in the middle (after several switches), through JSON.
    let k = 37;
    let saved = full[k];
    assert!(saved.event_count > 2);
    let json = serde_json::to_string(&saved).unwrap();
    let restored: ErgoState = serde_json::from_str(&json).unwrap();
    assert_eq!(restored, saved);
    let rest = trajectory(&model, restored, 4.0, 0.05);
    assert_eq!(
        &full[k + 1..],
        &rest[..],
        "continuation must be bit-identical"
    );
    for (a, b) in full[k + 1..].iter().zip(&rest) {
        assert_eq!(a.q26.to_bits(), b.q26.to_bits());
        assert_eq!(a.omega.to_bits(), b.omega.to_bits());
    }
}

/// Wraps a motion and returns NaN tip positions from `t_bad` on.
struct NanAfter {
    inner: SineMotion,
    t_bad: f64,
}

impl MotionSource for NanAfter {
    fn motion(&mut self, t: f64) -> Result<PaddlerMotion, SimError> {
        let mut m = self.inner.motion(t)?;
        if t >= self.t_bad {
            m.tip_pos[1].y = f64::NAN;
        }
        Ok(m)
    }
}

#[test]
fn nan_in_the_motion_is_an_error_and_the_state_stays_finite() {
    let model = ErgometerModel::new(&Params::default()).unwrap();
    let mut motion = NanAfter {
        inner: SineMotion::paddling(),
        t_bad: 0.5,
    };
    let mut s = model.initial_state(&motion.motion(0.0).unwrap());
    let mut integ = HybridIntegrator::new();
    integ.advance(&model, &mut s, &mut motion, 0.4).unwrap();
    let err = integ.advance(&model, &mut s, &mut motion, 1.0).unwrap_err();
    match err {
        SimError::Integration { time, .. } => assert!((0.4..=1.0).contains(&time), "{time}"),
        e => panic!("wrong error {e:?}"),
    }
    assert!(
        s.t >= 0.4 && s.t < 0.5,
        "state left at the last good point: t = {}",
        s.t
    );
    for v in [
        s.q26,
        s.v26,
        s.q29,
        s.omega,
        s.rope_work[0],
        s.rope_work[1],
        s.brake_work,
    ] {
        assert!(v.is_finite());
    }
    // Mass acceleration NaN too.
    struct NanMass;
    impl MotionSource for NanMass {
        fn motion(&mut self, t: f64) -> Result<PaddlerMotion, SimError> {
            let mut m = SineMotion::paddling().motion(t)?;
            m.mass_acc_x = f64::NAN;
            Ok(m)
        }
    }
    let mut s2 = s;
    assert!(matches!(
        integ.advance(&model, &mut s2, &mut NanMass, s.t + 0.1),
        Err(SimError::Integration { .. })
    ));
    assert_eq!(s2, s);
}

#[test]
fn errors_of_the_motion_source_propagate() {
    struct Failing;
    impl MotionSource for Failing {
        fn motion(&mut self, t: f64) -> Result<PaddlerMotion, SimError> {
            Err(SimError::Kinematics {
                time: t,
                reason: "test".into(),
            })
        }
    }
    let model = ErgometerModel::new(&Params::default()).unwrap();
    let mut s = model.initial_state(&SineMotion::paddling().motion(0.0).unwrap());
    let r = HybridIntegrator::new().advance(&model, &mut s, &mut Failing, 1.0);
    assert!(matches!(r, Err(SimError::Kinematics { .. })));
}

#[test]
fn invalid_requests_are_refused() {
    let mut p = Params::default();
    p.ergometer.shaft_inertia = 0.0;
    let e = ErgometerModel::new(&p).unwrap_err().to_string();
    assert!(e.contains("brake.shaft.inertia"), "{e}");
    let model = ErgometerModel::new(&Params::default()).unwrap();
    let mut motion = SineMotion::paddling();
    let mut s = model.initial_state(&motion.motion(0.0).unwrap());
    let mut integ = HybridIntegrator::new();
    integ.advance(&model, &mut s, &mut motion, 0.2).unwrap();
    let before = s;
    assert!(integ.advance(&model, &mut s, &mut motion, 0.1).is_err());
    assert!(integ
        .advance(&model, &mut s, &mut motion, f64::NAN)
        .is_err());
    assert_eq!(s, before);
    let r = integ.advance(&model, &mut s, &mut motion, 0.2).unwrap();
    assert_eq!((r.steps, r.n_events), (0, 0));
    assert_eq!(s, before);
    let mut bad = s;
    bad.v26 = f64::NAN;
    assert!(integ.advance(&model, &mut bad, &mut motion, 0.3).is_err());
}
