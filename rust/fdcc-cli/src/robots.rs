//! The embedded robots with their control rates (Table I) and start poses.

use fdcc::{Error, Model};

/// A robot of a simulated cell.
#[derive(Clone, Debug)]
pub struct Robot {
    /// Display name.
    pub name: String,
    /// The URDF text.
    pub urdf: String,
    /// Chain base link.
    pub base: String,
    /// Chain tip link (the compliance point).
    pub tip: String,
    /// The force-torque sensor link.
    pub sensor: String,
    /// The robot's position control rate (Hz).
    pub rate: f64,
    /// A comfortable, non-singular start configuration.
    pub q0: Vec<f64>,
}

impl Robot {
    /// The model of the chain.
    pub fn model(&self) -> Result<Model, Error> {
        Model::from_urdf(&self.urdf, &self.base, &self.tip)
    }
}

fn embedded(name: &str, urdf: &str, rate: f64, q0: &[f64]) -> Robot {
    Robot {
        name: name.to_owned(),
        urdf: urdf.to_owned(),
        base: "base_link".to_owned(),
        tip: "tcp".to_owned(),
        sensor: "sensor_link".to_owned(),
        rate,
        q0: q0.to_vec(),
    }
}

/// Universal Robots UR10 at 125 Hz.
pub fn ur10() -> Robot {
    embedded(
        "UR10",
        include_str!("../../../robots/ur10.urdf"),
        125.0,
        &[0.3, -1.2, 1.5, -1.9, -1.57, 0.2],
    )
}

/// UR10 with the tool pointing straight down (for the force experiment).
pub fn ur10_tool_down() -> Robot {
    let mut r = ur10();
    use std::f64::consts::FRAC_PI_2;
    r.q0 = vec![0.0, -1.9, 1.9, -FRAC_PI_2, -FRAC_PI_2, 0.0];
    r
}

/// Schunk LWA4P at 100 Hz.
pub fn lwa4p() -> Robot {
    embedded(
        "LWA4P",
        include_str!("../../../robots/lwa4p.urdf"),
        100.0,
        &[0.2, 0.6, 1.4, 0.1, 1.0, 0.1],
    )
}

/// KUKA KR16 at 83.3 Hz.
pub fn kr16() -> Robot {
    embedded(
        "KR16",
        include_str!("../../../robots/kr16.urdf"),
        83.3,
        &[0.2, 0.3, -0.3, 0.1, 0.8, 0.1],
    )
}

/// The three robots of the paper.
/// A generic seven-joint arm (the test suite's `tests/urdf/arm7.urdf`) at
/// 125 Hz, for the redundancy experiment.
pub fn arm7() -> Robot {
    embedded(
        "7-joint arm",
        include_str!("../../../tests/urdf/arm7.urdf"),
        125.0,
        &[0.3, 0.5, 0.2, -1.2, 0.3, 0.8, 0.1],
    )
}

/// The robots of the position-step experiment.
pub fn all() -> Vec<Robot> {
    vec![ur10(), lwa4p(), kr16()]
}
