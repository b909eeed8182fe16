//! Energy balance of the air brake and the trolley's Newton equation, from the outputs.
//!
//! Energy: the ropes' work on the pulleys must equal the change of the kinetic energy of the
//! shaft and pulleys, plus the air-brake dissipation, plus the change of the return cords'
//! potential energy: Σ∫τ_i R φ̇_i dt = Δ(½I29ω² + Σ½I_iφ̇_i²) + ∫−τ29 ω dt + ΣΔE_cord,i.
//! The work integrals are the integrator's quadrature states; they are cross-checked against
//! a trapezoid rule over 1e-4 s samples of `evaluate`.

use crate::ergometer_common as common;

use common::SineMotion;
use kayak_ergometer::forward_dynamics::ergometer::{
    BrakeMode, ErgoEval, ErgoState, ErgometerModel,
};
use kayak_ergometer::forward_dynamics::integrator::HybridIntegrator;
use kayak_ergometer::inverse_kinematics::motion::{MotionSource, PaddlerMotion};
use kayak_ergometer::Params;

struct Sample {
    s: ErgoState,
    m: PaddlerMotion,
    e: ErgoEval,
}

/// Two cycles of warm-up, then one cycle sampled every `dt`.
fn sampled_cycle(p: &Params, dt: f64) -> (ErgometerModel, Vec<Sample>, Vec<f64>) {
    let model = ErgometerModel::new(p).unwrap();
    let mut motion = SineMotion::paddling();
    let period = motion.period;
    let mut s = model.initial_state(&motion.motion(0.0).unwrap());
    let mut integ = HybridIntegrator::new();
    integ
        .advance(&model, &mut s, &mut motion, 2.0 * period)
        .unwrap();
    let n = (period / dt).round() as usize;
    let t0 = s.t;
    let mut out = Vec::with_capacity(n + 1);
    let mut event_times = Vec::new();
    let m = motion.motion(s.t).unwrap();
    out.push(Sample {
        s,
        m,
        e: model.evaluate(&s, &m),
    });
    for k in 1..=n {
        let t = t0 + period * k as f64 / n as f64;
        let r = integ.advance(&model, &mut s, &mut motion, t).unwrap();
        event_times.extend(r.events().iter().map(|e| e.time));
        let m = motion.motion(t).unwrap();
        out.push(Sample {
            s,
            m,
            e: model.evaluate(&s, &m),
        });
    }
    (model, out, event_times)
}

fn stored_energy(e: &ErgoEval) -> f64 {
    e.shaft_kinetic
        + e.pulley_kinetic[0]
        + e.pulley_kinetic[1]
        + e.cord_energy[0]
        + e.cord_energy[1]
}

#[test]
fn rope_work_equals_stored_energy_plus_brake_dissipation() {
    let mut p = Params::default();
    p.solver.tolerance = 1e-10;
    let (_, samples, events) = sampled_cycle(&p, 1e-4);
    assert!(events.len() >= 4, "a cycle has four switches: {events:?}");
    let (a, b) = (&samples[0], samples.last().unwrap());
    // Quadrature states.
    let rope = (b.s.rope_work[0] - a.s.rope_work[0]) + (b.s.rope_work[1] - a.s.rope_work[1]);
    let brake = b.s.brake_work - a.s.brake_work;
    let stored = stored_energy(&b.e) - stored_energy(&a.e);
    let residual = rope - brake - stored;
    println!(
        "cycle: rope work {rope:.9} J, brake {brake:.9} J, Δstored {stored:.3e} J, residual {residual:.3e} J ({:.2e} relative)",
        residual / rope
    );
    assert!(rope > 100.0, "a real stroke: {rope} J");
    // exact in continuous time, the quadrature states integrate the same stages: measured
    // 1.9e-14 relative (rounding), the bound 100× that
    assert!((residual / rope).abs() < 2e-12, "{residual:e} J");
    // Independent trapezoid sums over the samples (power jumps at the switches cost
    // O(dt × jump) each).
    let (mut rope_tr, mut brake_tr) = (0.0, 0.0);
    for w in samples.windows(2) {
        let dt = w[1].s.t - w[0].s.t;
        let pr = |x: &Sample| x.e.rope_power[0] + x.e.rope_power[1];
        rope_tr += 0.5 * dt * (pr(&w[0]) + pr(&w[1]));
        brake_tr += 0.5 * dt * (w[0].e.brake_power + w[1].e.brake_power);
    }
    let residual_tr = rope_tr - brake_tr - stored;
    println!(
        "trapezoid: rope {rope_tr:.6} J (quadrature − trapezoid {:.2e}), brake {brake_tr:.6} J ({:.2e}), balance residual {:.2e} relative",
        rope - rope_tr,
        brake - brake_tr,
        residual_tr / rope_tr
    );
    // the rope power jumps at the four switches (O(dt × jump) each): measured 2.2e-5
    // relative, and 2.2e-5 for the balance; the brake power is smooth (dt² error): 4.3e-10
    assert!(((rope - rope_tr) / rope).abs() < 1e-4);
    assert!(((brake - brake_tr) / brake).abs() < 5e-8);
    assert!((residual_tr / rope_tr).abs() < 1e-4);
    // Mean powers of the synthetic stroke, for the record.
    let period = b.s.t - a.s.t;
    println!(
        "mean rope power {:.1} W, mean brake power {:.1} W",
        rope / period,
        brake / period
    );
}

