//! The kinematic pass of the fast path: the chain in aligned joint frames,
//! from the compliance frame towards the base and on to the tip.

use super::data::VirtualData;
use crate::model::{FrameId, JointKind, Model};
use crate::spatial::{Mat3, Transform, Vec3};
use crate::trig::sin_cos;

/// A joint between two body frames chosen so that it moves about or along
/// its z axis and the constant part of the step is one turn about x (a
/// Denavit-Hartenberg-like form): `R_i = R_{i-1} X(twist) Z(q_i + offset)`
/// (revolute) or `R_{i-1} X(twist) Z(offset)` (prismatic), and the joint's
/// origin is `p_{i-1} + R_{i-1} pos`.
#[derive(Clone, Debug, PartialEq)]
pub(super) struct AlignedJoint {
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
    pub(super) fn turn(&self, q: f64) -> (f64, f64) {
        match self.kind {
            JointKind::Revolute => sin_cos(q + self.offset),
            JointKind::Prismatic => self.offset_sin_cos,
        }
    }
}

/// A joint's origin in its parent's frame, with the offsets along one axis
/// (most of a robot's) apart: they need one column, not three.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) enum Offset {
    X(f64),
    Y(f64),
    Z(f64),
    General(Vec3),
}

impl Offset {
    pub(super) fn new(p: Vec3) -> Self {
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
    pub(super) fn rotated(&self, rot: &Mat3) -> Vec3 {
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
pub(super) const TWIST_SNAP: f64 = 1e-15;

/// A joint's twist about x, with the two cases robots are mostly built of
/// (parallel and perpendicular axes) apart: their turns need no sums. All
/// three give the same numbers for the same angle (and to within 1e-15 for
/// the angles [`Twist::new`] rounds to these cases).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) enum Twist {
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
    pub(super) fn new((s, c): (f64, f64)) -> Self {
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
    pub(super) fn turn(&self, m: &Mat3, sign: f64) -> Mat3 {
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
pub(super) enum FramePlace {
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
pub(super) fn z_to(axis: &Vec3) -> Mat3 {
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
pub(super) fn rot_z((s, c): (f64, f64)) -> Mat3 {
    Mat3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0)
}

/// A sine and cosine pair scaled onto the unit circle (`(0, 1)` if both
/// vanish); exact when they already are 0 and +-1.
pub(super) fn unit((s, c): (f64, f64)) -> (f64, f64) {
    let r = s.hypot(c);
    if r > 0.0 { (s / r, c / r) } else { (0.0, 1.0) }
}

/// The turn about z that leads the rotation `f = Z(a) X(b) Z(g)`: the
/// direction of `f`'s z axis about z, `(sin a, cos a)`. Any value is right
/// when that axis is z itself (b = 0 or pi).
pub(super) fn leading_turn(f: &Mat3) -> (f64, f64) {
    unit((f[(0, 2)], -f[(1, 2)]))
}

/// The factors of a rotation `g = X(b) Z(o)`: `(sin b, cos b)` and
/// `(sin o, cos o)`, read from `g = [[co, -so, 0], [cb so, cb co, -sb],
/// [sb so, sb co, cb]]`.
pub(super) fn twist_and_turn(g: &Mat3) -> ((f64, f64), (f64, f64)) {
    (unit((-g[(1, 2)], g[(2, 2)])), unit((-g[(0, 1)], g[(0, 0)])))
}

/// `m Rz(angle)` from the angle's sine and cosine: two columns mixed.
#[inline]
pub(super) fn turn_about_z(m: &Mat3, sin: f64, cos: f64) -> Mat3 {
    let (c0, c1) = (m.column(0), m.column(1));
    Mat3::from_columns(&[
        c0 * cos + c1 * sin,
        c1 * cos - c0 * sin,
        m.column(2).into_owned(),
    ])
}

/// `m Rx(angle)` from the angle's sine and cosine.
#[inline]
pub(super) fn turn_about_x(m: &Mat3, sin: f64, cos: f64) -> Mat3 {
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
        ws.reference_body = b;
        self.velocities(ws, qd);
    }

    /// The velocity pass of [`Self::kinematics`] alone, at the poses it
    /// left in `ws`: the velocities and accelerations at zero `qdd` for the
    /// joint velocities `qd`. The posture spring runs it again with the
    /// self-motion taken out of `qd` (`controller/posture.rs`).
    #[inline]
    pub(crate) fn velocities(&self, ws: &mut VirtualData, qd: &[f64]) {
        let b = self.reference_body;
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
