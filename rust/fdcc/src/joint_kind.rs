//! The kinds of joint a chain has: a leaf module, so that the errors can
//! name a joint's unit without depending on the model.

/// The motion a joint allows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum JointKind {
    /// Rotation about the axis (URDF `revolute` or `continuous`), q in rad.
    Revolute,
    /// Translation along the axis (URDF `prismatic`), q in m.
    Prismatic,
}

impl JointKind {
    /// The unit of a position: "rad" or "m".
    pub fn unit(self) -> &'static str {
        match self {
            JointKind::Revolute => "rad",
            JointKind::Prismatic => "m",
        }
    }
}
