// config.h: the controller configuration read from the ROS parameter server,
// with the FZI cartesian_controllers names plus the FDCC additions. One
// implementation for the ros_control plugins and the nodelet.
#pragma once

#include <fdcc/fdcc.h>
#include <ros/node_handle.h>

#include "fdcc_bridge/adapter_keys.h"
#include "fdcc_bridge/tool_identification.h"

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace fdcc_controllers {

/// Which of the three FZI controller behaviours a plugin has.
enum class Mode {
  kCompliance,  ///< target pose + sensor + target wrench (spring, damper, force)
  kMotion,      ///< target pose only; the sensor is not used
  kForce,       ///< sensor + target wrench; no spring (stiffness forced to 0)
};

/// "compliance", "motion" or "force".
const char* mode_name(Mode mode);

/// Invalid configuration; what() names the parameter.
class ConfigError : public std::runtime_error {
 public:
  ConfigError(const std::string& parameter, const std::string& problem)
      : std::runtime_error("parameter '" + parameter + "': " + problem), parameter_(parameter) {}
  /// A message that names the parameter itself ("unknown parameter 'x' ...").
  enum Whole { kWhole };
  ConfigError(const std::string& parameter, const std::string& message, Whole)
      : std::runtime_error(message), parameter_(parameter) {}
  /// The ROS parameter at fault (relative to the controller's namespace).
  const std::string& parameter() const noexcept { return parameter_; }

 private:
  std::string parameter_;
};

/// Everything the controllers and the nodelet read at start-up.
struct Config {
  Mode mode = Mode::kCompliance;
  std::string robot_description;  ///< URDF text
  std::string robot_base_link;
  std::string end_effector_link;
  std::string compliance_ref_link;  ///< default: end_effector_link
  std::string ft_sensor_ref_link;   ///< default: end_effector_link (or the sensor handle's frame)
  bool ft_sensor_ref_link_given = false;  ///< set by the user, not defaulted
  /// The name of a ros_control ForceTorqueSensorHandle to read in update()
  /// instead of the ft_sensor_wrench topic; empty: the topic.
  std::string ft_sensor_handle;
  std::vector<std::string> joints;  ///< the hardware's joint names, in the order given
  // The adapter keys' values, defaults from the schema (fdcc_adapter_key_*).
  std::string target_frame_topic;
  double publish_rate = 0.0;        ///< Hz, current_pose/current_twist (the nodelet's timer: control_rate, this when unset)
  double ft_sensor_timeout = 0.0;   ///< s without a sensor message before it counts as lost
  double ft_sensor_freeze_timeout = 0.0;  ///< s of one reading bit for bit before it counts as lost (0: never)
  /// Each update takes the mean of the sensor messages that arrived since
  /// the last one (a box filter before the decimation to the control rate),
  /// not only the newest.
  bool ft_sensor_averaging = false;
  fdcc_params params{};             ///< engine parameters (validated)
  /// Table parameters without a field in fdcc_params (added after ABI 3),
  /// by path: set on the controller when it is made.
  std::vector<std::pair<std::string, double>> controller_params;
  std::vector<double> posture;      ///< nullspace/posture in the order of joints; empty: the posture at start
  /// tool_identification/* (the compliance controller's identify_tool).
  fdcc_bridge::ToolIdentificationSettings tool_identification;
  /// trajectory/* (follow_joint_trajectory: motion and compliance).
  double trajectory_hold_back = 0.05;  ///< m: the trajectory's time stops this far from the tool (0: never)
  double trajectory_goal_time = 1.0;   ///< s after the end for the goal tolerance, unless the goal says
  /// Every adapter key's value (the nodelet's own among them).
  fdcc_bridge::KeyValues keys;
  /// tcp_offset given: the tool point (end_effector_link then tcp_offset) is
  /// what target_frame, current_pose and target_twist refer to, as if the
  /// URDF had that link and end_effector_link named it.
  bool has_tcp_offset = false;
};

/// Reads and validates the configuration under nh (the controller's
/// namespace) for `adapter`, FDCC_SCOPE_CONTROLLER (in `mode`) or
/// FDCC_SCOPE_NODELET (in the mode its `mode` key names). Throws
/// ConfigError.
Config read_config(const ros::NodeHandle& nh, uint32_t adapter, Mode mode = Mode::kCompliance);

/// The ROS name of the parameter the last failed fdcc call on this thread
/// rejected (fdcc_last_error_parameter: its path in the engine's table),
/// or "tcp_offset", the one engine parameter without a row.
std::string last_error_parameter();

}  // namespace fdcc_controllers
