//! The FDCC controller (Section II, Fig. 4): impedance, admittance and force
//! control summed into one net wrench, a PD controller on it, and the
//! virtual model's forward dynamics integrated into joint commands.

use crate::cartesian_limits::CartesianLimits;
use crate::error::{
    Error, JointName, Result, VelocityFault, all_finite, check_finite, check_input,
};
use crate::model::{FrameId, Joint, JointKind, Model};
use crate::params::{Params, limit_value};
use crate::posture::NullSpace;
use crate::spatial::{
    Mat3, Transform, Vec3, Vec6, ang, axis_angle, join, lin, log_rotation, rotate6,
};
use crate::virtual_dynamics::{EndEffector, Workspace};
use crate::virtual_model::VirtualModel;

/// What the controller exposes after each update, all of the compliance
/// frame, in the base frame, 6-vectors linear first.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ControllerState {
    /// Virtual pose of the compliance frame.
    pub pose: Transform,
    /// Twist of the compliance frame (m/s, rad/s; linear velocity of its origin).
    pub twist: Vec6,
    /// Classical acceleration of the compliance frame from the last step.
    pub acceleration: Vec6,
    /// Net wrench `F_net` of eq. 8 at the compliance point (N, N m).
    pub net_wrench: Vec6,
    /// Spring wrench `F_sp` (eq. 2; reduced by eq. 9 with exact force control).
    pub spring_wrench: Vec6,
    /// Damper wrench `F_da` (eq. 3).
    pub damper_wrench: Vec6,
    /// Inertia wrench `F_in` (eq. 4).
    pub inertia_wrench: Vec6,
    /// Sensor wrench `F_s` at the compliance point, bias and tool weight removed.
    pub sensor_wrench: Vec6,
    /// Target wrench `F_d` in base coordinates.
    pub target_wrench: Vec6,
    /// Wrench applied to the virtual model, the PD output `F_c` of eq. 13.
    pub control_wrench: Vec6,
}

impl Default for ControllerState {
    fn default() -> Self {
        Self {
            pose: Transform::identity(),
            twist: Vec6::zeros(),
            acceleration: Vec6::zeros(),
            net_wrench: Vec6::zeros(),
            spring_wrench: Vec6::zeros(),
            damper_wrench: Vec6::zeros(),
            inertia_wrench: Vec6::zeros(),
            sensor_wrench: Vec6::zeros(),
            target_wrench: Vec6::zeros(),
            control_wrench: Vec6::zeros(),
        }
    }
}

/// A Forward Dynamics Compliance Controller for one chain.
///
/// Real-time use: [`Controller::update`], the setters and [`Controller::tare`]
/// never allocate, lock, block or panic; a rejected input returns an error
/// and leaves the command unchanged.
#[derive(Clone, Debug)]
pub struct Controller {
    model: Model,
    /// The buffers of the virtual model's dynamics.
    ws: Workspace,
    vm: VirtualModel,
    params: Params,
    sensor: FrameId,
    /// Virtual joint state; `q` is the position command, `qd` the velocity command.
    q: Vec<f64>,
    qd: Vec<f64>,
    q_backup: Vec<f64>,
    qd_backup: Vec<f64>,
    /// The span the limits' near bands were set for (NaN: not yet; see
    /// `survey`).
    band_span: f64,
    /// With `sync_to_measured`: measured minus commanded joints at the
    /// update's start, the joints the steps' kinematics are taken at (the
    /// command plus that offset), and whether they are.
    measured_offset: Vec<f64>,
    q_kinematics: Vec<f64>,
    kinematics_at_measured: bool,
    tau: Vec<f64>,
    /// Per joint, the limits of step 8 (from the model and the parameters).
    limits: Vec<JointLimits>,
    target: Transform,
    target_wrench: Vec6,
    /// The target twist of `set_target_twist` (`[v; w]`, base axes, or the
    /// target's own axes with `twist_in_target`), and for how much more of
    /// the updates' time it moves the target (s; the dead-man).
    target_twist: Vec6,
    twist_in_target: bool,
    twist_left: f64,
    /// Last sensor reading in the sensor frame, sign already applied.
    sensor_raw: Vec6,
    /// Sensor bias stored by the last tare (sensor frame).
    bias: Vec6,
    /// Whether `ws` holds the kinematics of the current `q`, `qd` (then the
    /// next step need not recompute them: saves one kinematic pass per
    /// update).
    kinematics_fresh: bool,
    /// The acceleration-independent part of F_net at the last step, its
    /// filtered rate, and the acceleration of the last step (base frame),
    /// for the D term of eq. 13.
    explicit_prev: Option<Vec6>,
    explicit_rate: Vec6,
    acc_prev: Vec6,
    initialized: bool,
    /// What the last step formed, compliance axes (the wrenches of Fig. 4
    /// are derived and rotated into the base frame only when
    /// [`Controller::state`] asks).
    last_step: StepRecord,
    /// What depends only on the parameters and dt, recomputed by the first
    /// step after either changes (so until then they are the ones the last
    /// step used, which [`Controller::state`] needs).
    consts: StepConstants,
    /// Whether the parameters changed since `consts` were made.
    params_changed: bool,
    /// The rest posture of the null-space spring, whether the caller set
    /// it (else each reset and re-sync sets it to where the arm is), the
    /// spring's buffers and its error.
    posture: Vec<f64>,
    posture_is_set: bool,
    null_space: NullSpace,
    posture_error: Vec<f64>,
    /// The Cartesian limits, the joint velocities of a step before the
    /// speed limit, and the slowest ones the joint limits allow.
    cartesian: CartesianLimits,
    v_next: Vec<f64>,
    v_braked: Vec<f64>,
    /// The workspace walls' buffers: the accelerations of the step's forward
    /// dynamics, the step's accelerations before the contacts, and per wall
    /// the accelerations of a unit contact force.
    qdd_solved: Vec<f64>,
    qdd_total: Vec<f64>,
    wall_units: Vec<f64>,
}

/// The limits step 8 applies to one joint: the URDF's, capped by the
/// parameters.
#[derive(Clone, Copy, Debug)]
struct JointLimits {
    /// Measured positions beyond these (the position limits widened by
    /// `joint_limit_tolerance`) cannot be true.
    accept_lower: f64,
    accept_upper: f64,
    /// The distance it takes to stop from the velocity limit at the
    /// acceleration limit (infinite without a velocity limit).
    stop_distance: f64,
    /// Positions at or beyond these may need the braking curve within an
    /// update (see [`JointLimits::set_band`]).
    near_lower: f64,
    near_upper: f64,
    acceleration: f64,
    /// `1 / acceleration` and half of it; 0 for no acceleration limit.
    inv_acceleration: f64,
    half_inv_acceleration: f64,
    velocity: f64,
    lower: f64,
    upper: f64,
    /// A revolute joint without position limits: its angle is taken modulo
    /// a turn where that matters (the posture spring).
    wraps: bool,
}

