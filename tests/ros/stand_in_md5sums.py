"""The tests' stand-in message packages (tests/ros_control_api,
tests/control_msgs_api) carry the real packages' md5sums: a field changed,
dropped or retyped while copying the published definitions would change
them, and a real client (rosservice, MoveIt, actionlib) would refuse to
talk. The expected sums are the published packages' (ros_control noetic's
controller_manager_msgs, control_msgs 1.5), as their generated code for
other languages records them.

Usage: python3 stand_in_md5sums.py  (PYTHONPATH: the generated modules)
"""

import sys

from control_msgs.msg import FollowJointTrajectoryAction
from controller_manager_msgs.srv import SwitchController

PUBLISHED = [
    (SwitchController, "b29a7abc673b2c54c14b54e50f8d06a5"),
    (FollowJointTrajectoryAction, "bc4f9b743838566551c0390c65f1a248"),
]

failed = False
for kind, md5 in PUBLISHED:
    ok = kind._md5sum == md5
    failed |= not ok
    print(f"{kind._type}: {kind._md5sum} {'==' if ok else '!='} {md5} (published)")
sys.exit(1 if failed else 0)
