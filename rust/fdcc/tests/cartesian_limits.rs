//! Cartesian limits on the virtual model (`max_cartesian_velocity`,
//! `max_spring_wrench`, the workspace box): they hold whatever the target,
//! the sensor or the gains do, and the no-jump rule holds with them.
#![allow(clippy::unwrap_used)]

mod common;

use common::{ARM7, NoJump, UR10, commanded_pose, in_sensor_frame};
use fdcc::spatial::{Vec3, axis_angle, log_rotation};
use fdcc::{Controller, Params, Transform};

/// What a run saw: the fastest linear and angular speed of the commanded
/// tool pose between two updates, the last pose, and every pose.
struct Run {
    linear: f64,
    angular: f64,
    poses: Vec<Transform>,
}

/// Runs `c` closed loop on an ideal robot at `rate` for `duration`, with
/// `sensor` giving the base-frame force on the tool, checking the no-jump
/// rule on every update.
fn run(c: &mut Controller, rate: f64, duration: f64, sensor: impl Fn(&Controller) -> Vec3) -> Run {
    let period = 1.0 / rate;
    let mut rule = NoJump::new(c);
    let mut before = commanded_pose(c);
    let mut out = Run {
        linear: 0.0,
        angular: 0.0,
        poses: Vec::new(),
    };
    for _ in 0..(duration * rate).round() as usize {
        let q = c.q_command().to_vec();
        let w = in_sensor_frame(c, sensor(c));
        c.update(&q, &w, period).unwrap();
        rule.check(c, &q, period).unwrap();
        let now = commanded_pose(c);
        out.linear = out.linear.max((now.pos - before.pos).norm() / period);
        out.angular = out
            .angular
            .max(log_rotation(&(now.rot * before.rot.transpose())).norm() / period);
        out.poses.push(now);
        before = now;
    }
    out
}

/// A case of the speed test: its name, how long it runs, what it does to
/// the controller first, and the push on the tool (base frame).
type Case<'a> = (&'static str, f64, &'a dyn Fn(&mut Controller), Vec3);

fn limited(speed: [f64; 2], max_joint_acceleration: f64) -> Params {
    Params {
        max_cartesian_velocity: speed,
        max_joint_acceleration,
        ..Params::default()
    }
}

/// The speed of the command (its pose's change over each period, as a
/// safety controller measures it) stays at the limit on a 1 m target jump, a
/// 1 rad turn of the target and a 500 N push, where without the limit it is
/// several times faster; with and without joint acceleration limits, on a
/// six- and a seven-joint arm.
#[test]
fn the_tool_never_moves_faster_than_the_speed_limit() {
    let cap = [0.25, 0.2];
    let no_push = |_: &Controller| Vec3::zeros();
    for robot in [&UR10, &ARM7] {
        for amax in [f64::INFINITY, 20.0] {
            let jump = |c: &mut Controller| {
                let mut t = *c.target_pose();
                t.pos += Vec3::new(-0.6, 0.5, 0.6).normalize();
                c.set_target_pose(&t).unwrap();
            };
            let turn = |c: &mut Controller| {
                let mut t = *c.target_pose();
                t.rot = axis_angle(&Vec3::new(0.3, -0.2, 1.0).normalize(), 1.0) * t.rot;
                c.set_target_pose(&t).unwrap();
            };
            // Unlimited, the same cases are much faster: the limit is what holds them.
            let mut free = robot.controller(&limited([0.0, 0.0], amax));
            jump(&mut free);
            let fast = run(&mut free, robot.rate, 1.0, no_push);
            assert!(
                fast.linear > 2.0 * cap[0],
                "{}: only {} m/s free",
                robot.name,
                fast.linear
            );

            // The step's kinematics are those at its start; the pose's
            // curvature over a step adds a relative 1e-3 at most. With joint
            // acceleration limits the twist the previous step left can grow
            // (J changes under a fast self-motion) faster than the joints may
            // brake, by 0.7 % here: the joint limits win.
            let over = if amax.is_finite() { 1.01 } else { 1.002 };
            let push = |_: &mut Controller| {};
            let cases: [Case; 3] = [
                ("jump", 3.0, &jump, Vec3::zeros()),
                ("turn", 4.0, &turn, Vec3::zeros()),
                ("push", 1.0, &push, Vec3::new(0.0, 500.0, 0.0)),
            ];
            let name = robot.name;
            for (what, duration, setup, force) in cases {
                let mut c = robot.controller(&limited(cap, amax));
                setup(&mut c);
                let r = run(&mut c, robot.rate, duration, |_| force);
                eprintln!(
                    "{name} amax {amax}: {what} {} m/s {} rad/s",
                    r.linear, r.angular
                );
                assert!(r.linear <= cap[0] * over, "{name} {what}: {} m/s", r.linear);
                assert!(
                    r.angular <= cap[1] * over,
                    "{name} {what}: {} rad/s",
                    r.angular
                );
                // Each case also turns (or moves) the tool: one of the
                // limits is what holds it.
                assert!(
                    r.linear >= 0.95 * cap[0] || r.angular >= 0.95 * cap[1],
                    "{name} {what}: the limits were never reached"
                );
            }
        }
    }
}

