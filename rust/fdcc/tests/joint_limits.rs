//! Never a jump at the joint limits: a start beyond a limit, measurements
//! that cannot be true, and every transition into the command (reset,
//! re-sync, set state, sync_to_measured switched, parameters changed and
//! limits lowered, a far target, the period changed), each checked against
//! the no-jump rule of `Controller::update` (`common::NoJump`).

#![allow(clippy::unwrap_used)] // tests fail loudly on purpose

mod common;

use common::{KR16, NoJump, UR10, max_diff, planar_limited};
use fdcc::{Controller, Error, Model, Params, Transform};

/// The pose of the compliance frame (`tcp`) at joint positions `q`.
fn pose_at(c: &Controller, q: &[f64]) -> Transform {
    let model = c.model();
    let mut data = fdcc::Data::new(model);
    fdcc::forward_kinematics(model, &mut data, q).unwrap();
    fdcc::frame_pose(model, &data, model.frame_id("tcp").unwrap())
}

/// Runs `updates` cycles of an ideal position-controlled robot (the
/// measured joints are the last command), checking the rule on each.
fn run_ideal(c: &mut Controller, rule: &mut NoJump, updates: usize, period: f64) {
    for _ in 0..updates {
        let measured = c.q_command().to_vec();
        c.update(&measured, &[0.0; 6], period).unwrap();
        rule.check(c, &measured, period)
            .unwrap_or_else(|e| panic!("after {} checked updates: {e}", rule.checked));
    }
}

const KR16_A1_UPPER: f64 = 3.2288591161895095;
const KR16_A1_VELOCITY: f64 = 3.490658503988659;

#[test]
fn kr16_starting_beyond_a_limit_neither_jumps_nor_goes_further_out() {
    // The case: joint a1 parked at 3.30 rad, 0.071 rad beyond its
    // 3.2289 rad limit, a 12 ms cycle. The old controller snapped the first
    // command to the limit: 0.071 rad in one cycle, 1.7 times what
    // 3.49 rad/s allows (0.042 rad).
    let period = 0.012;
    let mut start = KR16.q0.to_vec();
    start[0] = 3.30;
    for (case, a1_target) in [
        ("hold", None),
        ("pulled out", Some(3.45)),
        ("pulled in", Some(3.0)),
    ] {
        for amax in [f64::INFINITY, 8.0] {
            let p = Params {
                max_joint_acceleration: amax,
                ..Params::default()
            };
            let mut c = Controller::new(&KR16.model(), "tcp", "sensor_link", &p).unwrap();
            c.reset(&start).unwrap();
            assert_eq!(
                c.q_command(),
                &start[..],
                "{case}: it starts where the arm is"
            );
            if let Some(a1) = a1_target {
                let mut q = start.clone();
                q[0] = a1;
                c.set_target_pose(&pose_at(&c, &q)).unwrap();
            }
            let mut rule = NoJump::new(&c);
            let mut highest = f64::NEG_INFINITY;
            for k in 0..400 {
                let measured = c.q_command().to_vec();
                c.update(&measured, &[0.0; 6], period).unwrap();
                rule.check(&c, &measured, period)
                    .unwrap_or_else(|e| panic!("{case}, a_max {amax}, update {k}: {e}"));
                let a1 = c.q_command()[0];
                assert!(a1 <= 3.30, "{case}: a1 went further out, to {a1}");
                if k == 0 {
                    assert!((a1 - 3.30).abs() <= KR16_A1_VELOCITY * period);
                }
                highest = highest.max(a1);
            }
            match a1_target {
                Some(a) if a < KR16_A1_UPPER => {
                    let a1 = c.q_command()[0];
                    assert!(a1 < KR16_A1_UPPER, "{case}: back inside, a1 = {a1}");
                }
                _ => assert_eq!(highest, 3.30, "{case}: a1 stays where it was"),
            }
        }
    }
}

