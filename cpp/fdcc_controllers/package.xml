<?xml version="1.0"?>
<package format="3">
  <name>fdcc_controllers</name>
  <version>0.1.0</version>
  <description>
    Forward Dynamics Compliance Control (Scherzinger et al., IROS 2017) for
    position- and velocity-controlled arms: ros_control controller plugins
    (with the FZI cartesian_controllers' parameter names) and a nodelet for cells
    without ros_control, over the fdcc C library; an RViz target handle and
    a simulated UR10 cell to watch it in (launch/demo.launch).
  </description>
  <maintainer email="fdcc-maintainers@users.noreply.github.com">fdcc maintainers</maintainer>
  <license>Apache-2.0</license>

  <buildtool_depend>catkin</buildtool_depend>

  <depend>actionlib</depend>
  <depend>control_msgs</depend>
  <depend>controller_interface</depend>
  <depend>hardware_interface</depend>
  <depend>diagnostic_updater</depend>
  <depend>dynamic_reconfigure</depend>
  <depend>geometry_msgs</depend>
  <depend>interactive_markers</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <depend>roscpp</depend>
  <depend>sensor_msgs</depend>
  <depend>std_msgs</depend>
  <depend>std_srvs</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>trajectory_msgs</depend>
  <depend>visualization_msgs</depend>

  <!-- launch/ur10_compliance.launch runs its spawner. -->
  <exec_depend>controller_manager</exec_depend>
  <exec_depend>robot_state_publisher</exec_depend>
  <exec_depend>rviz</exec_depend>

  <export>
    <controller_interface plugin="${prefix}/controller_plugins.xml"/>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
