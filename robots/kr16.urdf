<?xml version="1.0"?>
<!-- Written for fdcc by robots/generate_urdfs.py; do not edit by hand. -->
<!-- KUKA KR 16-2: dimensions, ranges and speeds from the KUKA datasheet; masses -->
<!-- summing to the 235 kg of the paper's Table I; tensors as solid cylinders. -->
<robot name="kr16">
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.15" rpy="0 0 0"/>
      <mass value="52.0"/>
      <inertia ixx="1.5599999999999998" ixy="0" ixz="0" iyy="1.5599999999999998" iyz="0" izz="2.34"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.15" rpy="0 0 0"/>
      <geometry><cylinder radius="0.3" length="0.3"/></geometry>
      <material name="grey"><color rgba="0.75 0.75 0.78 1"/></material>
    </visual>
  </link>
  <joint name="joint_a1" type="revolute">
    <parent link="base_link"/>
    <child link="link_1"/>
    <origin xyz="0 0 0.675" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-3.2288591161895095" upper="3.2288591161895095" velocity="3.490658503988659" effort="1000"/>
  </joint>
  <link name="link_1">
    <inertial>
      <origin xyz="0.05 0 -0.2" rpy="0 0 0"/>
      <mass value="80.0"/>
      <inertia ixx="2.316666666666667" ixy="0" ixz="0" iyy="2.316666666666667" iyz="0" izz="2.5"/>
    </inertial>
    <visual>
      <origin xyz="0.05 0 -0.2" rpy="0 0 0"/>
      <geometry><cylinder radius="0.25" length="0.4"/></geometry>
      <material name="grey"><color rgba="0.75 0.75 0.78 1"/></material>
    </visual>
  </link>
  <joint name="joint_a2" type="revolute">
    <parent link="link_1"/>
    <child link="link_2"/>
    <origin xyz="0.26 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.1344640137963142" upper="2.181661564992912" velocity="3.490658503988659" effort="1000"/>
  </joint>
  <link name="link_2">
    <inertial>
      <origin xyz="0 0 0.34" rpy="0 0 0"/>
      <mass value="55.0"/>
      <inertia ixx="2.3173333333333335" ixy="0" ixz="0" iyy="2.3173333333333335" iyz="0" izz="0.39599999999999996"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.34" rpy="0 0 0"/>
      <geometry><cylinder radius="0.12" length="0.68"/></geometry>
      <material name="grey"><color rgba="0.75 0.75 0.78 1"/></material>
    </visual>
  </link>
  <joint name="joint_a3" type="revolute">
    <parent link="link_2"/>
    <child link="link_3"/>
    <origin xyz="0 0 0.68" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.839724354387525" upper="1.117010721276371" velocity="3.4033920413889427" effort="1000"/>
  </joint>
  <link name="link_3">
    <inertial>
      <origin xyz="0.1 0 0.035" rpy="0 1.5707963267948966 0"/>
      <mass value="30.0"/>
      <inertia ixx="0.33299999999999996" ixy="0" ixz="0" iyy="0.33299999999999996" iyz="0" izz="0.216"/>
    </inertial>
    <visual>
      <origin xyz="0.1 0 0.035" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.12" length="0.3"/></geometry>
      <material name="grey"><color rgba="0.75 0.75 0.78 1"/></material>
    </visual>
  </link>
  <joint name="joint_a4" type="revolute">
    <parent link="link_3"/>
    <child link="link_4"/>
    <origin xyz="0 0 0.035" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-6.1086523819801535" upper="6.1086523819801535" velocity="6.457718232379019" effort="1000"/>
  </joint>
  <link name="link_4">
    <inertial>
      <origin xyz="0.35 0 0" rpy="0 1.5707963267948966 0"/>
      <mass value="12.0"/>
      <inertia ixx="0.2692" ixy="0" ixz="0" iyy="0.2692" iyz="0" izz="0.038400000000000004"/>
    </inertial>
    <visual>
      <origin xyz="0.35 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.08" length="0.5"/></geometry>
      <material name="grey"><color rgba="0.75 0.75 0.78 1"/></material>
    </visual>
  </link>
  <joint name="joint_a5" type="revolute">
    <parent link="link_4"/>
    <child link="link_5"/>
    <origin xyz="0.67 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.2689280275926285" upper="2.2689280275926285" velocity="5.410520681182422" effort="1000"/>
  </joint>
  <link name="link_5">
    <inertial>
      <origin xyz="0.05 0 0" rpy="-1.5707963267948966 0 0"/>
      <mass value="5.0"/>
      <inertia ixx="0.0105" ixy="0" ixz="0" iyy="0.0105" iyz="0" izz="0.009"/>
    </inertial>
    <visual>
      <origin xyz="0.05 0 0" rpy="-1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.06" length="0.12"/></geometry>
      <material name="grey"><color rgba="0.75 0.75 0.78 1"/></material>
    </visual>
  </link>
  <joint name="joint_a6" type="revolute">
    <parent link="link_5"/>
    <child link="link_6"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-6.1086523819801535" upper="6.1086523819801535" velocity="10.64650843716541" effort="1000"/>
  </joint>
  <link name="link_6">
    <inertial>
      <origin xyz="0.14 0 0" rpy="0 1.5707963267948966 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.0007000000000000001" ixy="0" ixz="0" iyy="0.0007000000000000001" iyz="0" izz="0.0012500000000000002"/>
    </inertial>
    <visual>
      <origin xyz="0.14 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.05" length="0.03"/></geometry>
      <material name="grey"><color rgba="0.75 0.75 0.78 1"/></material>
    </visual>
  </link>
  <!-- flange 158 mm beyond the wrist centre; z out of the flange (REP 199) -->
  <joint name="link_6-tool0" type="fixed">
    <parent link="link_6"/>
    <child link="tool0"/>
    <origin xyz="0.158 0 0" rpy="0 1.5707963267948966 0"/>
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
