//! Shared synthetic paddler motions for the ergometer tests (analytic positions, velocities
//! and accelerations, no allocation, no inverse kinematics).
#![allow(dead_code)]

use kayak_ergometer::forward_dynamics::ergometer::{ErgoState, ErgometerModel};
use kayak_ergometer::forward_dynamics::integrator::{Event, HybridIntegrator, StepReport};
use kayak_ergometer::inverse_kinematics::motion::{MotionSource, PaddlerMotion};
use kayak_ergometer::{Params, SimError};
use nalgebra::Vector3;

/// Paddler + paddle mass used by the synthetic motions [kg].
pub const PADDLER_MASS: f64 = 75.8;

/// Smooth periodic stroke: each tip moves on an ellipse in T,
/// tip_i(t) = c_i + a_i cos(w t + ph) + b_i sin(w t + ph), w = 2π / period,
/// with the right tip pulled back (x decreasing) in the first half-cycle and the left tip in
/// the second; Σ m a_x = −M A (2w)² cos(2(w t + ph)) (the centre of mass surging twice a
/// cycle with amplitude A).
#[derive(Debug, Clone, Copy)]
pub struct SineMotion {
    pub period: f64,
    pub phase: f64,
    pub c: [Vector3<f64>; 2],
    pub a: [Vector3<f64>; 2],
    pub b: [Vector3<f64>; 2],
    pub com_amplitude: f64,
    pub calls: u64,
}

impl SineMotion {
    /// 92 strokes/min, rope pull of about 0.9 m per stroke.
    pub fn paddling() -> Self {
        Self {
            period: 120.0 / 92.0,
            phase: 0.3,
            c: [
                Vector3::new(0.95, -0.75, 0.10),
                Vector3::new(0.95, 0.75, 0.10),
            ],
            a: [Vector3::new(0.45, 0.0, 0.0), Vector3::new(-0.45, 0.0, 0.0)],
            b: [
                Vector3::new(0.0, 0.05, -0.08),
                Vector3::new(0.0, 0.05, 0.08),
            ],
            com_amplitude: 0.02,
            calls: 0,
        }
    }
}

impl MotionSource for SineMotion {
    fn motion(&mut self, t: f64) -> Result<PaddlerMotion, SimError> {
        self.calls += 1;
        let w = 2.0 * std::f64::consts::PI / self.period;
        let th = w * t + self.phase;
        let (s, c) = th.sin_cos();
        let f = |i: usize| {
            (
                self.c[i] + self.a[i] * c + self.b[i] * s,
                (-self.a[i] * s + self.b[i] * c) * w,
                (-self.a[i] * c - self.b[i] * s) * (w * w),
            )
        };
        let (pr, vr, ar) = f(0);
        let (pl, vl, al) = f(1);
        Ok(PaddlerMotion {
            t,
            tip_pos: [pr, pl],
            tip_vel: [vr, vl],
            tip_acc: [ar, al],
            mass: PADDLER_MASS,
            mass_acc_x: -PADDLER_MASS * self.com_amplitude * (2.0 * w).powi(2) * (2.0 * th).cos(),
        })
    }
}

/// Both tips move at constant speed straight towards their guide points (relative to T):
/// both ropes pay in, the pulleys turn backwards and never drive the shaft.
#[derive(Debug, Clone, Copy)]
pub struct PayInMotion {
    pub p0: [Vector3<f64>; 2],
    pub vel: [Vector3<f64>; 2],
}

impl PayInMotion {
    /// Tips start at `p0` (T) and move at `speed` [m/s] towards the guides of `params`, the
    /// trolley being at `q26`.
    pub fn towards_guides(params: &Params, q26: f64, speed: f64) -> Self {
        let g = &params.geometry;
        let guides = [
            Vector3::new(g.rope_guide_x, -g.rope_guide_half_width, g.rope_guide_z),
            Vector3::new(g.rope_guide_x, g.rope_guide_half_width, g.rope_guide_z),
        ];
        let p0 = [Vector3::new(1.0, -0.7, 0.2), Vector3::new(1.0, 0.7, 0.2)];
        let vel = [0, 1].map(|i| {
            let d = guides[i] - (p0[i] + Vector3::new(q26, 0.0, 0.0));
            d / d.norm() * speed
        });
        Self { p0, vel }
    }
}

impl MotionSource for PayInMotion {
    fn motion(&mut self, t: f64) -> Result<PaddlerMotion, SimError> {
        Ok(PaddlerMotion {
            t,
            tip_pos: [self.p0[0] + self.vel[0] * t, self.p0[1] + self.vel[1] * t],
            tip_vel: self.vel,
            tip_acc: [Vector3::zeros(); 2],
            mass: PADDLER_MASS,
            mass_acc_x: 0.0,
        })
    }
}

/// Runs `model` from `state` to `t_end` in communication steps of `dt`, collecting every
/// event and the total numbers of internal steps.
pub fn run<S: MotionSource>(
    model: &ErgometerModel,
    integ: &mut HybridIntegrator,
    state: &mut ErgoState,
    source: &mut S,
    t_end: f64,
    dt: f64,
    events: &mut Vec<Event>,
) -> (u64, u64) {
    let (mut steps, mut rejected) = (0, 0);
    let n = ((t_end - state.t) / dt).round() as usize;
    let t_start = state.t;
    for k in 1..=n {
        let t = if k == n {
            t_end
        } else {
            t_start + k as f64 * dt
        };
        let r: StepReport = integ.advance(model, state, source, t).expect("advance");
        assert_eq!(r.events_dropped, 0);
        events.extend_from_slice(r.events());
        steps += r.steps;
        rejected += r.rejected;
    }
    (steps, rejected)
}
