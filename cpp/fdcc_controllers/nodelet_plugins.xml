<class_libraries>
  <library path="lib/libfdcc_compliance_nodelet">
    <class name="fdcc_controllers/ComplianceNodelet" type="fdcc_controllers::ComplianceNodelet" base_class_type="nodelet::Nodelet">
      <description>FDCC for cells without ros_control: joint_states in, joint position commands out.</description>
    </class>
  </library>
  <library path="lib/libfdcc_target_handle">
    <class name="fdcc_controllers/TargetHandle" type="fdcc_controllers::TargetHandle" base_class_type="nodelet::Nodelet">
      <description>A draggable RViz interactive marker at the controller's current pose that publishes its target_frame.</description>
    </class>
  </library>
</class_libraries>
