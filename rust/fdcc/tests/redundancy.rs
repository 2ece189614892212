//! The null-space posture spring on seven-joint arms (`nullspace_stiffness`,
//! `Controller::set_posture`): the elbow, pushed along the arm's self-motion,
//! returns to the rest posture while the tool stays on its target; the tool's
//! dynamics do not change; a six-joint arm does not notice it.
#![allow(clippy::unwrap_used)]

mod common;
// The self-motion helpers of the fdcc program's redundancy experiment: one
// copy for both.
#[path = "../../fdcc-cli/src/self_motion.rs"]
mod self_motion;

use common::{ARM7, NoJump, UR10};
use fdcc::spatial::{Vec3, log_rotation};
use fdcc::{Controller, Data, Error, FrameId, Model, Params, Transform};
use fdcc::{forward_kinematics, frame_pose};
use std::path::PathBuf;

/// A seven-joint chain, its tool link and a start away from singularities
/// and limits.
struct Arm {
    name: &'static str,
    model: Model,
    tool: &'static str,
    q0: Vec<f64>,
}

/// example-robot-data's robots (tests/kdl/fetch_robot_data.sh caches the
/// PyPI package; tests/run.sh exports the directory as FDCC_ROBOT_DATA).
fn robot_data() -> PathBuf {
    if let Ok(dir) = std::env::var("FDCC_ROBOT_DATA") {
        return PathBuf::from(dir);
    }
    let script = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../tests/kdl/fetch_robot_data.sh"
    );
    let out = std::process::Command::new("bash")
        .arg(script)
        .output()
        .expect("run fetch_robot_data.sh");
    assert!(out.status.success(), "fetch_robot_data.sh failed: {out:?}");
    PathBuf::from(String::from_utf8(out.stdout).unwrap().trim())
}

fn arms() -> Vec<Arm> {
    let data = robot_data();
    let load = |file: &str, base: &str, tip: &str| {
        let urdf = std::fs::read_to_string(data.join(file)).expect("example-robot-data URDF");
        Model::from_urdf(&urdf, base, tip).expect("chain")
    };
    vec![
        Arm {
            name: "arm7",
            model: ARM7.model(),
            tool: "tcp",
            q0: ARM7.q0.to_vec(),
        },
        Arm {
            name: "panda",
            model: load(
                "panda_description/urdf/panda.urdf",
                "panda_link0",
                "panda_hand_tcp",
            ),
            tool: "panda_hand_tcp",
            q0: vec![0.1, -0.6, 0.2, -2.2, 0.1, 1.7, 0.8],
        },
        Arm {
            name: "xarm7",
            model: load("xarm_description/urdf/xarm7.urdf", "world", "link_eef"),
            tool: "link_eef",
            q0: vec![0.1, -0.3, 0.2, 1.0, 0.1, 1.2, 0.2],
        },
    ]
}

impl Arm {
    /// A controller with the tool as compliance and sensor frame, reset at
    /// `q0`.
    fn controller(&self, p: &Params) -> Controller {
        let mut c = Controller::new(&self.model, self.tool, self.tool, p).unwrap();
        c.reset(&self.q0).unwrap();
        c
    }
}

fn tool_pose(model: &Model, tool: FrameId, q: &[f64]) -> Transform {
    let mut data = Data::new(model);
    forward_kinematics(model, &mut data, q).unwrap();
    frame_pose(model, &data, tool)
}

/// Position and orientation error of `pose` from `target` (m, rad).
fn pose_error(pose: &Transform, target: &Transform) -> (f64, f64) {
    (
        (pose.pos - target.pos).norm(),
        log_rotation(&(target.rot * pose.rot.transpose())).norm(),
    )
}

/// `q0` moved along the arm's self-motion (the tool pose held, by Newton
/// steps onto it) until the joints have travelled `distance` (rad): the
/// elbow pushed away.
fn self_motion(model: &Model, tool: FrameId, q0: &[f64], distance: f64) -> Vec<f64> {
    let target = tool_pose(model, tool, q0);
    let mut data = Data::new(model);
    let mut q = q0.to_vec();
    let mut dir = vec![0.0; q.len()];
    let steps = 200;
    for _ in 0..steps {
        dir = self_motion::direction(model, &mut data, tool, &q, &dir);
        for (q, d) in q.iter_mut().zip(&dir) {
            *q += d * (distance / steps as f64);
        }
        self_motion::onto_pose(model, &mut data, tool, &target, &mut q);
    }
    let (dp, dr) = pose_error(&tool_pose(model, tool, &q), &target);
    assert!(
        dp < 1e-10 && dr < 1e-10,
        "self-motion left the pose: {dp} m {dr} rad"
    );
    q
}

