<?xml version="1.0"?>
<package format="3">
  <name>control_msgs</name>
  <version>1.5.2</version>
  <description>Test stand-in for control_msgs (FollowJointTrajectory, JointTolerance; fdcc tests only).</description>
  <maintainer email="fdcc-maintainers@users.noreply.github.com">fdcc maintainers</maintainer>
  <license>Apache-2.0</license>
  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <depend>actionlib_msgs</depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>trajectory_msgs</depend>
  <depend>message_runtime</depend>
</package>
