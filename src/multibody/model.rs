//! The paddler–paddle–trolley kinematic tree (`docs/MODEL.md`, section 2 "The tree"), built once
//! from parameters and never changed afterwards (the per-evaluation workspace lives in
//! [`crate::multibody::Data`]).
//!
//! Coordinates: the model's configuration vector has `NQ = 23` entries, index 0 the trolley
//! translation q26 and index k = 1..22 the paddler's q_k. Joint k of the tree moves
//! coordinate k, and every joint's parent has a lower index. Multi-axis anatomical joints are
//! chains of revolute joints with massless intermediate frames (Cardan sequences: hip flexion
//! then abduction; lumbar flexion, lateral bending, axial rotation; shoulder flexion,
//! abduction, internal rotation; elbow flexion then pronation).
//!
//! Zero pose: the anatomical standing pose with every joint frame parallel to W (segments
//! vertical, arms hanging, palms facing the thighs, thumbs forward). Axes (unit vectors in the
//! joint frame) give positive flexion, abduction, internal rotation and pronation on both sides:
//!   hip/shoulder flexion −y, knee +y, elbow flexion −y, trunk flexion +y;
//!   abduction −x (right), +x (left); lateral bending +x (towards the right);
//!   shoulder internal rotation and pronation +z (right), −z (left);
//!   wrist flexion +x (right), −x (left); pelvis and thorax rotation +z.
//! Grip: the paddle shaft crosses each hand at half the hand length from the wrist, offset
//! towards the palm, along the hand's x axis (thumb side), with the paddle middle on the thumb
//! side at the grip half-spacing. Hence the right hand's x axis points from the right tip to
//! the middle (x_R = −d) and the left hand's from the middle to the left tip... reversed:
//! x_L = +d, where d is the unit vector from the middle to the right tip.

use nalgebra::{Matrix3, Vector3};

use crate::error::SimError;
use crate::multibody::spatial::Inertia;
use crate::params::{GeometryParams, Params};

pub use super::anthropometry::Anthropometry;

/// Number of tree coordinates (q26 and q1..q22).
pub const NQ: usize = 23;
/// Number of joints of the tree (one per coordinate).
pub const NJ: usize = NQ;
/// Number of bodies of the kayaker–paddle–trolley tree.
pub const NB: usize = 18;

/// Coordinate index of the trolley translation q26.
pub const Q_TROLLEY: usize = 0;
/// Coordinate index of q_k (k = 1..22) is k.
pub const fn qi(k: usize) -> usize {
    k
}

/// Joint type.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum JointKind {
    /// Rotation about the axis.
    Revolute,
    /// Translation along the axis.
    Prismatic,
}

/// One single-axis joint of the tree.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Joint {
    /// Name (the FMU's joint names, `docs/MODEL.md` section 11 "The FMU").
    pub name: &'static str,
    /// Parent joint index, `None` for the world.
    pub parent: Option<usize>,
    /// Revolute or prismatic.
    pub kind: JointKind,
    /// Unit axis in the joint's own frame (equal to its axis in the parent frame).
    pub axis: Vector3<f64>,
    /// Rotation of the joint frame relative to the parent joint frame at q = 0.
    pub placement_r: Matrix3<f64>,
    /// Origin of the joint frame in the parent joint frame [m].
    pub placement_p: Vector3<f64>,
}

/// One rigid body of the tree, attached to a joint frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Body {
    /// Name.
    pub name: &'static str,
    /// Joint frame that carries it.
    pub joint: usize,
    /// Inertia in the joint frame (CoM and central tensor in joint-frame axes).
    pub inertia: Inertia,
    /// Segment length [m] (0 for the trolley).
    pub length: f64,
}