impl JointLimits {
    fn new(joint: &Joint, p: &Params) -> Self {
        let acceleration = joint.max_acceleration.min(p.max_joint_acceleration);
        let velocity = joint.max_velocity.min(p.max_joint_velocity);
        let half_inv_acceleration = 0.5 / acceleration;
        Self {
            // As Model::check_positions computes them.
            accept_lower: joint.lower - p.joint_limit_tolerance,
            accept_upper: joint.upper + p.joint_limit_tolerance,
            stop_distance: if velocity.is_finite() {
                velocity * velocity * half_inv_acceleration
            } else {
                f64::INFINITY
            },
            // Set for the update's span by `Controller::survey`.
            near_lower: f64::INFINITY,
            near_upper: f64::NEG_INFINITY,
            acceleration,
            inv_acceleration: 1.0 / acceleration,
            half_inv_acceleration,
            velocity,
            lower: joint.lower,
            upper: joint.upper,
            wraps: joint.kind == JointKind::Revolute && !joint.has_position_limits(),
        }
    }

    /// `q - rest`, the shorter way round on a joint that [`wraps`](Self).
    #[inline]
    fn posture_error(&self, q: f64, rest: f64) -> f64 {
        let e = q - rest;
        if self.wraps {
            let turn = std::f64::consts::TAU;
            e - turn * (e / turn).round()
        } else {
            e
        }
    }

    /// The positions from which the joint can come within braking distance
    /// of a limit in `span`: within `reach = velocity * span +
    /// stop_distance` of it (everywhere with no velocity limit, nowhere
    /// without a position limit).
    fn set_band(&mut self, span: f64) {
        let reach = self.velocity * span + self.stop_distance;
        let (lower, upper) = (self.lower + reach, self.upper - reach);
        // -inf + inf: no position limit, so never near it.
        self.near_lower = if lower.is_nan() {
            f64::NEG_INFINITY
        } else {
            lower
        };
        self.near_upper = if upper.is_nan() { f64::INFINITY } else { upper };
    }

    /// Whether a measured position can be true (NaN cannot).
    #[inline]
    fn accepts(&self, m: f64) -> bool {
        m >= self.accept_lower && m <= self.accept_upper
    }

    /// Whether a joint that is at `q` with velocity `v` at the end of a step
    /// can still stop before the position limit ahead without braking
    /// harder than its acceleration limit: `v^2 / (2 a) <= room`.
    ///
    /// Braking in semi-implicit Euler steps of any lengths (the velocity
    /// first, then the position with the new velocity) covers a right
    /// Riemann sum of the falling speed, never more than the continuous
    /// `v^2 / (2 a)`. So a step that moves at `v` for `dt` may end where this
    /// holds, `v^2 / (2 a) + v dt <= room` ([`JointLimits::brake`]),
    /// and from there braking at `a` satisfies it again for every next step
    /// length: the set is invariant, the joint reaches its limit at rest and
    /// never needs more than its acceleration limit to stop. Outside its
    /// limits the room is zero: it may stand or move back in, never further
    /// out.
    #[inline]
    fn can_stop(&self, q: f64, v: f64) -> bool {
        let (room, speed) = self.room(q, v);
        speed * speed * self.half_inv_acceleration <= room
    }

    /// The distance to the limit the joint moves towards (0 outside), and
    /// its speed.
    #[inline]
    fn room(&self, q: f64, v: f64) -> (f64, f64) {
        let (room, speed) = if v >= 0.0 {
            (self.upper - q, v)
        } else {
            (q - self.lower, -v)
        };
        (if room > 0.0 { room } else { 0.0 }, speed)
    }

    /// `v` limited to the fastest speed a step of `dt` may move at and still
    /// end where the joint can stop ([`JointLimits::can_stop`]): while
    /// `s dt + s^2 / (2 a) <= room` it is unchanged, else the speed is that
    /// equation's root, in the form without cancellation (`room / dt`
    /// without an acceleration limit). NaN stays NaN.
    #[inline]
    fn brake(&self, q: f64, v: f64, dt: f64) -> f64 {
        let (room, speed) = self.room(q, v);
        if speed * (speed * self.half_inv_acceleration + dt) > room {
            let s = 2.0 * room / (dt + (dt * dt + 2.0 * room * self.inv_acceleration).sqrt());
            if v >= 0.0 { s } else { -s }
        } else {
            v
        }
    }
}

/// The name of the frame a `tcp_offset` adds to the controller's chain.
pub const TCP_FRAME: &str = "fdcc_tcp_offset";

/// The fastest target twist [`Controller::set_target_twist`] accepts (m/s):
/// faster is not a tool motion but a mistake (a unit, a scale).
pub const MAX_TARGET_SPEED: f64 = 10.0;
/// The fastest target turn rate it accepts (rad/s).
pub const MAX_TARGET_TURN_RATE: f64 = 10.0;

/// How far (relative) a step's length may differ from the one the step
/// constants were made for before they are made again.
const STEP_LENGTH_TOLERANCE: f64 = 0.02;

/// A 6x6 matrix that is block diagonal with a diagonal linear block, the
/// form of every inertia of step 6 in compliance axes.
#[derive(Clone, Copy, Debug)]
struct BlockDiagonal {
    lin: Vec3,
    ang: Mat3,
}

impl BlockDiagonal {
    #[inline]
    fn times(&self, v: &Vec6) -> Vec6 {
        join(&self.lin.component_mul(&lin(v)), &(self.ang * ang(v)))
    }
}

/// The matrices of step 6 that depend only on the parameters and the step
/// length, computed once instead of every step.
#[derive(Clone, Copy, Debug)]
struct StepConstants {
    /// The dt they were made for; NaN: stale.
    dt: f64,
    /// `I + dt K` in the compliance frame.
    ee_c: BlockDiagonal,
    /// `(k_p + k_d / dt) (I + dt K)`, compliance frame: the implicit inertia.
    implicit_c: BlockDiagonal,
    /// The end effector with the implicit inertia added to its acceleration.
    ee: EndEffector,
    /// Per-axis gains with the FZI error scale applied.
    kp: [f64; 6],
    kd: [f64; 6],
    kd_dt: [f64; 6],
    /// Whether any derivative gain is non-zero (else the D terms vanish).
    has_kd: bool,
}

impl StepConstants {
    fn stale() -> Self {
        let zero = BlockDiagonal {
            lin: Vec3::zeros(),
            ang: Mat3::zeros(),
        };
        Self {
            dt: f64::NAN,
            ee_c: zero,
            implicit_c: zero,
            ee: EndEffector::default(),
            kp: [0.0; 6],
            kd: [0.0; 6],
            kd_dt: [0.0; 6],
            has_kd: false,
        }
    }

    fn new(p: &Params, vm: &VirtualModel, dt: f64) -> Self {
        let kp = p.pd_p.map(|g| g * p.error_scale);
        let kd = p.pd_d.map(|g| g * p.error_scale);
        let kd_dt = kd.map(|g| g / dt);
        let gain = |i: usize| kp[i] + kd_dt[i];
        let d = |i: usize| p.damping[i];
        // The end-effector inertia of eq. 7 plus the damper's implicit share.
        let ee_c = BlockDiagonal {
            lin: Vec3::repeat(p.end_effector_mass) + Vec3::new(d(0), d(1), d(2)) * dt,
            ang: p.inertia_matrix() + Mat3::from_diagonal(&Vec3::new(d(3), d(4), d(5))) * dt,
        };
        // diag(k_p + k_d / dt) ee_c: rows scaled by their gains.
        let implicit_c = BlockDiagonal {
            lin: ee_c
                .lin
                .component_mul(&Vec3::new(gain(0), gain(1), gain(2))),
            ang: Mat3::from_diagonal(&Vec3::new(gain(3), gain(4), gain(5))) * ee_c.ang,
        };
        Self {
            dt,
            ee_c,
            implicit_c,
            ee: vm.end_effector(implicit_c.lin, &implicit_c.ang),
            kp,
            kd,
            kd_dt,
            has_kd: kd.iter().any(|g| *g != 0.0),
        }
    }
}

