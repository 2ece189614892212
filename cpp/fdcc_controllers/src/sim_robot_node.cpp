// sim_robot_node (fdcc_controllers/sim_robot): a simulated position-
// controlled arm with a force-torque sensor, standing in for a robot driver
// without ros_control in the demo (launch/demo.launch) and the nodelet tests.
//
// Each joint follows the last position command (~command_topic, a
// trajectory_msgs/JointTrajectory or, with ~command_type array, a
// std_msgs/Float64MultiArray) with a first-order servo lag ~tau; joint_states
// go out at ~rate, with the joints in reverse order plus ~extra_joints (held
// at 0.01), as drivers that publish grippers too do.
//
// The sensor (~ft_frame set): ft_sensor_wrench (geometry_msgs/WrenchStamped
// in ~ft_frame) at ~rate reads the push set on ~push (a WrenchStamped, kept
// until the next one): with frame_id empty or ~ft_frame it is fixed in the
// sensor's axes; in another frame tf knows it is fixed in that frame's axes
// (acting at the sensor's origin) and turned into the sensor's at each reading.
//
// Faults to try the controller on: ~pause (std_srvs/SetBool) silences
// joint_states; ~jump (std_srvs/Trigger) displaces the first joint by 0.3 rad
// at once, as a protective stop with a manual move would (commands are
// ignored for 0.1 s around it, as a stopped robot does); ~glitch
// (std_srvs/SetBool) makes the encoder of the second joint read 7 rad while
// the arm stays where it is.
#include <geometry_msgs/WrenchStamped.h>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <std_msgs/Float64MultiArray.h>
#include <std_srvs/SetBool.h>
#include <std_srvs/Trigger.h>
#include <tf2/LinearMath/Matrix3x3.h>
#include <tf2/LinearMath/Quaternion.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>
#include <trajectory_msgs/JointTrajectory.h>

#include <cmath>
#include <memory>
#include <mutex>
#include <stdexcept>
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
    pnh.getParam("extra_joints", extra_joints_);
    pnh.param<std::string>("ft_frame", ft_frame_, "");
    if (joints_.empty() || q_.size() != joints_.size()) throw std::runtime_error("~joints and ~q0 must match");
    if (!(rate_ > 0.0 && rate_ <= 10000.0) || !(tau_ > 0.0)) throw std::runtime_error("~rate or ~tau out of range");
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
    if (!ft_frame_.empty()) {
      tf_listener_ = std::make_unique<tf2_ros::TransformListener>(tf_buffer_);
      ft_pub_ = nh.advertise<geometry_msgs::WrenchStamped>("ft_sensor_wrench", 10);
      push_sub_ = pnh.subscribe("push", 3, &SimRobot::on_push, this);
    }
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

  void on_push(const geometry_msgs::WrenchStamped::ConstPtr& msg) {
    const auto& f = msg->wrench.force;
    const auto& t = msg->wrench.torque;
    for (double v : {f.x, f.y, f.z, t.x, t.y, t.z}) {
      if (!std::isfinite(v)) {
        ROS_WARN("push with NaN/Inf ignored");
        return;
      }
    }
    std::lock_guard<std::mutex> lock(mutex_);
    push_ = *msg;
    if (push_.header.frame_id.empty()) push_.header.frame_id = ft_frame_;
  }

  /// The push in the sensor's axes, or nothing while tf cannot turn it.
  bool sensor_reading(geometry_msgs::WrenchStamped& out) {
    geometry_msgs::WrenchStamped push;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      push = push_;
    }
    tf2::Matrix3x3 r = tf2::Matrix3x3::getIdentity();
    if (!push.header.frame_id.empty() && push.header.frame_id != ft_frame_) {
      try {
        const auto t = tf_buffer_.lookupTransform(ft_frame_, push.header.frame_id, ros::Time(0));
        const auto& q = t.transform.rotation;
        r.setRotation(tf2::Quaternion(q.x, q.y, q.z, q.w));
      } catch (const tf2::TransformException& e) {
        ROS_WARN_THROTTLE(2.0, "push in '%s' not turned into '%s': %s", push.header.frame_id.c_str(),
                          ft_frame_.c_str(), e.what());
        return false;
      }
    }
    const auto& f = push.wrench.force;
    const auto& t = push.wrench.torque;
    const tf2::Vector3 fs = r * tf2::Vector3(f.x, f.y, f.z), ts = r * tf2::Vector3(t.x, t.y, t.z);
    out.header.frame_id = ft_frame_;
    out.header.stamp = ros::Time::now();
    out.wrench.force.x = fs.x();
    out.wrench.force.y = fs.y();
    out.wrench.force.z = fs.z();
    out.wrench.torque.x = ts.x();
    out.wrench.torque.y = ts.y();
    out.wrench.torque.z = ts.z();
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
    for (const std::string& extra : extra_joints_) {
      msg.name.push_back(extra);
      msg.position.push_back(0.01);
    }
    msg.header.stamp = ros::Time::now();
    state_pub_.publish(msg);
    geometry_msgs::WrenchStamped reading;
    if (!ft_frame_.empty() && sensor_reading(reading)) ft_pub_.publish(reading);
  }

  std::vector<std::string> joints_, extra_joints_;
  std::string ft_frame_;
  geometry_msgs::WrenchStamped push_;
  std::vector<double> q_, cmd_;
  double rate_ = 125.0, tau_ = 0.01;
  bool paused_ = false;
  bool glitch_on_ = false;
  ros::WallTime ignore_until_;
  std::mutex mutex_;
  tf2_ros::Buffer tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  ros::Publisher state_pub_, ft_pub_;
  ros::Subscriber cmd_sub_, push_sub_;
  ros::ServiceServer pause_, jump_, glitch_;
  ros::WallTimer timer_;
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "sim_robot");
  ros::NodeHandle pnh("~");
  try {
    SimRobot robot(pnh);
    ros::AsyncSpinner spinner(2);
    spinner.start();
    ros::waitForShutdown();
  } catch (const std::exception& e) {
    ROS_FATAL("sim_robot: %s", e.what());
    return 1;
  }
  return 0;
}
