//! Property tests: for any finite input the controller's command is finite
//! and keeps the no-jump rule on every accepted update (`common::NoJump`:
//! velocity, acceleration and position limits, re-syncs aside); measured
//! joints that cannot be true and other rejected inputs change nothing.

#![allow(clippy::unwrap_used)] // tests fail loudly on purpose

mod common;

use common::{ARM7, KR16, LWA4P, NoJump, Robot, UR10};
use fdcc::spatial::{Vec3, axis_angle};
use fdcc::{Params, Transform};
use proptest::prelude::*;

const ROBOTS: [&Robot; 4] = [&UR10, &LWA4P, &KR16, &ARM7];

/// A finite number spanning many magnitudes, subnormals and zero included.
fn any_finite(scale: f64) -> impl Strategy<Value = f64> {
    prop_oneof![
        3 => -scale..scale,
        1 => Just(0.0),
        1 => prop::num::f64::SUBNORMAL,
        1 => (-1.0..1.0f64).prop_map(move |x| x * scale * 1e-6),
    ]
}

#[derive(Clone, Debug)]
struct Cycle {
    wrench: [f64; 6],
    target_offset: [f64; 3],
    target_rotation: [f64; 3],
    target_wrench: [f64; 6],
    period: f64,
    stiffness: Option<f64>,
    exact: bool,
    measured: Measured,
    sync: Option<bool>,
}

/// What the robot reports: the last command, the last command a bit off
/// (lag, noise), a jump past the re-sync tolerance (a protective stop), or a
/// joint value that cannot be true.
#[derive(Clone, Debug)]
enum Measured {
    Ideal,
    Off(f64),
    Jump(usize),
    Absurd(usize, f64),
}

fn measured() -> impl Strategy<Value = Measured> {
    prop_oneof![
        6 => Just(Measured::Ideal),
        2 => (-0.05..0.05f64).prop_map(Measured::Off),
        1 => (0usize..7).prop_map(Measured::Jump),
        2 => (0usize..7, prop_oneof![Just(7.0), Just(-7.0), Just(1e308), Just(-1e308), Just(f64::MAX), 3.5..50.0f64])
            .prop_map(|(j, v)| Measured::Absurd(j, v)),
    ]
}

