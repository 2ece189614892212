//! The behaviours of the paper's experiments on the embedded robots, with the paper's
//! parameters, driving an ideal position-controlled robot at its own rate.

#![allow(clippy::unwrap_used)] // tests fail loudly on purpose

mod common;

use common::{
    ARM7, KR16, LWA4P, ROBOTS, UR10, in_sensor_frame, linear_step, max_diff, run_closed_loop,
};
use fdcc::{Params, Transform, spatial::Vec3};

const STEP: f64 = 0.05;
const WINDOW: f64 = 4.0;

/// Fig. 9: 50 mm steps along x, y, z every 4 s.
#[test]
fn position_steps_reach_the_target_without_overshoot_on_all_robots() {
    let p = Params::default();
    // Effective inertia of the implicitly solved loop: I + m_model / k_p (docs/architecture.md, Implicit terms).
    let m_eff = p.end_effector_mass + p.end_effector_mass / p.pd_p[0];
    for robot in ROBOTS {
        let mut ctrl = robot.controller(&p);
        let start = ctrl.state().pose;
        let samples = run_closed_loop(
            &mut ctrl,
            robot.rate,
            3.0 * WINDOW,
            |t| {
                let mut offset = Vec3::zeros();
                for axis in 0..3 {
                    if t >= axis as f64 * WINDOW {
                        offset[axis] = STEP;
                    }
                }
                Some(Transform::new(start.rot, start.pos + offset))
            },
            |_, _| [0.0; 6],
        );
        for axis in 0..3 {
            let t0 = axis as f64 * WINDOW;
            let window: Vec<_> = samples
                .iter()
                .filter(|s| s.t > t0 && s.t <= t0 + WINDOW)
                .collect();
            let disp = |s: &common::Sample| s.pos - start.pos;
            let reached = disp(window.last().unwrap())[axis];
            assert!(
                reached >= 0.95 * STEP,
                "{} axis {axis}: reached {reached} of {STEP}",
                robot.name
            );
            let peak = window
                .iter()
                .map(|s| disp(s)[axis])
                .fold(f64::MIN, f64::max);
            assert!(
                peak - STEP < 0.5e-3,
                "{} axis {axis}: overshoot {} m",
                robot.name,
                peak - STEP
            );
            for other in (0..3).filter(|&o| o != axis) {
                let expected = if other < axis { STEP } else { 0.0 };
                let cross = window
                    .iter()
                    .map(|s| (disp(s)[other] - expected).abs())
                    .fold(0.0, f64::max);
                assert!(
                    cross < 2e-3,
                    "{} axis {axis}: cross-axis {other} moved {cross} m",
                    robot.name
                );
            }
            let worst = window
                .iter()
                .map(|s| {
                    (disp(s)[axis]
                        - STEP * linear_step(m_eff, p.damping[axis], p.stiffness[axis], s.t - t0))
                    .abs()
                })
                .fold(0.0, f64::max);
            assert!(
                worst < 1e-3,
                "{} axis {axis}: {worst} m from the linear model",
                robot.name
            );
        }
    }
}

/// Fig. 9 (robot-agnostic): the same parameters give nearly the same step on
/// all three robots.
#[test]
fn step_responses_agree_across_robots() {
    let p = Params::default();
    let mut curves = Vec::new();
    for robot in ROBOTS {
        let mut ctrl = robot.controller(&p);
        let start = ctrl.state().pose;
        let samples = run_closed_loop(
            &mut ctrl,
            robot.rate,
            WINDOW,
            |_| {
                Some(Transform::new(
                    start.rot,
                    start.pos + Vec3::new(STEP, 0.0, 0.0),
                ))
            },
            |_, _| [0.0; 6],
        );
        // Sample every curve at the same instants by linear interpolation.
        let at = |t: f64| {
            let i = samples.iter().position(|s| s.t >= t).unwrap();
            let (a, b) = (&samples[i - 1], &samples[i]);
            let w = (t - a.t) / (b.t - a.t);
            (1.0 - w) * (a.pos.x - start.pos.x) + w * (b.pos.x - start.pos.x)
        };
        curves.push((1..39).map(|k| at(k as f64 * 0.1)).collect::<Vec<_>>());
    }
    for c in &curves[1..] {
        let worst = max_diff(c, &curves[0]);
        assert!(worst < 1e-3, "step responses differ by {worst} m");
    }
}

