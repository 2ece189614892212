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

use crate::robots::Robot;

/// The servo and the load.
#[derive(Clone, Copy, Debug)]
pub struct ServoOptions {
    /// Joint position gain (N m/rad, N/m); industrial servos are 1e5 to 1e6.
    pub stiffness: f64,
    /// Damping ratio of each joint's loop on its own inertia at the start.
    pub damping_ratio: f64,
    /// Dead time (whole control cycles) before a command reaches the servo.
    pub delay: usize,
    /// The tool's mass below the sensor (kg): part of the arm's dynamics,
    /// and its weight and inertial force are on the sensor.
    pub tool_mass: f64,
    /// Its centre of mass, along the sensor's z axis from the sensor (m).
    pub tool_com: f64,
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
            tool_com: 0.0,
            substeps: 0,
        }
    }
}

/// Gravity in the base frame (m/s^2): the drives compensate it for the arm
/// and its payload, the sensor feels the tool's weight.
pub const GRAVITY: [f64; 3] = [0.0, 0.0, -9.81];

/// The servo loop's steps per period of the fastest joint loop.
const STEPS_PER_OSCILLATION: f64 = 20.0;

/// The arm: joint state, the held command and the commands in transit.
pub struct StiffServoArm {
    model: Model,
    data: Data,
    tool: FrameId,
    sensor: FrameId,
    /// Control period (s).
    pub period: f64,
    substeps: usize,
    kp: f64,
    kd: Vec<f64>,
    tool_mass: f64,
    tool_com: Vec3,
    delayed: VecDeque<Vec<f64>>,
    held: Vec<f64>,
    q: Vec<f64>,
    qd: Vec<f64>,
    tau: Vec<f64>,
    com_velocity: Vec3,
    contact: Vec3,
    reading: [f64; 6],
}

/// The URDF of `robot` with the tool's mass fixed below its tip, its
/// centre of mass `com` along the sensor's z from the sensor; the link's
/// name.
fn with_tool(
    robot: &Robot,
    model: &Model,
    mass: f64,
    com: f64,
) -> Result<(String, String), String> {
    let name = "fdcc_servo_tool".to_owned();
    let mut data = Data::new(model);
    fdcc::forward_kinematics(model, &mut data, &robot.q0).map_err(|e| e.to_string())?;
    let pose = |link: &str| {
        model
            .frame_id(link)
            .map(|f| fdcc::frame_pose(model, &data, f))
            .ok_or(format!("no link {link}"))
    };
    let (tip, sensor) = (pose(&robot.tip)?, pose(&robot.sensor)?);
    let c = tip.inverse().compose(&sensor).pos
        + tip.inverse().compose(&sensor).rot * Vec3::new(0.0, 0.0, com);
    let link = format!(
        r#"<link name="{name}"><inertial><origin xyz="{} {} {}" rpy="0 0 0"/><mass value="{mass}"/><inertia ixx="1e-6" ixy="0" ixz="0" iyy="1e-6" iyz="0" izz="1e-6"/></inertial></link><joint name="{name}_joint" type="fixed"><parent link="{}"/><child link="{name}"/></joint></robot>"#,
        c.x, c.y, c.z, robot.tip
    );
    let end = robot
        .urdf
        .rfind("</robot>")
        .ok_or("the URDF has no </robot>")?;
    Ok((format!("{}{}", &robot.urdf[..end], link), name))
}

