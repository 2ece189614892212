<!-- FDCC on a Universal Robots e-series arm with ur_robot_driver (start it first: roslaunch ur_robot_driver ur10e_bringup.launch robot_ip:=...)
       roslaunch fdcc_controllers ur_e_series.launch
       roslaunch fdcc_controllers ur_e_series.launch controller:=cartesian_force_controller
     The controller is loaded stopped; docs/drivers.md has the switch_controller call. -->
<launch>
  <arg name="controller" default="cartesian_compliance_controller"/>
  <arg name="config" default="$(find fdcc_controllers)/config/ur_e_series_controllers.yaml"/>
  <include file="$(find fdcc_controllers)/launch/load_stopped.launch">
    <arg name="config" value="$(arg config)"/>
    <arg name="controller" value="$(arg controller)"/>
    <arg name="ns" value="/"/>
  </include>
</launch>
