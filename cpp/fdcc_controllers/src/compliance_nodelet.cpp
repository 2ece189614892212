// compliance_nodelet.cpp: FDCC for cells without ros_control (README, the nodelet).
// Reads joint_states, runs the same ComplianceCore as the controllers on a
// timer at publish_rate, and publishes joint position commands.
#include <nodelet/nodelet.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <std_msgs/Float64MultiArray.h>
#include <trajectory_msgs/JointTrajectory.h>

#if __has_include(<pluginlib/class_list_macros.hpp>)
#include <pluginlib/class_list_macros.hpp>
#else
#include <pluginlib/class_list_macros.h>
#endif

#include <cmath>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <vector>

#include "fdcc_controllers/compliance_core.h"

namespace fdcc_controllers {

class ComplianceNodelet : public nodelet::Nodelet {
 public:
  ~ComplianceNodelet() override {
    timer_.stop();
    if (control_spinner_) control_spinner_->stop();
    joint_sub_.shutdown();
  }

 private:
  enum class CommandType { kTrajectory, kArray };

  void onInit() override {
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    try {
      configure(pnh);
    } catch (const std::exception& e) {
      // The manager reports a failed load when onInit throws.
      NODELET_ERROR("%s: %s", pnh.getNamespace().c_str(), e.what());
      throw;
    }
  }

  void configure(ros::NodeHandle& pnh) {
    std::string mode = "compliance";
    pnh.param<std::string>("mode", mode, mode);
    Mode m;
    if (mode == "compliance") {
      m = Mode::kCompliance;
    } else if (mode == "motion") {
      m = Mode::kMotion;
    } else if (mode == "force") {
      m = Mode::kForce;
    } else {
      throw ConfigError("mode", "'" + mode + "' is not one of compliance, motion, force");
    }
    std::string type = "trajectory";
    pnh.param<std::string>("command_type", type, type);
    if (type == "trajectory") {
      command_type_ = CommandType::kTrajectory;
    } else if (type == "array") {
      command_type_ = CommandType::kArray;
    } else {
      throw ConfigError("command_type", "'" + type + "' is not one of trajectory, array");
    }
    pnh.param("joint_states_timeout", joint_timeout_, joint_timeout_);
    if (!(joint_timeout_ > 0.0) || !std::isfinite(joint_timeout_)) {
      throw ConfigError("joint_states_timeout", "must be > 0 s");
    }
    std::string topic = "command";
    pnh.param<std::string>("command_topic", topic, topic);
    core_.init(pnh, m, {"mode", "command_type", "joint_states_timeout", "command_topic"});
    const std::size_t n = core_.dof();
    measured_.assign(n, 0.0);
    q_.assign(n, 0.0);
    q_cmd_.assign(n, 0.0);
    qd_cmd_.assign(n, 0.0);
    if (command_type_ == CommandType::kTrajectory) {
      command_pub_ = pnh.advertise<trajectory_msgs::JointTrajectory>(topic, 1);
    } else {
      command_pub_ = pnh.advertise<std_msgs::Float64MultiArray>(topic, 1);
    }
    joint_sub_ = getNodeHandle().subscribe("joint_states", 3, &ComplianceNodelet::on_joint_states, this);
    // The control cycle runs on its own thread, as update() does in a
    // ros_control cell, so that service callbacks waiting for it (taring)
    // cannot stall it.
    ros::NodeHandle control_nh(pnh);
    control_nh.setCallbackQueue(&control_queue_);
    timer_ = control_nh.createTimer(ros::Duration(1.0 / core_.config().publish_rate), &ComplianceNodelet::on_timer, this);
    control_spinner_ = std::make_unique<ros::AsyncSpinner>(1, &control_queue_);
    control_spinner_->start();
    NODELET_INFO("%s: FDCC %s nodelet on %zu joints, commands as %s on '%s' at %g Hz", pnh.getNamespace().c_str(),
                 mode_name(m), n, type.c_str(), command_pub_.getTopic().c_str(), core_.config().publish_rate);
  }