#[test]
fn outputs_satisfy_the_trolley_newton_equation_and_the_pulley_equations() {
    let p = Params::default();
    let (model, samples, events) = sampled_cycle(&p, 1e-3);
    let ergo = *model.ergometer();
    let r = ergo.pulley_radius;
    let m_tot = model.trolley_mass() + common::PADDLER_MASS;
    let mut worst_newton: f64 = 0.0;
    let mut worst_fd: f64 = 0.0;
    let mut peak_tension: f64 = 0.0;
    for (n, x) in samples.iter().enumerate() {
        let e = &x.e;
        // Trolley: M_tot q̈26 + Σ m a_x = λ1 + F_f + Σ (tip force)_x.
        let lhs = m_tot * e.trolley_acc + x.m.mass_acc_x;
        let rhs = e.bungee_force + e.friction_force + e.tip_force[0].x + e.tip_force[1].x;
        let scale = (m_tot * e.trolley_acc).abs()
            + x.m.mass_acc_x.abs()
            + e.bungee_force.abs()
            + e.tip_force[0].x.abs()
            + e.tip_force[1].x.abs();
        worst_newton = worst_newton.max((lhs - rhs).abs() / scale);
        assert!(
            (lhs - rhs).abs() <= 1e-9 * scale,
            "sample {n}: {lhs} vs {rhs}"
        );
        for i in 0..2 {
            let tip = x.m.tip_pos[i] + nalgebra::Vector3::new(x.s.q26, 0.0, 0.0);
            assert_eq!(e.tip_position[i], tip);
            let guide = model.guide(i);
            assert!(((tip - guide).norm() - e.rope_length[i]).abs() < 1e-15);
            let phi = x.s.phi0[i] + (e.rope_length[i] - x.s.ell0[i]) / r;
            assert!((e.pulley_angle[i] - phi).abs() < 1e-12);
        }
        let driver = x.s.mode.driving_pulley();
        for i in 0..2 {
            // R τ_i = (I_i + b_i I29) φ̈_i − τE_i − b_i τ29.
            let b = if driver == Some(i) { 1.0 } else { 0.0 };
            let rt = (ergo.pulley_inertia + b * ergo.shaft_inertia) * e.pulley_acc[i]
                - e.cord_torque[i]
                - b * e.brake_torque;
            assert!((r * e.tension[i] - rt).abs() <= 1e-12 * (1.0 + rt.abs()));
            assert!(
                (e.tip_force[i] + e.rope_dir[i] * e.tension[i]).norm()
                    <= 1e-12 * (1.0 + e.tension[i].abs())
            );
            assert_eq!(e.slack[i], e.tension[i] < 0.0);
            assert!(
                (e.rope_power[i] - e.tension[i] * r * e.pulley_speed[i]).abs()
                    <= 1e-12 * (1.0 + e.rope_power[i].abs())
            );
            peak_tension = peak_tension.max(e.tension[i]);
        }
        match x.s.mode {
            BrakeMode::Free => assert_eq!(e.shaft_speed, x.s.omega),
            BrakeMode::Stopped => assert_eq!(e.shaft_speed, 0.0),
            m => assert_eq!(e.shaft_speed, e.pulley_speed[m.driving_pulley().unwrap()]),
        }
        assert!(e.brake_power >= 0.0);
        // Central differences along the trajectory, away from the switches; bounds are a few
        // times the truncation error h²/6 · (third derivative), h = 1e-3 s.
        if n > 0 && n + 1 < samples.len() {
            let (a, c) = (&samples[n - 1], &samples[n + 1]);
            if events.iter().all(|&t| t < a.s.t || t > c.s.t) {
                let h = c.s.t - a.s.t;
                let checks = [
                    ((c.s.q26 - a.s.q26) / h, x.s.v26, 1e-5),
                    ((c.s.v26 - a.s.v26) / h, e.trolley_acc, 1e-3),
                    (
                        (c.e.pulley_angle[0] - a.e.pulley_angle[0]) / h,
                        e.pulley_speed[0],
                        1e-2,
                    ),
                    (
                        (c.e.pulley_speed[1] - a.e.pulley_speed[1]) / h,
                        e.pulley_acc[1],
                        0.5,
                    ),
                    ((c.s.q29 - a.s.q29) / h, e.shaft_speed, 1e-2),
                ];
                for (fd, v, tol) in checks {
                    worst_fd = worst_fd.max((fd - v).abs() / tol);
                    assert!(
                        (fd - v).abs() < tol,
                        "sample {n}: finite difference {fd} vs {v}"
                    );
                }
            }
        }
    }
    println!("Newton residual ≤ {worst_newton:.2e} relative; finite-difference checks at ≤ {worst_fd:.2} of their bounds; peak tension {peak_tension:.1} N");
}
