//! The stiff-servo arm (`fdcc_cli::servo`): industrial joint position loops
//! on the URDF's rigid-body dynamics, commands held per cycle. Checked
//! against closed forms (its static stiffness), and shown to reproduce the
//! contact bounce that a first-order-lag robot hides.
#![allow(clippy::unwrap_used)]

use fdcc::spatial::Vec3;
use fdcc_cli::robots;
use fdcc_cli::servo::{GRAVITY, ServoOptions, StiffServoArm};
use fdcc_cli::stability::{Law, Press, RobotModel, run};

fn ur10_arm(opts: &ServoOptions) -> (fdcc::Model, fdcc::FrameId, StiffServoArm) {
    let robot = robots::ur10();
    let model = robot.model().unwrap();
    let tcp = model.frame_id("tcp").unwrap();
    let arm = StiffServoArm::new(&robot, robot.rate, opts).unwrap();
    (model, tcp, arm)
}

/// Fig. 8's press on the stiff servos: 20 N from 5 mm above, 125 Hz, one
/// cycle of dead time; the normal force per cycle.
fn press(params: &fdcc::Params, stiffness: f64, duration: f64) -> Vec<(f64, f64)> {
    let p = Press {
        force: 20.0,
        gap: 0.005,
        duration,
        stiffness,
        damping: 300.0,
        rate: 125.0,
        delay: 1,
        model: RobotModel::Servo(1e6),
        tool_mass: 0.0,
        tool_com: 0.0,
        step: 0.0,
    };
    let tr = run(&robots::ur10_tool_down(), &Law::Fdcc(Box::new(*params)), &p).unwrap();
    tr.t.into_iter().zip(tr.force).collect()
}

/// A held command is reached within a few servo periods, and a constant
/// force at the tool deflects it by the closed form of a joint-space spring:
/// `dx = J K^-1 J^T F` with `K = k_p 1` (no gravity: the drives compensate).
#[test]
fn the_servo_follows_and_is_as_stiff_as_its_gain() {
    let opts = ServoOptions::default();
    let (model, tcp, mut arm) = ur10_arm(&opts);
    assert!(
        arm.substeps() >= 40,
        "{} servo steps per cycle",
        arm.substeps()
    );
    let q0 = arm.q().to_vec();
    let target: Vec<f64> = q0.iter().map(|q| q + 0.01).collect();
    for _ in 0..13 {
        arm.command(&target, &mut |_, _| Vec3::zeros());
    }
    let err = arm
        .q()
        .iter()
        .zip(&target)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    assert!(err < 1e-5, "0.1 s after a 0.01 rad step: {err} rad off");
    // A 100 N push along base x at the tool, held for 0.5 s.
    let (_, _, mut arm) = ur10_arm(&opts);
    let start = arm.tool_pose().pos;
    let push = Vec3::new(100.0, 0.0, 0.0);
    for _ in 0..63 {
        arm.command(&q0, &mut |_, _| push);
    }
    let moved = arm.tool_pose().pos - start;
    let mut data = fdcc::Data::new(&model);
    fdcc::forward_kinematics(&model, &mut data, &q0).unwrap();
    let j = fdcc::jacobian(&model, &mut data, tcp).clone();
    let jv = j.fixed_rows::<3>(0).into_owned();
    let expected = &jv * jv.transpose() * nalgebra::Vector3::new(100.0, 0.0, 0.0) / opts.stiffness;
    let expected = Vec3::new(expected[0], expected[1], expected[2]);
    assert!(
        (moved - expected).norm() < 0.05 * expected.norm(),
        "deflection {moved} against the closed form {expected}"
    );
}

/// Contact lost after the first touch, and the largest force after it.
fn bounce(f: &[(f64, f64)]) -> (Option<f64>, bool, f64) {
    let Some(i) = f.iter().position(|(_, x)| *x > 1.0) else {
        return (None, false, 0.0);
    };
    let t0 = f[i].0;
    let lost = f[i..].iter().any(|(t, x)| *t > t0 + 0.2 && *x <= 0.0);
    let peak = f[i..].iter().map(|(_, x)| *x).fold(0.0, f64::max);
    (Some(t0), lost, peak)
}

