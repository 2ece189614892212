# controller_manager_msgs/HardwareInterfaceResources.msg (ros_control noetic): the published fields, for the md5sum.
string hardware_interface
string[] resources
