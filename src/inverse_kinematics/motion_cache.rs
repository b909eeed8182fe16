//! The prescribed motion of Fourier tasks as a function of the cycle phase, solved once.
//!
//! With Fourier tasks the seven task signals are functions of the phase β = Ω t + β₀ alone,
//! and so is the inverse-kinematics solution (the minimum of the criterion on the task
//! manifold, followed continuously): q(t) = Q(β), q̇ = Q′(β) Ω, q̈ = Q″(β) Ω² for a constant
//! stroke rate. The cache solves the IK exactly at N phase nodes β_k = 2πk/N of one cycle,
//! with the tasks at unit phase rate (Ω = 1, so that the solver's rates are the phase
//! derivatives Q′, Q″), and stores at each node Q, Q′, Q″, the multipliers and their phase
//! rate, the tip kinematics P, P′, P″ and the centre of mass X, X′, X″ (x). Between nodes
//! every quantity is the quintic Hermite interpolant of its value and first two derivatives
//! (errors O(h⁶), O(h⁵), O(h⁴) in the value and the derivatives, h = 2π/N).
//!
//! The cache is valid only when the cycle closes: solved twice around from a cold start (the first
//! lap at every 16th node, to settle on the branch), the second lap must cross no fold or branch
//! jump, converge everywhere and return to its start (|ΔQ| ≤ 1e-9 rad). Otherwise the simulation
//! keeps solving the IK at every node. It depends on the task coefficients, the anthropometry and
//! the IK parameters, not on the stroke rate; it is never serialised (a function of the parameters,
//! rebuilt on demand). The tasks of a task table (the Table source) are a function of the same
//! phase, and are cached the same way (keyed by the table's content fingerprint).

use nalgebra::Vector3;

use crate::inverse_kinematics::motion::PaddlerMotion;
use crate::inverse_kinematics::paddler::{hermite5, MotionNode, TaskProvider};
use crate::inverse_kinematics::solver::{IkSolver, Kinematics, WarmStart, NT};
use crate::inverse_kinematics::task_table::TaskTable;
use crate::inverse_kinematics::tasks::{cycle_frequency, fourier_with_phase, Tasks};
use crate::inverse_kinematics::whole_cycle::WholeCycle;
use crate::multibody::model::{Model, NQ};
use crate::params::{TaskParams, MAX_HARMONICS, N_HIGHER};

/// What the cached motion is a function of.
// one per cache and built on the stack by `holds`: boxing the large variant would allocate
#[allow(clippy::large_enum_variant)]
#[derive(Debug, Clone, Copy, PartialEq)]
enum Key {
    /// Nothing solved yet.
    None,
    /// Fourier tasks: c1..c5, the number of harmonics and c6.. (those of harmonics above
    /// the number zeroed: the series ignores them).
    Fourier([[f64; 5]; 7], u32, [[f64; N_HIGHER]; 7]),
    /// A task table: its content fingerprint and number of intervals.
    Table(u64, usize),
}

fn key(task: &TaskParams) -> Key {
    let mut higher = task.higher;
    let used = 2 * (task.harmonics.min(MAX_HARMONICS) as usize).saturating_sub(2);
    for row in higher.iter_mut() {
        row[used..].fill(0.0);
    }
    Key::Fourier(task.coefficients, task.harmonics, higher)
}

fn table_key(table: &TaskTable) -> Key {
    Key::Table(table.fingerprint(), table.intervals())
}

/// Phase nodes per cycle.
pub const N_NODES: usize = 8192;

/// Node stride of the first (warm-up) lap.
const WARM_UP_STRIDE: usize = 16;

/// Largest |ΔQ| between the two laps at the cycle's start for the cache to be valid [rad].
const CLOSURE_TOL: f64 = 1e-9;

/// One phase node: values and first and second phase derivatives.
#[derive(Debug, Clone, Copy, Default)]
struct Node {
    q: [[f64; NQ]; 3],
    lambda: [[f64; NT]; 2],
    tip: [[[f64; 3]; 2]; 3],
    com: [f64; 3],
    residual: f64,
    conditioning: f64,
}

/// The cache (its storage is allocated once, at construction).
#[derive(Debug, Clone)]
pub struct MotionCache {
    nodes: Vec<Node>,
    /// Whether the nodes hold a closed, fold-free cycle of `coefficients`.
    valid: bool,
    /// The tasks the nodes were solved for.
    key: Key,
    /// Paddler + paddle mass [kg].
    mass: f64,
}

