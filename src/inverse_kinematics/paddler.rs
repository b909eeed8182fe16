//! The prescribed paddler motion as the ergometer dynamics sees it: task source → inverse
//! kinematics → paddle-tip kinematics and the root row of the tree's inverse dynamics.
//!
//! Σ_b m_b a_b,x (relative to T) is τ₀ of RNEA(q, q̇, q̈) on the whole tree with q̇26 = q̈26 = 0
//! and no external force: the x-force the trolley joint would have to transmit to move the
//! paddler and paddle as prescribed (the paper's M21 q̈1 + N2 q̇ + G2).

use std::sync::Arc;

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

use crate::error::SimError;
use crate::inverse_kinematics::motion::{MotionSource, PaddlerMotion};
use crate::inverse_kinematics::solver::{IkSolver, Kinematics};
use crate::inverse_kinematics::task_table::TaskTable;
use crate::inverse_kinematics::tasks::{cycle_frequency, external, fourier_with_phase, Tasks};
use crate::inverse_kinematics::whole_cycle::WholeCycle;
use crate::multibody::kinematics::{point_acceleration, point_position, point_velocity};
use crate::multibody::model::{Model, NJ};
use crate::multibody::rnea::rnea_from_kinematics;
use crate::multibody::spatial::Force;
use crate::params::TaskParams;

/// Where the seven task signals come from.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum TaskProvider {
    /// Fourier series (eq. 2) with the cycle phase β = Ω t + `phase0`.
    Fourier {
        /// Coefficients and stroke rate.
        params: TaskParams,
        /// Phase offset β0 [rad].
        phase0: f64,
    },
    /// The quadratic through the values and derivatives held at `t0`.
    External {
        /// Time the values refer to [s].
        t0: f64,
        /// Values.
        value: [f64; 7],
        /// First derivatives.
        d1: [f64; 7],
        /// Second derivatives.
        d2: [f64; 7],
    },
    /// A periodic table of the phase β = Ω t + `phase0` (Ω from the stroke rate of `params`).
    Table {
        /// The table (shared: copies of the provider do not copy it; a serialised provider
        /// holds it, so that a saved state is complete).
        table: Arc<TaskTable>,
        /// Stroke rate (the coefficients are not used).
        params: TaskParams,
        /// Phase offset β0 [rad].
        phase0: f64,
        /// Added to the paddle position Px, Py, Pz [m]: the athlete's mean paddle position
        /// minus the table's (`task.followAthlete`; 0 with the reference athlete).
        #[serde(default)]
        offset: [f64; 3],
    },
}

impl TaskProvider {
    /// The Fourier source of `params` with zero phase offset.
    pub fn fourier(params: TaskParams) -> Self {
        TaskProvider::Fourier {
            params,
            phase0: 0.0,
        }
    }

    /// The table of the Table source.
    pub fn table(&self) -> Option<Arc<TaskTable>> {
        match self {
            TaskProvider::Table { table, .. } => Some(table.clone()),
            _ => None,
        }
    }

    /// The task jets at time `t` [s].
    pub fn tasks(&self, t: f64) -> Tasks {
        match self {
            TaskProvider::Fourier { params, phase0 } => fourier_with_phase(params, t, *phase0),
            TaskProvider::External { t0, value, d1, d2 } => external(*t0, value, d1, d2, t),
            TaskProvider::Table {
                table,
                params,
                phase0,
                offset,
            } => {
                let mut x = table.tasks(t, cycle_frequency(params), *phase0);
                for (j, o) in x.x.iter_mut().zip(offset) {
                    j.v += o;
                }
                x
            }
        }
    }

    /// For periodic tasks (Fourier, Table), the task jets at cycle phase `beta` [rad] with
    /// unit phase rate (time derivatives are then phase derivatives); `None` for External.
    pub fn phase_tasks(&self, beta: f64) -> Option<Tasks> {
        match self {
            TaskProvider::Fourier { params, .. } => {
                let mut unit = *params;
                unit.stroke_rate = 120.0 / (2.0 * std::f64::consts::PI);
                Some(fourier_with_phase(&unit, beta, 0.0))
            }
            TaskProvider::Table { table, offset, .. } => {
                let mut x = table.tasks(beta, 1.0, 0.0);
                for (j, o) in x.x.iter_mut().zip(offset) {
                    j.v += o;
                }
                Some(x)
            }
            TaskProvider::External { .. } => None,
        }
    }

