//! Other athletes: the inverse kinematics reaches the default tasks from a cold start for a
//! range of statures and both sexes, and the simulation runs (residual, no jump).

use kayak_ergometer::params::Params;
use kayak_ergometer::simulation::Simulation;

#[test]
fn default_tasks_are_solved_for_a_range_of_athletes() {
    for (mass, stature, female) in [
        (55.0, 1.62, true),
        (68.0, 1.72, true),
        (75.0, 1.80, false),
        (92.0, 1.95, false),
    ] {
        let mut p = Params::default();
        p.athlete.mass = mass;
        p.athlete.stature = stature;
        p.athlete.female = female;
        let mut sim = Simulation::new(p, 0.0, None).unwrap();
        let mut worst: f64 = 0.0;
        for _ in 0..1400 {
            sim.step(1e-3).unwrap();
            worst = worst.max(sim.outputs().task_residual);
        }
        let o = sim.outputs();
        println!(
            "{mass} kg {stature} m female={female}: residual {worst:e}, jumps {}, events {}",
            o.ik_jumps, o.event_count
        );
        assert!(worst < 1e-9, "residual {worst}");
        assert_eq!(o.ik_jumps, 0);
    }
}
