//! Parameters from YAML with the ROS controllers' names (the FZI
//! `cartesian_controllers` names plus the FDCC additions), so one file tunes
//! both the simulation and the robot. The file may hold the parameters at
//! its top level or inside one controller namespace (a mapping with `type`).

use serde_norway::Value;

use fdcc::Params;

/// Links named by a controller YAML, if any.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Links {
    /// `robot_base_link`.
    pub base: Option<String>,
    /// `end_effector_link`.
    pub tip: Option<String>,
    /// `compliance_ref_link`.
    pub compliance: Option<String>,
    /// `ft_sensor_ref_link`.
    pub sensor: Option<String>,
}

const AXES: [&str; 6] = ["trans_x", "trans_y", "trans_z", "rot_x", "rot_y", "rot_z"];
/// Keys a ROS controller YAML has that the simulation does not use.
const ROS_ONLY: [&str; 5] = [
    "type",
    "joints",
    "target_frame_topic",
    "publish_rate",
    "ft_sensor_wrench_topic",
];

fn number(v: &Value, path: &str) -> Result<f64, String> {
    match v {
        Value::Number(n) => n
            .as_f64()
            .ok_or_else(|| format!("`{path}` is not a number")),
        _ => Err(format!("`{path}` must be a number")),
    }
}

fn flag(v: &Value, path: &str) -> Result<bool, String> {
    v.as_bool()
        .ok_or_else(|| format!("`{path}` must be true or false"))
}

fn text(v: &Value, path: &str) -> Result<String, String> {
    v.as_str()
        .map(str::to_owned)
        .ok_or_else(|| format!("`{path}` must be a string"))
}

fn entries<'a>(v: &'a Value, path: &str) -> Result<Vec<(String, &'a Value)>, String> {
    let Value::Mapping(m) = v else {
        return Err(format!("`{path}` must be a mapping"));
    };
    m.iter()
        .map(|(k, v)| {
            k.as_str()
                .map(|k| (k.to_owned(), v))
                .ok_or_else(|| format!("`{path}` has a non-string key"))
        })
        .collect()
}

/// Reads a 6-axis group like `stiffness: {trans_x: 500, ...}`.
fn axes(v: &Value, path: &str, out: &mut [f64; 6]) -> Result<(), String> {
    for (key, value) in entries(v, path)? {
        let i = AXES.iter().position(|a| *a == key).ok_or_else(|| {
            format!(
                "unknown key `{path}/{key}` (expected one of {})",
                AXES.join(", ")
            )
        })?;
        out[i] = number(value, &format!("{path}/{key}"))?;
    }
    Ok(())
}

