//! Parameters from YAML with the ROS controllers' names (the FZI
//! `cartesian_controllers` names plus the FDCC additions), so one file tunes
//! both the simulation and the robot. The file may hold the parameters at
//! its top level or inside one controller namespace (a mapping with `type`).

use serde_norway::Value;

use fdcc::Params;
use fdcc::params::adapter_keys::{self, AdapterKey, KeyDefault, KeyKind};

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

/// Whether `path` is a group of the engine's parameter table or of the
/// adapter keys (a proper prefix of one of their paths).
fn is_group(path: &str) -> bool {
    let prefix = format!("{path}/");
    let table = fdcc::params::table::rows()
        .flat_map(|r| std::iter::once(r.path).chain(r.aliases.iter().copied()));
    table
        .chain(adapter_keys::keys().map(|k| k.path))
        .any(|p| p.starts_with(&prefix))
}

/// Checks an adapter key's value by its row (kind, range, choices), as the
/// ROS adapters do; the simulation does not use these keys.
fn check_key(key: &AdapterKey, v: &Value, path: &str) -> Result<(), String> {
    let named = |why: String| format!("`{path}` {why}");
    let items = || {
        v.as_sequence()
            .filter(|s| !s.is_empty())
            .ok_or_else(|| format!("`{path}` must be a non-empty list"))
    };
    match key.kind {
        KeyKind::Number => key.check_number(number(v, path)?).map_err(named),
        KeyKind::Flag => flag(v, path).map(|_| ()),
        KeyKind::Text => text(v, path).map(|_| ()),
        KeyKind::Choice => key.check_choice(&text(v, path)?).map_err(named),
        KeyKind::TextList => items()?.iter().try_for_each(|x| text(x, path).map(|_| ())),
        KeyKind::NumberList => items()?
            .iter()
            .try_for_each(|x| key.check_number(number(x, path)?).map_err(named)),
    }
}

/// Reads one leaf at `path`: a link, another adapter key (checked, not
/// used), or a row of the engine's parameter table (by its kind).
fn leaf(path: &str, v: &Value, p: &mut Params, links: &mut Links) -> Result<(), String> {
    let link = match path {
        "robot_base_link" => &mut links.base,
        "end_effector_link" => &mut links.tip,
        "compliance_ref_link" => &mut links.compliance,
        "ft_sensor_ref_link" => &mut links.sensor,
        _ => {
            if let Some(key) = adapter_keys::find(path) {
                return check_key(key, v, path);
            }
            let Some(row) = fdcc::params::table::find(path) else {
                let hint = fdcc::params::nearest(path)
                    .map(|p| format!(" (did you mean `{p}`?)"))
                    .unwrap_or_default();
                return Err(if path.contains('/') {
                    format!("unknown key `{path}`{hint}")
                } else {
                    format!("unknown parameter `{path}`{hint}")
                });
            };
            let value = match row.kind {
                fdcc::ParamKind::Flag => f64::from(u8::from(flag(v, path)?)),
                _ => number(v, path)?,
            };
            return row.set(p, value).map_err(|e| format!("`{path}`: {e}"));
        }
    };
    *link = Some(text(v, path)?);
    Ok(())
}

/// The leaves of the mapping `v` at `path` ("" for the top level), by full
/// path, in the order of the file (`tcp_offset` is one leaf).
fn leaves<'a>(path: &str, v: &'a Value, out: &mut Vec<(String, &'a Value)>) -> Result<(), String> {
    for (key, value) in entries(v, path)? {
        let full = if path.is_empty() {
            key
        } else {
            format!("{path}/{key}")
        };
        if full != "tcp_offset" && is_group(&full) {
            leaves(&full, value, out)?;
        } else {
            out.push((full, value));
        }
    }
    Ok(())
}

/// Reads the mapping `v` into `p` and `links`, the table's paths as the ROS
/// controllers read them: an older alias first, so that the path itself
/// wins where both are given.
fn read(v: &Value, p: &mut Params, links: &mut Links) -> Result<(), String> {
    let mut all = Vec::new();
    leaves("", v, &mut all)?;
    let is_alias = |path: &str| fdcc::params::table::find(path).is_some_and(|r| r.path != path);
    all.sort_by_key(|(path, _)| !is_alias(path));
    for (path, value) in all {
        if path == "tcp_offset" {
            p.tcp_offset = tcp_offset(value)?;
        } else {
            leaf(&path, value, p, links)?;
        }
    }
    Ok(())
}

