//! The virtual model's forward dynamics on its fast path (DESIGN 8): one
//! kinematic pass, then the articulated-body algorithm or, on chains of up
//! to nine joints, the joint-space inertia and LDL^T ([`Method`]), all in the
//! coordinates of the compliance frame and specialised to the virtual model
//! of Section III (point-mass links with an isotropic rotational inertia, one
//! end-effector inertia, no gravity).
//!
//! Why one fixed set of coordinates: the general ABA ([`crate::aba`]) works
//! in body coordinates and moves a 6x6 articulated inertia into the parent
//! frame at every joint, the dominant cost of a step. Here no inertia is ever
//! transformed: the articulated inertia is one running 6x6 accumulator, and a
//! link's inertia is a point mass whose form needs only its position (its
//! rotational part `m r^2 1` is invariant under rotation).
//!
//! Why the compliance frame: the end-effector inertia, the controller's
//! implicit inertia and its wrench are constant or given there, so nothing of
//! the end effector is transformed either; the kinematics run from the
//! compliance frame towards the base (and on to the tip, if the compliance
//! frame is not on the last body). Spatial vectors are about its origin.
//!
//! Why aligned joint frames: every body frame is turned by a constant
//! rotation so that its joint moves about (or along) its z axis, and then
//! about z so that the constant rotation to the next joint is one turn about
//! x ([`AlignedJoint`]); a joint's step then only mixes columns of a
//! rotation matrix, twice, and the parallel and perpendicular axes robots
//! are built of need no sums at all. Turning a body frame about its joint
//! axis moves no point mass and changes no isotropic inertia.
//!
//! Velocity terms: the kinematic pass carries, from the base, the angular
//! velocity and the acceleration at zero `qdd` of every body, and the
//! velocity and acceleration at zero `qdd` of its origin, the point where its
//! link's mass is (classical point kinematics: no spatial cross products).
//! A link's bias force is then its mass times that acceleration, and the
//! dynamics run on the accelerations that remain (`a - a_vp`, Featherstone's
//! `c_i` summed): the articulated inertia never multiplies a `c_i`. Only the
//! end-effector body's motion is turned into spatial vectors. The tests check
//! everything against the general FK, Jacobian and ABA.

use crate::model::{FrameId, JointKind, Model};
use crate::spatial::{Mat3, Transform, Vec3, Vec6, ang, join, lin};
use crate::trig::sin_cos;

/// A joint between two body frames chosen so that it moves about or along
/// its z axis and the constant part of the step is one turn about x (a
/// Denavit-Hartenberg-like form): `R_i = R_{i-1} X(twist) Z(q_i + offset)`
/// (revolute) or `R_{i-1} X(twist) Z(offset)` (prismatic), and the joint's
/// origin is `p_{i-1} + R_{i-1} pos`.
#[derive(Clone, Debug, PartialEq)]
struct AlignedJoint {
    kind: JointKind,
    /// The twist about x.
    twist: Twist,
    /// The turn about z at zero joint position: the angle a revolute joint
    /// adds to its position, and its sine and cosine (a prismatic joint turns
    /// by them).
    offset: f64,
    offset_sin_cos: (f64, f64),
    /// Origin of the joint frame in the parent body's frame.
    pos: Offset,
}

impl AlignedJoint {
    /// Sine and cosine of the joint's turn about z at position `q`: the
    /// joint angle plus the offset (revolute), the offset alone (prismatic).
    #[inline]
    fn turn(&self, q: f64) -> (f64, f64) {
        match self.kind {
            JointKind::Revolute => sin_cos(q + self.offset),
            JointKind::Prismatic => self.offset_sin_cos,
        }
    }
}

/// A joint's origin in its parent's frame, with the offsets along one axis
/// (most of a robot's) apart: they need one column, not three.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Offset {
    X(f64),
    Y(f64),
    Z(f64),
    General(Vec3),
}

impl Offset {
    fn new(p: Vec3) -> Self {
        match (p.x != 0.0, p.y != 0.0, p.z != 0.0) {
            (_, false, false) => Offset::X(p.x),
            (false, true, false) => Offset::Y(p.y),
            (false, false, true) => Offset::Z(p.z),
            _ => Offset::General(p),
        }
    }

    /// `rot p`: the same numbers as the full product (up to the sign of a
    /// zero).
    #[inline]
    fn rotated(&self, rot: &Mat3) -> Vec3 {
        match *self {
            Offset::X(v) => rot.column(0) * v,
            Offset::Y(v) => rot.column(1) * v,
            Offset::Z(v) => rot.column(2) * v,
            Offset::General(p) => rot * p,
        }
    }
}

/// How close (in sine or cosine) a twist must be to none or to a quarter
/// turn to be taken as one: a few ulp of 1, far below anything a URDF means
/// and above the rounding its angles leave.
const TWIST_SNAP: f64 = 1e-15;

/// A joint's twist about x, with the two cases robots are mostly built of
/// (parallel and perpendicular axes) apart: their turns need no sums. All
/// three give the same numbers for the same angle (and to within 1e-15 for
/// the angles [`Twist::new`] rounds to these cases).
#[derive(Clone, Copy, Debug, PartialEq)]
enum Twist {
    /// No twist: the joint axis is parallel to the parent's.
    Parallel,
    /// A quarter turn, the sign of its sine (its cosine is 0).
    Quarter(f64),
    /// Any other angle: its sine and cosine.
    General(f64, f64),
}

