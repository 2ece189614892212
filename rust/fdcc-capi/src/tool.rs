//! Tool identification (docs/tool-identification.md): the tool's mass and
//! centre of mass and the sensor's offsets from readings at rest.

use crate::status::{FDCC_ERR_POSES, FDCC_OK, Failure, fail, fail_engine, fdcc_status};
use crate::{ffi_guard, input, non_null};

/// What `fdcc_identify_tool` found.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct fdcc_tool_estimate {
    /// kg: `tool/mass`.
    pub mass: f64,
    /// m, the centre of mass in the sensor frame: `tool/com_*`.
    pub com: [f64; 3],
    /// N, the sensor's force offset.
    pub force_bias: [f64; 3],
    /// N m, the sensor's torque offset.
    pub torque_bias: [f64; 3],
    /// N, RMS over the readings of the force residual's norm.
    pub residual_force: f64,
    /// N m, RMS over the readings of the torque residual's norm.
    pub residual_torque: f64,
    /// Of the orientations (2 to 10 for tilts of tens of degrees; large =
    /// too alike; refused above 30).
    pub condition: f64,
}

/// Fits the tool's mass and centre of mass and the sensor's offsets to `n`
/// readings taken at rest: `sensor_orientations` (`n` x 4, `x y z w`, the
/// sensor frame in the base), `wrenches` (`n` x 6, the readings in the
/// sensor frame, untared, as the environment pushes the tool) and
/// `gravity` (base frame, m/s^2). The model is the one the controller
/// compensates: reading = weight `m R^T g` and its moment about the
/// sensor's origin, plus offsets. `FDCC_ERR_POSES` for fewer than 3
/// orientations, orientations too alike (condition above 30; turning
/// the sensor about the vertical changes nothing it weighs) or a negative
/// mass (gravity's sign mistaken); `FDCC_ERR_NON_FINITE` for NaN, infinity
/// or a quaternion that is not a rotation; `FDCC_ERR_INVALID_PARAM` for a
/// zero gravity; `FDCC_ERR_NULL` for a NULL `gravity` or `estimate_out`
/// (the two arrays may be NULL when `n` is 0). Allocates: not real-time
/// safe.
///
/// # Safety
/// `sensor_orientations` readable for `4 n` values, `wrenches` for `6 n`,
/// `gravity` for 3; `estimate_out` writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fdcc_identify_tool(
    sensor_orientations: *const f64,
    wrenches: *const f64,
    n: usize,
    gravity: *const f64,
    estimate_out: *mut fdcc_tool_estimate,
) -> fdcc_status {
    non_null!(gravity, estimate_out);
    if n == 0 {
        return fail(
            FDCC_ERR_POSES,
            Failure::Static("tool identification: no orientations given; at least 3 are needed"),
        );
    }
    non_null!(sensor_orientations, wrenches);
    ffi_guard!("fdcc_identify_tool", {
        let (Some(nq), Some(nw)) = (n.checked_mul(4), n.checked_mul(6)) else {
            return fail(
                FDCC_ERR_POSES,
                Failure::Static("tool identification: n is impossibly large"),
            );
        };
        // SAFETY: the caller's contract, NULL checked above.
        let (q, w, g) = unsafe {
            (
                input(sensor_orientations, nq),
                input(wrenches, nw),
                input(gravity, 3),
            )
        };
        let q: Vec<[f64; 4]> = q
            .chunks_exact(4)
            .map(|c| [c[0], c[1], c[2], c[3]])
            .collect();
        let w: Vec<[f64; 6]> = w
            .chunks_exact(6)
            .map(|c| [c[0], c[1], c[2], c[3], c[4], c[5]])
            .collect();
        match engine::identify_tool(&q, &w, [g[0], g[1], g[2]]) {
            Ok(e) => {
                let out = fdcc_tool_estimate {
                    mass: e.mass,
                    com: e.com,
                    force_bias: e.force_bias,
                    torque_bias: e.torque_bias,
                    residual_force: e.residual_force,
                    residual_torque: e.residual_torque,
                    condition: e.condition,
                };
                // SAFETY: NULL checked above; the caller's contract.
                unsafe { estimate_out.write(out) };
                FDCC_OK
            }
            Err(e) => fail_engine(e),
        }
    })
}
