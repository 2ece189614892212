//! Plain C structs and their conversions to the engine's types.

use engine::Params;

use crate::status::{FDCC_ERR_INVALID_PARAM, Failure, fail, fdcc_status};

/// A pose in the base frame: position (m) and unit quaternion, order x, y, z, w.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[allow(non_camel_case_types)]
pub struct fdcc_pose {
    /// Position `[x, y, z]` (m).
    pub position: [f64; 3],
    /// Orientation as a unit quaternion `[x, y, z, w]`.
    pub orientation: [f64; 4],
}

/// A wrench: force (N) and torque (N m).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[allow(non_camel_case_types)]
pub struct fdcc_wrench {
    /// Force `[fx, fy, fz]` (N).
    pub force: [f64; 3],
    /// Torque `[tx, ty, tz]` (N m).
    pub torque: [f64; 3],
}

/// What the controller exposes after an update, all of the compliance
/// frame, in the base frame, 6-vectors linear first.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[allow(non_camel_case_types)]
pub struct fdcc_state {
    /// Virtual pose of the compliance frame.
    pub pose: fdcc_pose,
    /// Twist `[vx vy vz wx wy wz]` (m/s, rad/s) of the compliance frame.
    pub twist: [f64; 6],
    /// Classical acceleration of the compliance frame from the last step.
    pub acceleration: [f64; 6],
    /// Net wrench F_net of eq. 8 at the compliance point (N, N m).
    pub net_wrench: [f64; 6],
    /// Sensor wrench at the compliance point, bias and tool weight removed.
    pub sensor_wrench: [f64; 6],
    /// Wrench applied to the virtual model (PD output of eq. 13).
    pub control_wrench: [f64; 6],
}

/// Every controller parameter, by the engine's names; units, ranges and
/// defaults as documented for `fdcc::Params` (get the defaults from
/// `fdcc_params_default()`). 6-arrays are `[x, y, z, rx, ry, rz]` along the
/// compliance frame's axes. Flags are `int32_t` 0 (false) or 1 (true).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
#[allow(non_camel_case_types)]
pub struct fdcc_params {
    /// Mass of every moving link of the virtual model (kg), > 0. Default 0.01.
    pub link_mass: f64,
    /// End-effector mass m (kg, eq. 7), > 0. Default 1.
    pub end_effector_mass: f64,
    /// End-effector inertia `[xx, yy, zz, xy, xz, yz]` (kg m^2) about the
    /// compliance point, compliance frame; positive definite. Default 0.04 I.
    pub end_effector_inertia: [f64; 6],
    /// Spring stiffness c (N/m, N m/rad), >= 0. Default `[500 x3, 30 x3]`.
    pub stiffness: [f64; 6],
    /// Damper k (N s/m, N m s/rad), >= 0. Default `[310 x3, 75 x3]`.
    pub damping: [f64; 6],
    /// PD proportional gains on the net wrench (eq. 13), >= 0. Default 1.
    pub pd_p: [f64; 6],
    /// PD derivative gains (s), >= 0. Default 0.
    pub pd_d: [f64; 6],
    /// Low-pass time constant of the derivative (s), >= 0. Default 0.005.
    pub pd_d_filter_time: f64,
    /// 1: remove the spring along the target wrench (eqs. 9-12). Default 0.
    pub exact_force_control: i32,
    /// 1: target wrench in the compliance frame, 0: base frame. Default 1.
    pub hand_frame_control: i32,
    /// Joint damping of the virtual model, on every joint (N m s/rad): brings
    /// internal motions (a redundant chain's null space, a singularity) to
    /// rest. >= 0. Default 0.1.
    pub nullspace_damping: f64,
    /// Internal simulation rate (Hz), (0, 100000]. Default 1000.
    pub internal_rate: f64,
    /// FZI solver/iterations: fixed internal steps per update, 0 = off. At most 10000.
    pub solver_iterations: u32,
    /// FZI solver/error_scale, >= 0. Default 1.
    pub error_scale: f64,
    /// 1: place the virtual model at the measured joints every update (the
    /// command moves on from the last one, within the limits). Default 0.
    pub sync_to_measured: i32,
    /// Restart from the measured joints when this far off (rad or m), > 0, inf = off. Default 0.1.
    pub resync_tolerance: f64,
    /// Longest accepted period (s), (0, 1]. Default 0.1.
    pub max_period: f64,
    /// Joint velocity cap on top of the URDF's (rad/s or m/s), > 0, inf = none.
    pub max_joint_velocity: f64,
    /// Joint acceleration cap (rad/s^2 or m/s^2), > 0, inf = none.
    pub max_joint_acceleration: f64,
    /// Tool mass below the sensor for gravity compensation (kg), >= 0. Default 0.
    pub tool_mass: f64,
    /// Tool centre of mass in the sensor frame (m).
    pub tool_com: [f64; 3],
    /// Gravity in the base frame (m/s^2), for the tool compensation. Default `[0, 0, -9.81]`.
    pub gravity: [f64; 3],
    /// 1: negate the sensor wrench (sensors with the opposite sign). Default 0.
    pub invert_sensor_wrench: i32,
    /// How far beyond a joint's position limits (rad or m) a measured joint
    /// is still taken as true; further out, `update`, `reset` and
    /// `set_state` return `FDCC_ERR_MEASUREMENT` and the last command holds.
    /// Finite, >= 0. Default 0.1. (Appended in ABI 2.)
    pub joint_limit_tolerance: f64,
    /// Stiffness of the null-space posture spring (N m/rad or N/m, every
    /// joint): pulls a redundant arm's self-motion towards the rest posture
    /// (`fdcc_controller_set_posture`; default the posture at reset) without
    /// moving the tool; damped by `nullspace_damping`. Chains of six joints
    /// or fewer ignore it. Finite, >= 0. Default 0 (off). (This and the
    /// fields below: ABI 3.)
    pub nullspace_stiffness: f64,
    /// Speed limit of the compliance frame `[linear, angular]` (m/s, rad/s):
    /// faster steps are scaled down, keeping the path direction. 0 or inf:
    /// none (default). >= 0.
    pub max_cartesian_velocity: [f64; 2],
    /// Largest spring wrench `[force, torque]` (N, N m); beyond it the
    /// spring is scaled down to it, keeping its direction. 0 or inf: none
    /// (default). >= 0.
    pub max_spring_wrench: [f64; 2],
    /// With `workspace_enabled`, the box in the base frame (m) the
    /// compliance frame's origin cannot leave; finite, min < max on every
    /// axis. Defaults -1000 and 1000.
    pub workspace_min: [f64; 3],
    /// See `workspace_min`.
    pub workspace_max: [f64; 3],
    /// 1: the workspace box holds. Default 0.
    pub workspace_enabled: i32,
    /// The dead-man of `fdcc_controller_set_target_twist` (s): a twist moves
    /// the target for this long of the updates' time after the call. Finite,
    /// > 0. Default 0.1.
    pub twist_timeout: f64,
    /// The compliance point in the compliance link's frame (a tool point
    /// without editing the URDF; quaternion x, y, z, w). Fixed when the
    /// controller is made: `fdcc_controller_set_params` rejects a change.
    /// Default: identity (position 0, orientation `[0, 0, 0, 1]`).
    pub tcp_offset: fdcc_pose,
}