/// Points and directions fixed in body frames that the tasks and contacts use.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Landmarks {
    /// Joint index of each hand (and half-paddle), `[right, left]`.
    pub hand_joint: [usize; 2],
    /// Grip point in each hand frame [m].
    pub grip: [Vector3<f64>; 2],
    /// Paddle middle of each half-paddle, in the hand frame [m].
    pub paddle_middle: [Vector3<f64>; 2],
    /// Paddle tip of each half-paddle, in the hand frame [m].
    pub tip: [Vector3<f64>; 2],
    /// Shaft axis of each half-paddle in the hand frame (the hand's x axis).
    pub shaft_axis: Vector3<f64>,
    /// Joint index of each shank (and foot).
    pub shank_joint: [usize; 2],
    /// Ankle joint centre in the shank frame [m].
    pub ankle: [Vector3<f64>; 2],
    /// Footrest point (ankle target) in T [m].
    pub footrest: [Vector3<f64>; 2],
    /// Seat contact point S in the pelvis frame [m].
    pub seat: Vector3<f64>,
}

/// The immutable model.
#[derive(Debug, Clone)]
pub struct Model {
    /// Joints in tree order (parent index < child index).
    pub joints: [Joint; NJ],
    /// The 18 bodies.
    pub bodies: [Body; NB],
    /// Combined inertia carried by each joint frame, in the joint frame.
    pub joint_inertia: [Inertia; NJ],
    /// `support[j]` has bit k set when joint k is joint j or one of its ancestors.
    pub support: [u32; NJ],
    /// Task and contact landmarks.
    pub landmarks: Landmarks,
    /// Anthropometry used.
    pub anthropometry: Anthropometry,
    /// Total mass of the paddler and paddle [kg].
    pub paddler_mass: f64,
    /// Trolley mass [kg].
    pub trolley_mass: f64,
    /// Gravity in W [m/s²].
    pub gravity: Vector3<f64>,
    /// Height of the head's base (MIDG) above the shoulder line [m].
    pub head_offset: f64,
}

/// Standard gravity [m/s²].
pub const G: f64 = 9.81;

fn rod_inertia(m: f64, length: f64, center: Vector3<f64>, axis: Vector3<f64>) -> Inertia {
    // thin uniform rod: m L²/12 about any axis normal to it, 0 about its own axis
    let i = m * length * length / 12.0;
    Inertia {
        m,
        c: center,
        ic: (Matrix3::identity() - axis * axis.transpose()) * i,
    }
}

fn segment(m: f64, com: Vector3<f64>, moments: [f64; 3]) -> Inertia {
    Inertia {
        m,
        c: com,
        ic: Matrix3::from_diagonal(&Vector3::new(moments[0], moments[1], moments[2])),
    }
}

impl Model {
    /// Builds the model from validated parameters.
    pub fn new(p: &Params) -> Result<Self, SimError> {
        p.validate()?;
        let g = &p.geometry;
        let a = Anthropometry::new(&p.athlete);
        let joints = joints(g, &a);
        let grip = grips(g, &a);
        let bodies = bodies(g, &a, grip);
        let mut joint_inertia = [Inertia::zero(); NJ];
        for body in &bodies {
            joint_inertia[body.joint] = joint_inertia[body.joint].add(&body.inertia);
        }
        let mut support = [0u32; NJ];
        for (k, jt) in joints.iter().enumerate() {
            support[k] = (1 << k) | jt.parent.map_or(0, |pa| support[pa]);
        }
        let paddler_mass = bodies[1..].iter().map(|b| b.inertia.m).sum();
        let landmarks = landmarks(g, &a, grip);
        Ok(Self {
            joints,
            bodies,
            joint_inertia,
            support,
            landmarks,
            anthropometry: a,
            paddler_mass,
            trolley_mass: g.trolley_mass,
            gravity: Vector3::new(0.0, 0.0, -G),
            head_offset: g.neck_height,
        })
    }

    /// True when joint `k` is joint `j` or one of its ancestors.
    #[inline]
    pub fn supports(&self, k: usize, j: usize) -> bool {
        self.support[j] & (1 << k) != 0
    }
}

