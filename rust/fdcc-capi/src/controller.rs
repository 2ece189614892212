//! `fdcc_controller`: the FDCC controller behind the C ABI, with panic
//! poisoning.

use std::ffi::c_char;
use std::panic::catch_unwind;

use engine::binding::{Call, Poison, Refused};

use crate::model::{fdcc_model, text};
use crate::status::{
    FDCC_ERR_NO_COMMAND, FDCC_ERR_PANIC, FDCC_ERR_POISONED, FDCC_OK, Failure, fail, fail_engine,
    fdcc_status,
};
use crate::types::{fdcc_params, fdcc_pose, fdcc_state, fdcc_wrench};
use crate::{expect_len, ffi_guard, input, non_null, output};

/// A compliance controller for one chain (opaque). Use one controller from
/// one thread at a time; different controllers are independent.
pub struct fdcc_controller {
    pub(crate) inner: engine::Controller,
    /// Set by a panic inside a call on this controller; cleared by a reset
    /// that succeeds (the binding contract's policy).
    poison: Poison,
    /// Test hook: the next update panics inside the library.
    panic_next_update: bool,
}

/// Runs `f` on a live controller as the binding contract's `call`: refused
/// on a poisoned controller unless a read or a reset, a panic inside
/// caught (it poisons).
///
/// # Safety
/// `ctrl` must be NULL or a live controller.
pub(crate) unsafe fn with_controller(
    ctrl: *mut fdcc_controller,
    function: &'static str,
    call: Call,
    f: impl FnOnce(&mut fdcc_controller) -> fdcc_status,
) -> fdcc_status {
    if ctrl.is_null() {
        return fail(crate::status::FDCC_ERR_NULL, Failure::Null("ctrl"));
    }
    // SAFETY: checked non-NULL; live by contract.
    let c = unsafe { &mut *ctrl };
    // (A copy: `f` borrows the whole controller; nothing in it touches the
    // poison.)
    let mut poison = c.poison;
    let result = poison.run(call, || f(&mut *c), |s| *s == FDCC_OK);
    c.poison = poison;
    match result {
        Ok(status) => status,
        Err(Refused::Poisoned) => fail(FDCC_ERR_POISONED, Failure::Poisoned),
        Err(Refused::Panicked) => fail(FDCC_ERR_PANIC, Failure::PanicPoisoned(function)),
    }
}

/// The default parameters: the configuration of the paper's experiments
/// (m = 1 kg, I = 0.04 kg m^2, c = 500 N/m / 30 N m/rad, k = 310 N s/m /
/// 75 N m s/rad, internal rate 1 kHz). Real-time safe.
#[unsafe(no_mangle)]
pub extern "C" fn fdcc_params_default() -> fdcc_params {
    fdcc_params::from(&engine::Params::default())
}

/// Makes `params` a force controller's (the ROS `CartesianForceController`,
/// FZI's): no spring, stiffness 0 on every axis, so the target pose pulls at
/// nothing and only the wrenches move the tool; the rest is kept. What a
/// framework's force controller asks of the engine, decided here once.
/// Invalid parameters are `FDCC_ERR_INVALID_PARAM` (unchanged), as
/// `fdcc_params_validate` says. Real-time safe.
///
/// # Safety
/// `params` readable and writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fdcc_params_force_control(params: *mut fdcc_params) -> fdcc_status {
    ffi_guard!("fdcc_params_force_control", {
        non_null!(params);
        // SAFETY: checked non-NULL; readable and writable by contract.
        // Through the engine's own Params, whose choice it is; invalid
        // parameters are refused as fdcc_params_validate refuses them.
        match unsafe { *params }.to_engine() {
            Ok(p) => {
                // SAFETY: as above.
                unsafe { *params = fdcc_params::from(&p.force_control()) };
                FDCC_OK
            }
            Err(s) => s,
        }
    })
}

/// Checks parameters without a controller: `FDCC_OK`, or
/// `FDCC_ERR_INVALID_PARAM` with a message naming the first bad field (the
/// same check `fdcc_controller_new` and `fdcc_controller_set_params` make).
/// Lets a caller validate a configuration before handing it to a real-time
/// thread. Real-time safe.
///
/// # Safety
/// `params` readable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fdcc_params_validate(params: *const fdcc_params) -> fdcc_status {
    ffi_guard!("fdcc_params_validate", {
        non_null!(params);
        // SAFETY: checked non-NULL; readable by contract.
        match unsafe { *params }.to_engine() {
            Ok(_) => FDCC_OK,
            Err(s) => s,
        }
    })
}

