//! The controller's contract: bad inputs are rejected and the command holds,
//! sensor handling (frames, taring, tool weight, sign), joint limits,
//! internal stepping and re-syncing.

#![allow(clippy::unwrap_used)] // tests fail loudly on purpose

mod common;

use common::{KR16, LWA4P, UR10, in_sensor_frame, max_diff, planar_limited, run_closed_loop};
use fdcc::{Controller, Error, Params, Transform, spatial::Vec3};

fn snapshot(c: &Controller) -> (Vec<f64>, Vec<f64>, fdcc::ControllerState) {
    (c.q_command().to_vec(), c.qd_command().to_vec(), c.state())
}

/// A UR10 controller at its start, with a target `offset` away.
fn ur10_towards(p: &Params, offset: Vec3) -> Controller {
    let mut c = UR10.controller(p);
    let start = c.state().pose;
    c.set_target_pose(&Transform::new(start.rot, start.pos + offset))
        .unwrap();
    c
}

/// A controller in motion (a target 5 cm away), so a held command is visible.
fn moving() -> (Controller, Vec<f64>) {
    let mut c = ur10_towards(&Params::default(), Vec3::new(0.05, 0.0, 0.0));
    let mut q = c.q_command().to_vec();
    for _ in 0..20 {
        c.update(&q, &[0.0; 6], 0.008).unwrap();
        q.copy_from_slice(c.q_command());
    }
    (c, q)
}

#[test]
fn every_bad_input_is_rejected_and_the_command_holds() {
    let (mut c, q) = moving();
    let good_wrench = [0.0; 6];
    let mut nan_q = q.clone();
    nan_q[2] = f64::NAN;
    let mut inf_q = q.clone();
    inf_q[0] = f64::INFINITY;
    let bad_updates: Vec<(Vec<f64>, [f64; 6], f64)> = vec![
        (nan_q, good_wrench, 0.008),
        (inf_q, good_wrench, 0.008),
        (q[..5].to_vec(), good_wrench, 0.008),
        (q.clone(), [0.0, f64::NAN, 0.0, 0.0, 0.0, 0.0], 0.008),
        (
            q.clone(),
            [0.0, 0.0, 0.0, 0.0, 0.0, f64::NEG_INFINITY],
            0.008,
        ),
        (q.clone(), good_wrench, f64::NAN),
        (q.clone(), good_wrench, 0.0),
        (q.clone(), good_wrench, -0.008),
        (q.clone(), good_wrench, 10.0),
        (q.clone(), good_wrench, f64::INFINITY),
    ];
    for (qm, w, period) in bad_updates {
        let before = snapshot(&c);
        let e = c.update(&qm, &w, period).expect_err("must be rejected");
        assert_eq!(snapshot(&c), before, "{e} changed the controller");
    }
    let before = snapshot(&c);
    let target = *c.target_pose();
    let mut bad_pose = target;
    bad_pose.pos.y = f64::NAN;
    assert!(c.set_target_pose(&bad_pose).is_err());
    let mut not_rotation = target;
    not_rotation.rot *= 2.0;
    assert!(c.set_target_pose(&not_rotation).is_err());
    assert_eq!(c.target_pose(), &target);
    assert!(
        c.set_target_wrench(&[f64::NAN, 0.0, 0.0, 0.0, 0.0, 0.0])
            .is_err()
    );
    let bad_params = Params {
        stiffness: [f64::INFINITY, 500.0, 500.0, 30.0, 30.0, 30.0],
        ..Params::default()
    };
    let e = c.set_params(&bad_params).unwrap_err();
    assert!(e.to_string().contains("stiffness[0]"), "{e}");
    assert_eq!(c.params(), &Params::default());
    assert!(c.reset(&[0.0; 3]).is_err());
    assert_eq!(snapshot(&c), before);
    // The motion then carries on from where it was.
    c.update(&q, &good_wrench, 0.008).unwrap();
    let step = max_diff(c.q_command(), &q);
    assert!(step > 0.0 && step < 1e-2);
}

