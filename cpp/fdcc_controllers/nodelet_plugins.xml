<library path="lib/libfdcc_compliance_nodelet">
  <class name="fdcc_controllers/ComplianceNodelet" type="fdcc_controllers::ComplianceNodelet" base_class_type="nodelet::Nodelet">
    <description>FDCC for cells without ros_control: joint_states in, joint position commands out.</description>
  </class>
</library>