impl Twist {
    /// The twist with sine `s` and cosine `c` (on the unit circle). Within
    /// [`TWIST_SNAP`] of 0 or of a quarter turn it is taken as exactly that:
    /// a URDF's `rpy` of pi/2 leaves a cosine of 6e-17, the rounding of pi/2
    /// and not a twist anyone meant.
    fn new((s, c): (f64, f64)) -> Self {
        if s.abs() <= TWIST_SNAP && c > 0.0 {
            Twist::Parallel
        } else if c.abs() <= TWIST_SNAP {
            Twist::Quarter(s.signum())
        } else {
            Twist::General(s, c)
        }
    }

    /// `m X(sign twist)` for `sign` +-1: the joint's turn or its inverse.
    #[inline]
    fn turn(&self, m: &Mat3, sign: f64) -> Mat3 {
        match *self {
            Twist::Parallel => *m,
            Twist::Quarter(s) => {
                let s = s * sign;
                Mat3::from_columns(&[m.column(0).into_owned(), m.column(2) * s, m.column(1) * -s])
            }
            Twist::General(s, c) => turn_about_x(m, s * sign, c),
        }
    }
}

/// The constant part of the fast path for one chain and one reference
/// (compliance) frame: the joints in their chosen frames and the pose of
/// every chain frame in its body's frame.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct AlignedChain {
    joints: Vec<AlignedJoint>,
    /// The turn about z from the first joint's parent frame to the base:
    /// `R_base = R_{-1} Z(-base_turn)`, as sine and cosine.
    base_turn: (f64, f64),
    frames: Vec<FramePlace>,
    /// The body carrying the reference frame, and that body's frame in the
    /// reference frame.
    reference_body: usize,
    body_in_reference: Transform,
}

/// Where a chain frame is, for [`AlignedChain::frame_in_reference`].
#[derive(Clone, Debug, PartialEq)]
enum FramePlace {
    /// Fixed to the base: its pose in the base frame.
    Base(Transform),
    /// On a body: the body and the frame's pose in its aligned frame.
    Body(usize, Transform),
    /// On the reference body: its pose in the reference frame, constant
    /// (the sensor frame usually is; no product per step).
    Reference(Transform),
}

/// A rotation taking z to the unit vector `axis`; exactly a signed
/// permutation when `axis` is a coordinate axis (no rounding enters then).
fn z_to(axis: &Vec3) -> Mat3 {
    let helper = if axis.x.abs() < 0.9 {
        Vec3::x()
    } else {
        Vec3::y()
    };
    let x = (helper - axis * helper.dot(axis)).normalize();
    let y = axis.cross(&x);
    Mat3::from_columns(&[x, y, *axis])
}

/// The rotation about z by the angle with sine `s` and cosine `c`.
fn rot_z((s, c): (f64, f64)) -> Mat3 {
    Mat3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0)
}

/// A sine and cosine pair scaled onto the unit circle (`(0, 1)` if both
/// vanish); exact when they already are 0 and +-1.
fn unit((s, c): (f64, f64)) -> (f64, f64) {
    let r = s.hypot(c);
    if r > 0.0 { (s / r, c / r) } else { (0.0, 1.0) }
}

/// The turn about z that leads the rotation `f = Z(a) X(b) Z(g)`: the
/// direction of `f`'s z axis about z, `(sin a, cos a)`. Any value is right
/// when that axis is z itself (b = 0 or pi).
fn leading_turn(f: &Mat3) -> (f64, f64) {
    unit((f[(0, 2)], -f[(1, 2)]))
}

/// The factors of a rotation `g = X(b) Z(o)`: `(sin b, cos b)` and
/// `(sin o, cos o)`, read from `g = [[co, -so, 0], [cb so, cb co, -sb],
/// [sb so, sb co, cb]]`.
fn twist_and_turn(g: &Mat3) -> ((f64, f64), (f64, f64)) {
    (unit((-g[(1, 2)], g[(2, 2)])), unit((-g[(0, 1)], g[(0, 0)])))
}

/// `m Rz(angle)` from the angle's sine and cosine: two columns mixed.
#[inline]
fn turn_about_z(m: &Mat3, sin: f64, cos: f64) -> Mat3 {
    let (c0, c1) = (m.column(0), m.column(1));
    Mat3::from_columns(&[
        c0 * cos + c1 * sin,
        c1 * cos - c0 * sin,
        m.column(2).into_owned(),
    ])
}

/// `m Rx(angle)` from the angle's sine and cosine.
#[inline]
fn turn_about_x(m: &Mat3, sin: f64, cos: f64) -> Mat3 {
    let (c1, c2) = (m.column(1), m.column(2));
    Mat3::from_columns(&[
        m.column(0).into_owned(),
        c1 * cos + c2 * sin,
        c2 * cos - c1 * sin,
    ])
}

