# FDCC controllers for a UR10 cell with a force-torque sensor (position
# interface), the robot of robots/ur10.urdf. Load with
#   rosparam load ur10_controllers.yaml
# and start one with controller_manager (see launch/ur10_compliance.launch).
# Names are the FZI cartesian_controllers' plus the FDCC additions; a FZI YAML
# works after changing only its `type:` lines.

cartesian_compliance_controller:
  type: "fdcc_controllers/CartesianComplianceController"
  end_effector_link: "tcp"
  robot_base_link: "base_link"
  ft_sensor_ref_link: "sensor_link"
  # ft_sensor_handle: "wrench"  # read the sensor from the hardware's ForceTorqueSensorInterface
  #                             # in update() instead of the ft_sensor_wrench topic
  compliance_ref_link: "tcp"
  target_frame_topic: "target_frame"
  joints: &ur10_joints
    - shoulder_pan_joint
    - shoulder_lift_joint
    - elbow_joint
    - wrist_1_joint
    - wrist_2_joint
    - wrist_3_joint

  # Spring c (N/m, N m/rad) and damper k (N s/m, N m s/rad) at compliance_ref_link,
  # along its axes: the paper's configuration.
  stiffness: {trans_x: 500, trans_y: 500, trans_z: 500, rot_x: 30, rot_y: 30, rot_z: 30}
  damping: {trans_x: 310, trans_y: 310, trans_z: 310, rot_x: 75, rot_y: 75, rot_z: 75}

  # The virtual end effector (eq. 7): mass m (kg) and inertia (kg m^2).
  end_effector:
    mass: 1.0
    inertia: {xx: 0.04, yy: 0.04, zz: 0.04, xy: 0.0, xz: 0.0, yz: 0.0}

  # PD on the net wrench (eq. 13).
  pd_gains:
    trans_x: {p: 1.0}
    trans_y: {p: 1.0}
    trans_z: {p: 1.0}
    rot_x: {p: 1.0}
    rot_y: {p: 1.0}
    rot_z: {p: 1.0}

  internal_rate: 1000         # Hz, steps of the virtual model per second
  exact_force_control: false  # true: remove the spring along target_wrench (eqs. 9-12)
  hand_frame_control: true    # target_wrench in compliance_ref_link axes
  nullspace_damping: 0.1      # N m s/rad on every joint (implicit)
  resync_tolerance: 0.1       # rad: restart from the measured joints beyond this
  joint_limit_tolerance: 0.1  # rad: a reading further past a joint limit is rejected (command held)
  publish_rate: 100           # Hz, current_pose / current_twist

  # Safety limits on the commanded tool motion (0 or .inf: none; live in
  # dynamic_reconfigure). These are the first-run caps (README, tuning.md):
  # raise them once the cell is known.
  limits: &first_run_limits
    linear_velocity: 0.1      # m/s of the compliance frame
    angular_velocity: 0.5     # rad/s
    spring_force: 30.0        # N: a far target pulls no harder than this
    spring_torque: 3.0        # N m
  workspace:                  # a box in robot_base_link the compliance frame cannot leave
    enabled: false
    min_x: -1.5
    min_y: -1.5
    min_z: -0.2
    max_x: 1.5
    max_y: 1.5
    max_z: 1.5

  # Seven-joint arms: a spring in the null space towards a rest posture
  # (none on six joints). Time constant about nullspace_damping / stiffness.
  nullspace:
    stiffness: 0.0            # N m/rad, 0 = off
    # posture: [...]          # one per joint, in the order of 'joints'; default: the posture at start

  # Gravity compensation of the tool below the sensor.
  gravity: {x: 0.0, y: 0.0, z: -9.81}
  tool: {mass: 0.0, com_x: 0.0, com_y: 0.0, com_z: 0.0}

cartesian_motion_controller:
  type: "fdcc_controllers/CartesianMotionController"
  end_effector_link: "tcp"
  robot_base_link: "base_link"
  target_frame_topic: "target_frame"
  joints: *ur10_joints
  stiffness: {trans_x: 500, trans_y: 500, trans_z: 500, rot_x: 30, rot_y: 30, rot_z: 30}
  limits: *first_run_limits

cartesian_force_controller:
  type: "fdcc_controllers/CartesianForceController"
  end_effector_link: "tcp"
  robot_base_link: "base_link"
  ft_sensor_ref_link: "sensor_link"
  joints: *ur10_joints
  damping: {trans_x: 310, trans_y: 310, trans_z: 310, rot_x: 75, rot_y: 75, rot_z: 75}
  gravity: {x: 0.0, y: 0.0, z: -9.81}
  tool: {mass: 0.0, com_x: 0.0, com_y: 0.0, com_z: 0.0}
  limits: *first_run_limits
