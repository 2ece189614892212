# control_msgs/JointTolerance (control_msgs 1.5): the published fields, for the md5sum. 0: unspecified (the server's default); -1: no limit.
string name
float64 position
float64 velocity
float64 acceleration