impl AlignedChain {
    /// The fast path's view of `model` with the reference frame `reference`,
    /// which must be attached to a body (after a moving joint).
    pub(crate) fn new(model: &Model, reference: FrameId) -> Self {
        // First every body frame is turned by A_i so that its joint moves
        // about (or along) z; the constant rotation between two such frames
        // is F_i = A_{i-1}^T P_i A_i = Z(a_i) X(b_i) Z(g_i). Turning body
        // i-1's frame further about z by a_i (its joint does not notice)
        // leaves X(b_i) Z(g_i), and Z(g_i) joins the joint's own turn.
        let n = model.dof();
        let align: Vec<Mat3> = model.joints.iter().map(|j| z_to(&j.axis)).collect();
        let constant = |i: usize| {
            let parent = if i == 0 {
                Mat3::identity()
            } else {
                align[i - 1]
            };
            parent.transpose() * model.joints[i].placement.rot * align[i]
        };
        let lead: Vec<(f64, f64)> = (0..n).map(|i| leading_turn(&constant(i))).collect();
        // Body i's frame is A_i Z(a_{i+1}); the first joint's parent frame
        // is the base turned by a_0.
        let frame: Vec<Mat3> = (0..n)
            .map(|i| match lead.get(i + 1) {
                Some(a) => align[i] * rot_z(*a),
                None => align[i],
            })
            .collect();
        let base_frame = rot_z(lead[0]);
        let joints = model
            .joints
            .iter()
            .enumerate()
            .map(|(i, joint)| {
                let parent = if i == 0 { &base_frame } else { &frame[i - 1] };
                let pt = parent.transpose();
                let (twist, offset_sin_cos) =
                    twist_and_turn(&(pt * joint.placement.rot * frame[i]));
                AlignedJoint {
                    kind: joint.kind,
                    twist: Twist::new(twist),
                    offset: offset_sin_cos.0.atan2(offset_sin_cos.1),
                    offset_sin_cos,
                    pos: Offset::new(pt * joint.placement.pos),
                }
            })
            .collect();
        let in_body = |b: usize, offset: &Transform| {
            let ft = frame[b].transpose();
            Transform::new(ft * offset.rot, ft * offset.pos)
        };
        let reference_frame = &model.frames[reference.0];
        let reference_body = reference_frame.body.unwrap_or(0);
        let body_in_reference = in_body(reference_body, &reference_frame.offset).inverse();
        let frames = model
            .frames
            .iter()
            .map(|f| match f.body {
                Some(b) if b == reference_body => {
                    FramePlace::Reference(body_in_reference.compose(&in_body(b, &f.offset)))
                }
                Some(b) => FramePlace::Body(b, in_body(b, &f.offset)),
                None => FramePlace::Base(f.offset),
            })
            .collect();
        Self {
            joints,
            base_turn: lead[0],
            frames,
            reference_body,
            body_in_reference,
        }
    }

    /// Pose of every body at `(q, qd)`, the velocities and accelerations at
    /// zero `qdd` the dynamics need, and the reference body's spatial motion,
    /// in reference coordinates.
    pub(crate) fn kinematics(&self, ws: &mut VirtualData, q: &[f64], qd: &[f64]) {
        let b = self.reference_body;
        // From the reference body down to the base: the parent's pose is
        // this body's pose times the inverse joint transform.
        let mut rot = self.body_in_reference.rot;
        let mut pos = self.body_in_reference.pos;
        let inner = self.joints[..=b].iter().zip(&q[..=b]);
        for ((joint, q), body) in inner.zip(&mut ws.bodies[..=b]).rev() {
            body.store_pose(&rot, &pos, joint.kind);
            if joint.kind == JointKind::Prismatic {
                pos -= rot.column(2) * *q;
            }
            let (s, c) = joint.turn(*q);
            rot = joint.twist.turn(&turn_about_z(&rot, -s, c), -1.0);
            pos -= joint.pos.rotated(&rot);
        }
        let (s, c) = self.base_turn;
        ws.base_in_reference = Transform::new(turn_about_z(&rot, -s, c), pos);
        // Beyond the reference body (towards the tip), forwards.
        let mut rot = ws.bodies[b].rot;
        let mut pos = ws.bodies[b].pos;
        let outer = self.joints[b + 1..].iter().zip(&q[b + 1..]);
        for ((joint, q), body) in outer.zip(&mut ws.bodies[b + 1..]) {
            pos += joint.pos.rotated(&rot);
            let m = joint.twist.turn(&rot, 1.0);
            if joint.kind == JointKind::Prismatic {
                pos += m.column(2) * *q;
            }
            let (s, c) = joint.turn(*q);
            rot = turn_about_z(&m, s, c);
            body.store_pose(&rot, &pos, joint.kind);
        }
        // Velocities and accelerations at zero qdd, from the base, of each
        // body's origin p_i as a point (where its link's mass is): p_i is a
        // point of the parent as well, so with r = p_i - p_{i-1} and the
        // parent's w, alpha: vel_i = vel_{i-1} + w x r and acc_i = acc_{i-1}
        // + alpha x r + w x (w x r); a prismatic joint adds z qd and its
        // Coriolis term 2 w x z qd, a revolute one w x z qd to alpha.
        let (mut w, mut alpha) = (Vec3::zeros(), Vec3::zeros());
        let (mut vel, mut acc) = (Vec3::zeros(), Vec3::zeros());
        // The base is at rest: r does not matter at the first body.
        let mut previous = ws.bodies[0].pos;
        for ((body, qd), joint) in ws.bodies.iter_mut().zip(qd).zip(&self.joints) {
            let r = body.pos - previous;
            let t = w.cross(&r);
            acc += alpha.cross(&r) + w.cross(&t);
            vel += t;
            let zq = body.rot.column(2) * *qd;
            match joint.kind {
                JointKind::Revolute => {
                    alpha += w.cross(&zq);
                    w += zq;
                }
                JointKind::Prismatic => {
                    acc += 2.0 * w.cross(&zq);
                    vel += zq;
                }
            }
            body.w = w;
            body.alpha = alpha;
            body.vel = vel;
            body.acc = acc;
            previous = body.pos;
        }
        ws.reference_body = b;
        ws.reference_velocity = ws.bodies[b].spatial_velocity();
        ws.reference_a_vp = ws.bodies[b].spatial_a_vp();
    }

