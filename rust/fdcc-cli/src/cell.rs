//! One simulated cell: controller, position-controlled robot, sensor.

use fdcc::{Controller, FrameId, Model, Params, Transform};

use crate::robots::Robot;
use crate::sim::{Kinematics, PositionRobot, Rng, Sensor};

/// How the simulated hardware behaves.
#[derive(Clone, Debug)]
pub struct CellOptions {
    /// Servo time constant of the position controller (s).
    pub lag: f64,
    /// Dead time of the position controller (whole control cycles).
    pub delay: usize,
    /// Sensor sampling rate (Hz).
    pub sensor_rate: f64,
    /// Sensor force noise (N, standard deviation).
    pub noise_force: f64,
    /// Sensor torque noise (N m, standard deviation).
    pub noise_torque: f64,
    /// Sensor bias (N, N m), removed by taring.
    pub bias: [f64; 6],
    /// Seed of the random numbers.
    pub seed: u64,
}

impl Default for CellOptions {
    fn default() -> Self {
        Self {
            lag: 0.005,
            delay: 1,
            sensor_rate: 500.0,
            noise_force: 0.05,
            noise_torque: 0.002,
            bias: [0.8, -0.5, 1.2, 0.02, -0.01, 0.015],
            seed: 2017,
        }
    }
}

/// A controller driving a simulated robot that carries a simulated sensor.
pub struct Cell {
    /// The robot.
    pub robot: Robot,
    /// The controller under test.
    pub ctrl: Controller,
    /// The simulated position-controlled arm.
    pub arm: PositionRobot,
    kin: Kinematics,
    sensor: Sensor,
    /// Random numbers for the sensor and the environment.
    pub rng: Rng,
    tcp: FrameId,
    sensor_frame: FrameId,
    /// Simulated time (s).
    pub t: f64,
    /// The last sensor reading given to the controller (sensor frame).
    pub reading: [f64; 6],
}

impl Cell {
    /// A cell with the robot at rest in its start configuration.
    pub fn new(robot: &Robot, params: &Params, opts: &CellOptions) -> Result<Self, String> {
        let model: Model = robot.model().map_err(|e| format!("{}: {e}", robot.name))?;
        let mut ctrl = Controller::new(&model, &robot.tip, &robot.sensor, params)
            .map_err(|e| e.to_string())?;
        ctrl.reset(&robot.q0).map_err(|e| e.to_string())?;
        let frame = |name: &str| {
            model
                .frame_id(name)
                .ok_or_else(|| format!("link `{name}` is not on the chain"))
        };
        let mut cell = Self {
            tcp: frame(&robot.tip)?,
            sensor_frame: frame(&robot.sensor)?,
            arm: PositionRobot::new(&robot.q0, robot.rate, opts.lag, opts.delay),
            kin: Kinematics::new(&model),
            sensor: Sensor::new(
                opts.sensor_rate,
                opts.noise_force,
                opts.noise_torque,
                opts.bias,
            ),
            rng: Rng::new(opts.seed),
            robot: robot.clone(),
            ctrl,
            t: 0.0,
            reading: [0.0; 6],
        };
        cell.tare_at_rest(params)?;
        Ok(cell)
    }

    /// Tares the sensor with the robot at rest and free, as an operator does
    /// before starting: one reading, `tare`, and a reset to the start.
    fn tare_at_rest(&mut self, params: &Params) -> Result<(), String> {
        let period = self.period();
        self.reading = self.sensor.read(&[0.0; 6], period, &mut self.rng);
        let q = self.arm.q().to_vec();
        self.ctrl.set_params(params).map_err(|e| e.to_string())?;
        self.ctrl
            .update(&q, &self.reading, period)
            .map_err(|e| e.to_string())?;
        self.ctrl.tare();
        self.ctrl.reset(&q).map_err(|e| e.to_string())
    }

    /// Control period (s).
    pub fn period(&self) -> f64 {
        self.arm.period
    }

    /// Pose of the real tool point (from the measured joints).
    pub fn tool(&mut self) -> Transform {
        let q = self.arm.q().to_vec();
        self.kin.pose(&q, self.tcp)
    }

    /// Pose of the real sensor frame.
    pub fn sensor_pose(&mut self) -> Transform {
        let q = self.arm.q().to_vec();
        self.kin.pose(&q, self.sensor_frame)
    }

    /// One control cycle in which the robot is in a protective stop: the
    /// controller runs on the frozen measurement, the robot ignores it.
    pub fn step_stopped(&mut self, truth: &[f64; 6]) -> Result<(), String> {
        self.cycle(truth, false)
    }

    /// One control cycle with `truth` the wrench the environment exerts on
    /// the tool, in the sensor frame. The sensor samples it; the controller
    /// updates from the measured joints; the robot moves.
    pub fn step(&mut self, truth: &[f64; 6]) -> Result<(), String> {
        self.cycle(truth, true)
    }

    fn cycle(&mut self, truth: &[f64; 6], robot_follows: bool) -> Result<(), String> {
        let period = self.period();
        self.reading = self.sensor.read(truth, period, &mut self.rng);
        let q = self.arm.q().to_vec();
        self.ctrl
            .update(&q, &self.reading, period)
            .map_err(|e| format!("{} at t = {:.3} s: {e}", self.robot.name, self.t))?;
        if robot_follows {
            let cmd = self.ctrl.q_command().to_vec();
            self.arm.command(&cmd);
        } else {
            self.arm.stop();
        }
        self.t += period;
        Ok(())
    }
}
