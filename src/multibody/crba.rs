//! Composite rigid-body algorithm: the joint-space mass matrix M(q).
//!
//!   I^c_i = Iᵢ + Σ_{children c} I^c_c      (composite inertia of the subtree of i)
//!   M_ij = M_ji = S_jᵀ I^c_i S_i   for every j supporting i.

use super::kinematics::forward_placements;
use super::{Data, VecQ};
use crate::multibody::model::{Model, NJ};

/// Mass matrix of configuration `q`, written to `data.mass`.
pub fn crba(model: &Model, data: &mut Data, q: &VecQ) {
    forward_placements(model, data, q);
    super::kinematics::world_inertias(model, data);
    data.composite = data.inertia;
    for i in (0..NJ).rev() {
        if let Some(p) = model.joints[i].parent {
            let ci = data.composite[i];
            data.composite[p] = data.composite[p].add(&ci);
        }
    }
    data.mass.fill(0.0);
    for i in 0..NJ {
        let fi = data.composite[i].apply(&data.s[i]);
        for j in 0..=i {
            if model.supports(j, i) {
                let mij = data.s[j].dot(&fi);
                data.mass[(i, j)] = mij;
                data.mass[(j, i)] = mij;
            }
        }
    }
}
