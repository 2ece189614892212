//! The contract every language binding keeps (docs/architecture.md,
//! "Bindings"), written once so that the C ABI (`fdcc-capi`) and Python
//! (`fdcc-py`) only marshal: the status of each failure, the poisoning of a
//! controller by a panic, and the check of a pose handed in as a position
//! and a quaternion.
//!
//! Nothing here allocates or formats: the real-time calls of both bindings
//! go through it.

use std::panic::{AssertUnwindSafe, catch_unwind};

use crate::error::Error;
use crate::spatial::Transform;

/// The status of a binding call: the C ABI's `fdcc_status` codes
/// (`FDCC_OK`, `FDCC_ERR_*`) and the `status` of Python's exception
/// classes. The codes are never renumbered; new ones are appended.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[repr(i32)]
pub enum Status {
    /// Success.
    Ok = 0,
    /// A required pointer argument was NULL (C only).
    Null = 1,
    /// An array length does not match.
    Size = 2,
    /// An input holds NaN or infinity, or a pose is not a rotation.
    NonFinite = 3,
    /// The URDF is malformed or physically invalid.
    Urdf = 4,
    /// A link name is not in the URDF.
    UnknownLink = 5,
    /// The links do not form the required chain.
    Chain = 6,
    /// A joint on the chain is floating or planar.
    UnsupportedJoint = 7,
    /// A parameter is out of range.
    InvalidParam = 8,
    /// The period is not finite and positive, or exceeds `max_period`.
    InvalidPeriod = 9,
    /// The dynamics produced a non-finite result; the state was rolled back.
    Numerical = 10,
    /// A panic inside the library (a bug); a controller is poisoned by it.
    Panic = 11,
    /// The controller is poisoned by an earlier panic until a reset.
    Poisoned = 12,
    /// A string argument is not valid UTF-8 (C only).
    Utf8 = 13,
    /// An index is out of range (C only).
    Index = 14,
    /// A joint state that cannot be true; the last command holds.
    Measurement = 15,
    /// There is no command yet.
    NoCommand = 16,
    /// A parameter path that is not in the parameter table.
    UnknownParam = 17,
    /// Tool identification: too few or too alike orientations.
    Poses = 18,
}

impl Status {
    /// Every status, in the order of their codes.
    pub const ALL: [Status; 19] = [
        Status::Ok,
        Status::Null,
        Status::Size,
        Status::NonFinite,
        Status::Urdf,
        Status::UnknownLink,
        Status::Chain,
        Status::UnsupportedJoint,
        Status::InvalidParam,
        Status::InvalidPeriod,
        Status::Numerical,
        Status::Panic,
        Status::Poisoned,
        Status::Utf8,
        Status::Index,
        Status::Measurement,
        Status::NoCommand,
        Status::UnknownParam,
        Status::Poses,
    ];

    /// The code (`fdcc_status`).
    pub const fn code(self) -> i32 {
        self as i32
    }

    /// The status an engine error is reported with.
    pub fn of(e: &Error) -> Status {
        match e {
            Error::Dimension { .. } => Status::Size,
            Error::NonFinite { .. } => Status::NonFinite,
            Error::InvalidParameter { .. } => Status::InvalidParam,
            Error::InvalidPeriod { .. } => Status::InvalidPeriod,
            Error::Numerical(_) => Status::Numerical,
            Error::JointOutOfLimits(_) | Error::JointVelocity(_) => Status::Measurement,
            Error::UnknownParameter => Status::UnknownParam,
            Error::Poses(_) => Status::Poses,
            Error::UnknownLink { .. } => Status::UnknownLink,
            Error::TipNotBelowBase { .. } | Error::LinkNotOnChain { .. } => Status::Chain,
            Error::UnsupportedJoint { .. } => Status::UnsupportedJoint,
            Error::MalformedUrdf(_)
            | Error::ZeroAxis { .. }
            | Error::NonFiniteUrdf { .. }
            | Error::InvalidUrdf { .. } => Status::Urdf,
        }
    }
}

/// What a call on a controller is, for its poisoning.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Call {
    /// Anything that changes the controller or steps it: refused while it
    /// is poisoned.
    Change,
    /// A read (the last command, the state, the parameters): allowed while
    /// poisoned, the last good command being what to keep sending.
    Read,
    /// A reset: allowed while poisoned, and the only call that clears the
    /// poison, once it succeeds (a failed reset leaves the controller in
    /// the unknown state the panic left it in).
    Reset,
}

