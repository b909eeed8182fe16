//! The prescribed paddler motion as the ergometer dynamics sees it: task source → inverse
//! kinematics → paddle-tip kinematics and the root row of the tree's inverse dynamics.
//!
//! Σ_b m_b a_b,x (relative to T) is τ₀ of RNEA(q, q̇, q̈) on the whole tree with q̇26 = q̈26 = 0
//! and no external force: the x-force the trolley joint would have to transmit to move the
//! paddler and paddle as prescribed (the paper's M21 q̈1 + N2 q̇ + G2).

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

use crate::algorithms::kinematics::{point_acceleration, point_position, point_velocity};
use crate::algorithms::rnea::rnea_from_kinematics;
use crate::error::SimError;
use crate::ik::{IkSolver, Kinematics};
use crate::model::{Model, NJ};
use crate::motion::{MotionSource, PaddlerMotion};
use crate::params::TaskParams;
use crate::spatial::Force;
use crate::tasks::{external, fourier, Tasks};

/// Where the seven task signals come from.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum TaskProvider {
    /// Fourier series (eq. 2).
    Fourier(TaskParams),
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
}

impl TaskProvider {
    /// The task jets at time `t` [s].
    pub fn tasks(&self, t: f64) -> Tasks {
        match self {
            TaskProvider::Fourier(p) => fourier(p, t),
            TaskProvider::External { t0, value, d1, d2 } => external(*t0, value, d1, d2, t),
        }
    }
}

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
}

impl MotionSource for PaddlerSource<'_> {
    fn motion(&mut self, t: f64) -> Result<PaddlerMotion, SimError> {
        let tk = self.tasks.tasks(t);
        let k = self.ik.solve(self.model, &tk)?;
        let s = &mut *self.stats;
        s.evaluations += 1;
        s.max_residual = s.max_residual.max(k.residual);
        s.unconverged += u64::from(!k.converged);
        s.jumps += u64::from(k.jumped);
        Ok(motion_of(self.model, self.ik, &k))
    }
}
