//! One exception class per status of the C ABI (include/fdcc/fdcc.h), all
//! derived from `fdcc.Error`; each class has the status code as `status`.
//! An engine error becomes the exception of the status the C ABI returns
//! for it (rust/fdcc-capi/src/status.rs), with the engine's message.

use pyo3::create_exception;
use pyo3::exceptions::PyException;
use pyo3::prelude::*;

create_exception!(fdcc, Error, PyException, "Base class of every fdcc error.");
create_exception!(
    fdcc,
    SizeError,
    Error,
    "An array has the wrong length or shape."
);
create_exception!(
    fdcc,
    NonFiniteError,
    Error,
    "An input holds NaN or infinity, or a pose is not a rotation."
);
create_exception!(
    fdcc,
    UrdfError,
    Error,
    "The URDF is malformed or physically invalid."
);
create_exception!(
    fdcc,
    UnknownLinkError,
    Error,
    "A link name is not in the URDF."
);
create_exception!(
    fdcc,
    ChainError,
    Error,
    "The links do not form the required chain."
);
create_exception!(
    fdcc,
    UnsupportedJointError,
    Error,
    "A joint on the chain is floating or planar."
);
create_exception!(
    fdcc,
    InvalidParamError,
    Error,
    "A parameter is out of range; the message names it."
);
create_exception!(
    fdcc,
    InvalidPeriodError,
    Error,
    "The period is not finite and positive, or exceeds max_period."
);
create_exception!(
    fdcc,
    NumericalError,
    Error,
    "The dynamics produced a non-finite result; the state was rolled back."
);
create_exception!(
    fdcc,
    PanicError,
    Error,
    "A panic inside the library (a bug); the controller is poisoned until reset()."
);
create_exception!(
    fdcc,
    PoisonedError,
    Error,
    "The controller is poisoned by an earlier panic until reset()."
);
create_exception!(
    fdcc,
    MeasurementError,
    Error,
    "A joint state that cannot be true; the last command holds."
);
create_exception!(
    fdcc,
    NoCommandError,
    Error,
    "There is no command yet: reset the controller first."
);
create_exception!(
    fdcc,
    UnknownParamError,
    Error,
    "A parameter path that is not in the parameter table."
);

/// The classes and their C ABI status codes.
fn classes(py: Python<'_>) -> [(&'static str, Bound<'_, pyo3::types::PyType>, i32); 15] {
    [
        ("Error", py.get_type::<Error>(), -1),
        ("SizeError", py.get_type::<SizeError>(), 2),
        ("NonFiniteError", py.get_type::<NonFiniteError>(), 3),
        ("UrdfError", py.get_type::<UrdfError>(), 4),
        ("UnknownLinkError", py.get_type::<UnknownLinkError>(), 5),
        ("ChainError", py.get_type::<ChainError>(), 6),
        (
            "UnsupportedJointError",
            py.get_type::<UnsupportedJointError>(),
            7,
        ),
        ("InvalidParamError", py.get_type::<InvalidParamError>(), 8),
        ("InvalidPeriodError", py.get_type::<InvalidPeriodError>(), 9),
        ("NumericalError", py.get_type::<NumericalError>(), 10),
        ("PanicError", py.get_type::<PanicError>(), 11),
        ("PoisonedError", py.get_type::<PoisonedError>(), 12),
        ("MeasurementError", py.get_type::<MeasurementError>(), 15),
        ("NoCommandError", py.get_type::<NoCommandError>(), 16),
        ("UnknownParamError", py.get_type::<UnknownParamError>(), 17),
    ]
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    for (name, class, status) in classes(m.py()) {
        class.setattr("status", status)?;
        m.add(name, class)?;
    }
    Ok(())
}

/// The exception for an engine error: the class of the C ABI's status.
pub(crate) fn engine(e: fdcc::Error) -> PyErr {
    use fdcc::Error as E;
    let text = e.to_string();
    match e {
        E::Dimension { .. } => SizeError::new_err(text),
        E::NonFinite { .. } => NonFiniteError::new_err(text),
        E::InvalidParameter { .. } => InvalidParamError::new_err(text),
        E::InvalidPeriod { .. } => InvalidPeriodError::new_err(text),
        E::Numerical(_) => NumericalError::new_err(text),
        E::JointOutOfLimits(_) | E::JointVelocity(_) => MeasurementError::new_err(text),
        E::UnknownParameter => UnknownParamError::new_err(text),
        E::UnknownLink { .. } => UnknownLinkError::new_err(text),
        E::TipNotBelowBase { .. } | E::LinkNotOnChain { .. } => ChainError::new_err(text),
        E::UnsupportedJoint { .. } => UnsupportedJointError::new_err(text),
        _ => UrdfError::new_err(text),
    }
}

/// `Result<T, fdcc::Error>` as a Python result.
pub(crate) trait OrRaise<T> {
    fn or_raise(self) -> PyResult<T>;
}

impl<T> OrRaise<T> for fdcc::Result<T> {
    fn or_raise(self) -> PyResult<T> {
        self.map_err(engine)
    }
}
