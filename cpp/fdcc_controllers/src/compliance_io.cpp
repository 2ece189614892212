// compliance_io.cpp: ComplianceCore's topics and services: the targets,
// the sensor, the posture and taring in (checked, then posted to the
// bridge's real-time core), the state out on the publish timer with the
// core's health reported (compliance_core.cpp: configuration and engine).
#include <geometry_msgs/TwistStamped.h>
#include <ros/console.h>
#include <tf2/exceptions.h>

#include <cmath>

#include "fdcc_controllers/compliance_core.h"

namespace fdcc_controllers {

namespace {

using fdcc_bridge::Rigid;

bool finite_pose(const geometry_msgs::Pose& p) {
  for (double v : {p.position.x, p.position.y, p.position.z, p.orientation.x, p.orientation.y, p.orientation.z,
                   p.orientation.w}) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

bool finite_wrench(const geometry_msgs::Wrench& w) {
  for (double v : {w.force.x, w.force.y, w.force.z, w.torque.x, w.torque.y, w.torque.z}) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

void to_msg(const double* v, geometry_msgs::Vector3& out) {
  out.x = v[0];
  out.y = v[1];
  out.z = v[2];
}

fdcc_wrench to_fdcc(const geometry_msgs::Wrench& w) {
  return fdcc_wrench{{w.force.x, w.force.y, w.force.z}, {w.torque.x, w.torque.y, w.torque.z}};
}

}  // namespace

std::optional<Rigid> ComplianceCore::base_from(const std::string& frame, std::string& why) {
  if (frame.empty() || frame == config_.robot_base_link) return Rigid{};
  try {
    const geometry_msgs::TransformStamped t = tf_buffer_->lookupTransform(config_.robot_base_link, frame, ros::Time(0));
    const auto& r = t.transform.rotation;
    const auto& p = t.transform.translation;
    return Rigid::of(fdcc_pose{{p.x, p.y, p.z}, {r.x, r.y, r.z, r.w}});
  } catch (const tf2::TransformException& e) {
    why = e.what();
    return std::nullopt;
  }
}

void ComplianceCore::on_target_frame(const geometry_msgs::PoseStamped::ConstPtr& msg) {
  if (busy_identifying()) return;
  const auto& o = msg->pose.orientation;
  if (!finite_pose(msg->pose)) {
    ROS_WARN_THROTTLE(1.0, "%s: target_frame with NaN/Inf rejected; keeping the last target", ns_.c_str());
    return;
  }
  const double norm = std::sqrt(o.x * o.x + o.y * o.y + o.z * o.z + o.w * o.w);
  if (std::abs(norm - 1.0) > 1e-3) {
    ROS_WARN_THROTTLE(1.0, "%s: target_frame orientation is not a unit quaternion (norm %g); rejected", ns_.c_str(),
                      norm);
    return;
  }
  std::string why;
  const auto base_from_frame = base_from(msg->header.frame_id, why);
  if (!base_from_frame) {
    ROS_WARN_THROTTLE(1.0, "%s: target_frame in unknown frame '%s' rejected (%s); keeping the last target",
                      ns_.c_str(), msg->header.frame_id.c_str(), why.c_str());
    return;
  }
  const auto& p = msg->pose.position;
  const fdcc_pose ee_target{{p.x, p.y, p.z}, {o.x / norm, o.y / norm, o.z / norm, o.w / norm}};
  core_.post_target_pose(frames_.compliance_target(*base_from_frame, ee_target));
}

void ComplianceCore::on_target_wrench(const geometry_msgs::WrenchStamped::ConstPtr& msg) {
  if (busy_identifying()) return;
  if (!finite_wrench(msg->wrench)) {
    ROS_WARN_THROTTLE(1.0, "%s: target_wrench with NaN/Inf rejected; keeping the last target", ns_.c_str());
    return;
  }
  const std::string& expected =
      config_.params.hand_frame_control ? config_.compliance_ref_link : config_.robot_base_link;
  const std::string& frame = msg->header.frame_id;
  if (!frame.empty() && frame != expected) {
    ROS_WARN_THROTTLE(1.0, "%s: target_wrench in frame '%s' rejected: it must be in '%s' (hand_frame_control %s)",
                      ns_.c_str(), frame.c_str(), expected.c_str(),
                      config_.params.hand_frame_control ? "true" : "false");
    return;
  }
  core_.post_target_wrench(to_fdcc(msg->wrench));
}

void ComplianceCore::on_sensor_wrench(const geometry_msgs::WrenchStamped::ConstPtr& msg) {
  // Two sensors on one topic (a second driver, a replayed bag) would be
  // averaged into readings of neither: none is taken, so the sensor goes
  // stale and counts as lost, until one publisher is left.
  const std::uint32_t publishers = sensor_sub_.getNumPublishers();
  if (publishers > 1) {
    core_.sensor().disputed();
    ROS_ERROR_THROTTLE(1.0, "%s: ft_sensor_wrench has %u publishers: its readings are ignored until one is left",
                       ns_.c_str(), publishers);
    return;
  }
  const std::string& frame = msg->header.frame_id;
  if (!frame.empty() && frame != config_.ft_sensor_ref_link) {
    ROS_WARN_THROTTLE(1.0, "%s: ft_sensor_wrench in frame '%s' rejected: ft_sensor_ref_link is '%s'", ns_.c_str(),
                      frame.c_str(), config_.ft_sensor_ref_link.c_str());
    return;
  }
  // The bridge refuses a non-finite reading (and serialises its writers).
  if (!core_.sensor().push(to_fdcc(msg->wrench), ros::Time::now().toSec())) {
    ROS_WARN_THROTTLE(1.0, "%s: ft_sensor_wrench with NaN/Inf rejected", ns_.c_str());
  }
}

void ComplianceCore::on_target_twist(const geometry_msgs::TwistStamped::ConstPtr& msg) {
  if (busy_identifying()) return;
  const auto& l = msg->twist.linear;
  const auto& a = msg->twist.angular;
  const double twist[6] = {l.x, l.y, l.z, a.x, a.y, a.z};
  bool in_compliance_frame = false;
  const std::string& frame = msg->header.frame_id;
  if (frame == config_.compliance_ref_link) {
    in_compliance_frame = true;  // a tool-frame jog
  } else if (!frame.empty() && frame != config_.robot_base_link) {
    ROS_WARN_THROTTLE(1.0, "%s: target_twist in frame '%s' rejected: it must be in '%s' or '%s'", ns_.c_str(),
                      frame.c_str(), config_.robot_base_link.c_str(), config_.compliance_ref_link.c_str());
    return;
  }
  std::string why;
  // One throttle per kind of refusal: a burst of one does not hide another.
  switch (core_.post_target_twist(twist, in_compliance_frame, why)) {
    case fdcc_bridge::RealtimeCore::Twist::kNonFinite:
      ROS_WARN_THROTTLE(1.0, "%s: target_twist %s", ns_.c_str(), why.c_str());
      break;
    case fdcc_bridge::RealtimeCore::Twist::kTooFast:
      ROS_WARN_THROTTLE(1.0, "%s: target_twist %s", ns_.c_str(), why.c_str());
      break;
    case fdcc_bridge::RealtimeCore::Twist::kPosted:
      break;
  }
}

void ComplianceCore::on_posture(const std_msgs::Float64MultiArray::ConstPtr& msg) {
  const std::size_t n = dof();
  if (msg->data.empty()) {
    core_.post_posture(nullptr);  // back to the default: the posture at start
    return;
  }
  if (msg->data.size() != n || n > kMaxPostureJoints) {
    ROS_WARN_THROTTLE(1.0, "%s: posture with %zu values rejected: it needs one per joint (%zu), in the order of 'joints'",
                      ns_.c_str(), msg->data.size(), n);
    return;
  }
  std::vector<double> rest(n);
  core_.joint_order().to_chain(msg->data.data(), rest.data());
  // Checked here, where a message may be formatted: finite and within the limits.
  if (model_->check_positions(rest.data(), 0.0) != FDCC_OK) {
    ROS_WARN_THROTTLE(1.0, "%s: posture rejected: %s", ns_.c_str(), fdcc_last_error());
    return;
  }
  core_.post_posture(rest.data());  // (n checked above)
}

bool ComplianceCore::on_taring(std_srvs::Trigger::Request& /*req*/, std_srvs::Trigger::Response& res) {
  // Waits (off the real-time thread) until an update has taken the reading.
  switch (core_.tare(1.0)) {
    case fdcc_bridge::RealtimeCore::Tare::kNotRunning:
      res.success = false;
      res.message = "the controller is not running";
      break;
    case fdcc_bridge::RealtimeCore::Tare::kNoCycle:
      res.success = false;
      res.message = "no control cycle within 1 s to take the reading";
      break;
    case fdcc_bridge::RealtimeCore::Tare::kLost:
      res.success = false;
      res.message = "the sensor is lost (or the controller holds): its last reading is no zero";
      break;
    case fdcc_bridge::RealtimeCore::Tare::kDone:
      res.success = true;
      res.message = "sensor tared: the current reading is the new zero";
      break;
  }
  return true;
}

bool ComplianceCore::busy_identifying() const {
  if (!identifying_.load()) return false;
  ROS_WARN_THROTTLE(1.0, "%s: identify_tool is running: targets are ignored until it is done", ns_.c_str());
  return true;
}

bool ComplianceCore::identify_tool(std::string& message) {
  bool idle = false;
  if (!identifying_.compare_exchange_strong(idle, true)) {
    message = "identify_tool is running already";
    return false;
  }
  struct Done {
    std::atomic<bool>& flag;
    ~Done() { flag = false; }
  } done{identifying_};
  std::array<double, 3> gravity;
  fdcc_bridge::ToolIdentificationSettings s = config_.tool_identification;
  {
    std::lock_guard<std::mutex> lock(live_mutex_);
    const fdcc_params& p = live_.running();
    std::copy(p.gravity, p.gravity + 3, gravity.begin());
    s.invert_readings = p.invert_sensor_wrench != 0;
  }
  ROS_INFO("%s: identify_tool: turning the tool through %zu orientations %.2f rad from here at %.2f rad/s", ns_.c_str(),
           s.poses, s.angle, s.speed);
  const fdcc_bridge::ToolIdentificationOutcome out =
      fdcc_bridge::identify_tool(core_, *model_, config_.ft_sensor_ref_link, gravity, s, cancel_identification_);
  if (!out.ok) {
    message = "tool identification failed: " + out.why;
    ROS_WARN("%s: %s", ns_.c_str(), message.c_str());
    return false;
  }
  const fdcc_tool_estimate& e = out.estimate;
  {
    std::lock_guard<std::mutex> lock(live_mutex_);
    // The values rqt_reconfigure edits too: back as they were if refused.
    const fdcc_params was = live_.running();
    const auto set_tool = [&](double mass, const double* com) {
      return live_.set("tool/mass", mass) && live_.set("tool/com_x", com[0]) && live_.set("tool/com_y", com[1]) &&
             live_.set("tool/com_z", com[2]);
    };
    const bool bound = set_tool(e.mass, e.com);
    std::string why;
    if (!bound || !live_.apply(core_, why)) {
      set_tool(was.tool_mass, was.tool_com);
      message = "the tool was measured but not applied (" + (bound ? why : "tool/* not live") + "):\n" +
                fdcc_bridge::tool_yaml(e, out.samples);
      return false;
    }
  }
  for (auto& group : reconfigure_) group->publish_current();
  // The update that takes the tool takes the tare with it: the zero is the
  // compensated reading at the start.
  if (core_.tare(1.0) != fdcc_bridge::RealtimeCore::Tare::kDone) {
    message = "the tool was measured and applied but the sensor not tared (call signal_taring):\n" +
              fdcc_bridge::tool_yaml(e, out.samples);
    return false;
  }
  message = fdcc_bridge::tool_yaml(e, out.samples);
  ROS_INFO("%s: identify_tool in %.1f s: %s", ns_.c_str(), out.seconds, message.c_str());
  return true;
}

void ComplianceCore::publish_stabilizer() {
  fdcc_bridge::StabilizerSample stab{};
  if (!core_.take_stabilizer(stab)) return;
  // data: the damping scale per compliance axis (trans_x .. rot_z; 1 is
  // untouched), then the oscillation index.
  std_msgs::Float64MultiArray msg;
  msg.layout.dim.resize(1);
  msg.layout.dim[0].label = "damping_scale_trans_x_to_rot_z_then_oscillation_index";
  msg.layout.dim[0].size = 7;
  msg.layout.dim[0].stride = 7;
  msg.data.assign(stab.scale.begin(), stab.scale.end());
  msg.data.push_back(stab.index);
  stabilizer_pub_.publish(msg);
}

void ComplianceCore::on_publish_timer(const ros::TimerEvent& /*event*/) {
  notices_.clear();
  report_.check(core_, *model_, ros::WallTime::now().toSec(), notices_);
  for (const fdcc_bridge::Notice& n : notices_) {
    if (n.warning) {
      ROS_WARN("%s: %s", ns_.c_str(), n.text.c_str());
    } else {
      ROS_INFO("%s: %s", ns_.c_str(), n.text.c_str());
    }
  }
  publish_stabilizer();
  const fdcc_bridge::Diagnosis::Level before = diagnosis_.level;
  diagnosis_ = diagnoser_.diagnose(core_, ros::WallTime::now().toSec());
  if (diagnosis_.level != before) {
    diagnostics_->force_update();
  } else {
    diagnostics_->update();
  }
  fdcc_state s{};
  if (!core_.take_state(s)) return;
  const fdcc_bridge::EndEffector ee = frames_.end_effector(s.pose, s.twist);
  const ros::Time stamp = ros::Time::now();
  geometry_msgs::PoseStamped pose;
  pose.header.stamp = stamp;
  pose.header.frame_id = config_.robot_base_link;
  const fdcc_pose& e = ee.pose;
  pose.pose.position.x = e.position[0];
  pose.pose.position.y = e.position[1];
  pose.pose.position.z = e.position[2];
  pose.pose.orientation.x = e.orientation[0];
  pose.pose.orientation.y = e.orientation[1];
  pose.pose.orientation.z = e.orientation[2];
  pose.pose.orientation.w = e.orientation[3];
  pose_pub_.publish(pose);
  geometry_msgs::TwistStamped twist;
  twist.header = pose.header;
  to_msg(ee.twist.data(), twist.twist.linear);
  to_msg(ee.twist.data() + 3, twist.twist.angular);
  twist_pub_.publish(twist);
  publish_wrench(wrench_pub_, s.net_wrench, s.pose, stamp);  // F_net, eq. 8
  if (config_.mode != Mode::kMotion) publish_wrench(measured_pub_, s.sensor_wrench, s.pose, stamp);
}

void ComplianceCore::publish_wrench(ros::Publisher& pub, const double* wrench, const fdcc_pose& compliance,
                                    const ros::Time& stamp) {
  // A WrenchStamped is at its frame's origin, in its axes.
  const std::array<double, 6> in_link = frames_.in_link(compliance, wrench);
  geometry_msgs::WrenchStamped w;
  w.header.stamp = stamp;
  w.header.frame_id = config_.compliance_ref_link;
  to_msg(in_link.data(), w.wrench.force);
  to_msg(in_link.data() + 3, w.wrench.torque);
  pub.publish(w);
}

}  // namespace fdcc_controllers
