<?xml version="1.0"?>
<!-- Everything the URDF importer must get right: prismatic joints, fixed joints
     between moving ones, rotated and offset origins, non-unit and negative axes,
     inertial frames rotated and offset from the link frame, an off-chain branch. -->
<robot name="tricky">
  <link name="world"/>
  <joint name="mount" type="fixed"><parent link="world"/><child link="base_link"/><origin xyz="0.1 0.2 0.3" rpy="0.1 0.2 0.3"/></joint>
  <link name="base_link"><inertial><mass value="5"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <joint name="slide" type="prismatic"><parent link="base_link"/><child link="carriage"/>
    <origin xyz="0 0 0.2" rpy="0 0.3 0"/><axis xyz="2 0 0"/><limit lower="-0.5" upper="0.5" velocity="1" effort="100"/></joint>
  <link name="carriage"><inertial><origin xyz="0.05 0.02 -0.01" rpy="0.4 -0.2 0.9"/><mass value="3"/>
    <inertia ixx="0.05" ixy="0.002" ixz="-0.001" iyy="0.04" iyz="0.003" izz="0.03"/></inertial></link>
  <joint name="twist" type="revolute"><parent link="carriage"/><child link="arm1"/>
    <origin xyz="0.1 0 0.05" rpy="0.5 0 -0.4"/><axis xyz="0 -3 0"/><limit lower="-2" upper="2" velocity="2" effort="50"/></joint>
  <link name="arm1"><inertial><origin xyz="0.2 0 0" rpy="0 1.5707963267948966 0"/><mass value="2"/>
    <inertia ixx="0.03" ixy="0" ixz="0" iyy="0.03" iyz="0" izz="0.004"/></inertial></link>
  <joint name="bracket" type="fixed"><parent link="arm1"/><child link="bracket_link"/><origin xyz="0.4 0.02 0" rpy="0 0 0.7"/></joint>
  <link name="bracket_link"><inertial><origin xyz="0.01 0.01 0.01" rpy="0.3 0.3 0.3"/><mass value="0.7"/>
    <inertia ixx="0.002" ixy="0.0001" ixz="0" iyy="0.003" iyz="0" izz="0.001"/></inertial></link>
  <joint name="lift" type="prismatic"><parent link="bracket_link"/><child link="rod"/>
    <origin xyz="0 0 0.1" rpy="-0.2 0.1 0"/><axis xyz="0.3 0.4 -1.2"/><limit lower="-0.1" upper="0.3" velocity="0.5" effort="100"/></joint>
  <link name="rod"><inertial><origin xyz="0 0 0.1" rpy="0 0 0"/><mass value="1.2"/>
    <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.001"/></inertial></link>
  <joint name="wrist" type="continuous"><parent link="rod"/><child link="hand"/>
    <origin xyz="0 0.05 0.2" rpy="1.0 -0.5 0.2"/><axis xyz="1 1 1"/></joint>
  <link name="hand"><inertial><origin xyz="0.03 -0.02 0.05" rpy="-0.6 0.2 1.1"/><mass value="0.8"/>
    <inertia ixx="0.004" ixy="-0.0003" ixz="0.0002" iyy="0.005" iyz="0.0001" izz="0.003"/></inertial></link>
  <joint name="hand-tool" type="fixed"><parent link="hand"/><child link="tool"/><origin xyz="0.05 0 0.12" rpy="0 0.4 0"/></joint>
  <link name="tool"><inertial><origin xyz="0 0 0.02"/><mass value="0.2"/>
    <inertia ixx="0.0002" ixy="0" ixz="0" iyy="0.0002" iyz="0" izz="0.0001"/></inertial></link>
  <joint name="branch" type="revolute"><parent link="arm1"/><child link="off_chain"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" velocity="1" effort="1"/></joint>
  <link name="off_chain"><inertial><mass value="100"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
</robot>
