//! The parameter table behind the C ABI: every parameter by its YAML/ROS
//! path (`stiffness/trans_x`), in `fdcc_params` or on a controller.
//! Parameters added after ABI 3 have no field in `fdcc_params`: they are
//! reached through `fdcc_controller_set_param` only.

use std::ffi::c_char;

use engine::ParamKind;
use engine::params::table;

use crate::controller::{fdcc_controller, with_controller};
use crate::model::text;
use crate::status::{
    FDCC_ERR_INDEX, FDCC_ERR_UNKNOWN_PARAM, FDCC_OK, Failure, fail, fail_engine, fdcc_status,
};
use crate::types::fdcc_params;
use crate::{ffi_guard, non_null};
use engine::binding::Call;

/// A number parameter (any value in its range).
pub const FDCC_PARAM_NUMBER: i32 = 0;
/// A flag: 0.0 (false) or 1.0 (true); a YAML or ROS boolean.
pub const FDCC_PARAM_FLAG: i32 = 1;
/// A whole number in its range.
pub const FDCC_PARAM_COUNT: i32 = 2;

/// One row of the parameter table. The strings are static, owned by the
/// library and valid for its lifetime.
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct fdcc_param_info {
    /// YAML/ROS path, e.g. "stiffness/trans_x".
    pub path: *const c_char,
    /// Unit, e.g. "N/m", "s"; "" for flags and factors.
    pub unit: *const c_char,
    /// One line of documentation.
    pub doc: *const c_char,
    /// The closed range every valid value lies in (`-inf`/`inf` for none;
    /// where a bound is excluded the doc says so).
    pub min_value: f64,
    /// Upper end of the range.
    pub max_value: f64,
    /// The default (as in `fdcc_params_default`).
    pub default_value: f64,
    /// 1: may change while the controller runs (`fdcc_controller_set_params`
    /// takes it, the ROS controllers serve it in rqt_reconfigure).
    pub live: i32,
}

/// The number of parameters in the table. Real-time safe.
#[unsafe(no_mangle)]
pub extern "C" fn fdcc_param_count() -> usize {
    table::count()
}

fn row(index: usize) -> Result<&'static engine::ParamInfo, fdcc_status> {
    table::at(index).ok_or_else(|| {
        fail(
            FDCC_ERR_INDEX,
            Failure::Static("parameter index out of range (see fdcc_param_count)"),
        )
    })
}

/// Row `index` (0 to `fdcc_param_count() - 1`) of the parameter table.
/// `FDCC_ERR_INDEX` past the end. Real-time safe.
///
/// # Safety
/// `info_out` writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fdcc_param_info_at(
    index: usize,
    info_out: *mut fdcc_param_info,
) -> fdcc_status {
    non_null!(info_out);
    ffi_guard!("fdcc_param_info_at", {
        let r = match row(index) {
            Ok(r) => r,
            Err(s) => return s,
        };
        let info = fdcc_param_info {
            path: r.c_path.as_ptr(),
            unit: r.c_unit.as_ptr(),
            doc: r.c_doc.as_ptr(),
            min_value: r.min,
            max_value: r.max,
            default_value: r.default_value(),
            live: i32::from(r.live),
        };
        // SAFETY: checked non-NULL; writable by contract.
        unsafe { *info_out = info };
        FDCC_OK
    })
}

/// The kind of row `index` (`FDCC_PARAM_NUMBER`, `FDCC_PARAM_FLAG` or
/// `FDCC_PARAM_COUNT`). Real-time safe.
///
/// # Safety
/// `kind_out` writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fdcc_param_kind_at(index: usize, kind_out: *mut i32) -> fdcc_status {
    non_null!(kind_out);
    let kind = match row(index) {
        Ok(r) => match r.kind {
            ParamKind::Number => FDCC_PARAM_NUMBER,
            ParamKind::Flag => FDCC_PARAM_FLAG,
            ParamKind::Count => FDCC_PARAM_COUNT,
        },
        Err(s) => return s,
    };
    // SAFETY: checked non-NULL; writable by contract.
    unsafe { *kind_out = kind };
    FDCC_OK
}

/// Alias `k` of row `index`: an older or alternative path of the same
/// parameter (e.g. "nullspace/damping" for "nullspace_damping"), or NULL
/// when it has no more (or `index` is past the end). Real-time safe.
#[unsafe(no_mangle)]
pub extern "C" fn fdcc_param_alias_at(index: usize, k: usize) -> *const c_char {
    table::at(index)
        .and_then(|r| r.c_aliases.get(k))
        .map_or(std::ptr::null(), |c| c.as_ptr())
}

