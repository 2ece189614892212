//! Controller parameters: a plain struct with documented units and the
//! paper's defaults (Section V, Fig. 7-9 captions), and its validation.

use crate::error::{Error, Result};
use crate::spatial::{Mat3, Transform};

/// Every tunable of the FDCC controller. `Params::default()` is the
/// configuration of the paper's experiments. 6-vectors are ordered
/// `[x, y, z, rx, ry, rz]` and act along the axes of the compliance frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Params {
    /// Mass of every moving link of the virtual model (kg), "a few grams"
    /// (Section III-B). Must be > 0. Default 0.01.
    pub link_mass: f64,
    /// End-effector mass `m` of the virtual model (kg, eq. 7), at the
    /// compliance point. Must be > 0. Default 1.
    pub end_effector_mass: f64,
    /// End-effector rotational inertia `I` about the compliance point, in the
    /// compliance frame, as the tensor elements `[xx, yy, zz, xy, xz, yz]`
    /// (kg m^2, URDF convention: the off-diagonal entries are the tensor's).
    /// Must be positive definite. Default `[0.04, 0.04, 0.04, 0, 0, 0]`.
    pub end_effector_inertia: [f64; 6],
    /// Stiffness `c` of the virtual spring (eqs. 2, 5): N/m for x, y, z,
    /// N m/rad for rotations. Must be >= 0. Default `[500 x3, 30 x3]`.
    pub stiffness: [f64; 6],
    /// Damping `k` of the virtual damper (eqs. 3, 6): N s/m, N m s/rad.
    /// Must be >= 0. Default `[310 x3, 75 x3]`.
    pub damping: [f64; 6],
    /// Proportional gains `k_p` of the PD controller on the net wrench
    /// (eq. 13), dimensionless. Must be >= 0. Default 1.
    pub pd_p: [f64; 6],
    /// Derivative gains `k_d` of eq. 13 (s). Must be >= 0. Default 0.
    pub pd_d: [f64; 6],
    /// Time constant of the low-pass filter on the derivative of the net
    /// wrench (s). Must be >= 0. Default 0.005.
    pub pd_d_filter_time: f64,
    /// Remove the part of the spring collinear with the target wrench
    /// (eqs. 9-12) so that the force control is exact. Default false.
    pub exact_force_control: bool,
    /// The target wrench is given in the compliance frame (true, default) or
    /// in the base frame (false); the FZI `hand_frame_control` parameter.
    pub hand_frame_control: bool,
    /// Joint damping `d` of the virtual model (N m s/rad or N s/m), applied
    /// implicitly on every joint (Section III-B): the null space of a
    /// redundant chain, and the internal motions any chain gets at a
    /// singularity where joint axes line up, come to rest. Away from those its
    /// effect on the end effector is tiny next to `damping`. Must be >= 0.
    /// Default 0.1.
    pub nullspace_damping: f64,
    /// Rate of the internal simulation steps (Hz), independent of the
    /// caller's period; the paper ran at 1 kHz. Must be in (0, 100000].
    pub internal_rate: f64,
    /// FZI `solver/iterations`: when > 0, every `update` runs exactly this
    /// many internal steps of `period / solver_iterations` instead of
    /// stepping at `internal_rate`. Default 0 (off). At most 10000.
    pub solver_iterations: u32,
    /// FZI `solver/error_scale`: scales the net wrench before the PD
    /// controller (same as scaling both gains). Must be >= 0. Default 1.
    pub error_scale: f64,
    /// Close the loop through the measured joints instead of the paper's
    /// pure virtual impedance: every update the virtual model is placed where
    /// the arm is (its kinematics, and so the spring, the damper and the
    /// sensor's transform, are those of the measured joints), and the command
    /// moves on from the last command by the model's motion, within the
    /// joint limits. A tool that sags or lags is brought onto the target as
    /// measured; the command never jumps back to a lagging robot. Default
    /// false.
    pub sync_to_measured: bool,
    /// If any measured joint differs from the virtual one by more than this
    /// (rad or m), the controller restarts from the measured joints as
    /// [`crate::Controller::reset`] does: at rest, target pose where the arm
    /// is, target wrench zero (e.g. after a protective stop), so it never
    /// yanks the arm back; that update commands the measured joints
    /// themselves. With `sync_to_measured` it also bounds how far the command
    /// may run ahead of an arm that does not follow. `inf` disables it. Must
    /// be > 0. Default 0.1.
    pub resync_tolerance: f64,
    /// How far beyond a joint's position limits (rad or m) a measured joint
    /// may be and still be taken as true, in `update`, `reset` and
    /// `set_virtual_state`: a robot parked just past a soft limit, or a URDF
    /// whose limits are tighter than the robot's. Further out, the reading is
    /// rejected (`Error::JointOutOfLimits`) and the last command holds. A
    /// joint that starts outside its limits is never commanded further out;
    /// it may come back inside within its velocity and acceleration limits.
    /// Continuous joints have no limits. Must be finite and >= 0. Default
    /// 0.1 (5.7 degrees; 100 mm on a prismatic joint, where a tighter value
    /// suits better).
    pub joint_limit_tolerance: f64,
    /// Longest period `update` accepts (s); a longer one is rejected and the
    /// command held, so a stalled caller never makes the arm jump. Must be in
    /// (0, 1]. Default 0.1.
    pub max_period: f64,
    /// Joint velocity limit applied on top of the URDF's (rad/s or m/s).
    /// Must be > 0; `inf` for none (default).
    pub max_joint_velocity: f64,
    /// Joint acceleration limit applied on top of the URDF's (rad/s^2 or
    /// m/s^2). Must be > 0; `inf` for none (default).
    pub max_joint_acceleration: f64,
    /// Mass of the tool below the sensor for gravity compensation (kg).
    /// Must be >= 0. Default 0 (off).
    pub tool_mass: f64,
    /// Centre of mass of the tool in the sensor frame (m). Default 0.
    pub tool_com: [f64; 3],
    /// Gravity in the base frame (m/s^2), used only for the tool gravity
    /// compensation (the virtual model has none). Default `[0, 0, -9.81]`.
    pub gravity: [f64; 3],
    /// Negate the sensor wrench, for sensors that report the wrench the end
    /// effector exerts on the environment rather than the one it receives
    /// (DESIGN 3). Default false.
    pub invert_sensor_wrench: bool,
    /// Stiffness of the null-space posture spring (N m/rad or N/m, the same
    /// on every joint): a joint-space spring towards the rest posture
    /// ([`crate::Controller::set_posture`]; by default the posture at the
    /// last `reset`), projected onto the null space of the compliance
    /// frame's Jacobian in the virtual model's own dynamics, so it moves the
    /// joints of a redundant arm (the elbow) and never the tool. It is
    /// damped by `nullspace_damping`. A chain of six joints or fewer has no
    /// null space and ignores it. Must be finite and >= 0. Default 0 (off).
    pub nullspace_stiffness: f64,
    /// The compliance frame's speed limit `[linear, angular]` (m/s, rad/s),
    /// enforced on the virtual model: a faster step has its joint velocities
    /// scaled down, so the tool keeps its path direction. 0 or `inf`: no
    /// limit (default). Must not be negative or NaN.
    pub max_cartesian_velocity: [f64; 2],
    /// The largest spring wrench `[force, torque]` (N, N m): a spring force
    /// or torque beyond it is scaled down to it, keeping its direction (a
    /// target 1 m away pulls no harder than this). 0 or `inf`: no limit
    /// (default). Must not be negative or NaN.
    pub max_spring_wrench: [f64; 2],
    /// With `workspace_enabled`, the box in the base frame (m) that the
    /// compliance frame's origin cannot leave: it stops at a wall and may
    /// slide along it, whatever the target, the sensor or the gains ask.
    /// Finite, and `workspace_min < workspace_max` on every axis. Defaults
    /// `[-1e3; 3]` and `[1e3; 3]`.
    pub workspace_min: [f64; 3],
    /// See `workspace_min`.
    pub workspace_max: [f64; 3],
    /// Whether the workspace box holds. Default false.
    pub workspace_enabled: bool,
    /// The dead-man of [`crate::Controller::set_target_twist`] (s): a target
    /// twist moves the target for this long of the updates' periods after
    /// the call that set it, then stops (unless called again). Finite and
    /// > 0. Default 0.1.
    pub twist_timeout: f64,
    /// The compliance point's pose in the compliance link's frame: a tool
    /// point (TCP) without editing the URDF, as if the URDF had a fixed link
    /// there. The target pose, the spring, the damper, the end-effector
    /// inertia and the state are all of this point. Fixed when the
    /// controller is made (`set_params` rejects a change). Finite, with an
    /// orthonormal rotation. Default: identity.
    pub tcp_offset: Transform,
}

