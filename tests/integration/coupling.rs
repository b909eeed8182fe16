//! The split system (KayakPaddler + AirBrakeErgometer) against the monolith, in process:
//!
//! - the two descriptions are the checked-in ones, the three GUIDs differ and each selects
//!   its model in fmi2Instantiate (an unknown one is refused, naming the three);
//! - ModelStructure: the paddler's tip and momentum outputs depend on no input, its
//!   inverse-dynamics outputs on the trolley motion and the tip forces;
//! - the paddler side is the monolith's physics: fed with the monolith's trolley motion and
//!   tip forces it gives the monolith's torques and contact forces, and its coupling outputs
//!   are the motion the monolith's dynamics used;
//! - the ergometer side is the monolith's dynamics: for a tip motion that its extension
//!   represents exactly (quadratic in time) it equals the integrator driven by that motion;
//! - the swap: a constant-tension rope on a fixed trolley, written here, replaces the
//!   ergometer; the paddler FMU's torques are the inverse dynamics with those forces;
//! - bad wiring is refused with the variables named, and the instance keeps working;
//! - fmi2DoStep of either side allocates nothing after initialisation.

use kayak_ergometer::coupling::{CouplingInputs, ErgometerSimulation, TaylorSource};
use kayak_ergometer::fmi2::*;
use kayak_ergometer::forward_dynamics::ergometer::ErgometerModel;
use kayak_ergometer::forward_dynamics::integrator::HybridIntegrator;
use kayak_ergometer::inverse_kinematics::motion::{MotionSource, PaddlerMotion, TrolleyResponse};
use kayak_ergometer::simulation::Simulation;
use kayak_ergometer::variables::{self, ModelKind};
use kayak_ergometer::Params;
use nalgebra::Vector3;

use crate::alloc_counter::allocations;
use crate::fmi2_common::*;

const PADDLER: ModelKind = ModelKind::Paddler;
const ERGO: ModelKind = ModelKind::Ergometer;

#[test]
fn split_descriptions_match_the_checked_in_copies() {
    for kind in [PADDLER, ERGO] {
        let path = format!(
            "{}/modelDescription/{}.xml",
            env!("CARGO_MANIFEST_DIR"),
            kind.identifier()
        );
        let checked_in = std::fs::read_to_string(&path).expect("checked-in description");
        assert!(
            checked_in == variables::model_description_xml_of(kind),
            "{path} drifted from the variable table: run `cargo run --release --bin fmu_description`"
        );
        assert!(checked_in.contains(&format!("modelIdentifier=\"{}\"", kind.identifier())));
    }
}

#[test]
fn guids_differ_and_each_selects_its_model() {
    let g: Vec<&str> = ModelKind::ALL
        .iter()
        .map(|k| variables::guid_of(*k))
        .collect();
    assert!(g[0] != g[1] && g[1] != g[2] && g[0] != g[2], "{g:?}");
    assert_eq!(g[0], variables::guid(), "the monolith's GUID is unchanged");
    for kind in ModelKind::ALL {
        assert_eq!(
            variables::kind_of_guid(variables::guid_of(kind)),
            Some(kind)
        );
        let fmu = fmu_of(kind);
        fmu.init();
        // a variable only this model has answers
        let name = match kind {
            ModelKind::Monolith => "brake.shaft.speed",
            ModelKind::Paddler => "athlete.momentumRate.x",
            ModelKind::Ergometer => "coupling.maxTipJump",
        };
        assert_eq!(
            fmu.get_real(&[vr_of(kind, name)]).map(|v| v[0].is_finite()),
            Ok(true),
            "{kind:?}: {}",
            fmu.log.text()
        );
    }
    let (_dir, uri) = resources();
    let bad = "{00000000-0000-0000-0000-000000000000}";
    let log = Fmu::with(Some(&uri), bad, fmi2CoSimulation, true)
        .err()
        .expect("an unknown GUID is refused");
    let text = log.text();
    for kind in ModelKind::ALL {
        assert!(text.contains(kind.identifier()), "{text}");
    }
}

