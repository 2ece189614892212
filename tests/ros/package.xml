<?xml version="1.0"?>
<package format="3">
  <name>fdcc_ros_tests</name>
  <version>0.1.0</version>
  <description>rostest integration tests of fdcc_controllers (staged in the build tree only).</description>
  <maintainer email="fdcc-maintainers@users.noreply.github.com">fdcc maintainers</maintainer>
  <license>Apache-2.0</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>fdcc_controllers</depend>
  <depend>controller_interface</depend>
  <depend>controller_manager</depend>
  <test_depend>rostest</test_depend>
  <export>
    <controller_interface plugin="${prefix}/test_controller_plugins.xml"/>
  </export>
</package>