impl Controller {
    /// A controller on `model` with its compliance point at the origin of
    /// `compliance_link` and its force-torque sensor at `sensor_link` (both
    /// on the chain). The virtual state is set by [`Controller::reset`], or by
    /// the first [`Controller::update`] from the measured joints.
    pub fn new(
        model: &Model,
        compliance_link: &str,
        sensor_link: &str,
        params: &Params,
    ) -> Result<Self> {
        params.validate()?;
        let on_chain = |name: &str, role| {
            model.frame_id(name).ok_or_else(|| Error::LinkNotOnChain {
                name: name.to_owned(),
                role,
            })
        };
        let compliance = on_chain(compliance_link, "compliance link")?;
        // A tool offset is a frame of its own on the compliance link's body.
        let with_tcp;
        let (model, compliance) = if params.tcp_offset == Transform::identity() {
            (model, compliance)
        } else {
            with_tcp = model.with_frame(TCP_FRAME, compliance_link, &params.tcp_offset)?;
            let id = with_tcp
                .frame_id(TCP_FRAME)
                .ok_or(Error::Numerical("tcp frame"))?;
            (&with_tcp, id)
        };
        // Looked up in the chain the controller keeps (with the tool frame).
        on_chain(sensor_link, "sensor link")?;
        let sensor = model
            .frame_id(sensor_link)
            .ok_or(Error::Numerical("sensor frame"))?;
        let vm = VirtualModel::new(model, compliance, params)?;
        let n = model.dof();
        let mut c = Self {
            model: model.clone(),
            ws: Workspace::new(n),
            vm,
            params: *params,
            sensor,
            q: vec![0.0; n],
            qd: vec![0.0; n],
            q_backup: vec![0.0; n],
            qd_backup: vec![0.0; n],
            band_span: f64::NAN,
            measured_offset: vec![0.0; n],
            q_kinematics: vec![0.0; n],
            kinematics_at_measured: false,
            tau: vec![0.0; n],
            limits: model
                .joints()
                .iter()
                .map(|j| JointLimits::new(j, params))
                .collect(),
            target: Transform::identity(),
            target_wrench: Vec6::zeros(),
            target_twist: Vec6::zeros(),
            twist_in_target: false,
            twist_left: 0.0,
            sensor_raw: Vec6::zeros(),
            bias: Vec6::zeros(),
            kinematics_fresh: false,
            explicit_prev: None,
            explicit_rate: Vec6::zeros(),
            acc_prev: Vec6::zeros(),
            initialized: false,
            last_step: StepRecord::default(),
            consts: StepConstants::stale(),
            params_changed: false,
            posture: vec![0.0; n],
            posture_is_set: false,
            null_space: NullSpace::new(n),
            posture_error: vec![0.0; n],
            cartesian: CartesianLimits::new(params),
            v_next: vec![0.0; n],
            v_braked: vec![0.0; n],
            qdd_solved: vec![0.0; n],
            qdd_total: vec![0.0; n],
            wall_units: vec![0.0; 3 * n],
        };
        c.refresh_kinematics();
        Ok(c)
    }

    /// The chain this controller runs on.
    pub fn model(&self) -> &Model {
        &self.model
    }

    /// The current parameters.
    pub fn params(&self) -> &Params {
        &self.params
    }

    /// The virtual model (for inspection and oracle tests).
    pub fn virtual_model(&self) -> &VirtualModel {
        &self.vm
    }

    /// Sets the virtual state to `q` at rest, the target pose to the pose
    /// there and the target wrench to zero, so the arm holds still. Keeps the
    /// sensor bias. A joint further outside its position limits than
    /// `joint_limit_tolerance` is rejected ([`Error::JointOutOfLimits`]);
    /// one within it starts where it is and is never commanded further out.
    /// Real-time safe.
    pub fn reset(&mut self, q: &[f64]) -> Result<()> {
        check_input("q", q, self.model.dof())?;
        self.model
            .check_positions("reset positions", q, self.params.joint_limit_tolerance)?;
        self.hold_at(q);
        Ok(())
    }

    /// `reset` of checked joint positions.
    fn hold_at(&mut self, q: &[f64]) {
        self.sync_to(q);
        if !self.posture_is_set {
            self.posture.copy_from_slice(q);
        }
        self.target = self.pose();
        self.target_wrench = Vec6::zeros();
        self.twist_left = 0.0;
        self.initialized = true;
    }

    /// Sets the virtual joint positions and velocities directly (e.g. to warm
    /// start), keeping the targets. The state must be one the joint limits
    /// allow: positions within `joint_limit_tolerance` of the position limits
    /// ([`Error::JointOutOfLimits`]), velocities within the velocity limits,
    /// none further outwards outside the limits or too fast to stop at a
    /// limit within the acceleration limit ([`Error::JointVelocity`]). The
    /// commands of the following updates move from this state within the
    /// limits. Real-time safe.
    pub fn set_virtual_state(&mut self, q: &[f64], qd: &[f64]) -> Result<()> {
        let n = self.model.dof();
        check_input("q", q, n)?;
        check_input("qd", qd, n)?;
        self.model.check_positions(
            "virtual joint positions",
            q,
            self.params.joint_limit_tolerance,
        )?;
        for (i, (lim, (&x, &v))) in self.limits.iter().zip(q.iter().zip(qd)).enumerate() {
            let reason = if v.abs() > lim.velocity {
                "above its velocity limit"
            } else if lim.can_stop(x, v) {
                continue;
            } else if (v > 0.0 && x >= lim.upper) || (v < 0.0 && x <= lim.lower) {
                "moving further out of its position limits"
            } else {
                "too fast to stop at its position limit within its acceleration limit"
            };
            let joint = &self.model.joints()[i];
            return Err(Error::JointVelocity(VelocityFault {
                what: "virtual joint velocities",
                joint: i,
                name: JointName::new(&joint.name),
                value: v,
                limit: lim.velocity,
                reason,
                kind: joint.kind,
            }));
        }
        self.sync_to(q);
        self.qd.copy_from_slice(qd);
        self.initialized = true;
        self.refresh_kinematics();
        Ok(())
    }

