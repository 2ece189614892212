# controller_manager_msgs/ControllerState.msg (ros_control noetic): the published fields, for the md5sum.
string name
string state
string type
controller_manager_msgs/HardwareInterfaceResources[] claimed_resources
