<?xml version="1.0"?>
<package format="3">
  <name>controller_manager</name>
  <version>0.20.0</version>
  <description>Test stand-in for ros_control's controller_manager (fdcc tests only).</description>
  <maintainer email="fdcc-maintainers@users.noreply.github.com">fdcc maintainers</maintainer>
  <license>Apache-2.0</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>controller_interface</depend>
  <depend>controller_manager_msgs</depend>
  <exec_depend>rospy</exec_depend>
</package>