    /// Replaces the parameters. Only dynamics change; the virtual state is
    /// kept, so the command does not jump. Lowered joint limits hold from
    /// the next update on: a velocity limit below a joint's speed cuts it at
    /// once (harder than the acceleration limit, if need be), and an
    /// acceleration limit too low to stop before a position limit brakes as
    /// hard as it takes to stop there. Invalid parameters are rejected and
    /// the old ones kept. Real-time safe.
    pub fn set_params(&mut self, params: &Params) -> Result<()> {
        params.validate()?;
        // Equal to rounding (a quaternion round trip through the C ABI
        // leaves the last bits), else a change.
        let (a, b) = (&params.tcp_offset, &self.params.tcp_offset);
        if (a.pos - b.pos).amax() > 1e-12 || (a.rot - b.rot).amax() > 1e-12 {
            return Err(Error::InvalidParameter {
                field: "tcp_offset",
                index: None,
                reason: "is fixed when the controller is made (make a new one)",
            });
        }
        let params = &Params {
            tcp_offset: self.params.tcp_offset,
            ..*params
        };
        self.params = *params;
        self.vm.set_params(params);
        // In place: set_params is real-time safe.
        for (lim, joint) in self.limits.iter_mut().zip(self.model.joints()) {
            *lim = JointLimits::new(joint, params);
        }
        self.band_span = f64::NAN;
        self.params_changed = true;
        self.cartesian = CartesianLimits::new(params);
        Ok(())
    }

    /// Sets the rest posture of the null-space spring (`nullspace_stiffness`)
    /// to `q_rest`, kept through resets and re-syncs; `None` returns to the
    /// default, the posture of the last reset or re-sync (from now on: the
    /// current virtual posture, so nothing moves). The posture must be
    /// within the joints' position limits. Real-time safe.
    pub fn set_posture(&mut self, q_rest: Option<&[f64]>) -> Result<()> {
        match q_rest {
            Some(q) => {
                check_input("posture", q, self.model.dof())?;
                self.model.check_positions("posture", q, 0.0)?;
                self.posture.copy_from_slice(q);
                self.posture_is_set = true;
            }
            None => {
                self.posture.copy_from_slice(&self.q);
                self.posture_is_set = false;
            }
        }
        Ok(())
    }

    /// The rest posture of the null-space spring.
    pub fn posture(&self) -> &[f64] {
        &self.posture
    }

    /// Sets the target pose `x_d` of the compliance frame in the base frame.
    /// Real-time safe.
    pub fn set_target_pose(&mut self, pose: &Transform) -> Result<()> {
        check_finite("target position", pose.pos.as_slice())?;
        check_finite("target orientation", pose.rot.as_slice())?;
        let r = &pose.rot;
        let orthonormal =
            (r.transpose() * r - Mat3::identity()).norm() < 1e-6 && r.determinant() > 0.0;
        if !orthonormal {
            return Err(Error::NonFinite {
                what: "target orientation (not a rotation)",
            });
        }
        self.target = *pose;
        Ok(())
    }

    /// Moves the target pose at `twist` `[vx vy vz wx wy wz]` (m/s, rad/s;
    /// the linear velocity of the target's origin), in the base frame's axes
    /// or, with `in_compliance_frame`, in the target's own (the compliance
    /// frame's target: a tool-frame jog). The target moves in the internal
    /// steps, for at most `twist_timeout` of the updates' time after this
    /// call (a dead-man: a teleoperation stream that stops stops the
    /// target); call it again to keep going, with zeros to stop at once.
    /// NaN, infinity and speeds above [`MAX_TARGET_SPEED`] or
    /// [`MAX_TARGET_TURN_RATE`] are rejected. A reset or re-sync stops it.
    /// Real-time safe.
    pub fn set_target_twist(&mut self, twist: &[f64; 6], in_compliance_frame: bool) -> Result<()> {
        check_finite("target twist", twist)?;
        let t = Vec6::from(*twist);
        if lin(&t).norm() > MAX_TARGET_SPEED {
            return Err(Error::InvalidParameter {
                field: "target twist",
                index: Some(0),
                reason: "linear speed above 10 m/s",
            });
        }
        if ang(&t).norm() > MAX_TARGET_TURN_RATE {
            return Err(Error::InvalidParameter {
                field: "target twist",
                index: Some(3),
                reason: "angular speed above 10 rad/s",
            });
        }
        self.target_twist = t;
        self.twist_in_target = in_compliance_frame;
        self.twist_left = self.params.twist_timeout;
        Ok(())
    }

    /// The current target pose.
    pub fn target_pose(&self) -> &Transform {
        &self.target
    }

    /// Sets the target wrench `F_d` `[f; m]` (N, N m), in the compliance frame
    /// with `hand_frame_control` (default) or else in the base frame. It is the
    /// wrench the controller makes the end effector exert on the environment.
    /// Real-time safe.
    pub fn set_target_wrench(&mut self, wrench: &[f64; 6]) -> Result<()> {
        check_finite("target wrench", wrench)?;
        self.target_wrench = Vec6::from(*wrench);
        Ok(())
    }

    /// Stores the current sensor reading (tool weight removed) as the bias
    /// to subtract from now on. Real-time safe.
    pub fn tare(&mut self) {
        let sensor_in_c = self.vm.frame_in_compliance(&self.ws, self.sensor);
        let sensor_rot = self.pose().rot * sensor_in_c.rot;
        self.bias = self.sensor_raw
            - self.tool_weight(&(sensor_rot.transpose() * Vec3::from(self.params.gravity)));
    }

    /// Whether there is a command: after a `reset`, a `set_virtual_state`
    /// or an accepted `update`. Before, [`Controller::q_command`] is a
    /// vector of zeros that must not be sent to a robot.
    pub fn has_command(&self) -> bool {
        self.initialized
    }

    /// Joint position command (the virtual `q`), rad or m.
    pub fn q_command(&self) -> &[f64] {
        &self.q
    }

    /// Joint velocity command (the virtual `qd`), rad/s or m/s.
    pub fn qd_command(&self) -> &[f64] {
        &self.qd
    }

    /// The state after the last update (computed on demand: the step keeps
    /// its wrenches in compliance axes).
    pub fn state(&self) -> ControllerState {
        let w = &self.last_step;
        let k = &self.consts;
        let r = &w.to_compliance.transpose();
        let pose = self.pose();
        // The implicit wrenches of step 6 from the acceleration the step
        // produced: (I + dt K) xdd, and the end-effector inertia's share.
        let implicit = k.ee_c.times(&w.acceleration);
        let inertia = -join(
            &(lin(&w.acceleration) * k.ee.mass),
            &(k.ee.rot_inertia * ang(&w.acceleration)),
        );
        let explicit = w.sensor + w.target + w.spring + w.damper_explicit;
        ControllerState {
            twist: rotate6(&pose.rot, &self.vm.compliance_twist(&self.ws)),
            pose,
            acceleration: rotate6(r, &w.acceleration),
            net_wrench: rotate6(r, &(explicit - implicit)),
            spring_wrench: rotate6(r, &w.spring),
            damper_wrench: rotate6(r, &(w.damper_explicit - implicit - inertia)),
            inertia_wrench: rotate6(r, &inertia),
            sensor_wrench: rotate6(r, &w.sensor),
            target_wrench: rotate6(r, &w.target),
            control_wrench: rotate6(r, &(w.control - k.implicit_c.times(&w.spatial))),
        }
    }

