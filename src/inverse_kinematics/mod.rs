//! Step 2 of the paper: the inverse kinematics, from the seven kinematic tasks to the 22 joint
//! angles of the paddler with their exact rates (the paper's section 4; `docs/MODEL.md`,
//! sections 4 "Kinematic tasks", 5 "Inverse kinematics" and 6 "Kinematic nodes").
//!
//! - [`tasks`]: the task sources in the trolley frame T, Fourier (eq. 2)
//!   x = c1 + c2 cos β + c3 sin β + c4 cos 2β + c5 sin 2β, External and Table, with ẋ and ẍ.
//! - [`task_table`]: the Table source, one cycle as a periodic cubic spline of the phase.
//! - [`solver`]: one instant: the legs' square loops f(q) = a − F = 0 by Newton, the upper
//!   body's redundant task by minimising the criterion H on the task manifold (eq. 3),
//!   q̇ and q̈ from J q̇ = ẋ and J q̈ = ẍ − J̇ q̇ with the criterion's null-space terms.
//! - [`whole_cycle`]: the whole-cycle periodic resolution: minimise
//!   Φ = Σ_k [H + B](q_k) + Σ_k μ_k/h⁴ ‖Δ²u_k‖² over one cycle subject to the tasks at every
//!   node (reduced-space Newton, homotopy, bound barrier B), and the reference r(t) that the
//!   instant solver follows.
//! - [`motion_cache`]: q(t) = Q(β), q̇ = Q′ Ω, q̈ = Q″ Ω² from exact solutions at phase nodes.
//! - [`motion`]: what the ergometer dynamics needs of the paddler (tip kinematics in T, the
//!   root row Σ_b m_b a_b,x), as a function of time alone.
//! - [`input_cycle`]: the cycle External inputs paddle, learned from them: the period by the
//!   normalised squared difference of the signals a lag apart, the tasks by the Fourier series
//!   of the last period.
//! - [`paddler`]: the task source → inverse kinematics → tip kinematics chain that provides it.

pub mod input_cycle;
pub mod motion;
pub mod motion_cache;
pub mod paddler;
pub mod solver;
pub mod task_table;
pub mod tasks;
pub mod whole_cycle;