    /// Cycle phase β = Ω t + β0 of periodic tasks at time `t` [s] and the phase rate Ω
    /// [rad/s]; `None` for External.
    pub fn phase(&self, t: f64) -> Option<(f64, f64)> {
        match self {
            TaskProvider::Fourier { params, phase0 }
            | TaskProvider::Table { params, phase0, .. } => {
                let omega = cycle_frequency(params);
                Some((omega * t + phase0, omega))
            }
            TaskProvider::External { .. } => None,
        }
    }
}

/// Joint acceleration above which the motion has an artefact [rad/s²]: 6.7 times the default
/// run's largest (45 rad/s²), where the paper's criterion's fold reached 367 rad/s² in the
/// thesis' motion; a joint reaching 6 rad/s within 20 ms. No paddler's joint accelerates so
/// fast: such a node is the resolution's snap (a fold it crossed smoothly, or a reference it
/// follows too closely), whatever the task source.
pub const JOINT_ACC_ARTEFACT: f64 = 300.0;

/// Inverse-kinematics statistics gathered while the dynamics evaluates the motion.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct IkStats {
    /// Largest task residual seen [m].
    pub max_residual: f64,
    /// Evaluations that did not converge (unreachable tasks).
    pub unconverged: u64,
    /// Branch jumps detected.
    pub jumps: u64,
    /// Evaluations.
    pub evaluations: u64,
    /// Excursions of a joint acceleration (q1…q22) above [`JOINT_ACC_ARTEFACT`] at the
    /// evaluated nodes: each run of consecutive nodes above it counts once.
    #[serde(default)]
    pub artefacts: u64,
    /// Whether the last evaluated node was above [`JOINT_ACC_ARTEFACT`].
    #[serde(default)]
    pub in_artefact: bool,
}

impl IkStats {
    /// Records the joint accelerations of an evaluated node ([`IkStats::artefacts`]).
    pub fn record_accelerations(&mut self, k: &Kinematics) {
        let largest = (1..=crate::params::N_PADDLER)
            .map(|j| k.qdd[j].abs())
            .fold(0.0, f64::max);
        // a non-finite acceleration is an artefact too (NaN compares false)
        let over = largest.is_nan() || largest > JOINT_ACC_ARTEFACT;
        if over && !self.in_artefact {
            self.artefacts += 1;
        }
        self.in_artefact = over;
    }
}

/// Tip kinematics in T of a solved pose (the IK workspace holds its kinematics).
pub fn motion_of(model: &Model, ik: &mut IkSolver, k: &Kinematics) -> PaddlerMotion {
    let lm = &model.landmarks;
    let d = &ik.data;
    let mut pos = [Vector3::zeros(); 2];
    let mut vel = [Vector3::zeros(); 2];
    let mut acc = [Vector3::zeros(); 2];
    for s in 0..2 {
        let j = lm.hand_joint[s];
        pos[s] = point_position(d, j, &lm.tip[s]);
        vel[s] = point_velocity(d, j, &pos[s]);
        acc[s] = point_acceleration(d, j, &pos[s]);
    }
    let none = [Force::zero(); NJ];
    rnea_from_kinematics(model, &mut ik.data, &k.qd, &none);
    PaddlerMotion {
        t: k.tasks.t,
        tip_pos: pos,
        tip_vel: vel,
        tip_acc: acc,
        mass: model.paddler_mass,
        mass_acc_x: ik.data.tau[0],
    }
}

/// A [`MotionSource`] over the model, the IK solver and a task provider.
pub struct PaddlerSource<'a> {
    /// The model.
    pub model: &'a Model,
    /// The solver (its warm start moves along).
    pub ik: &'a mut IkSolver,
    /// The task signals.
    pub tasks: &'a TaskProvider,
    /// Statistics of the evaluations.
    pub stats: &'a mut IkStats,
    /// The whole-cycle solution the motion follows (at the tasks' phase), if any.
    pub cycle: Option<&'a WholeCycle>,
}

