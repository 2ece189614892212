//! Twist teleoperation (`Controller::set_target_twist`, `twist_timeout`):
//! a constant twist moves the tool at that speed, a stream that stops stops
//! the target within the dead-man's time, absurd inputs are rejected, and
//! the no-jump rule holds.
#![allow(clippy::unwrap_used)]

mod common;

use common::{NoJump, UR10, commanded_pose};
use fdcc::spatial::{Vec3, log_rotation};
use fdcc::{Controller, Params, Transform};

/// Streams `twist` at 125 Hz for `seconds`, the robot following ideally;
/// returns the commanded tool poses after each update.
fn stream(
    c: &mut Controller,
    twist: [f64; 6],
    in_compliance_frame: bool,
    seconds: f64,
) -> Vec<Transform> {
    let period = 1.0 / UR10.rate;
    let mut rule = NoJump::new(c);
    let mut poses = Vec::new();
    for _ in 0..(seconds * UR10.rate).round() as usize {
        c.set_target_twist(&twist, in_compliance_frame).unwrap();
        let q = c.q_command().to_vec();
        c.update(&q, &[0.0; 6], period).unwrap();
        rule.check(c, &q, period).unwrap();
        poses.push(commanded_pose(c));
    }
    poses
}

/// The tool's mean velocity over the last second of `poses` (m/s) and its
/// mean angular velocity there (rad/s, base axes).
fn last_second(poses: &[Transform]) -> (Vec3, Vec3) {
    let n = UR10.rate as usize;
    let (a, b) = (&poses[poses.len() - 1 - n], &poses[poses.len() - 1]);
    let seconds = n as f64 / UR10.rate;
    (
        (b.pos - a.pos) / seconds,
        log_rotation(&(b.rot * a.rot.transpose())) / seconds,
    )
}

#[test]
fn a_constant_twist_moves_the_tool_at_that_speed() {
    // Base axes, linear.
    let mut c = UR10.controller(&Params::default());
    let poses = stream(&mut c, [0.05, -0.02, 0.0, 0.0, 0.0, 0.0], false, 4.0);
    let (v, w) = last_second(&poses);
    let want = Vec3::new(0.05, -0.02, 0.0);
    assert!((v - want).norm() < 0.02 * want.norm(), "tool velocity {v}");
    assert!(w.norm() < 1e-3, "no turn: {w}");
    // The target's axes (a tool-frame jog): along the target's z axis.
    let mut c = UR10.controller(&Params::default());
    let z = c.target_pose().rot.column(2).into_owned();
    let poses = stream(&mut c, [0.0, 0.0, 0.03, 0.0, 0.0, 0.0], true, 4.0);
    let (v, _) = last_second(&poses);
    assert!(
        (v - z * 0.03).norm() < 0.02 * 0.03,
        "tool velocity {v} vs {}",
        z * 0.03
    );
    // A turn about the base z axis (the rotational spring and damper, 30 N
    // m/rad and 75 N m s/rad, settle into a ramp with a time constant of
    // 2.5 s).
    let mut c = UR10.controller(&Params::default());
    let poses = stream(&mut c, [0.0, 0.0, 0.0, 0.0, 0.0, 0.2], false, 14.0);
    let (_, w) = last_second(&poses);
    assert!(
        (w - Vec3::new(0.0, 0.0, 0.2)).norm() < 0.02 * 0.2,
        "turn rate {:?}",
        w.as_slice()
    );
}

#[test]
fn a_stream_that_stops_stops_the_target_within_the_timeout() {
    for timeout in [0.1, 0.25] {
        let mut c = UR10.controller(&Params {
            twist_timeout: timeout,
            ..Params::default()
        });
        stream(&mut c, [0.04, 0.0, 0.0, 0.0, 0.0, 0.0], false, 1.0);
        let at_stop = c.target_pose().pos;
        let period = 1.0 / UR10.rate;
        let mut moved = Vec::new();
        for _ in 0..100 {
            let q = c.q_command().to_vec();
            c.update(&q, &[0.0; 6], period).unwrap();
            moved.push(c.target_pose().pos.x - at_stop.x);
        }
        // The target went on for the timeout after the last call (of which
        // the last streamed update took one period), then stopped.
        let last = *moved.last().unwrap();
        let left = timeout - period;
        assert!(
            (last - 0.04 * left).abs() < 1e-12,
            "{timeout}: moved {last}"
        );
        let stopped_after = (left / period).ceil() as usize;
        assert!(
            moved[stopped_after - 1..].iter().all(|m| *m == last),
            "{timeout}: still moving after the timeout"
        );
    }
}

#[test]
fn absurd_twists_are_rejected_and_the_last_good_one_holds() {
    let mut c = UR10.controller(&Params::default());
    c.set_target_twist(&[0.01, 0.0, 0.0, 0.0, 0.0, 0.0], false)
        .unwrap();
    let target = *c.target_pose();
    for bad in [
        [f64::NAN, 0.0, 0.0, 0.0, 0.0, 0.0],
        [0.0, 0.0, 0.0, 0.0, f64::INFINITY, 0.0],
        [8.0, 8.0, 0.0, 0.0, 0.0, 0.0],
        [0.0, 0.0, 0.0, 0.0, 0.0, -10.5],
    ] {
        let e = c.set_target_twist(&bad, false).unwrap_err().to_string();
        assert!(e.contains("twist"), "{e}");
    }
    assert_eq!(c.target_pose(), &target, "a rejected twist moves nothing");
    let q = c.q_command().to_vec();
    c.update(&q, &[0.0; 6], 0.008).unwrap();
    let moved = c.target_pose().pos - target.pos;
    assert!(
        (moved.x - 0.01 * 0.008).abs() < 1e-15,
        "the good twist still acts: {moved}"
    );
    // A reset stops it.
    c.reset(&q).unwrap();
    let here = *c.target_pose();
    c.update(&q, &[0.0; 6], 0.008).unwrap();
    assert_eq!(c.target_pose(), &here);
}
