// sim_driver.cpp: a ros_control hardware driver as the spawner tests need
// one: a simulated position-controlled arm (sim_robot_hw.h) with a
// controller manager in the node's namespace, updated at the driver's rate
// (what ur_robot_driver's or kuka_rsi_hw_interface's node does), and the
// arm's joint_states published every cycle (what their
// joint_state_controller does). Private parameters: joints, q0, rate (Hz),
// and sensor_handle / sensor_frame when the driver offers a force-torque
// handle. The controllers come from the launch files' spawners.
#include <controller_manager/controller_manager.h>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>

#include <string>
#include <vector>

#include "sim_robot_hw.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "sim_driver");
  ros::NodeHandle nh, pnh("~");
  std::vector<std::string> joints;
  std::vector<double> q0;
  double rate = 125.0;
  std::string handle, frame;
  if (!pnh.getParam("joints", joints) || !pnh.getParam("q0", q0) || joints.size() != q0.size()) {
    ROS_FATAL("sim_driver: ~joints and ~q0 of one size are needed");
    return 1;
  }
  pnh.getParam("rate", rate);
  pnh.getParam("sensor_handle", handle);
  pnh.getParam("sensor_frame", frame);
  SimRobotHW hw(joints, q0, 0.01, frame, !handle.empty(), handle.empty() ? "wrench" : handle);
  controller_manager::ControllerManager cm(&hw, nh);
  ros::Publisher states = nh.advertise<sensor_msgs::JointState>("joint_states", 10);
  ros::AsyncSpinner spinner(2);  // the manager's services while the loop runs
  spinner.start();
  sensor_msgs::JointState msg;
  msg.name = joints;
  const ros::Duration period(1.0 / rate);
  ros::WallRate loop(rate);
  // The arm moves one period per cycle whatever the wall clock did: its
  // states are stamped on that simulated clock.
  const ros::Time start = ros::Time::now();
  for (long cycle = 1; ros::ok(); ++cycle) {
    cm.update(ros::Time::now(), period);
    hw.step(period.toSec(), false);
    msg.header.stamp = start + ros::Duration(cycle * period.toSec());
    msg.position = hw.q;
    msg.velocity = hw.qd;
    states.publish(msg);
    loop.sleep();
  }
  return 0;
}