impl From<&Params> for fdcc_params {
    fn from(p: &Params) -> Self {
        Self {
            link_mass: p.link_mass,
            end_effector_mass: p.end_effector_mass,
            end_effector_inertia: p.end_effector_inertia,
            stiffness: p.stiffness,
            damping: p.damping,
            pd_p: p.pd_p,
            pd_d: p.pd_d,
            pd_d_filter_time: p.pd_d_filter_time,
            exact_force_control: i32::from(p.exact_force_control),
            hand_frame_control: i32::from(p.hand_frame_control),
            nullspace_damping: p.nullspace_damping,
            internal_rate: p.internal_rate,
            solver_iterations: p.solver_iterations,
            error_scale: p.error_scale,
            sync_to_measured: i32::from(p.sync_to_measured),
            resync_tolerance: p.resync_tolerance,
            max_period: p.max_period,
            max_joint_velocity: p.max_joint_velocity,
            max_joint_acceleration: p.max_joint_acceleration,
            tool_mass: p.tool_mass,
            tool_com: p.tool_com,
            gravity: p.gravity,
            invert_sensor_wrench: i32::from(p.invert_sensor_wrench),
            joint_limit_tolerance: p.joint_limit_tolerance,
            nullspace_stiffness: p.nullspace_stiffness,
            max_cartesian_velocity: p.max_cartesian_velocity,
            max_spring_wrench: p.max_spring_wrench,
            workspace_min: p.workspace_min,
            workspace_max: p.workspace_max,
            workspace_enabled: i32::from(p.workspace_enabled),
            twist_timeout: p.twist_timeout,
            tcp_offset: fdcc_pose::from_transform(&p.tcp_offset),
        }
    }
}

/// A C flag as a bool: 0 or 1, else `FDCC_ERR_INVALID_PARAM` naming `field`.
pub(crate) fn flag(field: &'static str, v: i32) -> Result<bool, fdcc_status> {
    match v {
        0 => Ok(false),
        1 => Ok(true),
        _ => Err(fail(
            FDCC_ERR_INVALID_PARAM,
            Failure::Engine(crate::status::RtEngine::InvalidParameter {
                field,
                index: None,
                reason: "a flag must be 0 or 1",
            }),
        )),
    }
}

