//! The FDCC controller (Section II, Fig. 4): impedance, admittance and force
//! control summed into one net wrench, a PD controller on it, and the
//! virtual model's forward dynamics integrated into joint commands.
//!
//! One update runs internal steps (`step.rs`), each the numbered stages of
//! docs/architecture.md ("The step"); the stages live in files of their
//! own: the wrenches (`wrenches.rs`), the PD controller (`pd.rs`), the
//! workspace walls (`walls.rs`), the posture spring (`posture.rs`) and step
//! 8 with the joint limits (`joint_limits.rs`). `update.rs` checks the
//! inputs and runs the steps.

mod cartesian_limits;
mod constants;
mod fades;
mod features;
mod finite;
mod joint_limits;
mod lag;
mod null_space;
mod pd;
mod posture;
mod regression;
mod retraction;
mod sensor_loss;
mod servo_compliance;
mod stabilizer;
mod state;
mod step;
mod target;
mod tool_inertia;
mod update;
mod walls;
mod wrenches;

pub use stabilizer::StabilizerState;
pub use state::ControllerState;
pub use target::{MAX_TARGET_SPEED, MAX_TARGET_TURN_RATE};

use crate::error::{Error, JointName, Result, VelocityFault, check_finite, check_input};
use crate::model::{FrameId, Model};
use crate::params::Params;
use crate::spatial::{Transform, Vec3, Vec6};
use crate::virtual_dynamics::VirtualData;
use crate::virtual_model::VirtualModel;
use cartesian_limits::CartesianLimits;
use constants::StepConstants;
use features::Features;
use joint_limits::JointLimits;
use pd::PdFilter;
use posture::Posture;
use sensor_loss::SensorLoss;
use stabilizer::Stabilizer;
use state::StepRecord;
use target::Target;
use tool_inertia::ToolInertia;
use walls::Walls;

/// The controller's chain (with the `tcp_offset` frame, if any), its
/// compliance frame and its sensor frame.
fn chain(
    model: &Model,
    compliance_link: &str,
    sensor_link: &str,
    params: &Params,
) -> Result<(Model, FrameId, FrameId)> {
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
    Ok((model.clone(), compliance, sensor))
}

/// The sensor's pose in the compliance frame where both are on one body.
fn rigid_offset(model: &Model, compliance: FrameId, sensor: FrameId) -> Option<Transform> {
    let (c, s) = (model.frame(compliance), model.frame(sensor));
    (c.body == s.body).then(|| c.offset.inverse().compose(&s.offset))
}

/// The tool's centre of mass (`tool_com`, sensor frame) in the compliance
/// frame (at the compliance point where the sensor is on another body).
fn tool_com(sensor_in_compliance: &Option<Transform>, p: &Params) -> Vec3 {
    sensor_in_compliance.map_or_else(Vec3::zeros, |s| s.pos + s.rot * Vec3::from(p.tool_com))
}

/// The name of the frame a `tcp_offset` adds to the controller's chain.
pub const TCP_FRAME: &str = "fdcc_tcp_offset";