/// The 23 joints in tree order: name, parent, kind, axis in the joint frame and the
/// placement of the joint frame in its parent's [m] (every joint frame parallel to its
/// parent's in the zero pose; the axes give positive flexion, abduction, internal rotation and
/// pronation on both sides, see the module header).
fn joints(g: &GeometryParams, a: &Anthropometry) -> [Joint; NJ] {
    let (x, y, z, o) = (Vector3::x(), Vector3::y(), Vector3::z(), Vector3::zeros());
    let at = |px: f64, py: f64, pz: f64| Vector3::new(px, py, pz);
    let j = |name, parent, kind, axis: Vector3<f64>, placement_p: Vector3<f64>| Joint {
        name,
        parent,
        kind,
        axis,
        placement_r: Matrix3::identity(),
        placement_p,
    };
    use JointKind::{Prismatic as P, Revolute as R};
    let (lt, ua, fa) = (a.thigh.length, a.upper_arm.length, a.forearm.length);
    let (hw, sw, sh, lh) = (
        g.hip_half_width,
        g.shoulder_half_width,
        g.shoulder_height,
        g.lumbar_height,
    );
    #[rustfmt::skip]
    let joints = [
        //  name                      parent    kind axis placement
        j("trolleyPosition",          None,     P,   x,  o),
        j("pelvisRotation",           Some(0),  R,   z,  o),
        j("hipFlexionRight",          Some(1),  R,  -y,  at(0.0, -hw, 0.0)),
        j("hipAbductionRight",        Some(2),  R,  -x,  o),
        j("kneeFlexionRight",         Some(3),  R,   y,  at(0.0, 0.0, -lt)),
        j("hipFlexionLeft",           Some(1),  R,  -y,  at(0.0, hw, 0.0)),
        j("hipAbductionLeft",         Some(5),  R,   x,  o),
        j("kneeFlexionLeft",          Some(6),  R,   y,  at(0.0, 0.0, -lt)),
        j("thoraxFlexion",            Some(1),  R,   y,  at(0.0, 0.0, lh)),
        j("thoraxLateralBending",     Some(8),  R,   x,  o),
        j("thoraxRotation",           Some(9),  R,   z,  o),
        j("shoulderFlexionRight",     Some(10), R,  -y,  at(0.0, -sw, sh)),
        j("shoulderAbductionRight",   Some(11), R,  -x,  o),
        j("shoulderRotationRight",    Some(12), R,   z,  o),
        j("elbowFlexionRight",        Some(13), R,  -y,  at(0.0, 0.0, -ua)),
        j("forearmPronationRight",    Some(14), R,   z,  o),
        j("wristFlexionRight",        Some(15), R,   x,  at(0.0, 0.0, -fa)),
        j("shoulderFlexionLeft",      Some(10), R,  -y,  at(0.0, sw, sh)),
        j("shoulderAbductionLeft",    Some(17), R,   x,  o),
        j("shoulderRotationLeft",     Some(18), R,  -z,  o),
        j("elbowFlexionLeft",         Some(19), R,  -y,  at(0.0, 0.0, -ua)),
        j("forearmPronationLeft",     Some(20), R,  -z,  o),
        j("wristFlexionLeft",         Some(21), R,  -x,  at(0.0, 0.0, -fa)),
    ];
    joints
}

/// The grip points of the right and left hands in their hand frames [m]: half the hand length
/// from the wrist, offset towards the palm.
fn grips(g: &GeometryParams, a: &Anthropometry) -> [Vector3<f64>; 2] {
    [
        Vector3::new(0.0, g.grip_palm_offset, -0.5 * a.hand.length),
        Vector3::new(0.0, -g.grip_palm_offset, -0.5 * a.hand.length),
    ]
}

