//! Cost of the FDCC internal step on the UR10 (FK + Jacobian + virtual
//! forward dynamics + impedance + integration), and of its parts.
//!
//! `cargo bench -p fdcc --bench step` prints criterion's statistics and, at
//! the end, one summary line in ns per internal step. A benchmark measures and
//! prints; it never fails on a slow machine.

use std::hint::black_box;
use std::time::Instant;

use criterion::{Criterion, criterion_group};
use fdcc::{Controller, Data, Model, Params, aba, crba, forward_kinematics, jacobian};

const UR10: &str = include_str!("../../../robots/ur10.urdf");
const Q0: [f64; 6] = [0.3, -1.2, 1.5, -1.9, -1.57, 0.2];
const PUSH: [f64; 6] = [2.0, -1.0, 3.0, 0.1, 0.0, -0.1];

fn controller() -> Controller {
    let model = Model::from_urdf(UR10, "base_link", "tcp").expect("UR10 loads");
    let mut c =
        Controller::new(&model, "tcp", "sensor_link", &Params::default()).expect("controller");
    c.reset(&Q0).expect("reset");
    c
}

fn benches(c: &mut Criterion) {
    let model = Model::from_urdf(UR10, "base_link", "tcp").expect("UR10 loads");
    let mut data = Data::new(&model);
    let zeros = [0.0; 6];
    c.bench_function("ur10/forward_kinematics", |b| {
        b.iter(|| forward_kinematics(&model, &mut data, black_box(&Q0)))
    });
    c.bench_function("ur10/jacobian", |b| {
        b.iter(|| {
            forward_kinematics(&model, &mut data, black_box(&Q0)).expect("fk");
            jacobian(&model, &mut data, model.tip())[(0, 0)]
        })
    });
    c.bench_function("ur10/crba", |b| {
        b.iter(|| crba(&model, &mut data, black_box(&Q0)).map(|h| h[(0, 0)]))
    });
    c.bench_function("ur10/aba", |b| {
        b.iter(|| {
            aba(
                &model,
                &mut data,
                black_box(&Q0),
                &zeros,
                &zeros,
                &[0.0, 0.0, -9.81],
                None,
            )
            .map(|q| q[0])
        })
    });
    let mut ctrl = controller();
    c.bench_function("ur10/controller_update_1_internal_step", |b| {
        b.iter(|| ctrl.update(black_box(&Q0), &PUSH, 0.001))
    });
    let mut ctrl = controller();
    c.bench_function("ur10/controller_update_125Hz_8_internal_steps", |b| {
        b.iter(|| ctrl.update(black_box(&Q0), &PUSH, 0.008))
    });
}

criterion_group!(group, benches);

/// One plain timing loop for the summary line: the median of 21 runs of
/// 2,000 updates of 8 internal steps each (the UR10's 125 Hz cycle).
fn summary() {
    let mut ctrl = controller();
    let mut runs: Vec<f64> = (0..21)
        .map(|_| {
            let start = Instant::now();
            for _ in 0..2_000 {
                black_box(ctrl.update(black_box(&Q0), &PUSH, 0.008)).expect("update");
            }
            start.elapsed().as_secs_f64() * 1e9 / (2_000.0 * 8.0)
        })
        .collect();
    runs.sort_by(f64::total_cmp);
    // Benchmarks print their result; that is their whole job.
    #[allow(clippy::print_stdout)]
    {
        println!(
            "fdcc UR10 internal step: {:.0} ns (median of 21 runs, 8 steps per 125 Hz update)",
            runs[10]
        );
    }
}

fn main() {
    group();
    Criterion::default().configure_from_args().final_summary();
    summary();
}
