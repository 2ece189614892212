//! The contact stabilizer (`stabilizer/` parameters): its estimate of a
//! floor's stiffness against the closed form of the damping it asks for,
//! the no-jump rule while it works, and what it must leave alone: free
//! motion and a hand's push on every axis (bit for bit), and a push at
//! rest.
#![allow(clippy::unwrap_used)]

mod common;

use common::{Floor, UR10};
use fdcc::spatial::Vec3;
use fdcc::{Controller, Params, Transform};

const PERIOD: f64 = 0.008;

/// A 20 N press on the UR10's floor (`common::Floor`), the robot one
/// cycle behind the command.
struct Press(Floor);

impl Press {
    fn new() -> Self {
        Self(Floor::new())
    }

    fn reading(&mut self, q: &[f64], k: f64, gap: f64) -> ([f64; 6], f64) {
        self.0.reading(q, k, gap)
    }

    /// `updates` cycles of a 20 N press; the commands and normal forces.
    fn run(
        &mut self,
        c: &mut Controller,
        k: f64,
        updates: usize,
    ) -> (Vec<Vec<f64>>, Vec<Vec<f64>>, Vec<f64>) {
        self.run_lagging(c, k, updates, 0.0)
    }

    /// The same, each joint following its command through a first-order
    /// lag of `lag` (s) within a cycle (0: at the command).
    fn run_lagging(
        &mut self,
        c: &mut Controller,
        k: f64,
        updates: usize,
        lag: f64,
    ) -> (Vec<Vec<f64>>, Vec<Vec<f64>>, Vec<f64>) {
        c.set_target_wrench(&[0.0, 0.0, 20.0, 0.0, 0.0, 0.0])
            .unwrap();
        let follow = 1.0 - (-PERIOD / lag).exp();
        let mut q = UR10.q0.to_vec();
        let (mut commands, mut velocities, mut forces) = (Vec::new(), Vec::new(), Vec::new());
        for _ in 0..updates {
            let (reading, normal) = self.reading(&q, k, 0.002);
            c.update(&q, &reading, PERIOD).unwrap();
            if lag > 0.0 {
                for (m, cmd) in q.iter_mut().zip(c.q_command()) {
                    *m += follow * (cmd - *m);
                }
            } else {
                q.copy_from_slice(c.q_command());
            }
            commands.push(c.q_command().to_vec());
            velocities.push(c.qd_command().to_vec());
            forces.push(normal);
        }
        (commands, velocities, forces)
    }
}

fn params() -> Params {
    let mut p = Params::default();
    p.damping[..3].fill(900.0);
    p.exact_force_control = true;
    p
}

/// In a calm contact the damping along the floor's normal is the closed
/// form `margin * 2 k T / (pi d)` for the floor's stiffness `k`: with a
/// sensor of 0.05 N noise the estimate is within a tenth of it (its lower
/// confidence bound, two standard errors of that noise on the motion seen,
/// is a few per cent), and the oscillation index is `2 k T / (pi d)`.
#[test]
fn on_a_floor_it_asks_for_the_damping_of_the_closed_form() {
    let mut press = Press::new();
    let (k, delay) = (1e5, 0.024);
    let p = Params {
        stabilizer_loop_delay: delay,
        stabilizer_force_noise: 0.05,
        ..params()
    };
    let mut c = UR10.controller(&p);
    let (_, _, forces) = press.run(&mut c, k, 250);
    let last = forces.last().copied().unwrap();
    assert!((last - 20.0).abs() < 0.5, "it presses 20 N: {last}");
    let s = c.stabilizer();
    let edge = 2.0 * k * delay / (std::f64::consts::PI * 900.0);
    assert!(
        (s.oscillation_index / edge - 1.0).abs() < 0.1,
        "index {} against 2 k T / (pi d) = {edge}",
        s.oscillation_index
    );
    // The floor's normal is the compliance frame's z (the tool's).
    let expected = p.stabilizer_margin * edge;
    assert!(
        (s.damping_scale[2] / expected - 1.0).abs() < 0.1,
        "{:?} against {expected} along z",
        s.damping_scale
    );
    assert!((s.loop_delay - delay).abs() < 1e-12);
    for (i, x) in s.damping_scale.iter().enumerate() {
        assert!(*x >= 1.0 && (i == 2 || *x < 1.5), "axis {i}: {x}");
    }
}

/// A 1e6 N/m floor with tight joint limits: while the stabilizer works, no
/// command moves further than its limits allow in a period.
#[test]
fn while_it_works_no_command_jumps() {
    let mut press = Press::new();
    let (v, a) = (0.4, 4.0);
    let p = Params {
        max_joint_velocity: v,
        max_joint_acceleration: a,
        ..params()
    };
    let mut c = UR10.controller(&p);
    let (q, qd, forces) = press.run(&mut c, 1e6, 300);
    assert!(forces.iter().any(|f| *f > 1.0), "it touches");
    assert!(c.stabilizer().damping_scale[2] > 2.0);
    assert_within_limits(&q, &qd, v, a);
}