/// The `dependencies` attribute of the ModelStructure output entry of variable `name`.
fn dependencies(kind: ModelKind, name: &str) -> Vec<String> {
    let xml = variables::model_description_xml_of(kind);
    let index = variables::table_of(kind)
        .iter()
        .position(|v| v.name == name)
        .expect("variable")
        + 1;
    let outputs = xml
        .split("<Outputs>")
        .nth(1)
        .and_then(|s| s.split("</Outputs>").next())
        .expect("Outputs");
    let key = format!("<Unknown index=\"{index}\" dependencies=\"");
    let rest = outputs
        .split(&key)
        .nth(1)
        .unwrap_or_else(|| panic!("{name} is not a ModelStructure output"));
    let deps = &rest[..rest.find('"').unwrap()];
    let table = variables::table_of(kind);
    deps.split_whitespace()
        .map(|i| table[i.parse::<usize>().unwrap() - 1].name.clone())
        .collect()
}

#[test]
fn paddler_model_structure_declares_the_feedthrough() {
    let mut names: Vec<String> = vec!["athlete.momentumRate.x".into(), "athlete.totalMass".into()];
    for side in ["right", "left"] {
        for kind in ["", "velocity.", "acceleration."] {
            for axis in ["x", "y", "z"] {
                names.push(format!("tip.{side}.relative.{kind}{axis}"));
            }
        }
    }
    for n in &names {
        assert!(
            dependencies(PADDLER, n).is_empty(),
            "{n} must depend on no input"
        );
    }
    let response: Vec<String> = TrolleyResponse::NAMES
        .iter()
        .map(|s| s.to_string())
        .collect();
    for n in [
        "joint.hipFlexionRight.torque",
        "joint.thoraxRotation.torque",
        "force.seat.z",
        "force.footLeft.x",
        "power.joints",
    ] {
        assert_eq!(dependencies(PADDLER, n), response, "{n}");
    }
    assert_eq!(
        dependencies(PADDLER, "tip.right.x"),
        vec!["trolley.position"]
    );
    // the ergometer's outputs and the monolith's depend on no input at the same instant
    for (kind, n) in [(ERGO, "force.tipRight.x"), (ERGO, "trolley.acceleration")] {
        assert!(dependencies(kind, n).is_empty(), "{kind:?} {n}");
    }
    // the monolith's (it also provides Model Exchange) on its continuous states only
    let states = [
        "trolley.position",
        "trolley.velocity",
        "brake.shaft.angle",
        "brake.shaft.speed",
    ];
    assert_eq!(
        dependencies(ModelKind::Monolith, "joint.thoraxRotation.torque"),
        states
    );
}

/// The monolith's trolley motion and tip forces as the paddler's inputs.
fn response_of(o: &kayak_ergometer::Outputs) -> TrolleyResponse {
    TrolleyResponse {
        position: o.trolley_position,
        velocity: o.trolley_velocity,
        acceleration: o.trolley_acceleration,
        tip_force: o.tip_force,
    }
}

#[test]
fn the_paddler_side_fed_by_the_monolith_gives_the_monolith_outputs() {
    let p = Params::default();
    let inputs = variables::default_inputs();
    let mut mono = Simulation::new(p, 0.0, Some(&inputs)).unwrap();
    let mut pad =
        Simulation::new_paddler(p, 0.0, Some(&inputs), &response_of(mono.outputs())).unwrap();
    let h = 1e-3;
    let mut worst = 0.0f64;
    let mut peak = 0.0f64;
    for k in 0..600 {
        if k > 0 {
            mono.step(h).unwrap();
            pad.step(h).unwrap();
        }
        pad.set_response(&response_of(mono.outputs())).unwrap();
        let (a, b) = (pad.outputs(), mono.outputs());
        assert_eq!(a.time, b.time);
        for j in 0..a.joint_torque.len() {
            worst = worst.max((a.joint_torque[j] - b.joint_torque[j]).abs());
            peak = peak.max(b.joint_torque[j].abs());
        }
        for i in 0..3 {
            assert!(
                (a.seat_force[i] - b.seat_force[i]).abs() <= 1e-9 * (1.0 + b.seat_force[i].abs())
            );
            assert!((a.tip_position[0][i] - b.tip_position[0][i]).abs() <= 1e-12);
        }
        // the coupling outputs are the motion the monolith's dynamics used
        assert_eq!(a.coupling, b.coupling);
    }
    assert!(peak > 50.0, "the run has torques ({peak} N·m)");
    assert!(worst <= 1e-9 * peak, "torques differ by {worst} N·m");
}

