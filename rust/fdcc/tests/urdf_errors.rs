//! The URDF importer's errors: each bad input gets its own, specific message.

#![allow(clippy::unwrap_used)] // tests fail loudly on purpose

use fdcc::{Error, Model};

fn chain(joint_type: &str, axis: &str, origin: &str) -> String {
    format!(
        r#"<robot name="r">
  <link name="base_link"/>
  <joint name="j1" type="{joint_type}"><parent link="base_link"/><child link="l1"/>
    <origin {origin}/><axis xyz="{axis}"/><limit lower="-1" upper="1" velocity="1" effort="1"/></joint>
  <link name="l1"/>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="tip"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1" velocity="1" effort="1"/></joint>
  <link name="tip"/>
  <link name="elsewhere"/>
  <joint name="side" type="fixed"><parent link="base_link"/><child link="elsewhere"/></joint>
</robot>"#
    )
}

fn ok_chain() -> String {
    chain("revolute", "0 0 1", r#"xyz="0 0 0.1""#)
}

fn err(xml: &str, base: &str, tip: &str) -> Error {
    Model::from_urdf(xml, base, tip).expect_err("must be rejected")
}

#[test]
fn a_good_chain_loads() {
    let m = Model::from_urdf(&ok_chain(), "base_link", "tip").unwrap();
    assert_eq!(m.dof(), 2);
    assert_eq!(m.base_name(), "base_link");
    assert_eq!(m.tip_name(), "tip");
}

#[test]
fn malformed_xml_is_reported() {
    for bad in [
        "",
        "not xml at all",
        "<robot name=\"r\"><link name=\"a\"></robot>",
        "<robot><joint/></robot>",
    ] {
        let e = err(bad, "base_link", "tip");
        assert!(matches!(e, Error::MalformedUrdf(_)), "{bad:?} gave {e:?}");
        assert!(e.to_string().starts_with("malformed URDF"));
    }
}

#[test]
fn unknown_links_name_the_link_and_its_role() {
    let e = err(&ok_chain(), "nope", "tip");
    assert_eq!(
        e.to_string(),
        "unknown link `nope` (given as the base link)"
    );
    let e = err(&ok_chain(), "base_link", "tool9");
    assert_eq!(
        e.to_string(),
        "unknown link `tool9` (given as the tip link)"
    );
}

#[test]
fn tip_not_below_base_is_reported() {
    let e = err(&ok_chain(), "tip", "base_link");
    assert_eq!(
        e,
        Error::TipNotBelowBase {
            base: "tip".into(),
            tip: "base_link".into()
        }
    );
    // Nor is a link below itself (a chain without a tip).
    assert_eq!(
        err(&ok_chain(), "l1", "l1"),
        Error::TipNotBelowBase {
            base: "l1".into(),
            tip: "l1".into()
        }
    );
    // A link on another branch is not below the base either.
    assert!(matches!(
        err(&ok_chain(), "l1", "elsewhere"),
        Error::TipNotBelowBase { .. }
    ));
}

#[test]
fn floating_and_planar_joints_on_the_chain_are_rejected() {
    for kind in ["floating", "planar"] {
        let e = err(&chain(kind, "0 0 1", r#"xyz="0 0 0""#), "base_link", "tip");
        assert_eq!(
            e,
            Error::UnsupportedJoint {
                joint: "j1".into(),
                kind: if kind == "floating" {
                    "floating"
                } else {
                    "planar"
                }
            }
        );
        assert!(e.to_string().contains("joint `j1`") && e.to_string().contains(kind));
    }
    // Off the chain they do no harm.
    let m = Model::from_urdf(&chain("floating", "0 0 1", r#"xyz="0 0 0""#), "l1", "tip").unwrap();
    assert_eq!(m.dof(), 1);
}

#[test]
fn a_zero_axis_is_rejected_and_negative_axes_are_kept() {
    let e = err(
        &chain("revolute", "0 0 0", r#"xyz="0 0 0""#),
        "base_link",
        "tip",
    );
    assert_eq!(e, Error::ZeroAxis { joint: "j1".into() });
    let m = Model::from_urdf(
        &chain("revolute", "0 0 -2", r#"xyz="0 0 0""#),
        "base_link",
        "tip",
    )
    .unwrap();
    assert_eq!(m.joints()[0].axis, nalgebra::Vector3::new(0.0, 0.0, -1.0));
}

#[test]
fn non_finite_numbers_are_rejected_with_the_attribute_named() {
    let cases = [
        (chain("revolute", "0 0 1", r#"xyz="0 nan 0""#), "origin xyz"),
        (chain("revolute", "0 0 1", r#"rpy="0 0 inf""#), "origin rpy"),
        (chain("revolute", "0 NaN 1", r#"xyz="0 0 0""#), "axis"),
    ];
    for (xml, what) in cases {
        let e = err(&xml, "base_link", "tip");
        assert_eq!(
            e,
            Error::NonFiniteUrdf {
                element: "joint",
                name: "j1".into(),
                what
            },
            "{what}"
        );
    }
    let bad_inertia = ok_chain().replace(
        r#"<link name="l1"/>"#,
        r#"<link name="l1"><inertial><mass value="nan"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>"#,
    );
    let e = err(&bad_inertia, "base_link", "tip");
    assert!(
        matches!(
            e,
            Error::NonFiniteUrdf {
                element: "link",
                ..
            }
        ),
        "{e:?}"
    );
    let negative_mass = bad_inertia.replace("value=\"nan\"", "value=\"-1\"");
    assert!(
        err(&negative_mass, "base_link", "tip")
            .to_string()
            .contains("mass is negative")
    );
}

#[test]
fn inverted_limits_are_rejected() {
    let xml = ok_chain().replace(
        r#"lower="-1" upper="1" velocity="1" effort="1"/></joint>
  <link name="l1"/>"#,
        r#"lower="1" upper="-1" velocity="1" effort="1"/></joint>
  <link name="l1"/>"#,
    );
    let e = err(&xml, "base_link", "tip");
    assert!(e.to_string().contains("lower is above upper"), "{e}");
}

#[test]
fn joints_naming_undefined_links_or_sharing_a_child_are_rejected() {
    // Found by the fuzzer: a joint whose child link is not defined.
    let missing_child = ok_chain().replace(r#"<child link="tip"/>"#, r#"<child link="tap"/>"#);
    let e = err(&missing_child, "base_link", "tip");
    assert_eq!(
        e.to_string(),
        "malformed URDF: joint `j2` names child link `tap`, which is not defined"
    );
    let missing_parent = ok_chain().replace(r#"<parent link="l1"/>"#, r#"<parent link="l9"/>"#);
    assert!(
        err(&missing_parent, "base_link", "tip")
            .to_string()
            .contains("parent link `l9`")
    );
    let shared = ok_chain().replace(r#"<child link="elsewhere"/>"#, r#"<child link="tip"/>"#);
    assert!(
        err(&shared, "base_link", "tip")
            .to_string()
            .contains("child of more than one joint")
    );
}

/// A sensor hanging below the flange on fixed joints joins the chain; a
/// link behind a moving joint, or not below the tip, does not. Frames on
/// one body are rigidly attached; across a moving joint they are not.
#[test]
fn links_below_the_tip_join_the_chain_and_rigidity_is_per_body() {
    let urdf = include_str!("../../../robots/ur10.urdf");
    let short = fdcc::Model::from_urdf(urdf, "base_link", "tool0").unwrap();
    assert!(short.frame_id("sensor_link").is_none() || short.frame_id("tcp").is_none());
    let m = fdcc::Model::from_urdf_with_links(
        urdf,
        "base_link",
        "tool0",
        &["tool0", "tcp", "sensor_link"],
    )
    .unwrap();
    assert_eq!(m.dof(), short.dof());
    for link in ["tool0", "tcp", "sensor_link"] {
        assert!(m.frame_id(link).is_some(), "{link}");
    }
    assert_eq!(m.rigidly_attached("tool0", "tcp"), Some(true));
    assert_eq!(m.rigidly_attached("tool0", "upper_arm_link"), Some(false));
    assert_eq!(m.rigidly_attached("tool0", "nowhere"), None);
    // A link above the tip stays where it is; one on another branch is left out.
    let same = fdcc::Model::from_urdf_with_links(
        urdf,
        "base_link",
        "tool0",
        &["upper_arm_link", "world_x"],
    )
    .unwrap();
    assert_eq!(same.frames().len(), short.frames().len());
    assert!(same.frame_id("world_x").is_none());
}