    /// Pose of a chain frame in the reference frame after [`Self::kinematics`].
    pub(crate) fn frame_in_reference(&self, ws: &VirtualData, frame: FrameId) -> Transform {
        match &self.frames[frame.0] {
            FramePlace::Reference(pose) => *pose,
            FramePlace::Body(b, offset) => {
                let body = &ws.bodies[*b];
                Transform::new(body.rot * offset.rot, body.pos + body.rot * offset.pos)
            }
            FramePlace::Base(offset) => ws.base_in_reference.compose(offset),
        }
    }
}

/// What the passes keep per body.
#[derive(Clone, Copy, Debug, Default)]
struct BodyState {
    /// Pose of the body's aligned frame in reference coordinates.
    rot: Mat3,
    pos: Vec3,
    /// Motion subspace (joint axis).
    s: Vec6,
    /// Angular velocity and angular acceleration at zero `qdd`.
    w: Vec3,
    alpha: Vec3,
    /// Velocity of the origin `pos` and its acceleration at zero `qdd`.
    vel: Vec3,
    acc: Vec3,
    /// `IA^T S` of the ABA or `IC S` of the dense method (the articulated
    /// or composite inertia on the joint axis), the ABA's `1 / D` and its
    /// `u` (at `a - a_vp`).
    inertia_s: Vec6,
    inv_d: f64,
    u: f64,
}

impl BodyState {
    /// The spatial velocity about the reference origin: the body's point
    /// there moves with `vel + w x (0 - p)`.
    fn spatial_velocity(&self) -> Vec6 {
        join(&(self.vel - self.w.cross(&self.pos)), &self.w)
    }

    /// The velocity-product acceleration (the spatial acceleration at zero
    /// `qdd`) about the reference origin: a spatial acceleration is the
    /// classical one of the body's point there minus `w x v`, which sums to
    /// `acc - alpha x p - w x vel`.
    fn spatial_a_vp(&self) -> Vec6 {
        join(
            &(self.acc - self.alpha.cross(&self.pos) - self.w.cross(&self.vel)),
            &self.alpha,
        )
    }

    #[inline]
    fn store_pose(&mut self, rot: &Mat3, pos: &Vec3, kind: JointKind) {
        self.rot = *rot;
        self.pos = *pos;
        let z = rot.column(2).into_owned();
        self.s = match kind {
            // A rotation about the axis z through pos: the velocity of the
            // point at the origin is pos x z.
            JointKind::Revolute => join(&pos.cross(&z), &z),
            JointKind::Prismatic => join(&z, &Vec3::zeros()),
        };
    }
}

/// The fast path's buffers, allocated once per chain.
#[derive(Clone, Debug)]
pub(crate) struct VirtualData {
    bodies: Vec<BodyState>,
    /// The running articulated inertia of the ABA (6x6, column major). It
    /// lives here rather than on the stack so the compiler keeps it in
    /// memory and vectorises its column loops instead of scattering it over
    /// registers.
    ia: [f64; 36],
    base_in_reference: Transform,
    /// The body carrying the reference frame (the end effector's), and its
    /// spatial velocity and velocity-product acceleration.
    reference_body: usize,
    reference_velocity: Vec6,
    reference_a_vp: Vec6,
    /// Joint accelerations of the last [`forward_dynamics`].
    pub(crate) qdd: Vec<f64>,
}

impl VirtualData {
    pub(crate) fn new(dof: usize) -> Self {
        Self {
            bodies: vec![BodyState::default(); dof],
            ia: [0.0; 36],
            base_in_reference: Transform::identity(),
            reference_body: 0,
            reference_velocity: Vec6::zeros(),
            reference_a_vp: Vec6::zeros(),
            qdd: vec![0.0; dof],
        }
    }

    /// Pose of the base in the reference frame after the kinematics.
    pub(crate) fn base_in_reference(&self) -> &Transform {
        &self.base_in_reference
    }

    /// Spatial velocity of the reference body (reference coordinates, about
    /// the reference origin) after the kinematics.
    pub(crate) fn reference_velocity(&self) -> &Vec6 {
        &self.reference_velocity
    }

    /// The body carrying the reference frame: the joints up to it move the
    /// reference frame, the ones after it do not.
    pub(crate) fn reference_body(&self) -> usize {
        self.reference_body
    }

    /// Joint `i`'s motion subspace (reference coordinates, about the
    /// reference origin) and its body's origin, after the kinematics. Up to
    /// the reference body the subspaces are the columns of the reference
    /// frame's Jacobian.
    pub(crate) fn joint_motion(&self, i: usize) -> (&Vec6, &Vec3) {
        let body = &self.bodies[i];
        (&body.s, &body.pos)
    }

    /// The reference frame's twist (reference coordinates, about its
    /// origin) for the joint velocities `v`: its Jacobian times `v`.
    #[inline]
    pub(crate) fn reference_twist_of(&self, v: &[f64]) -> Vec6 {
        let b = self.reference_body;
        let mut t = Vec6::zeros();
        for (body, v) in self.bodies[..=b].iter().zip(v) {
            t += body.s * *v;
        }
        t
    }
}

