//! Step 4 of the paper: the inverse dynamics, from the motion and the rope forces to the
//! contact forces and the joint torques (the paper's section 6; `docs/MODEL.md`, section 9
//! "Inverse dynamics").
//!
//! - [`torques`]: RNEA with the rope forces gives F₁, the wrench the trolley transmits; the
//!   contacts satisfy C λ_b = F₁; a second RNEA with every external force gives τ for
//!   q2..q22; with a rigid paddle the junction wrench w = −(BᵀB)⁻¹ Bᵀ τ₀,arms.
//! - [`contact`]: the seat and footrest forces: the paper's weighted pseudo-inverse
//!   λ_b = W⁻¹ Cᵀ (C W⁻¹ Cᵀ)⁻¹ F₁ (eq. 19), or the constrained distribution (unilateral seat,
//!   friction pyramids, strap and roll limits).
//! - [`qp`]: the dual active-set solver of the constrained distribution,
//!   min ½ λᵀ W λ subject to C λ = F₁ and G λ ≤ h, with the least-violation fallback.

pub mod contact;
pub mod qp;
pub mod torques;

pub use contact::ContactSolver;
pub use torques::*;