/// A constant external force F gives the static deflection F / c.
#[test]
fn static_deflection_is_force_over_stiffness_on_all_robots() {
    let p = Params::default();
    for robot in ROBOTS {
        for axis in 0..3 {
            let mut ctrl = robot.controller(&p);
            let start = ctrl.state().pose;
            let force = 10.0;
            let mut f_base = Vec3::zeros();
            f_base[axis] = force;
            let samples = run_closed_loop(
                &mut ctrl,
                robot.rate,
                8.0,
                |_| None,
                // A push fixed in the base frame, as the sensor sees it.
                |_, c| in_sensor_frame(c, f_base),
            );
            let d = samples.last().unwrap().pos - start.pos;
            let expected = force / p.stiffness[axis];
            assert!(
                (d[axis] - expected).abs() < 0.01 * expected,
                "{} axis {axis}: deflection {} expected {expected}",
                robot.name,
                d[axis]
            );
        }
    }
}

/// Exact force control (eqs. 9-12): in free space the spring no longer
/// resists along F_d, so the arm drifts at the damper's speed F_d / k while
/// the spring still holds the other axes.
#[test]
fn exact_force_control_removes_the_spring_along_the_target_wrench() {
    let f = 5.0;
    for exact in [false, true] {
        let p = Params {
            exact_force_control: exact,
            hand_frame_control: false,
            ..Params::default()
        };
        let mut ctrl = UR10.controller(&p);
        let start = ctrl.state().pose.pos;
        ctrl.set_target_wrench(&[0.0, 0.0, f, 0.0, 0.0, 0.0])
            .unwrap();
        let samples = run_closed_loop(&mut ctrl, UR10.rate, 8.0, |_| None, |_, _| [0.0; 6]);
        let last = &samples[samples.len() - 1];
        let prev = &samples[samples.len() - 126];
        let speed = (last.pos.z - prev.pos.z) / (last.t - prev.t);
        if exact {
            assert!(
                (speed - f / p.damping[2]).abs() < 0.01 * f / p.damping[2],
                "speed {speed}"
            );
        } else {
            // Plain superposition: the spring balances F_d at F_d / c.
            assert!(speed.abs() < 1e-4, "speed {speed}");
            assert!(((last.pos.z - start.z) - f / p.stiffness[2]).abs() < 2e-4);
        }
        let side = ((last.pos.x - start.x).powi(2) + (last.pos.y - start.y).powi(2)).sqrt();
        assert!(side < 1e-3, "side motion {side}");
    }
}

/// Force control against the environment: the target wrench is the wrench
/// the end effector exerts, so in free space the arm moves along it.
#[test]
fn target_wrench_in_the_hand_frame_moves_along_the_tool_axis() {
    let mut ctrl = KR16.controller(&Params::default());
    let start = ctrl.state().pose;
    ctrl.set_target_wrench(&[0.0, 0.0, 10.0, 0.0, 0.0, 0.0])
        .unwrap();
    let samples = run_closed_loop(&mut ctrl, KR16.rate, 6.0, |_| None, |_, _| [0.0; 6]);
    let d = samples.last().unwrap().pos - start.pos;
    let tool_z = start.rot.column(2).into_owned();
    assert!((d.dot(&tool_z) - 10.0 / 500.0).abs() < 2e-4, "moved {d:?}");
    assert!((d - tool_z * d.dot(&tool_z)).norm() < 1e-3);
}