/// The row of a C path, or the failure.
///
/// # Safety
/// `path` NUL-terminated.
unsafe fn find(path: *const c_char) -> Result<&'static engine::ParamInfo, fdcc_status> {
    // SAFETY: the caller's contract.
    let path = unsafe { text(path, "path") }?;
    table::find(path).ok_or_else(|| fail_engine(engine::Error::UnknownParameter))
}

/// Sets the parameter at `path` in `*params` after checking its kind and
/// range; the other fields are untouched (the whole set is validated where
/// it is used). `FDCC_ERR_UNKNOWN_PARAM` for a path that is not in the
/// table or has no field in `fdcc_params`. Real-time safe.
///
/// # Safety
/// `params` writable; `path` NUL-terminated.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fdcc_params_set(
    params: *mut fdcc_params,
    path: *const c_char,
    value: f64,
) -> fdcc_status {
    non_null!(params, path);
    ffi_guard!("fdcc_params_set", {
        // SAFETY: checked non-NULL; NUL-terminated by contract.
        let r = match unsafe { find(path) } {
            Ok(r) => r,
            Err(s) => return s,
        };
        let mut scratch = engine::Params::default();
        if let Err(e) = r.set(&mut scratch, value) {
            return fail_engine(e);
        }
        // SAFETY: checked non-NULL; writable by contract.
        let p = unsafe { &mut *params };
        match p.field(r.field, r.index) {
            Some(field) => {
                field.store(value);
                FDCC_OK
            }
            None => unknown_field(),
        }
    })
}

/// The value of the parameter at `path` in `*params` (flags as 0 or 1).
/// Real-time safe.
///
/// # Safety
/// `params` readable; `path` NUL-terminated; `value_out` writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fdcc_params_get(
    params: *const fdcc_params,
    path: *const c_char,
    value_out: *mut f64,
) -> fdcc_status {
    non_null!(params, path, value_out);
    ffi_guard!("fdcc_params_get", {
        // SAFETY: checked non-NULL; NUL-terminated by contract.
        let r = match unsafe { find(path) } {
            Ok(r) => r,
            Err(s) => return s,
        };
        // A copy: `field` reads through a mutable view.
        // SAFETY: checked non-NULL; readable by contract.
        let mut p = unsafe { *params };
        match p.field(r.field, r.index) {
            Some(field) => {
                // SAFETY: checked non-NULL; writable by contract.
                unsafe { *value_out = field.load() };
                FDCC_OK
            }
            None => unknown_field(),
        }
    })
}

fn unknown_field() -> fdcc_status {
    fail(
        FDCC_ERR_UNKNOWN_PARAM,
        Failure::Static(
            "this parameter has no field in fdcc_params (set it on the controller: fdcc_controller_set_param)",
        ),
    )
}

/// Sets one parameter of a running controller by its path, as
/// `fdcc_controller_set_params` with that one changed: a value outside the
/// row's range, or one that makes the set invalid, is rejected and the old
/// parameters kept (`fdcc_last_error_parameter` names it);
/// `FDCC_ERR_UNKNOWN_PARAM` for a path not in the table. Real-time safe.
///
/// # Safety
/// `ctrl` live; `path` NUL-terminated.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fdcc_controller_set_param(
    ctrl: *mut fdcc_controller,
    path: *const c_char,
    value: f64,
) -> fdcc_status {
    non_null!(path);
    // SAFETY: forwarded contract.
    unsafe {
        with_controller(
            ctrl,
            "fdcc_controller_set_param",
            Call::Change,
            |c| match text(path, "path") {
                Ok(path) => c
                    .inner
                    .set_param(path, value)
                    .map_or_else(fail_engine, |()| FDCC_OK),
                Err(s) => s,
            },
        )
    }
}

/// The value of a controller's parameter at `path` (flags as 0 or 1).
/// Real-time safe.
///
/// # Safety
/// `ctrl` live; `path` NUL-terminated; `value_out` writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fdcc_controller_get_param(
    ctrl: *mut fdcc_controller,
    path: *const c_char,
    value_out: *mut f64,
) -> fdcc_status {
    non_null!(path, value_out);
    // SAFETY: forwarded contract.
    unsafe {
        with_controller(
            ctrl,
            "fdcc_controller_get_param",
            Call::Read,
            |c| match text(path, "path").and_then(|p| c.inner.param(p).map_err(fail_engine)) {
                Ok(v) => {
                    *value_out = v;
                    FDCC_OK
                }
                Err(s) => s,
            },
        )
    }
}