#[test]
fn links_must_be_on_the_chain_and_params_valid() {
    let model = UR10.model();
    let p = Params::default();
    let e = Controller::new(&model, "nowhere", "sensor_link", &p).unwrap_err();
    assert_eq!(
        e.to_string(),
        "link `nowhere` (the compliance link) is not on the chain from the base to the tip"
    );
    assert!(matches!(
        Controller::new(&model, "tcp", "forearm", &p),
        Err(Error::LinkNotOnChain {
            role: "sensor link",
            ..
        })
    ));
    assert!(matches!(
        Controller::new(&model, "base_link", "sensor_link", &p),
        Err(Error::LinkNotOnChain { .. })
    ));
    let e = Controller::new(
        &model,
        "tcp",
        "sensor_link",
        &Params {
            link_mass: 0.0,
            ..p
        },
    )
    .unwrap_err();
    assert!(e.to_string().contains("link_mass"));
    // Any chain link works as the compliance point, e.g. the flange.
    assert!(Controller::new(&model, "tool0", "sensor_link", &p).is_ok());
}

#[test]
fn the_sensor_wrench_is_moved_to_the_compliance_point() {
    let mut c = KR16.controller(&Params::default());
    let f = [3.0, -2.0, 5.0];
    let m = [0.1, 0.4, -0.2];
    c.update(KR16.q0, &[f[0], f[1], f[2], m[0], m[1], m[2]], 0.001)
        .unwrap();
    // Poses of the sensor and the compliance point at the state the step used.
    let model = c.model();
    let mut data = fdcc::Data::new(model);
    fdcc::forward_kinematics(model, &mut data, KR16.q0).unwrap();
    let s = fdcc::frame_pose(model, &data, model.frame_id("sensor_link").unwrap());
    let p = fdcc::frame_pose(model, &data, model.frame_id("tcp").unwrap());
    let f_base = s.rot * Vec3::from(f);
    let m_base = s.rot * Vec3::from(m) + (s.pos - p.pos).cross(&f_base);
    let got = c.state().sensor_wrench;
    for i in 0..3 {
        assert!((got[i] - f_base[i]).abs() < 1e-12);
        assert!((got[i + 3] - m_base[i]).abs() < 1e-12);
    }
}

fn displacement_under(
    params: &Params,
    reading: impl Fn(&Controller) -> [f64; 6],
    tare_first: bool,
) -> Vec3 {
    let mut c = LWA4P.controller(params);
    let start = c.state().pose.pos;
    if tare_first {
        c.update(LWA4P.q0, &reading(&c), 0.01).unwrap();
        c.tare();
        c.reset(LWA4P.q0).unwrap();
    }
    let samples = run_closed_loop(&mut c, LWA4P.rate, 6.0, |_| None, |_, c| reading(c));
    samples.last().unwrap().pos - start
}

#[test]
fn taring_removes_a_constant_bias() {
    let bias = |_: &Controller| [4.0, -3.0, 2.0, 0.1, 0.0, -0.1];
    let p = Params::default();
    let moved = displacement_under(&p, bias, false);
    assert!(
        (moved.norm() - (4.0_f64.powi(2) + 9.0 + 4.0).sqrt() / 500.0).abs() < 1e-3,
        "untared bias moves the arm: {moved:?}"
    );
    let tared = displacement_under(&p, bias, true);
    assert!(
        tared.norm() < 1e-9,
        "tared bias still moved the arm {tared:?}"
    );
}

/// The tool's weight as a sensor at the controller's current orientation reads it.
fn tool_weight(c: &Controller, mass: f64, com: [f64; 3]) -> [f64; 6] {
    let model = c.model();
    let mut data = fdcc::Data::new(model);
    fdcc::forward_kinematics(model, &mut data, c.q_command()).unwrap();
    let r = fdcc::frame_pose(model, &data, model.frame_id("sensor_link").unwrap()).rot;
    let g = r.transpose() * Vec3::new(0.0, 0.0, -9.81 * mass);
    let m = Vec3::from(com).cross(&g);
    [g.x, g.y, g.z, m.x, m.y, m.z]
}

#[test]
fn tool_gravity_compensation_cancels_the_tool_weight() {
    let (mass, com) = (2.0, [0.01, -0.02, 0.08]);
    let weight = |c: &Controller| tool_weight(c, mass, com);
    let off = displacement_under(&Params::default(), weight, false);
    assert!(
        (off.z + 9.81 * mass / 500.0).abs() < 1e-3,
        "uncompensated weight sags the arm: {off:?}"
    );
    let p = Params {
        tool_mass: mass,
        tool_com: com,
        ..Params::default()
    };
    let on = displacement_under(&p, weight, false);
    assert!(
        on.norm() < 1e-9,
        "compensated weight still moved the arm {on:?}"
    );
}