/// A Forward Dynamics Compliance Controller for one chain.
///
/// Real-time use: [`Controller::update`], the setters and [`Controller::tare`]
/// never allocate, lock, block or panic; a rejected input returns an error
/// and leaves the command unchanged.
#[derive(Clone, Debug)]
pub struct Controller {
    model: Model,
    vm: VirtualModel,
    /// The buffers of the virtual model's dynamics; their kinematics are
    /// those of `kinematics`.
    ws: VirtualData,
    params: Params,
    /// The parameters of the virtual model and the step constants: the
    /// user's, with the tool's inertia on the end effector when it is
    /// compensated (see `tool_inertia.rs`), and the tool's centre of mass in
    /// the compliance frame.
    model_params: Params,
    sensor_in_compliance: Option<Transform>,
    features: Features,
    /// Virtual joint state: `q` is the position command, `qd` the velocity
    /// command.
    joints: VirtualJoints,
    /// Per joint, the limits of step 8 (from the model and the parameters).
    limits: Vec<JointLimits>,
    /// The span the limits' near bands were set for (NaN: not yet; see
    /// `survey`).
    band_span: f64,
    kinematics: Kinematics,
    target: Target,
    sensor: SensorInput,
    pd: PdFilter,
    /// Whether there is a command (see [`Controller::has_command`]).
    initialized: bool,
    /// Whether the last accepted update re-synced (see
    /// [`Controller::resynced`]).
    resynced: bool,
    /// What the last step formed, for [`Controller::state`].
    last_step: StepRecord,
    /// What depends only on the parameters and dt, made again by the first
    /// step after either changes (so until then they are the ones the last
    /// step used, which [`Controller::state`] needs), and whether the
    /// parameters changed since.
    consts: StepConstants,
    params_changed: bool,
    posture: Posture,
    cartesian: CartesianLimits,
    walls: Walls,
    stabilizer: Stabilizer,
    tool_inertia: ToolInertia,
    /// The hold after a lost sensor (see `sensor_loss.rs`).
    loss: SensorLoss,
    /// The joint torques of a step (the joint damping), and step 8's
    /// buffers for the speed limit.
    tau: Vec<f64>,
    v_next: Vec<f64>,
    v_braked: Vec<f64>,
}

/// The virtual joints, and a copy from before the update's steps to go back
/// to when they fail.
#[derive(Clone, Debug)]
struct VirtualJoints {
    q: Vec<f64>,
    /// The joint velocities: the rate the positions move at, which step 8
    /// limits and the command reports.
    qd: Vec<f64>,
    q_backup: Vec<f64>,
    qd_backup: Vec<f64>,
    /// With the posture spring: the share of the self-motion's curvature
    /// that semi-implicit Euler moves the positions by one step late (half
    /// a step of its acceleration, `dt delta / 2`); the dynamics see `qd`
    /// plus this (docs/architecture.md, "The posture spring"). Zero, and
    /// `curved` false, without the spring and after a failed update.
    curvature: Vec<f64>,
    curved: bool,
    /// `qd + curvature`, for the dynamics.
    dynamic: Vec<f64>,
}

impl VirtualJoints {
    /// The joint velocities the virtual model's dynamics saw at the last
    /// `Controller::refresh_kinematics`.
    #[inline]
    fn dynamic(&self) -> &[f64] {
        if self.curved { &self.dynamic } else { &self.qd }
    }

    /// The state to go back to if the update's steps fail.
    #[inline]
    fn backup(&mut self) {
        self.q_backup.copy_from_slice(&self.q);
        self.qd_backup.copy_from_slice(&self.qd);
    }

    /// Back to the state of [`VirtualJoints::backup`]. The curvature share
    /// is dropped rather than kept: it is a small correction of the
    /// dynamics' velocity (no command moves by it), and keeping a copy
    /// would cost every update.
    fn restore(&mut self) {
        self.q.copy_from_slice(&self.q_backup);
        self.qd.copy_from_slice(&self.qd_backup);
        self.straighten();
    }

    /// Drops the curvature share (a re-sync, a new state, the spring off).
    fn straighten(&mut self) {
        self.curvature.fill(0.0);
        self.curved = false;
    }
}

/// Where the steps' kinematics are taken. With `sync_to_measured`: the
/// measured minus the commanded joints at the update's start, and the
/// joints the kinematics are taken at (the command plus that offset).
#[derive(Clone, Debug)]
struct Kinematics {
    /// Whether `ws` holds the kinematics of the current joints (then the
    /// next step need not compute them: one kinematic pass per update less).
    fresh: bool,
    at_measured: bool,
    measured_offset: Vec<f64>,
    q: Vec<f64>,
}

