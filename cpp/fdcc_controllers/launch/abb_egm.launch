<!-- FDCC on a six-axis ABB arm with abb_robot_driver's EGM hardware interface (start it first; its controller manager is /egm/controller_manager)
       roslaunch fdcc_controllers abb_egm.launch
       roslaunch fdcc_controllers abb_egm.launch controller:=cartesian_force_controller
     The controller is loaded stopped; docs/drivers.md has the switch_controller call. -->
<launch>
  <arg name="controller" default="cartesian_compliance_controller"/>
  <arg name="config" default="$(find fdcc_controllers)/config/abb_egm_controllers.yaml"/>
  <include file="$(find fdcc_controllers)/launch/load_stopped.launch">
    <arg name="config" value="$(arg config)"/>
    <arg name="controller" value="$(arg controller)"/>
    <arg name="ns" value="egm"/>
  </include>
</launch>
