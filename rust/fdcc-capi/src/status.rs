//! Status codes and the thread-local last error.
//!
//! Recording an error on the real-time path must not allocate: the record is
//! a `Copy` value in a `Cell` (no destructor, so no per-thread registration
//! either); only errors of non-real-time calls (URDF loading, controller
//! creation) keep a formatted string, and the text of any error is built only
//! when `fdcc_last_error` asks for it.

use std::cell::{Cell, RefCell};
use std::ffi::{CStr, CString, c_char};

use engine::binding::Status;

/// Result of every fallible call. `FDCC_OK` (0) is success; the codes are
/// never renumbered.
#[allow(non_camel_case_types)]
pub type fdcc_status = i32;

/// Success.
pub const FDCC_OK: fdcc_status = 0;
/// A required pointer argument was NULL.
pub const FDCC_ERR_NULL: fdcc_status = 1;
/// An array length does not match (e.g. `n` is not the chain's joint count).
pub const FDCC_ERR_SIZE: fdcc_status = 2;
/// An input contains NaN or infinity, or a pose is not a rotation.
pub const FDCC_ERR_NON_FINITE: fdcc_status = 3;
/// The URDF is malformed or physically invalid.
pub const FDCC_ERR_URDF: fdcc_status = 4;
/// A link name is not in the URDF.
pub const FDCC_ERR_UNKNOWN_LINK: fdcc_status = 5;
/// Links do not form the required chain (tip not below base, link not on the chain).
pub const FDCC_ERR_CHAIN: fdcc_status = 6;
/// A joint on the chain is of a type the engine does not support (floating, planar).
pub const FDCC_ERR_UNSUPPORTED_JOINT: fdcc_status = 7;
/// A parameter is out of range; the message names the field.
pub const FDCC_ERR_INVALID_PARAM: fdcc_status = 8;
/// The period is not finite and positive, or exceeds `max_period`.
pub const FDCC_ERR_INVALID_PERIOD: fdcc_status = 9;
/// The dynamics produced a non-finite result; the state was rolled back.
pub const FDCC_ERR_NUMERICAL: fdcc_status = 10;
/// A panic was caught inside the library; a controller is poisoned by it.
pub const FDCC_ERR_PANIC: fdcc_status = 11;
/// The controller is poisoned by an earlier panic until `fdcc_controller_reset`.
pub const FDCC_ERR_POISONED: fdcc_status = 12;
/// A string argument is not valid UTF-8.
pub const FDCC_ERR_UTF8: fdcc_status = 13;
/// An index is out of range.
pub const FDCC_ERR_INDEX: fdcc_status = 14;
/// A joint state that cannot be true: a measured (or reset) joint position
/// outside the joint's position limits by more than `joint_limit_tolerance`,
/// or a state given to `fdcc_controller_set_state` that the joint limits do
/// not allow. The message names the joint, its value and its limits; the
/// last command holds.
pub const FDCC_ERR_MEASUREMENT: fdcc_status = 15;
/// There is no command yet: the controller was neither reset nor set to a
/// state, and no update was accepted (the first one was rejected). Send
/// nothing; the robot should hold where it is.
pub const FDCC_ERR_NO_COMMAND: fdcc_status = 16;
/// A parameter path that is not in the parameter table (or, for
/// `fdcc_params_set`/`get`, has no field in `fdcc_params`).
pub const FDCC_ERR_UNKNOWN_PARAM: fdcc_status = 17;
/// `fdcc_identify_tool`: too few orientations (3 at least), orientations
/// too alike to tell the tool from the sensor's offsets, or a fit that
/// cannot be true (a negative mass).
pub const FDCC_ERR_POSES: fdcc_status = 18;