/// The end effector of the virtual model as the dynamics see it, on the
/// reference body in the reference (compliance) frame: its rigid inertia
/// (mass at the origin, rotational inertia) and the inertia that acts on its
/// spatial acceleration, the rigid one plus the controller's implicit terms,
/// block diagonal: a diagonal linear block and an angular block.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct EndEffector {
    pub(crate) mass: f64,
    pub(crate) rot_inertia: Mat3,
    pub(crate) accel_lin: Vec3,
    pub(crate) accel_ang: Mat3,
    /// Whether `accel_ang` is symmetric, and the acceleration inertia in the
    /// forms the two methods add it in (a composite inertia, a column-major
    /// 6x6), all made once by [`EndEffector::new`] rather than every step.
    symmetric: bool,
    composite: [f64; 12],
    matrix: [f64; 36],
}

impl Default for EndEffector {
    fn default() -> Self {
        Self::new(0.0, Mat3::zeros(), Vec3::zeros(), Mat3::zeros())
    }
}

impl EndEffector {
    pub(crate) fn new(mass: f64, rot_inertia: Mat3, accel_lin: Vec3, accel_ang: Mat3) -> Self {
        // Block diagonal at the origin: the linear diagonal and J only
        // (upper triangle; the dense method needs it symmetric).
        let j = &accel_ang;
        let mut composite = [0.0; 12];
        composite[..3].copy_from_slice(accel_lin.as_slice());
        composite[6..].copy_from_slice(&[
            j[(0, 0)],
            j[(1, 1)],
            j[(2, 2)],
            j[(0, 1)],
            j[(0, 2)],
            j[(1, 2)],
        ]);
        let mut matrix = [0.0; 36];
        for i in 0..3 {
            matrix[7 * i] = accel_lin[i];
            for k in 0..3 {
                matrix[6 * (3 + k) + 3 + i] = j[(i, k)];
            }
        }
        Self {
            mass,
            rot_inertia,
            accel_lin,
            accel_ang,
            symmetric: accel_ang == accel_ang.transpose(),
            composite,
            matrix,
        }
    }

    /// Whether the acceleration inertia is symmetric.
    #[cfg(test)]
    pub(crate) fn symmetric(&self) -> bool {
        self.symmetric
    }
}

/// The virtual model's links: every body has `mass` at its origin with the
/// rotational inertia `rot` (kg m^2) about every axis.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct PointMassLinks {
    pub(crate) mass: f64,
    pub(crate) rot: f64,
}

/// How [`forward_dynamics`] solves; both give the same accelerations.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Method {
    /// The articulated-body algorithm: O(n), any end-effector inertia.
    Articulated,
    /// The joint-space inertia (composite inertias) and an LDL^T
    /// factorisation: O(n^3), cheaper on short chains; symmetric
    /// end-effector inertias only.
    Dense,
}

impl Method {
    /// The cheaper method for a chain of `dof` joints and this end effector.
    pub(crate) fn for_chain(dof: usize, ee: &EndEffector) -> Self {
        if Self::dense_for(dof) && ee.symmetric {
            Method::Dense
        } else {
            Method::Articulated
        }
    }

    /// Whether the dense method is made for chains of `dof` joints: up to
    /// nine, where it is the cheaper one (it is unrolled per size; callgrind,
    /// instructions per update against the ABA's: 5.7k / 6.6k on 7 joints,
    /// 6.8k / 7.3k on 8, 8.0k / 8.1k on 9, 9.4k / 8.8k on 10).
    pub(crate) fn dense_for(dof: usize) -> bool {
        (1..=DENSE_MAX).contains(&dof)
    }
}

/// Forward dynamics (eq. 16) after [`AlignedChain::kinematics`] by
/// `method` ([`Method::for_chain`] picks the cheaper one; `Dense` needs a
/// symmetric `ee.accel_ang`): joint torques `tau`, an armature on every
/// joint and a `wrench` `[f; m]` on the end effector at the reference origin
/// (reference axes). Fills `ws.qdd` and returns the spatial acceleration of
/// the end-effector body (reference coordinates).
pub(crate) fn forward_dynamics(
    method: Method,
    ws: &mut VirtualData,
    links: &PointMassLinks,
    ee: &EndEffector,
    tau: &[f64],
    armature: f64,
    wrench: &Vec6,
) -> Vec6 {
    let (v6, a_vp) = (ws.reference_velocity, ws.reference_a_vp);
    // The end effector's bias: the velocity terms of its rigid inertia
    // (m w x v at the origin, w x I w), its acceleration inertia on a_vp,
    // minus the applied wrench.
    let (v, w) = (lin(&v6), ang(&v6));
    let (avl, ava) = (lin(&a_vp), ang(&a_vp));
    let bias = join(
        &(ee.mass * w.cross(&v) + ee.accel_lin.component_mul(&avl) - lin(wrench)),
        &(w.cross(&(ee.rot_inertia * w)) + ee.accel_ang * ava - ang(wrench)),
    );
    if method == Method::Dense {
        let a_ee = match ws.bodies.len() {
            1 => solve_dense::<1, 1>(ws, links, ee, &bias, tau, armature),
            2 => solve_dense::<2, 3>(ws, links, ee, &bias, tau, armature),
            3 => solve_dense::<3, 6>(ws, links, ee, &bias, tau, armature),
            4 => solve_dense::<4, 10>(ws, links, ee, &bias, tau, armature),
            5 => solve_dense::<5, 15>(ws, links, ee, &bias, tau, armature),
            6 => solve_dense::<6, 21>(ws, links, ee, &bias, tau, armature),
            7 => solve_dense::<7, 28>(ws, links, ee, &bias, tau, armature),
            8 => solve_dense::<8, 36>(ws, links, ee, &bias, tau, armature),
            9 => solve_dense::<9, 45>(ws, links, ee, &bias, tau, armature),
            _ => unreachable_dense(),
        };
        return a_ee + a_vp;
    }
    let a_ee = if ee.symmetric {
        solve::<true>(ws, links, &ee.matrix, &bias, tau, armature)
    } else {
        solve::<false>(ws, links, &ee.matrix, &bias, tau, armature)
    };
    a_ee + a_vp
}