  void on_joint_states(const sensor_msgs::JointState::ConstPtr& msg) {
    const auto& joints = core_.config().joints;
    if (msg->position.size() != msg->name.size()) {
      NODELET_WARN_THROTTLE(1.0, "joint_states with %zu names but %zu positions ignored", msg->name.size(),
                            msg->position.size());
      return;
    }
    std::vector<double> q(joints.size(), 0.0);
    for (std::size_t k = 0; k < joints.size(); ++k) {
      std::size_t i = 0;
      while (i < msg->name.size() && msg->name[i] != joints[k]) ++i;
      if (i == msg->name.size()) {
        NODELET_WARN_THROTTLE(1.0, "joint_states without joint '%s' ignored", joints[k].c_str());
        return;
      }
      if (!std::isfinite(msg->position[i])) {
        NODELET_WARN_THROTTLE(1.0, "joint_states with a non-finite position for '%s' ignored", joints[k].c_str());
        return;
      }
      q[k] = msg->position[i];
    }
    std::lock_guard<std::mutex> lock(joint_mutex_);
    measured_ = q;
    last_joint_states_ = ros::Time::now();
  }

  void on_timer(const ros::TimerEvent& event) {
    const ros::Time now = event.current_real;
    ros::Time received;
    {
      std::lock_guard<std::mutex> lock(joint_mutex_);
      received = last_joint_states_;
      q_ = measured_;
    }
    if (received.isZero()) {
      NODELET_WARN_THROTTLE(5.0, "waiting for joint_states with joints %s...", core_.config().joints[0].c_str());
      return;
    }
    if ((now - received).toSec() > joint_timeout_) {
      if (commanding_) {
        NODELET_ERROR("no joint_states for %.3f s (joint_states_timeout %.3f s): stopped commanding",
                      (now - received).toSec(), joint_timeout_);
        commanding_ = false;
      }
      return;
    }
    if (!commanding_) {
      // (Re)start from where the robot is now: no jump after an outage.
      if (core_.start(q_.data()) != FDCC_OK) return;
      NODELET_INFO("joint_states received: commanding from the measured joints");
      commanding_ = true;
      last_update_ = now;
      core_.hold(q_cmd_.data(), qd_cmd_.data());
      publish(now);
      return;
    }
    const double jump = max_step(q_, q_cmd_);
    const fdcc_status status =
        core_.update(now, q_.data(), (now - last_update_).toSec(), q_cmd_.data(), qd_cmd_.data());
    // (A reading that cannot be true is rejected and reported by the core.)
    if (status == FDCC_OK && jump > core_.config().params.resync_tolerance) {
      NODELET_WARN("measured joints are %.3f from the command (resync_tolerance %.3f): re-syncing to them", jump,
                   core_.config().params.resync_tolerance);
    }
    last_update_ = now;
    publish(now);
  }

  static double max_step(const std::vector<double>& a, const std::vector<double>& b) {
    double m = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, std::abs(a[i] - b[i]));
    return m;
  }

  void publish(const ros::Time& now) {
    if (command_type_ == CommandType::kArray) {
      std_msgs::Float64MultiArray msg;
      msg.data = q_cmd_;
      command_pub_.publish(msg);
      return;
    }
    trajectory_msgs::JointTrajectory msg;
    msg.header.stamp = now;
    msg.joint_names = core_.config().joints;
    trajectory_msgs::JointTrajectoryPoint point;
    point.positions = q_cmd_;
    point.velocities = qd_cmd_;
    point.time_from_start = ros::Duration(1.0 / core_.config().publish_rate);
    msg.points.push_back(point);
    command_pub_.publish(msg);
  }

  ComplianceCore core_;
  CommandType command_type_ = CommandType::kTrajectory;
  double joint_timeout_ = 0.5;
  std::mutex joint_mutex_;
  std::vector<double> measured_;
  ros::Time last_joint_states_;
  std::vector<double> q_, q_cmd_, qd_cmd_;
  bool commanding_ = false;
  ros::Time last_update_;
  ros::Publisher command_pub_;
  ros::Subscriber joint_sub_;
  ros::CallbackQueue control_queue_;  // outlives the timer on it
  ros::Timer timer_;
  std::unique_ptr<ros::AsyncSpinner> control_spinner_;
};

}  // namespace fdcc_controllers

PLUGINLIB_EXPORT_CLASS(fdcc_controllers::ComplianceNodelet, nodelet::Nodelet)
