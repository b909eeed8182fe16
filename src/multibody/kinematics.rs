//! Forward kinematics: placements, velocities and accelerations of every joint frame.
//!
//!   oRᵢ = oR_λ(i) · Rᵢ⁰ · Rot(aᵢ, qᵢ),   opᵢ = op_λ(i) + oR_λ(i) pᵢ⁰ (+ oR_λ(i) Rᵢ⁰ aᵢ qᵢ if prismatic)
//!   Sᵢ = [a; o × a] (revolute) or [0; a] (prismatic), with a, o the axis and origin in W
//!   Vᵢ = V_λ(i) + Sᵢ q̇ᵢ
//!   Aᵢ = A_λ(i) + Sᵢ q̈ᵢ + Vᵢ ×ₘ Sᵢ q̇ᵢ      (Ṡᵢ = Vᵢ ×ₘ Sᵢ)
//! With q̈ = 0 the accelerations are the bias terms: the classical acceleration of a point p
//! then is J̇q̇ for that point.

use nalgebra::Vector3;

use super::{Data, VecQ};
use crate::multibody::model::{JointKind, Model, NJ};
use crate::multibody::spatial::{axis_angle, Motion};

/// Placements and motion subspaces for configuration `q`.
pub fn forward_placements(model: &Model, data: &mut Data, q: &VecQ) {
    for i in 0..NJ {
        place_joint(model, data, q, i);
    }
}

/// Placements of the listed joints only (in tree order; their ancestors must be current).
pub fn forward_placements_of(model: &Model, data: &mut Data, q: &VecQ, joints: &[usize]) {
    for &i in joints {
        place_joint(model, data, q, i);
    }
}

fn place_joint(model: &Model, data: &mut Data, q: &VecQ, i: usize) {
    {
        let jt = &model.joints[i];
        let (pr, pp) = match jt.parent {
            Some(p) => (data.o_r[p], data.o_p[p]),
            None => (nalgebra::Matrix3::identity(), Vector3::zeros()),
        };
        let base_r = pr * jt.placement_r;
        let mut origin = pp + pr * jt.placement_p;
        let axis_w = base_r * jt.axis;
        match jt.kind {
            JointKind::Revolute => {
                data.o_r[i] = base_r * axis_angle(&jt.axis, q[i]);
                data.s[i] = Motion::new(axis_w, origin.cross(&axis_w));
            }
            JointKind::Prismatic => {
                origin += axis_w * q[i];
                data.o_r[i] = base_r;
                data.s[i] = Motion::new(Vector3::zeros(), axis_w);
            }
        }
        data.o_p[i] = origin;
        data.axis[i] = axis_w;
    }
}

/// Spatial velocities for joint rates `qd` (placements must be current).
pub fn forward_velocities(model: &Model, data: &mut Data, qd: &VecQ) {
    for i in 0..NJ {
        let vp = model.joints[i].parent.map_or(Motion::zero(), |p| data.v[p]);
        data.v[i] = vp.add(&data.s[i].scale(qd[i]));
    }
}

/// Spatial accelerations for joint accelerations `qdd` (velocities must be current).
pub fn forward_accelerations(model: &Model, data: &mut Data, qd: &VecQ, qdd: &VecQ) {
    for i in 0..NJ {
        let ap = model.joints[i].parent.map_or(Motion::zero(), |p| data.a[p]);
        let sqd = data.s[i].scale(qd[i]);
        data.a[i] = ap
            .add(&data.s[i].scale(qdd[i]))
            .add(&data.v[i].cross_motion(&sqd));
    }
}

/// All three passes.
pub fn forward_kinematics(model: &Model, data: &mut Data, q: &VecQ, qd: &VecQ, qdd: &VecQ) {
    forward_placements(model, data, q);
    forward_velocities(model, data, qd);
    forward_accelerations(model, data, qd, qdd);
}

/// Position in W of the point `p_local` fixed in joint frame `j` [m].
pub fn point_position(data: &Data, j: usize, p_local: &Vector3<f64>) -> Vector3<f64> {
    data.o_p[j] + data.o_r[j] * p_local
}

/// Velocity in W of the point at `p` (in W) fixed in joint frame `j` [m/s].
pub fn point_velocity(data: &Data, j: usize, p: &Vector3<f64>) -> Vector3<f64> {
    data.v[j].point_velocity(p)
}

/// Classical acceleration in W of the point at `p` (in W) fixed in joint frame `j` [m/s²].
pub fn point_acceleration(data: &Data, j: usize, p: &Vector3<f64>) -> Vector3<f64> {
    let v = &data.v[j];
    let a = &data.a[j];
    a.v + a.w.cross(p) + v.w.cross(&v.point_velocity(p))
}

/// Inertias of the joint frames expressed in W (`data.inertia`), for the dynamics
/// (placements must be current).
pub fn world_inertias(model: &Model, data: &mut Data) {
    for i in 0..NJ {
        data.inertia[i] = model.joint_inertia[i].transformed(&data.o_r[i], &data.o_p[i]);
    }
}

/// Total mass, centre of mass, its velocity and acceleration in W of the bodies carried by
/// joints `first..NJ` (the paddler and paddle for `first = 1`) [kg, m, m/s, m/s²]
/// (velocities and accelerations as current in `data`).
pub fn center_of_mass(
    model: &Model,
    data: &Data,
    first: usize,
) -> (f64, Vector3<f64>, Vector3<f64>, Vector3<f64>) {
    let mut m = 0.0;
    let mut c = Vector3::zeros();
    let mut v = Vector3::zeros();
    let mut a = Vector3::zeros();
    for i in first..NJ {
        let bi = &model.joint_inertia[i];
        if bi.m == 0.0 {
            continue;
        }
        let ci = point_position(data, i, &bi.c);
        m += bi.m;
        c += ci * bi.m;
        v += point_velocity(data, i, &ci) * bi.m;
        a += point_acceleration(data, i, &ci) * bi.m;
    }
    (m, c / m, v / m, a / m)
}
