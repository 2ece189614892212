//! The sensor's side of a controller: the tare, the word on a lost sensor
//! and the hold it starts, and what the contact stabilizer does.

use crate::controller::{fdcc_controller, with_controller};
use crate::status::{FDCC_OK, fdcc_status};
use crate::types::flag;
use crate::{non_null, output};
use engine::binding::Call;

/// Stores the last sensor reading (tool weight removed) as the bias to
/// subtract from now on. Real-time safe.
///
/// # Safety
/// `ctrl` live.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fdcc_controller_tare(ctrl: *mut fdcc_controller) -> fdcc_status {
    // SAFETY: forwarded contract.
    unsafe {
        with_controller(ctrl, "fdcc_controller_tare", Call::Change, |c| {
            c.inner.tare();
            FDCC_OK
        })
    }
}

/// The application's word on its force-torque sensor: `valid` 0 once its
/// readings can no longer be trusted (silent, NaN, frozen), 1 once they
/// can again. A loss starts a hold: the sensor and target wrenches stop
/// acting (they and the spring's pull at the loss fade out together over
/// `sensor_loss/fade_time`, so a steady press stays as it was), the target
/// pose becomes where the virtual model comes to rest, a target twist
/// stops; every command still obeys the no-jump rule. While invalid, the
/// wrench given to `fdcc_controller_update` is not used (a NaN is no
/// error). The hold ends at the first target (pose, wrench or twist) set
/// while the sensor is valid again. `FDCC_ERR_INVALID_PARAM` for a `valid`
/// other than 0 or 1. Real-time safe.
///
/// # Safety
/// `ctrl` live.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fdcc_controller_set_sensor_valid(
    ctrl: *mut fdcc_controller,
    valid: i32,
) -> fdcc_status {
    // SAFETY: forwarded contract.
    unsafe {
        with_controller(
            ctrl,
            "fdcc_controller_set_sensor_valid",
            Call::Change,
            |c| match flag("valid", valid) {
                Ok(v) => {
                    c.inner.set_sensor_valid(v);
                    FDCC_OK
                }
                Err(status) => status,
            },
        )
    }
}

/// `muted` 1: the sensor's wrench stops acting (stage 3 sees zero, as for
/// a motion controller), though the readings given to
/// `fdcc_controller_update` are still taken (a tare takes the real one);
/// 0: it acts again. For an application that measures with the sensor while
/// it moves the tool (tool identification). `FDCC_ERR_INVALID_PARAM` for
/// another value. Real-time safe.
///
/// # Safety
/// `ctrl` live.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fdcc_controller_set_sensor_muted(
    ctrl: *mut fdcc_controller,
    muted: i32,
) -> fdcc_status {
    // SAFETY: forwarded contract.
    unsafe {
        with_controller(
            ctrl,
            "fdcc_controller_set_sensor_muted",
            Call::Change,
            |c| match flag("muted", muted) {
                Ok(v) => {
                    c.inner.set_sensor_muted(v);
                    FDCC_OK
                }
                Err(status) => status,
            },
        )
    }
}

/// Whether the controller holds because of a lost sensor (`*holding_out`
/// 1, else 0; see `fdcc_controller_set_sensor_valid`). Real-time safe.
///
/// # Safety
/// `ctrl` live; `holding_out` writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fdcc_controller_holding(
    ctrl: *const fdcc_controller,
    holding_out: *mut i32,
) -> fdcc_status {
    non_null!(holding_out);
    // SAFETY: forwarded contract; a read does not change the controller.
    unsafe {
        with_controller(
            ctrl.cast_mut(),
            "fdcc_controller_holding",
            Call::Read,
            |c| {
                // SAFETY: checked non-NULL; writable by contract.
                *holding_out = i32::from(c.inner.holding());
                FDCC_OK
            },
        )
    }
}

/// What the contact stabilizer does (parameters `stabilizer/...`): the
/// factor on each axis' damping, compliance axes, linear first (1.0 =
/// untouched), and its oscillation index, the loop gain of the contact
/// nearest the edge of stability against that edge (1: where a press
/// starts to ring without the stabilizer; 0: no contact). Either output
/// may be NULL. Real-time safe.
///
/// # Safety
/// `ctrl` live; `damping_scale_out` NULL or 6 writable doubles;
/// `oscillation_index_out` NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fdcc_controller_stabilizer(
    ctrl: *mut fdcc_controller,
    damping_scale_out: *mut f64,
    oscillation_index_out: *mut f64,
) -> fdcc_status {
    // SAFETY: forwarded contract.
    unsafe {
        with_controller(ctrl, "fdcc_controller_stabilizer", Call::Read, |c| {
            let s = c.inner.stabilizer();
            if !damping_scale_out.is_null() {
                output(&s.damping_scale, damping_scale_out);
            }
            if !oscillation_index_out.is_null() {
                *oscillation_index_out = s.oscillation_index;
            }
            FDCC_OK
        })
    }
}
