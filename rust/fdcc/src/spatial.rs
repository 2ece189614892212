//! Spatial (6D) algebra in the project's convention: every 6-vector is
//! **linear first** (`[vx vy vz wx wy wz]`, `[fx fy fz tx ty tz]`).
//!
//! A [`Transform`] is the pose of a frame B in a frame A (`x_A = R x_B + p`).
//! Motion and force vectors are transformed with it without building 6x6
//! matrices; the 6x6 forms exist only where articulated inertias need them.

use nalgebra::{Matrix3, Matrix6, Rotation3, UnitQuaternion, Vector3, Vector6};

/// 3-vector of `f64`.
pub type Vec3 = Vector3<f64>;
/// 3x3 matrix of `f64`.
pub type Mat3 = Matrix3<f64>;
/// Spatial 6-vector (motion or force), linear part first.
pub type Vec6 = Vector6<f64>;
/// Spatial 6x6 matrix (inertia or transform), linear block first.
pub type Mat6 = Matrix6<f64>;

/// Skew-symmetric matrix `[a]x` with `[a]x b = a x b`.
#[inline]
pub fn skew(a: &Vec3) -> Mat3 {
    Mat3::new(0.0, -a.z, a.y, a.z, 0.0, -a.x, -a.y, a.x, 0.0)
}

/// Linear (first) part of a spatial vector.
#[inline]
pub fn lin(v: &Vec6) -> Vec3 {
    Vec3::new(v[0], v[1], v[2])
}

/// Angular (second) part of a spatial vector.
#[inline]
pub fn ang(v: &Vec6) -> Vec3 {
    Vec3::new(v[3], v[4], v[5])
}

/// Builds a spatial vector from its linear and angular parts.
#[inline]
pub fn join(l: &Vec3, a: &Vec3) -> Vec6 {
    Vec6::new(l.x, l.y, l.z, a.x, a.y, a.z)
}

/// Both parts of a 6-vector rotated by `r` (a change of axes at the same point).
#[inline]
pub fn rotate6(r: &Mat3, v: &Vec6) -> Vec6 {
    join(&(r * lin(v)), &(r * ang(v)))
}

/// Spatial cross product of two motions, `a x_m b` (Featherstone's `crm`).
#[inline]
pub fn cross_motion(a: &Vec6, b: &Vec6) -> Vec6 {
    let (av, aw) = (lin(a), ang(a));
    let (bv, bw) = (lin(b), ang(b));
    join(&(aw.cross(&bv) + av.cross(&bw)), &aw.cross(&bw))
}

/// Spatial cross product of a motion with a force, `v x_f f` (Featherstone's `crf`).
#[inline]
pub fn cross_force(v: &Vec6, f: &Vec6) -> Vec6 {
    let (vv, vw) = (lin(v), ang(v));
    let (ff, fn_) = (lin(f), ang(f));
    join(&vw.cross(&ff), &(vw.cross(&fn_) + vv.cross(&ff)))
}

/// Spatial inertia (6x6, linear first) of a rigid body with `mass`, centre of
/// mass `com` and rotational inertia `inertia_com` about the centre of mass,
/// all expressed in the body frame.
pub fn rigid_inertia(mass: f64, com: &Vec3, inertia_com: &Mat3) -> Mat6 {
    let c = skew(com);
    let mut m = Mat6::zeros();
    m.fixed_view_mut::<3, 3>(0, 0)
        .copy_from(&(Mat3::identity() * mass));
    m.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-mass * c));
    m.fixed_view_mut::<3, 3>(3, 0).copy_from(&(mass * c));
    m.fixed_view_mut::<3, 3>(3, 3)
        .copy_from(&(inertia_com - mass * c * c));
    m
}

/// Rotation matrix of URDF roll-pitch-yaw angles: `Rz(yaw) Ry(pitch) Rx(roll)`.
pub fn rpy_to_matrix(rpy: &Vec3) -> Mat3 {
    Rotation3::from_euler_angles(rpy.x, rpy.y, rpy.z).into_inner()
}

