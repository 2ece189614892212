//! One exception class per status of the C ABI (include/fdcc/fdcc.h), all
//! derived from `fdcc.Error`; each class has the status code as `status`.
//! An engine error becomes the exception of its status in the binding
//! contract (`fdcc::binding`, the C ABI's too), with the engine's message.

use pyo3::create_exception;
use pyo3::exceptions::PyException;
use pyo3::prelude::*;

create_exception!(fdcc, Error, PyException, "Base class of every fdcc error.");

/// The classes, each with its status in the binding contract and its doc:
/// one list makes the classes, their `status` and the status-to-class
/// mapping (`of_status`).
macro_rules! statuses {
    ($(($class:ident, $status:ident, $doc:literal)),* $(,)?) => {
        $(create_exception!(fdcc, $class, Error, $doc);)*

        /// The classes and their statuses (`fdcc.Error` has none of its
        /// own, -1).
        fn classes(py: Python<'_>) -> Vec<(&'static str, Bound<'_, pyo3::types::PyType>, i32)> {
            let mut all = vec![("Error", py.get_type::<Error>(), -1)];
            $(all.push((stringify!($class), py.get_type::<$class>(), fdcc::binding::Status::$status.code()));)*
            all
        }

        /// The exception of `status` with the message `text`.
        pub(crate) fn of_status(status: fdcc::binding::Status, text: String) -> PyErr {
            match status {
                $(fdcc::binding::Status::$status => $class::new_err(text),)*
                // Statuses of C's pointers, strings and indices: Python
                // has none of these failures.
                _ => Error::new_err(text),
            }
        }
    };
}

statuses! {
    (SizeError, Size, "An array has the wrong length or shape."),
    (NonFiniteError, NonFinite, "An input holds NaN or infinity, or a pose is not a rotation."),
    (UrdfError, Urdf, "The URDF is malformed or physically invalid."),
    (UnknownLinkError, UnknownLink, "A link name is not in the URDF."),
    (ChainError, Chain, "The links do not form the required chain."),
    (UnsupportedJointError, UnsupportedJoint, "A joint on the chain is floating or planar."),
    (InvalidParamError, InvalidParam, "A parameter is out of range; the message names it."),
    (InvalidPeriodError, InvalidPeriod, "The period is not finite and positive, or exceeds max_period."),
    (NumericalError, Numerical, "The dynamics produced a non-finite result; the state was rolled back."),
    (PanicError, Panic, "A panic inside the library (a bug); the controller is poisoned until reset()."),
    (PoisonedError, Poisoned, "The controller is poisoned by an earlier panic until reset()."),
    (MeasurementError, Measurement, "A joint state that cannot be true; the last command holds."),
    (NoCommandError, NoCommand, "There is no command yet: reset the controller first."),
    (UnknownParamError, UnknownParam, "A parameter path that is not in the parameter table."),
    (PosesError, Poses, "Tool identification: too few or too alike orientations, or a negative mass."),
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