/// Parses the YAML text into parameters (starting from the defaults) and
/// links; every unknown key is an error that names it.
pub fn parse(yaml: &str) -> Result<(Params, Links), String> {
    let root: Value = serde_norway::from_str(yaml).map_err(|e| format!("not valid YAML: {e}"))?;
    let mut node = &root;
    // A single controller namespace: `my_controller: {type: ..., ...}`.
    if let Value::Mapping(m) = &root
        && m.len() == 1
        && let Some((_, inner)) = m.iter().next()
        && inner.get("type").is_some()
    {
        node = inner;
    }
    let mut p = Params::default();
    let mut links = Links::default();
    for (key, v) in entries(node, "")? {
        let k = key.as_str();
        match k {
            "robot_base_link" => links.base = Some(text(v, k)?),
            "end_effector_link" => links.tip = Some(text(v, k)?),
            "compliance_ref_link" => links.compliance = Some(text(v, k)?),
            "ft_sensor_ref_link" => links.sensor = Some(text(v, k)?),
            "stiffness" => axes(v, k, &mut p.stiffness)?,
            "damping" => axes(v, k, &mut p.damping)?,
            "pd_gains" => {
                for (axis, gains) in entries(v, k)? {
                    let i = AXES
                        .iter()
                        .position(|a| *a == axis)
                        .ok_or_else(|| format!("unknown key `pd_gains/{axis}`"))?;
                    for (g, value) in entries(gains, &format!("pd_gains/{axis}"))? {
                        let path = format!("pd_gains/{axis}/{g}");
                        match g.as_str() {
                            "p" => p.pd_p[i] = number(value, &path)?,
                            "d" => p.pd_d[i] = number(value, &path)?,
                            _ => return Err(format!("unknown key `{path}` (expected p or d)")),
                        }
                    }
                }
            }
            "solver" => {
                for (s, value) in entries(v, k)? {
                    let path = format!("solver/{s}");
                    match s.as_str() {
                        "iterations" => {
                            let n = number(value, &path)?;
                            if n < 0.0 || n.fract() != 0.0 || n > f64::from(u32::MAX) {
                                return Err(format!("`{path}` must be a whole number >= 0"));
                            }
                            p.solver_iterations = n as u32;
                        }
                        "error_scale" => p.error_scale = number(value, &path)?,
                        "publish_state_feedback" => {}
                        // FZI's name of link_mass, as the ROS controllers read it.
                        "forward_dynamics" => {
                            for (f, x) in entries(value, &path)? {
                                match f.as_str() {
                                    "link_mass" => {
                                        p.link_mass = number(x, &format!("{path}/link_mass"))?
                                    }
                                    _ => return Err(format!("unknown key `{path}/{f}`")),
                                }
                            }
                        }
                        _ => return Err(format!("unknown key `{path}`")),
                    }
                }
            }
            "end_effector" => {
                for (s, value) in entries(v, k)? {
                    match s.as_str() {
                        "mass" => p.end_effector_mass = number(value, "end_effector/mass")?,
                        "inertia" => {
                            let names = ["xx", "yy", "zz", "xy", "xz", "yz"];
                            for (e, x) in entries(value, "end_effector/inertia")? {
                                let i = names.iter().position(|n| *n == e).ok_or_else(|| {
                                    format!("unknown key `end_effector/inertia/{e}`")
                                })?;
                                p.end_effector_inertia[i] =
                                    number(x, &format!("end_effector/inertia/{e}"))?;
                            }
                        }
                        _ => return Err(format!("unknown key `end_effector/{s}`")),
                    }
                }
            }
            "gravity" => {
                for (s, value) in entries(v, k)? {
                    let i = ["x", "y", "z"]
                        .iter()
                        .position(|n| *n == s)
                        .ok_or_else(|| format!("unknown key `gravity/{s}`"))?;
                    p.gravity[i] = number(value, &format!("gravity/{s}"))?;
                }
            }
            "tool" => {
                for (s, value) in entries(v, k)? {
                    let path = format!("tool/{s}");
                    match s.as_str() {
                        "mass" => p.tool_mass = number(value, &path)?,
                        "com_x" => p.tool_com[0] = number(value, &path)?,
                        "com_y" => p.tool_com[1] = number(value, &path)?,
                        "com_z" => p.tool_com[2] = number(value, &path)?,
                        _ => return Err(format!("unknown key `{path}`")),
                    }
                }
            }
            "link_mass" => p.link_mass = number(v, k)?,
            "exact_force_control" => p.exact_force_control = flag(v, k)?,
            "hand_frame_control" => p.hand_frame_control = flag(v, k)?,
            "nullspace_damping" => p.nullspace_damping = number(v, k)?,
            "internal_rate" => p.internal_rate = number(v, k)?,
            "sync_to_measured" => p.sync_to_measured = flag(v, k)?,
            "resync_tolerance" => p.resync_tolerance = number(v, k)?,
            "joint_limit_tolerance" => p.joint_limit_tolerance = number(v, k)?,
            "max_period" => p.max_period = number(v, k)?,
            "max_joint_velocity" => p.max_joint_velocity = number(v, k)?,
            "max_joint_acceleration" => p.max_joint_acceleration = number(v, k)?,
            "invert_sensor_wrench" => p.invert_sensor_wrench = flag(v, k)?,
            "pd_d_filter_time" => p.pd_d_filter_time = number(v, k)?,
            "nullspace" => {
                for (s, value) in entries(v, k)? {
                    match s.as_str() {
                        "stiffness" => {
                            p.nullspace_stiffness = number(value, "nullspace/stiffness")?;
                        }
                        // The rest posture is the start posture here.
                        "posture" => {}
                        _ => return Err(format!("unknown key `nullspace/{s}`")),
                    }
                }
            }
            "limits" => {
                for (s, value) in entries(v, k)? {
                    let path = format!("limits/{s}");
                    let x = number(value, &path)?;
                    match s.as_str() {
                        "linear_velocity" => p.max_cartesian_velocity[0] = x,
                        "angular_velocity" => p.max_cartesian_velocity[1] = x,
                        "spring_force" => p.max_spring_wrench[0] = x,
                        "spring_torque" => p.max_spring_wrench[1] = x,
                        _ => return Err(format!("unknown key `{path}`")),
                    }
                }
            }
            "workspace" => {
                for (s, value) in entries(v, k)? {
                    let path = format!("workspace/{s}");
                    let axis = |c: char| ["x", "y", "z"].iter().position(|n| n.starts_with(c));
                    match (s.as_str(), s.chars().last().and_then(axis)) {
                        ("enabled", _) => p.workspace_enabled = flag(value, &path)?,
                        (m, Some(i)) if m.len() == 5 && m.starts_with("min_") => {
                            p.workspace_min[i] = number(value, &path)?;
                        }
                        (m, Some(i)) if m.len() == 5 && m.starts_with("max_") => {
                            p.workspace_max[i] = number(value, &path)?;
                        }
                        _ => return Err(format!("unknown key `{path}`")),
                    }
                }
            }
            "twist_timeout" => p.twist_timeout = number(v, k)?,
            "tcp_offset" => p.tcp_offset = tcp_offset(v)?,
            _ if ROS_ONLY.contains(&k) => {}
            _ => return Err(format!("unknown parameter `{k}`")),
        }
    }
    p.validate().map_err(|e| e.to_string())?;
    Ok((p, links))
}