/// Creates a controller on a copy of `model` with its compliance point at
/// the origin of `compliance_link` and its force-torque sensor at
/// `sensor_link` (both links on the model's chain). The virtual state is
/// set by `fdcc_controller_reset`, or by the first update from the measured
/// joints. Free it with `fdcc_controller_free`. Not real-time safe.
///
/// # Safety
/// `model` live; strings NUL-terminated; `params` readable; `ctrl_out` writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fdcc_controller_new(
    model: *const fdcc_model,
    compliance_link: *const c_char,
    sensor_link: *const c_char,
    params: *const fdcc_params,
    ctrl_out: *mut *mut fdcc_controller,
) -> fdcc_status {
    ffi_guard!("fdcc_controller_new", {
        non_null!(model, compliance_link, sensor_link, params, ctrl_out);
        // SAFETY: checked non-NULL; strings NUL-terminated by contract.
        let (compliance, sensor) = unsafe {
            (
                text(compliance_link, "compliance_link"),
                text(sensor_link, "sensor_link"),
            )
        };
        let (compliance, sensor) = match (compliance, sensor) {
            (Ok(c), Ok(s)) => (c, s),
            (Err(s), _) | (_, Err(s)) => return s,
        };
        // SAFETY: checked non-NULL.
        let p = match unsafe { (*params).to_engine() } {
            Ok(p) => p,
            Err(s) => return s,
        };
        // SAFETY: checked non-NULL.
        let model = unsafe { &(*model).model };
        match engine::Controller::new(model, compliance, sensor, &p) {
            Ok(inner) => {
                let boxed = Box::new(fdcc_controller {
                    inner,
                    poison: Poison::default(),
                    panic_next_update: false,
                });
                // SAFETY: checked non-NULL.
                unsafe { *ctrl_out = Box::into_raw(boxed) };
                FDCC_OK
            }
            Err(e) => fail_engine(e),
        }
    })
}

/// Frees a controller; NULL is a no-op. Not real-time safe.
///
/// # Safety
/// `ctrl` must be NULL or a live controller, not used afterwards.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fdcc_controller_free(ctrl: *mut fdcc_controller) {
    if !ctrl.is_null() {
        // SAFETY: made by Box::into_raw in fdcc_controller_new.
        let _ = catch_unwind(|| drop(unsafe { Box::from_raw(ctrl) }));
    }
}

/// Number of joints the controller commands. Real-time safe.
///
/// # Safety
/// `ctrl` live; `dof_out` writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fdcc_controller_dof(
    ctrl: *mut fdcc_controller,
    dof_out: *mut usize,
) -> fdcc_status {
    non_null!(dof_out);
    // SAFETY: forwarded contract.
    unsafe {
        with_controller(ctrl, "fdcc_controller_dof", Call::Read, |c| {
            *dof_out = c.inner.model().dof();
            FDCC_OK
        })
    }
}

/// Sets the virtual state to the joint positions `q` (length n) at rest,
/// the target pose to the pose there and the target wrench to zero, so the
/// arm holds still; keeps the sensor bias. Clears a poisoned controller
/// once it succeeds (a reset that fails leaves it poisoned).
/// A joint further outside its position limits than `joint_limit_tolerance`
/// is `FDCC_ERR_MEASUREMENT`; one within it starts where it is and is never
/// commanded further out. Real-time safe.
///
/// # Safety
/// `ctrl` live; `q` n readable doubles.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fdcc_controller_reset(
    ctrl: *mut fdcc_controller,
    q: *const f64,
    n: usize,
) -> fdcc_status {
    non_null!(q);
    // SAFETY: forwarded contract.
    unsafe {
        with_controller(ctrl, "fdcc_controller_reset", Call::Reset, |c| {
            expect_len!("n", n, c.inner.model().dof());
            // (The contract clears the poison once this returns FDCC_OK.)
            c.inner
                .reset(input(q, n))
                .map_or_else(fail_engine, |()| FDCC_OK)
        })
    }
}

