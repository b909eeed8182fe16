//! Step 1 of the paper: the multibody tree of the paddler, the paddle and the trolley, and the
//! rigid-body algorithms over it (the paper's section 3; `docs/MODEL.md`, sections 2 "The tree" and
//! 3 "Anthropometry"). Pinocchio's split: a [`Model`] built once from the parameters and never
//! changed, a [`Data`] workspace that every algorithm writes into, free functions `algo(model,
//! data, …)`. Every spatial quantity is in the world frame W at its origin O.
//!
//! - [`spatial`]: Plücker algebra, V = [ω; v_O], F = [n_O; f], V ×ₘ M, V ×_f F, I·V.
//! - [`anthropometry`]: de Leva (1996) segment masses, CoM and radii of gyration,
//!   m = μ·mass, I_axis = m (r_axis L)².
//! - [`model`]: the 23-coordinate tree (q26, q1 … q22), joint axes, placements, bodies.
//! - [`data`]: the per-evaluation workspace ([`Data`]: oRᵢ, opᵢ, Sᵢ, Vᵢ, Aᵢ, Fᵢ, τ, M).
//! - [`kinematics`]: oRᵢ = oR_λ(i) Rᵢ⁰ Rot(aᵢ, qᵢ), Vᵢ = V_λ(i) + Sᵢ q̇ᵢ,
//!   Aᵢ = A_λ(i) + Sᵢ q̈ᵢ + Vᵢ ×ₘ Sᵢ q̇ᵢ.
//! - [`jacobian`]: point and direction Jacobians a_k × (p − o_k), a_k × u, and their second
//!   derivatives a_k × (a_l × (p − o_l)).
//! - [`rnea`]: τ = M(q) q̈ + N(q, q̇) q̇ + G(q) − Σ Jᵀ f_ext (recursive Newton–Euler).
//! - [`crba`]: M_ij = S_jᵀ I^c_i S_i (composite rigid bodies).
//! - [`biomod`]: the tree written as biorbd's `.bioMod`, for cross-checks in biorbd.

pub mod anthropometry;
pub mod biomod;
pub mod crba;
pub mod data;
pub mod jacobian;
pub mod kinematics;
pub mod model;
pub mod rnea;
pub mod spatial;

pub use data::{Data, MatQ, VecQ};
pub use model::Model;
