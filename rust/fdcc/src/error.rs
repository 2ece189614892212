//! Errors of the engine. Every variant carries only `'static` strings and
//! numbers, so creating one on the real-time path never allocates; text is
//! produced only when the error is displayed.

use crate::joint_kind::JointKind;

/// Everything that can go wrong in the engine.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum Error {
    /// The URDF text is not well-formed XML or not a valid URDF document.
    #[error("malformed URDF: {0}")]
    MalformedUrdf(String),
    /// A link named by the caller does not exist in the URDF.
    #[error("unknown link `{name}` (given as the {role})")]
    UnknownLink {
        /// The name that was looked up.
        name: String,
        /// Which argument named it, e.g. "base link".
        role: &'static str,
    },
    /// The tip link is not a descendant of the base link.
    #[error("link `{tip}` is not below `{base}` in the URDF tree")]
    TipNotBelowBase {
        /// Base link name.
        base: String,
        /// Tip link name.
        tip: String,
    },
    /// A joint on the chain has a type the engine cannot represent.
    #[error(
        "joint `{joint}` on the chain is of type {kind}, which is not supported (use revolute, continuous, prismatic or fixed)"
    )]
    UnsupportedJoint {
        /// Joint name.
        joint: String,
        /// URDF joint type.
        kind: &'static str,
    },
    /// A moving joint has a zero-length axis.
    #[error("joint `{joint}` has a zero axis; an axis needs a non-zero length")]
    ZeroAxis {
        /// Joint name.
        joint: String,
    },
    /// A number in the URDF is NaN or infinite where a finite value is needed.
    #[error("{element} `{name}`: {what} is not a finite number")]
    NonFiniteUrdf {
        /// "joint" or "link".
        element: &'static str,
        /// Its name.
        name: String,
        /// Which attribute, e.g. "origin xyz".
        what: &'static str,
    },
    /// A URDF value is finite but physically meaningless.
    #[error("{element} `{name}`: {what}")]
    InvalidUrdf {
        /// "joint" or "link".
        element: &'static str,
        /// Its name.
        name: String,
        /// What is wrong.
        what: &'static str,
    },
    /// A link given to the controller is not on the model's chain.
    #[error("link `{name}` (the {role}) is not on the chain from the base to the tip")]
    LinkNotOnChain {
        /// Link name.
        name: String,
        /// Role, e.g. "compliance link".
        role: &'static str,
    },
    /// An input array has the wrong length.
    #[error("{what} has length {got}, expected {expected}")]
    Dimension {
        /// Which input.
        what: &'static str,
        /// Expected length.
        expected: usize,
        /// Given length.
        got: usize,
    },
    /// An input contains NaN or infinity.
    #[error("{what} contains NaN or infinity")]
    NonFinite {
        /// Which input.
        what: &'static str,
    },
    /// A parameter is out of range.
    #[error("invalid parameter `{field}{}`: {reason}", index.map(|i| format!("[{i}]")).unwrap_or_default())]
    InvalidParameter {
        /// Field name in [`crate::Params`].
        field: &'static str,
        /// Element index for array fields.
        index: Option<usize>,
        /// What is required.
        reason: &'static str,
    },
    /// A parameter path that is not in the parameter table
    /// (`params::table`).
    #[error("unknown parameter path (not in the parameter table)")]
    UnknownParameter,
    /// The control period is not usable.
    #[error("period {period} s is invalid: {reason}")]
    InvalidPeriod {
        /// The period given.
        period: f64,
        /// What is required.
        reason: &'static str,
    },
    /// The dynamics produced a non-finite result (e.g. a singular inertia);
    /// the state was rolled back.
    #[error("numerical failure in {0}; state kept")]
    Numerical(&'static str),
    /// A joint position handed to the controller (measured, or given to
    /// `reset` or `set_virtual_state`) is outside the joint's position limits
    /// by more than `joint_limit_tolerance`: it cannot be true (a corrupted
    /// encoder value, a wrong unit, a driver bug), so the call is rejected
    /// and the last command holds.
    #[error("{0}")]
    JointOutOfLimits(PositionFault),
    /// A joint velocity given to `set_virtual_state` that the joint's limits
    /// could not have produced.
    #[error("{0}")]
    JointVelocity(VelocityFault),
    /// The orientations given to tool identification cannot identify the
    /// tool: too few, too alike, or a fit that cannot be true.
    #[error("tool identification: {0}")]
    Poses(String),
}

