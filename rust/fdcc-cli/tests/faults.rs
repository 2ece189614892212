//! Fault injection in the simulated cell: each fault of docs/robustness.md
//! and the controller's documented reaction (hold, clamp, re-sync, reject).

#![allow(clippy::unwrap_used)] // tests fail loudly on purpose

use fdcc::spatial::Vec3;
use fdcc::{Params, Transform};
use fdcc_cli::cell::{Cell, CellOptions};
use fdcc_cli::robots;
use fdcc_cli::sim::to_sensor_frame;

fn cell() -> Cell {
    Cell::new(&robots::ur10(), &Params::default(), &CellOptions::default()).unwrap()
}

fn max_diff(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

/// Largest joint motion one update may command: the velocity limits over
/// the period plus one internal step (1 ms).
fn step_bound(c: &Cell) -> Vec<f64> {
    c.ctrl
        .model()
        .joints()
        .iter()
        .map(|j| j.max_velocity * (c.period() + 1e-3) + 1e-12)
        .collect()
}

fn push(c: &mut Cell, f_base: Vec3) -> [f64; 6] {
    let tool = c.tool();
    let sensor = c.sensor_pose();
    to_sensor_frame(&f_base, &tool.pos, &sensor)
}

/// Runs `cycles` cycles with the wrench `f(c, k)`; asserts after every one
/// that the command is finite and moved each joint within its limit.
fn run(c: &mut Cell, cycles: usize, mut f: impl FnMut(&mut Cell, usize) -> [f64; 6]) {
    let bound = step_bound(c);
    for k in 0..cycles {
        let before = c.ctrl.q_command().to_vec();
        let w = f(c, k);
        c.step(&w).unwrap();
        let now = c.ctrl.q_command();
        assert!(
            now.iter().all(|v| v.is_finite()),
            "cycle {k}: non-finite command"
        );
        for (i, (a, b)) in now.iter().zip(&before).enumerate() {
            assert!(
                (a - b).abs() <= bound[i],
                "cycle {k}: joint {i} jumped {} rad",
                (a - b).abs()
            );
        }
    }
}

#[test]
fn a_10_kn_sensor_spike_is_clamped_by_the_joint_velocity_limits() {
    let mut c = cell();
    let home = c.tool().pos;
    let mut peak = 0.0_f64;
    run(&mut c, 8 * 125, |c, k| {
        peak = peak.max((c.tool().pos - home).norm());
        if k == 100 {
            push(c, Vec3::new(10_000.0, 0.0, 0.0))
        } else {
            [0.0; 6]
        }
    });
    assert!(peak > 0.01 && peak < 0.5, "peak excursion {peak} m");
    assert!(
        (c.tool().pos - home).norm() < 2e-3,
        "the spring brings the tool back"
    );
}

#[test]
fn sensor_dropout_and_stale_data_hold_or_release_smoothly() {
    // Stale: the sensor keeps reporting the last push for 2 s (the engine
    // cannot tell; the ROS nodelet's timeout zeroes it), then it recovers.
    let mut c = cell();
    let home = c.tool().pos;
    let mut stale = [0.0; 6];
    run(&mut c, 6 * 125, |c, k| match k {
        0..125 => {
            stale = push(c, Vec3::new(0.0, 15.0, 0.0));
            stale
        }
        125..375 => stale,
        _ => [0.0; 6],
    });
    assert!((c.tool().pos - home).norm() < 2e-3);
    // Dropout: the reading falls to zero mid-push; the arm springs back smoothly.
    let mut c = cell();
    run(&mut c, 5 * 125, |c, k| {
        if k < 250 {
            push(c, Vec3::new(0.0, 0.0, -20.0))
        } else {
            [0.0; 6]
        }
    });
    assert!((c.tool().pos - home).norm() < 3e-3);
}

#[test]
fn a_protective_stop_resyncs_instead_of_yanking_the_arm() {
    let mut c = cell();
    let start = c.ctrl.state().pose;
    c.ctrl
        .set_target_pose(&Transform::new(
            start.rot,
            start.pos + Vec3::new(0.0, 0.2, 0.0),
        ))
        .unwrap();
    run(&mut c, 50, |_, _| [0.0; 6]);
    // The robot stops for 2 s while the controller keeps going.
    let mut resynced = false;
    for _ in 0..250 {
        c.step_stopped(&[0.0; 6]).unwrap();
        let gap = max_diff(c.ctrl.q_command(), c.arm.q());
        assert!(
            gap <= 0.1 + 2.1 * 0.01,
            "the command never runs away from the stopped robot: {gap}"
        );
        resynced |= gap < 1e-4;
    }
    assert!(resynced, "the controller re-synced to the stopped robot");
    // Recovery: the arm resumes from where it stands, without a jump.
    let q_stop = c.arm.q().to_vec();
    run(&mut c, 125, |_, _| [0.0; 6]);
    assert!(
        max_diff(c.arm.q(), &q_stop) < 1e-3,
        "after a re-sync the arm holds where it stopped"
    );
}

#[test]
fn absurd_periods_are_rejected_and_the_command_holds() {
    let mut c = cell();
    run(&mut c, 20, |c, _| push(c, Vec3::new(5.0, 0.0, 0.0)));
    let q = c.arm.q().to_vec();
    for period in [0.0, 10.0, -0.008, f64::NAN] {
        let before = (c.ctrl.q_command().to_vec(), c.ctrl.qd_command().to_vec());
        assert!(
            c.ctrl.update(&q, &[0.0; 6], period).is_err(),
            "period {period}"
        );
        assert_eq!(
            (c.ctrl.q_command().to_vec(), c.ctrl.qd_command().to_vec()),
            before
        );
    }
}

#[test]
fn a_target_jumping_1_m_is_approached_within_the_velocity_limits() {
    let mut c = cell();
    let start = c.ctrl.state().pose;
    // 1 m across the workspace in one message.
    let far = Transform::new(start.rot, start.pos + Vec3::new(0.6, 0.8, 0.0));
    c.ctrl.set_target_pose(&far).unwrap();
    run(&mut c, 12 * 125, |_, _| [0.0; 6]);
    assert!(
        (c.tool().pos - far.pos).norm() < 0.02,
        "{} m short",
        (c.tool().pos - far.pos).norm()
    );
}

#[test]
fn an_invalid_parameter_set_mid_run_is_rejected_and_changes_nothing() {
    let trajectory = |attempt: bool| {
        let mut c = cell();
        let start = c.ctrl.state().pose;
        c.ctrl
            .set_target_pose(&Transform::new(
                start.rot,
                start.pos + Vec3::new(0.05, 0.0, 0.0),
            ))
            .unwrap();
        let mut out = Vec::new();
        for k in 0..250 {
            if attempt && k == 100 {
                let bad = Params {
                    damping: [310.0, -1.0, 310.0, 75.0, 75.0, 75.0],
                    ..Params::default()
                };
                let e = c.ctrl.set_params(&bad).unwrap_err();
                assert!(e.to_string().contains("damping[1]"));
            }
            c.step(&[0.0; 6]).unwrap();
            out.extend_from_slice(c.ctrl.q_command());
        }
        out
    };
    assert_eq!(trajectory(true), trajectory(false));
}