impl fdcc_params {
    /// The engine's parameters, validated, with the defaults for those the
    /// struct has no field for. Never allocates.
    pub(crate) fn to_engine(self) -> Result<Params, fdcc_status> {
        self.to_engine_over(&Params::default())
    }

    /// The engine's parameters, validated: the struct's fields, and
    /// `others`' values of the parameters added after ABI 3, which have no
    /// field (a controller's current ones: `fdcc_controller_set_params`
    /// must not reset what `fdcc_controller_set_param` set). Never allocates.
    pub(crate) fn to_engine_over(self, others: &Params) -> Result<Params, fdcc_status> {
        let p = self.unvalidated(others)?;
        p.validate().map_err(crate::status::fail_engine)?;
        Ok(p)
    }

    /// The engine's parameters with the flags and the tool point checked,
    /// the rest as given.
    // While every parameter has a field (ABI 3), `..*others` fills nothing
    // and the compiler calls it needless and `others` unused; it is there
    // for the parameters added from now on.
    #[allow(clippy::needless_update, unused_variables)]
    fn unvalidated(self, others: &Params) -> Result<Params, fdcc_status> {
        Ok(Params {
            link_mass: self.link_mass,
            end_effector_mass: self.end_effector_mass,
            end_effector_inertia: self.end_effector_inertia,
            stiffness: self.stiffness,
            damping: self.damping,
            pd_p: self.pd_p,
            pd_d: self.pd_d,
            pd_d_filter_time: self.pd_d_filter_time,
            exact_force_control: flag("exact_force_control", self.exact_force_control)?,
            hand_frame_control: flag("hand_frame_control", self.hand_frame_control)?,
            nullspace_damping: self.nullspace_damping,
            internal_rate: self.internal_rate,
            solver_iterations: self.solver_iterations,
            error_scale: self.error_scale,
            sync_to_measured: flag("sync_to_measured", self.sync_to_measured)?,
            resync_tolerance: self.resync_tolerance,
            max_period: self.max_period,
            max_joint_velocity: self.max_joint_velocity,
            max_joint_acceleration: self.max_joint_acceleration,
            tool_mass: self.tool_mass,
            tool_com: self.tool_com,
            gravity: self.gravity,
            invert_sensor_wrench: flag("invert_sensor_wrench", self.invert_sensor_wrench)?,
            joint_limit_tolerance: self.joint_limit_tolerance,
            nullspace_stiffness: self.nullspace_stiffness,
            max_cartesian_velocity: self.max_cartesian_velocity,
            max_spring_wrench: self.max_spring_wrench,
            workspace_min: self.workspace_min,
            workspace_max: self.workspace_max,
            workspace_enabled: flag("workspace_enabled", self.workspace_enabled)?,
            twist_timeout: self.twist_timeout,
            tcp_offset: self.tcp_offset.to_transform().map_err(|_| {
                fail(
                    FDCC_ERR_INVALID_PARAM,
                    Failure::Engine(crate::status::RtEngine::InvalidParameter {
                        field: "tcp_offset",
                        index: None,
                        reason: "must be finite, with a unit quaternion (x, y, z, w)",
                    }),
                )
            })?,
            ..*others
        })
    }
}

impl fdcc_pose {
    pub(crate) fn from_transform(t: &engine::Transform) -> Self {
        let q = t.quaternion();
        Self {
            position: [t.pos.x, t.pos.y, t.pos.z],
            orientation: [q.i, q.j, q.k, q.w],
        }
    }

    /// The transform, with the quaternion normalised; rejects non-finite
    /// values and quaternions far from unit length (the binding contract's
    /// check, `engine::binding::pose`).
    pub(crate) fn to_transform(self) -> Result<engine::Transform, fdcc_status> {
        engine::binding::pose(self.position, self.orientation)
            .map_err(|e| fail(e.status().code(), Failure::Static(e.0)))
    }
}

impl fdcc_wrench {
    pub(crate) fn to_array(self) -> [f64; 6] {
        [
            self.force[0],
            self.force[1],
            self.force[2],
            self.torque[0],
            self.torque[1],
            self.torque[2],
        ]
    }
}

impl fdcc_state {
    pub(crate) fn from_engine(s: &engine::ControllerState) -> Self {
        let a = |v: &engine::spatial::Vec6| -> [f64; 6] { std::array::from_fn(|i| v[i]) };
        Self {
            pose: fdcc_pose::from_transform(&s.pose),
            twist: a(&s.twist),
            acceleration: a(&s.acceleration),
            net_wrench: a(&s.net_wrench),
            sensor_wrench: a(&s.sensor_wrench),
            control_wrench: a(&s.control_wrench),
        }
    }
}