impl Default for Params {
    fn default() -> Self {
        Self {
            link_mass: 0.01,
            end_effector_mass: 1.0,
            end_effector_inertia: [0.04, 0.04, 0.04, 0.0, 0.0, 0.0],
            stiffness: [500.0, 500.0, 500.0, 30.0, 30.0, 30.0],
            damping: [310.0, 310.0, 310.0, 75.0, 75.0, 75.0],
            pd_p: [1.0; 6],
            pd_d: [0.0; 6],
            pd_d_filter_time: 0.005,
            exact_force_control: false,
            hand_frame_control: true,
            nullspace_damping: 0.1,
            internal_rate: 1000.0,
            solver_iterations: 0,
            error_scale: 1.0,
            sync_to_measured: false,
            resync_tolerance: 0.1,
            joint_limit_tolerance: 0.1,
            max_period: 0.1,
            max_joint_velocity: f64::INFINITY,
            max_joint_acceleration: f64::INFINITY,
            tool_mass: 0.0,
            tool_com: [0.0; 3],
            gravity: [0.0, 0.0, -9.81],
            invert_sensor_wrench: false,
            nullspace_stiffness: 0.0,
            max_cartesian_velocity: [f64::INFINITY; 2],
            max_spring_wrench: [f64::INFINITY; 2],
            workspace_min: [-1e3; 3],
            workspace_max: [1e3; 3],
            workspace_enabled: false,
            twist_timeout: 0.1,
            tcp_offset: Transform::identity(),
        }
    }
}