impl Default for MotionCache {
    fn default() -> Self {
        Self::new()
    }
}

impl MotionCache {
    /// An empty (invalid) cache with its storage.
    pub fn new() -> Self {
        Self {
            nodes: vec![Node::default(); N_NODES],
            valid: false,
            key: Key::None,
            mass: 0.0,
        }
    }

    /// Whether the cache holds the motion of `task`'s coefficients.
    pub fn holds(&self, task: &TaskParams) -> bool {
        self.valid && self.key == key(task)
    }

    /// Forgets the nodes.
    pub fn invalidate(&mut self) {
        self.valid = false;
    }

    /// Whether the cache holds the motion of the task table `table`.
    pub fn holds_table(&self, table: &TaskTable) -> bool {
        self.valid && self.key == table_key(table)
    }

    /// Solves the nodes for `task`'s coefficients with `ik` (its warm start is consumed).
    /// Returns whether the cycle closed (the cache is then valid). No allocation.
    pub fn build(&mut self, model: &Model, ik: &mut IkSolver, task: &TaskParams) -> bool {
        let mut unit = *task;
        // Ω = 2π rate / 120 = 1 rad/s: time is the phase, rates are phase derivatives
        unit.stroke_rate = 120.0 / (2.0 * std::f64::consts::PI);
        self.build_with(
            model,
            ik,
            key(task),
            |t| fourier_with_phase(&unit, t, 0.0),
            None,
        )
    }

    /// As [`MotionCache::build`], for the tasks of a task table (the Table source, whose
    /// phase β is the Fourier source's).
    pub fn build_table(&mut self, model: &Model, ik: &mut IkSolver, table: &TaskTable) -> bool {
        self.build_with(
            model,
            ik,
            table_key(table),
            |t| table.tasks(t, 1.0, 0.0),
            None,
        )
    }

    /// Solves the nodes for the periodic tasks of `provider` (Fourier or Table; false for
    /// External), following the whole-cycle solution `cycle` when there is one (each node is
    /// then the projection of its reference onto the task manifold, and its conditioning the
    /// whole-cycle problem's).
    pub fn build_periodic(
        &mut self,
        model: &Model,
        ik: &mut IkSolver,
        provider: &TaskProvider,
        cycle: Option<&WholeCycle>,
    ) -> bool {
        let key = match provider {
            TaskProvider::Fourier { params, .. } => key(params),
            TaskProvider::Table { table, .. } => table_key(table),
            TaskProvider::External { .. } => return false,
        };
        let built = self.build_with(
            model,
            ik,
            key,
            |b| provider.phase_tasks(b).unwrap_or_default(),
            cycle,
        );
        ik.set_reference(None);
        built
    }

    /// Solves the nodes for the tasks `at(β)` at unit phase rate (following `cycle`'s
    /// reference when there is one).
    fn build_with(
        &mut self,
        model: &Model,
        ik: &mut IkSolver,
        key: Key,
        at: impl Fn(f64) -> Tasks,
        cycle: Option<&WholeCycle>,
    ) -> bool {
        let h = 2.0 * std::f64::consts::PI / N_NODES as f64;
        self.valid = false;
        self.key = key;
        self.mass = model.paddler_mass;
        ik.clear_warm_start();
        let mut start = [0.0; NQ];
        for lap in 0..2 {
            // the warm-up lap at every 16th node, its last 16 nodes one by one, so that the
            // second lap's first node is warm-started from its neighbour (and converges as
            // tightly as the others: its interpolant divides its rounding by h²)
            let warm_up = (0..N_NODES - WARM_UP_STRIDE)
                .step_by(WARM_UP_STRIDE)
                .chain(N_NODES - WARM_UP_STRIDE..N_NODES);
            let nodes: &mut dyn Iterator<Item = usize> = if lap == 0 {
                &mut warm_up.into_iter()
            } else {
                &mut (0..N_NODES)
            };
            for k in nodes {
                let t = (lap * N_NODES + k) as f64 * h;
                ik.set_reference(cycle.map(|c| c.reference(t, 1.0)));
                let Ok(kin) = ik.solve(model, &at(t)) else {
                    return false;
                };
                if lap == 0 {
                    if k == 0 {
                        start = kin.q.into();
                    }
                    continue;
                }
                if !kin.converged || kin.jumped {
                    return false;
                }
                if k == 0 {
                    let gap = (1..NQ)
                        .map(|j| (kin.q[j] - start[j]).abs())
                        .fold(0.0, f64::max);
                    if gap > CLOSURE_TOL {
                        return false;
                    }
                }
                let w = *ik.warm_start();
                let (node, _) = MotionNode::of(model, ik, &kin);
                let n = &mut self.nodes[k];
                n.q = [kin.q.into(), kin.qd.into(), kin.qdd.into()];
                n.lambda = [w.lambda, w.lambda_d];
                n.tip = [node.tip_pos, node.tip_vel, node.tip_acc];
                n.com = [node.com_x, node.com_v, node.com_a];
                n.residual = kin.residual;
                n.conditioning = match cycle {
                    Some(c) => c.stats().conditioning,
                    None => kin.reduced_hessian_min,
                };
            }
        }
        self.valid = true;
        true
    }

