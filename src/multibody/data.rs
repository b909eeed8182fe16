//! The workspace of the rigid-body algorithms, sized once from the model and written by every
//! algorithm (Pinocchio's Data). All spatial quantities are in W at its origin (see
//! [`crate::multibody::spatial`]).

use nalgebra::{Matrix3, SMatrix, Vector3};

use crate::multibody::model::{NJ, NQ};
use crate::multibody::spatial::{Force, Inertia, Motion};

/// Configuration-sized vector.
pub type VecQ = nalgebra::SVector<f64, NQ>;
/// Configuration-sized square matrix.
pub type MatQ = SMatrix<f64, NQ, NQ>;

/// Workspace and results of the algorithms, sized once from the model.
#[derive(Debug, Clone)]
pub struct Data {
    /// Rotation of each joint frame in W (`oRi`).
    pub o_r: [Matrix3<f64>; NJ],
    /// Origin of each joint frame in W (`opi`) [m].
    pub o_p: [Vector3<f64>; NJ],
    /// Joint axis in W.
    pub axis: [Vector3<f64>; NJ],
    /// Motion subspace S_i in W at O.
    pub s: [Motion; NJ],
    /// Spatial velocity of each joint frame in W at O.
    pub v: [Motion; NJ],
    /// Spatial acceleration of each joint frame in W at O (gravity not included).
    pub a: [Motion; NJ],
    /// Inertia carried by each joint frame, expressed in W.
    pub inertia: [Inertia; NJ],
    /// Body forces (RNEA) / composite inertias (CRBA) workspace.
    pub f: [Force; NJ],
    /// Composite rigid-body inertias (CRBA).
    pub composite: [Inertia; NJ],
    /// Generalized forces from RNEA [N, N·m].
    pub tau: VecQ,
    /// Joint-space mass matrix from CRBA.
    pub mass: MatQ,
}

impl Default for Data {
    fn default() -> Self {
        Self::new()
    }
}

impl Data {
    /// Allocates the workspace (all on the stack or inline; no heap).
    pub fn new() -> Self {
        Self {
            o_r: [Matrix3::identity(); NJ],
            o_p: [Vector3::zeros(); NJ],
            axis: [Vector3::zeros(); NJ],
            s: [Motion::zero(); NJ],
            v: [Motion::zero(); NJ],
            a: [Motion::zero(); NJ],
            inertia: [Inertia::zero(); NJ],
            f: [Force::zero(); NJ],
            composite: [Inertia::zero(); NJ],
            tau: VecQ::zeros(),
            mass: MatQ::zeros(),
        }
    }
}
