<!-- FDCC on a Universal Robots CB3 arm with ur_robot_driver and an external force-torque sensor (start the driver first: roslaunch ur_robot_driver ur10_bringup.launch robot_ip:=...)
       roslaunch fdcc_controllers ur_cb3.launch
       roslaunch fdcc_controllers ur_cb3.launch controller:=cartesian_force_controller
     The controller is loaded stopped; docs/drivers.md has the switch_controller call. -->
<launch>
  <arg name="controller" default="cartesian_compliance_controller"/>
  <arg name="config" default="$(find fdcc_controllers)/config/ur_cb3_controllers.yaml"/>
  <include file="$(find fdcc_controllers)/launch/load_stopped.launch">
    <arg name="config" value="$(arg config)"/>
    <arg name="controller" value="$(arg controller)"/>
    <arg name="ns" value="/"/>
  </include>
</launch>
