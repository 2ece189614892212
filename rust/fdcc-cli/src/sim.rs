//! The simulated cell: a position-controlled robot at its own control rate
//! (servo lag and delay), a force-torque sensor (noise, bias, its own rate)
//! and environments (a stiff plane with friction, a human hand).

use std::collections::VecDeque;

use fdcc::spatial::{Vec3, join, lin};
use fdcc::{Data, FrameId, Model, Transform};

/// Deterministic pseudo-random numbers (SplitMix64 + Box-Muller), so every
/// run of an experiment is the same.
pub struct Rng(u64);

impl Rng {
    /// A generator from a seed.
    pub fn new(seed: u64) -> Self {
        Self(seed)
    }
    /// Uniform in [0, 1).
    pub fn uniform(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
    /// Standard normal.
    pub fn normal(&mut self) -> f64 {
        let u1 = self.uniform().max(1e-300);
        let u2 = self.uniform();
        (-2.0 * u1.ln()).sqrt() * (2.0 * std::f64::consts::PI * u2).cos()
    }
}

/// A position-controlled robot: the measured joints follow the command with
/// a first-order lag after a delay of whole control cycles.
pub struct PositionRobot {
    /// Control period (s).
    pub period: f64,
    lag: f64,
    delayed: VecDeque<Vec<f64>>,
    q: Vec<f64>,
    q_prev: Vec<f64>,
}

impl PositionRobot {
    /// A robot at `q0` with servo time constant `lag` (s, 0 = ideal) and
    /// `delay` cycles of dead time, controlled at `rate` Hz.
    pub fn new(q0: &[f64], rate: f64, lag: f64, delay: usize) -> Self {
        Self {
            period: 1.0 / rate,
            lag,
            delayed: std::iter::repeat_n(q0.to_vec(), delay).collect(),
            q: q0.to_vec(),
            q_prev: q0.to_vec(),
        }
    }

    /// The measured joint positions.
    pub fn q(&self) -> &[f64] {
        &self.q
    }

    /// The measured joint positions one cycle ago.
    pub fn q_previous(&self) -> &[f64] {
        &self.q_prev
    }

    /// Joint velocities over the last cycle.
    pub fn qd(&self) -> Vec<f64> {
        self.q
            .iter()
            .zip(&self.q_prev)
            .map(|(a, b)| (a - b) / self.period)
            .collect()
    }

    /// One control period in a protective stop: the robot ignores the
    /// command and stands still.
    pub fn stop(&mut self) {
        self.q_prev.copy_from_slice(&self.q);
    }

    /// Sends one command and advances one control period.
    pub fn command(&mut self, q_cmd: &[f64]) {
        self.delayed.push_back(q_cmd.to_vec());
        let target = self.delayed.pop_front().unwrap_or_else(|| q_cmd.to_vec());
        let follow = if self.lag > 0.0 {
            1.0 - (-self.period / self.lag).exp()
        } else {
            1.0
        };
        self.q_prev.copy_from_slice(&self.q);
        for (q, t) in self.q.iter_mut().zip(&target) {
            *q += (t - *q) * follow;
        }
    }
}

/// Forward kinematics of the real (measured) robot.
pub struct Kinematics {
    model: Model,
    data: Data,
}

impl Kinematics {
    /// Kinematics of `model`.
    pub fn new(model: &Model) -> Self {
        Self {
            model: model.clone(),
            data: Data::new(model),
        }
    }

    /// Pose of `frame` at joint positions `q`.
    pub fn pose(&mut self, q: &[f64], frame: FrameId) -> Transform {
        if fdcc::forward_kinematics(&self.model, &mut self.data, q).is_err() {
            return Transform::identity();
        }
        fdcc::frame_pose(&self.model, &self.data, frame)
    }
}

/// A force-torque sensor: samples the true wrench at its own rate, adds a
/// constant bias and white noise, and holds the last sample in between.
pub struct Sensor {
    rate: f64,
    noise_force: f64,
    noise_torque: f64,
    bias: [f64; 6],
    since_sample: f64,
    held: [f64; 6],
}

impl Sensor {
    /// A sensor sampling at `rate` Hz with noise standard deviations (N, N m)
    /// and a bias.
    pub fn new(rate: f64, noise_force: f64, noise_torque: f64, bias: [f64; 6]) -> Self {
        Self {
            rate,
            noise_force,
            noise_torque,
            bias,
            since_sample: f64::INFINITY,
            held: [0.0; 6],
        }
    }

