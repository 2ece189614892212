//! Writing: the FDCC YAML, every conversion explained, its values taken
//! from the parameter table by path.

use serde_norway::Value;

use super::{AXES, Conversion, FziController, STEP};
use crate::fzi::{self};

/// The FDCC type for an FZI controller type.
pub(crate) fn fdcc_type(fzi_type: Option<&str>) -> &'static str {
    match fzi_type {
        Some(t) if t.starts_with("velocity_controllers/") => {
            "fdcc_controllers/VelocityCartesianComplianceController"
        }
        _ => "fdcc_controllers/CartesianComplianceController",
    }
}

pub(crate) fn fmt(x: f64) -> String {
    // Enough digits to reproduce the fit, none of the noise.
    let s = format!("{x:.6}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s.is_empty() || s == "-" {
        "0".to_owned()
    } else {
        s.to_owned()
    }
}

/// The rows of the parameter table directly under `group` (e.g.
/// `stiffness`, `pd_gains/trans_x`) as one flow mapping of their values in
/// `p`, at `indent`: `  stiffness: {trans_x: 500, ...}`; only those named
/// in `only`, if it is not empty.
pub(crate) fn table_group(p: &fdcc::Params, group: &str, indent: &str, only: &[&str]) -> String {
    let prefix = format!("{group}/");
    let parts: Vec<String> = fdcc::params::table::rows()
        .filter_map(|r| {
            let name = r.path.strip_prefix(&prefix)?;
            let wanted = !name.contains('/') && (only.is_empty() || only.contains(&name));
            wanted.then(|| format!("{name}: {}", fmt(r.get(p))))
        })
        .collect();
    let name = group.rsplit('/').next().unwrap_or(group);
    format!("{indent}{name}: {{{}}}\n", parts.join(", "))
}

/// One row of the parameter table as `  path: value` (a top-level path).
pub(crate) fn table_value(p: &fdcc::Params, path: &str) -> Result<String, String> {
    let value = p.get(path).map_err(|e| format!("{path}: {e}"))?;
    Ok(format!("  {path}: {}\n", fmt(value)))
}

/// The FDCC YAML of one converted controller, every conversion explained.
pub fn to_yaml(
    c: &FziController,
    conv: &Conversion,
    rate: f64,
    command: &str,
) -> Result<String, String> {
    let g = &c.gains;
    let p = &conv.params;
    let mut out = String::new();
    let speedup = f64::from(g.iterations) * fzi::STEP * rate;
    out += &format!(
        "# FDCC parameters for the FZI compliance controller `{}` at {} Hz, written by\n#   {command}\n",
        c.name,
        fmt(rate)
    );
    out += &format!(
        "# FZI's solver advances a fixed {} s of virtual time per iteration whatever the period:\n\
         # iterations: {} at {} Hz runs its model {} times faster than real time, with its velocity\n\
         # scaled by {} after every step (its only damping), error_scale {} and a hard-coded\n\
         # {} kg / {} kg m^2 tip on {} kg links. Per axis, that loop's {} m (rotations: {} rad)\n\
         # step response was simulated at {} Hz; FDCC gets the same stiffness (a push F deflects\n\
         # the tool by F / K in both) and a mass and damper that reach 95 % as fast with the same\n\
         # overshoot:\n",
        fzi::STEP,
        g.iterations,
        fmt(rate),
        fmt(speedup),
        fzi::VELOCITY_FACTOR,
        fmt(g.error_scale),
        fzi::TIP_MASS,
        fzi::TIP_INERTIA,
        fmt(g.link_mass),
        STEP[0],
        STEP[1],
        fmt(rate)
    );
    for (i, f) in conv.fits.iter().enumerate() {
        out += &format!(
            "#   {:7} FZI p {} d {} on {} {}: 95 % in {:.3} s, overshoot {:.1} %  ->  zeta {:.3}, \
             omega {:.1} rad/s\n",
            AXES[i],
            fmt(g.p[i]),
            fmt(g.d[i]),
            fmt(conv.fzi_inertia[i]),
            if i < 3 { "kg" } else { "kg m^2" },
            f.fzi.t95,
            100.0 * f.fzi.overshoot,
            f.zeta,
            f.omega
        );
    }
    out += &format!(
        "# FZI clamps the pose error at {} m and {} rad; limits/spring_force and spring_torque cap\n\
         # FDCC's spring at the same force and torque.\n",
        fzi::ERROR_CLAMP[0],
        fzi::ERROR_CLAMP[1]
    );
    for w in &conv.warnings {
        out += &format!("# WARNING: {w}\n");
    }
    out += &format!("{}:\n", c.name);
    out += &format!(
        "  type: \"{}\"\n",
        fdcc_type(c.node.get("type").and_then(Value::as_str))
    );
    // Frames, joints, topics and the rest carry over as they are.
    if let Value::Mapping(m) = &c.node {
        for (k, v) in m {
            let Some(key) = k.as_str() else { continue };
            if matches!(
                key,
                "type"
                    | "stiffness"
                    | "damping"
                    | "pd_gains"
                    | "solver"
                    | "end_effector"
                    | "limits"
            ) {
                continue;
            }
            let mut one = serde_norway::Mapping::new();
            one.insert(k.clone(), v.clone());
            let text = serde_norway::to_string(&Value::Mapping(one)).map_err(|e| e.to_string())?;
            for line in text.lines() {
                out += &format!("  {line}\n");
            }
        }
    }
    out += "  # kept from FZI: the deflection under a push is F / K\n";
    out += &table_group(p, "stiffness", "  ", &[]);
    out += "  # 2 zeta K / omega: FDCC's damper stands for FZI's velocity factor and PD\n";
    out += &table_group(p, "damping", "  ", &[]);
    out += "  # apparent mass K / omega^2 = (m (1 + p) + links) / p (F_in of eq. 8 counts m once\n";
    out += "  # more); x sets m at p = 1, y and z their pd_gains\n";
    out += &format!("  end_effector:\n    mass: {}\n", fmt(p.end_effector_mass));
    out += &table_group(p, "end_effector/inertia", "    ", &[]);
    out += "  pd_gains:\n";
    for axis in AXES {
        out += &table_group(p, &format!("pd_gains/{axis}"), "    ", &[]);
    }
    out += "  # FDCC steps in real time, 20 steps or more per natural period; no iteration count\n";
    out += &table_group(p, "solver", "  ", &[]);
    out += &table_value(p, "internal_rate")?;
    out += "  # two orders of magnitude below the end effector\n";
    out += &table_value(p, "link_mass")?;
    out += &table_group(p, "limits", "  ", &["spring_force", "spring_torque"]);
    Ok(out)
}
