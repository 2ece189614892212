//! The constant description of a kinematic chain ([`Model`]); the
//! algorithms' buffers are in [`Data`](crate::Data).
//!
//! Bodies are numbered in chain order from the base: body `i` is everything
//! rigidly attached after moving joint `i` (fixed joints folded in). Its frame
//! is the joint frame of joint `i`, which moves with the joint.

use crate::error::{Error, JointName, PositionFault, Result};
pub use crate::joint_kind::JointKind;
use crate::spatial::{Mat3, Mat6, Transform, Vec3, Vec6, axis_angle, join, skew};

/// One moving joint of the chain.
#[derive(Clone, Debug, PartialEq)]
pub struct Joint {
    /// URDF joint name.
    pub name: String,
    /// Revolute or prismatic.
    pub kind: JointKind,
    /// Unit axis in the joint frame (the URDF axis, normalised).
    pub axis: Vec3,
    /// Pose of the joint frame at q = 0 in the previous body's frame (or the
    /// base frame), with every fixed joint since that body folded in.
    pub placement: Transform,
    /// Lower position limit (rad or m); `-inf` when the joint has none.
    pub lower: f64,
    /// Upper position limit (rad or m); `+inf` when the joint has none.
    pub upper: f64,
    /// Velocity limit (rad/s or m/s); `+inf` when none is given.
    pub max_velocity: f64,
    /// Acceleration limit (rad/s^2 or m/s^2, URDF 1.2); `+inf` when none.
    pub max_acceleration: f64,
}

impl Joint {
    /// Whether the joint has position limits to enforce.
    pub fn has_position_limits(&self) -> bool {
        self.lower.is_finite() || self.upper.is_finite()
    }

    /// The unit of its position: "rad" or "m".
    pub fn unit(&self) -> &'static str {
        self.kind.unit()
    }

    /// Motion subspace `S` of the joint in its own frame.
    #[inline]
    pub fn motion_subspace(&self) -> Vec6 {
        match self.kind {
            JointKind::Revolute => join(&Vec3::zeros(), &self.axis),
            JointKind::Prismatic => join(&self.axis, &Vec3::zeros()),
        }
    }

    /// Pose of the joint (body) frame in the previous body's frame at position `q`.
    #[inline]
    pub fn transform(&self, q: f64) -> Transform {
        match self.kind {
            JointKind::Revolute => Transform::new(
                self.placement.rot * axis_angle(&self.axis, q),
                self.placement.pos,
            ),
            JointKind::Prismatic => Transform::new(
                self.placement.rot,
                self.placement.pos + self.placement.rot * (self.axis * q),
            ),
        }
    }
}

/// A joint's transform with its constant parts multiplied out. With
/// `K = [axis]x`, Rodrigues' formula gives
/// `placement.rot * Rot(axis, q) = rot + sin q (rot K) + (1 - cos q) (rot K^2)`:
/// 18 multiplications per joint instead of building the rotation and a 3x3
/// product (forward kinematics runs every internal step).
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct JointKinematics {
    kind: JointKind,
    rot: Mat3,
    rot_k: Mat3,
    rot_k2: Mat3,
    pos: Vec3,
    /// `placement.rot * axis`: the direction a prismatic joint moves in.
    axis_in_parent: Vec3,
}

impl JointKinematics {
    fn new(joint: &Joint) -> Self {
        let k = skew(&joint.axis);
        let rot = joint.placement.rot;
        Self {
            kind: joint.kind,
            rot,
            rot_k: rot * k,
            rot_k2: rot * k * k,
            pos: joint.placement.pos,
            axis_in_parent: rot * joint.axis,
        }
    }

    /// [`Joint::transform`], the same to rounding.
    #[inline]
    pub(crate) fn transform(&self, q: f64) -> Transform {
        match self.kind {
            JointKind::Revolute => {
                let (s, c) = q.sin_cos();
                Transform::new(
                    self.rot + self.rot_k * s + self.rot_k2 * (1.0 - c),
                    self.pos,
                )
            }
            JointKind::Prismatic => Transform::new(self.rot, self.pos + self.axis_in_parent * q),
        }
    }
}

/// Identifies a link frame on the chain of a [`Model`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct FrameId(pub(crate) usize);

/// A link frame on the chain.
#[derive(Clone, Debug, PartialEq)]
pub struct Frame {
    /// URDF link name.
    pub name: String,
    /// The body it is attached to; `None` for links fixed to the base.
    pub body: Option<usize>,
    /// Pose of the link frame in that body's frame (or in the base frame).
    pub offset: Transform,
}