#[test]
fn inverted_sensors_are_handled_by_the_parameter() {
    // -10 N along base x, as a sensor with the opposite sign reports it.
    let push = |c: &Controller| in_sensor_frame(c, Vec3::new(-10.0, 0.0, 0.0));
    let plain = displacement_under(&Params::default(), push, false);
    let inverted = displacement_under(
        &Params {
            invert_sensor_wrench: true,
            ..Params::default()
        },
        push,
        false,
    );
    assert!((plain.x + 0.02).abs() < 2e-4, "{plain:?}");
    assert!((inverted.x - 0.02).abs() < 2e-4, "{inverted:?}");
}

#[test]
fn position_limits_hold_the_virtual_state_and_stop_motion_into_them() {
    let model = planar_limited();
    let mut c = Controller::new(&model, "tip", "tip", &Params::default()).unwrap();
    let q0 = [0.0, 1.0];
    c.reset(&q0).unwrap();
    // Pull the tip hard around the base: joint 1 runs into its +0.1 limit.
    let mut q = q0.to_vec();
    for _ in 0..500 {
        c.update(&q, &[-40.0, 40.0, 0.0, 0.0, 0.0, 0.0], 0.008)
            .unwrap();
        q.copy_from_slice(c.q_command());
        assert!(q[0] <= 0.1 && q[0] >= -0.1, "q1 = {}", q[0]);
    }
    assert_eq!(q[0].abs(), 0.1, "joint 1 rests on a limit");
    assert!(
        c.qd_command()[0] * q[0] <= 0.0,
        "no velocity into the limit"
    );
}

#[test]
fn velocity_limits_bound_every_step() {
    let vmax = 0.05;
    let p = Params {
        max_joint_velocity: vmax,
        ..Params::default()
    };
    let mut c = ur10_towards(&p, Vec3::new(0.3, -0.3, 0.2));
    let mut q = c.q_command().to_vec();
    let period = 0.008;
    let mut fastest = 0.0_f64;
    for _ in 0..200 {
        c.update(&q, &[0.0; 6], period).unwrap();
        for (a, b) in c.q_command().iter().zip(&q) {
            assert!((a - b).abs() <= vmax * period + 1e-12);
        }
        fastest = fastest.max(c.qd_command().iter().fold(0.0, |m, v| m.max(v.abs())));
        q.copy_from_slice(c.q_command());
    }
    assert!(
        fastest <= vmax && fastest > 0.9 * vmax,
        "fastest joint {fastest}"
    );
}

#[test]
fn the_motion_does_not_depend_on_the_callers_period() {
    let run = |period: f64| {
        let mut c = ur10_towards(&Params::default(), Vec3::new(0.0, 0.05, 0.02));
        let mut q = c.q_command().to_vec();
        for _ in 0..(1.0 / period).round() as usize {
            c.update(&q, &[1.0, 0.0, 0.0, 0.0, 0.0, 0.0], period)
                .unwrap();
            q.copy_from_slice(c.q_command());
        }
        q
    };
    let fast = run(0.001);
    // Multiples of the internal step run the very same steps.
    for period in [0.002, 0.008, 0.01] {
        let diff = max_diff(&fast, &run(period));
        assert!(diff < 1e-9, "period {period}: commands differ by {diff}");
    }
    // Other periods are split into equal steps near 1 ms (12.5 ms: 13 of
    // 0.96 ms; 3.3 ms: 3 of 1.1 ms): the same motion to the discretisation.
    for period in [0.0125, 0.0033, 0.0007] {
        let diff = max_diff(&fast, &run(period));
        assert!(
            diff > 0.0 && diff < 1e-5,
            "period {period}: commands differ by {diff}"
        );
    }
    // A period shorter than the internal step is one step of its length:
    // every update moves the command (no update holds it for lack of time).
    let mut c = ur10_towards(&Params::default(), Vec3::new(0.0, 0.05, 0.02));
    let q0 = c.q_command().to_vec();
    c.update(&q0, &[0.0; 6], 0.0004).unwrap();
    assert_ne!(c.q_command(), &q0[..], "a short period still moves");
}