    /// One control cycle: takes the measured joint positions (length n), the
    /// sensor wrench `[f; m]` in the sensor frame (N, N m; the wrench the
    /// environment exerts on the end effector) and the time since the last
    /// update, and advances the virtual model by the period in internal
    /// steps of about `1 / internal_rate` (DESIGN 4.3). On error nothing
    /// changes and the last command holds.
    ///
    /// The command never jumps: between two accepted updates each joint's
    /// position command moves at most its velocity limit times the period,
    /// its velocity command changes at most by its acceleration limit times
    /// the period, and no command moves further outside a position limit
    /// than it already was. The one exception is a re-sync (a measured joint
    /// further than `resync_tolerance` from the virtual one): that update's
    /// command is the measured position itself, at rest.
    ///
    /// A measured joint further outside its position limits than
    /// `joint_limit_tolerance` cannot be true and is rejected
    /// ([`Error::JointOutOfLimits`] names it).
    pub fn update(
        &mut self,
        q_measured: &[f64],
        sensor_wrench: &[f64; 6],
        period: f64,
    ) -> Result<()> {
        let n = self.model.dof();
        check_input("measured joint positions", q_measured, n)?;
        let plausible = self
            .limits
            .iter()
            .zip(q_measured)
            .fold(true, |ok, (lim, &m)| ok & lim.accepts(m));
        if !plausible {
            // The same check, to name the joint.
            self.model.check_positions(
                "measured joint positions",
                q_measured,
                self.params.joint_limit_tolerance,
            )?;
        }
        check_finite("sensor wrench", sensor_wrench)?;
        if !period.is_finite() || period <= 0.0 {
            return Err(Error::InvalidPeriod {
                period,
                reason: "must be finite and > 0",
            });
        }
        if period > self.params.max_period {
            return Err(Error::InvalidPeriod {
                period,
                reason: "longer than max_period",
            });
        }
        if !self.initialized {
            self.hold_at(q_measured);
        }
        self.sensor_raw = Vec6::from(*sensor_wrench);
        if self.params.invert_sensor_wrench {
            self.sensor_raw = -self.sensor_raw;
        }
        let (steps, dt) = self.steps_for(period);
        let (drifted, near_limits) = self.survey(q_measured, period + dt);
        if drifted {
            // The robot is not where the model is (a protective stop, a
            // manual jog): restart from it, holding still, as `reset` does.
            // This update's command is where the robot already is, so it
            // cannot make it jump; the next one moves on from there.
            self.hold_at(q_measured);
            return Ok(());
        }

        self.q_backup.copy_from_slice(&self.q);
        self.qd_backup.copy_from_slice(&self.qd);
        if self.params.sync_to_measured {
            // The model is where the arm is: its kinematics, the spring, the
            // damper and the sensor's transform are those of the measured
            // joints, offset along with the command through the steps. The
            // command itself moves on from the last one by the model's
            // motion, within the limits of step 8: a robot that lags does
            // not pull it back (which restarting the command from the
            // measured joints did, a jump by the lag), and one that does
            // not follow at all is re-synced by `resync_tolerance`.
            for ((o, m), q) in self.measured_offset.iter_mut().zip(q_measured).zip(&self.q) {
                *o = m - q;
            }
            self.kinematics_at_measured = true;
            self.kinematics_fresh = false;
        }
        for _ in 0..steps {
            // The posture spring and the Cartesian limits in a step of their
            // own: the plain one pays not one branch for them.
            if self.cartesian.any || self.twist_left > 0.0 {
                self.step::<true>(dt, near_limits);
            } else {
                self.step::<false>(dt, near_limits);
            }
        }
        self.kinematics_at_measured = false;
        // The positions are enough: step 8 makes q non-finite whenever qd
        // is (q + v dt): its limits compare, and let NaN through.
        if !all_finite(&self.q) {
            self.q.copy_from_slice(&self.q_backup);
            self.qd.copy_from_slice(&self.qd_backup);
            self.clear_filters();
            self.refresh_kinematics();
            return Err(Error::Numerical("the virtual model's forward dynamics"));
        }
        self.refresh_kinematics();
        Ok(())
    }

    /// Number and length of the internal steps for one period: the whole
    /// number of steps nearest to `period * internal_rate` (at least one),
    /// all of the same length, so the virtual model's time is the caller's.
    /// (Carrying a remainder instead made one update in a few take a step
    /// more than its period holds, which at a velocity limit moves the
    /// command further than the limit allows.)
    fn steps_for(&self, period: f64) -> (u32, f64) {
        if self.params.solver_iterations > 0 {
            let k = self.params.solver_iterations;
            return (k, period / f64::from(k));
        }
        // As i64, which SSE2 converts in one instruction; rounding half up
        // by truncation, as the value is >= 0. At most max_period *
        // internal_rate + 1 <= 100001 steps (bounds of Params::validate):
        // far inside u32.
        let count = ((period * self.params.internal_rate + 0.5) as i64).max(1);
        (count as u32, period / count as f64)
    }

    /// One pass over the joints before the steps: whether a measured joint
    /// is further than `resync_tolerance` from the virtual one (a re-sync),
    /// and whether a joint is outside its position limits or could come
    /// within braking distance of one in `span` (the period and a step),
    /// moving at most at its velocity limit: only then does step 8 need its
    /// braking curve. (From further away the joint ends the update still
    /// further from the limit than it needs to stop from its velocity limit,
    /// so the curve holds without being checked.)
    fn survey(&mut self, q_measured: &[f64], span: f64) -> (bool, bool) {
        // Bands made for a longer span are wider, so still right: they are
        // made again only when the span outgrows them or shrinks to half,
        // with a tenth to spare for a jittering period. (NaN: not yet.)
        if !(span <= self.band_span && 2.0 * span >= self.band_span) {
            let wide = 1.1 * span;
            for lim in &mut self.limits {
                lim.set_band(wide);
            }
            self.band_span = wide;
        }
        let tolerance = self.params.resync_tolerance;
        let (mut drifted, mut near) = (false, false);
        for ((lim, &q), &m) in self.limits.iter().zip(&self.q).zip(q_measured) {
            drifted |= (q - m).abs() > tolerance;
            near |= (q <= lim.near_lower) | (q >= lim.near_upper);
        }
        (drifted, near)
    }

    /// Virtual state to `q` at rest, filters cleared.
    fn sync_to(&mut self, q: &[f64]) {
        self.q.copy_from_slice(q);
        self.qd.fill(0.0);
        self.clear_filters();
        self.refresh_kinematics();
    }

    fn clear_filters(&mut self) {
        self.explicit_prev = None;
        self.explicit_rate = Vec6::zeros();
        self.acc_prev = Vec6::zeros();
    }

    /// The weight of the tool as the sensor sees it, for gravity in sensor axes.
    fn tool_weight(&self, gravity_in_sensor: &Vec3) -> Vec6 {
        let p = &self.params;
        let g = gravity_in_sensor * p.tool_mass;
        join(&g, &Vec3::from(p.tool_com).cross(&g))
    }

    /// Pose of the compliance frame in the base frame at the virtual state.
    fn pose(&self) -> Transform {
        self.vm.compliance_pose(&self.ws)
    }

    /// The kinematics of the virtual state.
    fn refresh_kinematics(&mut self) {
        if self.kinematics_at_measured {
            for ((k, q), o) in self
                .q_kinematics
                .iter_mut()
                .zip(&self.q)
                .zip(&self.measured_offset)
            {
                *k = q + o;
            }
            self.vm
                .kinematics(&mut self.ws, &self.q_kinematics, &self.qd);
        } else {
            self.vm.kinematics(&mut self.ws, &self.q, &self.qd);
        }
        self.kinematics_fresh = true;
    }