#[test]
fn kr16_measurements_that_cannot_be_true_are_rejected_and_the_command_holds() {
    // The second case: a measured a1 of 7 rad or 1e308 mid-run was
    // taken as a re-sync, clamped to the limit and commanded: 2.7 rad in
    // one cycle.
    let period = 0.012;
    let mut c = KR16.controller(&Params::default());
    let start = pose_at(&c, KR16.q0);
    let mut goal = start;
    goal.pos.x += 0.05;
    c.set_target_pose(&goal).unwrap();
    let mut rule = NoJump::new(&c);
    run_ideal(&mut c, &mut rule, 20, period);
    let upper_out = KR16_A1_UPPER + 0.1 + 1e-9;
    for bad in [7.0, 1e308, -1e308, -7.0, upper_out] {
        let before = (c.q_command().to_vec(), c.qd_command().to_vec(), c.state());
        let mut measured = c.q_command().to_vec();
        measured[0] = bad;
        let err = c.update(&measured, &[0.0; 6], period).unwrap_err();
        match err {
            Error::JointOutOfLimits(f) => {
                assert_eq!((f.joint, f.value, f.name.as_str()), (0, bad, "joint_a1"));
            }
            other => panic!("{bad}: {other:?}"),
        }
        let text = err.to_string();
        for part in ["joint_a1", "3.2288591161895095", "joint_limit_tolerance"] {
            assert!(text.contains(part), "{text} should name {part}");
        }
        let after = (c.q_command().to_vec(), c.qd_command().to_vec(), c.state());
        assert_eq!(after, before, "{bad}: the last command holds");
        // reset and set_virtual_state check the same way.
        assert!(matches!(
            c.reset(&measured),
            Err(Error::JointOutOfLimits(_))
        ));
        let zero = vec![0.0; measured.len()];
        assert!(matches!(
            c.set_virtual_state(&measured, &zero),
            Err(Error::JointOutOfLimits(_))
        ));
        assert_eq!(
            (c.q_command().to_vec(), c.qd_command().to_vec()),
            (before.0, before.1)
        );
    }
    assert!(
        format!("{}", {
            let mut m = c.q_command().to_vec();
            m[0] = 1e308;
            c.update(&m, &[0.0; 6], period).unwrap_err()
        })
        .contains("1e308 rad")
    );
    // Sane readings again: control carries on from the held command.
    run_ideal(&mut c, &mut rule, 200, period);
    assert_eq!(rule.resyncs, 0);
    let reached = c.state().pose.pos - goal.pos;
    assert!(reached.norm() < 2e-3, "{reached:?}");
}

#[test]
fn a_prismatic_joint_starting_beyond_its_limit_neither_jumps_nor_goes_further_out() {
    let urdf = include_str!("../../../tests/urdf/tricky.urdf");
    let model = Model::from_urdf(urdf, "base_link", "tool").unwrap();
    assert_eq!(model.joints()[0].name, "slide");
    assert_eq!(model.joints()[0].upper, 0.5);
    let start = [0.56, 0.3, 0.1, 0.4];
    let period = 0.008;
    for (case, slide_target) in [("pulled out", 0.7), ("pulled in", 0.3)] {
        let mut c = Controller::new(&model, "tool", "tool", &Params::default()).unwrap();
        c.reset(&start).unwrap();
        let mut q = start.to_vec();
        q[0] = slide_target;
        let mut data = fdcc::Data::new(&model);
        fdcc::forward_kinematics(&model, &mut data, &q).unwrap();
        c.set_target_pose(&fdcc::frame_pose(&model, &data, model.tip()))
            .unwrap();
        let mut rule = NoJump::new(&c);
        for k in 0..500 {
            let measured = c.q_command().to_vec();
            c.update(&measured, &[0.0; 6], period).unwrap();
            rule.check(&c, &measured, period)
                .unwrap_or_else(|e| panic!("{case}, update {k}: {e}"));
            assert!(c.q_command()[0] <= 0.56, "{case}: {}", c.q_command()[0]);
        }
        let slide = c.q_command()[0];
        if slide_target < 0.5 {
            assert!(slide < 0.5, "{case}: back inside, slide = {slide}");
        } else {
            assert_eq!(slide, 0.56, "{case}: stays where it started");
        }
    }
    // Beyond the tolerance (0.1 m by default; 0.05 here) it is rejected.
    let p = Params {
        joint_limit_tolerance: 0.05,
        ..Params::default()
    };
    let mut c = Controller::new(&model, "tool", "tool", &p).unwrap();
    let err = c.reset(&start).unwrap_err();
    assert!(
        err.to_string().contains("`slide`") && err.to_string().contains(" m,"),
        "{err}"
    );
}

