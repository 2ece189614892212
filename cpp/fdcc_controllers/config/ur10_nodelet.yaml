# fdcc_controllers/ComplianceNodelet for a UR10 cell whose driver takes joint
# commands on a topic (no ros_control). Load into the nodelet's private
# namespace (see launch/ur10_nodelet.launch). The controller parameters are
# those of the ros_control plugins (config/ur10_controllers.yaml).
mode: compliance              # compliance | motion | force
command_type: trajectory      # trajectory (trajectory_msgs/JointTrajectory) | array (std_msgs/Float64MultiArray)
command_topic: command        # relative to the nodelet's namespace
cycle: joint_states           # joint_states: one cycle per message, on the driver's clock | timer: at control_rate
control_rate: 125             # Hz: the control cycle with cycle timer
publish_rate: 100             # Hz: current_pose, current_twist, net_wrench, measured_wrench
joint_states_timeout: 0.5     # s without joint_states: stop commanding
ft_sensor_timeout: 0.1        # s without ft_sensor_wrench after a good one: the sensor is lost, the tool held
resync_tolerance: 0.1         # rad: measured joints this far off re-sync the engine
joint_limit_tolerance: 0.1    # rad: a reading further past a joint limit is rejected (command held)

end_effector_link: "tcp"
robot_base_link: "base_link"
ft_sensor_ref_link: "sensor_link"
compliance_ref_link: "tcp"
joints:
  - shoulder_pan_joint
  - shoulder_lift_joint
  - elbow_joint
  - wrist_1_joint
  - wrist_2_joint
  - wrist_3_joint
stiffness: {trans_x: 500, trans_y: 500, trans_z: 500, rot_x: 30, rot_y: 30, rot_z: 30}
damping: {trans_x: 310, trans_y: 310, trans_z: 310, rot_x: 75, rot_y: 75, rot_z: 75}
end_effector:
  mass: 1.0
  inertia: {xx: 0.04, yy: 0.04, zz: 0.04}
# The first-run caps (README, tuning.md): raise them once the cell is known.
limits: {linear_velocity: 0.1, angular_velocity: 0.5, spring_force: 30.0, spring_torque: 3.0}