/// A redundant chain: a null-space motion dies out with null-space damping
/// and persists without it, while the end effector stays put.
#[test]
fn seven_dof_chain_comes_to_rest_in_its_null_space() {
    let model = ARM7.model();
    // Null space of J at q0 from the SVD.
    let mut data = fdcc::Data::new(&model);
    fdcc::forward_kinematics(&model, &mut data, ARM7.q0).unwrap();
    let j = fdcc::jacobian(&model, &mut data, model.tip()).clone();
    let j = nalgebra::DMatrix::from_column_slice(6, 7, j.as_slice());
    let eig = (j.transpose() * &j).symmetric_eigen();
    let k = eig.eigenvalues.imin();
    assert!(
        eig.eigenvalues[k].abs() < 1e-12,
        "J has a one-dimensional null space"
    );
    let null: Vec<f64> = eig.eigenvectors.column(k).iter().map(|x| x * 0.5).collect();
    let speed = |c: &fdcc::Controller| c.qd_command().iter().map(|v| v * v).sum::<f64>().sqrt();
    for damping in [0.1, 0.0] {
        let p = Params {
            nullspace_damping: damping,
            ..Params::default()
        };
        let mut ctrl = ARM7.controller(&p);
        let start = ctrl.state().pose.pos;
        ctrl.set_virtual_state(ARM7.q0, &null).unwrap();
        let v0 = speed(&ctrl);
        run_closed_loop(&mut ctrl, ARM7.rate, 5.0, |_| None, |_, _| [0.0; 6]);
        let v = speed(&ctrl);
        let drift = (ctrl.state().pose.pos - start).norm();
        assert!(drift < 2e-3, "end effector drifted {drift} m");
        if damping > 0.0 {
            assert!(v < 1e-4 * v0, "null-space speed {v} of {v0} left");
        } else {
            assert!(
                v > 0.3 * v0,
                "without damping the null-space motion should persist ({v} of {v0})"
            );
        }
    }
}

/// Changing parameters mid-motion changes forces, not positions.
#[test]
fn live_parameter_updates_do_not_jump_the_command() {
    let p = Params::default();
    let mut ctrl = LWA4P.controller(&p);
    let start = ctrl.state().pose;
    let target = Transform::new(start.rot, start.pos + Vec3::new(0.0, 0.05, 0.0));
    ctrl.set_target_pose(&target).unwrap();
    let period = 1.0 / LWA4P.rate;
    let mut q = ctrl.q_command().to_vec();
    let mut biggest = 0.0_f64;
    let mut worst_change = 0.0_f64;
    let mut last_step = vec![0.0; q.len()];
    for k in 0..300 {
        if k % 50 == 25 {
            let stiff = if (k / 50) % 2 == 0 { 1500.0 } else { 200.0 };
            let next = Params {
                stiffness: [stiff, stiff, stiff, 60.0, 60.0, 60.0],
                end_effector_mass: 1.0 + (k / 50) as f64,
                damping: [400.0, 400.0, 400.0, 60.0, 60.0, 60.0],
                ..p
            };
            let (q_before, qd_before) = (ctrl.q_command().to_vec(), ctrl.qd_command().to_vec());
            ctrl.set_params(&next).unwrap();
            assert_eq!(
                ctrl.q_command(),
                &q_before[..],
                "set_params must not touch the command"
            );
            assert_eq!(ctrl.qd_command(), &qd_before[..]);
        }
        ctrl.update(&q, &[0.0; 6], period).unwrap();
        let step: Vec<f64> = ctrl
            .q_command()
            .iter()
            .zip(&q)
            .map(|(a, b)| a - b)
            .collect();
        biggest = biggest.max(step.iter().fold(0.0, |m, v| m.max(v.abs())));
        if k % 50 == 25 {
            // Velocity is continuous across the change: the per-cycle step
            // changes by an acceleration's worth, not by a position jump.
            let change = step
                .iter()
                .zip(&last_step)
                .fold(0.0_f64, |m, (a, b)| m.max((a - b).abs()));
            worst_change = worst_change.max(change);
        }
        last_step = step;
        q.copy_from_slice(ctrl.q_command());
    }
    assert!(
        worst_change < 0.5 * biggest,
        "command step changed by {worst_change} rad at a parameter change (largest step {biggest})"
    );
    assert!((ctrl.state().pose.pos - target.pos).norm() < 2e-3);
}
