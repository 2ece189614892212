# FDCC for a KUKA arm on kuka_rsi_hw_interface (ros-industrial
# kuka_experimental, RSI on a KR C4). The names are the driver's and its
# support packages':
# - joints: kuka_rsi_hw_interface/config/controller_joint_names.yaml
#   (joint_a1 ... joint_a6);
# - links: kuka_kr6_support/urdf/kr6r900sixx_macro.xacro (base_link,
#   link_1 ... link_6, flange, tool0), the same in the other support packages;
# - the interface: PositionJointInterface (the only command interface the
#   driver registers);
# - the rate: 250 Hz, the RSI cycle of a KR C4 (krl/KR_C4/README.md: 4 ms).
# No force-torque handle: a sensor's driver publishes ft_sensor_wrench
# (remap it); its frame_id must be a link of the URDF, here tool0.
# The driver runs its controller manager at the root (/controller_manager):
# launch/kuka_rsi.launch loads this file there and the controller stopped.
# Bring-up: docs/drivers.md. The first-run caps below (README).

cartesian_compliance_controller:
  type: "fdcc_controllers/CartesianComplianceController"
  robot_base_link: "base_link"
  end_effector_link: "tool0"
  compliance_ref_link: "tool0"
  ft_sensor_ref_link: "tool0"
  joints: &kuka_joints [joint_a1, joint_a2, joint_a3, joint_a4, joint_a5, joint_a6]
  stiffness: {trans_x: 500, trans_y: 500, trans_z: 500, rot_x: 30, rot_y: 30, rot_z: 30}
  damping: {trans_x: 310, trans_y: 310, trans_z: 310, rot_x: 75, rot_y: 75, rot_z: 75}
  limits: &first_run_limits
    linear_velocity: 0.1      # m/s
    angular_velocity: 0.5     # rad/s
    spring_force: 30.0        # N
    spring_torque: 3.0        # N m
  gravity: {x: 0.0, y: 0.0, z: -9.81}
  tool: {mass: 0.0, com_x: 0.0, com_y: 0.0, com_z: 0.0}

cartesian_motion_controller:
  type: "fdcc_controllers/CartesianMotionController"
  robot_base_link: "base_link"
  end_effector_link: "tool0"
  joints: *kuka_joints
  stiffness: {trans_x: 500, trans_y: 500, trans_z: 500, rot_x: 30, rot_y: 30, rot_z: 30}
  limits: *first_run_limits

cartesian_force_controller:
  type: "fdcc_controllers/CartesianForceController"
  robot_base_link: "base_link"
  end_effector_link: "tool0"
  ft_sensor_ref_link: "tool0"
  joints: *kuka_joints
  damping: {trans_x: 310, trans_y: 310, trans_z: 310, rot_x: 75, rot_y: 75, rot_z: 75}
  limits: *first_run_limits
  gravity: {x: 0.0, y: 0.0, z: -9.81}
  tool: {mass: 0.0, com_x: 0.0, com_y: 0.0, com_z: 0.0}
