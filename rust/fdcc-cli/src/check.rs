//! `fdcc check-urdf`: what the engine makes of a URDF.

use std::fmt::Write as _;

use fdcc::{JointKind, Model};

/// The root link and the leaf links of a URDF tree.
fn tree_ends(robot: &urdf_rs::Robot) -> (Vec<String>, Vec<String>) {
    let children: Vec<&str> = robot.joints.iter().map(|j| j.child.link.as_str()).collect();
    let parents: Vec<&str> = robot
        .joints
        .iter()
        .map(|j| j.parent.link.as_str())
        .collect();
    let roots = robot
        .links
        .iter()
        .filter(|l| !children.contains(&l.name.as_str()))
        .map(|l| l.name.clone())
        .collect();
    let leaves = robot
        .links
        .iter()
        .filter(|l| !parents.contains(&l.name.as_str()))
        .map(|l| l.name.clone())
        .collect();
    (roots, leaves)
}

fn limit(v: f64) -> String {
    if v.is_finite() {
        format!("{v:.4}")
    } else {
        "none".to_owned()
    }
}

/// A report of the chain from `base` to `tip` (defaults: the root link and
/// the only leaf), or an error that says what is wrong with the file.
pub fn check(xml: &str, base: Option<&str>, tip: Option<&str>) -> Result<String, String> {
    let robot = urdf_rs::read_from_string(xml).map_err(|e| format!("malformed URDF: {e}"))?;
    let (roots, leaves) = tree_ends(&robot);
    let base = match base {
        Some(b) => b.to_owned(),
        None if roots.len() == 1 => roots[0].clone(),
        None => {
            return Err(format!(
                "give --base: the URDF has {} root links ({})",
                roots.len(),
                roots.join(", ")
            ));
        }
    };
    let tip = match tip {
        Some(t) => t.to_owned(),
        None if leaves.len() == 1 => leaves[0].clone(),
        None => {
            return Err(format!(
                "give --tip: the URDF has several leaf links ({})",
                leaves.join(", ")
            ));
        }
    };
    let model = Model::from_urdf(xml, &base, &tip).map_err(|e| e.to_string())?;
    let mut s = String::new();
    let _ = writeln!(
        s,
        "robot `{}`: chain {} -> {}, {} moving joints",
        robot.name,
        base,
        tip,
        model.dof()
    );
    let _ = writeln!(s, "joints (chain order):");
    for (i, j) in model.joints().iter().enumerate() {
        let kind = match j.kind {
            JointKind::Revolute if j.has_position_limits() => "revolute",
            JointKind::Revolute => "continuous",
            JointKind::Prismatic => "prismatic",
        };
        let _ = writeln!(
            s,
            "  {i}: {:<24} {:<10} axis [{:+.3} {:+.3} {:+.3}]  lower {}  upper {}  velocity {}  acceleration {}",
            j.name,
            kind,
            j.axis.x,
            j.axis.y,
            j.axis.z,
            limit(j.lower),
            limit(j.upper),
            limit(j.max_velocity),
            limit(j.max_acceleration)
        );
    }
    let _ = writeln!(
        s,
        "frames on the chain (usable as compliance and sensor links):"
    );
    for f in model.frames() {
        let after = f.body.map_or_else(
            || "fixed to the base".to_owned(),
            |b| format!("after joint {b}"),
        );
        let _ = writeln!(s, "  {:<28} {after}", f.name);
    }
    Ok(s)
}
