//! Property tests: for any finite input the controller's command is finite,
//! respects every joint limit, and moves each joint per update no further
//! than its velocity limit allows; rejected inputs change nothing.

#![allow(clippy::unwrap_used)] // tests fail loudly on purpose

mod common;

use common::{ARM7, KR16, LWA4P, Robot, UR10};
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
    )
        .prop_map(
            |(wrench, target_offset, target_rotation, target_wrench, period, stiffness, exact)| {
                Cycle {
                    wrench,
                    target_offset,
                    target_rotation,
                    target_wrench,
                    period,
                    stiffness,
                    exact,
                }
            },
        )
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 500, ..ProptestConfig::default() })]

    #[test]
    fn commands_stay_finite_limited_and_smooth(
        robot in 0..ROBOTS.len(),
        start in prop::collection::vec(0.05..0.95f64, 7),
        cycles in prop::collection::vec(cycle(), 1..30),
    ) {
        let robot = ROBOTS[robot];
        let model = robot.model();
        let q0: Vec<f64> = model.joints().iter().zip(&start).map(|(j, s)| {
            let (lo, hi) = if j.has_position_limits() { (j.lower, j.upper) } else { (-3.0, 3.0) };
            lo + (hi - lo) * s
        }).collect();
        let mut ctrl = fdcc::Controller::new(&model, "tcp", "sensor_link", &Params::default()).unwrap();
        ctrl.reset(&q0).unwrap();
        let start_pose = ctrl.state().pose;
        let mut q = q0.clone();
        for c in &cycles {
            let axis = Vec3::from(c.target_rotation);
            let rot = if axis.norm() > 0.0 { axis_angle(&axis.normalize(), axis.norm()) } else { start_pose.rot };
            ctrl.set_target_pose(&Transform::new(rot * start_pose.rot, start_pose.pos + Vec3::from(c.target_offset))).unwrap();
            ctrl.set_target_wrench(&c.target_wrench).unwrap();
            if let Some(k) = c.stiffness {
                let p = Params { stiffness: [k, k, k, k / 20.0, k / 20.0, k / 20.0], exact_force_control: c.exact, ..Params::default() };
                ctrl.set_params(&p).unwrap();
            }
            ctrl.update(&q, &c.wrench, c.period).unwrap();
            for (i, joint) in model.joints().iter().enumerate() {
                let (qn, qdn) = (ctrl.q_command()[i], ctrl.qd_command()[i]);
                prop_assert!(qn.is_finite() && qdn.is_finite());
                prop_assert!(qn >= joint.lower && qn <= joint.upper, "joint {} at {} outside [{}, {}]", i, qn, joint.lower, joint.upper);
                prop_assert!(qdn.abs() <= joint.max_velocity * (1.0 + 1e-12));
                // The internal steps of one update cover at most the period plus one step.
                let reach = joint.max_velocity * (c.period + 1e-3) + 1e-12;
                prop_assert!((qn - q[i]).abs() <= reach, "joint {} moved {} in {} s", i, (qn - q[i]).abs(), c.period);
            }
            q.copy_from_slice(ctrl.q_command());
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
