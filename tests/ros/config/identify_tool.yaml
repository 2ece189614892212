# The cell of identify_tool_test.cpp: a UR10 with a wrist sensor on a
# ros_control handle, the first-run caps, a stiffer wrist than the presets'
# (D/K 0.2 s, so that each orientation is reached in a fraction of a
# second), a short sequence; the test adds a workspace box about the start.
cartesian_compliance_controller:
  type: "fdcc_controllers/CartesianComplianceController"
  robot_base_link: "base_link"
  end_effector_link: "tcp"
  ft_sensor_ref_link: "sensor_link"
  ft_sensor_handle: "wrench"
  joints: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
  stiffness: {trans_x: 500, trans_y: 500, trans_z: 500, rot_x: 300, rot_y: 300, rot_z: 300}
  damping: {trans_x: 310, trans_y: 310, trans_z: 310, rot_x: 60, rot_y: 60, rot_z: 60}
  # (spring_torque over the rotational damping is the fastest the wrist turns:
  # the first-run 3 N m would allow 0.05 rad/s)
  limits: {linear_velocity: 0.1, angular_velocity: 1.0, spring_force: 30.0, spring_torque: 30.0}
  tool_identification: {angle: 0.4, speed: 0.8, poses: 5}
