// config.cpp: reading the parameter server. The engine's parameters are
// read row by row from its parameter table (fdcc_param_*): their ROS names,
// kinds and ranges are the engine's, checked by the engine, and a rejection
// names its parameter by path (fdcc_last_error_parameter). The keys the
// adapters read themselves (links, joints, topics, rates) are rows of the
// same schema (fdcc_adapter_key_*), with their kinds, ranges and scopes.
// Both are read through the bridge (fdcc_bridge/param_source.h,
// adapter_keys.h), as any framework's adapter reads them, so no list of
// parameters is kept here.
#include "fdcc_controllers/config.h"

#include <fdcc/fdcc.hpp>

#include <ros/console.h>
#include <xmlrpcpp/XmlRpcValue.h>

#include "fdcc_bridge/adapter_keys.h"
#include "fdcc_bridge/param_source.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace fdcc_controllers {

namespace {


/// A ROS parameter as the bridge's readers take it (a NaN is refused
/// here, where .inf is allowed: limits where infinity means off).
fdcc_bridge::ParamValue value_of(const std::string& key, XmlRpc::XmlRpcValue& v) {
  using Kind = fdcc_bridge::ParamValue::Kind;
  fdcc_bridge::ParamValue out;
  switch (v.getType()) {
    case XmlRpc::XmlRpcValue::TypeInt:
      out.kind = Kind::kNumber;
      out.number = static_cast<int>(v);
      break;
    case XmlRpc::XmlRpcValue::TypeDouble:
      if (std::isnan(static_cast<double>(v))) throw ConfigError(key, "must be finite");
      out.kind = Kind::kNumber;
      out.number = static_cast<double>(v);
      break;
    case XmlRpc::XmlRpcValue::TypeBoolean:
      out.kind = Kind::kFlag;
      out.flag = static_cast<bool>(v);
      break;
    case XmlRpc::XmlRpcValue::TypeString:
      out.kind = Kind::kText;
      out.text = static_cast<std::string>(v);
      break;
    case XmlRpc::XmlRpcValue::TypeArray:
      out.kind = Kind::kList;
      for (int i = 0; i < v.size(); ++i) out.items.push_back(value_of(key, v[i]));
      break;
    default:
      out.kind = Kind::kOther;
  }
  return out;
}

fdcc_bridge::ParamValue ros_value(const ros::NodeHandle& nh, const std::string& key) {
  XmlRpc::XmlRpcValue v;
  if (!nh.getParam(key, v)) return {};
  return value_of(key, v);
}

/// Every row of the engine's table, through the bridge (one reader for
/// every framework: fdcc_bridge::read_table).
void read_engine_params(const ros::NodeHandle& nh, Config& c) {
  fdcc_bridge::EngineParams engine;
  engine.params = c.params;
  try {
    fdcc_bridge::read_table([&](const std::string& key) { return ros_value(nh, key); }, engine);
  } catch (const fdcc_bridge::ParamError& e) {
    throw ConfigError(e.path(), e.what());
  }
  c.params = engine.params;
  c.controller_params = engine.by_path;
}

/// The parameter names below nh's namespace, relative to it.
std::vector<std::string> names_in(const ros::NodeHandle& nh) {
  std::vector<std::string> full, names;
  if (!nh.getParamNames(full)) return names;
  const std::string ns = nh.getNamespace() + "/";
  for (const std::string& f : full) {
    if (f.compare(0, ns.size(), ns) == 0) names.push_back(f.substr(ns.size()));
  }
  return names;
}

/// The children of every group of the configuration must be known ones
/// (typos are errors), and a group must be a mapping; unknown top-level
/// names are check_unknown's.
void check_groups(const std::vector<std::string>& names, const std::map<std::string, std::set<std::string>>& groups) {
  try {
    fdcc_bridge::check_names(names, groups);
  } catch (const fdcc_bridge::ParamError& e) {
    throw ConfigError(e.path(), e.what());
  }
}

/// tcp_offset/{x,y,z,qx,qy,qz,qw}: the tool point in end_effector_link,
/// made when one of them is given.
void read_tcp_offset(const fdcc_bridge::KeyValues& keys, Config& c) {
  const char* const names[] = {"x", "y", "z", "qx", "qy", "qz", "qw"};
  double v[7];
  for (int i = 0; i < 7; ++i) {
    const std::string path = std::string("tcp_offset/") + names[i];
    c.has_tcp_offset = c.has_tcp_offset || keys.given(path);
    v[i] = keys.number(path);
  }
  if (!c.has_tcp_offset) return;
  fdcc_pose& t = c.params.tcp_offset;
  std::copy(v, v + 3, t.position);
  std::copy(v + 3, v + 7, t.orientation);
}

/// The names in the namespace that nothing reads: an error naming the
/// nearest known path, or with ignore_unknown_parameters a warning (a
/// namespace shared with other tools).
void check_unknown(const ros::NodeHandle& nh, const std::vector<std::string>& names,
                   const std::map<std::string, std::set<std::string>>& groups, bool ignore) {
  for (const std::string& key : fdcc_bridge::unknown_names(names, groups)) {
    const std::string what = "unknown parameter '" + key + "'" + fdcc_bridge::did_you_mean(key);
    if (!ignore) throw ConfigError(key, what, ConfigError::kWhole);
    ROS_WARN("%s: ignoring %s", nh.getNamespace().c_str(), what.c_str());
  }
}

uint32_t scope_of(Mode mode) {
  switch (mode) {
    case Mode::kMotion:
      return FDCC_SCOPE_MOTION;
    case Mode::kForce:
      return FDCC_SCOPE_FORCE;
    case Mode::kCompliance:
      break;
  }
  return FDCC_SCOPE_COMPLIANCE;
}

/// The adapter keys: links, joints, topics, rates, the tool point.
void read_adapter_keys(const ros::NodeHandle& nh, Config& c) {
  const fdcc_bridge::KeyValues& keys = c.keys;
  for (const std::string& path : keys.unused_in(scope_of(c.mode))) {
    ROS_WARN("%s: %s ignored: a %s controller does not read it", nh.getNamespace().c_str(), path.c_str(),
             mode_name(c.mode));
  }
  const bool sensing = c.mode != Mode::kMotion;
  c.robot_base_link = keys.text("robot_base_link");
  c.end_effector_link = keys.text("end_effector_link");
  c.compliance_ref_link = keys.given("compliance_ref_link") ? keys.text("compliance_ref_link") : c.end_effector_link;
  c.ft_sensor_ref_link_given = sensing && keys.given("ft_sensor_ref_link");
  c.ft_sensor_ref_link = c.ft_sensor_ref_link_given ? keys.text("ft_sensor_ref_link") : c.end_effector_link;
  if (sensing && keys.given("ft_sensor_handle")) c.ft_sensor_handle = keys.text("ft_sensor_handle");
  c.joints = keys.texts("joints");
  c.target_frame_topic = keys.text("target_frame_topic");
  c.publish_rate = keys.number("publish_rate");
  c.ft_sensor_timeout = keys.number("ft_sensor_timeout");
  c.ft_sensor_freeze_timeout = keys.number("ft_sensor_freeze_timeout");
  c.ft_sensor_averaging = keys.flag("ft_sensor_averaging");
  c.posture = keys.numbers("nullspace/posture");
  if (!c.posture.empty() && c.posture.size() != c.joints.size()) {
    throw ConfigError("nullspace/posture", "must be a list of " + std::to_string(c.joints.size()) +
                                               " joint positions, in the order of 'joints'");
  }
  if (c.mode == Mode::kCompliance) {
    c.tool_identification.angle = keys.number("tool_identification/angle");
    c.tool_identification.speed = keys.number("tool_identification/speed");
    const double poses = keys.number("tool_identification/poses");
    if (poses != std::round(poses)) throw ConfigError("tool_identification/poses", "must be a whole number");
    c.tool_identification.poses = static_cast<std::size_t>(poses);
  }
  if (c.mode != Mode::kForce) {
    c.trajectory_hold_back = keys.number("trajectory/hold_back_distance");
    c.trajectory_goal_time = keys.number("trajectory/goal_time");
  }
  read_tcp_offset(keys, c);
}

}  // namespace