/// Fig. 8's press (20 N from 5 mm above, k_t = 900 N s/m, UR10 at 125 Hz,
/// one cycle of dead time) on stiff servos, without the stabilizer: on a
/// 1e5 N/m surface it rings and settles, on 1e6 N/m it bounces (contact
/// lost after the first touch, the force swinging past 100 N), and ten
/// times the damping calms it at the price of an approach many times
/// slower.
#[test]
fn the_papers_press_bounces_on_stiff_servos() {
    let params = |d: f64| {
        let mut p = fdcc::Params::default();
        p.damping[..3].fill(d);
        p.stabilizer_enabled = false;
        p
    };
    let soft_surface = press(&params(900.0), 1e5, 3.0);
    let (touch, lost, _) = bounce(&soft_surface);
    assert!(
        touch.is_some() && !lost,
        "1e5 N/m: {:?}",
        bounce(&soft_surface)
    );
    let last = soft_surface.last().unwrap().1;
    assert!(
        (last - 17.4).abs() < 0.5,
        "settled at {last} N (20 N less the spring's pull)"
    );

    let bouncing = press(&params(900.0), 1e6, 2.0);
    let (touch, lost, peak) = bounce(&bouncing);
    assert!(
        lost && peak > 100.0,
        "1e6 N/m: touch {touch:?}, lost {lost}, peak {peak} N"
    );

    let damped = press(&params(1e4), 1e6, 6.0);
    let (touch_damped, lost, peak) = bounce(&damped);
    let (touch, touch_damped) = (touch.unwrap(), touch_damped.expect("it touches"));
    assert!(!lost && peak < 30.0, "damped: lost {lost}, peak {peak} N");
    assert!(
        touch_damped > 5.0 * touch,
        "approach {touch} s against {touch_damped} s"
    );
}

/// The same press with the stabilizer (on by default): on 1e6 and 1e7 N/m
/// it keeps contact after the first touch, touching as early as without
/// it, and on 1e6 N/m settles within 2 N of its end force in half a second.
#[test]
fn the_stabilizer_calms_the_press_without_slowing_the_approach() {
    let mut on = fdcc::Params::default();
    on.damping[..3].fill(900.0);
    let off = fdcc::Params {
        stabilizer_enabled: false,
        ..on
    };
    for stiffness in [1e6, 1e7] {
        let calm = press(&on, stiffness, 2.0);
        let (touch, lost, peak) = bounce(&calm);
        let (touch_off, _, _) = bounce(&press(&off, stiffness, 2.0));
        let touch = touch.expect("it touches");
        assert!(!lost, "{stiffness} N/m: contact lost (peak {peak} N)");
        assert!(
            touch <= touch_off.unwrap() + 1e-9,
            "{stiffness} N/m: touches at {touch} s, {touch_off:?} s without the stabilizer"
        );
        let settled = calm
            .iter()
            .rev()
            .find(|(_, f)| (f - 17.4).abs() > 2.0)
            .map_or(touch, |(t, _)| *t);
        if stiffness > 1e6 {
            // Ten times stiffer than the stability map's criterion: contact
            // kept is what is asked there.
            continue;
        }
        assert!(
            settled - touch < 0.5,
            "{stiffness} N/m: still off by more than 2 N {} s after the touch",
            settled - touch
        );
    }
}

/// At rest, the sensor between flange and tool reads the tool's weight at
/// its centre of mass: `m g` in sensor axes and `c x m g` about the sensor.
#[test]
fn the_sensor_reads_the_tools_weight_at_its_centre_of_mass() {
    let robot = robots::ur10_tool_down();
    let (mass, com) = (11.0, 0.32);
    let opts = ServoOptions {
        tool_mass: mass,
        tool_com: com,
        ..ServoOptions::default()
    };
    let mut arm = StiffServoArm::new(&robot, robot.rate, &opts).unwrap();
    let q0 = robot.q0.clone();
    arm.command(&q0, &mut |_, _| Vec3::zeros());
    let model = robot.model().unwrap();
    let mut data = fdcc::Data::new(&model);
    fdcc::forward_kinematics(&model, &mut data, arm.q()).unwrap();
    let sensor = fdcc::frame_pose(&model, &data, model.frame_id(&robot.sensor).unwrap());
    let weight = sensor.rot.transpose() * Vec3::from(GRAVITY) * mass;
    let moment = Vec3::new(0.0, 0.0, com).cross(&weight);
    let r = arm.reading();
    for i in 0..3 {
        assert!(
            (r[i] - weight[i]).abs() < 0.05,
            "force {r:?} against {weight}"
        );
        assert!(
            (r[i + 3] - moment[i]).abs() < 0.02,
            "torque {r:?} against {moment}"
        );
    }
}
