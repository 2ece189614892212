//! Reading: the FZI compliance controllers of a ROS 1 or ROS 2 YAML and
//! their gains.

use serde_norway::Value;

use super::{AXES, FziController};
use crate::fzi::{self, FziGains};

pub(crate) fn number(v: &Value, path: &str) -> Result<f64, String> {
    v.as_f64()
        .or_else(|| v.as_i64().map(|i| i as f64))
        .ok_or_else(|| format!("`{path}` must be a number"))
}

pub(crate) fn get<'a>(v: &'a Value, path: &[&str]) -> Option<&'a Value> {
    path.iter().try_fold(v, |v, k| v.get(*k))
}

/// Whether `node` is an FZI compliance controller's parameters.
pub(crate) fn is_compliance(node: &Value) -> bool {
    let typed = node
        .get("type")
        .and_then(Value::as_str)
        .is_some_and(|t| t.contains("CartesianComplianceController"));
    typed || (node.get("stiffness").is_some() && node.get("end_effector_link").is_some())
}

/// The compliance controllers of an FZI YAML (or the one named).
pub fn read(yaml: &str, controller: Option<&str>) -> Result<Vec<FziController>, String> {
    let root: Value = serde_norway::from_str(yaml).map_err(|e| format!("not valid YAML: {e}"))?;
    let Value::Mapping(top) = &root else {
        return Err("the file is not a mapping of controllers".to_owned());
    };
    let mut found = Vec::new();
    for (key, value) in top {
        let Some(name) = key.as_str() else { continue };
        // ROS 2: `name: {ros__parameters: {...}}`.
        let (node, ros2) = match value.get("ros__parameters") {
            Some(p) => (p, true),
            None => (value, false),
        };
        if controller.is_some_and(|c| c != name) || !is_compliance(node) {
            continue;
        }
        found.push(FziController {
            name: name.to_owned(),
            node: node.clone(),
            ros2,
            gains: gains(node, ros2).map_err(|e| format!("{name}: {e}"))?,
        });
    }
    match (found.is_empty(), controller) {
        (true, Some(c)) => Err(format!("no compliance controller `{c}` in the file")),
        (true, None) => Err("no FZI compliance controller in the file (a `type` with \
                             CartesianComplianceController, or `stiffness` and `end_effector_link`)"
            .to_owned()),
        _ => Ok(found),
    }
}

pub(crate) fn gains(node: &Value, ros2: bool) -> Result<FziGains, String> {
    let mut g = FziGains {
        stiffness: [0.0; 6],
        p: [0.0; 6],
        d: [0.0; 6],
        error_scale: 1.0,
        iterations: if ros2 { 1 } else { 10 },
        link_mass: fzi::DEFAULT_LINK_MASS,
    };
    for (i, axis) in AXES.iter().enumerate() {
        let k = get(node, &["stiffness", axis])
            .ok_or_else(|| format!("`stiffness/{axis}` is missing"))?;
        g.stiffness[i] = number(k, &format!("stiffness/{axis}"))?;
        let p = get(node, &["pd_gains", axis, "p"])
            .ok_or_else(|| format!("`pd_gains/{axis}/p` is missing"))?;
        g.p[i] = number(p, &format!("pd_gains/{axis}/p"))?;
        if let Some(d) = get(node, &["pd_gains", axis, "d"]) {
            g.d[i] = number(d, &format!("pd_gains/{axis}/d"))?;
        }
        let valid =
            |x: f64, positive: bool| x.is_finite() && if positive { x > 0.0 } else { x >= 0.0 };
        if !(valid(g.stiffness[i], true) && valid(g.p[i], true) && valid(g.d[i], false)) {
            return Err(format!(
                "`stiffness/{axis}` and `pd_gains/{axis}/p` must be > 0, `d` >= 0"
            ));
        }
    }
    if let Some(v) = get(node, &["solver", "error_scale"]) {
        g.error_scale = number(v, "solver/error_scale")?;
    }
    if let Some(v) = get(node, &["solver", "iterations"]) {
        let n = number(v, "solver/iterations")?;
        if !(1.0..=1000.0).contains(&n) || n.fract() != 0.0 {
            return Err("`solver/iterations` must be a whole number in [1, 1000]".to_owned());
        }
        g.iterations = n as u32;
    }
    if let Some(v) = get(node, &["solver", "forward_dynamics", "link_mass"]) {
        g.link_mass = number(v, "solver/forward_dynamics/link_mass")?;
    }
    if !(g.error_scale > 0.0
        && g.error_scale.is_finite()
        && g.link_mass > 0.0
        && g.link_mass.is_finite())
    {
        return Err(
            "`solver/error_scale` and `solver/forward_dynamics/link_mass` must be > 0".to_owned(),
        );
    }
    Ok(g)
}