fn params(stiffness: f64) -> Params {
    Params {
        nullspace_stiffness: stiffness,
        internal_rate: std::env::var("RATE")
            .map(|r| r.parse().unwrap())
            .unwrap_or(1000.0),
        link_mass: std::env::var("LM")
            .map(|r| r.parse().unwrap())
            .unwrap_or(0.01),
        ..Params::default()
    }
}

/// The elbow pushed 0.4 rad along the self-motion returns to the rest
/// posture with the spring (0.5 N m/rad: a time constant of
/// nullspace_damping / K = 0.2 s; 5 and 20 N m/rad: as fast as the joints'
/// velocity limits let it), and stays pushed without it; the tool stays
/// within 0.1 mm and 0.1 mrad of its target at every update; the no-jump
/// rule holds.
#[test]
fn a_pushed_elbow_returns_to_the_rest_posture_and_the_tool_stays() {
    for arm in arms() {
        let tool = arm.model.frame_id(arm.tool).unwrap();
        let pushed = self_motion(&arm.model, tool, &arm.q0, 0.4);
        let away = common::max_diff(&pushed, &arm.q0);
        assert!(
            away > 0.05,
            "{}: the push moved a joint {away} rad",
            arm.name
        );
        for stiffness in [0.0, 0.5, 5.0, 20.0] {
            let mut c = arm.controller(&params(stiffness));
            let target = *c.target_pose();
            assert_eq!(
                c.posture(),
                &arm.q0[..],
                "the default rest posture is reset's"
            );
            c.set_virtual_state(&pushed, &[0.0; 7]).unwrap();
            let mut rule = NoJump::new(&c);
            let (mut worst_p, mut worst_r) = (0.0_f64, 0.0_f64);
            let period = 0.008;
            for _ in 0..750 {
                let q = c.q_command().to_vec();
                c.update(&q, &[0.0; 6], period).unwrap();
                rule.check(&c, &q, period).unwrap();
                let (dp, dr) = pose_error(&tool_pose(&arm.model, tool, c.q_command()), &target);
                worst_p = worst_p.max(dp);
                worst_r = worst_r.max(dr);
            }
            let left = common::max_diff(c.q_command(), &arm.q0);
            let name = arm.name;
            eprintln!(
                "{name} K={stiffness}: posture error {left:.2e} rad after 6 s, tool within {worst_p:.2e} m {worst_r:.2e} rad"
            );
            // 0.1 mm / 0.1 mrad is the bound; the compensation holds
            // it to 11 um / 5 urad, and 30 um / 30 urad catches a regression
            // (arm7 moved 60 um / 120 urad without the discrete curvature).
            assert!(
                worst_p < 3e-5 && worst_r < 3e-5,
                "{name} K={stiffness}: tool moved"
            );
            if stiffness > 0.0 {
                assert!(left < 1e-3, "{name}: the elbow did not return ({left} rad)");
            } else {
                assert!(left > 0.5 * away, "{name}: the elbow came back by itself");
            }
        }
    }
}