    /// The kinematics, the motion node and the motion at time `tasks.t`, for the phase
    /// β = Ω t + `phase0` of `task`'s stroke rate, and the IK warm start of that instant.
    /// The cache must hold `task` ([`MotionCache::holds`]).
    pub fn evaluate(
        &self,
        task: &TaskParams,
        tasks: &Tasks,
        phase0: f64,
    ) -> (Kinematics, MotionNode, PaddlerMotion, WarmStart) {
        let t = tasks.t;
        let omega = cycle_frequency(task);
        let two_pi = 2.0 * std::f64::consts::PI;
        let h = two_pi / N_NODES as f64;
        let beta = (omega * t + phase0).rem_euclid(two_pi);
        let k = ((beta / h) as usize).min(N_NODES - 1);
        let s = ((beta - k as f64 * h) / h).clamp(0.0, 1.0);
        let (a, b) = (&self.nodes[k], &self.nodes[(k + 1) % N_NODES]);
        let (o1, o2) = (omega, omega * omega);
        let interp = |a: [f64; 3], b: [f64; 3]| -> (f64, f64, f64) {
            let (v, d, dd) = hermite5(s, h, a[0], a[1], a[2], b[0], b[1], b[2]);
            (v, d * o1, dd * o2)
        };
        let mut kin = Kinematics {
            tasks: *tasks,
            q: Default::default(),
            qd: Default::default(),
            qdd: Default::default(),
            residual: a.residual.max(b.residual),
            projected_gradient: 0.0,
            reduced_hessian_min: a.conditioning + s * (b.conditioning - a.conditioning),
            iterations: 0,
            converged: true,
            jumped: false,
        };
        for j in 1..NQ {
            let (v, d, dd) = interp(
                [a.q[0][j], a.q[1][j], a.q[2][j]],
                [b.q[0][j], b.q[1][j], b.q[2][j]],
            );
            kin.q[j] = v;
            kin.qd[j] = d;
            kin.qdd[j] = dd;
        }
        let mut warm = WarmStart {
            valid: true,
            t,
            q: kin.q.into(),
            qd: kin.qd.into(),
            qdd: kin.qdd.into(),
            lambda: [0.0; NT],
            lambda_d: [0.0; NT],
        };
        for r in 0..NT {
            // the multipliers as a cubic-accurate warm start only (value and phase rate)
            let (l0, l1) = (a.lambda[0][r], b.lambda[0][r]);
            let (d0, d1) = (a.lambda[1][r], b.lambda[1][r]);
            let (v, d, _) = hermite5(s, h, l0, d0, 0.0, l1, d1, 0.0);
            warm.lambda[r] = v;
            warm.lambda_d[r] = d * o1;
        }
        let mut node = MotionNode {
            t,
            mass: self.mass,
            ..Default::default()
        };
        for side in 0..2 {
            for i in 0..3 {
                let (v, d, dd) = interp(
                    [a.tip[0][side][i], a.tip[1][side][i], a.tip[2][side][i]],
                    [b.tip[0][side][i], b.tip[1][side][i], b.tip[2][side][i]],
                );
                node.tip_pos[side][i] = v;
                node.tip_vel[side][i] = d;
                node.tip_acc[side][i] = dd;
            }
        }
        let (x, v, acc) = interp(a.com, b.com);
        node.com_x = x;
        node.com_v = v;
        node.com_a = acc;
        let motion = PaddlerMotion {
            t,
            tip_pos: node.tip_pos.map(Vector3::from),
            tip_vel: node.tip_vel.map(Vector3::from),
            tip_acc: node.tip_acc.map(Vector3::from),
            mass: self.mass,
            mass_acc_x: self.mass * node.com_a,
        };
        (kin, node, motion, warm)
    }
}