fn invalid(field: &'static str, index: Option<usize>, reason: &'static str) -> Error {
    Error::InvalidParameter {
        field,
        index,
        reason,
    }
}

fn finite_at_least(field: &'static str, v: &[f64], min: f64, reason: &'static str) -> Result<()> {
    let index = |i| (v.len() > 1).then_some(i);
    for (i, &x) in v.iter().enumerate() {
        if !x.is_finite() {
            return Err(invalid(field, index(i), "must be a finite number"));
        }
        if x < min {
            return Err(invalid(field, index(i), reason));
        }
    }
    Ok(())
}

/// A limit where 0 and `inf` mean none: NaN and negative values are errors.
fn limit_or_off(field: &'static str, v: &[f64]) -> Result<()> {
    match v.iter().position(|x| x.is_nan() || *x < 0.0) {
        Some(i) => Err(invalid(
            field,
            Some(i),
            "must be >= 0 (0 or inf for no limit)",
        )),
        None => Ok(()),
    }
}

/// A limit of `[f64; N]` as the controller applies it: 0 is none (`inf`).
pub(crate) fn limit_value(v: f64) -> f64 {
    if v > 0.0 { v } else { f64::INFINITY }
}

fn positive_or_inf(field: &'static str, v: f64) -> Result<()> {
    if v.is_nan() || v <= 0.0 {
        Err(invalid(field, None, "must be > 0 (inf for no limit)"))
    } else {
        Ok(())
    }
}

