//! The parameter table: for every parameter its YAML/ROS path, the
//! [`Params`] field it sets, unit, range, kind and a one-line doc. Every
//! consumer reads it (the C ABI's `fdcc_param_*`, the ROS controllers'
//! reader and dynamic_reconfigure ranges, the `fdcc` program's YAML reader
//! and `migrate-fzi` writer, docs/parameters.md); adding a parameter is one
//! row here plus its use (docs/architecture.md, "Adding a parameter").
//!
//! Ranges are closed intervals that hold every valid value; where
//! [`Params::validate`] excludes an end (`> 0`), the doc says so. The
//! default is read from [`Params::default`], never written twice.

use std::ffi::CStr;

use super::Params;
use crate::error::{Error, Result};

/// What a parameter's value is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ParamKind {
    /// Any number in the range.
    Number,
    /// 0 (false) or 1 (true); YAML and ROS booleans.
    Flag,
    /// A whole number in the range.
    Count,
}

/// One row of the table.
#[derive(Clone, Copy, Debug)]
pub struct ParamInfo {
    /// YAML/ROS path, e.g. `stiffness/trans_x`.
    pub path: &'static str,
    /// Older or alternative paths that mean the same parameter.
    pub aliases: &'static [&'static str],
    /// Unit (`N/m`, `s`; empty for flags and factors).
    pub unit: &'static str,
    /// One line of documentation.
    pub doc: &'static str,
    /// The lower end of the closed range every valid value lies in.
    pub min: f64,
    /// Its upper end.
    pub max: f64,
    /// Number, flag or count.
    pub kind: ParamKind,
    /// Whether it may change while the controller runs: `set_params`
    /// takes it and the adapters serve it (rqt_reconfigure; a ROS 2
    /// parameter callback). Every row is; the adapter keys
    /// ([`adapter_keys`](super::adapter_keys)) are read at start.
    pub live: bool,
    /// The [`Params`] field the row sets, as the engine's errors name it.
    pub field: &'static str,
    /// The element of an array field.
    pub index: Option<usize>,
    /// `path`, NUL-terminated, for the C ABI.
    pub c_path: &'static CStr,
    /// `unit`, NUL-terminated.
    pub c_unit: &'static CStr,
    /// `doc`, NUL-terminated.
    pub c_doc: &'static CStr,
    /// `aliases`, NUL-terminated.
    pub c_aliases: &'static [&'static CStr],
    get: fn(&Params) -> f64,
    set: fn(&mut Params, f64),
}

impl ParamInfo {
    /// The value of this parameter in `p` (flags as 0 or 1).
    pub fn get(&self, p: &Params) -> f64 {
        (self.get)(p)
    }

    /// The default value.
    pub fn default_value(&self) -> f64 {
        (self.get)(&Params::default())
    }

    /// A value other than the default that keeps the default parameters
    /// valid (for tests and examples): the other flag, one count more, 2
    /// where the default is `inf`, else the default plus 1 % (at least
    /// 0.001), minus where that would leave the range.
    pub fn example_value(&self) -> f64 {
        let d = self.default_value();
        match self.kind {
            ParamKind::Flag => 1.0 - d,
            ParamKind::Count => d + 1.0,
            _ if d.is_infinite() => 2.0,
            _ => {
                let step = (0.01 * d.abs()).max(1e-3);
                if d + step <= self.max {
                    d + step
                } else {
                    d - step
                }
            }
        }
    }

    /// Sets this parameter in `p` after checking the value's kind and
    /// range (the whole set is validated where it is used: a controller
    /// takes it only if [`Params::validate`] accepts it).
    pub fn set(&self, p: &mut Params, value: f64) -> Result<()> {
        let reason = match self.kind {
            _ if value.is_nan() => Some("must be a number"),
            ParamKind::Flag if value != 0.0 && value != 1.0 => {
                Some("must be 0 or 1 (false or true)")
            }
            ParamKind::Count if value.fract() != 0.0 => Some("must be a whole number"),
            _ if value < self.min => Some("is below the lower end of its range"),
            _ if value > self.max => Some("is above the upper end of its range"),
            _ => None,
        };
        if let Some(reason) = reason {
            return Err(Error::InvalidParameter {
                field: self.field,
                index: self.index,
                reason,
            });
        }
        (self.set)(p, value);
        Ok(())
    }

    /// Sets the value without the row's checks (tests of the validation).
    #[cfg(test)]
    pub(crate) fn set_unchecked(&self, p: &mut Params, value: f64) {
        (self.set)(p, value);
    }