impl MotionSource for PaddlerSource<'_> {
    fn motion(&mut self, t: f64) -> Result<PaddlerMotion, SimError> {
        let tk = self.tasks.tasks(t);
        let reference = match (self.cycle, self.tasks.phase(t)) {
            (Some(c), Some((beta, omega))) => Some(c.reference(beta, omega)),
            _ => None,
        };
        self.ik.set_reference(reference);
        let k = self.ik.solve(self.model, &tk)?;
        let s = &mut *self.stats;
        s.evaluations += 1;
        s.max_residual = s.max_residual.max(k.residual);
        s.unconverged += u64::from(!k.converged);
        s.jumps += u64::from(k.jumped);
        Ok(motion_of(self.model, self.ik, &k))
    }
}

/// The prescribed motion at one node, exact (from the IK), kept as plain data: tip
/// kinematics and the x-kinematics of the paddler's centre of mass, all relative to T.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct MotionNode {
    /// Time [s].
    pub t: f64,
    /// Tip positions [m], `[right, left]`.
    pub tip_pos: [[f64; 3]; 2],
    /// Tip velocities [m/s].
    pub tip_vel: [[f64; 3]; 2],
    /// Tip accelerations [m/s²].
    pub tip_acc: [[f64; 3]; 2],
    /// Paddler + paddle mass [kg].
    pub mass: f64,
    /// CoM x position [m].
    pub com_x: f64,
    /// CoM x velocity [m/s].
    pub com_v: f64,
    /// CoM x acceleration, Σ m a_x / m from the RNEA root row [m/s²].
    pub com_a: f64,
}

impl MotionNode {
    /// The node of a solved pose (the IK workspace holds its kinematics).
    pub fn of(model: &Model, ik: &mut IkSolver, k: &Kinematics) -> (Self, PaddlerMotion) {
        let m = motion_of(model, ik, k);
        let (mass, c, v, _) = crate::multibody::kinematics::center_of_mass(model, &ik.data, 1);
        let node = Self {
            t: m.t,
            tip_pos: [m.tip_pos[0].into(), m.tip_pos[1].into()],
            tip_vel: [m.tip_vel[0].into(), m.tip_vel[1].into()],
            tip_acc: [m.tip_acc[0].into(), m.tip_acc[1].into()],
            mass,
            com_x: c.x,
            com_v: v.x,
            com_a: m.mass_acc_x / mass,
        };
        (node, m)
    }

    /// The node as a [`PaddlerMotion`].
    pub fn motion(&self) -> PaddlerMotion {
        PaddlerMotion {
            t: self.t,
            tip_pos: [self.tip_pos[0].into(), self.tip_pos[1].into()],
            tip_vel: [self.tip_vel[0].into(), self.tip_vel[1].into()],
            tip_acc: [self.tip_acc[0].into(), self.tip_acc[1].into()],
            mass: self.mass,
            mass_acc_x: self.mass * self.com_a,
        }
    }
}

/// Quintic Hermite interpolation on [0, h] of a function with value, first and second
/// derivative given at both ends; returns value, first and second derivative at `s` ∈ [0, 1]
/// (errors O(h⁶), O(h⁵), O(h⁴)).
#[allow(clippy::too_many_arguments)]
pub fn hermite5(
    s: f64,
    h: f64,
    p0: f64,
    v0: f64,
    a0: f64,
    p1: f64,
    v1: f64,
    a1: f64,
) -> (f64, f64, f64) {
    // p(s) = Σ c_k s^k with the six end conditions (derivatives in s: v·h, a·h²)
    let d = p1 - (p0 + v0 * h + 0.5 * a0 * h * h);
    quintic(s, h, p0, v0, a0, d, v1, a1)
}