    /// One internal step of length `dt` (DESIGN 4.3, steps 1-8).
    ///
    /// The diagonal gains act along the compliance frame's axes, so the
    /// wrenches are formed there (suffix `_c`) and rotated into the base
    /// frame once for the state.
    fn step<const EXTRAS: bool>(&mut self, dt: f64, near_limits: bool) {
        // 1. Pose and twist of the compliance frame from the virtual state
        // (the ones the last update ended with, if q and qd did not change).
        if !self.kinematics_fresh {
            self.refresh_kinematics();
        }
        // A host's period jitters, and with it the step length; the
        // constants (about 600 instructions to make) are kept while the step
        // stays within 2 % of the one they were made for: they carry dt only
        // in the damper's implicit share and the D term, where that is a
        // 2 % change of a small term. Written so that NaN (stale) rebuilds.
        let same_dt = (dt - self.consts.dt).abs() <= STEP_LENGTH_TOLERANCE * self.consts.dt;
        if self.params_changed || !same_dt {
            self.consts = StepConstants::new(&self.params, &self.vm, dt);
            self.params_changed = false;
        }
        if EXTRAS && self.twist_left > 0.0 {
            self.advance_target(dt);
        }
        let (p, k) = (&self.params, &self.consts);
        let sensor = self.vm.frame_in_compliance(&self.ws, self.sensor);
        let twist_c = self.vm.compliance_twist(&self.ws);
        // The base in the compliance frame: `rt` is R^T for the compliance
        // frame's orientation R in the base frame.
        let base = *self.ws.base_in_reference();
        let rt = base.rot;

        // 2. Impedance: spring (eq. 2) and the explicit part of the damper
        // (eq. 3). The pose error in compliance axes: R^T (p_d - p) is the
        // target's position in the compliance frame, and R^T log(R_d R^T) =
        // log(R^T R_d).
        let error_c = join(
            &(rt * self.target.pos + base.pos),
            &log_rotation(&(rt * self.target.rot)),
        );
        let mut spring_c = scaled(&p.stiffness, &error_c);
        if EXTRAS && self.cartesian.spring_capped {
            spring_c = cap_wrench(spring_c, &p.max_spring_wrench);
        }
        let damper_explicit_c = -scaled(&p.damping, &twist_c);

        // 3. Admittance: sensor wrench without bias and tool weight, moved to
        // the compliance point (force rotated, moment shifted).
        let mut s = self.sensor_raw - self.bias;
        if p.tool_mass != 0.0 {
            let g = sensor.rot.transpose() * (rt * Vec3::from(p.gravity));
            s -= self.tool_weight(&g);
        }
        let f_s = sensor.rot * lin(&s);
        let sensor_c = join(&f_s, &(sensor.rot * ang(&s) + sensor.pos.cross(&f_s)));

        // 4. Force control: the target wrench in compliance axes.
        let target_c = if p.hand_frame_control {
            self.target_wrench
        } else {
            rotate6(&rt, &self.target_wrench)
        };

        // 5. Exact force control (eqs. 9-12): drop the spring's part along F_d
        // (a projection, so the same in any axes).
        if p.exact_force_control {
            let f = remove_parallel(&lin(&spring_c), &lin(&target_c));
            let m = remove_parallel(&ang(&spring_c), &ang(&target_c));
            spring_c = join(&f, &m);
        }
        let explicit_c = sensor_c + target_c + spring_c + damper_explicit_c;

        // 6. PD on the net wrench (eq. 13), per axis of the compliance frame:
        // F_c = k_p F_net + k_d dF_net/dt with F_net = E - M xdd, where E is
        // everything above and M = I + dt K collects F_in (eq. 4) and the
        // implicit share of the damper. The xdd-dependent part is solved
        // together with the dynamics (DESIGN 4.3): with a backward difference
        // for its derivative, it is the inertia (k_p + k_d / dt) M added to
        // the end effector, plus (k_d / dt) M xdd_prev as a known wrench.
        // The derivative of E (base axes) is low-pass filtered (sensor noise
        // lives there).
        let mut control_c = scaled(&k.kp, &explicit_c);
        if k.has_kd {
            let previous_c = k.ee_c.times(&rotate6(&rt, &self.acc_prev));
            control_c +=
                scaled(&k.kd, &rotate6(&rt, &self.explicit_rate)) + scaled(&k.kd_dt, &previous_c);
        }
        // Classical acceleration = spatial acceleration + [w x v; 0]: that
        // velocity term is known now and goes in as a wrench.
        let coriolis_c = ang(&twist_c).cross(&lin(&twist_c));
        control_c -= join(&k.implicit_c.lin.component_mul(&coriolis_c), &Vec3::zeros());

        // 7. Forward dynamics of the virtual model (eq. 16), with the joint
        // damping of Section III-B: tau = -d (qd + dt qdd), implicit, so that
        // internal motions of the nearly massless links (the null space of a
        // redundant chain, or of any chain at a singularity) die out without
        // the explicit form's step limit dt < 2 I / d.
        // With the posture spring the joint damping of the null-space
        // velocity is left to it (projected there, it does not push the
        // tool): here only the rest of the velocity is damped.
        let posture = EXTRAS
            && p.nullspace_stiffness > 0.0
            && self.q.len() > 6
            && self.null_space.prepare(&self.ws) > 0;
        if posture {
            let null = self.null_space.null_velocity(&self.qd);
            for ((t, v), vn) in self.tau.iter_mut().zip(&self.qd).zip(null) {
                *t = -p.nullspace_damping * (v - vn);
            }
        } else {
            for (t, v) in self.tau.iter_mut().zip(&self.qd) {
                *t = -p.nullspace_damping * v;
            }
        }
        let armature = p.nullspace_damping * dt;
        let a_c = self
            .vm
            .solve(&mut self.ws, &k.ee, &self.tau, armature, &control_c);
        if EXTRAS && self.cartesian.workspace.is_some() {
            self.qdd_solved.copy_from_slice(&self.ws.qdd);
        }
        // The posture spring, in the null space of the compliance frame's
        // Jacobian: it adds nothing to a_c.
        if posture {
            let q = if self.kinematics_at_measured {
                &self.q_kinematics
            } else {
                &self.q
            };
            for (((e, q), rest), lim) in self
                .posture_error
                .iter_mut()
                .zip(q)
                .zip(&self.posture)
                .zip(&self.limits)
            {
                *e = lim.posture_error(*q, *rest);
            }
            if let Some(posture) = self.null_space.posture_acceleration(
                &self.ws,
                self.vm.links(),
                p.nullspace_stiffness,
                p.nullspace_damping,
                armature,
                dt,
                &self.posture_error,
                &self.qd,
            ) {
                // Scaled down where it would take a joint past its velocity
                // or acceleration limit: step 8 would cut that joint alone,
                // which moves the tool; a scaled null-space motion does not.
                let mut share = 1.0_f64;
                let joints = self.limits.iter().zip(&self.qd);
                for ((lim, qd), (qdd, extra)) in joints.zip(self.ws.qdd.iter().zip(posture)) {
                    share = share
                        .min(room_for(qd + qdd * dt, extra * dt, lim.velocity))
                        .min(room_for(*qdd, *extra, lim.acceleration));
                }
                for (qdd, extra) in self.ws.qdd.iter_mut().zip(posture) {
                    *qdd += share * extra;
                }
            }
        }

        let a_c = if EXTRAS && self.cartesian.workspace.is_some() {
            // A copy: the contact solves need `self` mutably.
            let ee = self.consts.ee;
            a_c + self.hold_in_workspace(&ee, armature, &control_c, &a_c, dt)
        } else {
            a_c
        };
        let (p, k) = (&self.params, &self.consts);

        // The classical acceleration of the compliance frame this step
        // produced: its spatial acceleration plus [w x v; 0].
        let acc_c = a_c + join(&coriolis_c, &Vec3::zeros());

        // Filtered derivative of E and this step's acceleration (base axes),
        // for the D term of the next step; without D gains they rest.
        if k.has_kd {
            let r = rt.transpose();
            let explicit = rotate6(&r, &explicit_c);
            if let Some(prev) = self.explicit_prev {
                let alpha = dt / (p.pd_d_filter_time + dt);
                self.explicit_rate += alpha * ((explicit - prev) / dt - self.explicit_rate);
            }
            self.explicit_prev = Some(explicit);
            self.acc_prev = rotate6(&r, &acc_c);
        } else {
            self.explicit_prev = None;
            self.explicit_rate = Vec6::zeros();
        }

        self.last_step = StepRecord {
            to_compliance: rt,
            acceleration: acc_c,
            spatial: a_c,
            spring: spring_c,
            damper_explicit: damper_explicit_c,
            sensor: sensor_c,
            target: target_c,
            control: control_c,
        };

        // 8. Semi-implicit Euler with the joint limits on the virtual state:
        // acceleration, velocity, and the position limits as a braking curve
        // (a joint slows down in time to reach its limit at rest; see
        // `JointLimits::can_stop`).
        if EXTRAS && self.cartesian.active() {
            self.integrate_within_cartesian_limits(dt, near_limits);
            return;
        }
        let joints = self.limits.iter().zip(&self.ws.qdd);
        let state = self.q.iter_mut().zip(&mut self.qd);
        if !near_limits {
            // No joint can come near its braking curve in this update.
            for ((lim, qdd), (q, qd)) in joints.zip(state) {
                let qdd = within(*qdd, lim.acceleration);
                let v = within(*qd + qdd * dt, lim.velocity);
                *q += v * dt;
                *qd = v;
            }
            self.kinematics_fresh = false;
            return;
        }
        for ((lim, qdd), (q, qd)) in joints.zip(state) {
            let qdd = within(*qdd, lim.acceleration);
            let v = lim.brake(*q, within(*qd + qdd * dt, lim.velocity), dt);
            // Rounding aside the curve keeps x inside; outside the limits it
            // never goes further out than q already is.
            let lower = if *q < lim.lower { *q } else { lim.lower };
            let upper = if *q > lim.upper { *q } else { lim.upper };
            *q = between(*q + v * dt, lower, upper);
            *qd = v;
        }
        self.kinematics_fresh = false;
    }
}