    /// Whether `path` names this row (its path or an alias).
    pub fn is(&self, path: &str) -> bool {
        self.path == path || self.aliases.contains(&path)
    }
}

impl Error {
    /// The parameter table's row of the parameter this error rejects, if it
    /// rejects one that has a row (`tcp_offset` has none). Never allocates.
    pub fn parameter(&self) -> Option<&'static ParamInfo> {
        match self {
            Error::InvalidParameter { field, index, .. } => of_field(field, *index),
            _ => None,
        }
    }
}

/// Every row, in the table's order.
pub fn rows() -> impl Iterator<Item = &'static ParamInfo> {
    GROUPS.iter().flat_map(|g| g.iter())
}

/// The number of rows.
pub fn count() -> usize {
    GROUPS.iter().map(|g| g.len()).sum()
}

/// Row `index` of [`rows`], if there is one.
pub fn at(index: usize) -> Option<&'static ParamInfo> {
    rows().nth(index)
}

/// The rows whose value in `p` is not their default.
pub fn non_default(p: &Params) -> impl Iterator<Item = &'static ParamInfo> + '_ {
    rows().filter(move |r| r.get(p) != r.default_value())
}

/// The row of `path` (or of an alias), if any. Never allocates.
pub fn find(path: &str) -> Option<&'static ParamInfo> {
    rows().find(|r| r.is(path))
}

/// The row of a [`Params`] field and element, as the engine's errors name
/// them (`index` `None` on an array: its first element).
pub fn of_field(field: &str, index: Option<usize>) -> Option<&'static ParamInfo> {
    let mut same = rows().filter(move |r| r.field == field);
    let first = same.next()?;
    if first.index == index || index.is_none() {
        return Some(first);
    }
    same.find(|r| r.index == index)
}

impl Params {
    /// The value of the parameter at `path` ([`Error::UnknownParameter`] if
    /// no row has it). Real-time safe.
    pub fn get(&self, path: &str) -> Result<f64> {
        find(path)
            .map(|r| r.get(self))
            .ok_or(Error::UnknownParameter)
    }

    /// Sets the parameter at `path` (see [`ParamInfo::set`]). Real-time safe.
    pub fn set(&mut self, path: &str, value: f64) -> Result<()> {
        find(path).ok_or(Error::UnknownParameter)?.set(self, value)
    }
}

