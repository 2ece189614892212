# A controller configuration in the style of the FZI cartesian_controllers
# (Noetic) documentation, with every key as FZI names it; only the `type:`
# line was changed from position_controllers/CartesianComplianceController.
fzi_cartesian_compliance_controller:
    type: "fdcc_controllers/CartesianComplianceController"
    end_effector_link: "tool0"
    robot_base_link: "base_link"
    ft_sensor_ref_link: "sensor_link"
    compliance_ref_link: "tool0"
    target_frame_topic: "target_frame"
    joints:
    - shoulder_pan_joint
    - shoulder_lift_joint
    - elbow_joint
    - wrist_1_joint
    - wrist_2_joint
    - wrist_3_joint

    stiffness:
        trans_x: 500
        trans_y: 500
        trans_z: 500
        rot_x: 100
        rot_y: 100
        rot_z: 100

    solver:
        error_scale: 0.5
        iterations: 1
        publish_state_feedback: True

    pd_gains:
        trans_x: {p: 0.05}
        trans_y: {p: 0.05}
        trans_z: {p: 0.05}
        rot_x: {p: 1.5}
        rot_y: {p: 1.5}
        rot_z: {p: 1.5}

    gravity:
        x: 0
        y: 0
        z: -9.81

    tool:
        mass: 0
        com_x: 0
        com_y: 0
        com_z: 0