/// Sets the virtual joint positions `q` and velocities `qd` (n each)
/// directly, e.g. to warm start, keeping the targets; the wrench filters
/// restart. The state must be one the joint limits allow, else
/// `FDCC_ERR_MEASUREMENT`: positions within `joint_limit_tolerance` of the
/// position limits, velocities within the velocity limits and slow enough
/// to stop at a position limit within the acceleration limit (and none
/// further outwards outside a limit). Real-time safe.
///
/// # Safety
/// `ctrl` live; `q`, `qd` n readable doubles.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fdcc_controller_set_state(
    ctrl: *mut fdcc_controller,
    q: *const f64,
    qd: *const f64,
    n: usize,
) -> fdcc_status {
    non_null!(q, qd);
    // SAFETY: forwarded contract.
    unsafe {
        with_controller(ctrl, "fdcc_controller_set_state", Call::Change, |c| {
            expect_len!("n", n, c.inner.model().dof());
            c.inner
                .set_virtual_state(input(q, n), input(qd, n))
                .map_or_else(fail_engine, |()| FDCC_OK)
        })
    }
}

/// Sets the rest posture of the null-space posture spring
/// (`nullspace_stiffness`) to `q_rest` (n joint positions, within the
/// position limits, else `FDCC_ERR_MEASUREMENT`), kept through resets and
/// re-syncs. `q_rest` NULL with `n` 0 returns to the default: the posture of
/// the last reset or re-sync (from now on, the current virtual posture, so
/// nothing moves). Real-time safe.
///
/// # Safety
/// `ctrl` live; `q_rest` NULL or n readable doubles.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fdcc_controller_set_posture(
    ctrl: *mut fdcc_controller,
    q_rest: *const f64,
    n: usize,
) -> fdcc_status {
    if q_rest.is_null() && n == 0 {
        // SAFETY: forwarded contract.
        return unsafe {
            with_controller(ctrl, "fdcc_controller_set_posture", Call::Change, |c| {
                c.inner
                    .set_posture(None)
                    .map_or_else(fail_engine, |()| FDCC_OK)
            })
        };
    }
    non_null!(q_rest);
    // SAFETY: forwarded contract.
    unsafe {
        with_controller(ctrl, "fdcc_controller_set_posture", Call::Change, |c| {
            expect_len!("n", n, c.inner.model().dof());
            c.inner
                .set_posture(Some(input(q_rest, n)))
                .map_or_else(fail_engine, |()| FDCC_OK)
        })
    }
}

/// Replaces the parameters; only the dynamics change, the command does not
/// jump. Invalid parameters are rejected (the message names the field) and
/// the old ones kept. Real-time safe.
///
/// # Safety
/// `ctrl` live; `params` readable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fdcc_controller_set_params(
    ctrl: *mut fdcc_controller,
    params: *const fdcc_params,
) -> fdcc_status {
    non_null!(params);
    // SAFETY: forwarded contract.
    unsafe {
        with_controller(
            ctrl,
            "fdcc_controller_set_params",
            Call::Change,
            |c| match (*params).to_engine_over(c.inner.params()) {
                Ok(p) => c
                    .inner
                    .set_params(&p)
                    .map_or_else(fail_engine, |()| FDCC_OK),
                Err(s) => s,
            },
        )
    }
}

/// The current parameters. Real-time safe.
///
/// # Safety
/// `ctrl` live; `params_out` writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fdcc_controller_get_params(
    ctrl: *mut fdcc_controller,
    params_out: *mut fdcc_params,
) -> fdcc_status {
    non_null!(params_out);
    // SAFETY: forwarded contract.
    unsafe {
        with_controller(ctrl, "fdcc_controller_get_params", Call::Read, |c| {
            *params_out = fdcc_params::from(c.inner.params());
            FDCC_OK
        })
    }
}

