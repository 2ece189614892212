//! Helpers shared by the integration tests.
#![allow(dead_code)]
#![allow(clippy::unwrap_used)] // tests fail loudly on purpose

use fdcc::{Controller, Model, Params, Transform, spatial::Vec3};

/// An embedded robot with the paper's control rate (Table I) and a
/// comfortable, non-singular start configuration.
pub struct Robot {
    pub name: &'static str,
    pub urdf: &'static str,
    pub rate: f64,
    pub q0: &'static [f64],
}

include!("../../../../robots/embedded.rs");

const fn embedded((name, urdf, rate, q0): EmbeddedRobot) -> Robot {
    Robot {
        name,
        urdf,
        rate,
        q0,
    }
}

pub const UR10: Robot = embedded(EMBEDDED_UR10);
pub const LWA4P: Robot = embedded(EMBEDDED_LWA4P);
pub const KR16: Robot = embedded(EMBEDDED_KR16);
pub const ARM7: Robot = embedded(EMBEDDED_ARM7);

pub const ROBOTS: [&Robot; 3] = [&UR10, &LWA4P, &KR16];

impl Robot {
    pub fn model(&self) -> Model {
        Model::from_urdf(self.urdf, "base_link", "tcp").expect("embedded URDF loads")
    }

    pub fn controller(&self, params: &Params) -> Controller {
        let mut c =
            Controller::new(&self.model(), "tcp", "sensor_link", params).expect("controller");
        c.reset(self.q0).expect("reset");
        c
    }
}

/// Deterministic pseudo-random numbers in [0, 1) (SplitMix64).
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Self {
        Self(seed)
    }
    pub fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next()
    }
    /// A joint vector within the model's limits (+-pi where there are none).
    pub fn joints(&mut self, model: &Model) -> Vec<f64> {
        model
            .joints()
            .iter()
            .map(|j| {
                let lo = if j.lower.is_finite() {
                    j.lower
                } else {
                    -std::f64::consts::PI
                };
                let hi = if j.upper.is_finite() {
                    j.upper
                } else {
                    std::f64::consts::PI
                };
                self.uniform(lo, hi)
            })
            .collect()
    }
    pub fn vector(&mut self, n: usize, scale: f64) -> Vec<f64> {
        (0..n).map(|_| self.uniform(-scale, scale)).collect()
    }
}

/// One sample of a closed-loop run.
pub struct Sample {
    pub t: f64,
    pub pos: Vec3,
}

/// Drives `ctrl` as an ideal position-controlled robot at `rate` (the
/// measured joints are the last command) for `duration` seconds.
/// `target(t)` gives the target pose, `sensor(t, pose)` the sensor wrench in
/// the sensor frame.
pub fn run_closed_loop(
    ctrl: &mut Controller,
    rate: f64,
    duration: f64,
    mut target: impl FnMut(f64) -> Option<Transform>,
    mut sensor: impl FnMut(f64, &Controller) -> [f64; 6],
) -> Vec<Sample> {
    let period = 1.0 / rate;
    let steps = (duration * rate).round() as usize;
    let mut q = ctrl.q_command().to_vec();
    let mut out = Vec::with_capacity(steps);
    for k in 0..steps {
        let t = k as f64 * period;
        if let Some(pose) = target(t) {
            ctrl.set_target_pose(&pose).expect("target");
        }
        let w = sensor(t, ctrl);
        ctrl.update(&q, &w, period).expect("update");
        q.copy_from_slice(ctrl.q_command());
        out.push(Sample {
            t: t + period,
            pos: ctrl.state().pose.pos,
        });
    }
    out
}

/// Step response of `m x'' + k x' + c x = c x_d` from rest to a unit target
/// at t = 0 (closed form, any damping ratio).
pub fn linear_step(m: f64, k: f64, c: f64, t: f64) -> f64 {
    let disc = k * k - 4.0 * m * c;
    if disc > 0.0 {
        let s1 = (-k + disc.sqrt()) / (2.0 * m);
        let s2 = (-k - disc.sqrt()) / (2.0 * m);
        1.0 - (s2 * (s1 * t).exp() - s1 * (s2 * t).exp()) / (s2 - s1)
    } else {
        let wn = (c / m).sqrt();
        let zeta = k / (2.0 * (m * c).sqrt());
        if (zeta - 1.0).abs() < 1e-12 {
            1.0 - (1.0 + wn * t) * (-wn * t).exp()
        } else {
            let wd = wn * (1.0 - zeta * zeta).sqrt();
            1.0 - (-zeta * wn * t).exp() * ((wd * t).cos() + zeta * wn / wd * (wd * t).sin())
        }
    }
}