impl Controller {
    /// Moves the target by the target twist over `dt` of a step, or over
    /// what is left of the dead-man's time.
    fn advance_target(&mut self, dt: f64) {
        let t = dt.min(self.twist_left);
        self.twist_left -= t;
        let (mut v, mut w) = (lin(&self.target_twist), ang(&self.target_twist));
        if self.twist_in_target {
            v = self.target.rot * v;
            w = self.target.rot * w;
        }
        self.target.pos += v * t;
        let angle = w.norm() * t;
        if angle > 0.0 {
            self.target.rot = axis_angle(&(w / w.norm()), angle) * self.target.rot;
        }
    }

    /// The workspace box's walls as contacts of the virtual end effector
    /// (step 7): where the step would take the compliance frame's origin
    /// through a wall, a force along the wall's normal on the end effector,
    /// the one that makes its velocity along the normal just reach the wall,
    /// found from the model's response to a unit force there (one more
    /// forward dynamics per wall). A contact force acts through the
    /// model's own dynamics, so the end effector slides along the wall as
    /// the other forces on it say (a pure velocity correction would let the
    /// force into the wall leak sideways through the links' inertia).
    /// Adds the contact's joint accelerations to `ws.qdd` and returns its
    /// acceleration of the compliance frame (spatial, compliance axes).
    fn hold_in_workspace(
        &mut self,
        ee: &EndEffector,
        armature: f64,
        control_c: &Vec6,
        a_c: &Vec6,
        dt: f64,
    ) -> Vec6 {
        for ((v, qd), qdd) in self.v_next.iter_mut().zip(&self.qd).zip(&self.ws.qdd) {
            *v = qd + qdd * dt;
        }
        let pose = self.pose();
        let stop_time = self
            .limits
            .iter()
            .zip(&self.v_next)
            .fold(0.0, |t: f64, (lim, v)| {
                t.max(v.abs() * lim.inv_acceleration)
            });
        let change = self
            .cartesian
            .wall_change(&self.ws, &pose, &self.v_next, dt, stop_time);
        let walls: [usize; 3] = [0, 1, 2];
        let mut active = [false; 3];
        for k in walls {
            active[k] = change[k] != 0.0;
        }
        if !active.iter().any(|a| *a) {
            return Vec6::zeros();
        }
        // The step's accelerations so far (with the posture spring's).
        self.qdd_total.copy_from_slice(&self.ws.qdd);
        let n = self.q.len();
        // Per wall: the joint accelerations and the compliance frame's
        // acceleration a unit force along its base axis adds, and the base
        // velocity change of the frame's origin it makes in one step.
        let mut unit_a = [Vec6::zeros(); 3];
        let mut response = [[0.0; 3]; 3];
        for k in walls.into_iter().filter(|k| active[*k]) {
            let dir = pose.rot.transpose() * Vec3::ith(k, 1.0);
            let wrench = control_c + join(&dir, &Vec3::zeros());
            let a = self
                .vm
                .solve(&mut self.ws, ee, &self.tau, armature, &wrench);
            unit_a[k] = a - a_c;
            let unit = &mut self.wall_units[k * n..(k + 1) * n];
            for ((u, q), q0) in unit.iter_mut().zip(&self.ws.qdd).zip(&self.qdd_solved) {
                *u = q - q0;
            }
            let dv = pose.rot * lin(&unit_a[k]) * dt;
            for (r, row) in response.iter_mut().enumerate() {
                row[k] = dv[r];
            }
        }
        // The forces, pushing only (a wall cannot pull): solved for the
        // walls together, a wall whose force would pull is let go and the
        // rest solved again.
        let mut force = [0.0; 3];
        for _ in 0..3 {
            force = solve_contacts(&response, &change, &active);
            let mut pulling = false;
            for k in walls {
                if active[k] && force[k] * change[k] < 0.0 {
                    active[k] = false;
                    pulling = true;
                }
            }
            if !pulling {
                break;
            }
        }
        self.ws.qdd.copy_from_slice(&self.qdd_total);
        let mut extra = Vec6::zeros();
        for k in walls.into_iter().filter(|k| active[*k]) {
            let unit = &self.wall_units[k * n..(k + 1) * n];
            for (q, u) in self.ws.qdd.iter_mut().zip(unit) {
                *q += force[k] * u;
            }
            extra += unit_a[k] * force[k];
        }
        extra
    }