/// The 18 bodies with their inertia in the frame of the joint that carries them (de Leva
/// segments; the thorax is the middle and upper trunk together; each half-paddle a rod from
/// the paddle middle to its tip).
fn bodies(g: &GeometryParams, a: &Anthropometry, grip: [Vector3<f64>; 2]) -> [Body; NB] {
    let x = Vector3::x();
    let along = |z: f64| Vector3::new(0.0, 0.0, z);
    let (lo, mi, up, hd, ft) = (
        &a.lower_trunk,
        &a.middle_trunk,
        &a.upper_trunk,
        &a.head,
        &a.foot,
    );
    let pelvis = segment(lo.mass, along(lo.length - lo.com), lo.moments);
    let middle = segment(mi.mass, along(mi.length - mi.com), mi.moments);
    let upper = segment(up.mass, along(mi.length + up.length - up.com), up.moments);
    let thorax = middle.add(&upper);
    let head_base = g.shoulder_height + g.neck_height;
    let head = segment(hd.mass, along(head_base + hd.length - hd.com), hd.moments);
    let thigh = segment(a.thigh.mass, along(-a.thigh.com), a.thigh.moments);
    let shank = segment(a.shank.mass, along(-a.shank.com), a.shank.moments);
    // the foot's long axis is x: longitudinal moment about x, transverse about y,
    // sagittal about z (see the model document)
    let foot = segment(
        ft.mass,
        Vector3::new(g.heel_x + ft.com, 0.0, -a.shank.length + g.heel_z),
        [ft.moments[2], ft.moments[1], ft.moments[0]],
    );
    let upper_arm = segment(
        a.upper_arm.mass,
        along(-a.upper_arm.com),
        a.upper_arm.moments,
    );
    let forearm = segment(a.forearm.mass, along(-a.forearm.com), a.forearm.moments);
    let hand = segment(a.hand.mass, along(-a.hand.com), a.hand.moments);
    let s = g.grip_half_spacing;
    let half = 0.5 * g.paddle_length;
    let half_paddle =
        |grip: Vector3<f64>| rod_inertia(0.5 * g.paddle_mass, half, grip + x * (s - 0.5 * half), x);
    let trolley = Inertia {
        m: g.trolley_mass,
        c: Vector3::zeros(),
        ic: Matrix3::zeros(),
    };
    let b = |name, joint, inertia: Inertia, length| Body {
        name,
        joint,
        inertia,
        length,
    };
    [
        b("trolley", 0, trolley, 0.0),
        b("pelvis", 1, pelvis, lo.length),
        b("thorax", 10, thorax, mi.length + up.length),
        b("head", 10, head, hd.length),
        b("thighRight", 3, thigh, a.thigh.length),
        b("shankRight", 4, shank, a.shank.length),
        b("footRight", 4, foot, ft.length),
        b("thighLeft", 6, thigh, a.thigh.length),
        b("shankLeft", 7, shank, a.shank.length),
        b("footLeft", 7, foot, ft.length),
        b("upperArmRight", 13, upper_arm, a.upper_arm.length),
        b("forearmRight", 15, forearm, a.forearm.length),
        b("handRight", 16, hand, a.hand.length),
        b("halfPaddleRight", 16, half_paddle(grip[0]), half),
        b("upperArmLeft", 19, upper_arm, a.upper_arm.length),
        b("forearmLeft", 21, forearm, a.forearm.length),
        b("handLeft", 22, hand, a.hand.length),
        b("halfPaddleLeft", 22, half_paddle(grip[1]), half),
    ]
}

/// The points and directions the tasks and contacts use, in the frames of their joints [m].
fn landmarks(g: &GeometryParams, a: &Anthropometry, grip: [Vector3<f64>; 2]) -> Landmarks {
    let x = Vector3::x();
    let s = g.grip_half_spacing;
    let half = 0.5 * g.paddle_length;
    let [grip_r, grip_l] = grip;
    Landmarks {
        hand_joint: [16, 22],
        grip,
        paddle_middle: [grip_r + x * s, grip_l + x * s],
        tip: [grip_r + x * (s - half), grip_l + x * (s - half)],
        shaft_axis: x,
        shank_joint: [4, 7],
        ankle: [Vector3::new(0.0, 0.0, -a.shank.length); 2],
        footrest: [
            Vector3::new(g.footrest_x, -g.footrest_half_width, g.footrest_z),
            Vector3::new(g.footrest_x, g.footrest_half_width, g.footrest_z),
        ],
        seat: Vector3::new(0.0, 0.0, g.seat_z),
    }
}
