//! The rigid paddle (`paddle.junction` = 1): the wrench between the half-paddles is internal
//! (root equations, contacts and every non-arm torque unchanged), it is what an RNEA with that
//! wrench applied to both halves gives, and it is the least-squares minimum of the arm torques.
#![allow(clippy::needless_range_loop)] // joint-indexed loops read several arrays by q index

use kayak_ergometer::inverse_dynamics::{inverse_dynamics, ContactSolver, JunctionMap};
use kayak_ergometer::multibody::kinematics::{forward_kinematics, point_position};
use kayak_ergometer::multibody::model::NJ;
use kayak_ergometer::multibody::rnea::rnea_from_kinematics;
use kayak_ergometer::multibody::spatial::Force;
use kayak_ergometer::multibody::{Data, VecQ};
use kayak_ergometer::params::{PaddleJunction, Params};
use kayak_ergometer::simulation::Simulation;
use nalgebra::{SVector, Vector3};

/// Full joint state (trolley included) and tip forces of a simulation's current evaluation.
fn state_of(sim: &Simulation) -> (VecQ, VecQ, VecQ, [Vector3<f64>; 2]) {
    let ev = sim.evaluation().unwrap();
    let k = &ev.kinematics;
    let (mut q, mut qd, mut qdd) = (k.q, k.qd, k.qdd);
    let s = sim.ergo_state();
    q[0] = s.q26;
    qd[0] = s.v26;
    qdd[0] = ev.ergo.trolley_acc;
    (q, qd, qdd, ev.ergo.tip_force)
}

#[test]
fn junction_wrench_is_internal_consistent_with_rnea_and_least_squares() {
    let mut p = Params::default();
    p.contact.junction = PaddleJunction::Rigid;
    let mut sim = Simulation::new(p, 0.0, None).unwrap();
    let model = sim.model().clone();
    let (mut data, mut solver) = (Data::new(), ContactSolver::new());
    let mut cut_params = p.contact;
    cut_params.junction = PaddleJunction::Cut;
    let scale = model.paddler_mass * 9.81;
    let (mut largest_force, mut checked) = (0.0f64, 0);
    for step in 1..=1400 {
        sim.step(1e-3).unwrap();
        if step % 20 != 0 {
            continue;
        }
        let (q, qd, qdd, tips) = state_of(&sim);
        // (a fresh contact solver: its quadratic program can differ from the run's in the last
        // bits at a degenerate vertex, so the run's torques are compared to rounding)
        let rigid = inverse_dynamics(
            &model,
            &mut data,
            &q,
            &qd,
            &qdd,
            &tips,
            &p.contact,
            &mut solver,
        );
        let run = sim.evaluation().unwrap().contacts.torque;
        for k in 0..21 {
            assert!(
                (rigid.torque[k] - run[k]).abs() <= 1e-9 * scale,
                "q{}",
                k + 2
            );
        }
        let cut = inverse_dynamics(
            &model,
            &mut data,
            &q,
            &qd,
            &qdd,
            &tips,
            &cut_params,
            &mut solver,
        );
        // internal: the contacts and root equations do not move (the same solver state: equal)
        assert_eq!((rigid.seat, rigid.foot), (cut.seat, cut.foot));
        assert!(rigid.root_residual <= 1e-9 * scale);
        let map = JunctionMap::new(&model, &data);
        let arms: Vec<usize> = map.joints().collect();
        assert_eq!(
            arms,
            (11..=22).collect::<Vec<_>>(),
            "the arm joints q11..q22"
        );
        for k in 2..=22 {
            if !arms.contains(&k) {
                assert_eq!(rigid.torque[k - 2], cut.torque[k - 2], "q{k}");
            }
        }
        // the same torques from an RNEA with +w on the right half and -w on the left
        let (f, m) = (rigid.junction_force, rigid.junction_moment);
        let lm = &model.landmarks;
        forward_kinematics(&model, &mut data, &q, &qd, &qdd);
        let mid = point_position(&data, lm.hand_joint[0], &lm.paddle_middle[0]);
        let mid_left = point_position(&data, lm.hand_joint[1], &lm.paddle_middle[1]);
        assert!((mid - mid_left).norm() < 1e-9, "the loop is closed");
        let mut fext = [Force::zero(); NJ];
        for s in 0..2 {
            let j = lm.hand_joint[s];
            fext[j] = fext[j].add(&Force::at_point(
                &tips[s],
                &point_position(&data, j, &lm.tip[s]),
            ));
        }
        let cs = rigid.seat;
        fext[1] = fext[1]
            .add(&Force {
                n: rigid.seat_moment,
                f: Vector3::zeros(),
            })
            .add(&Force::at_point(&cs, &rigid.seat_point));
        for s in 0..2 {
            let j = lm.shank_joint[s];
            fext[j] = fext[j].add(&Force::at_point(&rigid.foot[s], &rigid.ankle_point[s]));
        }
        let w = Force::at_point(&f, &mid).add(&Force {
            n: m,
            f: Vector3::zeros(),
        });
        let minus = Force { n: -w.n, f: -w.f };
        fext[lm.hand_joint[0]] = fext[lm.hand_joint[0]].add(&w);
        fext[lm.hand_joint[1]] = fext[lm.hand_joint[1]].add(&minus);
        rnea_from_kinematics(&model, &mut data, &qd, &fext);
        let tmax = rigid.torque.iter().fold(1.0f64, |a, t| a.max(t.abs()));
        for k in 2..=22 {
            let d = (data.tau[k] - rigid.torque[k - 2]).abs();
            assert!(
                d <= 1e-9 * tmax,
                "q{k}: RNEA {} against {}",
                data.tau[k],
                rigid.torque[k - 2]
            );
        }
        // least squares: B^T tau_arms = 0, i.e. no wrench lowers the sum of squares further
        let mut wrench = SVector::<f64, 6>::zeros();
        let mut base = rigid.torque;
        map.apply(&wrench, &mut base);
        assert_eq!(base, rigid.torque, "a zero wrench changes nothing");
        for i in 0..6 {
            wrench[i] = 1.0;
            let mut t = [0.0; 21];
            map.apply(&wrench, &mut t);
            let g: f64 = arms.iter().map(|&k| t[k - 2] * rigid.torque[k - 2]).sum();
            assert!(g.abs() <= 1e-9 * tmax * tmax, "gradient {i}: {g:e}");
            wrench[i] = 0.0;
        }
        largest_force = largest_force.max(f.norm());
        checked += 1;
    }
    assert!(
        checked >= 70 && largest_force > 10.0,
        "{checked} checks, {largest_force} N"
    );
}

/// With the loop cut (the default) the junction outputs are zero and the torques are those of
/// the previous release's cut loop; with the rigid paddle the arm torques fall.
#[test]
fn rigid_paddle_lowers_the_arm_torques() {
    let mut sum = [0.0; 2];
    for (i, junction) in [PaddleJunction::Cut, PaddleJunction::Rigid]
        .into_iter()
        .enumerate()
    {
        let mut p = Params::default();
        p.contact.junction = junction;
        let mut sim = Simulation::new(p, 0.0, None).unwrap();
        for _ in 0..1500 {
            sim.step(1e-3).unwrap();
            let o = sim.outputs();
            if junction == PaddleJunction::Cut {
                assert_eq!((o.junction_force, o.junction_moment), ([0.0; 3], [0.0; 3]));
            }
            sum[i] += o.joint_torque[9..21].iter().map(|t| t * t).sum::<f64>();
        }
    }
    assert!(sum[1] < 0.5 * sum[0], "sum of squared arm torques {sum:?}");
}
