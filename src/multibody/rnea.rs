//! Recursive Newton–Euler inverse dynamics (Featherstone), spatial vectors in W at O.
//!
//!   forward:  Vᵢ, Aᵢ as in [`super::kinematics`], with A₀ offset by −g (gravity trick)
//!   bodies:   Fᵢ = Iᵢ (Aᵢ − a_g) + Vᵢ ×_f Iᵢ Vᵢ − Fᵢ^ext
//!   backward: F_λ(i) += Fᵢ,   τᵢ = Sᵢ · Fᵢ
//! τ = M(q) q̈ + N(q, q̇) q̇ + G(q) − Σ Jᵀ f_ext. Row 0 (the trolley translation q26) is the
//! x-force that moves the whole tree: with q̈26 = 0 it is Σ_b m_b a_b,x of the paddler relative to
//! T (the paper's M21 q̈1 + N2 q̇ + G2), gravity having no x component.

use super::kinematics::forward_kinematics;
use super::{Data, VecQ};
use crate::multibody::model::{Model, NJ};
use crate::multibody::spatial::{Force, Motion};

/// Generalized forces τ (written to `data.tau`) for `q, qd, qdd` and external spatial forces
/// `fext[i]` acting on the bodies of joint frame i (in W at O). Also leaves `data.f[i]`, the
/// spatial force transmitted by joint i from its parent to its subtree.
pub fn rnea(model: &Model, data: &mut Data, q: &VecQ, qd: &VecQ, qdd: &VecQ, fext: &[Force; NJ]) {
    forward_kinematics(model, data, q, qd, qdd);
    rnea_from_kinematics(model, data, qd, fext);
}

/// RNEA backward pass reusing the kinematics already in `data` (placements, velocities,
/// accelerations of the same q, q̇, q̈).
pub fn rnea_from_kinematics(model: &Model, data: &mut Data, qd: &VecQ, fext: &[Force; NJ]) {
    let _ = qd;
    super::kinematics::world_inertias(model, data);
    let up = Motion::new(nalgebra::Vector3::zeros(), -model.gravity);
    for i in 0..NJ {
        let inertia = &data.inertia[i];
        let a = data.a[i].add(&up);
        let v = &data.v[i];
        data.f[i] = inertia
            .apply(&a)
            .add(&v.cross_force(&inertia.apply(v)))
            .sub(&fext[i]);
    }
    for i in (0..NJ).rev() {
        data.tau[i] = data.s[i].dot(&data.f[i]);
        if let Some(p) = model.joints[i].parent {
            let fi = data.f[i];
            data.f[p] = data.f[p].add(&fi);
        }
    }
}