// The codes are literals for cbindgen's header; each is the binding
// contract's (`engine::binding::Status`), checked here at compile time.
const _: () = {
    let codes = [
        (FDCC_OK, Status::Ok),
        (FDCC_ERR_NULL, Status::Null),
        (FDCC_ERR_SIZE, Status::Size),
        (FDCC_ERR_NON_FINITE, Status::NonFinite),
        (FDCC_ERR_URDF, Status::Urdf),
        (FDCC_ERR_UNKNOWN_LINK, Status::UnknownLink),
        (FDCC_ERR_CHAIN, Status::Chain),
        (FDCC_ERR_UNSUPPORTED_JOINT, Status::UnsupportedJoint),
        (FDCC_ERR_INVALID_PARAM, Status::InvalidParam),
        (FDCC_ERR_INVALID_PERIOD, Status::InvalidPeriod),
        (FDCC_ERR_NUMERICAL, Status::Numerical),
        (FDCC_ERR_PANIC, Status::Panic),
        (FDCC_ERR_POISONED, Status::Poisoned),
        (FDCC_ERR_UTF8, Status::Utf8),
        (FDCC_ERR_INDEX, Status::Index),
        (FDCC_ERR_MEASUREMENT, Status::Measurement),
        (FDCC_ERR_NO_COMMAND, Status::NoCommand),
        (FDCC_ERR_UNKNOWN_PARAM, Status::UnknownParam),
        (FDCC_ERR_POSES, Status::Poses),
    ];
    assert!(
        codes.len() == Status::ALL.len(),
        "a status without its constant"
    );
    let mut i = 0;
    while i < codes.len() {
        assert!(
            codes[i].0 == codes[i].1.code(),
            "a constant that is not the contract's code"
        );
        i += 1;
    }
};

