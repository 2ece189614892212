<!-- FDCC on a KUKA arm with kuka_rsi_hw_interface (start it first: roslaunch kuka_rsi_hw_interface test_hardware_interface.launch, or your cell's bringup)
       roslaunch fdcc_controllers kuka_rsi.launch
       roslaunch fdcc_controllers kuka_rsi.launch controller:=cartesian_force_controller
     The controller is loaded stopped; docs/drivers.md has the switch_controller call. -->
<launch>
  <arg name="controller" default="cartesian_compliance_controller"/>
  <arg name="config" default="$(find fdcc_controllers)/config/kuka_rsi_controllers.yaml"/>
  <include file="$(find fdcc_controllers)/launch/load_stopped.launch">
    <arg name="config" value="$(arg config)"/>
    <arg name="controller" value="$(arg controller)"/>
    <arg name="ns" value="/"/>
  </include>
</launch>