/// The quintic p(s) = Σ c_k s^k, s ∈ [0, 1], with p(0) = p0, p′(0) = v0 h, p″(0) = a0 h²,
/// p′(1) = v1 h, p″(1) = a1 h² and the position defect d = p(1) − (p0 + v0 h + a0 h²/2):
/// its value and its first two time derivatives at s.
#[allow(clippy::too_many_arguments)]
fn quintic(s: f64, h: f64, p0: f64, v0: f64, a0: f64, d: f64, v1: f64, a1: f64) -> (f64, f64, f64) {
    let (v0, v1, a0, a1) = (v0 * h, v1 * h, a0 * h * h, a1 * h * h);
    let c0 = p0;
    let c1 = v0;
    let c2 = 0.5 * a0;
    let e = v1 - (c1 + 2.0 * c2);
    let f = a1 - 2.0 * c2;
    let c3 = 10.0 * d - 4.0 * e + 0.5 * f;
    let c4 = -15.0 * d + 7.0 * e - f;
    let c5 = 6.0 * d - 3.0 * e + 0.5 * f;
    let p = c0 + s * (c1 + s * (c2 + s * (c3 + s * (c4 + s * c5))));
    let dp = c1 + s * (2.0 * c2 + s * (3.0 * c3 + s * (4.0 * c4 + s * 5.0 * c5)));
    let ddp = 2.0 * c2 + s * (6.0 * c3 + s * (12.0 * c4 + s * 20.0 * c5));
    (p, dp / h, ddp / (h * h))
}

/// Node spacing below which [`InterpolatedSource`] interpolates the velocity instead of the
/// position [s].
///
/// The quintic's acceleration carries the nodes' rounding, about 60 ε |p| / h² (the position
/// difference p1 − p0 − v0 h − a0 h²/2 is divided by h²): 3e-6 m/s² at 0.1 ms, but 12 m/s²
/// at 20 ns, enough to flip a freewheel's clutch-torque indicator, when a master takes a
/// tiny step (e.g. to land just after an event of another FMU). The quartic that interpolates
/// the velocity (the cubic Hermite of v0, a0, v1, a1, integrated from p0) carries only
/// 6 ε |v| / h there, and its truncation error h³ |v⁗| / 72 (≈ 4e-9 m/s² at 0.1 ms for the
/// tips' content near 3 Hz) stays below the quintic's rounding up to about 0.3 ms. Below
/// 0.1 ms the interval uses the quartic; above, the quintic (so the default 1 ms run is
/// unchanged).
pub const SHORT_INTERVAL: f64 = 1e-4;

/// The quintic Hermite of [`hermite5`] on a short interval: p1 is replaced by the end value
/// of the quartic that interpolates the velocity, p0 + h (v0 + v1)/2 + h² (a0 − a1)/12 (the
/// quintic through it is that quartic), so that the nodes' positions no longer enter the
/// acceleration. Same arguments and result as [`hermite5`], without p1.
pub fn hermite5_short(
    s: f64,
    h: f64,
    p0: f64,
    v0: f64,
    a0: f64,
    v1: f64,
    a1: f64,
) -> (f64, f64, f64) {
    // the position defect d = p1 − (p0 + v0 h + a0 h²/2) formed from the velocities and
    // accelerations alone (forming p1 would round it to ε |p0| again):
    // d = h (v1 − v0)/2 + h² (a0 − a1)/12 − a0 h²/2
    let d = 0.5 * h * (v1 - v0) + h * h * ((a0 - a1) / 12.0 - 0.5 * a0);
    quintic(s, h, p0, v0, a0, d, v1, a1)
}

/// The prescribed motion between two exact nodes, by quintic Hermite interpolation of the tip
/// positions and of the CoM x position (its second derivative gives Σ m a_x). The IK is solved
/// only at the nodes; between them the interpolation error (≈ (Ω h)⁴/384 relative on the
/// accelerations for a harmonic of frequency Ω and nodes h apart: 1e-10 for h = 2 ms at the
/// default stroke rate's second harmonic) stays far below the integrator tolerance. Nodes
/// closer than [`SHORT_INTERVAL`] use [`hermite5_short`] (the nodes' rounding would dominate).
#[derive(Debug, Clone, Copy)]
pub struct InterpolatedSource {
    /// Node at the start of the interval.
    pub a: MotionNode,
    /// Node at the end of the interval.
    pub b: MotionNode,
}