/// `tcp_offset: {x, y, z, qx, qy, qz, qw}` (missing entries: identity's).
fn tcp_offset(v: &serde_norway::Value) -> Result<fdcc::Transform, String> {
    let mut t = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0];
    let names = ["x", "y", "z", "qx", "qy", "qz", "qw"];
    for (e, x) in entries(v, "tcp_offset")? {
        let i = names
            .iter()
            .position(|n| *n == e)
            .ok_or_else(|| format!("unknown key `tcp_offset/{e}`"))?;
        t[i] = number(x, &format!("tcp_offset/{e}"))?;
    }
    let [px, py, pz, x, y, z, w] = t;
    fdcc::Transform::from_position_quaternion([px, py, pz], [x, y, z, w], 1e-3)
        .ok_or_else(|| "`tcp_offset`: qx, qy, qz, qw must be a unit quaternion".to_owned())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_fzi_yaml_with_fdcc_additions_parses() {
        let yaml = r#"
my_cartesian_compliance_controller:
  type: "fdcc_controllers/CartesianComplianceController"
  end_effector_link: "tcp"
  robot_base_link: "base_link"
  ft_sensor_ref_link: "sensor_link"
  compliance_ref_link: "tcp"
  target_frame_topic: "target_frame"
  joints: [a, b]
  stiffness: {trans_x: 700, trans_y: 600, trans_z: 500, rot_x: 20, rot_y: 21, rot_z: 22}
  solver: {error_scale: 0.5, iterations: 10}
  pd_gains:
    trans_x: {p: 0.9}
    rot_z: {p: 1.5, d: 0.01}
  gravity: {x: 0, y: 0, z: -9.81}
  tool: {mass: 1.2, com_x: 0.0, com_y: 0.0, com_z: 0.1}
  damping: {trans_x: 900}
  end_effector: {mass: 2.0, inertia: {xx: 0.05, yy: 0.05, zz: 0.05}}
  exact_force_control: true
  nullspace: {stiffness: 0.5}
  limits: {linear_velocity: 0.25, angular_velocity: 0.5, spring_force: 40, spring_torque: 4}
  workspace: {enabled: true, min_x: -1, min_y: -2, min_z: 0.1, max_x: 1, max_y: 2, max_z: 1.5}
  twist_timeout: 0.2
  tcp_offset: {z: 0.1, qz: 0.7071067811865476, qw: 0.7071067811865476}
"#;
        let (p, links) = parse(yaml).unwrap();
        assert_eq!(p.nullspace_stiffness, 0.5);
        assert_eq!(p.max_cartesian_velocity, [0.25, 0.5]);
        assert_eq!(p.max_spring_wrench, [40.0, 4.0]);
        assert!(p.workspace_enabled);
        assert_eq!(
            (p.workspace_min, p.workspace_max),
            ([-1.0, -2.0, 0.1], [1.0, 2.0, 1.5])
        );
        assert_eq!(p.stiffness, [700.0, 600.0, 500.0, 20.0, 21.0, 22.0]);
        assert_eq!((p.error_scale, p.solver_iterations), (0.5, 10));
        assert_eq!((p.pd_p[0], p.pd_p[5], p.pd_d[5]), (0.9, 1.5, 0.01));
        assert_eq!(p.damping[0], 900.0);
        assert_eq!(p.damping[1], Params::default().damping[1]);
        assert_eq!(
            (p.end_effector_mass, p.end_effector_inertia[0]),
            (2.0, 0.05)
        );
        assert_eq!((p.tool_mass, p.tool_com[2]), (1.2, 0.1));
        assert!(p.exact_force_control);
        assert_eq!(links.tip.as_deref(), Some("tcp"));
        assert_eq!(links.sensor.as_deref(), Some("sensor_link"));
    }

    #[test]
    fn mistakes_are_named() {
        for (yaml, needle) in [
            ("stiffness: {trans_q: 1}", "stiffness/trans_q"),
            ("stifness: {trans_x: 1}", "stifness"),
            ("stiffness: {trans_x: -5}", "stiffness[0]"),
            ("pd_gains: {trans_x: {i: 1}}", "pd_gains/trans_x/i"),
            ("exact_force_control: 3", "exact_force_control"),
            ("solver: {iterations: 2.5}", "solver/iterations"),
            ("end_effector: {mass: 0}", "end_effector_mass"),
            ("limits: {linear_speed: 1}", "limits/linear_speed"),
            ("workspace: {min_w: 1}", "workspace/min_w"),
            (
                "workspace: {enabled: true, max_z: -2000}",
                "workspace_max[2]",
            ),
            (": : :", "YAML"),
        ] {
            let e = parse(yaml).unwrap_err();
            assert!(e.contains(needle), "{yaml:?}: {e}");
        }
    }
}