#[test]
fn a_jittering_period_moves_the_arm_as_a_steady_one() {
    // Periods alternating 7.96 ms and 8.04 ms (a host's jitter) give steps of
    // 0.995 and 1.005 ms, which reuse one set of step constants: the motion
    // is the steady 8 ms one to the discretisation.
    let run = |jitter: f64| {
        let mut c = ur10_towards(&Params::default(), Vec3::new(0.0, 0.05, 0.02));
        let mut q = c.q_command().to_vec();
        for k in 0..250 {
            let period = if k % 2 == 0 {
                0.008 - jitter
            } else {
                0.008 + jitter
            };
            c.update(&q, &[1.0, 0.0, 0.0, 0.0, 0.0, 0.0], period)
                .unwrap();
            q.copy_from_slice(c.q_command());
        }
        c.state().pose.pos
    };
    let steady = run(0.0);
    let jittering = run(0.00004);
    let off = (steady - jittering).norm();
    assert!(off > 0.0 && off < 1e-6, "{off} m apart");
}

#[test]
fn solver_iterations_run_a_fixed_number_of_steps_per_update() {
    let p = Params {
        solver_iterations: 8,
        ..Params::default()
    };
    let mut by_iterations = UR10.controller(&p);
    let mut by_rate = UR10.controller(&Params::default());
    for c in [&mut by_iterations, &mut by_rate] {
        let start = c.state().pose;
        c.set_target_pose(&Transform::new(
            start.rot,
            start.pos + Vec3::new(0.05, 0.0, 0.0),
        ))
        .unwrap();
        let mut q = c.q_command().to_vec();
        for _ in 0..100 {
            c.update(&q, &[0.0; 6], 0.008).unwrap();
            q.copy_from_slice(c.q_command());
        }
    }
    // 8 iterations of 1 ms per 8 ms period is exactly the 1 kHz internal rate.
    let diff = max_diff(by_iterations.q_command(), by_rate.q_command());
    assert!(diff < 1e-12, "{diff}");
}

#[test]
fn a_robot_far_from_the_virtual_model_is_resynced() {
    let (mut c, q) = moving();
    // Protective stop: the robot went somewhere else and reports it.
    let mut stopped = q.clone();
    stopped[1] += 0.3;
    assert!(!c.resynced());
    c.update(&stopped, &[0.0; 6], 0.008).unwrap();
    let diff = max_diff(c.q_command(), &stopped);
    assert!(
        diff < 1e-12,
        "command restarts from the measured joints (off by {diff})"
    );
    assert_eq!(c.target_pose(), &c.state().pose, "and holds still there");
    assert!(c.resynced(), "the engine says it re-synced");
    // A rejected update leaves the flag; the next accepted one clears it.
    assert!(c.update(&stopped, &[0.0; 6], -1.0).is_err());
    assert!(c.resynced());
    c.update(&stopped, &[0.0; 6], 0.008).unwrap();
    assert!(!c.resynced());
    // Small tracking errors do not re-sync.
    let (mut c, q) = moving();
    let mut lagging = q.clone();
    lagging[0] -= 0.01;
    let before = c.q_command().to_vec();
    c.update(&lagging, &[0.0; 6], 0.008).unwrap();
    let step = max_diff(c.q_command(), &before);
    assert!(
        step < 5e-3,
        "a lag below the tolerance must not move the command to the robot"
    );
    assert!(!c.resynced());
}

#[test]
fn sync_to_measured_closes_the_loop_through_the_measured_joints() {
    // The arm sags: it reports joint 4 0.02 rad off whatever it is
    // commanded. With sync_to_measured the model sees the arm where it is
    // and moves the command until the measured tool is on the target; the
    // pure virtual model (the default) ignores the measurements.
    let sag = |cmd: &[f64]| {
        let mut m = cmd.to_vec();
        m[3] += 0.02;
        m
    };
    for sync in [true, false] {
        let p = Params {
            sync_to_measured: sync,
            ..Params::default()
        };
        let mut c = UR10.controller(&p);
        let target = *c.target_pose();
        let mut measured = sag(c.q_command());
        // 12 s: the rotational spring's time constant is k_r / c_r = 2.5 s.
        for _ in 0..1500 {
            c.update(&measured, &[0.0; 6], 0.008).unwrap();
            measured = sag(c.q_command());
        }
        let model = c.model();
        let mut data = fdcc::Data::new(model);
        fdcc::forward_kinematics(model, &mut data, &measured).unwrap();
        let tool = fdcc::frame_pose(model, &data, model.frame_id("tcp").unwrap());
        let off = (tool.pos - target.pos).norm();
        let moved = max_diff(c.q_command(), UR10.q0);
        if sync {
            assert!(
                off < 1e-4,
                "the measured tool reaches the target ({off} m off)"
            );
            let joints = max_diff(&measured, UR10.q0);
            assert!(
                joints < 1e-3,
                "the measured joints are back where they started ({joints})"
            );
        } else {
            assert!(moved < 1e-12, "the pure virtual model holds ({moved})");
        }
    }
}

