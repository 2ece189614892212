//! The C ABI of fdcc: `libfdcc.so` / `libfdcc.a` with the header
//! `include/fdcc/fdcc.h` generated from this crate by cbindgen.
//!
//! Rules every function follows (docs/architecture.md, Layers):
//! - fallible calls return an `fdcc_status` and write their outputs only on
//!   success; `fdcc_last_error()` explains the last failure on the thread;
//! - every pointer is checked (`FDCC_ERR_NULL` names the argument);
//!   `*_free(NULL)` is a no-op;
//! - no panic crosses the boundary: it becomes `FDCC_ERR_PANIC`, and a
//!   controller it happened in is poisoned until `fdcc_controller_reset`;
//! - each function's documentation says whether it is real-time safe
//!   (no allocation, lock, blocking or string formatting).
//!
//! This is the only crate of the project with `unsafe` code; all of it is
//! dereferencing the caller's pointers after the checks above.

// C names (`fdcc_model`, `fdcc_pose`, ...) are the contract.
#![allow(non_camel_case_types)]

mod adapter_keys;
mod controller;
mod model;
mod param_table;
mod sensor;
mod status;
mod tool;
mod types;

use std::ffi::c_char;

pub use adapter_keys::*;
pub use controller::*;
pub use model::*;
pub use param_table::*;
pub use sensor::*;
pub use status::*;
pub use tool::*;
pub use types::*;

/// Version of the binary interface; changes whenever a signature, struct
/// layout or status code meaning changes. Compare `fdcc_abi_version()`.
/// 2: `fdcc_params` gained `joint_limit_tolerance` (appended), statuses
/// `FDCC_ERR_MEASUREMENT` and `FDCC_ERR_NO_COMMAND`.
/// 3: `fdcc_params` gained the posture spring, the Cartesian limits, the
/// twist dead-man and the tool offset (`nullspace_stiffness` to
/// `tcp_offset`, appended); `fdcc_controller_set_posture` and
/// `fdcc_controller_set_target_twist`.
/// Since 3, added without a struct change (a program that calls them needs
/// a library that has them): the parameter table (`fdcc_param_*`,
/// `fdcc_params_set`/`get`, `fdcc_controller_set_param`/`get_param`,
/// `fdcc_last_error_parameter`, `FDCC_ERR_UNKNOWN_PARAM`), the links of a
/// configuration (`fdcc_model_from_urdf_with_links`,
/// `fdcc_model_rigidly_attached`, `fdcc_last_error_link`), the adapter
/// keys (`fdcc_adapter_key_*`, `fdcc_param_nearest`), the sensor's loss
/// (`fdcc_controller_set_sensor_valid`, `fdcc_controller_holding`), tool
/// identification (`fdcc_identify_tool`, `FDCC_ERR_POSES`).
pub const FDCC_ABI_VERSION: u32 = 3;
/// The fastest linear speed `fdcc_controller_set_target_twist` accepts
/// (m/s); the engine's `fdcc::MAX_TARGET_SPEED` (a test checks it).
pub const FDCC_MAX_TARGET_SPEED: f64 = 10.0;
/// The fastest turn rate it accepts (rad/s); `fdcc::MAX_TARGET_TURN_RATE`.
pub const FDCC_MAX_TARGET_TURN_RATE: f64 = 10.0;
/// Crate major version (Cargo.toml; a test checks it).
pub const FDCC_VERSION_MAJOR: u32 = 0;
/// Crate minor version.
pub const FDCC_VERSION_MINOR: u32 = 1;
/// Crate patch version.
pub const FDCC_VERSION_PATCH: u32 = 0;
/// The version packed as `major << 16 | minor << 8 | patch`.
pub const FDCC_VERSION_NUMBER: u32 =
    (FDCC_VERSION_MAJOR << 16) | (FDCC_VERSION_MINOR << 8) | FDCC_VERSION_PATCH;

/// The ABI version of the loaded library (`FDCC_ABI_VERSION` it was built
/// with). Real-time safe.
#[unsafe(no_mangle)]
pub extern "C" fn fdcc_abi_version() -> u32 {
    FDCC_ABI_VERSION
}

