//! The Rust side of `benches/compare/run.sh`: the median time of one update
//! of one internal step (period = 1 ms at the default 1 kHz) on a chain from
//! `base_link` to `tcp`, the same call the C ABI benchmark times.
//!
//! ```sh
//! cargo run --release -p fdcc --example bench_chain -- robots/ur10.urdf
//! ```
//! prints `time rust NS`.

#![allow(clippy::print_stdout)] // printing the measurement is the point

use std::time::Instant;

use fdcc::{Controller, Model, Params};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let path = std::env::args().nth(1).ok_or("usage: bench_chain URDF")?;
    let urdf = std::fs::read_to_string(&path)?;
    let model = Model::from_urdf(&urdf, "base_link", "tcp")?;
    let mut c = Controller::new(&model, "tcp", "sensor_link", &Params::default())?;
    let n = model.dof();
    // The configurations of benches/compare/bench_common.h.
    let q6 = [0.3, -1.2, 1.5, -1.9, -1.57, 0.2];
    let q: Vec<f64> = (0..n)
        .map(|i| {
            if n == 6 {
                q6[i]
            } else {
                0.2 + 0.05 * (i % 7) as f64
            }
        })
        .collect();
    c.reset(&q)?;
    let push = [2.0, -1.0, 3.0, 0.1, 0.0, -0.1];
    let calls = if n <= 12 { 2000 } else { 400 };
    let mut runs = Vec::with_capacity(21);
    for _ in 0..21 {
        let t0 = Instant::now();
        for _ in 0..calls {
            c.update(&q, &push, 0.001)?;
        }
        runs.push(t0.elapsed().as_secs_f64() * 1e9 / f64::from(calls));
    }
    runs.sort_by(f64::total_cmp);
    std::hint::black_box(c.q_command());
    println!("time rust {:.1}", runs[runs.len() / 2]);
    Ok(())
}