/// Rotation of `angle` about the unit vector `axis` (Rodrigues' formula).
#[inline]
pub fn axis_angle(axis: &Vec3, angle: f64) -> Mat3 {
    let (s, c) = angle.sin_cos();
    let k = skew(axis);
    Mat3::identity() + s * k + (1.0 - c) * (k * k)
}

/// Taylor coefficients of asin(x) / x in x^2: (2k)! / (4^k (k!)^2 (2k + 1)).
const ASIN_OVER_X: [f64; 9] = [
    1.0,
    1.0 / 6.0,
    3.0 / 40.0,
    5.0 / 112.0,
    35.0 / 1152.0,
    63.0 / 2816.0,
    231.0 / 13312.0,
    143.0 / 10240.0,
    6435.0 / 557_056.0,
];

/// Rotation vector (axis times angle in [0, pi], the SO(3) log map) of a
/// rotation matrix. Robust to rounding: the angle comes from a series in its
/// sine (small angles) or from `atan2`, never from `acos` of a trace that
/// rounding pushed past 3.
pub fn log_rotation(r: &Mat3) -> Vec3 {
    // 0.5 vee(R - R^T) = sin(angle) axis; 0.5 (tr R - 1) = cos(angle).
    let s = 0.5
        * Vec3::new(
            r[(2, 1)] - r[(1, 2)],
            r[(0, 2)] - r[(2, 0)],
            r[(1, 0)] - r[(0, 1)],
        );
    let c = (0.5 * (r.trace() - 1.0)).clamp(-1.0, 1.0);
    let x2 = s.norm_squared();
    if c > 0.0 && x2 < 0.125 * 0.125 {
        // Small angles (the usual pose error): angle / sin = asin(x) / x in
        // powers of x^2, the omitted terms below 1e-18; no atan2 needed, and
        // no square root either.
        let ratio = ASIN_OVER_X.iter().rev().fold(0.0, |acc, a| acc * x2 + a);
        return s * ratio;
    }
    let sin = x2.sqrt();
    let angle = sin.atan2(c);
    if c > -0.9 {
        // Away from pi: the skew part is well conditioned (and exact to first
        // order when sin is tiny).
        return if sin > 0.0 {
            s * (angle / sin)
        } else {
            Vec3::zeros()
        };
    }
    // Near pi the axis comes from the symmetric part:
    // (R + R^T) / 2 - cos I = (1 - cos) a a^T. Use its largest column, signed
    // like the skew part.
    let b = ((r + r.transpose()) * 0.5 - Mat3::identity() * c) / (1.0 - c);
    let k = (0..3)
        .max_by(|&i, &j| b[(i, i)].total_cmp(&b[(j, j)]))
        .unwrap_or(0);
    let mut axis = b.column(k).into_owned() / b[(k, k)].max(f64::MIN_POSITIVE).sqrt();
    axis /= axis.norm();
    if axis.dot(&s) < 0.0 {
        axis = -axis;
    }
    axis * angle
}

/// Pose of a frame B in a frame A: `x_A = rot * x_B + pos`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Transform {
    /// Orientation of B in A.
    pub rot: Mat3,
    /// Origin of B in A (m).
    pub pos: Vec3,
}

impl Default for Transform {
    fn default() -> Self {
        Self::identity()
    }
}

impl Transform {
    /// The identity transform.
    pub fn identity() -> Self {
        Self {
            rot: Mat3::identity(),
            pos: Vec3::zeros(),
        }
    }

    /// A transform from a rotation and a translation.
    pub fn new(rot: Mat3, pos: Vec3) -> Self {
        Self { rot, pos }
    }

    /// A URDF `<origin xyz rpy>`: translation first, then the fixed-axis rotation.
    pub fn from_xyz_rpy(xyz: &Vec3, rpy: &Vec3) -> Self {
        Self::new(rpy_to_matrix(rpy), *xyz)
    }