/// The force-torque sensor: its frame, the last reading (sensor frame, sign
/// already applied) and the bias of the last tare.
#[derive(Clone, Copy, Debug)]
struct SensorInput {
    frame: FrameId,
    raw: Vec6,
    bias: Vec6,
    /// Stage 3's wrench as the stabilizer formed it before the steps, and
    /// whether the first step may take it (its kinematics hold): formed
    /// once, not twice.
    formed: Vec6,
    formed_valid: bool,
    /// The application's word: the readings are taken but do not act
    /// ([`Controller::set_sensor_muted`]).
    muted: bool,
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
        let (chain_model, compliance, sensor) = chain(model, compliance_link, sensor_link, params)?;
        let model = &chain_model;
        let sensor_in_compliance = rigid_offset(model, compliance, sensor);
        let model_params =
            tool_inertia::virtual_params(params, &tool_com(&sensor_in_compliance, params));
        let vm = VirtualModel::new(model, compliance, &model_params)?;
        let n = model.dof();
        let zeros = || vec![0.0; n];
        let limits = model
            .joints()
            .iter()
            .map(|j| JointLimits::new(j, params))
            .collect();
        let mut c = Self {
            model: chain_model,
            ws: VirtualData::new(n),
            vm,
            params: *params,
            model_params,
            sensor_in_compliance,
            features: Features::new(params, n),
            joints: VirtualJoints {
                q: zeros(),
                qd: zeros(),
                q_backup: zeros(),
                qd_backup: zeros(),
                curvature: zeros(),
                curved: false,
                dynamic: zeros(),
            },
            limits,
            band_span: f64::NAN,
            kinematics: Kinematics {
                fresh: false,
                at_measured: false,
                measured_offset: zeros(),
                q: zeros(),
            },
            target: Target::default(),
            sensor: SensorInput {
                frame: sensor,
                raw: Vec6::zeros(),
                formed: Vec6::zeros(),
                formed_valid: false,
                muted: false,
                bias: Vec6::zeros(),
            },
            pd: PdFilter::default(),
            initialized: false,
            resynced: false,
            last_step: StepRecord::default(),
            consts: StepConstants::stale(),
            params_changed: false,
            posture: Posture::new(n),
            stabilizer: Stabilizer::new(n),
            tool_inertia: ToolInertia::default(),
            loss: SensorLoss::default(),
            cartesian: CartesianLimits::new(params),
            walls: Walls::new(n),
            tau: zeros(),
            v_next: zeros(),
            v_braked: zeros(),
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

    /// What the contact stabilizer does (`stabilizer/` parameters): the
    /// damping scale per compliance axis and how near the contact is to the
    /// edge of stability. Real-time safe.
    pub fn stabilizer(&self) -> StabilizerState {
        self.stabilizer.state()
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
        self.posture.hold_at(q);
        self.target.hold(self.pose());
        self.loss.rest_at(self.target.pose);
        self.initialized = true;
        self.resynced = false;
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
        self.joints.qd.copy_from_slice(qd);
        self.initialized = true;
        self.resynced = false;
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
        let com = tool_com(&self.sensor_in_compliance, params);
        let model_params = tool_inertia::virtual_params(params, &com);
        model_params.validate()?;
        self.params = *params;
        self.model_params = model_params;
        self.vm.set_params(&self.model_params);
        // In place: set_params is real-time safe.
        for (lim, joint) in self.limits.iter_mut().zip(self.model.joints()) {
            *lim = JointLimits::new(joint, params);
        }
        self.band_span = f64::NAN;
        self.params_changed = true;
        self.cartesian = CartesianLimits::new(params);
        self.features = Features::new(params, self.model.dof());
        if !self.features.posture && self.joints.curved {
            // The dynamics' velocity changes: the kinematics are stale.
            self.joints.straighten();
            self.kinematics.fresh = false;
        }
        if !params.stabilizer_enabled {
            self.stabilizer.clear();
        }
        if !self.features.tool_inertia {
            self.tool_inertia.clear();
        }
        Ok(())
    }

    /// Sets one parameter by its path in the parameter table
    /// ([`crate::params::table`], e.g. `stiffness/trans_x`; flags 0 or 1),
    /// as [`Controller::set_params`] with that one changed: an unknown path
    /// ([`Error::UnknownParameter`]), a value outside the row's range or a
    /// set the validation rejects changes nothing. Real-time safe.
    pub fn set_param(&mut self, path: &str, value: f64) -> Result<()> {
        let mut p = self.params;
        p.set(path, value)?;
        self.set_params(&p)
    }

    /// The value of the parameter at `path` (flags as 0 or 1).
    pub fn param(&self, path: &str) -> Result<f64> {
        self.params.get(path)
    }

    /// Sets the rest posture of the null-space spring (`nullspace_stiffness`)
    /// to `q_rest`, kept through resets and re-syncs; `None` returns to the
    /// default, the posture of the last reset or re-sync (from now on: the
    /// current virtual posture, so nothing moves). The posture must be
    /// within the joints' position limits. Real-time safe.
    pub fn set_posture(&mut self, q_rest: Option<&[f64]>) -> Result<()> {
        self.posture.set(&self.model, q_rest, &self.joints.q)
    }

    /// The rest posture of the null-space spring.
    pub fn posture(&self) -> &[f64] {
        &self.posture.rest
    }

    /// Sets the target pose `x_d` of the compliance frame in the base frame.
    /// Real-time safe.
    pub fn set_target_pose(&mut self, pose: &Transform) -> Result<()> {
        self.target.set_pose(pose)?;
        self.loss.target_set();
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
        let timeout = self.params.twist_timeout;
        self.target.set_twist(twist, in_compliance_frame, timeout)?;
        self.loss.target_set();
        Ok(())
    }

    /// The current target pose.
    pub fn target_pose(&self) -> &Transform {
        &self.target.pose
    }

    /// Sets the target wrench `F_d` `[f; m]` (N, N m), in the compliance frame
    /// with `hand_frame_control` (default) or else in the base frame. It is the
    /// wrench the controller makes the end effector exert on the environment.
    /// Real-time safe.
    pub fn set_target_wrench(&mut self, wrench: &[f64; 6]) -> Result<()> {
        check_finite("target wrench", wrench)?;
        self.target.wrench = Vec6::from(*wrench);
        self.loss.target_set();
        Ok(())
    }

    /// Stores the current sensor reading (tool weight removed) as the bias
    /// to subtract from now on; nothing while the sensor is lost or the
    /// controller holds (see [`Controller::set_sensor_valid`]). Real-time
    /// safe.
    pub fn tare(&mut self) {
        // A lost sensor's last reading is no zero to keep.
        if !self.loss.valid() || self.loss.holding {
            return;
        }
        let sensor_in_c = self.vm.frame_in_compliance(&self.ws, self.sensor.frame);
        let sensor_rot = self.pose().rot * sensor_in_c.rot;
        let gravity = sensor_rot.transpose() * Vec3::from(self.params.gravity);
        let p = &self.params;
        self.sensor.bias =
            self.sensor.raw - wrenches::tool_weight(p.tool_mass, &p.tool_com, &gravity);
    }

    /// Whether there is a command: after a `reset`, a `set_virtual_state`
    /// or an accepted `update`. Before, [`Controller::q_command`] is a
    /// vector of zeros that must not be sent to a robot.
    pub fn has_command(&self) -> bool {
        self.initialized
    }

    /// Whether the last accepted update re-synced: a measured joint was
    /// further than `resync_tolerance` from the virtual one (a protective
    /// stop, a manual jog), so its command is the measured position at
    /// rest. False after a `reset` or a `set_virtual_state`; a rejected
    /// update leaves it as it was. For an adapter to say so (the engine
    /// decides; it need not work it out again).
    pub fn resynced(&self) -> bool {
        self.resynced
    }

    /// Joint position command (the virtual `q`), rad or m.
    pub fn q_command(&self) -> &[f64] {
        &self.joints.q
    }

    /// Joint velocity command (the virtual `qd`), rad/s or m/s.
    pub fn qd_command(&self) -> &[f64] {
        &self.joints.qd
    }

    /// The state after the last update (computed on demand: the step keeps
    /// its wrenches in compliance axes).
    pub fn state(&self) -> ControllerState {
        let pose = self.pose();
        let twist = crate::spatial::rotate6(&pose.rot, &self.vm.compliance_twist(&self.ws));
        self.last_step.state(&self.consts, pose, twist)
    }
}
