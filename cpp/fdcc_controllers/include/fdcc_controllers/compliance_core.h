// compliance_core.h: everything the ros_control plugins and the nodelet share:
// configuration, the fdcc engine, the ROS inputs (targets, sensor, taring,
// dynamic_reconfigure) handed to the real-time side through the bridge's
// mailboxes (cpp/fdcc_bridge), and state publishing off the real-time thread.
#pragma once

#include <fdcc/fdcc.hpp>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/TwistStamped.h>
#include <geometry_msgs/WrenchStamped.h>
#include <ros/node_handle.h>
#include <ros/time.h>
#include <ros/wall_timer.h>
#include <ros/timer.h>
#include <std_msgs/Float64MultiArray.h>
#include <std_srvs/Trigger.h>
#include <diagnostic_updater/diagnostic_updater.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <array>
#include <atomic>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "fdcc_bridge/diagnosis.h"
#include "fdcc_bridge/frames.h"
#include "fdcc_bridge/health_report.h"
#include "fdcc_bridge/live_params.h"
#include "fdcc_bridge/realtime_core.h"
#include "fdcc_controllers/config.h"
#include "fdcc_controllers/reconfigure_group.h"
#include "fdcc_controllers/tool_service.h"
#if FDCC_TRAJECTORY_ACTION
#include "fdcc_controllers/trajectory_action.h"
#endif

namespace fdcc_controllers {

class ComplianceCore {
 public:
  ComplianceCore() = default;
  ComplianceCore(const ComplianceCore&) = delete;
  ComplianceCore& operator=(const ComplianceCore&) = delete;
  ~ComplianceCore();

  /// Finds a ros_control force-torque sensor handle by name and returns
  /// the frame its readings are in; throws ConfigError otherwise.
  using SensorLookup = std::function<std::string(const std::string& handle)>;

  /// Reads the configuration under nh for `adapter` (FDCC_SCOPE_CONTROLLER
  /// in `mode`, or FDCC_SCOPE_NODELET in its `mode` key's), builds the
  /// engine for the chain and
  /// starts the ROS interfaces. Joint arrays of the real-time calls are in
  /// the order of config().joints (the hardware's names). With
  /// ft_sensor_handle set, lookup resolves it (only the ros_control
  /// controllers have one) and the sensor comes from read_sensor() instead
  /// of the ft_sensor_wrench topic. Throws ConfigError naming the
  /// parameter. Not real-time safe.
  void init(ros::NodeHandle& nh, uint32_t adapter, Mode mode = Mode::kCompliance, const SensorLookup& lookup = {});

  /// Whether the sensor is a hardware handle (ft_sensor_handle) read with
  /// read_sensor().
  bool sensor_from_hardware() const noexcept { return sensor_from_hardware_; }

  /// The hardware sensor's reading for the next update(), in
  /// ft_sensor_ref_link; a null half reads as zero. A non-finite reading is
  /// rejected (counted and reported off the real-time thread): the last
  /// good one stays, and goes stale after ft_sensor_timeout as a silent
  /// topic does. Real-time safe.
  void read_sensor(const ros::Time& now, const double* force, const double* torque) noexcept;

  const Config& config() const noexcept { return config_; }
  std::size_t dof() const noexcept { return core_.joint_order().size(); }

  /// Restarts the engine at rest at q (hold still there, target = here,
  /// older targets dropped). Real-time safe.
  fdcc_status start(const double* q) noexcept;

  /// One control cycle: applies new parameters, targets, sensor data and
  /// taring requests, runs the engine and writes the commands (q_cmd,
  /// qd_cmd may be null). On any failure writes the last good command.
  /// Real-time safe: no allocation, lock, blocking or logging.
  fdcc_status update(const ros::Time& now, const double* q, double period_s, double* q_cmd,
                     double* qd_cmd) noexcept;

  /// The controller stops (no update until the next start): a running
  /// trajectory's goal is aborted. Real-time safe.
  void stop() noexcept { core_.stop(); }

  /// The last good command. Real-time safe.
  void hold(double* q_cmd, double* qd_cmd) noexcept;