/// Sets the target pose of the compliance frame in the base frame. The
/// quaternion (x, y, z, w) is normalised; one further than 1e-3 from unit
/// length is rejected. Real-time safe.
///
/// # Safety
/// `ctrl` live; `pose` readable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fdcc_controller_set_target_pose(
    ctrl: *mut fdcc_controller,
    pose: *const fdcc_pose,
) -> fdcc_status {
    non_null!(pose);
    // SAFETY: forwarded contract.
    unsafe {
        with_controller(
            ctrl,
            "fdcc_controller_set_target_pose",
            Call::Change,
            |c| match (*pose).to_transform() {
                Ok(t) => c
                    .inner
                    .set_target_pose(&t)
                    .map_or_else(fail_engine, |()| FDCC_OK),
                Err(s) => s,
            },
        )
    }
}

/// Sets the target wrench the end effector exerts on the environment, in the
/// compliance frame (`hand_frame_control` = 1, default) or the base frame.
/// Real-time safe.
///
/// # Safety
/// `ctrl` live; `wrench` readable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fdcc_controller_set_target_wrench(
    ctrl: *mut fdcc_controller,
    wrench: *const fdcc_wrench,
) -> fdcc_status {
    non_null!(wrench);
    // SAFETY: forwarded contract.
    unsafe {
        with_controller(
            ctrl,
            "fdcc_controller_set_target_wrench",
            Call::Change,
            |c| {
                c.inner
                    .set_target_wrench(&(*wrench).to_array())
                    .map_or_else(fail_engine, |()| FDCC_OK)
            },
        )
    }
}

/// Moves the target pose at `twist` `[vx, vy, vz, wx, wy, wz]` (m/s, rad/s),
/// in the base frame's axes (`in_compliance_frame` 0) or in the target's own
/// (1: a tool-frame jog), integrated in the internal steps. A dead-man: the
/// target moves for at most `twist_timeout` of the updates' time after this
/// call; call it every cycle to keep going, with zeros to stop at once.
/// NaN/Inf is `FDCC_ERR_NON_FINITE`; faster than 10 m/s or 10 rad/s, or a flag
/// other than 0 or 1, `FDCC_ERR_INVALID_PARAM`; the last good twist holds.
/// A reset or re-sync stops it. Real-time safe.
///
/// # Safety
/// `ctrl` live; `twist` 6 readable doubles.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fdcc_controller_set_target_twist(
    ctrl: *mut fdcc_controller,
    twist: *const f64,
    in_compliance_frame: i32,
) -> fdcc_status {
    non_null!(twist);
    // SAFETY: forwarded contract.
    unsafe {
        with_controller(
            ctrl,
            "fdcc_controller_set_target_twist",
            Call::Change,
            |c| {
                let in_compliance_frame =
                    match crate::types::flag("in_compliance_frame", in_compliance_frame) {
                        Ok(b) => b,
                        Err(status) => return status,
                    };
                let t: [f64; 6] = std::array::from_fn(|i| *twist.add(i));
                c.inner
                    .set_target_twist(&t, in_compliance_frame)
                    .map_or_else(fail_engine, |()| FDCC_OK)
            },
        )
    }
}

/// One control cycle. Inputs: the measured joint positions `q_measured`
/// (length n), the sensor wrench in the sensor frame (the wrench the
/// environment exerts on the end effector) and the time since the last
/// update `period_s` (s, in (0, max_period]). Outputs: the joint position
/// command `q_cmd_out` (n) and, unless NULL, the velocity command
/// `qd_cmd_out` (n). The outputs may be the same array as `q_measured`.
/// On any error nothing is written and the controller is unchanged: keep
/// sending the last command. Real-time safe.
///
/// The command never jumps: between two accepted updates each joint's
/// position command moves at most its velocity limit times the period, the
/// velocity command changes at most by the acceleration limit times the
/// period, a joint reaches a position limit at rest, and no command moves
/// further outside a position limit than it already was. The exception is
/// a re-sync (a measured joint further than `resync_tolerance` from the
/// virtual one, e.g. after a protective stop): that update's command is the
/// measured position itself, at rest. A measured joint further outside its
/// position limits than `joint_limit_tolerance` cannot be true:
/// `FDCC_ERR_MEASUREMENT`, and the message names the joint, its value and
/// its limits.
///
/// # Safety
/// `ctrl` live; arrays of n doubles; `sensor_wrench` readable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fdcc_controller_update(
    ctrl: *mut fdcc_controller,
    q_measured: *const f64,
    n: usize,
    sensor_wrench: *const fdcc_wrench,
    period_s: f64,
    q_cmd_out: *mut f64,
    qd_cmd_out: *mut f64,
) -> fdcc_status {
    non_null!(q_measured, sensor_wrench, q_cmd_out);
    // SAFETY: forwarded contract.
    unsafe {
        with_controller(ctrl, "fdcc_controller_update", Call::Change, |c| {
            expect_len!("n", n, c.inner.model().dof());
            if c.panic_next_update {
                c.panic_next_update = false;
                panic!("fdcc_testing_panic_next_update");
            }
            let result =
                c.inner
                    .update(input(q_measured, n), &(*sensor_wrench).to_array(), period_s);
            match result {
                Ok(()) => {
                    output(c.inner.q_command(), q_cmd_out);
                    if !qd_cmd_out.is_null() {
                        output(c.inner.qd_command(), qd_cmd_out);
                    }
                    FDCC_OK
                }
                Err(e) => fail_engine(e),
            }
        })
    }
}