#[test]
fn reset_holds_the_arm_still_where_it_is() {
    let (mut c, q) = moving();
    c.set_target_wrench(&[5.0, 0.0, 0.0, 0.0, 0.0, 0.0])
        .unwrap();
    c.reset(&q).unwrap();
    assert_eq!(c.q_command(), &q[..]);
    assert!(c.qd_command().iter().all(|v| *v == 0.0));
    assert_eq!(c.target_pose(), &c.state().pose);
    for _ in 0..50 {
        c.update(&q, &[0.0; 6], 0.008).unwrap();
    }
    let moved = max_diff(c.q_command(), &q);
    assert!(moved < 1e-12, "{moved}");
}

#[test]
fn the_first_update_starts_from_the_measured_joints() {
    let model = UR10.model();
    let mut c = Controller::new(&model, "tcp", "sensor_link", &Params::default()).unwrap();
    c.update(UR10.q0, &[0.0; 6], 0.008).unwrap();
    let diff = max_diff(c.q_command(), UR10.q0);
    assert!(diff < 1e-12);
}

#[test]
fn the_derivative_gain_changes_the_transient_not_the_equilibrium() {
    let push = |c: &Controller| in_sensor_frame(c, Vec3::new(0.0, 8.0, 0.0));
    let mut early = Vec::new();
    for kd in [0.0, 0.02, 0.2] {
        let p = Params {
            pd_d: [kd; 6],
            ..Params::default()
        };
        let mut c = UR10.controller(&p);
        let start = c.state().pose.pos;
        let samples = run_closed_loop(&mut c, UR10.rate, 6.0, |_| None, |_, c| push(c));
        early.push(samples[10].pos.y - start.y);
        let d = samples.last().unwrap().pos.y - start.y;
        // No integral action anywhere: the equilibrium is the spring's F / c.
        assert!(
            (d - 8.0 / 500.0).abs() < 0.01 * 8.0 / 500.0,
            "deflection {d}"
        );
    }
    assert!(
        (early[0] - early[1]).abs() > 1e-5 && (early[1] - early[2]).abs() > 1e-5,
        "k_d must shape the transient: {early:?}"
    );
}

#[test]
fn taring_with_a_tool_keeps_compensating_in_new_orientations() {
    let (mass, com) = (1.5, [0.0, 0.01, 0.06]);
    let bias = [1.5, -0.5, 2.0, 0.05, -0.02, 0.01];
    let p = Params {
        tool_mass: mass,
        tool_com: com,
        ..Params::default()
    };
    let mut c = KR16.controller(&p);
    let reading = |c: &Controller| {
        let w = tool_weight(c, mass, com);
        std::array::from_fn(|i| w[i] + bias[i])
    };
    c.update(KR16.q0, &reading(&c), 0.012).unwrap();
    c.tare();
    c.reset(KR16.q0).unwrap();
    // Turn the tool 0.4 rad about base x: the weight moves around in the
    // sensor frame while the bias does not.
    let start = c.state().pose;
    let turned = Transform::new(
        fdcc::spatial::axis_angle(&Vec3::x(), 0.4) * start.rot,
        start.pos,
    );
    // The rotational time constant is k_r / c_r = 2.5 s; wait ten of them.
    let samples = run_closed_loop(&mut c, KR16.rate, 25.0, |_| Some(turned), |_, c| reading(c));
    let end = samples.last().unwrap().pos;
    assert!(
        (end - turned.pos).norm() < 1e-4,
        "off by {} m",
        (end - turned.pos).norm()
    );
    let rot_err =
        fdcc::spatial::log_rotation(&(turned.rot * c.state().pose.rot.transpose())).norm();
    assert!(rot_err < 1e-4, "rotation off by {rot_err} rad");
}