/// A target 1 m away pulls with the force limit, towards the target; a
/// turned one with the torque limit; without the limits the spring is
/// linear (500 N at 1 m).
#[test]
fn the_spring_wrench_saturates_at_its_limit() {
    let check = |limits: [f64; 2], expect_force: f64, expect_torque: f64| {
        let mut c = UR10.controller(&Params {
            max_spring_wrench: limits,
            ..Params::default()
        });
        let pose = *c.target_pose();
        let offset = Vec3::new(0.6, -0.8, 0.0);
        let turn = axis_angle(&Vec3::z(), 0.5);
        c.set_target_pose(&Transform::new(turn * pose.rot, pose.pos + offset))
            .unwrap();
        let q = c.q_command().to_vec();
        c.update(&q, &[0.0; 6], 0.001).unwrap();
        let s = c.state().spring_wrench;
        let (f, m) = (
            s.fixed_rows::<3>(0).into_owned(),
            s.fixed_rows::<3>(3).into_owned(),
        );
        assert!((f.norm() - expect_force).abs() < 1e-9 * expect_force, "{f}");
        assert!(
            (m.norm() - expect_torque).abs() < 1e-9 * expect_torque,
            "{m}"
        );
        // Still towards the target: along the offset and about z.
        assert!(f.normalize().dot(&offset.normalize()) > 1.0 - 1e-9, "{f}");
        assert!(m.normalize().dot(&Vec3::z()) > 1.0 - 1e-9, "{m}");
    };
    check([20.0, 2.0], 20.0, 2.0);
    check([f64::INFINITY, 0.0], 500.0, 15.0);
    check([0.0, 100.0], 500.0, 15.0);
}

/// A box around the start pose, 0.1 m each way.
fn boxed(c: &mut Controller, amax: f64) -> (Vec3, Vec3) {
    let p = c.target_pose().pos;
    let (lo, hi) = (p - Vec3::repeat(0.1), p + Vec3::repeat(0.1));
    let mut params = *c.params();
    params.workspace_enabled = true;
    params.workspace_min = lo.into();
    params.workspace_max = hi.into();
    params.max_joint_acceleration = amax;
    c.set_params(&params).unwrap();
    (lo, hi)
}

fn outside(p: &Vec3, lo: &Vec3, hi: &Vec3) -> f64 {
    (0..3)
        .map(|k| (lo[k] - p[k]).max(p[k] - hi[k]))
        .fold(f64::NEG_INFINITY, f64::max)
}

impl Run {
    /// How far the run's furthest pose was outside the box (negative: inside).
    fn furthest_outside(&self, lo: &Vec3, hi: &Vec3) -> f64 {
        self.poses
            .iter()
            .map(|p| outside(&p.pos, lo, hi))
            .fold(f64::NEG_INFINITY, f64::max)
    }
}

/// A target beyond a wall: the tool stops at the wall and slides along it to
/// the target's place there; a push towards the wall does not get it through.
#[test]
fn the_workspace_box_holds_against_targets_and_pushes() {
    for robot in [&UR10, &ARM7] {
        // With or without acceleration limits the tool stops at the wall
        // (with them, the approach follows the wall's braking curve; as a
        // plain hard stop it went a centimetre past it at 30 rad/s^2).
        for (amax, slack) in [(f64::INFINITY, 1e-6), (30.0, 1e-6)] {
            let mut c = robot.controller(&Params::default());
            let (lo, hi) = boxed(&mut c, amax);
            let mut target = *c.target_pose();
            target.pos += Vec3::new(0.5, 0.05, -0.03);
            c.set_target_pose(&target).unwrap();
            let r = run(&mut c, robot.rate, 4.0, |_| Vec3::zeros());
            let worst = r.furthest_outside(&lo, &hi);
            let end = r.poses.last().unwrap().pos;
            let name = robot.name;
            eprintln!(
                "{name} amax {amax}: at most {worst:e} m out, ends at {:?}, wall {}, target {:?}",
                end.as_slice(),
                hi.x,
                target.pos.as_slice()
            );
            assert!(worst <= slack, "{name}: {worst} m outside the box");
            assert!(
                (end.x - hi.x).abs() < 1e-4,
                "{name}: not at the wall: {end}"
            );
            // Sliding: y and z went where the target is.
            assert!((end.y - target.pos.y).abs() < 1e-3, "{name}: {end}");
            assert!((end.z - target.pos.z).abs() < 1e-3, "{name}: {end}");

            let mut c = robot.controller(&Params::default());
            let (lo, hi) = boxed(&mut c, amax);
            let r = run(&mut c, robot.rate, 3.0, |_| Vec3::new(0.0, 0.0, -200.0));
            let worst = r.furthest_outside(&lo, &hi);
            let end = r.poses.last().unwrap().pos;
            eprintln!("{name} amax {amax}: pushed, at most {worst:e} m out");
            assert!(worst <= slack, "{name}: pushed {worst} m through the wall");
            assert!(
                (end.z - lo.z).abs() < 1e-4,
                "{name}: not at the floor {end}"
            );
        }
    }
}

/// A tool that starts outside the box is never taken further out, and
/// comes back no faster than the return speed unless its spring brings it.
#[test]
fn a_tool_outside_the_box_goes_no_further_out() {
    let mut c = UR10.controller(&Params::default());
    let p = c.target_pose().pos;
    let mut params = *c.params();
    params.workspace_enabled = true;
    params.workspace_min = (p + Vec3::new(0.05, -0.1, -0.1)).into();
    params.workspace_max = (p + Vec3::new(0.2, 0.1, 0.1)).into();
    c.set_params(&params).unwrap();
    // The target where the tool is (outside), a push further out.
    let r = run(&mut c, UR10.rate, 2.0, |_| Vec3::new(-100.0, 0.0, 0.0));
    let xs: Vec<f64> = r.poses.iter().map(|t| t.pos.x).collect();
    assert!(
        xs.windows(2).all(|w| w[1] >= w[0] - 1e-9),
        "went further out"
    );
    let back = xs.last().unwrap() - p.x;
    assert!(
        back > 0.0 && back <= 2.0 * 0.01 * 1.01,
        "came back {back} m in 2 s"
    );
}