  /// Whether there is a command to send: false until a start or an update
  /// is accepted (a measured joint that cannot be true keeps it false); then
  /// send nothing, so the robot holds where it is. Real-time safe.
  bool has_command() const noexcept { return core_.has_command(); }

  /// Whether the last accepted update re-synced to the measured joints (the
  /// engine decides). Real-time safe.
  bool resynced() const noexcept { return core_.resynced(); }

 private:
  static constexpr std::size_t kMaxPostureJoints = fdcc_bridge::kMaxPostureJoints;
  static constexpr std::size_t kMaxExtraParams = fdcc_bridge::kMaxExtraParams;

  void resolve_sensor_frame(const SensorLookup& lookup);
  void build_engine();
  void start_ros(ros::NodeHandle& nh);
  void add_reconfigure(ros::NodeHandle& nh);
  void on_target_frame(const geometry_msgs::PoseStamped::ConstPtr& msg);
  void on_target_wrench(const geometry_msgs::WrenchStamped::ConstPtr& msg);
  void on_sensor_wrench(const geometry_msgs::WrenchStamped::ConstPtr& msg);
  void on_posture(const std_msgs::Float64MultiArray::ConstPtr& msg);
  void on_target_twist(const geometry_msgs::TwistStamped::ConstPtr& msg);
  bool on_taring(std_srvs::Trigger::Request& req, std_srvs::Trigger::Response& res);
  /// identify_tool: measures the tool (fdcc_bridge::identify_tool), applies
  /// tool/* live, tares; the YAML or why not in message. On the
  /// ToolService's thread.
  bool identify_tool(std::string& message);
  /// While identify_tool runs, a target from a topic is dropped (warned).
  bool busy_identifying() const;
  void on_publish_timer(const ros::TimerEvent& event);
  void publish_stabilizer();
  /// A wrench of the state (at the compliance point, base axes) as a
  /// WrenchStamped in compliance_ref_link.
  void publish_wrench(ros::Publisher& pub, const double* wrench, const fdcc_pose& compliance, const ros::Time& stamp);
  std::optional<fdcc_bridge::Rigid> base_from(const std::string& frame, std::string& why);

  Config config_;
  std::string ns_;
  std::unique_ptr<fdcc::Model> model_;
  std::unique_ptr<fdcc::Controller> ctrl_;
  fdcc_bridge::Frames frames_;  // the end effector, compliance frame and compliance_ref_link (constant)

  // The real-time side: the mailboxes from the callbacks, the sensor, the
  // joint order, the update and what it hands back.
  fdcc_bridge::RealtimeCore core_;
  bool sensor_from_hardware_ = false;
  fdcc_bridge::HealthReport report_;
  std::vector<fdcc_bridge::Notice> notices_;
  // /diagnostics: one status named after the namespace, from the bridge's
  // diagnosis (published at once when its level changes).
  std::unique_ptr<diagnostic_updater::Updater> diagnostics_;
  fdcc_bridge::Diagnoser diagnoser_;
  fdcc_bridge::Diagnosis diagnosis_;

  // dynamic_reconfigure: the live values its groups edit (under
  // live_mutex_).
  std::mutex live_mutex_;
  fdcc_bridge::LiveParams live_;
  std::vector<std::unique_ptr<ReconfigureGroup>> reconfigure_;

  std::unique_ptr<tf2_ros::Buffer> tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  std::vector<ros::Subscriber> subscribers_;
  ros::Subscriber sensor_sub_;  // ft_sensor_wrench (its publishers are counted)
  ros::ServiceServer taring_;
  ros::Publisher pose_pub_, twist_pub_, wrench_pub_, measured_pub_, stabilizer_pub_;
  ros::Timer publish_timer_;
  std::atomic<bool> identifying_{false};
  std::atomic<bool> cancel_identification_{false};
  std::unique_ptr<ToolService> tool_service_;
#if FDCC_TRAJECTORY_ACTION
  std::unique_ptr<TrajectoryAction> trajectory_;  // follow_joint_trajectory (motion and compliance)
#endif
};

}  // namespace fdcc_controllers
