<!-- FDCC for a UR10 cell without ros_control: a nodelet manager with
     fdcc_controllers/ComplianceNodelet reading /joint_states and commanding the
     driver's trajectory topic. robot_description must be loaded.
       roslaunch fdcc_controllers ur10_nodelet.launch command_topic:=/pos_joint_traj_controller/command
     Targets go to /fdcc/target_frame, sensor data to /fdcc/ft_sensor_wrench. -->
<launch>
  <arg name="manager" default="fdcc_manager"/>
  <arg name="command_topic" default="command"/>
  <arg name="config" default="$(find fdcc_controllers)/config/ur10_nodelet.yaml"/>
  <node pkg="nodelet" type="nodelet" name="$(arg manager)" args="manager" output="screen"/>
  <node pkg="nodelet" type="nodelet" name="fdcc" args="load fdcc_controllers/ComplianceNodelet $(arg manager)"
        output="screen">
    <rosparam command="load" file="$(arg config)"/>
    <param name="command_topic" value="$(arg command_topic)"/>
  </node>
</launch>