    /// Step 8 with the Cartesian limits: the joint limits as without them
    /// (after the workspace's walls acted in the dynamics, step 7: the
    /// no-jump rule wins, so with finite acceleration limits the compliance
    /// frame stops at a wall as fast as they allow), then the speed limit,
    /// then the positions. The speed
    /// limit moves the velocities from the joint limits' towards the most
    /// braked ones they allow, so it keeps them (and the box: both ends of
    /// that segment move the frame no further out of it).
    fn integrate_within_cartesian_limits(&mut self, dt: f64, near_limits: bool) {
        for ((v, qd), qdd) in self.v_next.iter_mut().zip(&self.qd).zip(&self.ws.qdd) {
            *v = qd + qdd * dt;
        }
        let joints = self.limits.iter().zip(self.q.iter().zip(&self.qd));
        for ((lim, (q, qd)), v) in joints.zip(&mut self.v_next) {
            let a = within((*v - qd) / dt, lim.acceleration);
            let x = within(qd + a * dt, lim.velocity);
            *v = if near_limits { lim.brake(*q, x, dt) } else { x };
        }
        // The speed limit: from the velocities above (twist `from`) towards
        // the slowest ones the joints allow in this step (`braked`: the
        // velocity nearest zero within the acceleration limit, then the
        // velocity limit and the braking curve), as far as it takes. With no
        // acceleration limit `braked` is zero and this scales the joint
        // velocities, so the path keeps its direction.
        let from = self.ws.reference_twist_of(&self.v_next);
        let mut t = 0.0;
        if self.cartesian.too_fast(&from) {
            let joints = self.limits.iter().zip(self.q.iter().zip(&self.qd));
            for ((lim, (q, qd)), b) in joints.zip(&mut self.v_braked) {
                let reach = lim.acceleration * dt;
                let x = within(between(0.0, qd - reach, qd + reach), lim.velocity);
                *b = if near_limits { lim.brake(*q, x, dt) } else { x };
            }
            let to = self.ws.reference_twist_of(&self.v_braked);
            t = self.cartesian.speed_fraction(&from, &to);
        }
        let joints = self.limits.iter().zip(self.q.iter_mut().zip(&mut self.qd));
        for ((lim, (q, qd)), (v, b)) in joints.zip(self.v_next.iter().zip(&self.v_braked)) {
            let v = if t > 0.0 { v + t * (b - v) } else { *v };
            if near_limits {
                let lower = if *q < lim.lower { *q } else { lim.lower };
                let upper = if *q > lim.upper { *q } else { lim.upper };
                *q = between(*q + v * dt, lower, upper);
            } else {
                *q += v * dt;
            }
            *qd = v;
        }
        self.kinematics_fresh = false;
    }
}

/// The contact forces `f` on the `active` walls with `response f = change`
/// there (Gaussian elimination with partial pivoting on at most 3 x 3);
/// 0 on the others, and where the walls' responses are degenerate.
// An elimination reads as indices.
#[allow(clippy::needless_range_loop)]
fn solve_contacts(response: &[[f64; 3]; 3], change: &Vec3, active: &[bool; 3]) -> [f64; 3] {
    let mut map = [0usize; 3];
    let mut m = 0;
    for k in 0..3 {
        if active[k] {
            map[m] = k;
            m += 1;
        }
    }
    let mut a = [[0.0; 4]; 3];
    for i in 0..m {
        for j in 0..m {
            a[i][j] = response[map[i]][map[j]];
        }
        a[i][3] = change[map[i]];
    }
    for col in 0..m {
        let pivot = (col..m)
            .max_by(|x, y| a[*x][col].abs().total_cmp(&a[*y][col].abs()))
            .unwrap_or(col);
        a.swap(col, pivot);
        if a[col][col] == 0.0 || a[col][col].is_nan() {
            return [0.0; 3];
        }
        for r in 0..m {
            if r != col {
                let f = a[r][col] / a[col][col];
                for c in col..4 {
                    a[r][c] -= f * a[col][c];
                }
            }
        }
    }
    let mut force = [0.0; 3];
    for i in 0..m {
        force[map[i]] = a[i][3] / a[i][i];
    }
    force
}

/// The largest share `s` in [0, 1] of `extra` with `|base + s extra| <=
/// limit` (0 if `base` alone is beyond it).
#[inline]
fn room_for(base: f64, extra: f64, limit: f64) -> f64 {
    let room = if extra > 0.0 {
        (limit - base) / extra
    } else if extra < 0.0 {
        (limit + base) / -extra
    } else {
        1.0
    };
    between(room, 0.0, 1.0)
}

/// A spring wrench with its force and torque each no larger than
/// `limits` (0 or `inf`: no limit), directions kept.
#[inline]
fn cap_wrench(w: Vec6, limits: &[f64; 2]) -> Vec6 {
    let cap = |v: Vec3, limit: f64| {
        let limit = limit_value(limit);
        let n2 = v.norm_squared();
        if n2 > limit * limit {
            v * (limit / n2.sqrt())
        } else {
            v
        }
    };
    join(&cap(lin(&w), limits[0]), &cap(ang(&w), limits[1]))
}

/// What one step formed, in compliance axes, and the rotation into them
/// from the base frame it was formed with; the wrenches of Fig. 4 follow from it and the
/// step's constants.
#[derive(Clone, Copy, Debug, Default)]
struct StepRecord {
    /// R^T: base axes to compliance axes.
    to_compliance: Mat3,
    /// Classical and spatial acceleration of the compliance frame.
    acceleration: Vec6,
    spatial: Vec6,
    spring: Vec6,
    /// The damper's explicit part, `-D xd`.
    damper_explicit: Vec6,
    sensor: Vec6,
    target: Vec6,
    /// The control wrench without its implicit part (which acts through the
    /// end effector's inertia).
    control: Vec6,
}

/// `x` limited to `[-limit, limit]` (`limit >= 0`); NaN stays NaN, so the
/// update's finiteness check still sees it (`f64::clamp` would too, but
/// checks its bounds on every call, and `min`/`max` would drop the NaN).
#[inline]
fn within(x: f64, limit: f64) -> f64 {
    if x > limit {
        limit
    } else if x < -limit {
        -limit
    } else {
        x
    }
}

/// `x` limited to `[lo, hi]` (`lo <= hi`); NaN stays NaN, as in [`within`].
#[inline]
fn between(x: f64, lo: f64, hi: f64) -> f64 {
    if x > hi {
        hi
    } else if x < lo {
        lo
    } else {
        x
    }
}

/// A 6-vector scaled entry by entry by diagonal gains.
#[inline]
fn scaled(gains: &[f64; 6], v: &Vec6) -> Vec6 {
    Vec6::from(*gains).component_mul(v)
}

/// `v` minus its component along `d` (eqs. 11-12); `v` unchanged where `d` is zero.
fn remove_parallel(v: &Vec3, d: &Vec3) -> Vec3 {
    let n2 = d.norm_squared();
    if n2 > 0.0 {
        v - d * (v.dot(d) / n2)
    } else {
        *v
    }
}
