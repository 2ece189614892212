//! URDF import: the chain between two links of a URDF tree becomes a
//! [`Model`]. XML never reaches the maths; this module is the only place that
//! knows about `urdf-rs`.

use std::collections::HashMap;

use crate::error::{Error, Result};
use crate::model::{Frame, Joint, JointKind, Model};
use crate::spatial::{Mat3, Mat6, Transform, Vec3, rigid_inertia, rpy_to_matrix};

/// Axes shorter than this are rejected as zero.
const MIN_AXIS_NORM: f64 = 1e-12;

impl Model {
    /// Builds the chain from `base_link` down to `tip_link` of the URDF in
    /// `urdf_xml` (the tip strictly below the base).
    ///
    /// Fixed joints on the chain are folded into the next moving joint's
    /// placement (or, after the last moving joint, into the frames of the
    /// links below it); the inertias of links fixed to a body are merged into
    /// that body. Links fixed to the base carry no dynamics. Branches off the
    /// chain are ignored. Axes are normalised. A revolute or prismatic joint
    /// whose `lower` equals its `upper` is taken to have no position limits
    /// (that is what a missing `<limit>` parses to); a velocity limit of 0 or
    /// less means none.
    pub fn from_urdf(urdf_xml: &str, base_link: &str, tip_link: &str) -> Result<Model> {
        let robot =
            urdf_rs::read_from_string(urdf_xml).map_err(|e| Error::MalformedUrdf(e.to_string()))?;
        let links: HashMap<&str, &urdf_rs::Link> =
            robot.links.iter().map(|l| (l.name.as_str(), l)).collect();
        for (name, role) in [(base_link, "base link"), (tip_link, "tip link")] {
            if !links.contains_key(name) {
                return Err(Error::UnknownLink {
                    name: name.to_owned(),
                    role,
                });
            }
        }
        let path = chain_path(&robot, &links, base_link, tip_link)?;

        let mut joints: Vec<Joint> = Vec::new();
        let mut inertias: Vec<Mat6> = Vec::new();
        let mut frames = vec![Frame {
            name: base_link.to_owned(),
            body: None,
            offset: Transform::identity(),
        }];
        // Pose of the current link in the current body's frame (or the base).
        let mut acc = Transform::identity();
        for j in path {
            let origin = joint_origin(j)?;
            match j.joint_type {
                urdf_rs::JointType::Fixed => acc = acc.compose(&origin),
                urdf_rs::JointType::Revolute
                | urdf_rs::JointType::Continuous
                | urdf_rs::JointType::Prismatic => {
                    joints.push(moving_joint(j, acc.compose(&origin))?);
                    inertias.push(Mat6::zeros());
                    acc = Transform::identity();
                }
                urdf_rs::JointType::Floating => return Err(unsupported(j, "floating")),
                urdf_rs::JointType::Planar => return Err(unsupported(j, "planar")),
                urdf_rs::JointType::Spherical => return Err(unsupported(j, "spherical")),
            }
            // Every joint's child link was checked to exist above.
            let Some(child) = links.get(j.child.link.as_str()).copied() else {
                return Err(Error::MalformedUrdf(format!(
                    "link `{}` is not defined",
                    j.child.link
                )));
            };
            let body = joints.len().checked_sub(1);
            if let Some(b) = body {
                inertias[b] += link_inertia(child, &acc)?;
            }
            frames.push(Frame {
                name: child.name.clone(),
                body,
                offset: acc,
            });
        }
        Ok(Model::from_parts(joints, inertias, frames))
    }

    /// The chain from `base_link` to `tip_link`, extended to one of
    /// `links` that hangs below the tip on fixed joints only (a force-torque
    /// sensor or a tool frame mounted below the flange), so that `links`
    /// are on the chain without adding a moving joint. Links that are
    /// elsewhere (not below the tip, or behind a moving joint) leave the
    /// chain as it is; the caller names them ([`Model::frame_id`]).
    pub fn from_urdf_with_links(
        urdf_xml: &str,
        base_link: &str,
        tip_link: &str,
        links: &[&str],
    ) -> Result<Model> {
        let model = Model::from_urdf(urdf_xml, base_link, tip_link)?;
        let holds = |m: &Model| links.iter().all(|l| m.frame_id(l).is_some());
        if holds(&model) {
            return Ok(model);
        }
        for link in links.iter().filter(|l| model.frame_id(l).is_none()) {
            // Not below the tip: the caller reports the link.
            if let Ok(longer) = Model::from_urdf(urdf_xml, base_link, link)
                && longer.dof() == model.dof()
                && holds(&longer)
            {
                return Ok(longer);
            }
        }
        Ok(model)
    }
}