/// A tip motion cubic in time (relative to T) and a momentum rate linear in time: with the
/// derivatives of the acceleration and momentum inputs given (as a master may, through
/// fmi2SetRealInputDerivatives), the ergometer's extension represents both exactly.
#[derive(Clone, Copy)]
struct Quadratic {
    mass: f64,
}

impl Quadratic {
    fn at(&self, t: f64) -> PaddlerMotion {
        let p0 = [
            Vector3::new(0.86, -0.66, 0.30),
            Vector3::new(-0.05, 0.66, 0.62),
        ];
        let v0 = [Vector3::new(0.8, 0.1, -0.2), Vector3::new(-0.3, 0.0, 0.2)];
        let a0 = [Vector3::new(-3.0, 0.5, 0.4), Vector3::new(2.0, -0.3, -0.5)];
        let j = Self::JERK;
        let mut m = PaddlerMotion {
            t,
            tip_pos: [Vector3::zeros(); 2],
            tip_vel: [Vector3::zeros(); 2],
            tip_acc: [Vector3::zeros(); 2],
            mass: self.mass,
            mass_acc_x: -150.0 + 400.0 * t,
        };
        for s in 0..2 {
            m.tip_pos[s] = p0[s] + v0[s] * t + a0[s] * (0.5 * t * t) + j[s] * (t * t * t / 6.0);
            m.tip_vel[s] = v0[s] + a0[s] * t + j[s] * (0.5 * t * t);
            m.tip_acc[s] = a0[s] + j[s] * t;
        }
        m
    }

    const JERK: [Vector3<f64>; 2] = [Vector3::new(1.0, -0.5, 0.2), Vector3::new(-1.5, 0.5, 0.3)];

    fn inputs(&self, t: f64) -> CouplingInputs {
        let m = self.at(t);
        let mut u = CouplingInputs::default();
        for s in 0..2 {
            for k in 0..3 {
                let i = kayak_ergometer::coupling::tip_signal(s, k);
                u.value[i] = m.tip_pos[s][k];
                u.value[i + 3] = m.tip_vel[s][k];
                u.value[i + 6] = m.tip_acc[s][k];
                u.d1[i + 6] = Self::JERK[s][k];
                u.has_d1[i + 6] = true;
            }
        }
        u.value[kayak_ergometer::coupling::MOMENTUM_SIGNAL] = m.mass_acc_x;
        u.d1[kayak_ergometer::coupling::MOMENTUM_SIGNAL] = 400.0;
        u.has_d1[kayak_ergometer::coupling::MOMENTUM_SIGNAL] = true;
        u.value[kayak_ergometer::coupling::MASS_SIGNAL] = self.mass;
        u
    }
}

impl MotionSource for Quadratic {
    fn motion(&mut self, t: f64) -> Result<PaddlerMotion, kayak_ergometer::SimError> {
        Ok(self.at(t))
    }
}