/// One element of a field of `fdcc_params`, as the parameter table names
/// it (`field`, `index`).
pub(crate) enum FieldMut<'a> {
    Number(&'a mut f64),
    Flag(&'a mut i32),
    Count(&'a mut u32),
}

impl FieldMut<'_> {
    /// Stores a value the table's row accepted (a flag 0 or 1, a count
    /// whole and in range).
    pub(crate) fn store(self, v: f64) {
        match self {
            FieldMut::Number(x) => *x = v,
            FieldMut::Flag(x) => *x = i32::from(v != 0.0),
            FieldMut::Count(x) => *x = v as u32,
        }
    }

    pub(crate) fn load(&self) -> f64 {
        match self {
            FieldMut::Number(x) => **x,
            FieldMut::Flag(x) => f64::from(**x),
            FieldMut::Count(x) => f64::from(**x),
        }
    }
}

impl fdcc_params {
    /// The element of the struct that the parameter table's `field` and
    /// `index` name, or `None` for a parameter the struct has no field for
    /// (the struct is frozen at ABI 3; later parameters live on the
    /// controller only). The one place the C struct's fields are listed
    /// by name; a test checks it covers the table.
    pub(crate) fn field(&mut self, field: &str, index: Option<usize>) -> Option<FieldMut<'_>> {
        use FieldMut::{Count, Flag, Number};
        let i = index.unwrap_or(0);
        Some(match field {
            "link_mass" => Number(&mut self.link_mass),
            "end_effector_mass" => Number(&mut self.end_effector_mass),
            "end_effector_inertia" => Number(self.end_effector_inertia.get_mut(i)?),
            "stiffness" => Number(self.stiffness.get_mut(i)?),
            "damping" => Number(self.damping.get_mut(i)?),
            "pd_p" => Number(self.pd_p.get_mut(i)?),
            "pd_d" => Number(self.pd_d.get_mut(i)?),
            "pd_d_filter_time" => Number(&mut self.pd_d_filter_time),
            "exact_force_control" => Flag(&mut self.exact_force_control),
            "hand_frame_control" => Flag(&mut self.hand_frame_control),
            "nullspace_damping" => Number(&mut self.nullspace_damping),
            "internal_rate" => Number(&mut self.internal_rate),
            "solver_iterations" => Count(&mut self.solver_iterations),
            "error_scale" => Number(&mut self.error_scale),
            "sync_to_measured" => Flag(&mut self.sync_to_measured),
            "resync_tolerance" => Number(&mut self.resync_tolerance),
            "max_period" => Number(&mut self.max_period),
            "max_joint_velocity" => Number(&mut self.max_joint_velocity),
            "max_joint_acceleration" => Number(&mut self.max_joint_acceleration),
            "tool_mass" => Number(&mut self.tool_mass),
            "tool_com" => Number(self.tool_com.get_mut(i)?),
            "gravity" => Number(self.gravity.get_mut(i)?),
            "invert_sensor_wrench" => Flag(&mut self.invert_sensor_wrench),
            "joint_limit_tolerance" => Number(&mut self.joint_limit_tolerance),
            "nullspace_stiffness" => Number(&mut self.nullspace_stiffness),
            "max_cartesian_velocity" => Number(self.max_cartesian_velocity.get_mut(i)?),
            "max_spring_wrench" => Number(self.max_spring_wrench.get_mut(i)?),
            "workspace_min" => Number(self.workspace_min.get_mut(i)?),
            "workspace_max" => Number(self.workspace_max.get_mut(i)?),
            "workspace_enabled" => Flag(&mut self.workspace_enabled),
            "twist_timeout" => Number(&mut self.twist_timeout),
            _ => return None,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every row of ABI 3 reaches its own field of the C struct: a value
    /// set through it is the engine's value of that row after the
    /// conversion, and no other row moves. Rows added later have no field
    /// (the struct is frozen): the controller keeps their values through
    /// `to_engine_over`.
    #[test]
    fn every_row_of_abi_3_has_its_field() {
        let mut with_field = 0;
        for r in engine::params::table::rows() {
            let mut c = fdcc_params::from(&Params::default());
            let v = r.example_value();
            let mut later = Params::default();
            let Some(field) = c.field(r.field, r.index) else {
                r.set(&mut later, v).expect(r.path);
                let p = c.to_engine_over(&later).expect(r.path);
                assert_eq!(r.get(&p), v, "{} kept from the controller", r.path);
                continue;
            };
            with_field += 1;
            field.store(v);
            let p = c.unvalidated(&Params::default()).expect(r.path);
            assert_eq!(r.get(&p), v, "{}", r.path);
            // Only this row changed.
            let moved: Vec<&str> = engine::params::table::non_default(&p)
                .map(|o| o.path)
                .collect();
            assert_eq!(moved, [r.path]);
        }
        // The 66 numbers, flags and counts of fdcc_params at ABI 3 (all but
        // the tool point): none lost its row.
        assert_eq!(with_field, 66);
    }
}
