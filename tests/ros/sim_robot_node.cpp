// sim_robot_node: a simulated position-controlled arm for the nodelet tests,
// standing in for a robot driver without ros_control. Each joint follows the
// last position command with a first-order servo lag; joint_states go out at
// ~rate with the joints in reverse order plus one joint the controller does
// not know. ~pause (std_srvs/SetBool) silences joint_states; ~jump
// (std_srvs/Trigger) displaces the first joint by 0.3 rad at once, as a
// protective stop with a manual move would (commands are ignored for 0.1 s
// around it, as a stopped robot does); ~glitch (std_srvs/SetBool) makes the
// encoder of the second joint read 7 rad while the arm stays where it is.
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <std_msgs/Float64MultiArray.h>
#include <std_srvs/SetBool.h>
#include <std_srvs/Trigger.h>
#include <trajectory_msgs/JointTrajectory.h>

#include <cmath>
#include <mutex>
#include <string>
#include <vector>

namespace {

class SimRobot {
 public:
  explicit SimRobot(ros::NodeHandle& pnh) {
    pnh.getParam("joints", joints_);
    pnh.getParam("q0", q_);
    pnh.param("rate", rate_, 125.0);
    pnh.param("tau", tau_, 0.01);
    std::string type = "trajectory", topic = "/command";
    pnh.param<std::string>("command_type", type, type);
    pnh.param<std::string>("command_topic", topic, topic);
    if (joints_.empty() || q_.size() != joints_.size()) throw std::runtime_error("~joints and ~q0 must match");
    cmd_ = q_;
    ros::NodeHandle nh;
    state_pub_ = nh.advertise<sensor_msgs::JointState>("joint_states", 10);
    if (type == "array") {
      cmd_sub_ = nh.subscribe(topic, 10, &SimRobot::on_array, this);
    } else {
      cmd_sub_ = nh.subscribe(topic, 10, &SimRobot::on_trajectory, this);
    }
    pause_ = pnh.advertiseService("pause", &SimRobot::on_pause, this);
    jump_ = pnh.advertiseService("jump", &SimRobot::on_jump, this);
    glitch_ = pnh.advertiseService("glitch", &SimRobot::on_glitch, this);
    timer_ = nh.createWallTimer(ros::WallDuration(1.0 / rate_), &SimRobot::on_timer, this);
  }

 private:
  void on_trajectory(const trajectory_msgs::JointTrajectory::ConstPtr& msg) {
    if (msg->points.empty()) return;
    std::lock_guard<std::mutex> lock(mutex_);
    if (ros::WallTime::now() < ignore_until_) return;
    for (std::size_t i = 0; i < msg->joint_names.size() && i < msg->points[0].positions.size(); ++i) {
      for (std::size_t j = 0; j < joints_.size(); ++j) {
        if (joints_[j] == msg->joint_names[i]) cmd_[j] = msg->points[0].positions[i];
      }
    }
  }

  void on_array(const std_msgs::Float64MultiArray::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (ros::WallTime::now() < ignore_until_) return;
    if (msg->data.size() == cmd_.size()) cmd_ = msg->data;
  }

  bool on_pause(std_srvs::SetBool::Request& req, std_srvs::SetBool::Response& res) {
    std::lock_guard<std::mutex> lock(mutex_);
    paused_ = req.data;
    res.success = true;
    return true;
  }

  bool on_jump(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
    std::lock_guard<std::mutex> lock(mutex_);
    q_[0] += 0.3;
    cmd_ = q_;  // the stopped robot holds where it was moved to
    ignore_until_ = ros::WallTime::now() + ros::WallDuration(0.1);
    res.success = true;
    return true;
  }

  bool on_glitch(std_srvs::SetBool::Request& req, std_srvs::SetBool::Response& res) {
    std::lock_guard<std::mutex> lock(mutex_);
    glitch_on_ = req.data;
    res.success = true;
    return true;
  }

  void on_timer(const ros::WallTimerEvent&) {
    sensor_msgs::JointState msg;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      const double alpha = 1.0 - std::exp(-1.0 / (rate_ * tau_));
      for (std::size_t j = 0; j < q_.size(); ++j) q_[j] += alpha * (cmd_[j] - q_[j]);
      if (paused_) return;
      for (std::size_t j = q_.size(); j-- > 0;) {
        msg.name.push_back(joints_[j]);
        msg.position.push_back(glitch_on_ && j == 1 ? 7.0 : q_[j]);
      }
    }
    msg.name.push_back("gripper_finger_joint");
    msg.position.push_back(0.01);
    msg.header.stamp = ros::Time::now();
    state_pub_.publish(msg);
  }

  std::vector<std::string> joints_;
  std::vector<double> q_, cmd_;
  double rate_ = 125.0, tau_ = 0.01;
  bool paused_ = false;
  bool glitch_on_ = false;
  ros::WallTime ignore_until_;
  std::mutex mutex_;
  ros::Publisher state_pub_;
  ros::Subscriber cmd_sub_;
  ros::ServiceServer pause_, jump_, glitch_;
  ros::WallTimer timer_;
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "sim_robot");
  ros::NodeHandle pnh("~");
  SimRobot robot(pnh);
  ros::AsyncSpinner spinner(2);
  spinner.start();
  ros::waitForShutdown();
  return 0;
}
