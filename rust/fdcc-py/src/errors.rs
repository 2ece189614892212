//! One exception class per status of the C ABI (include/fdcc/fdcc.h), all
//! derived from `fdcc.Error`; each class has the status code as `status`.
//! An engine error becomes the exception of its status in the binding
//! contract (`fdcc::binding`, the C ABI's too), with the engine's message.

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

/// The classes and their statuses (the binding contract's codes;
/// `fdcc.Error` has none of its own, -1).
fn classes(py: Python<'_>) -> [(&'static str, Bound<'_, pyo3::types::PyType>, i32); 15] {
    use fdcc::binding::Status as S;
    [
        ("Error", py.get_type::<Error>(), -1),
        ("SizeError", py.get_type::<SizeError>(), S::Size.code()),
        (
            "NonFiniteError",
            py.get_type::<NonFiniteError>(),
            S::NonFinite.code(),
        ),
        ("UrdfError", py.get_type::<UrdfError>(), S::Urdf.code()),
        (
            "UnknownLinkError",
            py.get_type::<UnknownLinkError>(),
            S::UnknownLink.code(),
        ),
        ("ChainError", py.get_type::<ChainError>(), S::Chain.code()),
        (
            "UnsupportedJointError",
            py.get_type::<UnsupportedJointError>(),
            S::UnsupportedJoint.code(),
        ),
        (
            "InvalidParamError",
            py.get_type::<InvalidParamError>(),
            S::InvalidParam.code(),
        ),
        (
            "InvalidPeriodError",
            py.get_type::<InvalidPeriodError>(),
            S::InvalidPeriod.code(),
        ),
        (
            "NumericalError",
            py.get_type::<NumericalError>(),
            S::Numerical.code(),
        ),
        ("PanicError", py.get_type::<PanicError>(), S::Panic.code()),
        (
            "PoisonedError",
            py.get_type::<PoisonedError>(),
            S::Poisoned.code(),
        ),
        (
            "MeasurementError",
            py.get_type::<MeasurementError>(),
            S::Measurement.code(),
        ),
        (
            "NoCommandError",
            py.get_type::<NoCommandError>(),
            S::NoCommand.code(),
        ),
        (
            "UnknownParamError",
            py.get_type::<UnknownParamError>(),
            S::UnknownParam.code(),
        ),
    ]
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    for (name, class, status) in classes(m.py()) {
        class.setattr("status", status)?;
        m.add(name, class)?;
    }
    Ok(())
}

/// The exception for an engine error: the class of its status (the
/// binding contract's, `fdcc::binding::Status::of`).
pub(crate) fn engine(e: fdcc::Error) -> PyErr {
    let status = fdcc::binding::Status::of(&e);
    of_status(status, e.to_string())
}

/// The exception of `status` with the message `text`.
pub(crate) fn of_status(status: fdcc::binding::Status, text: String) -> PyErr {
    use fdcc::binding::Status as S;
    match status {
        S::Size => SizeError::new_err(text),
        S::NonFinite => NonFiniteError::new_err(text),
        S::Urdf => UrdfError::new_err(text),
        S::UnknownLink => UnknownLinkError::new_err(text),
        S::Chain => ChainError::new_err(text),
        S::UnsupportedJoint => UnsupportedJointError::new_err(text),
        S::InvalidParam => InvalidParamError::new_err(text),
        S::InvalidPeriod => InvalidPeriodError::new_err(text),
        S::Numerical => NumericalError::new_err(text),
        S::Panic => PanicError::new_err(text),
        S::Poisoned => PoisonedError::new_err(text),
        S::Measurement => MeasurementError::new_err(text),
        S::NoCommand => NoCommandError::new_err(text),
        S::UnknownParam => UnknownParamError::new_err(text),
        // Statuses of C's pointers, strings and indices: Python has none of
        // these failures.
        S::Ok | S::Null | S::Utf8 | S::Index => Error::new_err(text),
    }
}

/// A failure as its exception: an engine error, a refused pose, or one
/// already raised.
pub(crate) trait Raise {
    fn raise(self) -> PyErr;
}

impl Raise for fdcc::Error {
    fn raise(self) -> PyErr {
        engine(self)
    }
}

impl Raise for fdcc::binding::BadPose {
    fn raise(self) -> PyErr {
        of_status(self.status(), self.0.to_owned())
    }
}

impl Raise for PyErr {
    fn raise(self) -> PyErr {
        self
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
