//! The paper's Fig. 9 in the terminal: a 50 mm step of the target along x on
//! the UR10, the Schunk LWA4P and the KUKA KR16 with the same parameters,
//! each robot an ideal position-controlled arm at its own control rate.
//!
//! `cargo run --release -p fdcc --example step_response`

use fdcc::{Controller, Model, Params, Transform, spatial::Vec3};

struct Robot {
    name: &'static str,
    urdf: &'static str,
    rate: f64,
    q0: [f64; 6],
}

const ROBOTS: [Robot; 3] = [
    Robot {
        name: "UR10",
        urdf: include_str!("../../../robots/ur10.urdf"),
        rate: 125.0,
        q0: [0.3, -1.2, 1.5, -1.9, -1.57, 0.2],
    },
    Robot {
        name: "LWA4P",
        urdf: include_str!("../../../robots/lwa4p.urdf"),
        rate: 100.0,
        q0: [0.2, 0.6, 1.4, 0.1, 1.0, 0.1],
    },
    Robot {
        name: "KR16",
        urdf: include_str!("../../../robots/kr16.urdf"),
        rate: 83.3,
        q0: [0.2, 0.3, -0.3, 0.1, 0.8, 0.1],
    },
];

/// x displacement (m) of the compliance point every 0.25 s over 4 s.
fn step(robot: &Robot) -> Result<Vec<f64>, fdcc::Error> {
    let model = Model::from_urdf(robot.urdf, "base_link", "tcp")?;
    let mut ctrl = Controller::new(&model, "tcp", "sensor_link", &Params::default())?;
    ctrl.reset(&robot.q0)?;
    let start = ctrl.state().pose;
    ctrl.set_target_pose(&Transform::new(
        start.rot,
        start.pos + Vec3::new(0.05, 0.0, 0.0),
    ))?;
    let period = 1.0 / robot.rate;
    let mut q = robot.q0.to_vec();
    let mut out = Vec::new();
    let mut next = 0.0;
    for k in 0..=(4.0 * robot.rate) as usize {
        let t = k as f64 * period;
        if t >= next {
            out.push(ctrl.state().pose.pos.x - start.pos.x);
            next += 0.25;
        }
        ctrl.update(&q, &[0.0; 6], period)?;
        q.copy_from_slice(ctrl.q_command()); // an ideal position controller
    }
    Ok(out)
}

#[allow(clippy::print_stdout)]
fn main() -> Result<(), fdcc::Error> {
    let curves: Vec<Vec<f64>> = ROBOTS.iter().map(step).collect::<Result<_, _>>()?;
    println!("FDCC 50 mm step along x (m = 1 kg, c = 500 N/m, k = 310 Ns/m): displacement in mm");
    println!(
        "{:>6} {:>8} {:>8} {:>8}",
        "t [s]", ROBOTS[0].name, ROBOTS[1].name, ROBOTS[2].name
    );
    let rows = curves[0].iter().zip(&curves[1]).zip(&curves[2]);
    for (i, ((a, b), c)) in rows.enumerate() {
        println!(
            "{:>6.2} {:>8.2} {:>8.2} {:>8.2}",
            i as f64 * 0.25,
            a * 1e3,
            b * 1e3,
            c * 1e3
        );
    }
    Ok(())
}
