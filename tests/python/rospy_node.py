"""The rospy node of docs/python.md, run as written with Debian's rospy: a
roscore of its own, the node, and this script as the arm (a topic-driven
position-controlled UR10: joint_states at 125 Hz, stamped, each joint
following the node's command with a 5 ms lag; its sensor reading a 0.5 N
offset, from 0.5 s after the joints; a gripper publishing joint_states of
its own).
Checks that a 20 mm target is reached within 0.5 mm and that a 10 N push on
the sensor yields F/c along the push (within 0.5 mm: the offset tared);
then that the sensor falling silent during the push holds the tool where
it is (within 0.5 mm, a 20 mm target sent meanwhile ignored) and that the
sensor back and the target sent again reach it; every command finite.

Usage: python rospy_node.py docs/python.md robots/ur10.urdf
(an interpreter that has rospy and fdcc: a venv with system site packages)
"""

from __future__ import annotations

import math
import os
import re
import signal
import socket
import subprocess
import sys
import tempfile
import threading
import time

import numpy as np

import fdcc

docs, urdf_path = sys.argv[1], sys.argv[2]
text = open(docs, encoding="utf-8").read()
section = text.split("## A rospy node on a topic-driven arm", 1)[1]
code = re.search(r"```python\n(.*?)```", section, re.S).group(1)

with socket.socket() as s:  # a free port: no other roscore is disturbed
    s.bind(("localhost", 0))
    port = s.getsockname()[1]
os.environ["ROS_MASTER_URI"] = f"http://localhost:{port}"
os.environ.setdefault("ROS_HOME", tempfile.mkdtemp(prefix="fdcc-rospy-"))
master = subprocess.Popen(["rosmaster", "--core", "-p", str(port)], stdout=subprocess.DEVNULL,
                          stderr=subprocess.DEVNULL)
node = None


def fail(why: str) -> None:
    print(f"rospy node: FAILED: {why}", file=sys.stderr)
    sys.exit(1)


