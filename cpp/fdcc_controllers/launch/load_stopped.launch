<!-- Loads an FDCC controller YAML into a driver's controller manager and
     the controller into it, stopped: the driver's own trajectory
     controller claims the joints until a switch_controller call hands them
     over (docs/drivers.md). The driver presets include this. -->
<launch>
  <arg name="config"/>
  <arg name="controller" default="cartesian_compliance_controller"/>
  <!-- The namespace of the driver's controller manager ("/" for /controller_manager). -->
  <arg name="ns" default="/"/>
  <group ns="$(arg ns)">
    <rosparam command="load" file="$(arg config)"/>
    <node name="fdcc_spawner" pkg="controller_manager" type="spawner" args="--stopped $(arg controller)"
          output="screen"/>
  </group>
</launch>
