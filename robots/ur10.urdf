<?xml version="1.0"?>
<!-- Written for fdcc by robots/generate_urdfs.py; do not edit by hand. -->
<!-- Universal Robots UR10 (CB3): kinematics, masses and centres of mass from the -->
<!-- DH parameters Universal Robots publishes; limits from the UR10 technical -->
<!-- specification; tensors approximated as solid cylinders. -->
<robot name="ur10">
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="4.0"/>
      <inertia ixx="0.008958333333333334" ixy="0" ixz="0" iyy="0.008958333333333334" iyz="0" izz="0.01125"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><cylinder radius="0.075" length="0.1"/></geometry>
      <material name="grey"><color rgba="0.75 0.75 0.78 1"/></material>
    </visual>
  </link>
  <!-- DH joint 1 at the base origin -->
  <joint name="shoulder_pan_joint" type="revolute">
    <parent link="base_link"/>
    <child link="shoulder_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="2.0944" effort="330"/>
  </joint>
  <link name="shoulder_link">
    <inertial>
      <origin xyz="0.021 -0.027 0.1273" rpy="0 0 0"/>
      <mass value="7.1"/>
      <inertia ixx="0.029154374999999996" ixy="0" ixz="0" iyy="0.029154374999999996" iyz="0" izz="0.019968749999999997"/>
    </inertial>
    <visual>
      <origin xyz="0.021 -0.027 0.1273" rpy="0 0 0"/>
      <geometry><cylinder radius="0.075" length="0.18"/></geometry>
      <material name="grey"><color rgba="0.75 0.75 0.78 1"/></material>
    </visual>
  </link>
  <!-- DH: a=0, d=0.1273, alpha=0.5 pi -->
  <joint name="shoulder_lift_joint" type="revolute">
    <parent link="shoulder_link"/>
    <child link="upper_arm_link"/>
    <origin xyz="0 0 0.1273" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="2.0944" effort="330"/>
  </joint>
  <link name="upper_arm_link">
    <inertial>
      <origin xyz="-0.23199999999999998 0 0.158" rpy="0 1.5707963267948966 0"/>
      <mass value="12.7"/>
      <inertia ixx="0.41425177499999993" ixy="0" ixz="0" iyy="0.41425177499999993" iyz="0" izz="0.035718749999999994"/>
    </inertial>
    <visual>
      <origin xyz="-0.23199999999999998 0 0.158" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.075" length="0.612"/></geometry>
      <material name="grey"><color rgba="0.75 0.75 0.78 1"/></material>
    </visual>
  </link>
  <!-- DH: a=-0.612, d=0, alpha=0.0 pi -->
  <joint name="elbow_joint" type="revolute">
    <parent link="upper_arm_link"/>
    <child link="forearm_link"/>
    <origin xyz="-0.612 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" velocity="3.1416" effort="150"/>
  </joint>
  <link name="forearm_link">
    <inertial>
      <origin xyz="-0.33230000000000004 0 0.068" rpy="0 1.5707963267948966 0"/>
      <mass value="4.27"/>
      <inertia ixx="0.12038812735833332" ixy="0" ixz="0" iyy="0.12038812735833332" iyz="0" izz="0.007685999999999999"/>
    </inertial>
    <visual>
      <origin xyz="-0.33230000000000004 0 0.068" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.06" length="0.5723"/></geometry>
      <material name="grey"><color rgba="0.75 0.75 0.78 1"/></material>
    </visual>
  </link>
  <!-- DH: a=-0.5723, d=0, alpha=0.0 pi -->
  <joint name="wrist_1_joint" type="revolute">
    <parent link="forearm_link"/>
    <child link="wrist_1_link"/>
    <origin xyz="-0.5723 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.1416" effort="56"/>
  </joint>
  <link name="wrist_1_link">
    <inertial>
      <origin xyz="0 -0.018 0.170941" rpy="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.0034125" ixy="0" ixz="0" iyy="0.0034125" iyz="0" izz="0.002025"/>
    </inertial>
    <visual>
      <origin xyz="0 -0.018 0.170941" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.12"/></geometry>
      <material name="grey"><color rgba="0.75 0.75 0.78 1"/></material>
    </visual>
  </link>
  <!-- DH: a=0, d=0.163941, alpha=0.5 pi -->
  <joint name="wrist_2_joint" type="revolute">
    <parent link="wrist_1_link"/>
    <child link="wrist_2_link"/>
    <origin xyz="0 0 0.163941" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.1416" effort="56"/>
  </joint>
  <link name="wrist_2_link">
    <inertial>
      <origin xyz="0 0.018 0.10869999999999999" rpy="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.0034125" ixy="0" ixz="0" iyy="0.0034125" iyz="0" izz="0.002025"/>
    </inertial>
    <visual>
      <origin xyz="0 0.018 0.10869999999999999" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.12"/></geometry>
      <material name="grey"><color rgba="0.75 0.75 0.78 1"/></material>
    </visual>
  </link>
  <!-- DH: a=0, d=0.1157, alpha=-0.5 pi -->
  <joint name="wrist_3_joint" type="revolute">
    <parent link="wrist_2_link"/>
    <child link="wrist_3_link"/>
    <origin xyz="0 0 0.1157" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.1416" effort="56"/>
  </joint>
  <link name="wrist_3_link">
    <inertial>
      <origin xyz="0 0 0.06620000000000001" rpy="0 0 0"/>
      <mass value="0.365"/>
      <inertia ixx="0.00026082291666666664" ixy="0" ixz="0" iyy="0.00026082291666666664" iyz="0" izz="0.0003695625"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.06620000000000001" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.05"/></geometry>
      <material name="grey"><color rgba="0.75 0.75 0.78 1"/></material>
    </visual>
  </link>
  <!-- flange: DH d6 = 0.0922 m; z points out of the flange -->
  <joint name="wrist_3-tool0" type="fixed">
    <parent link="wrist_3_link"/>
    <child link="tool0"/>
    <origin xyz="0 0 0.0922" rpy="0 0 0"/>
  </joint>
  <link name="tool0"/>
  <!-- force-torque sensor on the flange (37.5 mm high, 0.3 kg like a Robotiq FT 150) -->
  <joint name="tool0-sensor_link" type="fixed">
    <parent link="tool0"/>
    <child link="sensor_link"/>
    <origin xyz="0 0 0.0375" rpy="0 0 0"/>
  </joint>
  <link name="sensor_link">
    <inertial>
      <origin xyz="0 0 -0.01875" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.00015515625" ixy="0" ixz="0" iyy="0.00015515625" iyz="0" izz="0.00024"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.01875" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.0375"/></geometry>
      <material name="grey"><color rgba="0.75 0.75 0.78 1"/></material>
    </visual>
  </link>
  <!-- tool centre point of a 150 mm rod tool (0.5 kg) -->
  <joint name="sensor_link-tcp" type="fixed">
    <parent link="sensor_link"/>
    <child link="tcp"/>
    <origin xyz="0 0 0.15" rpy="0 0 0"/>
  </joint>
  <link name="tcp">
    <inertial>
      <origin xyz="0 0 -0.075" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.0009656249999999999" ixy="0" ixz="0" iyy="0.0009656249999999999" iyz="0" izz="5.625e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.075" rpy="0 0 0"/>
      <geometry><cylinder radius="0.015" length="0.15"/></geometry>
      <material name="grey"><color rgba="0.75 0.75 0.78 1"/></material>
    </visual>
  </link>
</robot>
