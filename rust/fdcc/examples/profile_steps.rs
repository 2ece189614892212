//! 2,000 UR10 updates of 8 internal steps each (16,000 steps), for
//! instruction counts that do not depend on the machine's load:
//!
//! ```sh
//! cargo build --release -p fdcc --example profile_steps
//! valgrind --tool=callgrind target/release/examples/profile_steps
//! ```
//!
//! Instructions per internal step = callgrind's total / 16,000 (the URDF
//! import and setup are a fraction of a percent of it).

use fdcc::{Controller, Model, Params};

fn main() -> Result<(), fdcc::Error> {
    let model = Model::from_urdf(
        include_str!("../../../robots/ur10.urdf"),
        "base_link",
        "tcp",
    )?;
    let mut c = Controller::new(&model, "tcp", "sensor_link", &Params::default())?;
    let q = [0.3, -1.2, 1.5, -1.9, -1.57, 0.2];
    c.reset(&q)?;
    let push = [2.0, -1.0, 3.0, 0.1, 0.0, -0.1];
    for _ in 0..2_000 {
        c.update(&q, &push, 0.008)?;
    }
    std::hint::black_box(c.q_command());
    Ok(())
}
