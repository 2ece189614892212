//! `tcp_offset`: a tool point without editing the URDF behaves exactly as
//! the same point written into the URDF as a fixed link.
#![allow(clippy::unwrap_used)]

mod common;

use common::{NoJump, UR10};
use fdcc::spatial::{Vec3, rpy_to_matrix};
use fdcc::{Controller, Error, Model, Params, TCP_FRAME, Transform};

const XYZ: [f64; 3] = [0.02, -0.03, 0.12];
const RPY: [f64; 3] = [0.3, -0.2, 0.5];

/// The UR10 with a link `tcp2` fixed to `tcp` at the offset.
fn urdf_with_the_offset() -> String {
    let joint = format!(
        r#"<joint name="tcp-tcp2" type="fixed"><parent link="tcp"/><child link="tcp2"/><origin xyz="{} {} {}" rpy="{} {} {}"/></joint><link name="tcp2"/></robot>"#,
        XYZ[0], XYZ[1], XYZ[2], RPY[0], RPY[1], RPY[2]
    );
    UR10.urdf.replace("</robot>", &joint)
}

fn offset() -> Transform {
    Transform::new(rpy_to_matrix(&Vec3::from(RPY)), Vec3::from(XYZ))
}

#[test]
fn a_tcp_offset_moves_the_arm_as_the_same_offset_in_the_urdf() {
    let edited = Model::from_urdf(&urdf_with_the_offset(), "base_link", "tcp2").unwrap();
    let mut by_urdf = Controller::new(&edited, "tcp2", "sensor_link", &Params::default()).unwrap();
    let params = Params {
        tcp_offset: offset(),
        ..Params::default()
    };
    let mut by_param = Controller::new(&UR10.model(), "tcp", "sensor_link", &params).unwrap();
    assert!(by_param.model().frame_id(TCP_FRAME).is_some());
    for c in [&mut by_urdf, &mut by_param] {
        c.reset(UR10.q0).unwrap();
    }
    let start = by_urdf.state().pose;
    let same = |a: &Transform, b: &Transform| {
        (a.pos - b.pos).norm() < 1e-12 && (a.rot - b.rot).norm() < 1e-12
    };
    assert!(same(&start, &by_param.state().pose), "the compliance point");
    let mut rule = NoJump::new(&by_param);
    let mut worst = 0.0_f64;
    for k in 0..500 {
        let t = k as f64 / UR10.rate;
        // A target that moves and turns about the tool point, and a push on
        // the sensor.
        let target = Transform::new(
            rpy_to_matrix(&Vec3::new(0.2 * (t * 0.7).sin(), 0.0, 0.1 * t.min(2.0))) * start.rot,
            start.pos + Vec3::new(0.05 * (t * 0.5).sin(), 0.02 * t.min(1.0), 0.0),
        );
        let push = [3.0 * (t * 2.0).cos(), 0.0, 5.0, 0.1, 0.0, -0.2];
        let q = by_urdf.q_command().to_vec();
        for c in [&mut by_urdf, &mut by_param] {
            c.set_target_pose(&target).unwrap();
            c.update(&q, &push, 1.0 / UR10.rate).unwrap();
        }
        rule.check(&by_param, &q, 1.0 / UR10.rate).unwrap();
        worst = worst.max(common::max_diff(by_urdf.q_command(), by_param.q_command()));
    }
    assert!(worst < 1e-10, "commands differ by {worst} rad");
    assert!(same(&by_urdf.state().pose, &by_param.state().pose));
    // The arm did move.
    assert!(common::max_diff(by_urdf.q_command(), UR10.q0) > 0.01);
}

#[test]
fn a_tcp_offset_is_checked_and_fixed_after_construction() {
    let mut skewed = offset();
    skewed.rot[(0, 1)] += 0.01;
    let bad = Params {
        tcp_offset: skewed,
        ..Params::default()
    };
    let e = Controller::new(&UR10.model(), "tcp", "sensor_link", &bad).unwrap_err();
    assert!(e.to_string().contains("tcp_offset"), "{e}");
    let mut nan = offset();
    nan.pos.x = f64::NAN;
    assert!(
        Params {
            tcp_offset: nan,
            ..Params::default()
        }
        .validate()
        .is_err()
    );
    let mut c = UR10.controller(&Params::default());
    let moved = Params {
        tcp_offset: offset(),
        ..Params::default()
    };
    let e = c.set_params(&moved).unwrap_err();
    assert!(
        matches!(
            e,
            Error::InvalidParameter {
                field: "tcp_offset",
                ..
            }
        ),
        "{e}"
    );
    assert_eq!(c.params().tcp_offset, Transform::identity());
}
