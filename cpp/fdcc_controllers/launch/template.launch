<!-- FDCC on a ros_control driver of your own (change the names in config/template_controllers.yaml first)
       roslaunch fdcc_controllers template.launch
       roslaunch fdcc_controllers template.launch controller:=cartesian_force_controller
     The controller is loaded stopped; docs/drivers.md has the switch_controller call. -->
<launch>
  <arg name="controller" default="cartesian_compliance_controller"/>
  <arg name="config" default="$(find fdcc_controllers)/config/template_controllers.yaml"/>
  <include file="$(find fdcc_controllers)/launch/load_stopped.launch">
    <arg name="config" value="$(arg config)"/>
    <arg name="controller" value="$(arg controller)"/>
    <arg name="ns" value="/"/>
  </include>
</launch>
