//! Controller parameters: a plain struct with documented units and the
//! paper's defaults (Section V, Fig. 7-9 captions), and its validation.

pub mod adapter_keys;
mod nearest;
pub mod table;
#[cfg(test)]
mod tests;
mod validate;

pub use nearest::nearest;
pub use table::{ParamInfo, ParamKind};
pub(crate) use validate::limit_value;

use crate::spatial::Transform;

/// Every tunable of the FDCC controller. `Params::default()` is the
/// configuration of the paper's experiments. 6-vectors are ordered
/// `[x, y, z, rx, ry, rz]` and act along the axes of the compliance frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Params {
    /// Mass of every moving link of the virtual model (kg), "a few grams"
    /// (Section III-B). Must be > 0. Default 0.01.
    pub link_mass: f64,
    /// End-effector mass `m` of the virtual model (kg, eq. 7), at the
    /// compliance point. Must be > 0. Default 1.
    pub end_effector_mass: f64,
    /// End-effector rotational inertia `I` about the compliance point, in the
    /// compliance frame, as the tensor elements `[xx, yy, zz, xy, xz, yz]`
    /// (kg m^2, URDF convention: the off-diagonal entries are the tensor's).
    /// Must be positive definite. Default `[0.04, 0.04, 0.04, 0, 0, 0]`.
    pub end_effector_inertia: [f64; 6],
    /// Stiffness `c` of the virtual spring (eqs. 2, 5): N/m for x, y, z,
    /// N m/rad for rotations. Must be >= 0. Default `[500 x3, 30 x3]`.
    pub stiffness: [f64; 6],
    /// Damping `k` of the virtual damper (eqs. 3, 6): N s/m, N m s/rad.
    /// Must be >= 0. Default `[310 x3, 75 x3]`.
    pub damping: [f64; 6],
    /// Proportional gains `k_p` of the PD controller on the net wrench
    /// (eq. 13), dimensionless. Must be >= 0. Default 1.
    pub pd_p: [f64; 6],
    /// Derivative gains `k_d` of eq. 13 (s). Must be >= 0. Default 0.
    pub pd_d: [f64; 6],
    /// Time constant of the low-pass filter on the derivative of the net
    /// wrench (s). Must be >= 0. Default 0.005.
    pub pd_d_filter_time: f64,
    /// Remove the part of the spring collinear with the target wrench
    /// (eqs. 9-12) so that the force control is exact. Default false.
    pub exact_force_control: bool,
    /// The target wrench is given in the compliance frame (true, default) or
    /// in the base frame (false); the FZI `hand_frame_control` parameter.
    pub hand_frame_control: bool,
    /// Joint damping `d` of the virtual model (N m s/rad or N s/m), applied
    /// implicitly on every joint (Section III-B): the null space of a
    /// redundant chain, and the internal motions any chain gets at a
    /// singularity where joint axes line up, come to rest. Away from those its
    /// effect on the end effector is tiny next to `damping`. Must be >= 0.
    /// Default 0.1.
    pub nullspace_damping: f64,
    /// Rate of the internal simulation steps (Hz), independent of the
    /// caller's period; the paper ran at 1 kHz. Must be in (0, 100000].
    pub internal_rate: f64,
    /// FZI `solver/iterations`: when > 0, every `update` runs exactly this
    /// many internal steps of `period / solver_iterations` instead of
    /// stepping at `internal_rate`. Default 0 (off). At most 10000.
    pub solver_iterations: u32,
    /// FZI `solver/error_scale`: scales the net wrench before the PD
    /// controller (same as scaling both gains). Must be >= 0. Default 1.
    pub error_scale: f64,
    /// Close the loop through the measured joints instead of the paper's
    /// pure virtual impedance: every update the virtual model is placed where
    /// the arm is (its kinematics, and so the spring, the damper and the
    /// sensor's transform, are those of the measured joints), and the command
    /// moves on from the last command by the model's motion, within the
    /// joint limits. A tool that sags or lags is brought onto the target as
    /// measured; the command never jumps back to a lagging robot. Default
    /// false.
    pub sync_to_measured: bool,
    /// If any measured joint differs from the virtual one by more than this
    /// (rad or m), the controller restarts from the measured joints as
    /// [`crate::Controller::reset`] does: at rest, target pose where the arm
    /// is, target wrench zero (e.g. after a protective stop), so it never
    /// yanks the arm back; that update commands the measured joints
    /// themselves. With `sync_to_measured` it also bounds how far the command
    /// may run ahead of an arm that does not follow. `inf` disables it. Must
    /// be > 0. Default 0.1.
    pub resync_tolerance: f64,
    /// How far beyond a joint's position limits (rad or m) a measured joint
    /// may be and still be taken as true, in `update`, `reset` and
    /// `set_virtual_state`: a robot parked just past a soft limit, or a URDF
    /// whose limits are tighter than the robot's. Further out, the reading is
    /// rejected (`Error::JointOutOfLimits`) and the last command holds. A
    /// joint that starts outside its limits is never commanded further out;
    /// it may come back inside within its velocity and acceleration limits.
    /// Continuous joints have no limits. Must be finite and >= 0. Default
    /// 0.1 (5.7 degrees; 100 mm on a prismatic joint, where a tighter value
    /// suits better).
    pub joint_limit_tolerance: f64,
    /// Longest period `update` accepts (s); a longer one is rejected and the
    /// command held, so a stalled caller never makes the arm jump. Must be in
    /// (0, 1]. Default 0.1.
    pub max_period: f64,
    /// Joint velocity limit applied on top of the URDF's (rad/s or m/s).
    /// Must be > 0; `inf` for none (default).
    pub max_joint_velocity: f64,
    /// Joint acceleration limit applied on top of the URDF's (rad/s^2 or
    /// m/s^2). Must be > 0; `inf` for none (default).
    pub max_joint_acceleration: f64,
    /// Mass of the tool below the sensor for gravity compensation (kg).
    /// Must be >= 0. Default 0 (off).
    pub tool_mass: f64,
    /// Centre of mass of the tool in the sensor frame (m). Default 0.
    pub tool_com: [f64; 3],
    /// The share (0 to 1) of the tool's inertial force that is removed from
    /// the sensor reading, from the virtual model's acceleration; above 0 the
    /// virtual end effector also carries the tool's inertia
    /// (docs/architecture.md, "The tool's inertia"). Acts only with a
    /// `tool_mass`. Default 0 (the tool's weight only, as the paper's
    /// model); 1 for a tool heavier than the virtual end effector.
    pub tool_inertia_compensation: f64,
    /// Gravity in the base frame (m/s^2), used only for the tool gravity
    /// compensation (the virtual model has none). Default `[0, 0, -9.81]`.
    pub gravity: [f64; 3],
    /// Negate the sensor wrench, for sensors that report the wrench the end
    /// effector exerts on the environment rather than the one it receives
    /// (the crate's conventions). Default false.
    pub invert_sensor_wrench: bool,
    /// Stiffness of the null-space posture spring (N m/rad or N/m, the same
    /// on every joint): a joint-space spring towards the rest posture
    /// ([`crate::Controller::set_posture`]; by default the posture at the
    /// last `reset`), projected onto the null space of the compliance
    /// frame's Jacobian in the virtual model's own dynamics, so it moves the
    /// joints of a redundant arm (the elbow) and never the tool. It is
    /// damped by `nullspace_damping`. A chain of six joints or fewer has no
    /// null space and ignores it. Must be finite and >= 0. Default 0 (off).
    pub nullspace_stiffness: f64,
    /// The compliance frame's speed limit `[linear, angular]` (m/s, rad/s),
    /// enforced on the virtual model: a faster step has its joint velocities
    /// scaled down, so the tool keeps its path direction. 0 or `inf`: no
    /// limit (default). Must not be negative or NaN.
    pub max_cartesian_velocity: [f64; 2],
    /// The largest spring wrench `[force, torque]` (N, N m): a spring force
    /// or torque beyond it is scaled down to it, keeping its direction (a
    /// target 1 m away pulls no harder than this). 0 or `inf`: no limit
    /// (default). Must not be negative or NaN.
    pub max_spring_wrench: [f64; 2],
    /// With `workspace_enabled`, the box in the base frame (m) that the
    /// compliance frame's origin cannot leave: it stops at a wall and may
    /// slide along it, whatever the target, the sensor or the gains ask.
    /// Finite, and `workspace_min < workspace_max` on every axis. Defaults
    /// `[-1e3; 3]` and `[1e3; 3]`.
    pub workspace_min: [f64; 3],
    /// See `workspace_min`.
    pub workspace_max: [f64; 3],
    /// Whether the workspace box holds. Default false.
    pub workspace_enabled: bool,
    /// The dead-man of [`crate::Controller::set_target_twist`] (s): a target
    /// twist moves the target for this long of the updates' periods after
    /// the call that set it, then stops (unless called again). Finite and
    /// > 0. Default 0.1.
    pub twist_timeout: f64,
    /// Whether the contact stabilizer acts (docs/architecture.md, "The
    /// stabilizer"): along an axis of the compliance frame in contact with
    /// a surface stiff enough for the loop's delay, it raises the damping
    /// to what the contact needs. Default true.
    pub stabilizer_enabled: bool,
    /// The stabilizer's margin over the edge of stability (>= 1): the
    /// damping it asks for is `margin * 2 k T / pi` for a contact of
    /// stiffness `k` and a loop delay `T`. Default 2.
    pub stabilizer_margin: f64,
    /// How fast the raised damping relaxes once the contact is gone (s,
    /// > 0). Default 0.5.
    pub stabilizer_relax_time: f64,
    /// The loop's delay `T` (s): dead time, servo lag and the sample hold.
    /// 0 (default): estimated from how far the measured joints lag the
    /// command.
    pub stabilizer_loop_delay: f64,
    /// The sensor's force noise (N, >= 0): force changes within it are not
    /// taken as contact. Default 0.5.
    pub stabilizer_force_noise: f64,
    /// The sensor's torque noise (N m, >= 0). Default 0.05.
    pub stabilizer_torque_noise: f64,
    /// The largest factor the stabilizer raises a damping by (>= 1).
    /// Default 1000.
    pub stabilizer_max_scale: f64,
    /// How long the drives acting when the sensor was lost (its last good
    /// wrench, the target wrench, the spring's pull) take to fade out, in
    /// seconds from 0 (at once) to 10; see
    /// [`crate::Controller::set_sensor_valid`]. Default 0.1.
    pub sensor_loss_fade_time: f64,
    /// The compliance point's pose in the compliance link's frame: a tool
    /// point (TCP) without editing the URDF, as if the URDF had a fixed link
    /// there. The target pose, the spring, the damper, the end-effector
    /// inertia and the state are all of this point. Fixed when the
    /// controller is made (`set_params` rejects a change). Finite, with an
    /// orthonormal rotation. Default: identity.
    pub tcp_offset: Transform,
}