/// Parses the YAML text into parameters (starting from the defaults) and
/// links; every unknown key is an error that names it. A file of several
/// controller namespaces needs [`parse_controller`] and a name.
pub fn parse(yaml: &str) -> Result<(Params, Links), String> {
    parse_controller(yaml, None)
}

/// The controller namespaces of a file (top-level mappings with `type`, as
/// `rosparam load` puts them under the controller manager), by name.
fn controllers(root: &Value) -> Vec<(&str, &Value)> {
    let Value::Mapping(m) = root else {
        return Vec::new();
    };
    m.iter()
        .filter(|(_, v)| v.get("type").is_some())
        .filter_map(|(k, v)| Some((k.as_str()?, v)))
        .collect()
}

/// The names of a YAML text's controller namespaces (what
/// [`parse_controller`] picks from); none for a file of top-level keys.
pub fn controller_names(yaml: &str) -> Result<Vec<String>, String> {
    let root: Value = serde_norway::from_str(yaml).map_err(|e| format!("not valid YAML: {e}"))?;
    Ok(controllers(&root)
        .iter()
        .map(|(n, _)| (*n).to_owned())
        .collect())
}

/// [`parse`] for one controller of the file: `controller` names its
/// namespace. Without a name the file must hold its parameters at the top
/// level or one controller namespace; with several the error lists them.
pub fn parse_controller(yaml: &str, controller: Option<&str>) -> Result<(Params, Links), String> {
    let root: Value = serde_norway::from_str(yaml).map_err(|e| format!("not valid YAML: {e}"))?;
    let found = controllers(&root);
    let names = || found.iter().map(|(n, _)| *n).collect::<Vec<_>>().join(", ");
    let node = match (controller, found.as_slice()) {
        (Some(name), _) => found
            .iter()
            .find(|(n, _)| *n == name)
            .map(|(_, v)| *v)
            .ok_or_else(|| {
                if found.is_empty() {
                    format!("no controller `{name}`: the file holds no controller namespace (a mapping with `type`)")
                } else {
                    format!("no controller `{name}` in the file; it holds {}", names())
                }
            })?,
        // One namespace and nothing beside it; otherwise the top level is
        // read (and an unknown key there is named).
        (None, [(_, only)]) if root.as_mapping().is_some_and(|m| m.len() == 1) => *only,
        (None, [] | [_]) => &root,
        (None, _) => {
            return Err(format!(
                "the file holds several controllers ({}): name one (--controller NAME, or controller= in Python)",
                names()
            ));
        }
    };
    let mut p = Params::default();
    let mut links = Links::default();
    read(node, &mut p, &mut links)?;
    p.validate().map_err(|e| match e.parameter() {
        Some(row) => format!("`{}`: {e}", row.path),
        None => e.to_string(),
    })?;
    Ok((p, links))
}

