#!/usr/bin/env bash
# The README's catkin instructions, checked: a workspace with this
# repository in src/ builds with catkin_make, and the demo (launch/demo.launch
# without RViz) runs from its devel space: the nodelet in a real nodelet
# manager, sim_robot and the target handle. ros_control is played by the
# stand-in headers, wrapped as two catkin packages (a Noetic machine has the
# real ones).
# Usage: catkin_workspace.sh <repo> <scratch dir> <cargo target dir> [extra package dir | --without-ros-control]
# (an extra package, e.g. tests/packages/fdcc_plugin_probe, is built in the
# workspace too, and its load_plugins program run from the devel space;
# --without-ros-control: no ros_control in the workspace, as in a cell that
# only wants the nodelet: the package must build without its controllers
# and run launch/ur10_nodelet.launch).
set -euo pipefail
repo=$1 ws=$2 cargo_target=$3 extra=${4:-}
without_ros_control=false
if [ "$extra" = --without-ros-control ]; then without_ros_control=true extra=; fi
export PATH=/usr/bin:$PATH   # Debian's Python for catkin and roslaunch
rm -rf "$ws"
mkdir -p "$ws/src/fdcc"
(cd "$repo" && git ls-files -z --cached --others --exclude-standard | xargs -0 cp -P --parents -t "$ws/src/fdcc")
if ! $without_ros_control; then
  for p in controller_interface hardware_interface; do
    d="$ws/src/standin_$p"
    mkdir -p "$d/include"
    cp "$repo/tests/ros_control_api/$p.package.xml" "$d/package.xml"
    printf 'cmake_minimum_required(VERSION 3.16)\nproject(%s)\nfind_package(catkin REQUIRED COMPONENTS roscpp)\ncatkin_package(INCLUDE_DIRS include CATKIN_DEPENDS roscpp)\n' "$p" > "$d/CMakeLists.txt"
  done
  cp -r "$repo/tests/ros_control_api/include/." "$ws/src/standin_controller_interface/include/"
  # control_msgs too (Debian has none): its published definitions as a
  # catkin message package, so that the package builds follow_joint_trajectory.
  d="$ws/src/standin_control_msgs"
  mkdir -p "$d"
  cp "$repo/tests/control_msgs_api/control_msgs.package.xml" "$d/package.xml"
  cp -r "$repo/tests/control_msgs_api/msg" "$repo/tests/control_msgs_api/action" "$d/"
  cat > "$d/CMakeLists.txt" <<'CMAKE'
cmake_minimum_required(VERSION 3.16)
project(control_msgs)
find_package(catkin REQUIRED COMPONENTS message_generation actionlib_msgs std_msgs geometry_msgs trajectory_msgs)
add_message_files(DIRECTORY msg FILES JointTolerance.msg)
add_action_files(DIRECTORY action FILES FollowJointTrajectory.action)
generate_messages(DEPENDENCIES actionlib_msgs std_msgs geometry_msgs trajectory_msgs)
catkin_package(CATKIN_DEPENDS message_runtime actionlib_msgs std_msgs geometry_msgs trajectory_msgs)
CMAKE
fi
[ -z "$extra" ] || cp -r "$extra" "$ws/src/"
cd "$ws"
# (niced: the rostests beside it run real-time loops)
nice -n 10 catkin_make -DPYTHON_EXECUTABLE=/usr/bin/python3 -DCMAKE_BUILD_TYPE=Release \
  -DFDCC_CARGO_TARGET_DIR="$cargo_target" > catkin_make.log 2>&1 || { tail -40 catkin_make.log; exit 1; }
echo "catkin: catkin_make ok"
if ! $without_ros_control; then
  # With control_msgs in the workspace the action is built.
  if grep -q "follow_joint_trajectory is left out" catkin_make.log ||
     ! grep -q follow_joint_trajectory devel/lib/libfdcc_compliance_nodelet.so; then
    tail -40 catkin_make.log; echo "catkin: follow_joint_trajectory not built"; exit 1
  fi
  echo "catkin: follow_joint_trajectory built against the workspace's control_msgs"
fi
if $without_ros_control; then
  grep -q "the ros_control controllers are left out" catkin_make.log || { tail -40 catkin_make.log; exit 1; }
  if find devel -name 'libfdcc_controllers.so*' | grep -q .; then echo "catkin: controllers built without ros_control"; exit 1; fi
  echo "catkin: without ros_control the controllers are left out"
  # The example nodelet launch file, commanding sim_robot.
  cat > try.launch <<'LAUNCH'
<launch>
  <param name="robot_description" textfile="$(find fdcc_controllers)/urdf/ur10.urdf"/>
  <include file="$(find fdcc_controllers)/launch/ur10_nodelet.launch"/>
  <node pkg="fdcc_controllers" type="sim_robot" name="sim_robot">
    <rosparam>
      joints: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
      q0: [0.3, -1.3, 1.7, -1.9, -1.57, 0.4]
      command_topic: /fdcc/command
    </rosparam>
  </node>
</launch>
LAUNCH
  started() { grep -q "FDCC compliance nodelet on 6 joints" launch.log && grep -q "commanding from the measured joints" launch.log; }
  ok_message="catkin: ur10_nodelet.launch commands sim_robot without ros_control"
else
  cat > try.launch <<'LAUNCH'
<launch>
  <include file="$(find fdcc_controllers)/launch/demo.launch">
    <arg name="rviz" value="false"/>
  </include>
</launch>
LAUNCH
  started() { grep -q "FDCC compliance nodelet on 6 joints" launch.log && grep -q "target handle placed at the current pose" launch.log; }
  ok_message="catkin: nodelet loaded from the devel space
catkin: the demo (sim_robot, target handle) runs from the devel space"
fi
set +u
# shellcheck disable=SC1091
source devel/setup.bash
set -u
export ROS_HOME="$ws/ros_home"
port=$((20000 + RANDOM % 20000))
roslaunch -p "$port" try.launch > launch.log 2>&1 &
launch=$!
# Up to 20 s for both to say they run, then stop the launch.
for _ in $(seq 40); do started && break; sleep 0.5; done
kill -INT "$launch" 2> /dev/null || true
wait "$launch" 2> /dev/null || true
if started; then
  echo "$ok_message"
else
  cat launch.log
  exit 1
fi
if [ -n "$extra" ]; then
  probe="devel/lib/$(basename "$extra")/load_plugins"
  "$probe" > plugins.log 2>&1 || { cat plugins.log; exit 1; }
  cat plugins.log
fi
