//! The real-time path never touches the heap: a counting global allocator
//! sees zero allocations across 10,000 updates with every setter, taring,
//! parameter changes and rejected inputs mixed in.
//!
//! Only allocations on the counting thread are counted, so the test
//! harness's own threads (e.g. its "running for over 60 seconds" notice) do
//! not disturb the count.

#![allow(clippy::unwrap_used)] // tests fail loudly on purpose

mod common;

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::sync::atomic::{AtomicUsize, Ordering};

use common::{ARM7, UR10, planar_limited};
use fdcc::{Params, Transform, spatial::Vec3};

struct Counting;

static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

thread_local! {
    // Const-initialised, so reading it from the allocator never allocates.
    static COUNTING: Cell<bool> = const { Cell::new(false) };
}

fn counting() -> bool {
    COUNTING.with(Cell::get)
}

fn set_counting(on: bool) {
    COUNTING.with(|c| c.set(on));
}

// The std allocator does the work; this only counts calls while enabled.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        if counting() {
            ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        }
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        if counting() {
            ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        }
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

#[test]
fn ten_thousand_updates_allocate_nothing() {
    for robot in [&UR10, &ARM7] {
        let base = Params::default();
        let stiff = Params {
            stiffness: [900.0, 900.0, 900.0, 50.0, 50.0, 50.0],
            exact_force_control: true,
            pd_d: [0.001; 6],
            tool_mass: 1.0,
            ..base
        };
        let limited = Params {
            max_joint_acceleration: 2.0,
            stiffness: [0.0; 6],
            ..base
        };
        let mut c = robot.controller(&base);
        let start = c.state().pose;
        // The Cartesian limits (a box the moving target leaves) and the
        // posture spring.
        let p = start.pos;
        let cartesian = Params {
            nullspace_stiffness: 0.5,
            max_cartesian_velocity: [0.02, 0.1],
            max_spring_wrench: [10.0, 1.0],
            workspace_enabled: true,
            workspace_min: (p - Vec3::repeat(0.02)).into(),
            workspace_max: (p + Vec3::repeat(0.02)).into(),
            max_joint_acceleration: 50.0,
            ..base
        };
        let mut q = c.q_command().to_vec();
        let mut bad_q = q.clone();
        bad_q[0] = f64::NAN;
        let (mut absurd, mut jumped) = (q.clone(), q.clone());
        let too_fast = vec![1e3; q.len()];
        let mut planar = fdcc::Controller::new(&planar_limited(), "tip", "tip", &limited).unwrap();

        // Check the counter works before trusting a zero.
        set_counting(true);
        let probe = vec![1u8; 16];
        set_counting(false);
        assert!(
            ALLOCATIONS.swap(0, Ordering::SeqCst) >= 1,
            "the counting allocator counts"
        );
        drop(probe);

        set_counting(true);
        for k in 0..10_000 {
            let t = k as f64 * 0.008;
            let offset = Vec3::new(0.05 * (t * 0.5).sin(), 0.03 * (t * 0.3).cos() - 0.03, 0.0);
            let _ = c.set_target_pose(&Transform::new(start.rot, start.pos + offset));
            let _ = c.set_target_wrench(&[
                0.0,
                0.0,
                if k % 2000 < 1000 { 0.0 } else { 5.0 },
                0.0,
                0.0,
                0.0,
            ]);
            if k % 500 == 0 {
                let _ = c.set_params(match k % 1500 {
                    0 => &stiff,
                    500 => &cartesian,
                    _ => &base,
                });
            }
            if k % 777 == 0 {
                c.tare();
            }
            if k % 1234 == 0 {
                // Rejected inputs build their errors without allocating too.
                assert!(c.update(&bad_q, &[0.0; 6], 0.008).is_err());
                assert!(c.update(&q, &[0.0; 6], -1.0).is_err());
                assert!(
                    c.set_params(&Params {
                        link_mass: -1.0,
                        ..base
                    })
                    .is_err()
                );
                // A reading that cannot be true names its joint, a state
                // the limits do not allow is refused, a jump re-syncs.
                absurd.copy_from_slice(&q);
                absurd[1] = 1e308;
                assert!(matches!(
                    c.update(&absurd, &[0.0; 6], 0.008),
                    Err(fdcc::Error::JointOutOfLimits(_))
                ));
                assert!(c.set_virtual_state(&q, &too_fast).is_err());
                assert!(c.set_posture(Some(&bad_q)).is_err());
                c.set_posture(if k % 2468 == 0 { Some(&q) } else { None })
                    .expect("posture");
                jumped.copy_from_slice(&q);
                jumped[0] += 0.3;
                c.update(&jumped, &[0.0; 6], 0.008).expect("re-sync");
                c.update(&q, &[0.0; 6], 0.008).expect("re-sync back");
            }
            if k % 3000 == 1500 {
                let _ = c.set_params(&Params {
                    sync_to_measured: true,
                    ..base
                });
            }
            if k % 700 < 300 {
                let _ = c.set_target_twist(&[0.01, 0.0, -0.01, 0.0, 0.0, 0.05], k % 1400 < 700);
            }
            let push = [2.0 * (t * 3.0).sin(), 1.0, 0.0, 0.0, 0.1, 0.0];
            c.update(&q, &push, 0.008).expect("update");
            q.copy_from_slice(c.q_command());
            std::hint::black_box(c.state());
        }
        // A press on a stiff floor with a heavy tool: the stabilizer and the
        // tool's inertia at work, and set live through the table's paths.
        c.reset(&q).expect("reset");
        c.set_params(&Params {
            hand_frame_control: false,
            tool_mass: 2.0,
            tool_inertia_compensation: 1.0,
            ..base
        })
        .expect("press params");
        c.set_param("stabilizer/margin", 2.5).expect("live margin");
        let floor = c.state().pose.pos.z - 0.002;
        let _ = c.set_target_wrench(&[0.0, 0.0, -20.0, 0.0, 0.0, 0.0]);
        let mut damped: f64 = 1.0;
        for _ in 0..500 {
            let pose = c.state().pose;
            let up = Vec3::new(0.0, 0.0, 1e6 * (floor - pose.pos.z).max(0.0));
            let f = pose.rot.transpose() * up;
            // The tool's weight on top, as the sensor (at the tool) sees it.
            let w = pose.rot.transpose() * Vec3::new(0.0, 0.0, -2.0 * 9.81);
            c.update(&q, &[f.x + w.x, f.y + w.y, f.z + w.z, 0.0, 0.0, 0.0], 0.008)
                .expect("press");
            q.copy_from_slice(c.q_command());
            let s = c.stabilizer();
            damped = s.damping_scale.iter().fold(damped, |m, x| m.max(*x));
        }
        c.reset(&q).expect("reset");
        // The braking curve at a position limit, and a start beyond one.
        planar
            .reset(&[0.12, 1.0])
            .expect("beyond a limit, within the tolerance");
        let mut pq = [0.12, 1.0];
        for _ in 0..300 {
            planar
                .update(&pq, &[-40.0, 40.0, 0.0, 0.0, 0.0, 0.0], 0.008)
                .expect("update");
            pq.copy_from_slice(planar.q_command());
        }
        set_counting(false);
        assert!(
            (pq[0] + 0.1).abs() < 1e-6,
            "it reached the other limit: {pq:?}"
        );
        let n = ALLOCATIONS.swap(0, Ordering::SeqCst);
        assert!(
            damped > 2.0,
            "{}: the press engaged the stabilizer ({damped})",
            robot.name
        );
        assert_eq!(
            n, 0,
            "{}: {n} heap allocations on the real-time path",
            robot.name
        );
    }
}