/// Largest absolute element-wise difference of two joint vectors.
pub fn max_diff(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

/// The pose of the `tcp` frame at the controller's command (the robot follows
/// it ideally).
pub fn commanded_pose(c: &Controller) -> Transform {
    let model = c.model();
    let mut data = fdcc::Data::new(model);
    fdcc::forward_kinematics(model, &mut data, c.q_command()).expect("fk");
    fdcc::frame_pose(model, &data, model.frame_id("tcp").expect("a tcp frame"))
}

/// A force fixed in the base frame as the controller's sensor sees it at
/// the current command (the robot follows the command ideally).
pub fn in_sensor_frame(c: &Controller, f_base: Vec3) -> [f64; 6] {
    let model = c.model();
    let mut data = fdcc::Data::new(model);
    fdcc::forward_kinematics(model, &mut data, c.q_command()).expect("fk");
    let sensor = model
        .frame_id("sensor_link")
        .expect("sensor_link on the chain");
    let f = fdcc::frame_pose(model, &data, sensor).rot.transpose() * f_base;
    [f.x, f.y, f.z, 0.0, 0.0, 0.0]
}

/// The no-jump rule of `Controller::update`, checked on every accepted
/// update against the command before it (an independent restatement, from
/// the joint limits and the parameters in force):
/// - each position command moves at most its velocity limit times the period;
/// - the velocity command stays within the velocity limit and changes at
///   most by the acceleration limit times the period;
/// - the position command's rate (its change over the period) changes at
///   most by the acceleration limit times the time between the two updates'
///   midpoints plus half an internal step (the rate is the mean of the
///   steps' velocities, which fall at the steps' ends);
/// - no command moves further outside a position limit than it was;
/// - unless the update is a re-sync: the command is the measured position
///   itself, at rest.
///
/// A velocity limit lowered below a joint's speed may cut that speed at once:
/// by the excess over the new limit, and no more.
pub struct NoJump {
    command: Vec<f64>,
    velocity: Vec<f64>,
    rate: Vec<f64>,
    last_period: f64,
    pub checked: usize,
    pub resyncs: usize,
}

impl NoJump {
    /// Starts from the controller's command (after a reset or a set state:
    /// its velocity command is the rate the next update is measured from).
    pub fn new(c: &Controller) -> Self {
        Self {
            command: c.q_command().to_vec(),
            velocity: c.qd_command().to_vec(),
            rate: c.qd_command().to_vec(),
            last_period: 0.0,
            checked: 0,
            resyncs: 0,
        }
    }

    /// After `reset` or `set_virtual_state`.
    pub fn restart(&mut self, c: &Controller) {
        let (checked, resyncs) = (self.checked, self.resyncs);
        *self = Self::new(c);
        self.checked = checked;
        self.resyncs = resyncs;
    }

    /// Checks the update that just returned Ok with `measured` and `period`.
    pub fn check(&mut self, c: &Controller, measured: &[f64], period: f64) -> Result<(), String> {
        let p = c.params();
        let (q, qd) = (c.q_command(), c.qd_command());
        if q == measured && qd.iter().all(|v| *v == 0.0) {
            self.resyncs += 1;
            self.restart(c);
            return Ok(());
        }
        let step = if p.solver_iterations > 0 {
            period / f64::from(p.solver_iterations)
        } else {
            period / (period * p.internal_rate).round().max(1.0)
        };
        for (i, joint) in c.model().joints().iter().enumerate() {
            let vmax = joint.max_velocity.min(p.max_joint_velocity);
            let amax = joint.max_acceleration.min(p.max_joint_acceleration);
            let moved = q[i] - self.command[i];
            let ctx = || {
                format!(
                    "joint {i} ({}): command {} -> {}, velocity {} -> {}, period {period}",
                    joint.name, self.command[i], q[i], self.velocity[i], qd[i]
                )
            };
            if moved.abs() > vmax * period * (1.0 + 1e-9) + 1e-12 {
                return Err(format!("moved {moved} > {} ({})", vmax * period, ctx()));
            }
            if qd[i].abs() > vmax * (1.0 + 1e-12) {
                return Err(format!("velocity above {vmax} ({})", ctx()));
            }
            // A velocity derived from positions (sync_to_measured) carries
            // their rounding divided by the period.
            let rounding = 8.0 * f64::EPSILON * (q[i].abs() + 1.0) / period;
            let cut = (self.velocity[i].abs() - vmax).max(0.0);
            let dv = (qd[i] - self.velocity[i]).abs();
            if dv > amax * period * (1.0 + 1e-9) + 1e-12 + rounding + cut {
                return Err(format!(
                    "velocity changed by {dv} > {} ({})",
                    amax * period,
                    ctx()
                ));
            }
            let rate = moved / period;
            let cut = (self.rate[i].abs() - vmax).max(0.0);
            let span = 0.5 * (period + self.last_period + step);
            let du = (rate - self.rate[i]).abs();
            if du > amax * span * (1.0 + 1e-9) + 1e-12 + 2.0 * rounding + cut {
                return Err(format!(
                    "command rate {} -> {rate}: changed by {du} > {} ({})",
                    self.rate[i],
                    amax * span,
                    ctx()
                ));
            }
            if q[i] > joint.upper.max(self.command[i]) || q[i] < joint.lower.min(self.command[i]) {
                return Err(format!(
                    "further out of [{}, {}] ({})",
                    joint.lower,
                    joint.upper,
                    ctx()
                ));
            }
            self.rate[i] = rate;
        }
        self.command.copy_from_slice(q);
        self.velocity.copy_from_slice(qd);
        self.last_period = period;
        self.checked += 1;
        Ok(())
    }
}

/// A two-joint planar arm whose first joint has tight limits (+-0.1 rad,
/// 1 rad/s).
pub fn planar_limited() -> Model {
    let urdf = r#"<robot name="p">
  <link name="base_link"/>
  <joint name="j1" type="revolute"><parent link="base_link"/><child link="l1"/><axis xyz="0 0 1"/>
    <limit lower="-0.1" upper="0.1" velocity="1" effort="1"/></joint>
  <link name="l1"/>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="0.5 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" velocity="1" effort="1"/></joint>
  <link name="l2"/>
  <joint name="t" type="fixed"><parent link="l2"/><child link="tip"/><origin xyz="0.4 0 0"/></joint>
  <link name="tip"/>
</robot>"#;
    Model::from_urdf(urdf, "base_link", "tip").unwrap()
}

/// A frictionless floor across the UR10's tool z at its start pose: the
/// sensor at `sensor_link` reads the floor's force at the `tcp` (the robot
/// where `q` puts it).
pub struct Floor {
    model: Model,
    data: fdcc::Data,
    tcp: fdcc::FrameId,
    sensor: fdcc::FrameId,
    pub start: Transform,
}

impl Floor {
    pub fn new() -> Self {
        let model = UR10.model();
        let mut data = fdcc::Data::new(&model);
        let tcp = model.frame_id("tcp").unwrap();
        let sensor = model.frame_id("sensor_link").unwrap();
        fdcc::forward_kinematics(&model, &mut data, UR10.q0).unwrap();
        let start = fdcc::frame_pose(&model, &data, tcp);
        Self {
            model,
            data,
            tcp,
            sensor,
            start,
        }
    }

    /// How far the tool at `q` is along the start's tool z (m).
    pub fn depth(&mut self, q: &[f64]) -> f64 {
        fdcc::forward_kinematics(&self.model, &mut self.data, q).unwrap();
        let tool = fdcc::frame_pose(&self.model, &self.data, self.tcp);
        (tool.pos - self.start.pos).dot(&self.start.rot.column(2).into_owned())
    }

    /// The sensor's reading at `q` for a floor of stiffness `k` `gap` along
    /// the start's tool z, and the normal force.
    pub fn reading(&mut self, q: &[f64], k: f64, gap: f64) -> ([f64; 6], f64) {
        let depth = self.depth(q) - gap;
        let tool = fdcc::frame_pose(&self.model, &self.data, self.tcp);
        let s = fdcc::frame_pose(&self.model, &self.data, self.sensor);
        let z = self.start.rot.column(2).into_owned();
        let normal = (k * depth).max(0.0);
        let f = -z * normal;
        let m = (tool.pos - s.pos).cross(&f);
        let (f, m) = (s.rot.transpose() * f, s.rot.transpose() * m);
        ([f.x, f.y, f.z, m.x, m.y, m.z], normal)
    }
}