/// Between consecutive commands `q` (from the start posture at rest) and
/// their velocities `qd`, no joint moves further than the velocity limit
/// `v` or changes its velocity by more than the acceleration limit `a`
/// allows in a period.
fn assert_within_limits(q: &[Vec<f64>], qd: &[Vec<f64>], v: f64, a: f64) {
    let mut prev = (UR10.q0.to_vec(), vec![0.0; 6]);
    for (k, (qk, qdk)) in q.iter().zip(qd).enumerate() {
        for j in 0..6 {
            let (dq, dqd) = ((qk[j] - prev.0[j]).abs(), (qdk[j] - prev.1[j]).abs());
            assert!(
                dq <= v * PERIOD * (1.0 + 1e-9) + 1e-12,
                "update {k}, joint {j}: {dq}"
            );
            assert!(
                dqd <= a * PERIOD * (1.0 + 1e-9) + 1e-12,
                "update {k}, joint {j}: {dqd}"
            );
        }
        prev = (qk.clone(), qdk.clone());
    }
}

/// A robot that lags its command into 1e6 and 1e7 N/m floors, where the
/// stabilizer takes back part of the motion committed before the touch
/// (`controller/retraction.rs`): with tight joint limits no command moves
/// further than they allow in a period.
#[test]
fn taking_back_the_committed_motion_makes_no_command_jump() {
    let (v, a) = (0.4, 4.0);
    for k in [1e6, 1e7] {
        let mut press = Press::new();
        let p = Params {
            max_joint_velocity: v,
            max_joint_acceleration: a,
            ..params()
        };
        let mut c = UR10.controller(&p);
        let (q, qd, forces) = press.run_lagging(&mut c, k, 300, 0.02);
        assert!(forces.iter().any(|f| *f > 1.0), "it touches {k:e} N/m");
        assert!(c.stabilizer().damping_scale[2] > 2.0);
        assert_within_limits(&q, &qd, v, a);
    }
}

/// The commands of `updates` cycles with the stabilizer `on` or off, the
/// robot at each command; `reading(k)` is update `k`'s sensor wrench and
/// `prepare` sets the controller's targets. With the stabilizer on, its
/// scales must stay at 1 throughout.
fn untouched_commands(
    on: bool,
    updates: usize,
    prepare: impl Fn(&mut Controller),
    reading: impl Fn(usize) -> [f64; 6],
) -> Vec<f64> {
    let mut c = UR10.controller(&Params {
        stabilizer_enabled: on,
        ..Params::default()
    });
    prepare(&mut c);
    let mut q = UR10.q0.to_vec();
    let mut out = Vec::new();
    for k in 0..updates {
        c.update(&q, &reading(k), PERIOD).unwrap();
        q.copy_from_slice(c.q_command());
        out.extend_from_slice(&q);
        if on {
            assert_eq!(c.stabilizer().damping_scale, [1.0; 6], "update {k}");
        }
    }
    out
}

/// Free motion (a 50 mm step of the target, no force) is the same bit for
/// bit with and without the stabilizer, which stays at 1.
#[test]
fn free_motion_is_untouched() {
    let run = |on: bool| {
        let step = |c: &mut Controller| {
            let start = c.state().pose;
            let target = Transform::new(start.rot, start.pos + Vec3::new(0.05, 0.0, 0.0));
            c.set_target_pose(&target).unwrap();
        };
        untouched_commands(on, 400, step, |_| [0.0; 6])
    };
    assert_eq!(run(true), run(false));
}

/// A constant 10 N push that starts with the arm at rest moves the tool as
/// without the stabilizer (F / c = 20 mm on the default 500 N/m): a push
/// is no surface.
#[test]
fn a_push_at_rest_is_no_surface() {
    let run = |on: bool| {
        let mut c = UR10.controller(&Params {
            stabilizer_enabled: on,
            ..Params::default()
        });
        let start = c.state().pose.pos;
        let mut q = UR10.q0.to_vec();
        for _ in 0..500 {
            c.update(&q, &[0.0, 0.0, 10.0, 0.0, 0.0, 0.0], PERIOD)
                .unwrap();
            q.copy_from_slice(c.q_command());
        }
        (c.state().pose.pos - start).norm()
    };
    let (on, off) = (run(true), run(false));
    assert!((off - 0.02).abs() < 1e-3, "without: {off} m");
    assert!(
        (on / off - 1.0).abs() < 0.01,
        "with {on} m, without {off} m"
    );
}

/// A hand's push along every axis, from rest and then while the tool
/// moves, commands the same joints bit for bit with and without the
/// stabilizer: an environment that does work on the tool is no surface,
/// and an axis with no stiffness to damp keeps the user's damping exactly,
/// with nothing anticipated.
#[test]
fn a_hand_on_every_axis_is_left_exactly_alone() {
    // A push that grows, turns and stays (N, N m).
    let push = |k: usize| {
        let s = (k as f64 * 0.01).min(1.0);
        [8.0 * s, -5.0 * s, 10.0 * s, 0.4 * s, -0.3 * s, 0.2 * s]
    };
    let run = |on: bool| untouched_commands(on, 600, |_| {}, push);
    assert_eq!(run(true), run(false));
}
