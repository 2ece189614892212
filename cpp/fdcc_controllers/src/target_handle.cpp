// target_handle.cpp: fdcc_controllers/TargetHandle, a draggable target for
// RViz. An interactive marker (three arrows, three rings) is served at the
// controller's current pose; dragging it publishes the controller's
// target_frame. It starts where the tool is, so grabbing it moves nothing.
//
// Private parameters:
//   controller_ns       namespace of the controller or nodelet ("fdcc"):
//                       <ns>/current_pose is read, <ns>/target_frame written
//   target_frame_topic  the controller's target topic, relative to
//                       controller_ns ("target_frame")
//   scale               size of the handle (m, 0.25)
// The marker server's topics are under the nodelet's own name (RViz's
// InteractiveMarkers display: <name>/update). ~reset (std_srvs/Trigger) and
// the marker's menu put the handle, and the target, where the tool is now.
#include <geometry_msgs/PoseStamped.h>
#include <interactive_markers/interactive_marker_server.h>
#include <interactive_markers/menu_handler.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <std_srvs/Trigger.h>
#include <visualization_msgs/InteractiveMarker.h>
#include <visualization_msgs/InteractiveMarkerFeedback.h>

#if __has_include(<pluginlib/class_list_macros.hpp>)
#include <pluginlib/class_list_macros.hpp>
#else
#include <pluginlib/class_list_macros.h>
#endif

#include <cmath>
#include <memory>
#include <mutex>
#include <string>

namespace fdcc_controllers {

namespace {

constexpr const char* kMarker = "target";

/// One of the six handles: a move arrow or a ring about `axis`.
visualization_msgs::InteractiveMarkerControl axis_control(const std::string& name, double x, double y, double z,
                                                          std::uint8_t mode) {
  visualization_msgs::InteractiveMarkerControl c;
  c.name = name;
  // The control's orientation turns its x axis onto the wanted one.
  const double w = 1.0 + x;  // shortest arc from (1, 0, 0) to (x, y, z)
  const double qy = -z, qz = y;
  const double norm = std::sqrt(w * w + qy * qy + qz * qz);
  c.orientation.w = w / norm;
  c.orientation.x = 0.0;
  c.orientation.y = qy / norm;
  c.orientation.z = qz / norm;
  c.interaction_mode = mode;
  c.orientation_mode = visualization_msgs::InteractiveMarkerControl::INHERIT;
  return c;
}

bool finite(const geometry_msgs::Pose& p) {
  for (double v : {p.position.x, p.position.y, p.position.z, p.orientation.x, p.orientation.y, p.orientation.z,
                   p.orientation.w}) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

}  // namespace

class TargetHandle : public nodelet::Nodelet {
 private:
  using Feedback = visualization_msgs::InteractiveMarkerFeedback;

  void onInit() override {
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    std::string ns = "fdcc", target_topic = "target_frame";
    pnh.param<std::string>("controller_ns", ns, ns);
    pnh.param<std::string>("target_frame_topic", target_topic, target_topic);
    pnh.param("scale", scale_, scale_);
    if (!(scale_ > 0.0) || !std::isfinite(scale_)) {
      NODELET_ERROR("%s: scale must be > 0 m", pnh.getNamespace().c_str());
      throw std::invalid_argument("scale must be > 0 m");
    }
    ros::NodeHandle controller(getNodeHandle(), ns);
    target_pub_ = controller.advertise<geometry_msgs::PoseStamped>(target_topic, 3);
    pose_sub_ = controller.subscribe("current_pose", 3, &TargetHandle::on_current_pose, this);
    reset_ = pnh.advertiseService("reset", &TargetHandle::on_reset, this);
    // Its own spinner: feedback keeps flowing whatever the manager's threads do.
    server_ = std::make_unique<interactive_markers::InteractiveMarkerServer>(pnh.getNamespace(), "", true);
    menu_.insert("Reset to the current pose", [this](const Feedback::ConstPtr&) { reset_to_current(); });
    NODELET_INFO("%s: target handle for %s, waiting for %s", pnh.getNamespace().c_str(),
                 target_pub_.getTopic().c_str(), pose_sub_.getTopic().c_str());
  }

