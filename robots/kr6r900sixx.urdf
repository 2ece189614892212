<?xml version="1.0"?>
<!-- Written for fdcc by robots/generate_driver_urdfs.py; do not edit by hand. -->
<!-- KUKA KR 6 R900 sixx with kuka_kr6_support's names and kinematics -->
<!-- (kuka_experimental, kr6r900sixx_macro.xacro); kinematics only, no inertias. -->
<robot name="kuka_kr6r900sixx">
  <link name="base_link"/>
  <link name="base"/>
  <joint name="base_link-base" type="fixed">
    <parent link="base_link"/>
    <child link="base"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="link_1"/>
  <joint name="joint_a1" type="revolute">
    <parent link="base_link"/>
    <child link="link_1"/>
    <origin xyz="0 0 0.4" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" velocity="6.283185307179586" effort="0.0"/>
  </joint>
  <link name="link_2"/>
  <joint name="joint_a2" type="revolute">
    <parent link="link_1"/>
    <child link="link_2"/>
    <origin xyz="0.025 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.3161255787892263" upper="0.7853981633974483" velocity="5.235987755982989" effort="0.0"/>
  </joint>
  <link name="link_3"/>
  <joint name="joint_a3" type="revolute">
    <parent link="link_2"/>
    <child link="link_3"/>
    <origin xyz="0.455 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0943951023931953" upper="2.722713633111154" velocity="6.283185307179586" effort="0.0"/>
  </joint>
  <link name="link_4"/>
  <joint name="joint_a4" type="revolute">
    <parent link="link_3"/>
    <child link="link_4"/>
    <origin xyz="0 0 0.035" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-3.2288591161895095" upper="3.2288591161895095" velocity="6.649704450098396" effort="0.0"/>
  </joint>
  <link name="link_5"/>
  <joint name="joint_a5" type="revolute">
    <parent link="link_4"/>
    <child link="link_5"/>
    <origin xyz="0.42 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" velocity="6.771877497737998" effort="0.0"/>
  </joint>
  <link name="link_6"/>
  <joint name="joint_a6" type="revolute">
    <parent link="link_5"/>
    <child link="link_6"/>
    <origin xyz="0.08 0 0" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-6.1086523819801535" upper="6.1086523819801535" velocity="10.733774899765127" effort="0.0"/>
  </joint>
  <link name="flange"/>
  <joint name="joint_a6-flange" type="fixed">
    <parent link="link_6"/>
    <child link="flange"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="tool0"/>
  <joint name="flange-tool0" type="fixed">
    <parent link="flange"/>
    <child link="tool0"/>
    <origin xyz="0 0 0" rpy="0 1.5707963267948966 0"/>
  </joint>
</robot>
