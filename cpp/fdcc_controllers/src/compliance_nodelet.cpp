// compliance_nodelet.cpp: FDCC for cells without ros_control (docs/ros.md, the nodelet).
// Reads joint_states, runs the same ComplianceCore as the controllers and
// publishes joint position commands: one cycle per joint_states message
// (cycle: joint_states, on the driver's clock) or on a timer at control_rate
// with the newest joint_states (cycle: timer; publish_rate when control_rate
// is unset, deprecated).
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

#include <algorithm>
#include <atomic>
#include <cmath>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "fdcc_controllers/compliance_core.h"
#include "fdcc_controllers/immediate_queue.h"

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
  enum class Cycle { kJointStates, kTimer };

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
    // Every key, the nodelet's own among them (mode, command_type, cycle,
    // command_topic, control_rate, joint_states_timeout), is read and
    // checked against the schema before the core starts its ROS interfaces:
    // a failed load leaves none half made.
    core_.init(pnh, FDCC_SCOPE_NODELET);
    const fdcc_bridge::KeyValues& keys = core_.config().keys;
    command_type_ = keys.text("command_type") == "array" ? CommandType::kArray : CommandType::kTrajectory;
    const std::string type = command_type_ == CommandType::kTrajectory ? "trajectory" : "array";
    joint_timeout_ = keys.number("joint_states_timeout");
    cycle_ = keys.text("cycle") == "joint_states" ? Cycle::kJointStates : Cycle::kTimer;
    const std::string topic = keys.text("command_topic");
    const Mode m = core_.config().mode;
    // The timer's rate has its own name; publish_rate (current_pose, as in
    // the controllers) was it once, and still is when control_rate is unset.
    if (keys.given("control_rate")) {
      control_rate_ = keys.number("control_rate");
    } else {
      control_rate_ = core_.config().publish_rate;
      if (cycle_ == Cycle::kTimer && keys.given("publish_rate")) {
        NODELET_WARN("%s: publish_rate as the nodelet's control rate is deprecated: set control_rate (Hz) for the "
                     "timer and keep publish_rate for current_pose",
                     pnh.getNamespace().c_str());
      }
    }
    const std::size_t n = core_.dof();
    measured_.assign(n, 0.0);
    q_.assign(n, 0.0);
    q_cmd_.assign(n, 0.0);
    qd_cmd_.assign(n, 0.0);
    trajectory_msg_.joint_names = core_.config().joints;
    trajectory_msg_.points.resize(1);
    if (command_type_ == CommandType::kTrajectory) {
      command_pub_ = pnh.advertise<trajectory_msgs::JointTrajectory>(topic, 1);
    } else {
      command_pub_ = pnh.advertise<std_msgs::Float64MultiArray>(topic, 1);
    }
    // The control cycle runs on its own thread, as update() does in a
    // ros_control cell, so that service callbacks waiting for it (taring)
    // cannot stall it: the timer's, or with cycle joint_states the thread
    // that receives the message (no Nagle delay, no spinner to wake).
    ros::NodeHandle control_nh(pnh);
    control_nh.setCallbackQueue(&control_queue_);
    ros::NodeHandle joints_nh(getNodeHandle());
    if (cycle_ == Cycle::kJointStates) joints_nh.setCallbackQueue(&immediate_queue_);
    joint_sub_ = joints_nh.subscribe("joint_states", 3, &ComplianceNodelet::on_joint_states, this,
                                     ros::TransportHints().tcpNoDelay());
    // With cycle joint_states the timer only watches for an outage.
    const double watch = cycle_ == Cycle::kTimer ? 1.0 / control_rate_ : std::min(0.05, joint_timeout_ / 4);
    timer_ = control_nh.createTimer(ros::Duration(watch), &ComplianceNodelet::on_timer, this);
    control_spinner_ = std::make_unique<ros::AsyncSpinner>(1, &control_queue_);
    control_spinner_->start();
    if (cycle_ == Cycle::kTimer) {
      NODELET_INFO("%s: FDCC %s nodelet on %zu joints, commands as %s on '%s' at %g Hz (timer)",
                   pnh.getNamespace().c_str(), mode_name(m), n, type.c_str(), command_pub_.getTopic().c_str(),
                   control_rate_);
    } else {
      NODELET_INFO("%s: FDCC %s nodelet on %zu joints, commands as %s on '%s', one per joint_states message",
                   pnh.getNamespace().c_str(), mode_name(m), n, type.c_str(), command_pub_.getTopic().c_str());
    }
  }

  void on_joint_states(const sensor_msgs::JointState::ConstPtr& msg) {
    // Two drivers' measurements are no cycle; and a cycle on the receiving
    // thread must not publish while another publisher of joint_states in
    // this process waits for that thread (roscpp's lock order).
    if (cycle_ == Cycle::kJointStates && several_publishers_.load()) return;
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
    const ros::Time now = ros::Time::now();
    ros::Time before;
    {
      std::lock_guard<std::mutex> lock(joint_mutex_);
      measured_ = q;
      before = last_joint_states_;
      last_joint_states_ = now;
    }
    if (cycle_ != Cycle::kJointStates) return;
    std::lock_guard<std::mutex> lock(cycle_mutex_);
    // This message is the cycle (on the receiving thread): after an outage
    // the watchdog has stopped commanding, or it is stopped here if the
    // watchdog has not seen the gap yet.
    check_outage(now, before);
    q_ = q;
    step(now, msg->header.stamp.isZero() ? now : msg->header.stamp);
  }

  void on_timer(const ros::TimerEvent& event) {
    std::lock_guard<std::mutex> cycle_lock(cycle_mutex_);
    const ros::Time now = event.current_real;
    ros::Time received;
    {
      std::lock_guard<std::mutex> lock(joint_mutex_);
      received = last_joint_states_;
      if (cycle_ == Cycle::kTimer) q_ = measured_;
    }
    if (cycle_ == Cycle::kJointStates) {
      const std::uint32_t publishers = joint_sub_.getNumPublishers();
      if (publishers > 1 && !several_publishers_.load()) {
        NODELET_ERROR("joint_states has %u publishers: with cycle joint_states each message is a cycle, so it "
                      "follows one; ignoring joint_states until one is left",
                      publishers);
      }
      several_publishers_.store(publishers > 1);
    }
    if (received.isZero()) {
      NODELET_WARN_THROTTLE(5.0, "waiting for joint_states with joints %s...", core_.config().joints[0].c_str());
      return;
    }
    if (!check_outage(now, received) || cycle_ != Cycle::kTimer) return;
    step(now, now);
  }

  /// Whether joint_states came within joint_states_timeout before now; if
  /// not, stops commanding (once, with an error). cycle_mutex_ held.
  bool check_outage(const ros::Time& now, const ros::Time& received) {
    if (received.isZero() || (now - received).toSec() <= joint_timeout_) return true;
    if (commanding_) {
      NODELET_ERROR("no joint_states for %.3f s (joint_states_timeout %.3f s): stopped commanding",
                    (now - received).toSec(), joint_timeout_);
      commanding_ = false;
    }
    return false;
  }

  /// One control cycle on q_: clock is the cycle's time (the timer's, or
  /// the joint_states message's stamp), whose difference to the last is the
  /// period (the engine rejects one that cannot be: the command is held).
  void step(const ros::Time& now, const ros::Time& clock) {
    if (!commanding_) {
      // (Re)start from where the robot is now: no jump after an outage.
      if (core_.start(q_.data()) != FDCC_OK) return;
      NODELET_INFO("joint_states received: commanding from the measured joints");
      commanding_ = true;
      last_clock_ = clock;
      last_now_ = now;
      core_.hold(q_cmd_.data(), qd_cmd_.data());
      publish(now);
      return;
    }
    const double jump = max_step(q_, q_cmd_);  // for the message only: the engine decides
    period_ = cycle_period((clock - last_clock_).toSec(), (now - last_now_).toSec());
    const fdcc_status status = core_.update(now, q_.data(), period_, q_cmd_.data(), qd_cmd_.data());
    // (A reading that cannot be true is rejected and reported by the core.)
    if (status == FDCC_OK && core_.resynced()) {
      NODELET_WARN("measured joints are %.3f from the command (resync_tolerance %.3f): re-syncing to them", jump,
                   core_.config().params.resync_tolerance);
    }
    last_clock_ = clock;
    last_now_ = now;
    publish(now);
  }

  /// The period of a cycle: the stamps' (the driver's clock), unless they
  /// cannot be right: not after the last, or well beyond the time that
  /// passed here (a jump of the driver's clock). Then the time that passed
  /// here, so that the command never moves further than its limits allow
  /// in the time that really passed.
  double cycle_period(double stamps, double arrivals) {
    if (cycle_ == Cycle::kTimer || (stamps > 0.0 && stamps <= 1.5 * arrivals + 0.002)) return stamps;
    NODELET_WARN_THROTTLE(5.0, "joint_states stamps %.4f s apart, arriving %.4f s apart: using the arrival times",
                          stamps, arrivals);
    return arrivals;
  }

  static double max_step(const std::vector<double>& a, const std::vector<double>& b) {
    double m = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, std::abs(a[i] - b[i]));
    return m;
  }

  void publish(const ros::Time& now) {
    if (command_type_ == CommandType::kArray) {
      array_msg_.data = q_cmd_;
      command_pub_.publish(array_msg_);
      return;
    }
    // The message is kept (its joint names set once) and refilled.
    trajectory_msg_.header.stamp = now;
    trajectory_msgs::JointTrajectoryPoint& point = trajectory_msg_.points[0];
    point.positions = q_cmd_;
    point.velocities = qd_cmd_;
    // One cycle ahead: the timer's period, or the driver's last.
    const double ahead = cycle_ == Cycle::kTimer || !(period_ > 0.0 && period_ < 1.0) ? 1.0 / control_rate_ : period_;
    point.time_from_start = ros::Duration(ahead);
    command_pub_.publish(trajectory_msg_);
  }

  ComplianceCore core_;
  CommandType command_type_ = CommandType::kTrajectory;
  Cycle cycle_ = Cycle::kTimer;
  double control_rate_ = 0.0;  // Hz, the timer's (cycle timer)
  double joint_timeout_ = 0.0;
  std::mutex joint_mutex_;
  std::atomic<bool> several_publishers_{false};
  std::mutex cycle_mutex_;  // the control cycle's state: commanding_, q_, the core's real-time side
  std::vector<double> measured_;
  ros::Time last_joint_states_;
  std::vector<double> q_, q_cmd_, qd_cmd_;
  bool commanding_ = false;
  ros::Time last_clock_;  // the cycle's time at the last update
  ros::Time last_now_;    // and ours
  double period_ = 0.0;   // the last update's period
  ros::Publisher command_pub_;
  trajectory_msgs::JointTrajectory trajectory_msg_;
  std_msgs::Float64MultiArray array_msg_;
  ImmediateQueue immediate_queue_;  // outlives the subscription on it
  ros::Subscriber joint_sub_;
  ros::CallbackQueue control_queue_;  // outlives the timer on it
  ros::Timer timer_;
  std::unique_ptr<ros::AsyncSpinner> control_spinner_;
};

}  // namespace fdcc_controllers

PLUGINLIB_EXPORT_CLASS(fdcc_controllers::ComplianceNodelet, nodelet::Nodelet)
