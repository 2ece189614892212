<?xml version="1.0"?>
<!-- Written for fdcc by robots/generate_urdfs.py; do not edit by hand. -->
<!-- Schunk LWA 4P: lengths from the Schunk datasheet (205/350/305 mm) and the -->
<!-- 730 mm reach of the paper's Table I; +-170 deg and 72 deg/s per ERB module; -->
<!-- masses summing to about the 15 kg of Table I; tensors as solid cylinders. -->
<robot name="lwa4p">
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.006837500000000001" ixy="0" ixz="0" iyy="0.006837500000000001" iyz="0" izz="0.0036750000000000003"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.07" length="0.2"/></geometry>
      <material name="grey"><color rgba="0.75 0.75 0.78 1"/></material>
    </visual>
  </link>
  <joint name="arm_1_joint" type="revolute">
    <parent link="base_link"/>
    <child link="arm_1_link"/>
    <origin xyz="0 0 0.205" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" velocity="1.2566370614359172" effort="216"/>
  </joint>
  <link name="arm_1_link">
    <inertial>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <mass value="3.6"/>
      <inertia ixx="0.006240000000000002" ixy="0" ixz="0" iyy="0.006240000000000002" iyz="0" izz="0.00648"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.1"/></geometry>
      <material name="grey"><color rgba="0.75 0.75 0.78 1"/></material>
    </visual>
  </link>
  <joint name="arm_2_joint" type="revolute">
    <parent link="arm_1_link"/>
    <child link="arm_2_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" velocity="1.2566370614359172" effort="216"/>
  </joint>
  <link name="arm_2_link">
    <inertial>
      <origin xyz="0 0 0.175" rpy="0 0 0"/>
      <mass value="3.2"/>
      <inertia ixx="0.03466666666666666" ixy="0" ixz="0" iyy="0.03466666666666666" iyz="0" izz="0.004000000000000001"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.175" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.35"/></geometry>
      <material name="grey"><color rgba="0.75 0.75 0.78 1"/></material>
    </visual>
  </link>
  <joint name="arm_3_joint" type="revolute">
    <parent link="arm_2_link"/>
    <child link="arm_3_link"/>
    <origin xyz="0 0 0.35" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" velocity="1.2566370614359172" effort="81"/>
  </joint>
  <link name="arm_3_link">
    <inertial>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <mass value="2.4"/>
      <inertia ixx="0.0035" ixy="0" ixz="0" iyy="0.0035" iyz="0" izz="0.0030000000000000005"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.1"/></geometry>
      <material name="grey"><color rgba="0.75 0.75 0.78 1"/></material>
    </visual>
  </link>
  <joint name="arm_4_joint" type="revolute">
    <parent link="arm_3_link"/>
    <child link="arm_4_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" velocity="1.2566370614359172" effort="81"/>
  </joint>
  <link name="arm_4_link">
    <inertial>
      <origin xyz="0 0 0.15" rpy="0 0 0"/>
      <mass value="2.2"/>
      <inertia ixx="0.01816833333333333" ixy="0" ixz="0" iyy="0.01816833333333333" iyz="0" izz="0.0022275"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.15" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.305"/></geometry>
      <material name="grey"><color rgba="0.75 0.75 0.78 1"/></material>
    </visual>
  </link>
  <joint name="arm_5_joint" type="revolute">
    <parent link="arm_4_link"/>
    <child link="arm_5_link"/>
    <origin xyz="0 0 0.305" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" velocity="1.2566370614359172" effort="20"/>
  </joint>
  <link name="arm_5_link">
    <inertial>
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <mass value="1.4"/>
      <inertia ixx="0.0014554166666666665" ixy="0" ixz="0" iyy="0.0014554166666666665" iyz="0" izz="0.0014175"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.08"/></geometry>
      <material name="grey"><color rgba="0.75 0.75 0.78 1"/></material>
    </visual>
  </link>
  <joint name="arm_6_joint" type="revolute">
    <parent link="arm_5_link"/>
    <child link="arm_6_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" velocity="1.2566370614359172" effort="20"/>
  </joint>
  <link name="arm_6_link">
    <inertial>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.00042" ixy="0" ixz="0" iyy="0.00042" iyz="0" izz="0.00048"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.06"/></geometry>
      <material name="grey"><color rgba="0.75 0.75 0.78 1"/></material>
    </visual>
  </link>
  <!-- flange 75 mm beyond the wrist -->
  <joint name="arm_6-tool0" type="fixed">
    <parent link="arm_6_link"/>
    <child link="tool0"/>
    <origin xyz="0 0 0.075" rpy="0 0 0"/>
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
