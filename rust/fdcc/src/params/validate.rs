//! The validation of [`Params`]: one definition of valid, which the
//! parameter table's ranges agree with (a test checks it).

use super::Params;
use crate::error::{Error, Result};
use crate::spatial::Mat3;

pub(crate) fn invalid(field: &'static str, index: Option<usize>, reason: &'static str) -> Error {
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

/// A finite value above 0; `reason` says so.
fn finite_positive(field: &'static str, v: f64, reason: &'static str) -> Result<()> {
    finite_at_least(field, &[v], 0.0, reason)?;
    if v <= 0.0 {
        return Err(invalid(field, None, reason));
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
        self.validate_model()?;
        self.validate_loop()?;
        self.validate_limits()
    }

    /// The virtual model and the gains.
    fn validate_model(&self) -> Result<()> {
        let p = self;
        finite_at_least("link_mass", &[p.link_mass], 0.0, "must be > 0")?;
        if p.link_mass <= 0.0 {
            return Err(invalid(
                "link_mass",
                None,
                "must be > 0 (massless links make the dynamics singular)",
            ));
        }
        finite_positive("end_effector_mass", p.end_effector_mass, "must be > 0")?;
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
        Ok(())
    }

    /// The internal steps, the measurements and the tool.
    fn validate_loop(&self) -> Result<()> {
        let p = self;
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
        Ok(())
    }

    /// The posture spring, the Cartesian limits, the twist and the tool
    /// point.
    fn validate_limits(&self) -> Result<()> {
        let p = self;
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
        finite_positive("twist_timeout", p.twist_timeout, "must be > 0 s")?;
        p.validate_stabilizer()?;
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

impl Params {
    /// The stabilizer's parameters and the tool's inertia compensation.
    fn validate_stabilizer(&self) -> Result<()> {
        let p = self;
        finite_at_least(
            "stabilizer_margin",
            &[p.stabilizer_margin],
            1.0,
            "must be >= 1",
        )?;
        finite_positive(
            "stabilizer_relax_time",
            p.stabilizer_relax_time,
            "must be > 0 s",
        )?;
        finite_at_least(
            "stabilizer_loop_delay",
            &[p.stabilizer_loop_delay],
            0.0,
            "must be >= 0 s (0: estimated)",
        )?;
        if p.stabilizer_loop_delay > 1.0 {
            return Err(invalid(
                "stabilizer_loop_delay",
                None,
                "must be at most 1 s",
            ));
        }
        finite_at_least(
            "stabilizer_force_noise",
            &[p.stabilizer_force_noise],
            0.0,
            "must be >= 0 N",
        )?;
        finite_at_least(
            "stabilizer_torque_noise",
            &[p.stabilizer_torque_noise],
            0.0,
            "must be >= 0 N m",
        )?;
        finite_at_least(
            "stabilizer_max_scale",
            &[p.stabilizer_max_scale],
            1.0,
            "must be >= 1",
        )?;
        if !(0.0..=10.0).contains(&p.sensor_loss_fade_time) {
            return Err(invalid(
                "sensor_loss_fade_time",
                None,
                "must be between 0 and 10 s",
            ));
        }
        let share = p.tool_inertia_compensation;
        if !(0.0..=1.0).contains(&share) {
            return Err(invalid(
                "tool_inertia_compensation",
                None,
                "must be between 0 and 1",
            ));
        }
        Ok(())
    }
}