/// The last good command (joint positions and, unless NULL, velocities;
/// n each). Works on a poisoned controller too: that is the command to keep
/// sending. `FDCC_ERR_NO_COMMAND` (outputs untouched) before the first
/// reset, set state or accepted update: then there is nothing to send.
/// Real-time safe.
///
/// # Safety
/// `ctrl` live; arrays of n doubles.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fdcc_controller_command(
    ctrl: *mut fdcc_controller,
    q_cmd_out: *mut f64,
    qd_cmd_out: *mut f64,
    n: usize,
) -> fdcc_status {
    non_null!(q_cmd_out);
    // SAFETY: forwarded contract.
    unsafe {
        with_controller(ctrl, "fdcc_controller_command", Call::Read, |c| {
            expect_len!("n", n, c.inner.model().dof());
            if !c.inner.has_command() {
                return fail(
                    FDCC_ERR_NO_COMMAND,
                    Failure::Static(
                        "no command yet: the controller was neither reset nor updated successfully",
                    ),
                );
            }
            output(c.inner.q_command(), q_cmd_out);
            if !qd_cmd_out.is_null() {
                output(c.inner.qd_command(), qd_cmd_out);
            }
            FDCC_OK
        })
    }
}

/// Whether the last accepted update re-synced (`*resynced_out` 1, else 0):
/// a measured joint was further than `resync_tolerance` from the virtual
/// one (a protective stop, a manual jog), so its command is the measured
/// position at rest. 0 after a reset or a set state; a rejected update
/// leaves it as it was. The engine's decision, for an adapter to report
/// without working it out again. Real-time safe.
///
/// # Safety
/// `ctrl` live; `resynced_out` writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fdcc_controller_resynced(
    ctrl: *mut fdcc_controller,
    resynced_out: *mut i32,
) -> fdcc_status {
    non_null!(resynced_out);
    // SAFETY: forwarded contract.
    unsafe {
        with_controller(ctrl, "fdcc_controller_resynced", Call::Read, |c| {
            // SAFETY: checked non-NULL; writable by contract.
            *resynced_out = i32::from(c.inner.resynced());
            FDCC_OK
        })
    }
}

/// The state after the last update: virtual pose, twist and net wrench of
/// the compliance frame (base frame). Real-time safe.
///
/// # Safety
/// `ctrl` live; `state_out` writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fdcc_controller_state(
    ctrl: *mut fdcc_controller,
    state_out: *mut fdcc_state,
) -> fdcc_status {
    non_null!(state_out);
    // SAFETY: forwarded contract.
    unsafe {
        with_controller(ctrl, "fdcc_controller_state", Call::Read, |c| {
            *state_out = fdcc_state::from_engine(&c.inner.state());
            FDCC_OK
        })
    }
}

/// Test hook for the poisoning contract: makes the next
/// `fdcc_controller_update` panic inside the library, which poisons the
/// controller. Never call it on a robot. Real-time safe.
///
/// # Safety
/// `ctrl` live.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fdcc_testing_panic_next_update(ctrl: *mut fdcc_controller) -> fdcc_status {
    // SAFETY: forwarded contract.
    unsafe {
        with_controller(ctrl, "fdcc_testing_panic_next_update", Call::Read, |c| {
            c.panic_next_update = true;
            FDCC_OK
        })
    }
}