#[test]
fn the_ergometer_side_is_the_monolith_dynamics_for_a_motion_it_represents() {
    let mut p = variables::default_params(ERGO);
    let motion = Quadratic {
        mass: p.coupling.total_mass,
    };
    // the extension at t0 reproduces the motion anywhere
    let ext = TaylorSource::new(0.2, &motion.inputs(0.2), motion.mass);
    let (a, b) = (ext.at(0.7), motion.at(0.7));
    assert!((a.tip_pos[1] - b.tip_pos[1]).norm() < 1e-12);
    assert!((a.tip_acc[0] - b.tip_acc[0]).norm() < 1e-12);
    // without the derivatives the acceleration is held: the extension is only quadratic
    let mut held = motion.inputs(0.2);
    held.clear_derivatives();
    let c = TaylorSource::new(0.2, &held, motion.mass).at(0.7);
    assert!((c.tip_acc[0] - b.tip_acc[0]).norm() > 0.25);
    assert!((a.mass_acc_x - b.mass_acc_x).abs() < 1e-9);
    p.solver.tolerance = 1e-8;
    let mut split = ErgometerSimulation::new(p, 0.0, &motion.inputs(0.0)).unwrap();
    let model = ErgometerModel::new(&p).unwrap();
    let mut state = model.initial_state(&motion.at(0.0));
    let mut integrator = HybridIntegrator::new();
    let mut source = motion;
    let h = 1e-3;
    let mut switches = 0;
    for k in 1..=400 {
        split.set_inputs(&motion.inputs(split.time())).unwrap();
        switches += split.step(h).unwrap().n_switches;
        integrator
            .advance(&model, &mut state, &mut source, k as f64 * h)
            .unwrap();
        let s = split.ergo_state();
        assert!(
            (s.q26 - state.q26).abs() < 1e-9,
            "t = {}: {} vs {}",
            s.t,
            s.q26,
            state.q26
        );
        assert!((s.omega - state.omega).abs() < 1e-6 * (1.0 + state.omega.abs()));
        assert_eq!(s.mode, state.mode, "t = {}", s.t);
    }
    assert_eq!(split.ergo_state().event_count, state.event_count);
    assert!(switches > 0, "the motion makes the freewheels switch");
}

/// The swap test's stand-in for the ergometer: a rope of constant tension `tension` [N] from
/// each guide point to its tip, on a trolley fixed at `q26` [m].
struct ConstantTension {
    tension: f64,
    q26: f64,
    guides: [Vector3<f64>; 2],
}

impl ConstantTension {
    fn response(&self, tips_relative: &[Vector3<f64>; 2]) -> TrolleyResponse {
        let mut r = TrolleyResponse {
            position: self.q26,
            ..TrolleyResponse::default()
        };
        for (s, rel) in tips_relative.iter().enumerate() {
            let tip = rel + Vector3::new(self.q26, 0.0, 0.0);
            let e = (tip - self.guides[s]).normalize();
            r.tip_force[s] = (-self.tension * e).into();
        }
        r
    }
}

#[test]
fn swap_the_ergometer_for_a_constant_tension_rope() {
    use kayak_ergometer::inverse_dynamics::{inverse_dynamics, ContactSolver};
    use kayak_ergometer::multibody::model::Model;
    use kayak_ergometer::multibody::Data;
    let p = Params::default();
    let g = &p.geometry;
    let fmu = fmu_of(PADDLER);
    fmu.init();
    let names = TrolleyResponse::NAMES;
    let in_vrs: Vec<u32> = names.iter().map(|n| vr_of(PADDLER, n)).collect();
    let tip_vrs: Vec<u32> = ["right", "left"]
        .iter()
        .flat_map(|s| ["x", "y", "z"].map(|a| vr_of(PADDLER, &format!("tip.{s}.relative.{a}"))))
        .collect();
    let torque_vrs: Vec<u32> = variables::table_of(PADDLER)
        .iter()
        .filter(|v| v.name.ends_with(".torque"))
        .map(|v| v.vr)
        .collect();
    let model = Model::new(&p).unwrap();
    let mut data = Data::new();
    let mut contact = Box::<ContactSolver>::default();
    // the monolith's kinematics at the same instants (the same tasks and IK)
    let mut mono = Simulation::new(p, 0.0, Some(&variables::default_inputs())).unwrap();
    let h = 1e-3;
    let mut worst = 0.0f64;
    let mut moved = 0.0f64;
    let rope = ConstantTension {
        tension: 150.0,
        q26: 0.3,
        guides: [
            Vector3::new(g.rope_guide_x, -g.rope_guide_half_width, g.rope_guide_z),
            Vector3::new(g.rope_guide_x, g.rope_guide_half_width, g.rope_guide_z),
        ],
    };
    let slack = ConstantTension {
        tension: 0.0,
        ..rope
    };
    for k in 0..300 {
        let t = k as f64 * h;
        if k > 0 {
            assert_eq!(fmu.step(t - h, h), fmi2OK, "{}", fmu.log.text());
            mono.step(h).unwrap();
        }
        let tips = fmu.get_real(&tip_vrs).unwrap();
        let tips = [
            Vector3::new(tips[0], tips[1], tips[2]),
            Vector3::new(tips[3], tips[4], tips[5]),
        ];
        let torques_at = |stand_in: &ConstantTension| {
            let r = stand_in.response(&tips);
            assert_eq!(fmu.set_real(&in_vrs, &r.to_array()), fmi2OK);
            (r, fmu.get_real(&torque_vrs).unwrap())
        };
        let (_, zero) = torques_at(&slack);
        let (r, tau) = torques_at(&rope);
        // the monolith's inverse dynamics with the same kinematics and the same forces
        let kin = mono.evaluation().unwrap().kinematics;
        let (mut q, mut qd, mut qdd) = (kin.q, kin.qd, kin.qdd);
        q[0] = rope.q26;
        qd[0] = 0.0;
        qdd[0] = 0.0;
        let f = [Vector3::from(r.tip_force[0]), Vector3::from(r.tip_force[1])];
        let c = inverse_dynamics(
            &model,
            &mut data,
            &q,
            &qd,
            &qdd,
            &f,
            &p.contact,
            &mut contact,
        );
        for j in 0..tau.len() {
            worst = worst.max((tau[j] - c.torque[j]).abs());
            moved = moved.max((tau[j] - zero[j]).abs());
        }
    }
    assert!(moved > 20.0, "the tensions move the torques ({moved} N·m)");
    assert!(
        worst < 1e-8 * moved,
        "torques differ from the inverse dynamics by {worst} N·m"
    );
}