/// What [`Error::JointOutOfLimits`] reports: no heap data, so raising it on
/// the real-time path never allocates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PositionFault {
    /// Which input, e.g. "measured joint positions".
    pub what: &'static str,
    /// Index of the joint in chain order.
    pub joint: usize,
    /// The joint's URDF name.
    pub name: JointName,
    /// The offending value (rad or m).
    pub value: f64,
    /// The joint's lower position limit.
    pub lower: f64,
    /// The joint's upper position limit.
    pub upper: f64,
    /// The tolerance in force.
    pub tolerance: f64,
    /// Revolute (rad) or prismatic (m).
    pub kind: JointKind,
}

impl core::fmt::Display for PositionFault {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        let unit = self.kind.unit();
        write!(
            f,
            "{} rejected: joint `{}` (index {}) is at {} {unit}, outside its limits [{}, {}] {unit} by more than joint_limit_tolerance ({} {unit}); the last command holds",
            self.what,
            self.name,
            self.joint,
            Num(self.value),
            Num(self.lower),
            Num(self.upper),
            Num(self.tolerance)
        )
    }
}

/// What [`Error::JointVelocity`] reports (no heap data).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct VelocityFault {
    /// Which input.
    pub what: &'static str,
    /// Index of the joint in chain order.
    pub joint: usize,
    /// The joint's URDF name.
    pub name: JointName,
    /// The offending velocity.
    pub value: f64,
    /// The joint's velocity limit in force.
    pub limit: f64,
    /// What is wrong with it.
    pub reason: &'static str,
    /// Revolute (rad/s) or prismatic (m/s).
    pub kind: JointKind,
}

impl core::fmt::Display for VelocityFault {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        let unit = self.kind.unit();
        write!(
            f,
            "{} rejected: joint `{}` (index {}) has velocity {} {unit}/s, {} (velocity limit {} {unit}/s)",
            self.what,
            self.name,
            self.joint,
            Num(self.value),
            self.reason,
            Num(self.limit)
        )
    }
}

/// A joint's name held inline, without the heap, so that an error raised on
/// the real-time path can still name the joint. Names longer than
/// [`JointName::CAPACITY`] bytes keep their beginning and end in "...".
#[derive(Clone, Copy, PartialEq, Eq)]
pub struct JointName {
    bytes: [u8; JointName::CAPACITY],
    len: u8,
    truncated: bool,
}

impl JointName {
    /// The longest name kept whole, in bytes.
    pub const CAPACITY: usize = 40;

    /// Copies `name` (its first [`JointName::CAPACITY`] bytes at most, cut
    /// at a character boundary). Never allocates.
    pub fn new(name: &str) -> Self {
        let mut len = name.len().min(Self::CAPACITY);
        while !name.is_char_boundary(len) {
            len -= 1;
        }
        let mut bytes = [0u8; Self::CAPACITY];
        bytes[..len].copy_from_slice(&name.as_bytes()[..len]);
        Self {
            bytes,
            // CAPACITY < 256.
            len: len as u8,
            truncated: len < name.len(),
        }
    }

    /// The name as kept (without the "..." of a truncated one).
    pub fn as_str(&self) -> &str {
        // The bytes are a prefix of a str cut at a character boundary.
        core::str::from_utf8(&self.bytes[..usize::from(self.len)]).unwrap_or("")
    }
}

impl core::fmt::Display for JointName {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str(self.as_str())?;
        if self.truncated {
            f.write_str("...")?;
        }
        Ok(())
    }
}

impl core::fmt::Debug for JointName {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        write!(f, "{:?}", self.to_string())
    }
}

/// A number for a message: plain decimals where they read well, scientific
/// notation for the huge and the tiny (Rust prints 1e308 with 309 digits).
struct Num(f64);

impl core::fmt::Display for Num {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        let a = self.0.abs();
        if a == 0.0 || !a.is_finite() || (1e-4..1e7).contains(&a) {
            write!(f, "{}", self.0)
        } else {
            write!(f, "{:e}", self.0)
        }
    }
}

/// Result with the engine's [`Error`].
pub type Result<T> = core::result::Result<T, Error>;

/// Checks that `values` has length `expected` and only finite entries.
pub(crate) fn check_input(what: &'static str, values: &[f64], expected: usize) -> Result<()> {
    if values.len() != expected {
        return Err(Error::Dimension {
            what,
            expected,
            got: values.len(),
        });
    }
    check_finite(what, values)
}

/// Whether every entry is finite: `v * 0` is 0 for a finite `v` and NaN
/// otherwise, so the sum is 0 exactly when all are (no branch per entry).
#[inline]
pub(crate) fn all_finite(values: &[f64]) -> bool {
    values.iter().fold(0.0, |acc, v| acc + v * 0.0) == 0.0
}

/// Checks that every entry of `values` is finite.
pub(crate) fn check_finite(what: &'static str, values: &[f64]) -> Result<()> {
    if all_finite(values) {
        Ok(())
    } else {
        Err(Error::NonFinite { what })
    }
}