impl Params {
    /// Checks every field; the error names the first offending one. Never
    /// allocates.
    pub fn validate(&self) -> Result<()> {
        let p = self;
        finite_at_least("link_mass", &[p.link_mass], 0.0, "must be > 0")?;
        if p.link_mass <= 0.0 {
            return Err(invalid(
                "link_mass",
                None,
                "must be > 0 (massless links make the dynamics singular)",
            ));
        }
        finite_at_least(
            "end_effector_mass",
            &[p.end_effector_mass],
            0.0,
            "must be > 0",
        )?;
        if p.end_effector_mass <= 0.0 {
            return Err(invalid("end_effector_mass", None, "must be > 0"));
        }
        finite_at_least(
            "end_effector_inertia",
            &p.end_effector_inertia,
            f64::MIN,
            "",
        )?;
        if !self.inertia_is_positive_definite() {
            return Err(invalid(
                "end_effector_inertia",
                None,
                "must be a positive definite tensor",
            ));
        }
        finite_at_least("stiffness", &p.stiffness, 0.0, "must be >= 0")?;
        finite_at_least("damping", &p.damping, 0.0, "must be >= 0")?;
        finite_at_least("pd_p", &p.pd_p, 0.0, "must be >= 0")?;
        finite_at_least("pd_d", &p.pd_d, 0.0, "must be >= 0")?;
        finite_at_least(
            "pd_d_filter_time",
            &[p.pd_d_filter_time],
            0.0,
            "must be >= 0",
        )?;
        finite_at_least(
            "nullspace_damping",
            &[p.nullspace_damping],
            0.0,
            "must be >= 0",
        )?;
        if !(p.internal_rate > 0.0 && p.internal_rate <= 100_000.0) {
            return Err(invalid("internal_rate", None, "must be in (0, 100000] Hz"));
        }
        if p.solver_iterations > 10_000 {
            return Err(invalid("solver_iterations", None, "must be at most 10000"));
        }
        finite_at_least("error_scale", &[p.error_scale], 0.0, "must be >= 0")?;
        positive_or_inf("resync_tolerance", p.resync_tolerance)?;
        finite_at_least(
            "joint_limit_tolerance",
            &[p.joint_limit_tolerance],
            0.0,
            "must be >= 0 (rad or m beyond a position limit)",
        )?;
        if !(p.max_period > 0.0 && p.max_period <= 1.0) {
            return Err(invalid("max_period", None, "must be in (0, 1] s"));
        }
        positive_or_inf("max_joint_velocity", p.max_joint_velocity)?;
        positive_or_inf("max_joint_acceleration", p.max_joint_acceleration)?;
        finite_at_least("tool_mass", &[p.tool_mass], 0.0, "must be >= 0")?;
        finite_at_least("tool_com", &p.tool_com, f64::MIN, "")?;
        finite_at_least("gravity", &p.gravity, f64::MIN, "")?;
        finite_at_least(
            "nullspace_stiffness",
            &[p.nullspace_stiffness],
            0.0,
            "must be >= 0",
        )?;
        limit_or_off("max_cartesian_velocity", &p.max_cartesian_velocity)?;
        limit_or_off("max_spring_wrench", &p.max_spring_wrench)?;
        finite_at_least("workspace_min", &p.workspace_min, f64::MIN, "")?;
        finite_at_least("workspace_max", &p.workspace_max, f64::MIN, "")?;
        finite_at_least("twist_timeout", &[p.twist_timeout], 0.0, "must be > 0 s")?;
        if p.twist_timeout <= 0.0 {
            return Err(invalid("twist_timeout", None, "must be > 0 s"));
        }
        finite_at_least("tcp_offset", p.tcp_offset.pos.as_slice(), f64::MIN, "")?;
        finite_at_least("tcp_offset", p.tcp_offset.rot.as_slice(), f64::MIN, "")?;
        let r = &p.tcp_offset.rot;
        if (r.transpose() * r - Mat3::identity()).norm() > 1e-9 || r.determinant() <= 0.0 {
            return Err(invalid(
                "tcp_offset",
                None,
                "its rotation must be orthonormal (a proper rotation)",
            ));
        }
        if let Some(i) = (0..3).find(|&i| p.workspace_min[i] >= p.workspace_max[i]) {
            return Err(invalid(
                "workspace_max",
                Some(i),
                "must be greater than workspace_min on every axis",
            ));
        }
        Ok(())
    }