try:
    import rosgraph
    import rospy
    from geometry_msgs.msg import PoseStamped, WrenchStamped
    from sensor_msgs.msg import JointState
    from std_msgs.msg import Float64MultiArray

    deadline = time.time() + 20
    while not rosgraph.is_master_online():
        if time.time() > deadline:
            fail("no roscore")
        time.sleep(0.1)
    urdf = open(urdf_path, encoding="utf-8").read()
    rospy.set_param("/robot_description", urdf)
    with tempfile.NamedTemporaryFile("w", suffix=".py", delete=False) as f:
        f.write(code)
    node = subprocess.Popen([sys.executable, f.name])

    rospy.init_node("simulated_arm")
    model = fdcc.Model.from_urdf(urdf, base="base_link", tip="tcp")
    names = model.joint_names
    q = np.array([0.3, -1.3, 1.7, -1.9, -1.57, 0.4])
    lock = threading.Lock()
    commanded = {"q": None, "count": 0, "bad": 0}

    def on_command(msg):
        with lock:
            if len(msg.data) != len(q) or not all(math.isfinite(x) for x in msg.data):
                commanded["bad"] += 1
                return
            commanded["q"] = np.array(msg.data)
            commanded["count"] += 1

    rospy.Subscriber("command", Float64MultiArray, on_command, queue_size=1)
    joints = rospy.Publisher("joint_states", JointState, queue_size=1)
    targets = rospy.Publisher("target_frame", PoseStamped, queue_size=1, latch=True)
    sensor = rospy.Publisher("ft_sensor_wrench", WrenchStamped, queue_size=1)

    push = {"z": 0.0, "alive": True}  # N along the sensor's z, as the sensor reads it

    def arm() -> None:
        period, tau = 1.0 / 125, 0.005
        msg = JointState(name=list(reversed(names)))  # the driver's own order
        reading = WrenchStamped()
        reading.header.frame_id = "sensor_link"
        # The sensor's driver comes up after the arm's: its first reading
        # arrives 0.5 s into the node's cycles.
        sensor_from = time.time() + 0.5
        while not rospy.is_shutdown():
            with lock:
                if commanded["q"] is not None:
                    q[:] += (commanded["q"] - q) * (1 - math.exp(-period / tau))
                msg.position = list(reversed(q.tolist()))
            msg.header.stamp = rospy.Time.now()
            joints.publish(msg)
            # The sensor reads from the start, as a real one does: its
            # offset (0.5 N here) is what the node tares away.
            reading.header.stamp = msg.header.stamp
            reading.wrench.force.z = 0.5 + push["z"]
            if push["alive"] and time.time() > sensor_from:  # a dead sensor says nothing
                sensor.publish(reading)
            time.sleep(period)

    def gripper() -> None:
        # A second publisher of joint_states with other joints: ignored.
        msg = JointState(name=["gripper_finger_joint"], position=[0.01])
        while not rospy.is_shutdown():
            msg.header.stamp = rospy.Time.now()
            gripper_joints.publish(msg)
            time.sleep(0.01)

    gripper_joints = rospy.Publisher("joint_states", JointState, queue_size=1)
    threading.Thread(target=arm, daemon=True).start()
    threading.Thread(target=gripper, daemon=True).start()

    def tip():
        with lock:
            return model.forward_kinematics(q.copy())

    def wait_for(what, seconds):
        end = time.time() + seconds
        while time.time() < end:
            if what():
                return True
            time.sleep(0.05)
        return False

    if not wait_for(lambda: commanded["count"] > 20, 30):
        fail("no commands from the node")
    start, orientation = tip()
    target = start + np.array([0.02, 0.0, 0.0])
    goal = PoseStamped()
    goal.header.frame_id = "base_link"
    goal.pose.position.x, goal.pose.position.y, goal.pose.position.z = target
    (goal.pose.orientation.x, goal.pose.orientation.y, goal.pose.orientation.z,
     goal.pose.orientation.w) = orientation
    targets.publish(goal)
    if not wait_for(lambda: np.linalg.norm(tip()[0] - target) < 0.5e-3, 8):
        fail(f"the 20 mm target not reached: {1e3 * np.linalg.norm(tip()[0] - target):.2f} mm off")
    print(f"rospy node: reached the 20 mm target ({1e3 * np.linalg.norm(tip()[0] - target):.3f} mm off)")

    # A 10 N push along the sensor's z axis: the tool yields F/c along it.
    _, qs = model.forward_kinematics(q.copy(), link="sensor_link")
    x, y, z, w = qs
    axis = np.array([2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y)])
    c = fdcc.Params()["stiffness/trans_z"]
    rest = tip()[0]
    push["z"] = 10.0
    time.sleep(4.0)
    yielded = float(np.dot(tip()[0] - rest, axis))
    print(f"rospy node: a 10 N push yields {1e3 * yielded:.2f} mm (F/c = {1e3 * 10.0 / c:.2f} mm)")
    if abs(yielded - 10.0 / c) > 0.5e-3:
        fail("the push does not yield F/c")

    # The sensor dies during the push: the node holds the tool where it is,
    # and a target sent while it is lost does not move the arm.
    pushed = tip()[0]
    push["alive"] = False
    time.sleep(1.0)
    held = float(np.linalg.norm(tip()[0] - pushed))
    goal.pose.position.x, goal.pose.position.y, goal.pose.position.z = pushed + np.array([0.0, 0.02, 0.0])
    targets.publish(goal)
    time.sleep(1.5)
    drift = float(np.linalg.norm(tip()[0] - pushed))
    print(f"rospy node: the sensor silenced mid-push: {1e3 * held:.3f} mm after 1 s, "
          f"{1e3 * drift:.3f} mm after a target sent meanwhile")
    if held > 0.5e-3 or drift > 0.5e-3:
        fail("a lost sensor does not hold the tool")
    # Back (the push gone meanwhile): the target sent again is reached.
    push["z"], push["alive"] = 0.0, True
    time.sleep(0.3)
    goal.header.stamp = rospy.Time.now()
    targets.publish(goal)
    aim = pushed + np.array([0.0, 0.02, 0.0])
    if not wait_for(lambda: np.linalg.norm(tip()[0] - aim) < 0.5e-3, 8):
        fail(f"after the sensor came back the target is {1e3 * np.linalg.norm(tip()[0] - aim):.2f} mm off")
    print("rospy node: the sensor back, the target sent again is reached")
    if commanded["bad"]:
        fail(f"{commanded['bad']} commands with a wrong size or a non-finite value")
    if node.poll() is not None:
        fail(f"the node ended with status {node.returncode}")
finally:
    if node is not None:
        node.send_signal(signal.SIGINT)  # rospy's own shutdown
        try:
            node.wait(10)
        except subprocess.TimeoutExpired:
            node.kill()
    master.terminate()
    try:
        master.wait(10)
    except subprocess.TimeoutExpired:
        master.kill()
print("rospy node: passed")