#[test]
fn acceleration_limits_bound_every_velocity_change() {
    let amax = 0.5;
    let p = Params {
        max_joint_acceleration: amax,
        ..Params::default()
    };
    let mut c = ur10_towards(&p, Vec3::new(0.1, 0.1, -0.1));
    let mut q = c.q_command().to_vec();
    let mut qd = c.qd_command().to_vec();
    let period = 0.008;
    let mut hardest = 0.0_f64;
    for _ in 0..200 {
        c.update(&q, &[0.0; 6], period).unwrap();
        let change = max_diff(c.qd_command(), &qd);
        assert!(
            change <= amax * period + 1e-12,
            "velocity changed by {change} in one cycle"
        );
        hardest = hardest.max(change / period);
        q.copy_from_slice(c.q_command());
        qd.copy_from_slice(c.qd_command());
    }
    assert!(
        hardest > 0.9 * amax,
        "the limit should be reached ({hardest})"
    );
}

/// `R diag(g) R^T v` for a 6-vector, per 3-block: a gain along the axes of
/// the frame `R`, applied to a vector in base axes.
fn along_axes(r: &fdcc::spatial::Mat3, g: &[f64; 6], v: &fdcc::spatial::Vec6) -> [f64; 6] {
    let block =
        |gains: [f64; 3], x: Vec3| r * Vec3::from(gains).component_mul(&(r.transpose() * x));
    let l = block([g[0], g[1], g[2]], v.fixed_rows::<3>(0).into());
    let a = block([g[3], g[4], g[5]], v.fixed_rows::<3>(3).into());
    [l.x, l.y, l.z, a.x, a.y, a.z]
}

#[test]
fn the_wrenches_of_fig_4_have_their_closed_forms() {
    let p = Params {
        stiffness: [400.0, 500.0, 650.0, 20.0, 30.0, 45.0],
        damping: [250.0, 310.0, 330.0, 60.0, 75.0, 90.0],
        end_effector_inertia: [0.05, 0.04, 0.03, 0.004, -0.002, 0.001],
        pd_p: [1.0, 0.9, 1.1, 0.8, 1.2, 1.0],
        solver_iterations: 1,
        ..Params::default()
    };
    let dt = 0.002;
    let mut c = ur10_towards(&p, Vec3::new(0.04, -0.03, 0.02));
    c.set_target_wrench(&[1.0, 2.0, -1.5, 0.1, 0.0, 0.2])
        .unwrap();
    let sensor = [3.0, -2.0, 5.0, 0.1, 0.4, -0.2];
    let mut q = c.q_command().to_vec();
    for _ in 0..10 {
        c.update(&q, &sensor, dt).unwrap();
        q.copy_from_slice(c.q_command());
    }
    let before = c.state();
    c.update(&q, &sensor, dt).unwrap();
    let s = c.state();
    let r = before.pose.rot;
    let near = |what: &str, got: &fdcc::spatial::Vec6, want: [f64; 6]| {
        let d = max_diff(got.as_slice(), &want);
        assert!(
            d < 1e-9 * (1.0 + want.iter().map(|x| x.abs()).fold(0.0, f64::max)),
            "{what}: {got:?} vs {want:?}"
        );
    };
    // Eq. 2: K on the pose error of the step's start, along the compliance axes.
    let target = c.target_pose();
    let error = fdcc::spatial::join(
        &(target.pos - before.pose.pos),
        &fdcc::spatial::log_rotation(&(target.rot * r.transpose())),
    );
    near(
        "spring",
        &s.spring_wrench,
        along_axes(&r, &p.stiffness, &error),
    );
    // Eq. 4: F_in = -M xdd, with I along the compliance axes.
    let (a_lin, a_ang) = (
        s.acceleration.fixed_rows::<3>(0),
        s.acceleration.fixed_rows::<3>(3),
    );
    let i_ang = r * p.inertia_matrix() * r.transpose() * a_ang;
    let m = p.end_effector_mass;
    near(
        "inertia",
        &s.inertia_wrench,
        [
            -m * a_lin[0],
            -m * a_lin[1],
            -m * a_lin[2],
            -i_ang[0],
            -i_ang[1],
            -i_ang[2],
        ],
    );
    // Eq. 3, implicit: the damper acts on the twist at the end of the step.
    let twist_end = before.twist + s.acceleration * dt;
    let damper = along_axes(&r, &p.damping, &twist_end).map(|x| -x);
    near("damper", &s.damper_wrench, damper);
    // Eq. 8: the net wrench is their sum, and without D gains eq. 13 is k_p F_net.
    let net =
        s.sensor_wrench + s.target_wrench + s.spring_wrench + s.damper_wrench + s.inertia_wrench;
    near("net", &s.net_wrench, net.into());
    near(
        "control",
        &s.control_wrench,
        along_axes(&r, &p.pd_p, &s.net_wrench),
    );
    // New parameters change the next step, not the report of the last one.
    c.set_params(&Params::default()).unwrap();
    assert_eq!(c.state(), s);
}

