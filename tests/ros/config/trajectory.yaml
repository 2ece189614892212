# The cells of trajectory_action_test.cpp: a UR10 (compliance and motion
# controllers) with a wrist sensor on a ros_control handle, and a
# seven-joint arm (tests/urdf/arm7.urdf, its robot_description in
# /arm7_cell) with the posture spring. The presets' gains and first-run
# caps but a spring torque that lets the wrist turn at the trajectories'
# rate (spring_torque over the rotational damping is the fastest it turns:
# 3 N m allows 0.04 rad/s). trajectory/hold_back_distance 0.01 m.
trajectory_cell:
  cartesian_compliance_controller: &compliance
    type: "fdcc_controllers/CartesianComplianceController"
    robot_base_link: "base_link"
    end_effector_link: "tcp"
    ft_sensor_ref_link: "sensor_link"
    ft_sensor_handle: "wrench"
    joints: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    stiffness: {trans_x: 500, trans_y: 500, trans_z: 500, rot_x: 30, rot_y: 30, rot_z: 30}
    damping: {trans_x: 310, trans_y: 310, trans_z: 310, rot_x: 75, rot_y: 75, rot_z: 75}
    limits: {linear_velocity: 0.1, angular_velocity: 0.5, spring_force: 30.0, spring_torque: 10.0}
    trajectory: {hold_back_distance: 0.01}
  cartesian_motion_controller:
    type: "fdcc_controllers/CartesianMotionController"
    robot_base_link: "base_link"
    end_effector_link: "tcp"
    joints: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    stiffness: {trans_x: 500, trans_y: 500, trans_z: 500, rot_x: 30, rot_y: 30, rot_z: 30}
    damping: {trans_x: 310, trans_y: 310, trans_z: 310, rot_x: 75, rot_y: 75, rot_z: 75}
    limits: {linear_velocity: 0.1, angular_velocity: 0.5, spring_force: 30.0, spring_torque: 10.0}
    trajectory: {hold_back_distance: 0.01}
arm7_cell:
  cartesian_compliance_controller:
    <<: *compliance
    joints: [j1, j2, j3, j4, j5, j6, j7]
    nullspace: {stiffness: 20.0}
