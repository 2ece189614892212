# FDCC for a six-axis ABB arm on abb_robot_driver's EGM hardware interface
# (ros-industrial abb_robot_driver, ROS 1). The names are the driver's and
# the support packages':
# - joints: joint_1 ... joint_6 (abb_egm_rws_managers names a single robot's
#   joints so; abb_robot_bringup_examples/config/ex2_controllers.yaml);
# - links: abb_irb120_support/urdf/irb120_3_58_macro.xacro (base_link,
#   link_1 ... link_6, flange, tool0), the same in the other support packages;
# - the interface: PositionJointInterface (the driver also offers velocity);
# - the rate: EGM's, 250 Hz at its shortest sample time (abb_libegm:
#   LOWEST_SAMPLE_TIME 0.004 s); the loop follows the robot's messages.
# The driver's controller manager is /egm/controller_manager: load this file
# in the namespace egm (launch/abb_egm.launch does, the controller stopped).
# No force-torque handle: a sensor's driver publishes ft_sensor_wrench
# (remap it); its frame_id must be a link of the URDF, here tool0.
# Keep the driver's joint_limits/max_velocity above the arm's speed under the
# caps below. Bring-up: docs/drivers.md. The first-run caps below (README).

cartesian_compliance_controller:
  type: "fdcc_controllers/CartesianComplianceController"
  robot_base_link: "base_link"
  end_effector_link: "tool0"
  compliance_ref_link: "tool0"
  ft_sensor_ref_link: "tool0"
  joints: &abb_joints [joint_1, joint_2, joint_3, joint_4, joint_5, joint_6]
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
  joints: *abb_joints
  stiffness: {trans_x: 500, trans_y: 500, trans_z: 500, rot_x: 30, rot_y: 30, rot_z: 30}
  limits: *first_run_limits

cartesian_force_controller:
  type: "fdcc_controllers/CartesianForceController"
  robot_base_link: "base_link"
  end_effector_link: "tool0"
  ft_sensor_ref_link: "tool0"
  joints: *abb_joints
  damping: {trans_x: 310, trans_y: 310, trans_z: 310, rot_x: 75, rot_y: 75, rot_z: 75}
  limits: *first_run_limits
  gravity: {x: 0.0, y: 0.0, z: -9.81}
  tool: {mass: 0.0, com_x: 0.0, com_y: 0.0, com_z: 0.0}