/// The crate version of the loaded library as a static string, e.g. "0.1.0".
/// Real-time safe.
#[unsafe(no_mangle)]
pub extern "C" fn fdcc_version() -> *const c_char {
    concat!(env!("CARGO_PKG_VERSION"), "\0").as_ptr().cast()
}

/// Runs an exported function's body, turning a panic into `FDCC_ERR_PANIC`.
macro_rules! ffi_guard {
    ($function:literal, $body:block) => {
        match std::panic::catch_unwind(std::panic::AssertUnwindSafe(
            || -> $crate::status::fdcc_status { $body },
        )) {
            Ok(status) => status,
            Err(_) => $crate::status::fail(
                $crate::status::FDCC_ERR_PANIC,
                $crate::status::Failure::Panic($function),
            ),
        }
    };
}

/// Returns `FDCC_ERR_NULL` naming the argument if it is NULL.
macro_rules! non_null {
    ($($arg:ident),+) => {
        $(if $arg.is_null() {
            return $crate::status::fail($crate::status::FDCC_ERR_NULL, $crate::status::Failure::Null(stringify!($arg)));
        })+
    };
}

/// Returns `FDCC_ERR_SIZE` unless `n` is the expected joint count.
macro_rules! expect_len {
    ($what:literal, $n:expr, $expected:expr) => {
        if $n != $expected {
            return $crate::status::fail(
                $crate::status::FDCC_ERR_SIZE,
                $crate::status::Failure::Engine($crate::status::RtEngine::Dimension {
                    what: $what,
                    expected: $expected,
                    got: $n,
                }),
            );
        }
    };
}

pub(crate) use {expect_len, ffi_guard, non_null};

/// A caller's array of `n` values, after its NULL and length checks.
///
/// # Safety
/// `p` must be non-NULL and point to `n` readable `f64`.
pub(crate) unsafe fn input<'a>(p: *const f64, n: usize) -> &'a [f64] {
    // SAFETY: the caller's contract, checked for NULL before.
    unsafe { std::slice::from_raw_parts(p, n) }
}

/// Copies `src` to the caller's array; tolerates overlap with inputs.
///
/// # Safety
/// `dst` must be non-NULL and point to `src.len()` writable `f64`.
pub(crate) unsafe fn output(src: &[f64], dst: *mut f64) {
    // SAFETY: the caller's contract; `copy` allows the arrays to overlap.
    unsafe { std::ptr::copy(src.as_ptr(), dst, src.len()) }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_twist_limits_are_the_engines() {
        assert_eq!(FDCC_MAX_TARGET_SPEED, engine::MAX_TARGET_SPEED);
        assert_eq!(FDCC_MAX_TARGET_TURN_RATE, engine::MAX_TARGET_TURN_RATE);
    }

    #[test]
    fn version_constants_match_cargo_toml() {
        let parse = |s: &str| s.parse::<u32>().expect("numeric version");
        assert_eq!(FDCC_VERSION_MAJOR, parse(env!("CARGO_PKG_VERSION_MAJOR")));
        assert_eq!(FDCC_VERSION_MINOR, parse(env!("CARGO_PKG_VERSION_MINOR")));
        assert_eq!(FDCC_VERSION_PATCH, parse(env!("CARGO_PKG_VERSION_PATCH")));
        let (ma, mi, pa) = (FDCC_VERSION_MAJOR, FDCC_VERSION_MINOR, FDCC_VERSION_PATCH);
        assert_eq!(FDCC_VERSION_NUMBER >> 16, ma);
        assert_eq!((FDCC_VERSION_NUMBER >> 8) & 0xff, mi);
        assert_eq!(FDCC_VERSION_NUMBER & 0xff, pa);
        assert!(
            ma < 256 && mi < 256 && pa < 256,
            "each part must fit its byte"
        );
        // SAFETY: fdcc_version returns a static NUL-terminated string.
        let v = unsafe { std::ffi::CStr::from_ptr(fdcc_version()) };
        assert_eq!(v.to_str().expect("utf-8"), env!("CARGO_PKG_VERSION"));
    }
}