/// The joints from `base_link` down to `tip_link`, base first; every
/// joint's links checked to exist.
fn chain_path<'a>(
    robot: &'a urdf_rs::Robot,
    links: &HashMap<&str, &urdf_rs::Link>,
    base_link: &str,
    tip_link: &str,
) -> Result<Vec<&'a urdf_rs::Joint>> {
    let mut parent_joint: HashMap<&str, &urdf_rs::Joint> = HashMap::new();
    for j in &robot.joints {
        for (link, role) in [(&j.parent.link, "parent"), (&j.child.link, "child")] {
            if !links.contains_key(link.as_str()) {
                return Err(Error::MalformedUrdf(format!(
                    "joint `{}` names {role} link `{link}`, which is not defined",
                    j.name
                )));
            }
        }
        if parent_joint.insert(j.child.link.as_str(), j).is_some() {
            return Err(Error::MalformedUrdf(format!(
                "link `{}` is the child of more than one joint",
                j.child.link
            )));
        }
    }

    // A chain needs a tip strictly below its base: a link is not below
    // itself (the walk below would give a chain without a tip).
    if tip_link == base_link {
        return Err(Error::TipNotBelowBase {
            base: base_link.to_owned(),
            tip: tip_link.to_owned(),
        });
    }
    // Walk up from the tip until the base; the joints come out tip first.
    let mut path = Vec::new();
    let mut link = tip_link;
    while link != base_link {
        match parent_joint.get(link) {
            Some(j) => {
                path.push(*j);
                link = j.parent.link.as_str();
            }
            None => {
                return Err(Error::TipNotBelowBase {
                    base: base_link.to_owned(),
                    tip: tip_link.to_owned(),
                });
            }
        }
        if path.len() > robot.joints.len() {
            return Err(Error::MalformedUrdf("the joints form a cycle".to_owned()));
        }
    }
    path.reverse();
    Ok(path)
}

fn unsupported(j: &urdf_rs::Joint, kind: &'static str) -> Error {
    Error::UnsupportedJoint {
        joint: j.name.clone(),
        kind,
    }
}

fn vec3(v: &urdf_rs::Vec3) -> Vec3 {
    Vec3::new(v[0], v[1], v[2])
}

fn finite(v: &[f64], element: &'static str, name: &str, what: &'static str) -> Result<()> {
    if v.iter().all(|x| x.is_finite()) {
        Ok(())
    } else {
        Err(Error::NonFiniteUrdf {
            element,
            name: name.to_owned(),
            what,
        })
    }
}

fn joint_origin(j: &urdf_rs::Joint) -> Result<Transform> {
    finite(&j.origin.xyz[..], "joint", &j.name, "origin xyz")?;
    finite(&j.origin.rpy[..], "joint", &j.name, "origin rpy")?;
    Ok(Transform::from_xyz_rpy(
        &vec3(&j.origin.xyz),
        &vec3(&j.origin.rpy),
    ))
}

fn moving_joint(j: &urdf_rs::Joint, placement: Transform) -> Result<Joint> {
    finite(&j.axis.xyz[..], "joint", &j.name, "axis")?;
    let axis = vec3(&j.axis.xyz);
    let norm = axis.norm();
    if norm < MIN_AXIS_NORM {
        return Err(Error::ZeroAxis {
            joint: j.name.clone(),
        });
    }
    let lim = &j.limit;
    let invalid = |what| Error::InvalidUrdf {
        element: "joint",
        name: j.name.clone(),
        what,
    };
    // Infinite limits are allowed (URDF 1.2 writes "no limit" that way); NaN is not.
    for v in [lim.lower, lim.upper, lim.velocity, lim.acceleration] {
        if v.is_nan() {
            return Err(Error::NonFiniteUrdf {
                element: "joint",
                name: j.name.clone(),
                what: "limit",
            });
        }
    }
    let (mut lower, mut upper) = (f64::NEG_INFINITY, f64::INFINITY);
    if j.joint_type != urdf_rs::JointType::Continuous && lim.lower != lim.upper {
        if lim.lower > lim.upper {
            return Err(invalid("limit lower is above upper"));
        }
        (lower, upper) = (lim.lower, lim.upper);
    }
    let positive_or_inf = |v: f64| if v > 0.0 { v } else { f64::INFINITY };
    Ok(Joint {
        name: j.name.clone(),
        kind: if j.joint_type == urdf_rs::JointType::Prismatic {
            JointKind::Prismatic
        } else {
            JointKind::Revolute
        },
        axis: axis / norm,
        placement,
        lower,
        upper,
        max_velocity: positive_or_inf(lim.velocity),
        max_acceleration: positive_or_inf(lim.acceleration),
    })
}

/// Spatial inertia of `link` in the frame of the body it is fixed to, where
/// `link_in_body` is the pose of the link frame in that body frame.
fn link_inertia(link: &urdf_rs::Link, link_in_body: &Transform) -> Result<Mat6> {
    let inertial = &link.inertial;
    let i = &inertial.inertia;
    let values = [
        inertial.mass.value,
        i.ixx,
        i.ixy,
        i.ixz,
        i.iyy,
        i.iyz,
        i.izz,
    ];
    finite(&values, "link", &link.name, "inertial mass or inertia")?;
    finite(
        &inertial.origin.xyz[..],
        "link",
        &link.name,
        "inertial origin xyz",
    )?;
    finite(
        &inertial.origin.rpy[..],
        "link",
        &link.name,
        "inertial origin rpy",
    )?;
    if inertial.mass.value < 0.0 {
        return Err(Error::InvalidUrdf {
            element: "link",
            name: link.name.clone(),
            what: "inertial mass is negative",
        });
    }
    let tensor = Mat3::new(
        i.ixx, i.ixy, i.ixz, i.ixy, i.iyy, i.iyz, i.ixz, i.iyz, i.izz,
    );
    // Inertial frame -> link frame -> body frame.
    let r = link_in_body.rot * rpy_to_matrix(&vec3(&inertial.origin.rpy));
    let com = link_in_body.apply_point(&vec3(&inertial.origin.xyz));
    Ok(rigid_inertia(
        inertial.mass.value,
        &com,
        &(r * tensor * r.transpose()),
    ))
}