#[test]
fn a_numerical_failure_keeps_the_last_command() {
    let mut c = UR10.controller(&Params::default());
    let q = c.q_command().to_vec();
    // Wrench products overflow: the forward dynamics give NaN.
    let huge = [1e308, -1e308, 1e308, 1e308, -1e308, 1e308];
    let (q_before, qd_before) = (c.q_command().to_vec(), c.qd_command().to_vec());
    let result = c.update(&q, &huge, 0.001);
    assert!(matches!(result, Err(Error::Numerical(_))), "{result:?}");
    assert_eq!(c.q_command(), &q_before[..]);
    assert_eq!(c.qd_command(), &qd_before[..]);
}

/// A parameter set by its path changes what the controller does exactly as
/// the same change through `set_params`; a rejected one changes nothing.
#[test]
fn a_parameter_set_by_path_is_the_same_as_set_params() {
    let model = UR10.model();
    let q = UR10.q0;
    let push = [10.0, 0.0, 0.0, 0.0, 0.0, 0.0];
    let mut by_path = Controller::new(&model, "tcp", "sensor_link", &Params::default()).unwrap();
    let mut by_struct = by_path.clone();
    by_path.reset(q).unwrap();
    by_struct.reset(q).unwrap();
    by_path.set_param("stiffness/trans_x", 900.0).unwrap();
    by_path.set_param("nullspace/damping", 0.3).unwrap();
    let p = Params {
        stiffness: [900.0, 500.0, 500.0, 30.0, 30.0, 30.0],
        nullspace_damping: 0.3,
        ..Params::default()
    };
    by_struct.set_params(&p).unwrap();
    assert_eq!(by_path.params(), &p);
    assert_eq!(by_path.param("stiffness/trans_x"), Ok(900.0));
    for _ in 0..50 {
        by_path.update(q, &push, 0.008).unwrap();
        by_struct.update(q, &push, 0.008).unwrap();
    }
    assert_eq!(by_path.q_command(), by_struct.q_command());
    // Rejected: unknown, out of range, or invalid as a whole.
    assert_eq!(
        by_path.set_param("stiffness/x", 1.0),
        Err(fdcc::Error::UnknownParameter)
    );
    assert!(by_path.set_param("damping/rot_z", -1.0).is_err());
    by_path
        .set_param("workspace/max_x", -2000.0)
        .expect_err("below workspace/min_x");
    assert_eq!(by_path.params(), &p);
}

/// The table's live column is the truth: every live row is taken by a
/// controller that is running (pressed, in motion), keeps its value, and
/// the updates after it go on with finite commands.
#[test]
fn every_live_row_changes_a_running_controller() {
    let push = [10.0, 0.0, 5.0, 0.0, 0.2, 0.0];
    let mut rows = 0;
    for row in fdcc::params::table::rows().filter(|r| r.live) {
        let mut c = UR10.controller(&Params::default());
        let mut q = UR10.q0.to_vec();
        for _ in 0..25 {
            c.update(&q, &push, 0.008).unwrap();
            q.copy_from_slice(c.q_command());
        }
        let value = row.example_value();
        c.set_param(row.path, value)
            .unwrap_or_else(|e| panic!("{}: {e}", row.path));
        assert_eq!(c.param(row.path), Ok(value), "{}", row.path);
        for _ in 0..25 {
            c.update(&q, &push, 0.008)
                .unwrap_or_else(|e| panic!("{}: {e}", row.path));
            assert!(c.q_command().iter().all(|x| x.is_finite()), "{}", row.path);
            q.copy_from_slice(c.q_command());
        }
        assert_eq!(c.param(row.path), Ok(value), "{} kept", row.path);
        rows += 1;
    }
    assert!(rows > 60, "{rows} live rows");
}