impl MotionSource for InterpolatedSource {
    fn motion(&mut self, t: f64) -> Result<PaddlerMotion, SimError> {
        let (a, b) = (&self.a, &self.b);
        let h = b.t - a.t;
        if !(t.is_finite() && h > 0.0) {
            return Err(SimError::Integration {
                time: t,
                reason: "motion requested outside the kinematic nodes".into(),
            });
        }
        if t == a.t {
            return Ok(a.motion());
        }
        if t == b.t {
            return Ok(b.motion());
        }
        let s = (t - a.t) / h;
        let mut m = PaddlerMotion {
            t,
            tip_pos: [Vector3::zeros(); 2],
            tip_vel: [Vector3::zeros(); 2],
            tip_acc: [Vector3::zeros(); 2],
            mass: a.mass,
            mass_acc_x: 0.0,
        };
        let short = h < SHORT_INTERVAL;
        let interp = |p0: f64, v0: f64, a0: f64, p1: f64, v1: f64, a1: f64| {
            if short {
                hermite5_short(s, h, p0, v0, a0, v1, a1)
            } else {
                hermite5(s, h, p0, v0, a0, p1, v1, a1)
            }
        };
        for side in 0..2 {
            for i in 0..3 {
                let (p, v, acc) = interp(
                    a.tip_pos[side][i],
                    a.tip_vel[side][i],
                    a.tip_acc[side][i],
                    b.tip_pos[side][i],
                    b.tip_vel[side][i],
                    b.tip_acc[side][i],
                );
                m.tip_pos[side][i] = p;
                m.tip_vel[side][i] = v;
                m.tip_acc[side][i] = acc;
            }
        }
        let (_, _, ca) = interp(a.com_x, a.com_v, a.com_a, b.com_x, b.com_v, b.com_a);
        m.mass_acc_x = a.mass * ca;
        Ok(m)
    }
}

#[cfg(test)]
mod tests {
    use super::{hermite5, hermite5_short, SHORT_INTERVAL};

    /// Nodes 20 ns apart on a tip-like signal (0.9 m offset, 2 m/s, a 3 Hz harmonic): the
    /// quintic's mid-interval acceleration carries the nodes' rounding (60 ε |p| / h², of order
    /// m/s²), the short-interval quartic stays at the exact value to 1e-6 m/s².
    #[test]
    fn short_intervals_interpolate_the_velocity_not_the_rounded_position() {
        let w = 2.0 * std::f64::consts::PI * 3.0;
        let f = |t: f64| 0.9 + 2.0 * t + 0.1 * (w * t).sin();
        let df = |t: f64| 2.0 + 0.1 * w * (w * t).cos();
        let ddf = |t: f64| -0.1 * w * w * (w * t).sin();
        let (mut worst_quintic, mut worst_short) = (0.0f64, 0.0f64);
        for k in 0..200 {
            let t0 = 3.15 + 1.3e-5 * k as f64;
            let h = 2e-8;
            assert!(h < SHORT_INTERVAL);
            let t1 = t0 + h;
            let h = t1 - t0; // the spacing the source sees
            for s in [0.25, 0.5, 0.75] {
                let exact = ddf(t0 + s * h);
                let (_, _, a) = hermite5(s, h, f(t0), df(t0), ddf(t0), f(t1), df(t1), ddf(t1));
                let (_, _, b) = hermite5_short(s, h, f(t0), df(t0), ddf(t0), df(t1), ddf(t1));
                worst_quintic = worst_quintic.max((a - exact).abs());
                worst_short = worst_short.max((b - exact).abs());
            }
        }
        println!("20 ns nodes: quintic {worst_quintic:e}, short {worst_short:e} m/s²");
        assert!(
            worst_quintic > 1e-2,
            "the rounding this guards against: {worst_quintic}"
        );
        assert!(worst_short < 1e-6, "{worst_short}");
    }

    #[test]
    fn quintic_hermite_reproduces_quintics_and_end_conditions() {
        let f = |x: f64| (1.0 + x * (0.3 + x * (-2.0 + x * (0.7 + x * (1.1 + 0.4 * x)))),);
        let df = |x: f64| 0.3 + x * (-4.0 + x * (2.1 + x * (4.4 + 2.0 * x)));
        let ddf = |x: f64| -4.0 + x * (4.2 + x * (13.2 + 8.0 * x));
        let (t0, h) = (0.4, 0.7);
        for k in 0..=10 {
            let s = k as f64 / 10.0;
            let x = t0 + s * h;
            let (p, v, a) = hermite5(
                s,
                h,
                f(t0).0,
                df(t0),
                ddf(t0),
                f(t0 + h).0,
                df(t0 + h),
                ddf(t0 + h),
            );
            assert!(
                (p - f(x).0).abs() < 1e-12
                    && (v - df(x)).abs() < 1e-11
                    && (a - ddf(x)).abs() < 1e-10
            );
        }
    }
}