#[test]
fn a_joint_driven_into_its_limit_brakes_in_time_and_stops_on_it() {
    // Pulled hard around the base, j1 runs into -0.1 rad. A
    // hard stop there would drop the velocity to 0 in one step (25 rad/s^2);
    // the braking curve slows it within 2 rad/s^2 to rest on the limit.
    let amax = 2.0;
    let p = Params {
        max_joint_acceleration: amax,
        stiffness: [0.0; 6],
        ..Params::default()
    };
    let mut c = Controller::new(&planar_limited(), "tip", "tip", &p).unwrap();
    c.reset(&[0.1, 1.0]).unwrap();
    let mut rule = NoJump::new(&c);
    let period = 0.008;
    let mut fastest = 0.0_f64;
    for k in 0..400 {
        let measured = c.q_command().to_vec();
        c.update(&measured, &[-40.0, 40.0, 0.0, 0.0, 0.0, 0.0], period)
            .unwrap();
        rule.check(&c, &measured, period)
            .unwrap_or_else(|e| panic!("update {k}: {e}"));
        fastest = fastest.max(c.qd_command()[0].abs());
        assert!(c.q_command()[0].abs() <= 0.1);
    }
    assert!(
        fastest > 0.2,
        "j1 really ran into the limit ({fastest} rad/s)"
    );
    let j1 = c.q_command()[0];
    assert!(j1 + 0.1 < 1e-9, "it comes to rest on the limit: {j1}");
    assert!(c.qd_command()[0].abs() < 1e-6);
}

#[test]
fn every_transition_keeps_the_limits() {
    let amax = 4.0;
    let base = Params {
        max_joint_acceleration: amax,
        ..Params::default()
    };
    let mut c = UR10.controller(&base);
    let mut rule = NoJump::new(&c);
    // The first updates after reset, towards a target 1 m away.
    let start = c.state().pose;
    let mut far = start;
    far.pos.x -= 1.0;
    c.set_target_pose(&far).unwrap();
    run_ideal(&mut c, &mut rule, 60, 0.008);
    // Changes of period, mid-motion.
    for period in [0.001, 0.012, 0.0003, 0.0033, 0.1, 0.0021, 0.05, 0.008] {
        run_ideal(&mut c, &mut rule, 5, period);
    }
    // sync_to_measured switched on while the robot lags two cycles behind,
    // and off again.
    let sync = Params {
        sync_to_measured: true,
        ..base
    };
    c.set_params(&sync).unwrap();
    let mut history = vec![c.q_command().to_vec(); 3];
    for k in 0..100 {
        let measured = history[0].clone();
        c.update(&measured, &[0.0; 6], 0.008).unwrap();
        rule.check(&c, &measured, 0.008)
            .unwrap_or_else(|e| panic!("sync, update {k}: {e}"));
        history.remove(0);
        history.push(c.q_command().to_vec());
    }
    c.set_params(&base).unwrap();
    run_ideal(&mut c, &mut rule, 30, 0.008);
    // Gains changed mid-motion.
    let stiff = Params {
        stiffness: [3000.0, 3000.0, 3000.0, 200.0, 200.0, 200.0],
        damping: [50.0, 50.0, 50.0, 5.0, 5.0, 5.0],
        ..base
    };
    c.set_params(&stiff).unwrap();
    run_ideal(&mut c, &mut rule, 50, 0.008);
    // Lowered limits: the velocity cap holds from the next update on.
    let slow = Params {
        max_joint_velocity: 0.05,
        max_joint_acceleration: 1.0,
        ..stiff
    };
    let fast_before = c.qd_command().iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    assert!(
        fast_before > 0.05,
        "moving faster than the new cap: {fast_before}"
    );
    c.set_params(&slow).unwrap();
    run_ideal(&mut c, &mut rule, 100, 0.008);
    // A set state, and a re-sync after a protective stop.
    let q = c.q_command().to_vec();
    let qd = vec![0.02; q.len()];
    c.set_virtual_state(&q, &qd).unwrap();
    rule.restart(&c);
    run_ideal(&mut c, &mut rule, 20, 0.008);
    let mut stopped = c.q_command().to_vec();
    stopped[1] += 0.3;
    c.update(&stopped, &[0.0; 6], 0.008).unwrap();
    assert_eq!(
        c.q_command(),
        &stopped[..],
        "a re-sync commands where the arm is"
    );
    assert!(c.qd_command().iter().all(|v| *v == 0.0));
    rule.check(&c, &stopped, 0.008).unwrap();
    run_ideal(&mut c, &mut rule, 20, 0.008);
    assert_eq!(rule.resyncs, 1);
    assert!(rule.checked > 400);
}