/// A kinematic chain from a base link to a tip link, with the URDF's
/// inertias. Built once (see [`Model::from_urdf`]); never changes.
#[derive(Clone, Debug, PartialEq)]
pub struct Model {
    pub(crate) joints: Vec<Joint>,
    /// Per joint, the constants forward kinematics needs (derived from `joints`).
    pub(crate) kinematics: Vec<JointKinematics>,
    /// Spatial inertia of each body in its own frame (linear first).
    pub(crate) inertias: Vec<Mat6>,
    /// Every link on the chain, base first, tip last.
    pub(crate) frames: Vec<Frame>,
}

impl Model {
    /// Builds a model from its parts. `frames` must start with the base and
    /// end with the tip; `inertias` has one entry per joint.
    pub(crate) fn from_parts(joints: Vec<Joint>, inertias: Vec<Mat6>, frames: Vec<Frame>) -> Self {
        debug_assert_eq!(joints.len(), inertias.len());
        debug_assert!(frames.len() >= 2);
        Self {
            kinematics: joints.iter().map(JointKinematics::new).collect(),
            joints,
            inertias,
            frames,
        }
    }

    /// Number of moving joints (degrees of freedom).
    pub fn dof(&self) -> usize {
        self.joints.len()
    }

    /// The moving joints in chain order from the base.
    pub fn joints(&self) -> &[Joint] {
        &self.joints
    }

    /// Spatial inertia (6x6, linear first) of body `i` in its frame, from the URDF.
    pub fn body_inertia(&self, i: usize) -> &Mat6 {
        &self.inertias[i]
    }

    /// Every link frame on the chain, base first, tip last.
    pub fn frames(&self) -> &[Frame] {
        &self.frames
    }

    /// The frame of a chain link by its URDF name.
    pub fn frame_id(&self, link: &str) -> Option<FrameId> {
        self.frames.iter().position(|f| f.name == link).map(FrameId)
    }

    /// This chain with one more frame, `name`, rigidly attached to the chain
    /// link `parent` at `offset` (its pose in `parent`'s frame): a tool point
    /// without editing the URDF. The tip stays the tip. Errors: `parent` not
    /// on the chain, `name` already taken.
    pub fn with_frame(&self, name: &str, parent: &str, offset: &Transform) -> Result<Model> {
        let Some(p) = self.frame_id(parent) else {
            return Err(Error::LinkNotOnChain {
                name: parent.to_owned(),
                role: "parent of the new frame",
            });
        };
        if self.frame_id(name).is_some() {
            return Err(Error::InvalidUrdf {
                element: "link",
                name: name.to_owned(),
                what: "is already a link of the chain",
            });
        }
        let parent = &self.frames[p.0];
        let frame = Frame {
            name: name.to_owned(),
            body: parent.body,
            offset: parent.offset.compose(offset),
        };
        let mut out = self.clone();
        let at = out.frames.len() - 1;
        out.frames.insert(at, frame);
        Ok(out)
    }

    /// The frame with the given id.
    pub fn frame(&self, id: FrameId) -> &Frame {
        &self.frames[id.0]
    }

    /// Whether the chain frames `a` and `b` ride on one body (one constant
    /// transform between them at every posture), or `None` if one is not
    /// on the chain.
    pub fn rigidly_attached(&self, a: &str, b: &str) -> Option<bool> {
        let body = |l| self.frame_id(l).map(|id| self.frame(id).body);
        Some(body(a)? == body(b)?)
    }

    /// The base link frame.
    pub fn base(&self) -> FrameId {
        FrameId(0)
    }

    /// The tip link frame.
    pub fn tip(&self) -> FrameId {
        FrameId(self.frames.len() - 1)
    }

    /// Name of the base link.
    pub fn base_name(&self) -> &str {
        &self.frames[0].name
    }

    /// Name of the tip link.
    pub fn tip_name(&self) -> &str {
        &self.frames[self.frames.len() - 1].name
    }

    /// Checks that each joint position of `q` (chain order, one per joint)
    /// is within the joint's position limits widened by `tolerance` on both
    /// sides; joints without limits (continuous) accept any finite value.
    /// The error names the first joint that is not, its value and limits
    /// (`what` says which input it was). Never allocates.
    pub fn check_positions(&self, what: &'static str, q: &[f64], tolerance: f64) -> Result<()> {
        for (i, (joint, &value)) in self.joints.iter().zip(q).enumerate() {
            // Written so that NaN fails as well.
            let inside = value >= joint.lower - tolerance && value <= joint.upper + tolerance;
            if !inside {
                return Err(Error::JointOutOfLimits(PositionFault {
                    what,
                    joint: i,
                    name: JointName::new(&joint.name),
                    value,
                    lower: joint.lower,
                    upper: joint.upper,
                    tolerance,
                    kind: joint.kind,
                }));
            }
        }
        Ok(())
    }
}
