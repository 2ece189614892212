# FDCC for any ros_control driver with a PositionJointInterface (or a
# VelocityJointInterface: the Velocity* types). Change each line marked
# CHANGE to your driver's and description's names (rosparam get the driver's
# joints, `fdcc check-urdf your.urdf` lists the chain's), load the file in
# the namespace of the driver's controller manager, and start one controller
# with the spawner (launch/template.launch). As written it runs on the
# project's robots/ur10.urdf (the tests do).

cartesian_compliance_controller:
  type: "fdcc_controllers/CartesianComplianceController"  # or VelocityCartesianComplianceController
  robot_base_link: "base_link"       # CHANGE: the URDF link the arm is mounted on
  end_effector_link: "tool0"         # CHANGE: the flange or tool link the target is for
  compliance_ref_link: "tool0"       # CHANGE: where the spring acts (rigid on end_effector_link)
  ft_sensor_ref_link: "sensor_link"  # CHANGE: the sensor's link (its readings' frame)
  # ft_sensor_handle: "wrench"       # CHANGE: a ForceTorqueSensorInterface handle of the driver,
  #                                  # instead of the ft_sensor_wrench topic
  joints:                            # CHANGE: exactly the chain's moving joints, any order
    - shoulder_pan_joint
    - shoulder_lift_joint
    - elbow_joint
    - wrist_1_joint
    - wrist_2_joint
    - wrist_3_joint
  stiffness: {trans_x: 500, trans_y: 500, trans_z: 500, rot_x: 30, rot_y: 30, rot_z: 30}
  damping: {trans_x: 310, trans_y: 310, trans_z: 310, rot_x: 75, rot_y: 75, rot_z: 75}
  limits:                            # the first-run caps (README): raise them once the cell is known
    linear_velocity: 0.1             # m/s
    angular_velocity: 0.5            # rad/s
    spring_force: 30.0               # N
    spring_torque: 3.0               # N m
  gravity: {x: 0.0, y: 0.0, z: -9.81}                      # CHANGE on a wall or ceiling mount
  tool: {mass: 0.0, com_x: 0.0, com_y: 0.0, com_z: 0.0}    # CHANGE: fdcc identify-tool measures it
