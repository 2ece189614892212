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

include!("../../../robots/embedded.rs");

fn embedded((name, urdf, rate, q0): EmbeddedRobot) -> Robot {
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
    embedded(EMBEDDED_UR10)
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
    embedded(EMBEDDED_LWA4P)
}

/// KUKA KR16 at 83.3 Hz.
pub fn kr16() -> Robot {
    embedded(EMBEDDED_KR16)
}

/// A generic seven-joint arm (the test suite's `tests/urdf/arm7.urdf`) at
/// 125 Hz, for the redundancy experiment.
pub fn arm7() -> Robot {
    embedded(EMBEDDED_ARM7)
}

/// The robots of the position-step experiment.
pub fn all() -> Vec<Robot> {
    vec![ur10(), lwa4p(), kr16()]
}