#[test]
fn a_lagging_robot_with_sync_to_measured_gets_a_smooth_command() {
    // Restarting the command each update from measured joints two cycles
    // behind made it step back by the lag; now the model's kinematics are
    // taken at the measured joints and the command moves on from the last
    // one: smooth, and the step response is the ideal robot's to a few
    // tenths of a millimetre.
    let p = Params {
        sync_to_measured: true,
        max_joint_acceleration: 10.0,
        ..Params::default()
    };
    let mut c = UR10.controller(&p);
    let mut goal = c.state().pose;
    goal.pos.z += 0.05;
    c.set_target_pose(&goal).unwrap();
    let mut rule = NoJump::new(&c);
    let mut history = vec![c.q_command().to_vec(); 3];
    let mut highest = f64::NEG_INFINITY;
    for k in 0..1000 {
        let measured = history[0].clone();
        c.update(&measured, &[0.0; 6], 0.008).unwrap();
        rule.check(&c, &measured, 0.008)
            .unwrap_or_else(|e| panic!("update {k}: {e}"));
        history.remove(0);
        history.push(c.q_command().to_vec());
        highest = highest.max(c.state().pose.pos.z - goal.pos.z);
    }
    assert!(highest < 5e-4, "overshoot {highest}");
    let off = (c.state().pose.pos - goal.pos).norm();
    assert!(off < 1e-4, "{off}");
}

#[test]
fn set_state_rejects_states_the_limits_do_not_allow() {
    let p = Params {
        max_joint_acceleration: 2.0,
        ..Params::default()
    };
    let mut c = Controller::new(&planar_limited(), "tip", "tip", &p).unwrap();
    c.reset(&[0.0, 1.0]).unwrap();
    let before = (c.q_command().to_vec(), c.qd_command().to_vec());
    for (q, qd, reason) in [
        ([0.0, 1.0], [1.5, 0.0], "above its velocity limit"),
        ([0.15, 1.0], [0.1, 0.0], "further out"),
        ([0.09, 1.0], [0.9, 0.0], "too fast to stop"),
        ([-0.09, 1.0], [-0.9, 0.0], "too fast to stop"),
    ] {
        let err = c.set_virtual_state(&q, &qd).unwrap_err();
        assert!(
            matches!(err, Error::JointVelocity(f) if f.joint == 0)
                && err.to_string().contains(reason),
            "{q:?} {qd:?}: {err}"
        );
        assert_eq!((c.q_command().to_vec(), c.qd_command().to_vec()), before);
    }
    // Moving back in from beyond the limit, and braking in time, are fine.
    c.set_virtual_state(&[0.15, 1.0], &[-0.5, 0.0]).unwrap();
    c.set_virtual_state(&[0.0, 1.0], &[0.5, 0.0]).unwrap();
    let diff = max_diff(c.qd_command(), &[0.5, 0.0]);
    assert_eq!(diff, 0.0);
}