/// `tcp_offset: {x, y, z, qx, qy, qz, qw}`, the adapter keys
/// `tcp_offset/*` (missing entries: their defaults, the identity's).
fn tcp_offset(v: &serde_norway::Value) -> Result<fdcc::Transform, String> {
    const NAMES: [&str; 7] = ["x", "y", "z", "qx", "qy", "qz", "qw"];
    let key = |name: &str| {
        adapter_keys::find(&format!("tcp_offset/{name}")).expect("tcp_offset's keys are rows")
    };
    let mut t = NAMES.map(|n| match key(n).default {
        KeyDefault::Number(x) => x,
        _ => 0.0,
    });
    for (e, x) in entries(v, "tcp_offset")? {
        let i = NAMES
            .iter()
            .position(|n| *n == e)
            .ok_or_else(|| format!("unknown key `tcp_offset/{e}`"))?;
        let path = format!("tcp_offset/{e}");
        t[i] = number(x, &path)?;
        check_key(key(&e), x, &path)?;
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

    /// Every row of the engine's table is read from its path (and the
    /// aliases from theirs): the reader knows no parameter by itself.
    #[test]
    fn every_row_of_the_table_is_read_by_its_path() {
        for row in fdcc::params::table::rows() {
            let value = row.example_value();
            for path in std::iter::once(row.path).chain(row.aliases.iter().copied()) {
                let text = match row.kind {
                    fdcc::ParamKind::Flag => format!("{}", value == 1.0),
                    _ => format!("{value:?}"),
                };
                // The path as nested YAML mappings.
                let parts: Vec<&str> = path.split('/').collect();
                let mut yaml = String::new();
                for (depth, part) in parts.iter().enumerate() {
                    yaml += &format!("{}{part}:", "  ".repeat(depth));
                    yaml += if depth + 1 == parts.len() { " " } else { "\n" };
                }
                yaml += &text;
                let (p, _) = parse(&yaml).unwrap_or_else(|e| panic!("{path}: {e}\n{yaml}"));
                assert_eq!(row.get(&p), value, "{path}");
            }
        }
    }

    /// Every adapter key passes with its default (or a plausible value) and
    /// is checked by its row: the ROS adapters' keys need no list here.
    #[test]
    fn adapter_keys_pass_and_are_checked_by_their_rows() {
        for key in adapter_keys::keys() {
            let value = match (key.kind, key.default) {
                (_, KeyDefault::Number(x)) => format!("{x:?}"),
                (_, KeyDefault::Flag(b)) => format!("{b}"),
                (_, KeyDefault::Text(t)) if !t.is_empty() => format!("'{t}'"),
                (KeyKind::TextList, _) => "[a, b]".to_owned(),
                (KeyKind::NumberList, _) => "[0.1, 0.2]".to_owned(),
                (KeyKind::Number, _) => "50".to_owned(),
                _ => "'a_link'".to_owned(),
            };
            let parts: Vec<&str> = key.path.split('/').collect();
            let yaml = match parts.as_slice() {
                [one] => format!("{one}: {value}"),
                [group, leaf] => format!("{group}: {{{leaf}: {value}}}"),
                _ => unreachable!("{}", key.path),
            };
            let links = if key.path.ends_with("_link") {
                String::new()
            } else {
                "robot_base_link: base\nend_effector_link: tcp\n".to_owned()
            };
            parse(&format!("{links}{yaml}")).unwrap_or_else(|e| panic!("{}: {e}", key.path));
        }
        for (yaml, needle) in [
            ("publish_rate: 0", "`publish_rate` must be in (0, 10000] Hz"),
            ("publish_rate: fast", "`publish_rate` must be a number"),
            (
                "ft_sensor_averaging: 1",
                "`ft_sensor_averaging` must be true or false",
            ),
            (
                "cycle: sometimes",
                "`cycle` 'sometimes' is not one of timer, joint_states",
            ),
            ("joints: []", "`joints` must be a non-empty list"),
            ("tcp_offset: {x: .inf}", "`tcp_offset/x` must be finite"),
            (
                "ft_sensor_wrench_topic: wrench",
                "unknown parameter `ft_sensor_wrench_topic`",
            ),
            (
                "max_cartesian_velocity: 0.1",
                "unknown parameter `max_cartesian_velocity` (did you mean `limits/linear_velocity`?)",
            ),
            (
                "limits: {linear_velocty: 0.1}",
                "unknown key `limits/linear_velocty` (did you mean `limits/linear_velocity`?)",
            ),
        ] {
            let e = parse(yaml).unwrap_err();
            assert!(e.contains(needle), "{yaml:?}: {e}");
        }
    }

    /// The path wins over its older alias wherever they stand in the file,
    /// as in the ROS controllers; keys only the ROS side reads pass.
    #[test]
    fn the_path_wins_over_its_alias() {
        for yaml in [
            "link_mass: 0.02\nsolver: {forward_dynamics: {link_mass: 0.03}}\nft_sensor_timeout: 0.2",
            "solver: {forward_dynamics: {link_mass: 0.03}}\nlink_mass: 0.02",
        ] {
            let (p, _) = parse(yaml).unwrap();
            assert_eq!(p.link_mass, 0.02, "{yaml}");
        }
    }
}