/// The ABA's backward and forward passes (Featherstone 2008, Table 7.1) in
/// reference coordinates on `a - a_vp`, with the end-effector inertia (6x6,
/// column major) and bias on the reference body. `SYMMETRIC`: the inertias
/// are, so `IA^T S = IA S`.
fn solve<const SYMMETRIC: bool>(
    ws: &mut VirtualData,
    links: &PointMassLinks,
    ee_inertia: &[f64; 36],
    ee_bias: &Vec6,
    tau: &[f64],
    armature: f64,
) -> Vec6 {
    let ee_body = ws.reference_body;
    let ia = &mut ws.ia;
    ia.fill(0.0);
    let mut pa = Vec6::zeros();
    for (i, (body, tau)) in ws.bodies.iter_mut().zip(tau).enumerate().rev() {
        let p = &body.pos;
        add_point_mass(ia, links.mass, p, links.rot);
        pa += link_bias(links, body);
        if i == ee_body {
            for (a, b) in ia.iter_mut().zip(ee_inertia) {
                *a += b;
            }
            pa += ee_bias;
        }
        let s: [f64; 6] = body.s.into();
        let col = times(ia, &s);
        let row = if SYMMETRIC { col } else { tr_times(ia, &s) };
        let inv_d = 1.0 / (dot6(&s, &col) + armature);
        let u = tau - dot6(&s, &pa.into());
        body.inertia_s = row.into();
        body.inv_d = inv_d;
        body.u = u;
        if i > 0 {
            // IA - col row^T / D, column by column.
            for (ia_col, r) in ia.chunks_exact_mut(6).zip(&row) {
                let k = r * inv_d;
                for (a, c) in ia_col.iter_mut().zip(&col) {
                    *a -= c * k;
                }
            }
            pa += Vec6::from(col) * (u * inv_d);
        }
    }
    let mut a = Vec6::zeros();
    let mut a_ee = Vec6::zeros();
    for (i, (body, qdd)) in ws.bodies.iter().zip(&mut ws.qdd).enumerate() {
        *qdd = (body.u - dot6(&body.inertia_s.into(), &a.into())) * body.inv_d;
        a += body.s * *qdd;
        if i == ee_body {
            a_ee = a;
        }
    }
    a_ee
}

/// Forward dynamics through the joint-space inertia: with one set of
/// coordinates the composite inertia of the bodies below joint i is 12
/// numbers (a rigid-body inertia whose linear block is a general diagonal,
/// as the end effector's acceleration inertia makes it), so
/// `H_ji = S_j . (IC_i S_i)` (the composite-rigid-body algorithm without a
/// single transform); the bias is `S_i` on the summed RNEA forces at zero
/// acceleration. Then `H qdd = rhs` by LDL^T (H is symmetric positive
/// definite: every link has mass).
// Kept out of line: inlined into the dispatch (once per size) it made the
// surrounding code slower (callgrind, UR10: 6.33k against 6.24k).
#[inline(never)]
// A triangular factorisation reads as indices; iterators would hide it.
#[allow(clippy::needless_range_loop)]
fn solve_dense<const N: usize, const TRIANGLE: usize>(
    ws: &mut VirtualData,
    links: &PointMassLinks,
    ee: &EndEffector,
    ee_bias: &Vec6,
    tau: &[f64],
    armature: f64,
) -> Vec6 {
    let ee_body = ws.reference_body;
    let Ok(bodies) = <&mut [BodyState; N]>::try_from(&mut ws.bodies[..]) else {
        unreachable_dense()
    };
    const {
        assert!(
            TRIANGLE == N * (N + 1) / 2,
            "the size of the packed triangle"
        )
    };
    // The lower triangle of H, packed by rows (row i starts at i (i + 1) / 2):
    // small enough to be cleared by a few stores instead of a memset call.
    let mut h = [0.0; TRIANGLE];
    let at = |i: usize, j: usize| i * (i + 1) / 2 + j;
    let mut rhs = [0.0; N];
    let mut composite = [0.0; 12];
    let mut pa = Vec6::zeros();
    for i in (0..N).rev() {
        let body = &mut bodies[i];
        add_point_mass_composite(&mut composite, links.mass, &body.pos, links.rot);
        pa += link_bias(links, body);
        if i == ee_body {
            pa += ee_bias;
            for (c, e) in composite.iter_mut().zip(&ee.composite) {
                *c += e;
            }
        }
        let s: [f64; 6] = body.s.into();
        body.inertia_s = composite_times(&composite, &s).into();
        rhs[i] = tau[i] - dot6(&s, &pa.into());
    }
    // H_ij = S_j . IC_i S_i for j <= i (the lower triangle is all LDL^T
    // reads), apart from the pass above so that both loops have constant
    // bounds and unroll completely.
    for i in 0..N {
        let f: [f64; 6] = bodies[i].inertia_s.into();
        for j in 0..=i {
            h[at(i, j)] = dot6(&bodies[j].s.into(), &f);
        }
        h[at(i, i)] += armature;
    }
    // LDL^T in place on the lower triangle: L below the diagonal, and the
    // reciprocals of D aside (one division per joint). Row by row, `u` holds
    // the row of L D: u_j = H_ij - sum_k<j u_k L_jk, L_ij = u_j / D_j.
    let mut inv_d = [0.0; N];
    for i in 0..N {
        let mut u = [0.0; N];
        let mut d = h[at(i, i)];
        for j in 0..i {
            let mut uj = h[at(i, j)];
            for k in 0..j {
                uj -= u[k] * h[at(j, k)];
            }
            u[j] = uj;
            let l = uj * inv_d[j];
            h[at(i, j)] = l;
            d -= uj * l;
        }
        inv_d[i] = 1.0 / d;
    }
    // L y = rhs, D z = y, L^T qdd = z.
    let mut x = rhs;
    for i in 0..N {
        for k in 0..i {
            x[i] -= h[at(i, k)] * x[k];
        }
    }
    for i in (0..N).rev() {
        x[i] *= inv_d[i];
        for k in i + 1..N {
            x[i] -= h[at(k, i)] * x[k];
        }
    }
    ws.qdd.copy_from_slice(&x);
    let mut a_ee = Vec6::zeros();
    for (body, qdd) in bodies[..=ee_body].iter().zip(&x) {
        a_ee += body.s * *qdd;
    }
    a_ee
}

