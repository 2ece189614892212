//! A position-controlled arm as industrial joints are: stiff joint position
//! servos on the URDF's rigid-body dynamics, the command held for a whole
//! control cycle after a dead time, and the environment's force acting on
//! the arm inside the servo's own fast loop. Beside the first-order lag of
//! `sim::PositionRobot` (a soft servo is a spring in series with a surface
//! and hides contact instability), this is the robot that shows how a
//! compliance controller behaves on a stiff surface.

use std::collections::VecDeque;

use fdcc::spatial::{Vec3, Vec6, join, lin};
use fdcc::{Data, ExternalWrench, FrameId, Model, Transform};

/// The servo and the load.
#[derive(Clone, Copy, Debug)]
pub struct ServoOptions {
    /// Joint position gain (N m/rad, N/m); industrial servos are 1e5 to 1e6.
    pub stiffness: f64,
    /// Damping ratio of each joint's loop on its own inertia at the start.
    pub damping_ratio: f64,
    /// Dead time (whole control cycles) before a command reaches the servo.
    pub delay: usize,
    /// The tool's mass below the sensor (kg), a point mass at the tool point:
    /// the sensor feels its inertial force.
    pub tool_mass: f64,
    /// Steps of the servo loop per control cycle (the loop runs much faster
    /// than the controller: 0 picks enough for the stiffness).
    pub substeps: usize,
}

impl Default for ServoOptions {
    fn default() -> Self {
        Self {
            stiffness: 1e6,
            damping_ratio: 0.7,
            delay: 1,
            tool_mass: 0.0,
            substeps: 0,
        }
    }
}

/// The arm: joint state, the held command and the commands in transit.
pub struct StiffServoArm {
    model: Model,
    data: Data,
    tool: FrameId,
    /// Control period (s).
    pub period: f64,
    substeps: usize,
    kp: f64,
    kd: Vec<f64>,
    tool_mass: f64,
    delayed: VecDeque<Vec<f64>>,
    held: Vec<f64>,
    q: Vec<f64>,
    qd: Vec<f64>,
    tau: Vec<f64>,
    tool_velocity: Vec3,
    /// The wrench on the tool at the end of the last cycle: the environment's
    /// force and the tool's inertial force (base axes, at the tool point).
    pub tool_wrench: Vec6,
}

impl StiffServoArm {
    /// An arm of `model` (its URDF inertias) at rest at `q0`, controlled at
    /// `rate` Hz, with the environment acting at `tool`.
    pub fn new(
        model: &Model,
        tool: FrameId,
        q0: &[f64],
        rate: f64,
        opts: &ServoOptions,
    ) -> Result<Self, String> {
        let mut data = Data::new(model);
        let h = fdcc::crba(model, &mut data, q0).map_err(|e| e.to_string())?;
        let diagonal: Vec<f64> = (0..model.dof()).map(|i| h[(i, i)]).collect();
        let kd = diagonal
            .iter()
            .map(|m| 2.0 * opts.damping_ratio * (opts.stiffness * m).sqrt())
            .collect();
        // The fastest joint loop's period, resolved by 40 steps at least.
        let lightest = diagonal.iter().cloned().fold(f64::INFINITY, f64::min);
        let omega = (opts.stiffness / lightest).sqrt();
        let substeps = if opts.substeps > 0 {
            opts.substeps
        } else {
            ((40.0 * omega / (2.0 * std::f64::consts::PI)) / rate).ceil() as usize
        };
        let n = model.dof();
        Ok(Self {
            model: model.clone(),
            data,
            tool,
            period: 1.0 / rate,
            substeps: substeps.max(1),
            kp: opts.stiffness,
            kd,
            tool_mass: opts.tool_mass,
            delayed: std::iter::repeat_n(q0.to_vec(), opts.delay).collect(),
            held: q0.to_vec(),
            q: q0.to_vec(),
            qd: vec![0.0; n],
            tau: vec![0.0; n],
            tool_velocity: Vec3::zeros(),
            tool_wrench: Vec6::zeros(),
        })
    }

    /// The measured joint positions (the encoders).
    pub fn q(&self) -> &[f64] {
        &self.q
    }

    /// Steps of the servo loop per control cycle.
    pub fn substeps(&self) -> usize {
        self.substeps
    }

    /// The tool point's pose now.
    pub fn tool_pose(&mut self) -> Transform {
        self.pose_and_velocity().0
    }

    fn pose_and_velocity(&mut self) -> (Transform, Vec3) {
        if fdcc::forward_kinematics(&self.model, &mut self.data, &self.q).is_err() {
            return (Transform::identity(), Vec3::zeros());
        }
        let pose = fdcc::frame_pose(&self.model, &self.data, self.tool);
        let j = fdcc::jacobian(&self.model, &mut self.data, self.tool);
        let v = j
            .column_iter()
            .zip(&self.qd)
            .fold(Vec3::zeros(), |v, (c, qd)| v + c.fixed_rows::<3>(0) * *qd);
        (pose, v)
    }

