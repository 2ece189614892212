<?xml version="1.0"?>
<package format="3">
  <name>fdcc_plugin_probe</name>
  <version>0.1.0</version>
  <description>Loads every fdcc_controllers controller plugin through pluginlib (package tests only).</description>
  <maintainer email="fdcc-maintainers@users.noreply.github.com">fdcc maintainers</maintainer>
  <license>Apache-2.0</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>pluginlib</depend>
  <depend>controller_interface</depend>
  <depend>fdcc_controllers</depend>
</package>
