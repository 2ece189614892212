# FDCC for a Universal Robots CB3 arm (UR3, UR5, UR10) on ur_robot_driver
# (Universal_Robots_ROS_Driver, ROS 1). The names are the driver's and
# ur_description's:
# - joints: ur_robot_driver/config/ur10_controllers.yaml;
# - links: ur_description/urdf/inc/ur_macro.xacro (base_link ... tool0);
# - the rate: 125 Hz (hardware_control_loop/loop_hz, the RTDE limit of a CB3).
# A CB3 has no wrist sensor: the driver's "wrench" handle is the force the
# controller estimates from the joint currents, too coarse for compliance.
# An external sensor's driver publishes ft_sensor_wrench instead (remap it
# to that driver's topic); its frame_id must be a link of the URDF, here
# tool0 (a sensor description adds its own link: name that link).
# The driver runs its controller manager at the root (/controller_manager):
# launch/ur_cb3.launch loads this file there and the controller stopped.
# Bring-up: docs/drivers.md. The first-run caps below (README).

cartesian_compliance_controller:
  type: "fdcc_controllers/CartesianComplianceController"
  robot_base_link: "base_link"
  end_effector_link: "tool0"
  compliance_ref_link: "tool0"
  ft_sensor_ref_link: "tool0"
  joints: &ur_joints
    - shoulder_pan_joint
    - shoulder_lift_joint
    - elbow_joint
    - wrist_1_joint
    - wrist_2_joint
    - wrist_3_joint
  stiffness: {trans_x: 500, trans_y: 500, trans_z: 500, rot_x: 30, rot_y: 30, rot_z: 30}
  damping: {trans_x: 310, trans_y: 310, trans_z: 310, rot_x: 75, rot_y: 75, rot_z: 75}
  limits: &first_run_limits
    linear_velocity: 0.1      # m/s
    angular_velocity: 0.5     # rad/s
    spring_force: 30.0        # N
    spring_torque: 3.0        # N m
  # The tool below the external sensor (fdcc identify-tool measures it).
  gravity: {x: 0.0, y: 0.0, z: -9.81}
  tool: {mass: 0.0, com_x: 0.0, com_y: 0.0, com_z: 0.0}

cartesian_motion_controller:
  type: "fdcc_controllers/CartesianMotionController"
  robot_base_link: "base_link"
  end_effector_link: "tool0"
  joints: *ur_joints
  stiffness: {trans_x: 500, trans_y: 500, trans_z: 500, rot_x: 30, rot_y: 30, rot_z: 30}
  limits: *first_run_limits

cartesian_force_controller:
  type: "fdcc_controllers/CartesianForceController"
  robot_base_link: "base_link"
  end_effector_link: "tool0"
  ft_sensor_ref_link: "tool0"
  joints: *ur_joints
  damping: {trans_x: 310, trans_y: 310, trans_z: 310, rot_x: 75, rot_y: 75, rot_z: 75}
  limits: *first_run_limits
  gravity: {x: 0.0, y: 0.0, z: -9.81}
  tool: {mass: 0.0, com_x: 0.0, com_y: 0.0, com_z: 0.0}