impl Params {
    /// These parameters as a force controller's (FZI's
    /// `CartesianForceController`, the ROS `CartesianForceController`): no
    /// spring, so the target pose pulls at nothing and only the wrenches
    /// move the tool (eq. 8 without its stiffness term). The rest is kept.
    pub fn force_control(mut self) -> Self {
        self.stiffness = [0.0; 6];
        self
    }
}

impl Default for Params {
    fn default() -> Self {
        Self {
            link_mass: 0.01,
            end_effector_mass: 1.0,
            end_effector_inertia: [0.04, 0.04, 0.04, 0.0, 0.0, 0.0],
            stiffness: [500.0, 500.0, 500.0, 30.0, 30.0, 30.0],
            damping: [310.0, 310.0, 310.0, 75.0, 75.0, 75.0],
            pd_p: [1.0; 6],
            pd_d: [0.0; 6],
            pd_d_filter_time: 0.005,
            exact_force_control: false,
            hand_frame_control: true,
            nullspace_damping: 0.1,
            internal_rate: 1000.0,
            solver_iterations: 0,
            error_scale: 1.0,
            sync_to_measured: false,
            resync_tolerance: 0.1,
            joint_limit_tolerance: 0.1,
            max_period: 0.1,
            max_joint_velocity: f64::INFINITY,
            max_joint_acceleration: f64::INFINITY,
            tool_mass: 0.0,
            tool_com: [0.0; 3],
            tool_inertia_compensation: 0.0,
            gravity: [0.0, 0.0, -9.81],
            invert_sensor_wrench: false,
            nullspace_stiffness: 0.0,
            max_cartesian_velocity: [f64::INFINITY; 2],
            max_spring_wrench: [f64::INFINITY; 2],
            workspace_min: [-1e3; 3],
            workspace_max: [1e3; 3],
            workspace_enabled: false,
            twist_timeout: 0.1,
            stabilizer_enabled: true,
            stabilizer_margin: 2.0,
            stabilizer_relax_time: 0.5,
            stabilizer_loop_delay: 0.0,
            stabilizer_force_noise: 0.5,
            stabilizer_torque_noise: 0.05,
            stabilizer_max_scale: 1000.0,
            sensor_loss_fade_time: 0.1,
            tcp_offset: Transform::identity(),
        }
    }
}