  void on_current_pose(const geometry_msgs::PoseStamped::ConstPtr& msg) {
    if (!finite(msg->pose)) return;
    std::lock_guard<std::mutex> lock(mutex_);
    current_ = *msg;
    if (!placed_) {
      place(*msg);
      NODELET_INFO("target handle placed at the current pose (%.3f, %.3f, %.3f) in '%s'", msg->pose.position.x,
                   msg->pose.position.y, msg->pose.position.z, msg->header.frame_id.c_str());
    }
  }

  /// Puts the marker at `pose` (called with mutex_ held).
  void place(const geometry_msgs::PoseStamped& pose) {
    visualization_msgs::InteractiveMarker m;
    m.header.frame_id = pose.header.frame_id;
    m.name = kMarker;
    m.description = "FDCC target";
    m.pose = pose.pose;
    m.scale = static_cast<float>(scale_);
    visualization_msgs::InteractiveMarkerControl grab;  // the sphere in the middle
    grab.name = "grab";
    grab.always_visible = true;
    grab.interaction_mode = visualization_msgs::InteractiveMarkerControl::MOVE_ROTATE_3D;
    visualization_msgs::Marker ball;
    ball.type = visualization_msgs::Marker::SPHERE;
    ball.scale.x = ball.scale.y = ball.scale.z = 0.2 * scale_;
    ball.color.r = 1.0f;
    ball.color.g = 0.55f;
    ball.color.b = 0.0f;
    ball.color.a = 0.8f;
    grab.markers.push_back(ball);
    m.controls.push_back(grab);
    const char* const names[3] = {"x", "y", "z"};
    for (int i = 0; i < 3; ++i) {
      const double x = i == 0, y = i == 1, z = i == 2;
      using C = visualization_msgs::InteractiveMarkerControl;
      m.controls.push_back(axis_control(std::string("move_") + names[i], x, y, z, C::MOVE_AXIS));
      m.controls.push_back(axis_control(std::string("rotate_") + names[i], x, y, z, C::ROTATE_AXIS));
    }
    server_->insert(m, [this](const Feedback::ConstPtr& f) { on_feedback(f); });
    menu_.apply(*server_, kMarker);
    server_->applyChanges();
    placed_ = true;
  }

  void on_feedback(const Feedback::ConstPtr& f) {
    // A drag sends POSE_UPDATE while moving and MOUSE_UP at the end; a click
    // without motion (MOUSE_DOWN) must not move the target.
    if (f->event_type != Feedback::POSE_UPDATE && f->event_type != Feedback::MOUSE_UP) return;
    if (!finite(f->pose)) return;
    geometry_msgs::PoseStamped target;
    target.header.stamp = ros::Time::now();
    target.header.frame_id = f->header.frame_id;
    target.pose = f->pose;
    target_pub_.publish(target);
    // The server took the dragged pose as pending; publish it, so that
    // every other view (a second RViz, update_full) shows the target too.
    server_->applyChanges();
  }

  void reset_to_current() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (current_.header.frame_id.empty()) return;
    geometry_msgs::PoseStamped target = current_;
    target.header.stamp = ros::Time::now();
    target_pub_.publish(target);
    place(current_);
  }

  bool on_reset(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      res.success = placed_;
    }
    if (!res.success) {
      res.message = "no current_pose received yet";
      return true;
    }
    reset_to_current();
    res.message = "target and handle at the current pose";
    return true;
  }

  double scale_ = 0.25;
  std::mutex mutex_;
  geometry_msgs::PoseStamped current_;
  bool placed_ = false;
  ros::Publisher target_pub_;
  ros::Subscriber pose_sub_;
  ros::ServiceServer reset_;
  interactive_markers::MenuHandler menu_;
  std::unique_ptr<interactive_markers::InteractiveMarkerServer> server_;
};

}  // namespace fdcc_controllers

PLUGINLIB_EXPORT_CLASS(fdcc_controllers::TargetHandle, nodelet::Nodelet)