pub(super) const fn c(s: &'static str) -> &'static CStr {
    match CStr::from_bytes_with_nul(s.as_bytes()) {
        Ok(c) => c,
        Err(_) => panic!("a table string must not contain NUL"),
    }
}

const INF: f64 = f64::INFINITY;

macro_rules! row {
    (@make $kind:ident, $path:expr, [$($alias:expr),*], $unit:expr, $min:expr, $max:expr, $doc:expr,
     $field:ident $([$i:literal])?, $get:expr, $set:expr) => {
        ParamInfo {
            path: $path,
            aliases: &[$($alias),*],
            unit: $unit,
            doc: $doc,
            min: $min,
            max: $max,
            kind: ParamKind::$kind,
            live: true,
            field: stringify!($field),
            index: {
                #[allow(unused_mut, unused_assignments)]
                let mut i = None;
                $(i = Some($i);)?
                i
            },
            c_path: c(concat!($path, "\0")),
            c_unit: c(concat!($unit, "\0")),
            c_doc: c(concat!($doc, "\0")),
            c_aliases: &[$(c(concat!($alias, "\0"))),*],
            get: $get,
            set: $set,
        }
    };
    (number $path:expr, $field:ident $([$i:literal])?, $unit:literal, $min:expr, $max:expr,
     $doc:literal $(, alias $alias:literal)*) => {
        row!(@make Number, $path, [$($alias),*], $unit, $min, $max, $doc, $field $([$i])?,
             |p| p.$field $([$i])?, |p, v| p.$field $([$i])? = v)
    };
    (flag $path:literal, $field:ident, $doc:literal) => {
        row!(@make Flag, $path, [], "", 0.0, 1.0, $doc, $field,
             |p| if p.$field { 1.0 } else { 0.0 }, |p, v| p.$field = v != 0.0)
    };
}

/// Six rows for the compliance frame's axes, `group/trans_x[suffix]` to
/// `group/rot_z[suffix]`, with a linear and an angular unit.
macro_rules! axes {
    ($group:literal, $suffix:literal, $field:ident, $lin:literal, $ang:literal, $doc:literal) => {
        &[
            row!(number concat!($group, "/trans_x", $suffix), $field[0], $lin, 0.0, INF, $doc),
            row!(number concat!($group, "/trans_y", $suffix), $field[1], $lin, 0.0, INF, $doc),
            row!(number concat!($group, "/trans_z", $suffix), $field[2], $lin, 0.0, INF, $doc),
            row!(number concat!($group, "/rot_x", $suffix), $field[3], $ang, 0.0, INF, $doc),
            row!(number concat!($group, "/rot_y", $suffix), $field[4], $ang, 0.0, INF, $doc),
            row!(number concat!($group, "/rot_z", $suffix), $field[5], $ang, 0.0, INF, $doc),
        ]
    };
}

/// Three rows `group` + `x`, `y`, `z` (or the three names given) of the
/// elements `i`, `i + 1`, `i + 2` of one field.
macro_rules! xyz {
    ($group:literal, $field:ident, $unit:literal, $min:expr, $max:expr, $doc:literal) => {
        xyz!($group, ["x", "y", "z"], $field[0, 1, 2], $unit, $min, $max, $doc)
    };
    ($group:literal, [$a:literal, $b:literal, $c:literal], $field:ident[$i:literal, $j:literal, $k:literal],
     $unit:literal, $min:expr, $max:expr, $doc:literal) => {
        [
            row!(number concat!($group, $a), $field[$i], $unit, $min, $max, $doc),
            row!(number concat!($group, $b), $field[$j], $unit, $min, $max, $doc),
            row!(number concat!($group, $c), $field[$k], $unit, $min, $max, $doc),
        ]
    };
}

/// The table, in groups (the order of docs/parameters.md).
static GROUPS: &[&[ParamInfo]] = &[
    axes!(
        "stiffness",
        "",
        stiffness,
        "N/m",
        "N m/rad",
        "Stiffness of the virtual spring (eq. 2), compliance frame axes"
    ),
    axes!(
        "damping",
        "",
        damping,
        "N s/m",
        "N m s/rad",
        "Damping of the virtual damper (eq. 3)"
    ),
    axes!(
        "pd_gains",
        "/p",
        pd_p,
        "",
        "",
        "Proportional gain k_p of the PD controller on the net wrench (eq. 13)"
    ),
    axes!(
        "pd_gains",
        "/d",
        pd_d,
        "s",
        "s",
        "Derivative gain k_d of eq. 13"
    ),
    &[
        row!(number "pd_d_filter_time", pd_d_filter_time, "s", 0.0, INF,
             "Time constant of the low-pass filter on the net wrench's derivative"),
        row!(number "solver/error_scale", error_scale, "", 0.0, INF,
             "Scales the net wrench before the PD controller (FZI solver/error_scale)"),
        row!(@make Count, "solver/iterations", [], "", 0.0, 10000.0,
             "Internal steps per update when > 0 (FZI solver/iterations); 0: steps at internal_rate",
             solver_iterations, |p| f64::from(p.solver_iterations),
             |p, v| p.solver_iterations = v as u32),
        row!(number "internal_rate", internal_rate, "Hz", 0.0, 100000.0,
             "Rate of the virtual model's internal steps (> 0)"),
        row!(number "link_mass", link_mass, "kg", 0.0, INF,
             "Mass of every moving link of the virtual model (> 0; Section III-B)",
             alias "solver/forward_dynamics/link_mass"),
        row!(number "end_effector/mass", end_effector_mass, "kg", 0.0, INF,
             "End-effector mass m of the virtual model (eq. 7; > 0)"),
    ],
    &xyz!("end_effector/inertia/", ["xx", "yy", "zz"], end_effector_inertia[0, 1, 2],
          "kg m^2", 0.0, INF,
          "End-effector inertia I about the compliance point, compliance axes (positive definite)"),
    &xyz!("end_effector/inertia/", ["xy", "xz", "yz"], end_effector_inertia[3, 4, 5],
          "kg m^2", -INF, INF, "Off-diagonal element of the end-effector inertia tensor"),
    &[
        row!(number "nullspace_damping", nullspace_damping, "N m s/rad", 0.0, INF,
             "Joint damping of the virtual model, implicit (Section III-B)",
             alias "nullspace/damping"),
        row!(number "nullspace/stiffness", nullspace_stiffness, "N m/rad", 0.0, INF,
             "Stiffness of the null-space posture spring (0: off; chains of more than 6 joints)"),
        row!(flag "exact_force_control", exact_force_control,
             "Remove the spring's part along the target wrench (eqs. 9-12)"),
        row!(flag "hand_frame_control", hand_frame_control,
             "The target wrench is in the compliance frame (else the base frame)"),
        row!(flag "sync_to_measured", sync_to_measured,
             "Take the virtual model's kinematics at the measured joints"),
        row!(flag "invert_sensor_wrench", invert_sensor_wrench,
             "Negate the sensor wrench (a sensor that reports the wrench it exerts)"),
        row!(number "resync_tolerance", resync_tolerance, "rad or m", 0.0, INF,
             "A measured joint this far from the virtual one restarts the controller there (> 0; inf: never)"),
        row!(number "joint_limit_tolerance", joint_limit_tolerance, "rad or m", 0.0, INF,
             "How far past its position limits a measured joint is still taken as true"),
        row!(number "max_period", max_period, "s", 0.0, 1.0,
             "Longest period an update accepts (> 0); a longer one is rejected"),
        row!(number "max_joint_velocity", max_joint_velocity, "rad/s or m/s", 0.0, INF,
             "Joint velocity limit on top of the URDF's (> 0; inf: none)"),
        row!(number "max_joint_acceleration", max_joint_acceleration, "rad/s^2 or m/s^2", 0.0, INF,
             "Joint acceleration limit on top of the URDF's (> 0; inf: none)"),
        row!(number "twist_timeout", twist_timeout, "s", 0.0, INF,
             "How long a target twist moves the target after it was set (the dead-man; > 0)"),
    ],
    &[
        row!(number "tool/mass", tool_mass, "kg", 0.0, INF,
             "Mass of the tool below the sensor, for gravity compensation (0: off)"),
        row!(number "tool/inertia_compensation", tool_inertia_compensation, "", 0.0, 1.0,
             "Share of the tool's inertial force removed from the sensor reading"),
    ],
    &xyz!(
        "tool/com_",
        tool_com,
        "m",
        -INF,
        INF,
        "Centre of mass of the tool in the sensor frame"
    ),
    &xyz!(
        "gravity/",
        gravity,
        "m/s^2",
        -INF,
        INF,
        "Gravity in the base frame, for the tool's weight only"
    ),
    &[
        row!(number "limits/linear_velocity", max_cartesian_velocity[0], "m/s", 0.0, INF,
             "Speed limit of the compliance frame (0 or inf: none)"),
        row!(number "limits/angular_velocity", max_cartesian_velocity[1], "rad/s", 0.0, INF,
             "Turn rate limit of the compliance frame (0 or inf: none)"),
        row!(number "limits/spring_force", max_spring_wrench[0], "N", 0.0, INF,
             "Largest spring force, direction kept (0 or inf: none)"),
        row!(number "limits/spring_torque", max_spring_wrench[1], "N m", 0.0, INF,
             "Largest spring torque, direction kept (0 or inf: none)"),
        row!(flag "workspace/enabled", workspace_enabled,
             "The compliance frame's origin cannot leave the workspace box"),
    ],
    &xyz!(
        "workspace/min_",
        workspace_min,
        "m",
        -INF,
        INF,
        "Lower corner of the workspace box, base frame (finite)"
    ),
    &xyz!(
        "workspace/max_",
        workspace_max,
        "m",
        -INF,
        INF,
        "Upper corner of the workspace box, base frame (finite, above the lower)"
    ),
    &[
        row!(flag "stabilizer/enabled", stabilizer_enabled,
             "Raise the damping along axes in contact with a surface too stiff for the loop's delay"),
        row!(number "stabilizer/margin", stabilizer_margin, "", 1.0, INF,
             "Margin over the edge of stability: the damping asked is margin * 2 k T / pi"),
        row!(number "stabilizer/relax_time", stabilizer_relax_time, "s", 0.0, INF,
             "Time constant of the damping's return once the contact is gone, or while it moves softer (> 0)"),
        row!(number "stabilizer/loop_delay", stabilizer_loop_delay, "s", 0.0, 1.0,
             "Delay of the loop: dead time, servo lag, hold (0: estimated from the measured lag)"),
        row!(number "stabilizer/force_noise", stabilizer_force_noise, "N", 0.0, INF,
             "Force changes within this are not taken as contact"),
        row!(number "stabilizer/torque_noise", stabilizer_torque_noise, "N m", 0.0, INF,
             "Torque changes within this are not taken as contact"),
        row!(number "stabilizer/max_scale", stabilizer_max_scale, "", 1.0, INF,
             "Largest factor the stabilizer raises a damping by"),
    ],
    &[
        row!(number "sensor_loss/fade_time", sensor_loss_fade_time, "s", 0.0, 10.0,
             "After the sensor is lost, the time the drives acting then (its last wrench, the target wrench, the spring) take to fade out (0: at once)"),
    ],
];
