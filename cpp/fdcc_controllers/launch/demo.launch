<!-- The simulated UR10 cell, to watch and steer FDCC before a real robot moves:
       roslaunch fdcc_controllers demo.launch            (rviz:=false: headless)
     Drag the orange target in RViz and the tool follows; push the tool:
       rostopic pub -1 /sim_robot/push geometry_msgs/WrenchStamped '{header: {frame_id: base_link}, wrench: {force: {x: 20}}}'
     and it gives way (stiffness 500 N/m: 40 mm); an empty wrench lets go. Also:
       rostopic pub -r 20 /fdcc/target_twist geometry_msgs/TwistStamped '{twist: {linear: {z: 0.05}}}'
       rosservice call /target_handle/reset    (target and handle back at the tool)
     No ros_control needed: the nodelet of ur10_nodelet.launch commands
     sim_robot (servo lag 10 ms, a force-torque sensor on sensor_link). -->
<launch>
  <arg name="rviz" default="true"/>
  <arg name="urdf" default="$(find fdcc_controllers)/urdf/ur10.urdf"/>
  <param name="robot_description" textfile="$(arg urdf)"/>

  <include file="$(find fdcc_controllers)/launch/ur10_nodelet.launch"/>
  <!-- Livelier than the cell defaults: near-critical damping, so that a drag
       is followed within about 0.5 s. -->
  <rosparam ns="fdcc">
    damping: {trans_x: 90, trans_y: 90, trans_z: 90, rot_x: 3, rot_y: 3, rot_z: 3}
  </rosparam>

  <node pkg="fdcc_controllers" type="sim_robot" name="sim_robot" output="screen">
    <rosparam>
      joints: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
      q0: [0.3, -1.3, 1.7, -1.9, -1.57, 0.4]
      command_topic: /fdcc/command
      ft_frame: sensor_link
    </rosparam>
    <remap from="ft_sensor_wrench" to="/fdcc/ft_sensor_wrench"/>
  </node>
  <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher"/>
  <node pkg="nodelet" type="nodelet" name="target_handle" args="load fdcc_controllers/TargetHandle fdcc_manager"
        output="screen">
    <param name="controller_ns" value="/fdcc"/>
  </node>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find fdcc_controllers)/rviz/demo.rviz"/>
</launch>
