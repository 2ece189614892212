<library path="lib/libfdcc_controllers">
  <class name="fdcc_controllers/CartesianComplianceController" type="fdcc_controllers::CartesianComplianceController" base_class_type="controller_interface::ControllerBase">
    <description>FDCC compliance: target pose, force-torque sensor and target wrench, on a PositionJointInterface.</description>
  </class>
  <class name="fdcc_controllers/CartesianMotionController" type="fdcc_controllers::CartesianMotionController" base_class_type="controller_interface::ControllerBase">
    <description>FDCC motion: follows target_frame without a sensor, on a PositionJointInterface.</description>
  </class>
  <class name="fdcc_controllers/CartesianForceController" type="fdcc_controllers::CartesianForceController" base_class_type="controller_interface::ControllerBase">
    <description>FDCC force: target wrench against the sensor, no spring, on a PositionJointInterface.</description>
  </class>
  <class name="fdcc_controllers/VelocityCartesianComplianceController" type="fdcc_controllers::VelocityCartesianComplianceController" base_class_type="controller_interface::ControllerBase">
    <description>FDCC compliance on a VelocityJointInterface.</description>
  </class>
  <class name="fdcc_controllers/VelocityCartesianMotionController" type="fdcc_controllers::VelocityCartesianMotionController" base_class_type="controller_interface::ControllerBase">
    <description>FDCC motion on a VelocityJointInterface.</description>
  </class>
  <class name="fdcc_controllers/VelocityCartesianForceController" type="fdcc_controllers::VelocityCartesianForceController" base_class_type="controller_interface::ControllerBase">
    <description>FDCC force on a VelocityJointInterface.</description>
  </class>
</library>
