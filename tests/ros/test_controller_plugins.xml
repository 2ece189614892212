<library path="lib/libfdcc_test_controllers">
  <class name="fdcc_ros_tests/HoldPositionController" type="fdcc_ros_tests::HoldPositionController" base_class_type="controller_interface::ControllerBase">
    <description>Holds the joints where they were at its start: a driver's own joint controller, in the spawner tests.</description>
  </class>
</library>