#[test]
fn an_inconsistent_mass_is_refused_naming_both_variables() {
    let fmu = fmu_of(ERGO);
    assert_eq!(fmu.setup(None, 0.0, None), fmi2OK);
    assert_eq!(unsafe { fmi2EnterInitializationMode(fmu.c) }, fmi2OK);
    let mass = variables::default_params(ERGO).coupling.total_mass;
    let m = vr_of(ERGO, "coupling.paddlerMass");
    assert_eq!(fmu.set_real(&[m], &[mass + 5.0]), fmi2OK);
    // a warning at the initialisation (a master may still be connecting), an error of the
    // step
    assert_eq!(unsafe { fmi2ExitInitializationMode(fmu.c) }, fmi2Warning);
    let text = fmu.log.text();
    assert!(
        text.contains("coupling.paddlerMass") && text.contains("athlete.totalMass"),
        "{text}"
    );
    fmu.log.take();
    assert_eq!(fmu.step(0.0, 1e-3), fmi2Error);
    assert!(
        fmu.log.contains("coupling.paddlerMass"),
        "{}",
        fmu.log.text()
    );
    // corrected, it steps
    assert_eq!(fmu.set_real(&[m], &[mass]), fmi2OK);
    assert_eq!(fmu.step(0.0, 1e-3), fmi2OK, "{}", fmu.log.text());
    // a mismatch set later fails the step, and the instance keeps working
    assert_eq!(fmu.set_real(&[m], &[mass * 0.5]), fmi2OK);
    assert_eq!(fmu.step(1e-3, 1e-3), fmi2Error);
    assert_eq!(fmu.set_real(&[m], &[0.0]), fmi2OK);
    assert_eq!(fmu.step(1e-3, 1e-3), fmi2OK, "{}", fmu.log.text());
}

