//! Analytic frame Jacobians and the Hessian contraction used by the inverse kinematics.
//!
//! For a point p carried by joint frame j, column k (joint k supporting j) of the linear
//! Jacobian is S_k,v + S_k,ω × p, i.e. a_k × (p − o_k) for a revolute joint and a_k for a
//! prismatic one; the angular column is a_k (revolute) or 0. For a direction u fixed in the
//! frame, ∂u/∂q_k = a_k × u.
//! Second derivatives, for revolute joints k (ancestor) and l (k itself or a descendant):
//!   ∂²p/∂q_k∂q_l = a_k × (a_l × (p − o_l)),   ∂²u/∂q_k∂q_l = a_k × (a_l × u).

use nalgebra::Vector3;

use super::Data;
use crate::multibody::model::{JointKind, Model, NJ};

/// Linear Jacobian columns of the point `p` (in W) carried by joint frame `j`; columns of
/// joints not supporting `j` are zero.
pub fn point_jacobian(
    model: &Model,
    data: &Data,
    j: usize,
    p: &Vector3<f64>,
    out: &mut [Vector3<f64>; NJ],
) {
    for (k, col) in out.iter_mut().enumerate() {
        *col = if model.supports(k, j) {
            let s = &data.s[k];
            s.v + s.w.cross(p)
        } else {
            Vector3::zeros()
        };
    }
}

/// Angular Jacobian columns of joint frame `j` (zero for prismatic and non-supporting joints).
pub fn angular_jacobian(model: &Model, data: &Data, j: usize, out: &mut [Vector3<f64>; NJ]) {
    for (k, col) in out.iter_mut().enumerate() {
        *col = if model.supports(k, j) && model.joints[k].kind == JointKind::Revolute {
            data.axis[k]
        } else {
            Vector3::zeros()
        };
    }
}

/// Second derivative ∂²p/∂q_k∂q_l of a point `p` (in W) carried by joint frame `j`, for two
/// revolute joints supporting `j` (order-independent).
pub fn point_hessian(data: &Data, k: usize, l: usize, p: &Vector3<f64>) -> Vector3<f64> {
    let (a, b) = if k <= l { (k, l) } else { (l, k) };
    data.axis[a].cross(&data.axis[b].cross(&(p - data.o_p[b])))
}

/// Second derivative ∂²u/∂q_k∂q_l of a direction `u` (in W) fixed in a frame supported by
/// the revolute joints k and l.
pub fn direction_hessian(data: &Data, k: usize, l: usize, u: &Vector3<f64>) -> Vector3<f64> {
    let (a, b) = if k <= l { (k, l) } else { (l, k) };
    data.axis[a].cross(&data.axis[b].cross(u))
}