/// 10 N on the tool while the elbow returns: the tool yields as it does
/// without the spring (with the elbow left pushed), within 0.1 mm and 0.1
/// mrad at every update, and settles at F/K.
#[test]
fn a_pushed_tool_yields_as_without_the_spring_while_the_elbow_returns() {
    let push = [0.0, 10.0, 0.0, 0.0, 0.0, 0.0];
    for arm in arms() {
        let tool = arm.model.frame_id(arm.tool).unwrap();
        let pushed = self_motion(&arm.model, tool, &arm.q0, 0.4);
        let run = |stiffness: f64| {
            let mut c = arm.controller(&params(stiffness));
            let target = *c.target_pose();
            c.set_virtual_state(&pushed, &[0.0; 7]).unwrap();
            let mut rule = NoJump::new(&c);
            let mut poses = Vec::new();
            for _ in 0..500 {
                let q = c.q_command().to_vec();
                c.update(&q, &push, 0.008).unwrap();
                rule.check(&c, &q, 0.008).unwrap();
                poses.push(tool_pose(&arm.model, tool, c.q_command()));
            }
            (target, poses, c.q_command().to_vec())
        };
        let (target, free, _) = run(0.0);
        for stiffness in [5.0, 20.0] {
            let (_, sprung, q) = run(stiffness);
            let (mut worst_p, mut worst_r) = (0.0_f64, 0.0_f64);
            for (a, b) in free.iter().zip(&sprung) {
                let (dp, dr) = pose_error(b, a);
                worst_p = worst_p.max(dp);
                worst_r = worst_r.max(dr);
            }
            let name = arm.name;
            eprintln!(
                "{name} K={stiffness}: pushed tool within {worst_p:.2e} m {worst_r:.2e} rad of the run without the spring"
            );
            assert!(
                worst_p < 3e-5 && worst_r < 3e-5,
                "{name} K={stiffness}: the spring moved the pushed tool"
            );
            // The push is along the tool's y axis: F/K there, in base axes.
            let end = sprung.last().unwrap();
            let yielded = target.rot.transpose() * (end.pos - target.pos);
            let expected = push[1] / params(stiffness).stiffness[1];
            assert!(
                (yielded.y - expected).abs() < 0.01 * expected,
                "{name}: yielded {yielded} for F/K = {expected}"
            );
            assert!(
                common::max_diff(&q, &arm.q0) < 0.05,
                "{name}: the elbow did not come back while pushed"
            );
        }
    }
}

/// The self-motion's velocity products do not reach the tool: with the
/// spring on, a step from joint velocities with a self-motion accelerates
/// the compliance frame as a step without the spring from the same
/// velocities with the self-motion taken out (to rounding). Without the
/// compensation the links' Coriolis and centrifugal forces of a fast
/// self-motion change it by far more (1.5 rad/s along the unit self-motion).
#[test]
fn the_self_motion_does_not_change_the_tools_acceleration() {
    for arm in arms() {
        let tool = arm.model.frame_id(arm.tool).unwrap();
        let mut data = Data::new(&arm.model);
        let dir = self_motion::direction(&arm.model, &mut data, tool, &arm.q0, &[0.0; 7]);
        // A tool motion, and a fast self-motion on top.
        let range = [0.2, -0.1, 0.15, 0.1, -0.2, 0.1, 0.05];
        let mut data = Data::new(&arm.model);
        forward_kinematics(&arm.model, &mut data, &arm.q0).unwrap();
        let j = fdcc::jacobian(&arm.model, &mut data, tool);
        let along: f64 = range.iter().zip(&dir).map(|(a, b)| a * b).sum();
        let range: Vec<f64> = range.iter().zip(&dir).map(|(r, d)| r - along * d).collect();
        let self_motion: Vec<f64> = dir.iter().map(|d| 1.5 * d).collect();
        let both: Vec<f64> = range.iter().zip(&self_motion).map(|(a, b)| a + b).collect();
        let twist = |v: &[f64]| j.clone() * nalgebra::DVector::from_column_slice(v);
        assert!(
            (twist(&both) - twist(&range)).norm() < 1e-12,
            "{}: not a self-motion",
            arm.name
        );
        let run = |stiffness: f64, qd: &[f64]| {
            let mut c = arm.controller(&params(stiffness));
            c.set_virtual_state(&arm.q0, qd).unwrap();
            let q = c.q_command().to_vec();
            c.update(&q, &[2.0, -1.0, 3.0, 0.0, 0.1, 0.0], 0.001)
                .unwrap();
            c.state().acceleration
        };
        let plain = run(0.0, &range);
        let sprung = run(20.0, &both);
        let uncompensated = run(0.0, &both);
        let scale = plain.norm();
        let name = arm.name;
        eprintln!(
            "{name}: tool acceleration {:.3e} apart with the spring, {:.3e} without it (of {scale:.3e})",
            (sprung - plain).norm(),
            (uncompensated - plain).norm()
        );
        assert!(
            (sprung - plain).norm() <= 1e-9 * scale,
            "{name}: {plain} vs {sprung}"
        );
        assert!(
            (uncompensated - plain).norm() > 1e-4 * scale,
            "{name}: the self-motion should push an uncompensated tool"
        );
    }
}