#[test]
fn tip_inputs_that_jump_are_refused_naming_the_input() {
    let fmu = fmu_of(ERGO);
    fmu.init();
    let h = 1e-3;
    assert_eq!(fmu.step(0.0, h), fmi2OK);
    // the default inputs stay at their t = 0 values: after a step the extension moved on by
    // v h (a few mm at most), within coupling.maxTipJump
    assert_eq!(fmu.step(h, h), fmi2OK, "{}", fmu.log.text());
    let x = vr_of(ERGO, "tip.left.relative.z");
    let z0 = fmu.get_real(&[x]).unwrap()[0];
    assert_eq!(fmu.set_real(&[x], &[z0 + 0.2]), fmi2OK);
    fmu.log.take();
    assert_eq!(fmu.step(2.0 * h, h), fmi2Error);
    let text = fmu.log.text();
    assert!(
        text.contains("tip.left.relative.z") && text.contains("coupling.maxTipJump"),
        "{text}"
    );
    // nothing changed: with the input put back the step goes on
    assert_eq!(fmu.set_real(&[x], &[z0]), fmi2OK);
    assert_eq!(fmu.step(2.0 * h, h), fmi2OK, "{}", fmu.log.text());
    // the right and left tips swapped (a wrong connection) are refused too
    let a: Vec<u32> = ["x", "y", "z"]
        .iter()
        .map(|k| vr_of(ERGO, &format!("tip.right.relative.{k}")))
        .collect();
    let b: Vec<u32> = ["x", "y", "z"]
        .iter()
        .map(|k| vr_of(ERGO, &format!("tip.left.relative.{k}")))
        .collect();
    let (ra, rb) = (fmu.get_real(&a).unwrap(), fmu.get_real(&b).unwrap());
    assert_eq!(fmu.set_real(&a, &rb), fmi2OK);
    assert_eq!(fmu.set_real(&b, &ra), fmi2OK);
    assert_eq!(fmu.step(3.0 * h, h), fmi2Error);
    assert!(
        fmu.log.contains("tip.right.relative.x"),
        "{}",
        fmu.log.text()
    );
}

#[test]
fn do_step_of_either_side_allocates_nothing() {
    let h = 1e-3;
    for kind in [PADDLER, ERGO] {
        let fmu = fmu_of(kind);
        assert_eq!(
            unsafe { fmi2SetDebugLogging(fmu.c, fmi2False, 0, std::ptr::null()) },
            fmi2OK
        );
        fmu.init();
        // a coupling input that changes every step (the paddler re-evaluates with it)
        let (name, base) = match kind {
            PADDLER => ("force.tipRight.x", -100.0),
            _ => ("athlete.momentumRate.x", -190.0),
        };
        let u = vr_of(kind, name);
        for k in 0..20 {
            assert_eq!(fmu.set_real(&[u], &[base + k as f64]), fmi2OK);
            assert_eq!(fmu.step(k as f64 * h, h), fmi2OK);
        }
        let n = allocations(|| {
            for k in 20..120 {
                assert_eq!(fmu.set_real(&[u], &[base + k as f64]), fmi2OK);
                assert_eq!(fmu.step(k as f64 * h, h), fmi2OK);
            }
        });
        assert_eq!(n, 0, "{kind:?}: fmi2DoStep allocated {n} times");
    }
}

#[test]
fn an_ergometer_state_restores_and_continues_identically() {
    let fmu = fmu_of(ERGO);
    fmu.init();
    let h = 1e-3;
    let u = vr_of(ERGO, "athlete.momentumRate.x");
    let out = vr_of(ERGO, "trolley.position");
    for k in 0..50 {
        assert_eq!(fmu.set_real(&[u], &[-190.0 + k as f64]), fmi2OK);
        assert_eq!(fmu.step(k as f64 * h, h), fmi2OK);
    }
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(fmu.c, &mut s) }, fmi2OK);
    let run = |fmu: &Fmu| -> Vec<f64> {
        (50..80)
            .map(|k| {
                assert_eq!(fmu.set_real(&[u], &[-190.0 + k as f64]), fmi2OK);
                assert_eq!(fmu.step(k as f64 * h, h), fmi2OK);
                fmu.get_real(&[out]).unwrap()[0]
            })
            .collect()
    };
    let first = run(&fmu);
    assert_eq!(
        unsafe { fmi2SetFMUstate(fmu.c, s) },
        fmi2OK,
        "{}",
        fmu.log.text()
    );
    let again = run(&fmu);
    assert_eq!(first, again);
    assert_eq!(unsafe { fmi2FreeFMUstate(fmu.c, &mut s) }, fmi2OK);
}

