<?xml version="1.0"?>
<!-- Written for fdcc by robots/generate_urdfs.py; do not edit by hand. -->
<!-- A 7-DoF test arm with the segment lengths of a KUKA LBR iiwa 7. -->
<robot name="arm7">
  <link name="base_link"/>
  <joint name="j1" type="revolute">
    <parent link="base_link"/>
    <child link="l1"/>
    <origin xyz="0 0 0.36" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" velocity="1.7453292519943295" effort="100"/>
  </joint>
  <link name="l1">
    <inertial>
      <origin xyz="0 0.01 0.1" rpy="0 0 0"/>
      <mass value="4.0"/>
      <inertia ixx="0.01693333333333334" ixy="0" ixz="0" iyy="0.01693333333333334" iyz="0" izz="0.0072"/>
    </inertial>
    <visual>
      <origin xyz="0 0.01 0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.2"/></geometry>
      <material name="grey"><color rgba="0.75 0.75 0.78 1"/></material>
    </visual>
  </link>
  <joint name="j2" type="revolute">
    <parent link="l1"/>
    <child link="l2"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" velocity="1.7453292519943295" effort="100"/>
  </joint>
  <link name="l2">
    <inertial>
      <origin xyz="0 0.01 0.1" rpy="0 0 0"/>
      <mass value="4.0"/>
      <inertia ixx="0.01693333333333334" ixy="0" ixz="0" iyy="0.01693333333333334" iyz="0" izz="0.0072"/>
    </inertial>
    <visual>
      <origin xyz="0 0.01 0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.2"/></geometry>
      <material name="grey"><color rgba="0.75 0.75 0.78 1"/></material>
    </visual>
  </link>
  <joint name="j3" type="revolute">
    <parent link="l2"/>
    <child link="l3"/>
    <origin xyz="0 0 0.21" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" velocity="1.7453292519943295" effort="100"/>
  </joint>
  <link name="l3">
    <inertial>
      <origin xyz="0 0.01 0.1" rpy="0 0 0"/>
      <mass value="3.0"/>
      <inertia ixx="0.012700000000000003" ixy="0" ixz="0" iyy="0.012700000000000003" iyz="0" izz="0.0054"/>
    </inertial>
    <visual>
      <origin xyz="0 0.01 0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.2"/></geometry>
      <material name="grey"><color rgba="0.75 0.75 0.78 1"/></material>
    </visual>
  </link>
  <joint name="j4" type="revolute">
    <parent link="l3"/>
    <child link="l4"/>
    <origin xyz="0 0 0.21" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" velocity="1.7453292519943295" effort="100"/>
  </joint>
  <link name="l4">
    <inertial>
      <origin xyz="0 0.01 0.1" rpy="0 0 0"/>
      <mass value="2.7"/>
      <inertia ixx="0.011430000000000003" ixy="0" ixz="0" iyy="0.011430000000000003" iyz="0" izz="0.004860000000000001"/>
    </inertial>
    <visual>
      <origin xyz="0 0.01 0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.2"/></geometry>
      <material name="grey"><color rgba="0.75 0.75 0.78 1"/></material>
    </visual>
  </link>
  <joint name="j5" type="revolute">
    <parent link="l4"/>
    <child link="l5"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" velocity="1.7453292519943295" effort="100"/>
  </joint>
  <link name="l5">
    <inertial>
      <origin xyz="0 0.01 0.1" rpy="0 0 0"/>
      <mass value="1.7"/>
      <inertia ixx="0.007196666666666668" ixy="0" ixz="0" iyy="0.007196666666666668" iyz="0" izz="0.00306"/>
    </inertial>
    <visual>
      <origin xyz="0 0.01 0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.2"/></geometry>
      <material name="grey"><color rgba="0.75 0.75 0.78 1"/></material>
    </visual>
  </link>
  <joint name="j6" type="revolute">
    <parent link="l5"/>
    <child link="l6"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" velocity="1.7453292519943295" effort="100"/>
  </joint>
  <link name="l6">
    <inertial>
      <origin xyz="0 0.01 0.1" rpy="0 0 0"/>
      <mass value="1.8"/>
      <inertia ixx="0.007620000000000002" ixy="0" ixz="0" iyy="0.007620000000000002" iyz="0" izz="0.00324"/>
    </inertial>
    <visual>
      <origin xyz="0 0.01 0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.2"/></geometry>
      <material name="grey"><color rgba="0.75 0.75 0.78 1"/></material>
    </visual>
  </link>
  <joint name="j7" type="revolute">
    <parent link="l6"/>
    <child link="l7"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0543261909900767" upper="3.0543261909900767" velocity="1.7453292519943295" effort="100"/>
  </joint>
  <link name="l7">
    <inertial>
      <origin xyz="0 0.01 0.1" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.0012700000000000003" ixy="0" ixz="0" iyy="0.0012700000000000003" iyz="0" izz="0.00054"/>
    </inertial>
    <visual>
      <origin xyz="0 0.01 0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.2"/></geometry>
      <material name="grey"><color rgba="0.75 0.75 0.78 1"/></material>
    </visual>
  </link>
  <joint name="l7-tool0" type="fixed">
    <parent link="l7"/>
    <child link="tool0"/>
    <origin xyz="0 0 0.126" rpy="0 0 0"/>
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