/// The last error of this thread, without any heap data.
#[derive(Clone, Copy, Debug)]
pub(crate) enum Failure {
    Null(&'static str),
    NotUtf8(&'static str),
    Engine(RtEngine),
    Panic(&'static str),
    /// A panic inside a controller call, which poisoned it.
    PanicPoisoned(&'static str),
    Poisoned,
    Static(&'static str),
    /// The text is in `TEXT` (errors of non-real-time calls only).
    Text,
}

/// The engine errors that can occur on the real-time path (no strings).
#[derive(Clone, Copy, Debug)]
pub(crate) enum RtEngine {
    Dimension {
        what: &'static str,
        expected: usize,
        got: usize,
    },
    NonFinite(&'static str),
    InvalidParameter {
        field: &'static str,
        index: Option<usize>,
        reason: &'static str,
    },
    InvalidPeriod {
        period: f64,
        reason: &'static str,
    },
    Numerical(&'static str),
    JointOutOfLimits(engine::PositionFault),
    JointVelocity(engine::VelocityFault),
    UnknownParameter,
}

impl RtEngine {
    /// The engine error it records (for its message).
    fn to_engine(self) -> engine::Error {
        use engine::Error as E;
        match self {
            Self::Dimension {
                what,
                expected,
                got,
            } => E::Dimension {
                what,
                expected,
                got,
            },
            Self::NonFinite(what) => E::NonFinite { what },
            Self::InvalidParameter {
                field,
                index,
                reason,
            } => E::InvalidParameter {
                field,
                index,
                reason,
            },
            Self::InvalidPeriod { period, reason } => E::InvalidPeriod { period, reason },
            Self::Numerical(what) => E::Numerical(what),
            Self::JointOutOfLimits(fault) => E::JointOutOfLimits(fault),
            Self::JointVelocity(fault) => E::JointVelocity(fault),
            Self::UnknownParameter => E::UnknownParameter,
        }
    }
}

thread_local! {
    static LAST: Cell<Option<(fdcc_status, Failure)>> = const { Cell::new(None) };
    static TEXT: RefCell<Option<CString>> = const { RefCell::new(None) };
    static PARAMETER: Cell<Option<&'static CStr>> = const { Cell::new(None) };
    /// The link the last failure named (non-real-time failures only), and
    /// whether the last failure is that one: the real-time path only clears
    /// the flag, never frees the string.
    static LINK: RefCell<Option<CString>> = const { RefCell::new(None) };
    static LINK_VALID: Cell<bool> = const { Cell::new(false) };
}

/// Records `failure` as this thread's last error and returns `status`; a
/// rejected parameter is also recorded by its path in the parameter table.
pub(crate) fn fail(status: fdcc_status, failure: Failure) -> fdcc_status {
    let parameter = match failure {
        Failure::Engine(RtEngine::InvalidParameter { field, index, .. }) => {
            engine::params::table::of_field(field, index).map(|r| r.c_path)
        }
        _ => None,
    };
    PARAMETER.with(|p| p.set(parameter));
    LINK_VALID.with(|v| v.set(false));
    LAST.with(|l| l.set(Some((status, failure))));
    status
}

/// Records an engine error with its status (the binding contract's,
/// `engine::binding::Status::of`).
pub(crate) fn fail_engine(e: engine::Error) -> fdcc_status {
    use engine::Error as E;
    let status = Status::of(&e).code();
    let rt = match e {
        E::Dimension {
            what,
            expected,
            got,
        } => Some(RtEngine::Dimension {
            what,
            expected,
            got,
        }),
        E::NonFinite { what } => Some(RtEngine::NonFinite(what)),
        E::InvalidParameter {
            field,
            index,
            reason,
        } => Some(RtEngine::InvalidParameter {
            field,
            index,
            reason,
        }),
        E::InvalidPeriod { period, reason } => Some(RtEngine::InvalidPeriod { period, reason }),
        E::Numerical(what) => Some(RtEngine::Numerical(what)),
        E::JointOutOfLimits(fault) => Some(RtEngine::JointOutOfLimits(fault)),
        E::JointVelocity(fault) => Some(RtEngine::JointVelocity(fault)),
        E::UnknownParameter => Some(RtEngine::UnknownParameter),
        _ => None,
    };
    if let Some(rt) = rt {
        return fail(status, Failure::Engine(rt));
    }
    // Only non-real-time calls (URDF import, controller creation) get here.
    set_text(&e.to_string());
    let status = fail(status, Failure::Text);
    if let E::UnknownLink { name, .. } | E::LinkNotOnChain { name, .. } = &e {
        let c = CString::new(name.replace('\0', " ")).unwrap_or_default();
        LINK.with(|l| *l.borrow_mut() = Some(c));
        LINK_VALID.with(|v| v.set(true));
    }
    status
}

fn set_text(text: &str) {
    let c = CString::new(text.replace('\0', " ")).unwrap_or_default();
    TEXT.with(|t| *t.borrow_mut() = Some(c));
}

fn describe(failure: Failure) -> String {
    match failure {
        Failure::Null(arg) => format!("argument `{arg}` is NULL"),
        Failure::NotUtf8(arg) => format!("argument `{arg}` is not valid UTF-8"),
        Failure::Engine(rt) => rt.to_engine().to_string(),
        Failure::Panic(function) => {
            format!("panic inside {function} (a bug in libfdcc; please report it)")
        }
        Failure::PanicPoisoned(function) => {
            format!(
                "panic inside {function}; the controller is poisoned until fdcc_controller_reset"
            )
        }
        Failure::Poisoned => {
            "the controller is poisoned by an earlier panic; call fdcc_controller_reset".to_owned()
        }
        Failure::Static(text) => text.to_owned(),
        Failure::Text => String::new(),
    }
}

/// The message of the last failed call on the calling thread, as a
/// NUL-terminated UTF-8 string owned by the library, valid until the next
/// fdcc call on this thread (copy it to keep it). "no error" if nothing
/// failed yet. Never NULL.
///
/// Not real-time safe (formats the message).
#[unsafe(no_mangle)]
pub extern "C" fn fdcc_last_error() -> *const c_char {
    let last = LAST.with(Cell::get);
    match last {
        None => c"no error".as_ptr(),
        Some((_, Failure::Text)) => {
            TEXT.with(|t| t.borrow().as_ref().map_or(c"".as_ptr(), |c| c.as_ptr()))
        }
        Some((_, failure)) => {
            set_text(&describe(failure));
            TEXT.with(|t| t.borrow().as_ref().map_or(c"".as_ptr(), |c| c.as_ptr()))
        }
    }
}

/// The status of the last failed call on the calling thread (`FDCC_OK` if
/// none failed yet). Real-time safe.
#[unsafe(no_mangle)]
pub extern "C" fn fdcc_last_status() -> fdcc_status {
    LAST.with(Cell::get).map_or(FDCC_OK, |(s, _)| s)
}

/// The parameter the last failed call on the calling thread rejected, as
/// its path in the parameter table ("stiffness/trans_y"), or NULL if that
/// failure named no parameter of the table. The string is static. Real-time
/// safe.
#[unsafe(no_mangle)]
pub extern "C" fn fdcc_last_error_parameter() -> *const c_char {
    PARAMETER
        .with(Cell::get)
        .map_or(std::ptr::null(), CStr::as_ptr)
}

/// The link the last failed call on the calling thread named (an unknown
/// link, or one not on the chain), or NULL if that failure named none.
/// Valid until the next fdcc call on this thread. Real-time safe.
#[unsafe(no_mangle)]
pub extern "C" fn fdcc_last_error_link() -> *const c_char {
    if !LINK_VALID.with(Cell::get) {
        return std::ptr::null();
    }
    LINK.with(|l| l.borrow().as_ref().map_or(std::ptr::null(), |c| c.as_ptr()))
}