/// The largest chain the dense method is made for.
const DENSE_MAX: usize = 9;

/// [`Method::for_chain`] picks the dense method only for the sizes
/// [`solve_dense`] is instantiated for.
fn unreachable_dense() -> ! {
    unreachable!("the dense method for a chain size it is not made for")
}

/// A link's RNEA force at zero qdd: its mass times the acceleration of its
/// origin (a point of the body), and its rotational inertia times its
/// angular acceleration.
#[inline]
fn link_bias(links: &PointMassLinks, body: &BodyState) -> Vec6 {
    let g = links.mass * body.acc;
    join(&g, &(body.pos.cross(&g) + body.alpha * links.rot))
}

/// Adds a point mass `m` at `p` with rotational inertia `rot` about every
/// axis to a composite inertia `[M, h, J]`: a diagonal linear block `M`
/// (`m 1` for rigid bodies; the end effector's acceleration inertia makes it
/// a general diagonal), the first moment `h` and the rotational inertia about
/// the origin `J` as `[xx, yy, zz, xy, xz, yz]`: `M += m 1`, `h += m p`,
/// `J += rot 1 + m (|p|^2 1 - p p^T)`.
#[inline]
fn add_point_mass_composite(r: &mut [f64; 12], m: f64, p: &Vec3, rot: f64) {
    let (x, y, z) = (p.x * m, p.y * m, p.z * m);
    r[0] += m;
    r[1] += m;
    r[2] += m;
    r[3] += x;
    r[4] += y;
    r[5] += z;
    r[6] += rot + y * p.y + z * p.z;
    r[7] += rot + x * p.x + z * p.z;
    r[8] += rot + x * p.x + y * p.y;
    r[9] -= x * p.y;
    r[10] -= x * p.z;
    r[11] -= y * p.z;
}

/// `[[M, -[h]x], [[h]x, J]] s` for a composite inertia `[M, h, J]`.
#[inline]
fn composite_times(r: &[f64; 12], s: &[f64; 6]) -> [f64; 6] {
    let (hx, hy, hz) = (r[3], r[4], r[5]);
    let (l0, l1, l2, a0, a1, a2) = (s[0], s[1], s[2], s[3], s[4], s[5]);
    [
        r[0] * l0 - (hy * a2 - hz * a1),
        r[1] * l1 - (hz * a0 - hx * a2),
        r[2] * l2 - (hx * a1 - hy * a0),
        (hy * l2 - hz * l1) + r[6] * a0 + r[9] * a1 + r[10] * a2,
        (hz * l0 - hx * l2) + r[9] * a0 + r[7] * a1 + r[11] * a2,
        (hx * l1 - hy * l0) + r[10] * a0 + r[11] * a1 + r[8] * a2,
    ]
}

/// `M s` for a column-major 6x6 `M`: columns scaled and summed.
#[inline]
fn times(m: &[f64; 36], s: &[f64; 6]) -> [f64; 6] {
    let mut out = [0.0; 6];
    for (col, sj) in m.chunks_exact(6).zip(s) {
        for (o, mij) in out.iter_mut().zip(col) {
            *o += mij * sj;
        }
    }
    out
}

/// `M^T s` for a column-major 6x6 `M`.
#[inline]
fn tr_times(m: &[f64; 36], s: &[f64; 6]) -> [f64; 6] {
    let mut out = [0.0; 6];
    for (o, col) in out.iter_mut().zip(m.as_chunks::<6>().0) {
        *o = dot6(col, s);
    }
    out
}

/// The dot product of two 6-vectors, summed as even and odd halves so that
/// the two run side by side in one SSE2 register (a sum in index order needs
/// a shuffle and a scalar add per element).
#[inline]
fn dot6(a: &[f64; 6], b: &[f64; 6]) -> f64 {
    let even = a[0] * b[0] + a[2] * b[2] + a[4] * b[4];
    let odd = a[1] * b[1] + a[3] * b[3] + a[5] * b[5];
    even + odd
}