/// Why a call did not run, or did not finish.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Refused {
    /// The controller is poisoned by an earlier panic.
    Poisoned,
    /// The call panicked inside the library; the controller is poisoned now.
    Panicked,
}

impl Refused {
    /// Its status.
    pub const fn status(self) -> Status {
        match self {
            Refused::Poisoned => Status::Poisoned,
            Refused::Panicked => Status::Panic,
        }
    }
}

/// A controller's poisoning: a panic inside a call leaves its state
/// unknown, so every later call that would use it is refused until a reset
/// succeeds.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Poison {
    poisoned: bool,
}

impl Poison {
    /// Whether a panic poisoned the controller.
    pub fn is_poisoned(&self) -> bool {
        self.poisoned
    }

    /// Runs the call `f` of kind `call` unless the poison refuses it, a
    /// panic inside caught (it poisons). `succeeded` tells a reset that
    /// worked from one that failed. (Inlined: it wraps every real-time
    /// call of a binding.)
    #[inline(always)]
    pub fn run<R>(
        &mut self,
        call: Call,
        f: impl FnOnce() -> R,
        succeeded: impl FnOnce(&R) -> bool,
    ) -> Result<R, Refused> {
        if self.poisoned && call == Call::Change {
            return Err(Refused::Poisoned);
        }
        match catch_unwind(AssertUnwindSafe(f)) {
            Ok(r) => {
                if call == Call::Reset && succeeded(&r) {
                    self.poisoned = false;
                }
                Ok(r)
            }
            Err(_) => {
                self.poisoned = true;
                Err(Refused::Panicked)
            }
        }
    }
}

/// Why a pose handed in was refused (its status: [`Status::NonFinite`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct BadPose(pub &'static str);

impl BadPose {
    /// Its status.
    pub const fn status(self) -> Status {
        Status::NonFinite
    }
}

/// The pose of a position (m) and a quaternion `[x, y, z, w]`, normalised;
/// refused if anything is NaN or infinite, or the quaternion is further
/// than [`Transform::QUATERNION_NORM_TOLERANCE`] from unit length.
pub fn pose(position: [f64; 3], xyzw: [f64; 4]) -> Result<Transform, BadPose> {
    if !position.iter().chain(&xyzw).all(|v| v.is_finite()) {
        return Err(BadPose("pose contains NaN or infinity"));
    }
    Transform::from_position_quaternion(position, xyzw, Transform::QUATERNION_NORM_TOLERANCE).ok_or(
        BadPose("pose orientation is not a unit quaternion (x, y, z, w)"),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_codes_are_the_positions_in_all() {
        for (i, s) in Status::ALL.iter().enumerate() {
            assert_eq!(s.code(), i as i32, "{s:?}");
        }
    }

    #[test]
    fn a_failed_reset_keeps_the_poison_and_a_good_one_clears_it() {
        let mut p = Poison::default();
        let panicked = p.run(
            Call::Change,
            || -> Result<(), ()> { panic!("test") },
            |_| true,
        );
        assert_eq!(panicked, Err(Refused::Panicked));
        assert!(p.is_poisoned());
        assert_eq!(
            p.run(Call::Change, || Ok::<(), ()>(()), Result::is_ok),
            Err(Refused::Poisoned)
        );
        assert_eq!(p.run(Call::Read, || 7, |_| true), Ok(7));
        // The reset runs, fails, and the controller stays poisoned.
        assert_eq!(
            p.run(Call::Reset, || Err::<(), ()>(()), Result::is_ok),
            Ok(Err(()))
        );
        assert!(p.is_poisoned());
        assert_eq!(
            p.run(Call::Reset, || Ok::<(), ()>(()), Result::is_ok),
            Ok(Ok(()))
        );
        assert!(!p.is_poisoned());
        assert_eq!(p.run(Call::Change, || 1, |_| true), Ok(1));
    }

    #[test]
    fn a_pose_is_checked_and_normalised() {
        let t = pose([1.0, 2.0, 3.0], [0.0, 0.0, 0.0, 1.0005]).expect("near unit");
        assert!((t.rot - crate::spatial::Mat3::identity()).norm() < 1e-12);
        assert_eq!(
            pose([f64::NAN, 0.0, 0.0], [0.0, 0.0, 0.0, 1.0]).err(),
            Some(BadPose("pose contains NaN or infinity"))
        );
        assert!(pose([0.0; 3], [0.0, 0.0, 0.0, 1.1]).is_err());
        assert_eq!(
            pose([0.0; 3], [0.0; 4]).err().map(BadPose::status),
            Some(Status::NonFinite)
        );
    }
}
