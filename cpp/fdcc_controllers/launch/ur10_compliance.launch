<!-- Starts an FDCC controller in a running ros_control cell (a UR10 driver
     with its controller_manager, robot_description loaded):
       roslaunch fdcc_controllers ur10_compliance.launch
       roslaunch fdcc_controllers ur10_compliance.launch controller:=cartesian_force_controller
     Stop the driver's trajectory controller first: both claim the joints. -->
<launch>
  <arg name="controller" default="cartesian_compliance_controller"/>
  <arg name="config" default="$(find fdcc_controllers)/config/ur10_controllers.yaml"/>
  <rosparam command="load" file="$(arg config)"/>
  <node name="fdcc_controller_spawner" pkg="controller_manager" type="spawner" args="$(arg controller)"
        output="screen"/>
</launch>