impl StiffServoArm {
    /// The arm of `robot` (its URDF inertias, and the tool's) at rest at
    /// its start posture, controlled at `rate` Hz, the environment acting
    /// at its tip.
    pub fn new(robot: &Robot, rate: f64, opts: &ServoOptions) -> Result<Self, String> {
        let plain = robot.model().map_err(|e| e.to_string())?;
        let model = if opts.tool_mass > 0.0 {
            let (urdf, tip) = with_tool(robot, &plain, opts.tool_mass, opts.tool_com)?;
            Model::from_urdf(&urdf, &robot.base, &tip).map_err(|e| e.to_string())?
        } else {
            plain
        };
        let frame = |name: &str| model.frame_id(name).ok_or(format!("no link {name}"));
        let (tool, sensor) = (frame(&robot.tip)?, frame(&robot.sensor)?);
        let q0 = &robot.q0;
        let mut data = Data::new(&model);
        let h = fdcc::crba(&model, &mut data, q0).map_err(|e| e.to_string())?;
        let diagonal: Vec<f64> = (0..model.dof()).map(|i| h[(i, i)]).collect();
        let kd = diagonal
            .iter()
            .map(|m| 2.0 * opts.damping_ratio * (opts.stiffness * m).sqrt())
            .collect();
        // The fastest joint loop's period, resolved by enough steps.
        let lightest = diagonal.iter().cloned().fold(f64::INFINITY, f64::min);
        let omega = (opts.stiffness / lightest).sqrt();
        let substeps = if opts.substeps > 0 {
            opts.substeps
        } else {
            ((STEPS_PER_OSCILLATION * omega / (2.0 * std::f64::consts::PI)) / rate).ceil() as usize
        };
        let n = model.dof();
        let mut arm = Self {
            model,
            data,
            tool,
            sensor,
            period: 1.0 / rate,
            substeps: substeps.max(1),
            kp: opts.stiffness,
            kd,
            tool_mass: opts.tool_mass,
            tool_com: Vec3::new(0.0, 0.0, opts.tool_com),
            delayed: std::iter::repeat_n(q0.to_vec(), opts.delay).collect(),
            held: q0.to_vec(),
            q: q0.to_vec(),
            qd: vec![0.0; n],
            tau: vec![0.0; n],
            com_velocity: Vec3::zeros(),
            contact: Vec3::zeros(),
            reading: [0.0; 6],
        };
        let at_rest = arm.motion();
        arm.reading = arm.sensor_reading(&at_rest, &Vec3::zeros(), &Vec3::zeros());
        Ok(arm)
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
        self.motion().tool.0
    }

    /// The poses and velocities of the tool point, the sensor and the
    /// tool's centre of mass now.
    fn motion(&mut self) -> Motion {
        if fdcc::forward_kinematics(&self.model, &mut self.data, &self.q).is_err() {
            return Motion::default();
        }
        let tool = fdcc::frame_pose(&self.model, &self.data, self.tool);
        let sensor = fdcc::frame_pose(&self.model, &self.data, self.sensor);
        let j = fdcc::jacobian(&self.model, &mut self.data, self.sensor);
        let twist = j
            .column_iter()
            .zip(&self.qd)
            .fold(Vec6::zeros(), |v, (c, qd)| v + c * *qd);
        let (v, w) = (lin(&twist), fdcc::spatial::ang(&twist));
        let com = sensor.pos + sensor.rot * self.tool_com;
        Motion {
            tool: (tool, v + w.cross(&(tool.pos - sensor.pos))),
            sensor,
            com: (com, v + w.cross(&(com - sensor.pos))),
        }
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
        let mut motion = Motion::default();
        let mut f = Vec3::zeros();
        let before = self.com_velocity;
        for _ in 0..self.substeps {
            motion = self.motion();
            f = force(&motion.tool.0.pos, &motion.tool.1);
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
            self.com_velocity = motion.com.1;
        }
        // The tool's mean acceleration over the cycle: the sensor's
        // anti-aliasing filter averages the servo's kilohertz transients
        // (a stiff servo jerks at every new held command) over a sample.
        let accel = (self.com_velocity - before) / self.period;
        self.contact = f;
        self.reading = self.sensor_reading(&motion, &f, &accel);
    }

    /// What the sensor between flange and tool measures: the environment's
    /// force at the tool point, and the tool's weight and inertial force
    /// at its centre of mass (sensor frame).
    fn sensor_reading(&self, m: &Motion, contact: &Vec3, accel: &Vec3) -> [f64; 6] {
        let tool = (Vec3::from(GRAVITY) - accel) * self.tool_mass;
        let a = crate::sim::to_sensor_frame(contact, &m.tool.0.pos, &m.sensor);
        let b = crate::sim::to_sensor_frame(&tool, &m.com.0, &m.sensor);
        std::array::from_fn(|i| a[i] + b[i])
    }

    /// The environment's force on the tool point at the end of the last
    /// cycle (base frame).
    pub fn contact_force(&self) -> Vec3 {
        self.contact
    }

    /// The sensor's reading at the end of the last cycle (sensor frame).
    pub fn reading(&self) -> [f64; 6] {
        self.reading
    }
}

/// Poses (and velocities, base frame) of one instant.
#[derive(Clone, Copy, Default)]
struct Motion {
    tool: (Transform, Vec3),
    sensor: Transform,
    com: (Vec3, Vec3),
}
