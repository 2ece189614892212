<?xml version="1.0"?>
<package format="3">
  <name>controller_manager_msgs</name>
  <version>0.20.0</version>
  <description>Test stand-in for ros_control's controller_manager_msgs (fdcc tests only).</description>
  <maintainer email="fdcc-maintainers@users.noreply.github.com">fdcc maintainers</maintainer>
  <license>Apache-2.0</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>message_runtime</depend>
</package>