fn cycle() -> impl Strategy<Value = Cycle> {
    (
        prop::array::uniform6(any_finite(1e4)),
        prop::array::uniform3(any_finite(2.0)),
        prop::array::uniform3(-3.0..3.0f64),
        prop::array::uniform6(any_finite(500.0)),
        prop_oneof![Just(0.008), Just(0.012), 1e-5..0.1f64],
        prop::option::of(0.0..5000.0f64),
        any::<bool>(),
        measured(),
        prop::option::weighted(0.1, any::<bool>()),
    )
        .prop_map(
            |(
                wrench,
                target_offset,
                target_rotation,
                target_wrench,
                period,
                stiffness,
                exact,
                measured,
                sync,
            )| {
                Cycle {
                    wrench,
                    target_offset,
                    target_rotation,
                    target_wrench,
                    period,
                    stiffness,
                    exact,
                    measured,
                    sync,
                }
            },
        )
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 500, ..ProptestConfig::default() })]

    #[test]
    fn commands_never_jump(
        robot in 0..ROBOTS.len(),
        start in prop::collection::vec(-0.02..1.02f64, 7),
        amax in prop_oneof![Just(f64::INFINITY), Just(5.0), 0.5..100.0f64],
        cycles in prop::collection::vec(cycle(), 1..40),
        speed_limit in prop::option::of((0.05..1.0f64, 0.1..2.0f64)),
        workspace in prop::option::of(0.0..0.3f64),
        posture in prop_oneof![Just(0.0), 0.01..20.0f64],
    ) {
        let robot = ROBOTS[robot];
        let model = robot.model();
        // Starts anywhere within the limits, or up to 2 % of the range past
        // them (inside the default joint_limit_tolerance on these arms).
        let q0: Vec<f64> = model.joints().iter().zip(&start).map(|(j, s)| {
            let (lo, hi) = if j.has_position_limits() { (j.lower, j.upper) } else { (-3.0, 3.0) };
            let x = lo + (hi - lo) * s;
            x.clamp(lo - 0.09, hi + 0.09)
        }).collect();
        let mut base = Params { max_joint_acceleration: amax, nullspace_stiffness: posture, ..Params::default() };
        if let Some((v, w)) = speed_limit {
            base.max_cartesian_velocity = [v, w];
        }
        let mut ctrl = fdcc::Controller::new(&model, "tcp", "sensor_link", &base).unwrap();
        ctrl.reset(&q0).unwrap();
        if let Some(size) = workspace {
            // A box around the start, sometimes with the start outside it.
            let p = ctrl.state().pose.pos;
            base.workspace_enabled = true;
            base.workspace_min = (p - Vec3::new(size, 0.1, 0.2)).into();
            base.workspace_max = (p + Vec3::new(0.05, size + 0.01, 0.1)).into();
            ctrl.set_params(&base).unwrap();
        }
        let mut rule = NoJump::new(&ctrl);
        let start_pose = ctrl.state().pose;
        let mut params = base;
        for c in &cycles {
            let axis = Vec3::from(c.target_rotation);
            let rot = if axis.norm() > 0.0 { axis_angle(&axis.normalize(), axis.norm()) } else { start_pose.rot };
            ctrl.set_target_pose(&Transform::new(rot * start_pose.rot, start_pose.pos + Vec3::from(c.target_offset))).unwrap();
            ctrl.set_target_wrench(&c.target_wrench).unwrap();
            if let Some(k) = c.stiffness {
                params.stiffness = [k, k, k, k / 20.0, k / 20.0, k / 20.0];
                params.exact_force_control = c.exact;
            }
            if let Some(sync) = c.sync {
                params.sync_to_measured = sync;
            }
            ctrl.set_params(&params).unwrap();
            let mut measured = ctrl.q_command().to_vec();
            let before = (measured.clone(), ctrl.qd_command().to_vec());
            let n = measured.len();
            match c.measured {
                Measured::Ideal => {}
                Measured::Off(e) => measured.iter_mut().for_each(|m| *m += e),
                Measured::Jump(j) => measured[j % n] += 0.3,
                Measured::Absurd(j, v) => {
                    let joint = &model.joints()[j % n];
                    // Beyond any limit by more than the tolerance.
                    measured[j % n] = if joint.has_position_limits() { v.clamp(joint.upper + 0.1 + 1e-9, f64::MAX) } else { f64::INFINITY };
                }
            }
            // A jump or an offset may push a joint past what is accepted.
            let plausible = model.check_positions("m", &measured, params.joint_limit_tolerance).is_ok()
                && measured.iter().all(|v| v.is_finite());
            let result = ctrl.update(&measured, &c.wrench, c.period);
            if plausible {
                prop_assert!(result.is_ok(), "{:?}", result);
                for (qn, qdn) in ctrl.q_command().iter().zip(ctrl.qd_command()) {
                    prop_assert!(qn.is_finite() && qdn.is_finite());
                }
                if let Err(e) = rule.check(&ctrl, &measured, c.period) {
                    return Err(TestCaseError::fail(e));
                }
            } else {
                prop_assert!(matches!(result, Err(fdcc::Error::JointOutOfLimits(_)) | Err(fdcc::Error::NonFinite { .. })), "{:?}", result);
                prop_assert_eq!((ctrl.q_command().to_vec(), ctrl.qd_command().to_vec()), before);
            }
        }
    }

    #[test]
    fn rejected_inputs_change_nothing(
        robot in 0..ROBOTS.len(),
        bad in prop_oneof![Just(f64::NAN), Just(f64::INFINITY), Just(f64::NEG_INFINITY)],
        which in 0usize..9,
        index in 0usize..6,
        period in prop_oneof![Just(0.0), Just(-0.01), Just(5.0), Just(f64::NAN)],
    ) {
        let robot = ROBOTS[robot];
        let mut ctrl = robot.controller(&Params::default());
        let mut q = robot.q0.to_vec();
        let start = ctrl.state().pose;
        ctrl.set_target_pose(&Transform::new(start.rot, start.pos + Vec3::new(0.03, 0.0, 0.0))).unwrap();
        for _ in 0..5 {
            ctrl.update(&q, &[0.0; 6], 0.008).unwrap();
            q.copy_from_slice(ctrl.q_command());
        }
        let before = (ctrl.q_command().to_vec(), ctrl.qd_command().to_vec(), ctrl.state(), *ctrl.target_pose(), *ctrl.params());
        let mut qm = q.clone();
        let mut w = [0.0; 6];
        let mut pose = *ctrl.target_pose();
        let mut p = Params::default();
        let rejected = match which {
            0 => { let i = index % qm.len(); qm[i] = bad; ctrl.update(&qm, &w, 0.008).is_err() }
            1 => { w[index] = bad; ctrl.update(&q, &w, 0.008).is_err() }
            2 => ctrl.update(&q, &w, period).is_err(),
            3 => { pose.pos[index % 3] = bad; ctrl.set_target_pose(&pose).is_err() }
            4 => { pose.rot[(index % 3, 0)] = bad; ctrl.set_target_pose(&pose).is_err() }
            5 => { w[index] = bad; ctrl.set_target_wrench(&w).is_err() }
            6 => { p.stiffness[index] = bad; ctrl.set_params(&p).is_err() }
            7 => { p.damping[index] = -1.0; ctrl.set_params(&p).is_err() }
            _ => { let i = index % qm.len(); qm[i] = bad; ctrl.reset(&qm).is_err() }
        };
        prop_assert!(rejected);
        let after = (ctrl.q_command().to_vec(), ctrl.qd_command().to_vec(), ctrl.state(), *ctrl.target_pose(), *ctrl.params());
        prop_assert_eq!(after.0, before.0);
        prop_assert_eq!(after.1, before.1);
        prop_assert_eq!(after.2, before.2);
        prop_assert_eq!(after.3, before.3);
        prop_assert_eq!(after.4, before.4);
    }
}