/// The no-jump rule with a stiff spring towards a rest posture far away
/// (not reachable by the self-motion: the spring pulls against the tool's
/// target), tight joint limits, a moving target and pushes.
#[test]
fn a_stiff_spring_to_a_far_posture_keeps_the_no_jump_rule() {
    for arm in arms() {
        let mut p = params(20.0);
        p.max_joint_velocity = 1.0;
        p.max_joint_acceleration = 4.0;
        let mut c = arm.controller(&p);
        let mut rest = arm.q0.clone();
        for (i, r) in rest.iter_mut().enumerate() {
            *r += if i % 2 == 0 { 0.8 } else { -0.6 };
        }
        let limits: Vec<(f64, f64)> = c
            .model()
            .joints()
            .iter()
            .map(|j| (j.lower, j.upper))
            .collect();
        for (r, (lo, hi)) in rest.iter_mut().zip(&limits) {
            *r = r.clamp(lo + 0.05, hi - 0.05);
        }
        c.set_posture(Some(&rest)).unwrap();
        let start = *c.target_pose();
        let mut rule = NoJump::new(&c);
        for k in 0..600 {
            let t = k as f64 * 0.008;
            let mut target = start;
            target.pos += Vec3::new(0.05 * (2.0 * t).sin(), 0.03 * (3.0 * t).cos() - 0.03, 0.0);
            c.set_target_pose(&target).unwrap();
            let w = [
                0.0,
                0.0,
                if (k / 100) % 2 == 0 { 15.0 } else { 0.0 },
                0.0,
                0.0,
                0.0,
            ];
            let q = c.q_command().to_vec();
            c.update(&q, &w, 0.008).unwrap();
            rule.check(&c, &q, 0.008)
                .unwrap_or_else(|e| panic!("{} update {k}: {e}", arm.name));
            assert!(c.q_command().iter().all(|x| x.is_finite()));
        }
        assert_eq!(rule.checked, 600, "{}", arm.name);
    }
}

/// Into a singularity (the arm pulled straight, its tool target out of
/// reach, the Jacobian's smallest singular value down to 1e-10) with a
/// stiff spring towards a far posture: every update is accepted, finite,
/// and keeps the no-jump rule. (The curvature's fade near singularities,
/// `NullSpace::add_curvature`, is a guard this arm does not need: here the
/// curvature stays bounded without it too.)
#[test]
fn a_stiff_spring_through_a_singularity_stays_finite() {
    let model = ARM7.model();
    let q0 = [0.1, 0.3, 0.1, 0.25, 0.1, 0.3, 0.1];
    let mut p = params(20.0);
    p.max_joint_velocity = 3.0;
    let mut c = Controller::new(&model, "tcp", "tcp", &p).unwrap();
    c.reset(&q0).unwrap();
    c.set_posture(Some(&[0.8, 0.3, -0.7, 0.25, 0.9, 0.3, -0.6]))
        .unwrap();
    let tool = model.frame_id("tcp").unwrap();
    let mut target = *c.target_pose();
    target.pos.z += 0.5;
    c.set_target_pose(&target).unwrap();
    let mut rule = NoJump::new(&c);
    let mut data = Data::new(&model);
    let mut closest = f64::INFINITY;
    for k in 0..1500 {
        let q = c.q_command().to_vec();
        c.update(&q, &[0.0; 6], 0.008)
            .unwrap_or_else(|e| panic!("update {k}: {e}"));
        rule.check(&c, &q, 0.008)
            .unwrap_or_else(|e| panic!("update {k}: {e}"));
        assert!(c.q_command().iter().all(|v| v.is_finite()));
        forward_kinematics(&model, &mut data, c.q_command()).unwrap();
        let j = fdcc::jacobian(&model, &mut data, tool).clone();
        let sigma = j.svd(false, false).singular_values.min();
        closest = closest.min(sigma);
    }
    eprintln!("arm7: smallest singular value of the tool's Jacobian on the way {closest:.2e}");
    assert!(
        closest < 0.02,
        "the arm did not come near its singularity ({closest})"
    );
}