    /// `self * other`: pose of C in A from B in A (`self`) and C in B (`other`).
    #[inline]
    pub fn compose(&self, other: &Transform) -> Transform {
        Transform::new(self.rot * other.rot, self.pos + self.rot * other.pos)
    }

    /// Pose of A in B.
    #[inline]
    pub fn inverse(&self) -> Transform {
        let rt = self.rot.transpose();
        Transform::new(rt, -(rt * self.pos))
    }

    /// A point given in B, expressed in A.
    #[inline]
    pub fn apply_point(&self, p: &Vec3) -> Vec3 {
        self.rot * p + self.pos
    }

    /// How far from unit length a quaternion given through the C ABI or
    /// Python may be before it is rejected rather than normalised.
    pub const QUATERNION_NORM_TOLERANCE: f64 = 1e-3;

    /// The transform with position `pos` and orientation the quaternion
    /// `[x, y, z, w]`, normalised; `None` unless every value is finite and
    /// the quaternion's length is within `tolerance` of 1.
    pub fn from_position_quaternion(pos: [f64; 3], q: [f64; 4], tolerance: f64) -> Option<Self> {
        let [x, y, z, w] = q;
        let norm = (x * x + y * y + z * z + w * w).sqrt();
        let finite = pos.iter().chain(&q).all(|v| v.is_finite());
        if !finite || (norm - 1.0).abs() > tolerance {
            return None;
        }
        let (x, y, z, w) = (x / norm, y / norm, z / norm, w / norm);
        let rot = Mat3::new(
            1.0 - 2.0 * (y * y + z * z),
            2.0 * (x * y - z * w),
            2.0 * (x * z + y * w),
            2.0 * (x * y + z * w),
            1.0 - 2.0 * (x * x + z * z),
            2.0 * (y * z - x * w),
            2.0 * (x * z - y * w),
            2.0 * (y * z + x * w),
            1.0 - 2.0 * (x * x + y * y),
        );
        Some(Self::new(rot, Vec3::from(pos)))
    }

