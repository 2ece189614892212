//! The keys a framework adapter reads itself (links, joints, topics, the
//! sensor's timing, the nodelet's cycle), as one schema with the parameter
//! table: each with its kind, unit, range, default, doc and scope. They are
//! read when the controller starts (none is live) and never reach the
//! engine.

use std::ffi::c_char;

use engine::params::adapter_keys::{self, AdapterKey, KeyDefault, KeyKind};

use crate::param_table::{FDCC_PARAM_FLAG, FDCC_PARAM_NUMBER};
use crate::status::{FDCC_ERR_INDEX, FDCC_OK, Failure, fail, fdcc_status};
use crate::{ffi_guard, non_null};

/// A text: a link, a topic, a handle.
pub const FDCC_PARAM_TEXT: i32 = 3;
/// A list, of numbers or texts (`fdcc_adapter_key::item_kind`).
pub const FDCC_PARAM_LIST: i32 = 4;
/// One word of a fixed set (`fdcc_adapter_key_choice_at`).
pub const FDCC_PARAM_CHOICE: i32 = 5;

/// Scope: the ros_control controllers read the key.
pub const FDCC_SCOPE_CONTROLLER: u32 = 1;
/// Scope: the nodelet reads it.
pub const FDCC_SCOPE_NODELET: u32 = 2;
/// Scope: read in motion mode (no sensor).
pub const FDCC_SCOPE_MOTION: u32 = 4;
/// Scope: read in compliance mode.
pub const FDCC_SCOPE_COMPLIANCE: u32 = 8;
/// Scope: read in force mode.
pub const FDCC_SCOPE_FORCE: u32 = 16;

// The header's literals are the engine's scopes.
const _: () = {
    use adapter_keys::scope;
    assert!(FDCC_SCOPE_CONTROLLER == scope::CONTROLLER);
    assert!(FDCC_SCOPE_NODELET == scope::NODELET);
    assert!(FDCC_SCOPE_MOTION == scope::MOTION);
    assert!(FDCC_SCOPE_COMPLIANCE == scope::COMPLIANCE);
    assert!(FDCC_SCOPE_FORCE == scope::FORCE);
};

/// One key an adapter reads itself. The strings are static, owned by the
/// library and valid for its lifetime.
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct fdcc_adapter_key {
    /// Path below the controller's namespace, e.g. "publish_rate".
    pub path: *const c_char,
    /// Unit of a number or a list's numbers; "" otherwise.
    pub unit: *const c_char,
    /// One line of documentation.
    pub doc: *const c_char,
    /// `FDCC_PARAM_NUMBER`, `_FLAG`, `_TEXT`, `_LIST` or `_CHOICE`.
    pub kind: i32,
    /// A list's elements: `FDCC_PARAM_NUMBER` or `FDCC_PARAM_TEXT`; else
    /// `kind`.
    pub item_kind: i32,
    /// Who reads it: at least one adapter bit (`FDCC_SCOPE_CONTROLLER`,
    /// `FDCC_SCOPE_NODELET`) and one mode bit (`FDCC_SCOPE_MOTION`,
    /// `_COMPLIANCE`, `_FORCE`).
    pub scope: u32,
    /// 1: it must be given.
    pub required: i32,
    /// The closed range of a number (of each of a list's numbers).
    pub min_value: f64,
    /// Its upper end.
    pub max_value: f64,
    /// 1: `min_value` itself is excluded (`> 0`).
    pub min_excluded: i32,
    /// The default of a number or a flag (0 or 1); NaN when it has none
    /// (required, a text, or derived from another key as the doc says).
    pub default_value: f64,
    /// The default of a text or a choice; NULL when it has none.
    pub default_text: *const c_char,
}

fn item_kind(k: &AdapterKey) -> (i32, i32) {
    match k.kind {
        KeyKind::Number => (FDCC_PARAM_NUMBER, FDCC_PARAM_NUMBER),
        KeyKind::Flag => (FDCC_PARAM_FLAG, FDCC_PARAM_FLAG),
        KeyKind::Text => (FDCC_PARAM_TEXT, FDCC_PARAM_TEXT),
        KeyKind::Choice => (FDCC_PARAM_CHOICE, FDCC_PARAM_CHOICE),
        KeyKind::TextList => (FDCC_PARAM_LIST, FDCC_PARAM_TEXT),
        KeyKind::NumberList => (FDCC_PARAM_LIST, FDCC_PARAM_NUMBER),
    }
}

/// The number of adapter keys. Real-time safe.
#[unsafe(no_mangle)]
pub extern "C" fn fdcc_adapter_key_count() -> usize {
    adapter_keys::count()
}

/// Key `index` (0 to `fdcc_adapter_key_count() - 1`). `FDCC_ERR_INDEX`
/// past the end. Real-time safe.
///
/// # Safety
/// `key_out` writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fdcc_adapter_key_at(
    index: usize,
    key_out: *mut fdcc_adapter_key,
) -> fdcc_status {
    non_null!(key_out);
    ffi_guard!("fdcc_adapter_key_at", {
        let Some(k) = adapter_keys::at(index) else {
            return fail(
                FDCC_ERR_INDEX,
                Failure::Static("adapter key index out of range (see fdcc_adapter_key_count)"),
            );
        };
        let (kind, item_kind) = item_kind(k);
        let default_value = match k.default {
            KeyDefault::Number(x) => x,
            KeyDefault::Flag(b) => f64::from(u8::from(b)),
            _ => f64::NAN,
        };
        let key = fdcc_adapter_key {
            path: k.c_path.as_ptr(),
            unit: k.c_unit.as_ptr(),
            doc: k.c_doc.as_ptr(),
            kind,
            item_kind,
            scope: k.scope,
            required: i32::from(k.default == KeyDefault::Required),
            min_value: k.min,
            max_value: k.max,
            min_excluded: i32::from(k.min_excluded),
            default_value,
            default_text: k.c_default_text.map_or(std::ptr::null(), |c| c.as_ptr()),
        };
        // SAFETY: checked non-NULL; writable by contract.
        unsafe { *key_out = key };
        FDCC_OK
    })
}

/// Word `k` of choice key `index`, or NULL past its last word (or for a
/// key that is no choice, or an index past the end). Real-time safe.
#[unsafe(no_mangle)]
pub extern "C" fn fdcc_adapter_key_choice_at(index: usize, k: usize) -> *const c_char {
    adapter_keys::at(index)
        .and_then(|key| key.c_choices.get(k))
        .map_or(std::ptr::null(), |c| c.as_ptr())
}

/// The known path nearest `name`, a name that is none (a typo, the C
/// struct's field name written in a YAML file, a group left out): a row's
/// path, alias or field, or an adapter key, by edit distance; NULL when
/// none is near enough to be what was meant (or `name` is NULL). For the
/// "did you mean" of a framework's reader. The string is static. Not
/// real-time safe.
///
/// # Safety
/// `name` NULL or NUL-terminated.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fdcc_param_nearest(name: *const c_char) -> *const c_char {
    if name.is_null() {
        return std::ptr::null();
    }
    // SAFETY: NUL-terminated by contract.
    let Ok(name) = unsafe { std::ffi::CStr::from_ptr(name) }.to_str() else {
        return std::ptr::null();
    };
    let found = std::panic::catch_unwind(|| engine::params::nearest(name))
        .ok()
        .flatten();
    found
        .and_then(|path| {
            engine::params::table::find(path)
                .map(|r| r.c_path)
                .or_else(|| adapter_keys::find(path).map(|k| k.c_path))
        })
        .map_or(std::ptr::null(), |c| c.as_ptr())
}