    /// The end-effector rotational inertia as a symmetric 3x3 matrix.
    pub fn inertia_matrix(&self) -> nalgebra::Matrix3<f64> {
        let [xx, yy, zz, xy, xz, yz] = self.end_effector_inertia;
        nalgebra::Matrix3::new(xx, xy, xz, xy, yy, yz, xz, yz, zz)
    }

    /// Sylvester's criterion on the leading minors.
    fn inertia_is_positive_definite(&self) -> bool {
        let m = self.inertia_matrix();
        let m1 = m[(0, 0)];
        let m2 = m[(0, 0)] * m[(1, 1)] - m[(0, 1)] * m[(1, 0)];
        m1 > 0.0 && m2 > 0.0 && m.determinant() > 0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_valid_and_the_papers() {
        let p = Params::default();
        assert_eq!(p.validate(), Ok(()));
        assert_eq!(p.end_effector_mass, 1.0);
        assert_eq!(p.stiffness, [500.0, 500.0, 500.0, 30.0, 30.0, 30.0]);
        assert_eq!(p.damping, [310.0, 310.0, 310.0, 75.0, 75.0, 75.0]);
    }

    #[test]
    fn errors_name_the_field() {
        let cases: Vec<(Params, &str)> = vec![
            (
                Params {
                    link_mass: 0.0,
                    ..Default::default()
                },
                "link_mass",
            ),
            (
                Params {
                    end_effector_mass: -1.0,
                    ..Default::default()
                },
                "end_effector_mass",
            ),
            (
                Params {
                    end_effector_inertia: [0.04, 0.04, 0.04, 0.05, 0.0, 0.0],
                    ..Default::default()
                },
                "end_effector_inertia",
            ),
            (
                Params {
                    stiffness: [500.0, -1.0, 500.0, 30.0, 30.0, 30.0],
                    ..Default::default()
                },
                "stiffness[1]",
            ),
            (
                Params {
                    damping: [f64::NAN, 0.0, 0.0, 0.0, 0.0, 0.0],
                    ..Default::default()
                },
                "damping[0]",
            ),
            (
                Params {
                    internal_rate: 0.0,
                    ..Default::default()
                },
                "internal_rate",
            ),
            (
                Params {
                    max_period: 10.0,
                    ..Default::default()
                },
                "max_period",
            ),
            (
                Params {
                    resync_tolerance: 0.0,
                    ..Default::default()
                },
                "resync_tolerance",
            ),
            (
                Params {
                    joint_limit_tolerance: -0.01,
                    ..Default::default()
                },
                "joint_limit_tolerance",
            ),
            (
                Params {
                    joint_limit_tolerance: f64::INFINITY,
                    ..Default::default()
                },
                "joint_limit_tolerance",
            ),
            (
                Params {
                    max_joint_velocity: f64::NAN,
                    ..Default::default()
                },
                "max_joint_velocity",
            ),
            (
                Params {
                    gravity: [0.0, f64::INFINITY, 0.0],
                    ..Default::default()
                },
                "gravity[1]",
            ),
            (
                Params {
                    twist_timeout: 0.0,
                    ..Default::default()
                },
                "twist_timeout",
            ),
            (
                Params {
                    nullspace_stiffness: -1.0,
                    ..Default::default()
                },
                "nullspace_stiffness",
            ),
            (
                Params {
                    max_cartesian_velocity: [0.25, f64::NAN],
                    ..Default::default()
                },
                "max_cartesian_velocity[1]",
            ),
            (
                Params {
                    max_spring_wrench: [-5.0, 1.0],
                    ..Default::default()
                },
                "max_spring_wrench[0]",
            ),
            (
                Params {
                    workspace_min: [0.0, f64::NEG_INFINITY, 0.0],
                    ..Default::default()
                },
                "workspace_min[1]",
            ),
            (
                Params {
                    workspace_min: [0.0, 0.0, 0.5],
                    workspace_max: [1.0, 1.0, 0.5],
                    ..Default::default()
                },
                "workspace_max[2]",
            ),
        ];
        for (p, field) in cases {
            let msg = p.validate().expect_err(field).to_string();
            assert!(
                msg.contains(&format!("`{field}`")) || msg.contains(field),
                "{msg} should name {field}"
            );
        }
    }
}