/// Serialises the FMU state of `fmu`.
fn serialized(fmu: &Fmu) -> Vec<u8> {
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(fmu.c, &mut s) }, fmi2OK);
    let mut n = 0usize;
    assert_eq!(
        unsafe { fmi2SerializedFMUstateSize(fmu.c, s, &mut n) },
        fmi2OK
    );
    let mut buf = vec![0u8; n];
    assert_eq!(
        unsafe { fmi2SerializeFMUstate(fmu.c, s, buf.as_mut_ptr() as *mut fmi2Byte, n) },
        fmi2OK
    );
    assert_eq!(unsafe { fmi2FreeFMUstate(fmu.c, &mut s) }, fmi2OK);
    buf
}

#[test]
fn split_states_restore_in_another_instance_and_reset_works() {
    let h = 1e-3;
    for (kind, input, output) in [
        (PADDLER, "force.tipLeft.x", "joint.elbowFlexionLeft.torque"),
        (ERGO, "athlete.momentumRate.x", "brake.shaft.speed"),
    ] {
        let (u, y) = (vr_of(kind, input), vr_of(kind, output));
        let drive = |fmu: &Fmu, from: usize, to: usize| -> Vec<u64> {
            (from..to)
                .map(|k| {
                    assert_eq!(fmu.set_real(&[u], &[-150.0 + k as f64]), fmi2OK);
                    assert_eq!(fmu.step(k as f64 * h, h), fmi2OK, "{}", fmu.log.text());
                    fmu.get_real(&[y]).unwrap()[0].to_bits()
                })
                .collect()
        };
        let a = fmu_of(kind);
        a.init();
        let first = drive(&a, 0, 30);
        let bytes = serialized(&a);
        let cont_a = drive(&a, 30, 60);
        let b = fmu_of(kind);
        let mut sb: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(
            unsafe {
                fmi2DeSerializeFMUstate(
                    b.c,
                    bytes.as_ptr() as *const fmi2Byte,
                    bytes.len(),
                    &mut sb,
                )
            },
            fmi2OK
        );
        assert_eq!(
            unsafe { fmi2SetFMUstate(b.c, sb) },
            fmi2OK,
            "{}",
            b.log.text()
        );
        assert_eq!(drive(&b, 30, 60), cont_a, "{kind:?}");
        assert_eq!(unsafe { fmi2FreeFMUstate(b.c, &mut sb) }, fmi2OK);
        // a state of one model is refused by the other
        let other = fmu_of(if kind == PADDLER { ERGO } else { PADDLER });
        let mut so: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(
            unsafe {
                fmi2DeSerializeFMUstate(
                    other.c,
                    bytes.as_ptr() as *const fmi2Byte,
                    bytes.len(),
                    &mut so,
                )
            },
            fmi2Error
        );
        assert!(other.log.contains("another model"), "{}", other.log.text());
        // after fmi2Reset the same run again
        assert_eq!(unsafe { fmi2Reset(a.c) }, fmi2OK);
        a.init();
        assert_eq!(drive(&a, 0, 30), first, "{kind:?} after fmi2Reset");
    }
}

#[test]
fn the_ergometer_takes_input_derivatives_of_its_coupling_inputs() {
    let fmu = fmu_of(ERGO);
    fmu.init();
    let a = vr_of(ERGO, "tip.right.relative.acceleration.x");
    let set = |order: i32, x: f64| unsafe { fmi2SetRealInputDerivatives(fmu.c, &a, 1, &order, &x) };
    assert_eq!(set(1, 12.0), fmi2OK);
    assert_eq!(set(2, -3.0), fmi2OK);
    assert_eq!(set(3, 1.0), fmi2Error);
    assert!(fmu.log.contains("orders 1 and 2"), "{}", fmu.log.text());
    assert_eq!(set(1, f64::NAN), fmi2Error);
    assert_eq!(fmu.step(0.0, 1e-3), fmi2OK, "{}", fmu.log.text());
    // an output is not an input
    let out = vr_of(ERGO, "trolley.position");
    let one = 1;
    assert_eq!(
        unsafe { fmi2SetRealInputDerivatives(fmu.c, &out, 1, &one, &1.0) },
        fmi2Error
    );
}