/// Adds a point mass `m` at `p` with rotational inertia `rot` about every
/// axis to a column-major 6x6 inertia:
/// `[[m 1, -m [p]x], [m [p]x, rot 1 - m [p]x [p]x]]`.
#[inline]
fn add_point_mass(ia: &mut [f64; 36], m: f64, p: &Vec3, rot: f64) {
    let at = |r: usize, c: usize| 6 * c + r;
    let mp = p * m;
    for i in 0..3 {
        ia[at(i, i)] += m;
    }
    // -m [p]x above the diagonal, m [p]x below it.
    for (r, c, v) in [
        (0, 4, mp.z),
        (0, 5, -mp.y),
        (1, 3, -mp.z),
        (1, 5, mp.x),
        (2, 3, mp.y),
        (2, 4, -mp.x),
    ] {
        ia[at(r, c)] += v;
        ia[at(c, r)] += v;
    }
    // rot 1 + m (|p|^2 1 - p p^T)
    ia[at(3, 3)] += rot + mp.y * p.y + mp.z * p.z;
    ia[at(4, 4)] += rot + mp.x * p.x + mp.z * p.z;
    ia[at(5, 5)] += rot + mp.x * p.x + mp.y * p.y;
    for (r, c, v) in [(3, 4, mp.x * p.y), (3, 5, mp.x * p.z), (4, 5, mp.y * p.z)] {
        ia[at(r, c)] -= v;
        ia[at(c, r)] -= v;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::spatial::rpy_to_matrix;

    fn rot_x((s, c): (f64, f64)) -> Mat3 {
        Mat3::new(1.0, 0.0, 0.0, 0.0, c, -s, 0.0, s, c)
    }

    /// The parallel and perpendicular twists are told apart exactly, and
    /// all three forms turn as the general one does, both ways.
    #[test]
    fn every_twist_turns_as_the_general_one() {
        let m = rpy_to_matrix(&Vec3::new(0.4, -0.9, 2.1));
        let quarter = (-1.0, 0.0);
        let general = (0.6, 0.8);
        assert_eq!(Twist::new((0.0, 1.0)), Twist::Parallel);
        assert_eq!(Twist::new(quarter), Twist::Quarter(-1.0));
        assert_eq!(Twist::new(general), Twist::General(0.6, 0.8));
        // An rpy of pi/2 or 0 as a URDF has it is a quarter turn or none.
        let (s, c) = std::f64::consts::FRAC_PI_2.sin_cos();
        assert_eq!(Twist::new((s, c)), Twist::Quarter(1.0));
        assert_eq!(Twist::new((-s, c)), Twist::Quarter(-1.0));
        assert_eq!(Twist::new((1e-17, 1.0)), Twist::Parallel);
        assert_eq!(Twist::new((1e-9, 1.0)), Twist::General(1e-9, 1.0));
        let near = Twist::new((s, c)).turn(&m, 1.0);
        for (a, b) in near.iter().zip(turn_about_x(&m, s, c).iter()) {
            assert!((a - b).abs() <= 1e-15, "{a} vs {b}");
        }
        for (s, c) in [(0.0, 1.0), quarter, (1.0, 0.0), general] {
            for sign in [1.0, -1.0] {
                let expected = turn_about_x(&m, sign * s, c);
                assert_eq!(Twist::new((s, c)).turn(&m, sign), expected);
            }
        }
    }

    /// An offset along one axis is told apart exactly and rotates as the
    /// full product does.
    #[test]
    fn every_offset_rotates_as_the_full_product() {
        let rot = rpy_to_matrix(&Vec3::new(-1.3, 0.2, 0.8));
        let cases = [
            (Vec3::new(0.3, 0.0, 0.0), Offset::X(0.3)),
            (Vec3::new(0.0, -0.2, 0.0), Offset::Y(-0.2)),
            (Vec3::new(0.0, 0.0, 0.6), Offset::Z(0.6)),
            (Vec3::zeros(), Offset::X(0.0)),
        ];
        for (p, expected) in cases {
            assert_eq!(Offset::new(p), expected);
            assert_eq!(Offset::new(p).rotated(&rot), rot * p);
        }
        let p = Vec3::new(0.0, 1e-300, 0.4);
        assert_eq!(Offset::new(p), Offset::General(p));
        assert_eq!(Offset::new(p).rotated(&rot), rot * p);
    }

    /// Every constant joint rotation splits into Z(a) X(b) Z(g), to rounding,
    /// also next to the gimbal cases (z axis kept or flipped) where `a` is
    /// ill-conditioned; signed permutations split exactly.
    #[test]
    fn a_rotation_splits_into_turns_about_z_x_z() {
        let mut cases = vec![Mat3::identity(), rot_x((0.0, -1.0))];
        for (r, p, y) in [
            (0.3, -1.2, 2.9),
            (1e-13, 2e-14, 0.7),
            (std::f64::consts::PI - 1e-12, 1e-13, -2.0),
            (std::f64::consts::FRAC_PI_2, 0.0, 0.0),
            (0.0, std::f64::consts::FRAC_PI_2, 0.0),
            (-2.2, 0.4, 1.1),
        ] {
            cases.push(rpy_to_matrix(&Vec3::new(r, p, y)));
        }
        let permutation = Mat3::new(0.0, 0.0, 1.0, -1.0, 0.0, 0.0, 0.0, -1.0, 0.0);
        cases.push(permutation);
        for f in &cases {
            let a = leading_turn(f);
            let g = rot_z(a).transpose() * f;
            let (twist, turn) = twist_and_turn(&g);
            let back = rot_z(a) * rot_x(twist) * rot_z(turn);
            for (x, y) in back.iter().zip(f.iter()) {
                assert!((x - y).abs() < 1e-15, "{f} split into {back}");
            }
        }
        let a = leading_turn(&permutation);
        let g = rot_z(a).transpose() * permutation;
        let (twist, turn) = twist_and_turn(&g);
        assert_eq!(rot_z(a) * rot_x(twist) * rot_z(turn), permutation);
    }
}