/// Dynamic consistency: from a posture away from the rest one, a step with
/// the spring accelerates the compliance frame exactly as one without it,
/// while the joints accelerate differently (the spring does act).
#[test]
fn the_spring_does_not_change_the_tools_acceleration() {
    for arm in arms() {
        let tool = arm.model.frame_id(arm.tool).unwrap();
        let pushed = self_motion(&arm.model, tool, &arm.q0, 0.3);
        let run = |stiffness: f64| {
            let mut c =
                Controller::new(&arm.model, arm.tool, arm.tool, &params(stiffness)).unwrap();
            c.reset(&pushed).unwrap();
            c.set_posture(Some(&arm.q0)).unwrap();
            // A target off the pose and a push: the tool accelerates.
            let mut target = *c.target_pose();
            target.pos += Vec3::new(0.01, -0.02, 0.005);
            c.set_target_pose(&target).unwrap();
            let q = c.q_command().to_vec();
            c.update(&q, &[3.0, 1.0, -2.0, 0.1, 0.0, 0.2], 0.001)
                .unwrap();
            (c.state().acceleration, c.qd_command().to_vec())
        };
        let (a0, qd0) = run(0.0);
        let (a1, qd1) = run(20.0);
        let scale = a0.norm();
        assert!(scale > 1.0, "{}: the tool should accelerate", arm.name);
        assert!(
            (a1 - a0).norm() <= 1e-9 * scale,
            "{}: tool acceleration {a0} vs {a1}",
            arm.name
        );
        let joints = common::max_diff(&qd0, &qd1);
        assert!(
            joints > 1e-4,
            "{}: the spring did nothing ({joints})",
            arm.name
        );
    }
}

/// On a six-joint arm there is no null space: the spring and a rest posture
/// elsewhere change no command.
#[test]
fn a_six_joint_arm_ignores_the_posture_spring() {
    let mut plain = UR10.controller(&Params::default());
    let mut sprung = UR10.controller(&params(50.0));
    sprung
        .set_posture(Some(&[0.0, -1.0, 1.0, -1.0, -1.0, 0.0]))
        .unwrap();
    for c in [&mut plain, &mut sprung] {
        let mut target = *c.target_pose();
        target.pos += Vec3::new(0.05, 0.02, -0.03);
        c.set_target_pose(&target).unwrap();
    }
    for k in 0..250 {
        let w = [5.0 * (k as f64 * 0.1).sin(), 0.0, 2.0, 0.0, 0.1, 0.0];
        let q = plain.q_command().to_vec();
        plain.update(&q, &w, 0.008).unwrap();
        sprung.update(&q, &w, 0.008).unwrap();
        assert_eq!(plain.q_command(), sprung.q_command(), "update {k}");
    }
}

/// The rest posture: sizes, NaN and positions outside the limits are
/// rejected and change nothing; `None` returns to the default (the posture
/// now, then each reset's).
#[test]
fn set_posture_checks_its_input() {
    let mut c = Controller::new(&ARM7.model(), "tcp", "sensor_link", &params(5.0)).unwrap();
    c.reset(ARM7.q0).unwrap();
    let q0 = ARM7.q0.to_vec();
    assert!(matches!(
        c.set_posture(Some(&[0.0; 6])),
        Err(Error::Dimension { .. })
    ));
    let mut nan = q0.clone();
    nan[2] = f64::NAN;
    assert!(c.set_posture(Some(&nan)).is_err());
    let upper = c.model().joints()[3].upper;
    let mut out = q0.clone();
    out[3] = upper + 0.01;
    let err = c.set_posture(Some(&out)).unwrap_err().to_string();
    assert!(err.contains(&c.model().joints()[3].name), "{err}");
    assert_eq!(c.posture(), &q0[..], "a rejected posture changes nothing");
    let mut rest = q0.clone();
    rest[0] += 0.2;
    c.set_posture(Some(&rest)).unwrap();
    c.reset(&q0).unwrap();
    assert_eq!(c.posture(), &rest[..], "a set posture survives a reset");
    c.set_posture(None).unwrap();
    assert_eq!(c.posture(), c.q_command());
    let mut other = q0.clone();
    other[1] += 0.1;
    c.reset(&other).unwrap();
    assert_eq!(c.posture(), &other[..], "the default follows reset again");
}
