//! Spatial (6-D) algebra in Plücker coordinates, all expressed in the world frame W at its
//! origin O (Featherstone's notation, one common frame for every body).
//!
//! A motion vector V = [ω; v_O] holds the angular velocity and the velocity of the body point
//! that momentarily coincides with O; a force vector F = [n_O; f] holds the moment about O and
//! the resultant force. For a revolute joint of unit axis a through point o the motion subspace
//! is S = [a; o × a]; for a prismatic joint along a it is S = [0; a]. Cross products:
//!   V ×ₘ M = [ω × m_ω; ω × m_v + v × m_ω],   V ×_f F = [ω × n + v × f; ω × f].
//! A rigid body of mass m, centre of mass c (in W) and central inertia I_c (in W) has
//!   I·V = [I_c ω + c × m (v + ω × c); m (v + ω × c)].
//! The classical acceleration of a point p of a body with spatial velocity V and spatial
//! acceleration A = [α; a_O] is  p̈ = a_O + α × p + ω × (v_O + ω × p).

use nalgebra::{Matrix3, Vector3};

/// A spatial motion vector (velocity, acceleration, motion subspace) in W at O.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Motion {
    /// Angular part [rad/s or rad/s²].
    pub w: Vector3<f64>,
    /// Linear part at the origin O [m/s or m/s²].
    pub v: Vector3<f64>,
}

/// A spatial force vector in W at O.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Force {
    /// Moment about O [N·m].
    pub n: Vector3<f64>,
    /// Resultant force [N].
    pub f: Vector3<f64>,
}

impl Motion {
    /// The zero motion.
    pub fn zero() -> Self {
        Self::default()
    }
    /// Motion from its angular and linear parts.
    pub fn new(w: Vector3<f64>, v: Vector3<f64>) -> Self {
        Self { w, v }
    }
    /// `self * s` (scaling).
    pub fn scale(&self, s: f64) -> Self {
        Self::new(self.w * s, self.v * s)
    }
    /// Sum.
    pub fn add(&self, o: &Motion) -> Self {
        Self::new(self.w + o.w, self.v + o.v)
    }
    /// Motion cross product V ×ₘ M.
    pub fn cross_motion(&self, m: &Motion) -> Motion {
        Motion::new(self.w.cross(&m.w), self.w.cross(&m.v) + self.v.cross(&m.w))
    }
    /// Force cross product V ×_f F.
    pub fn cross_force(&self, f: &Force) -> Force {
        Force {
            n: self.w.cross(&f.n) + self.v.cross(&f.f),
            f: self.w.cross(&f.f),
        }
    }
    /// Power pairing M · F.
    pub fn dot(&self, f: &Force) -> f64 {
        self.w.dot(&f.n) + self.v.dot(&f.f)
    }
    /// Velocity of the point `p` (in W) of a body moving with this spatial velocity.
    pub fn point_velocity(&self, p: &Vector3<f64>) -> Vector3<f64> {
        self.v + self.w.cross(p)
    }
}

impl Force {
    /// The zero force.
    pub fn zero() -> Self {
        Self::default()
    }
    /// A pure force `f` [N] applied at the point `p` [m] (in W).
    pub fn at_point(f: &Vector3<f64>, p: &Vector3<f64>) -> Self {
        Self {
            n: p.cross(f),
            f: *f,
        }
    }
    /// Sum.
    pub fn add(&self, o: &Force) -> Self {
        Self {
            n: self.n + o.n,
            f: self.f + o.f,
        }
    }
    /// Difference.
    pub fn sub(&self, o: &Force) -> Self {
        Self {
            n: self.n - o.n,
            f: self.f - o.f,
        }
    }
    /// Moment about the point `p` (in W) [N·m].
    pub fn moment_about(&self, p: &Vector3<f64>) -> Vector3<f64> {
        self.n - p.cross(&self.f)
    }
}

/// Rigid-body inertia expressed in W: mass, CoM position and central inertia tensor.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Inertia {
    /// Mass [kg].
    pub m: f64,
    /// Centre of mass in W [m].
    pub c: Vector3<f64>,
    /// Inertia tensor about the CoM, axes of W [kg·m²].
    pub ic: Matrix3<f64>,
}

impl Default for Inertia {
    fn default() -> Self {
        Self::zero()
    }
}

impl Inertia {
    /// Zero inertia (massless frame).
    pub fn zero() -> Self {
        Self {
            m: 0.0,
            c: Vector3::zeros(),
            ic: Matrix3::zeros(),
        }
    }
    /// I·V: the spatial momentum of a body moving with spatial velocity `v`.
    pub fn apply(&self, v: &Motion) -> Force {
        let vc = v.v + v.w.cross(&self.c);
        let h = vc * self.m;
        Force {
            n: self.ic * v.w + self.c.cross(&h),
            f: h,
        }
    }
    /// Composite inertia of two bodies (parallel-axis theorem).
    pub fn add(&self, o: &Inertia) -> Inertia {
        let m = self.m + o.m;
        if m <= 0.0 {
            return Inertia::zero();
        }
        let c = (self.c * self.m + o.c * o.m) / m;
        let shift = |mass: f64, d: Vector3<f64>| {
            (Matrix3::identity() * d.dot(&d) - d * d.transpose()) * mass
        };
        Inertia {
            m,
            c,
            ic: self.ic + shift(self.m, self.c - c) + o.ic + shift(o.m, o.c - c),
        }
    }
    /// The same body after a rigid motion x ↦ R x + p.
    pub fn transformed(&self, r: &Matrix3<f64>, p: &Vector3<f64>) -> Inertia {
        Inertia {
            m: self.m,
            c: r * self.c + p,
            ic: r * self.ic * r.transpose(),
        }
    }
}

/// The skew-symmetric matrix [a]× with [a]× b = a × b.
pub fn skew(a: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -a.z, a.y, a.z, 0.0, -a.x, -a.y, a.x, 0.0)
}

/// Rotation matrix of angle `q` [rad] about the unit axis `a` (Rodrigues).
pub fn axis_angle(a: &Vector3<f64>, q: f64) -> Matrix3<f64> {
    let (s, c) = q.sin_cos();
    let k = skew(a);
    Matrix3::identity() + k * s + k * k * (1.0 - c)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn point_force_moment_and_composite_inertia() {
        let f = Force::at_point(&Vector3::new(0.0, 0.0, 10.0), &Vector3::new(1.0, 0.0, 0.0));
        assert!((f.n - Vector3::new(0.0, -10.0, 0.0)).norm() < 1e-15);
        assert!(f.moment_about(&Vector3::new(1.0, 0.0, 0.0)).norm() < 1e-15);
        let a = Inertia {
            m: 1.0,
            c: Vector3::new(1.0, 0.0, 0.0),
            ic: Matrix3::zeros(),
        };
        let b = Inertia {
            m: 1.0,
            c: Vector3::new(-1.0, 0.0, 0.0),
            ic: Matrix3::zeros(),
        };
        let s = a.add(&b);
        assert!(s.c.norm() < 1e-15);
        assert!((s.ic[(1, 1)] - 2.0).abs() < 1e-15 && (s.ic[(2, 2)] - 2.0).abs() < 1e-15);
        assert!(s.ic[(0, 0)].abs() < 1e-15);
        let r = axis_angle(&Vector3::z(), 0.3);
        assert!((r.transpose() * r - Matrix3::identity()).norm() < 1e-15);
    }
}