    /// The orientation as a unit quaternion.
    pub fn quaternion(&self) -> UnitQuaternion<f64> {
        UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(self.rot))
    }

    /// A motion vector given in B coordinates, expressed in A coordinates.
    #[inline]
    pub fn motion_to_parent(&self, m: &Vec6) -> Vec6 {
        let w = self.rot * ang(m);
        let v = self.rot * lin(m) + self.pos.cross(&w);
        join(&v, &w)
    }

    /// A motion vector given in A coordinates, expressed in B coordinates.
    #[inline]
    pub fn motion_to_child(&self, m: &Vec6) -> Vec6 {
        let wa = ang(m);
        let rt = self.rot.transpose();
        join(&(rt * (lin(m) - self.pos.cross(&wa))), &(rt * wa))
    }

    /// A force vector given in B coordinates, expressed in A coordinates.
    #[inline]
    pub fn force_to_parent(&self, f: &Vec6) -> Vec6 {
        let fa = self.rot * lin(f);
        let n = self.rot * ang(f) + self.pos.cross(&fa);
        join(&fa, &n)
    }

    /// A force vector given in A coordinates, expressed in B coordinates.
    #[inline]
    pub fn force_to_child(&self, f: &Vec6) -> Vec6 {
        let fa = lin(f);
        let rt = self.rot.transpose();
        join(&(rt * fa), &(rt * (ang(f) - self.pos.cross(&fa))))
    }

    /// A 6x6 inertia-like matrix `M` given in B coordinates (forces from
    /// motions), expressed in A coordinates: `X^T M X` with `X` the motion
    /// transform A -> B. Works block by block (rotate, then shift the
    /// origin), about a third fewer products than the two 6x6 products, and
    /// for non-symmetric `M` too.
    pub fn inertia_to_parent(&self, m: &Mat6) -> Mat6 {
        let r = &self.rot;
        let rt = r.transpose();
        let block = |i: usize, j: usize| -> Mat3 { r * m.fixed_view::<3, 3>(i, j) * rt };
        let (a, b, c, d) = (block(0, 0), block(0, 3), block(3, 0), block(3, 3));
        // Shift to A's origin with P = [p]x: [[A, B - A P], [P A + C, D + P B - (P A + C) P]].
        let p = skew(&self.pos);
        let lower_left = p * a + c;
        let mut out = Mat6::zeros();
        out.fixed_view_mut::<3, 3>(0, 0).copy_from(&a);
        out.fixed_view_mut::<3, 3>(0, 3).copy_from(&(b - a * p));
        out.fixed_view_mut::<3, 3>(3, 0).copy_from(&lower_left);
        out.fixed_view_mut::<3, 3>(3, 3)
            .copy_from(&(d + p * b - lower_left * p));
        out
    }

    /// [`Transform::inertia_to_parent`] for a symmetric `M` (every rigid-body
    /// and articulated inertia with a symmetric extra inertia): the upper
    /// right block is the transpose of the lower left, so three blocks are
    /// rotated instead of four, and the products with `[p]x` are cross
    /// products. Reads the lower triangle's blocks `A`, `C`, `D` only.
    pub fn inertia_to_parent_symmetric(&self, m: &Mat6) -> Mat6 {
        let r = &self.rot;
        let rt = r.transpose();
        let block = |i: usize, j: usize| -> Mat3 { r * m.fixed_view::<3, 3>(i, j) * rt };
        let (a, c, d) = (block(0, 0), block(3, 0), block(3, 3));
        let p = &self.pos;
        // [p]x X, column by column, and X [p]x = -([p]x X^T)^T.
        let p_times = |x: &Mat3| -> Mat3 {
            Mat3::from_columns(&[
                p.cross(&x.column(0).into_owned()),
                p.cross(&x.column(1).into_owned()),
                p.cross(&x.column(2).into_owned()),
            ])
        };
        let lower_left = p_times(&a) + c;
        // D' = D + P C^T - (P A + C) P, with X P = -(P X^T)^T.
        let lower_right =
            d + p_times(&c.transpose()) + p_times(&lower_left.transpose()).transpose();
        let mut out = Mat6::zeros();
        out.fixed_view_mut::<3, 3>(0, 0).copy_from(&a);
        out.fixed_view_mut::<3, 3>(0, 3)
            .copy_from(&lower_left.transpose());
        out.fixed_view_mut::<3, 3>(3, 0).copy_from(&lower_left);
        out.fixed_view_mut::<3, 3>(3, 3).copy_from(&lower_right);
        out
    }

    /// The 6x6 matrix `X` with `m_B = X m_A` for motions (its transpose maps
    /// forces from B to A).
    pub fn motion_matrix_to_child(&self) -> Mat6 {
        let rt = self.rot.transpose();
        let mut x = Mat6::zeros();
        x.fixed_view_mut::<3, 3>(0, 0).copy_from(&rt);
        x.fixed_view_mut::<3, 3>(0, 3)
            .copy_from(&(-rt * skew(&self.pos)));
        x.fixed_view_mut::<3, 3>(3, 3).copy_from(&rt);
        x
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> Transform {
        Transform::from_xyz_rpy(&Vec3::new(0.3, -0.2, 0.7), &Vec3::new(0.4, -1.1, 2.3))
    }

    #[test]
    fn rpy_is_fixed_axis_xyz() {
        let rpy = Vec3::new(0.1, 0.2, 0.3);
        let x = axis_angle(&Vec3::x(), 0.1);
        let y = axis_angle(&Vec3::y(), 0.2);
        let z = axis_angle(&Vec3::z(), 0.3);
        assert!((rpy_to_matrix(&rpy) - z * y * x).norm() < 1e-15);
    }

    #[test]
    fn motion_and_force_transforms_match_the_matrix_form() {
        let t = sample();
        let m = Vec6::new(0.1, 0.2, -0.3, 0.7, -0.5, 0.9);
        let x = t.motion_matrix_to_child();
        assert!((x * m - t.motion_to_child(&m)).norm() < 1e-14);
        assert!((t.motion_to_parent(&t.motion_to_child(&m)) - m).norm() < 1e-14);
        // Forces transform with X^T from B to A; power is invariant.
        let f = Vec6::new(1.0, -2.0, 0.5, 0.3, 0.2, -0.1);
        assert!((x.transpose() * f - t.force_to_parent(&f)).norm() < 1e-14);
        let mb = t.motion_to_child(&m);
        let fb = t.force_to_child(&f);
        assert!((mb.dot(&fb) - m.dot(&f)).abs() < 1e-14);
    }

    #[test]
    fn inertia_to_parent_is_x_transpose_m_x() {
        let t = sample();
        let mut m = Mat6::zeros();
        for (k, v) in m.iter_mut().enumerate() {
            *v = ((k * 37 % 11) as f64 - 5.0) * 0.3; // not symmetric on purpose
        }
        let x = t.motion_matrix_to_child();
        assert!((t.inertia_to_parent(&m) - x.transpose() * m * x).norm() < 1e-12);
    }

    #[test]
    fn the_symmetric_inertia_transform_is_the_general_one() {
        let t = sample();
        let ic = Mat3::new(0.2, 0.01, 0.02, 0.01, 0.3, 0.03, 0.02, 0.03, 0.4);
        let mut m = rigid_inertia(2.0, &Vec3::new(0.1, -0.2, 0.3), &ic);
        m[(0, 4)] += 0.05; // an articulated inertia need not be rigid, only symmetric
        m[(4, 0)] += 0.05;
        let general = t.inertia_to_parent(&m);
        let fast = t.inertia_to_parent_symmetric(&m);
        assert!(
            (general - fast).norm() < 1e-14 * general.norm(),
            "{}",
            general - fast
        );
        assert!((fast - fast.transpose()).norm() < 1e-14);
    }

    #[test]
    fn rigid_inertia_gives_momentum_of_the_centre_of_mass() {
        let com = Vec3::new(0.1, -0.2, 0.3);
        let ic = Mat3::new(0.2, 0.01, 0.02, 0.01, 0.3, 0.03, 0.02, 0.03, 0.4);
        let i = rigid_inertia(2.0, &com, &ic);
        let v = Vec6::new(0.5, -0.1, 0.2, 0.3, 0.4, -0.6);
        let h = i * v;
        let vc = lin(&v) + ang(&v).cross(&com);
        assert!((lin(&h) - 2.0 * vc).norm() < 1e-14);
        assert!((ang(&h) - (ic * ang(&v) + com.cross(&(2.0 * vc)))).norm() < 1e-14);
    }

    #[test]
    fn log_rotation_inverts_axis_angle_over_the_whole_range() {
        let axis = Vec3::new(1.0, 2.0, -0.5).normalize();
        for angle in [
            0.0,
            1e-12,
            1e-7,
            0.3,
            1.3,
            2.5,
            3.0,
            3.1,
            std::f64::consts::PI - 1e-9,
        ] {
            let r = axis_angle(&axis, angle);
            let w = log_rotation(&r);
            assert!((w - angle * axis).norm() < 1e-9, "angle {angle}: {w:?}");
            assert!(w.iter().all(|x| x.is_finite()));
        }
        // On both sides of the small-angle series' bound, to the last digits.
        for angle in [0.05, 0.1249, 0.125, 0.1251, 0.2] {
            let r = axis_angle(&axis, angle);
            let w = log_rotation(&r);
            assert!(
                (w - angle * axis).norm() < 4e-16 * angle.max(0.1),
                "angle {angle}: {w:?}"
            );
        }
        // Rounding that pushes the trace above 3 must not give NaN.
        let almost = Mat3::identity() * (1.0 + 1e-15);
        assert!(log_rotation(&almost).iter().all(|x| x.is_finite()));
    }
}