    /// Sends one command and runs one control period of the servo loop;
    /// `force` is the environment's force on the tool point (base frame)
    /// for its position and velocity. Semi-implicit Euler on the
    /// rigid-body dynamics (no gravity: the drives compensate it).
    pub fn command(&mut self, q_cmd: &[f64], force: &mut dyn FnMut(&Vec3, &Vec3) -> Vec3) {
        self.delayed.push_back(q_cmd.to_vec());
        if let Some(next) = self.delayed.pop_front() {
            self.held = next;
        }
        let h = self.period / self.substeps as f64;
        let mut f = Vec3::zeros();
        let (mut velocity, mut before) = (self.tool_velocity, self.tool_velocity);
        for _ in 0..self.substeps {
            let (pose, v) = self.pose_and_velocity();
            f = force(&pose.pos, &v);
            for (((t, q), qd), (held, kd)) in self
                .tau
                .iter_mut()
                .zip(&self.q)
                .zip(&self.qd)
                .zip(self.held.iter().zip(&self.kd))
            {
                *t = self.kp * (held - q) - kd * qd;
            }
            let ext = ExternalWrench {
                frame: self.tool,
                wrench: join(&f, &Vec3::zeros()),
            };
            let Ok(qdd) = fdcc::aba(
                &self.model,
                &mut self.data,
                &self.q,
                &self.qd,
                &self.tau,
                &[0.0; 3],
                Some(&ext),
            ) else {
                return;
            };
            for ((q, qd), a) in self.q.iter_mut().zip(self.qd.iter_mut()).zip(qdd) {
                *qd += h * a;
                *q += h * *qd;
            }
            before = velocity;
            velocity = v;
        }
        // The tool's inertial force over the last substep, as the sensor
        // between flange and tool feels it.
        let accel = (velocity - before) / h;
        self.tool_velocity = velocity;
        self.tool_wrench = join(&(f - accel * self.tool_mass), &Vec3::zeros());
    }

    /// The environment's and the tool's force on the tool point (base).
    pub fn tool_force(&self) -> Vec3 {
        lin(&self.tool_wrench)
    }
}

/// One press of the contact experiments: the tool pointing down 5 mm above
/// a flat surface, a target force along the tool's z from `start` on.
#[derive(Clone, Copy, Debug)]
pub struct Press {
    /// Target force (N), pressing along the tool's z axis.
    pub force: f64,
    /// When the target force is set (s).
    pub start: f64,
    /// How long the press is simulated (s).
    pub duration: f64,
    /// The surface's stiffness (N/m).
    pub stiffness: f64,
    /// The surface's damping (N s/m).
    pub damping: f64,
}

impl Default for Press {
    fn default() -> Self {
        Self {
            force: 20.0,
            start: 0.2,
            duration: 3.0,
            stiffness: 1e5,
            damping: 300.0,
        }
    }
}

/// The normal force on the tool at every control cycle of a press by the
/// FDCC controller with `params` on `robot` (its start posture `q0` with the
/// tool pointing down) with stiff servos: `(t, force)`.
pub fn press(
    robot: &crate::robots::Robot,
    params: &fdcc::Params,
    servo: &ServoOptions,
    press: &Press,
) -> Result<Vec<(f64, f64)>, String> {
    let model = robot.model().map_err(|e| e.to_string())?;
    let mut ctrl = fdcc::Controller::new(&model, &robot.tip, &robot.sensor, params)
        .map_err(|e| e.to_string())?;
    ctrl.reset(&robot.q0).map_err(|e| e.to_string())?;
    let frame = |name: &str| model.frame_id(name).ok_or(format!("no link {name}"));
    let (tcp, sensor) = (frame(&robot.tip)?, frame(&robot.sensor)?);
    let mut arm = StiffServoArm::new(&model, tcp, &robot.q0, robot.rate, servo)?;
    let mut kin = crate::sim::Kinematics::new(&model);
    let start = arm.tool_pose();
    let z = start.rot.column(2).into_owned();
    let plane = crate::sim::Plane {
        point: start.pos + z * 0.005,
        normal: -z,
        stiffness: press.stiffness,
        damping: press.damping,
        friction: 0.0,
    };
    let period = arm.period;
    let mut out = Vec::new();
    for k in 0..(press.duration / period).round() as usize {
        let t = k as f64 * period;
        let f_d = if t >= press.start { press.force } else { 0.0 };
        ctrl.set_target_wrench(&[0.0, 0.0, f_d, 0.0, 0.0, 0.0])
            .map_err(|e| e.to_string())?;
        let q = arm.q().to_vec();
        let tool = kin.pose(&q, tcp);
        let reading =
            crate::sim::to_sensor_frame(&arm.tool_force(), &tool.pos, &kin.pose(&q, sensor));
        ctrl.update(&q, &reading, period)
            .map_err(|e| format!("t = {t:.3} s: {e}"))?;
        let cmd = ctrl.q_command().to_vec();
        arm.command(&cmd, &mut |p, v| plane.force(p, v));
        out.push((t + period, arm.tool_force().dot(&plane.normal)));
    }
    Ok(out)
}