const char* mode_name(Mode mode) {
  switch (mode) {
    case Mode::kMotion:
      return "motion";
    case Mode::kForce:
      return "force";
    case Mode::kCompliance:
      break;
  }
  return "compliance";
}

Config read_config(const ros::NodeHandle& nh, uint32_t adapter, Mode mode) {
  Config c;
  c.params = fdcc_params_default();
  const auto groups = fdcc_bridge::groups_of(fdcc_bridge::known_paths(adapter));
  const std::vector<std::string> names = names_in(nh);
  check_groups(names, groups);
  try {
    c.keys = fdcc_bridge::read_keys([&](const std::string& key) { return ros_value(nh, key); }, adapter);
  } catch (const fdcc_bridge::ParamError& e) {
    throw ConfigError(e.path(), e.what());
  }
  c.mode = mode;
  if (adapter == FDCC_SCOPE_NODELET) {
    const std::string& m = c.keys.text("mode");
    c.mode = m == "motion" ? Mode::kMotion : m == "force" ? Mode::kForce : Mode::kCompliance;
  }
  std::string description_key;
  if (!nh.searchParam("robot_description", description_key) || !nh.getParam(description_key, c.robot_description) ||
      c.robot_description.empty()) {
    throw ConfigError("robot_description", "no URDF found (searched upwards from " + nh.getNamespace() + ")");
  }
  read_adapter_keys(nh, c);
  read_engine_params(nh, c);
  if (c.has_tcp_offset && c.compliance_ref_link != c.end_effector_link) {
    throw ConfigError("tcp_offset", "is the tool point in end_effector_link; it cannot be combined with a compliance_ref_link ('" +
                                        c.compliance_ref_link + "') other than end_effector_link ('" +
                                        c.end_effector_link + "')");
  }
  if (fdcc_params_validate(&c.params) != FDCC_OK) throw ConfigError(last_error_parameter(), fdcc_last_error());
  // The force controller has no spring: the engine's choice of what that is.
  if (c.mode == Mode::kForce && fdcc_params_force_control(&c.params) != FDCC_OK) {
    throw ConfigError(last_error_parameter(), fdcc_last_error());
  }
  check_unknown(nh, names, groups, c.keys.flag("ignore_unknown_parameters"));
  return c;
}

std::string last_error_parameter() {
  const char* path = fdcc_last_error_parameter();
  return path ? path : "tcp_offset";
}

}  // namespace fdcc_controllers