    /// The reading after `dt` seconds, for the true wrench `truth` in the sensor frame.
    pub fn read(&mut self, truth: &[f64; 6], dt: f64, rng: &mut Rng) -> [f64; 6] {
        self.since_sample += dt;
        if self.since_sample >= 1.0 / self.rate {
            self.since_sample = 0.0;
            for (i, (held, t)) in self.held.iter_mut().zip(truth).enumerate() {
                let sigma = if i < 3 {
                    self.noise_force
                } else {
                    self.noise_torque
                };
                *held = t + self.bias[i] + sigma * rng.normal();
            }
        }
        self.held
    }
}

/// A wrench `[f; m]` given in base axes at point `at`, as seen in the sensor
/// frame (force rotated, moment moved to the sensor origin).
pub fn to_sensor_frame(force: &Vec3, at: &Vec3, sensor: &Transform) -> [f64; 6] {
    let moment = (at - sensor.pos).cross(force);
    let rt = sensor.rot.transpose();
    let f = rt * force;
    let m = rt * moment;
    [f.x, f.y, f.z, m.x, m.y, m.z]
}

/// A stiff flat surface with contact stiffness, damping and Coulomb friction.
pub struct Plane {
    /// A point on the surface (base frame).
    pub point: Vec3,
    /// Unit normal pointing out of the surface, towards the tool.
    pub normal: Vec3,
    /// Contact stiffness (N/m).
    pub stiffness: f64,
    /// Contact damping (N s/m).
    pub damping: f64,
    /// Coulomb friction coefficient.
    pub friction: f64,
}

impl Plane {
    /// Speed below which friction is scaled down smoothly (m/s), so that the
    /// stiction discontinuity does not chatter.
    const STICTION_SPEED: f64 = 1e-2;

    /// The force the surface exerts on a tool tip at `p` moving with `v`
    /// (base frame); zero without contact.
    pub fn force(&self, p: &Vec3, v: &Vec3) -> Vec3 {
        let depth = (self.point - p).dot(&self.normal);
        if depth <= 0.0 {
            return Vec3::zeros();
        }
        let vn = v.dot(&self.normal);
        let normal_force = (self.stiffness * depth - self.damping * vn).max(0.0);
        let vt = v - self.normal * vn;
        let speed = vt.norm();
        let friction = if speed > 0.0 {
            -vt / speed * self.friction * normal_force * (speed / Self::STICTION_SPEED).tanh()
        } else {
            Vec3::zeros()
        };
        self.normal * normal_force + friction
    }
}

/// Band-limited random forces: white noise through a second-order low-pass.
pub struct BandLimitedNoise {
    cutoff: f64,
    amplitude: f64,
    state: [Vec3; 2],
}

impl BandLimitedNoise {
    /// Noise with standard deviation `amplitude` (per axis) below `cutoff` (Hz).
    pub fn new(cutoff: f64, amplitude: f64) -> Self {
        Self {
            cutoff,
            amplitude,
            state: [Vec3::zeros(); 2],
        }
    }

    /// The next sample after `dt` seconds.
    pub fn next(&mut self, dt: f64, rng: &mut Rng) -> Vec3 {
        // Two cascaded first-order filters, impulse response
        // alpha^2 (n + 1) r^n; its energy alpha^4 (1 + r^2) / (1 - r^2)^3
        // sets the input gain that makes the output's standard deviation
        // `amplitude` for any dt.
        let alpha = 1.0 - (-2.0 * std::f64::consts::PI * self.cutoff * dt).exp();
        let r2 = (1.0 - alpha) * (1.0 - alpha);
        let energy = alpha.powi(4) * (1.0 + r2) / (1.0 - r2).powi(3);
        let gain = self.amplitude / energy.sqrt();
        let white = Vec3::new(rng.normal(), rng.normal(), rng.normal()) * gain;
        self.state[0] += alpha * (white - self.state[0]);
        self.state[1] += alpha * (self.state[0] - self.state[1]);
        self.state[1]
    }
}

/// A wrench vector from a force at the compliance point (no moment).
pub fn force_only(f: &Vec3) -> fdcc::spatial::Vec6 {
    join(f, &Vec3::zeros())
}

/// Linear part of a 6-vector as an array.
pub fn lin3(v: &fdcc::spatial::Vec6) -> [f64; 3] {
    let l = lin(v);
    [l.x, l.y, l.z]
}
