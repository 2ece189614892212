// config.cpp: reading the parameter server. The engine's parameters are
// read row by row from its parameter table (fdcc_param_*): their ROS names,
// kinds and ranges are the engine's, checked by the engine, and a rejection
// names its parameter by path (fdcc_last_error_parameter), so there is one
// definition of "valid" and no list of engine parameters here. The table
// is read through the bridge (fdcc_bridge/param_source.h), as any
// framework's adapter reads it.
#include "fdcc_controllers/config.h"

#include <fdcc/fdcc.hpp>

#include <ros/console.h>
#include <xmlrpcpp/XmlRpcValue.h>

#include "fdcc_bridge/param_source.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace fdcc_controllers {

const char* const kAxes[6] = {"trans_x", "trans_y", "trans_z", "rot_x", "rot_y", "rot_z"};

namespace {


/// The names this reader handles itself, beside the engine's table: full
/// paths (a group's children are checked, see check_groups).
const std::vector<std::string> kOwnKeys = {
    "type", "joints", "robot_base_link", "end_effector_link", "compliance_ref_link", "ft_sensor_ref_link",
    "target_frame_topic", "publish_rate", "ft_sensor_timeout", "ft_sensor_averaging", "ft_sensor_handle", "solver/publish_state_feedback",
    "nullspace/posture",
    "tcp_offset/x", "tcp_offset/y", "tcp_offset/z", "tcp_offset/qx", "tcp_offset/qy", "tcp_offset/qz", "tcp_offset/qw"};

/// Typed access to one namespace; every getter leaves the value unchanged
/// when the parameter is absent and throws ConfigError on a wrong type.
class Reader {
 public:
  explicit Reader(const ros::NodeHandle& nh) : nh_(nh) {}

  bool has(const std::string& key) const { return nh_.hasParam(key); }

  bool number(const std::string& key, double& out) const {
    XmlRpc::XmlRpcValue v;
    if (!nh_.getParam(key, v)) return false;
    if (v.getType() == XmlRpc::XmlRpcValue::TypeInt) {
      out = static_cast<int>(v);
    } else if (v.getType() == XmlRpc::XmlRpcValue::TypeDouble) {
      out = static_cast<double>(v);
    } else {
      throw ConfigError(key, "must be a number");
    }
    if (!std::isfinite(out)) throw ConfigError(key, "must be finite");
    return true;
  }

  /// A number that may also be .inf (limits where infinity means "off").
  bool number_or_inf(const std::string& key, double& out) const {
    XmlRpc::XmlRpcValue v;
    if (!nh_.getParam(key, v)) return false;
    if (v.getType() == XmlRpc::XmlRpcValue::TypeDouble && std::isinf(static_cast<double>(v))) {
      out = static_cast<double>(v);
      return true;
    }
    return number(key, out);
  }

  bool flag(const std::string& key, int32_t& out) const {
    XmlRpc::XmlRpcValue v;
    if (!nh_.getParam(key, v)) return false;
    if (v.getType() != XmlRpc::XmlRpcValue::TypeBoolean) throw ConfigError(key, "must be true or false");
    out = static_cast<bool>(v) ? 1 : 0;
    return true;
  }

  bool text(const std::string& key, std::string& out) const {
    XmlRpc::XmlRpcValue v;
    if (!nh_.getParam(key, v)) return false;
    if (v.getType() != XmlRpc::XmlRpcValue::TypeString) throw ConfigError(key, "must be a string");
    out = static_cast<std::string>(v);
    if (out.empty()) throw ConfigError(key, "must not be empty");
    return true;
  }

  std::string required_text(const std::string& key) const {
    std::string out;
    if (!text(key, out)) throw ConfigError(key, "is required (not set in " + nh_.getNamespace() + ")");
    return out;
  }

  const ros::NodeHandle& nh() const { return nh_; }

 private:
  const ros::NodeHandle& nh_;
};

void read_joints(const Reader& r, Config& c) {
  XmlRpc::XmlRpcValue v;
  if (!r.nh().getParam("joints", v)) throw ConfigError("joints", "is required: the list of joint names to command");
  if (v.getType() != XmlRpc::XmlRpcValue::TypeArray || v.size() == 0) {
    throw ConfigError("joints", "must be a non-empty list of joint names");
  }
  for (int i = 0; i < v.size(); ++i) {
    if (v[i].getType() != XmlRpc::XmlRpcValue::TypeString) throw ConfigError("joints", "must contain only strings");
    const std::string name = static_cast<std::string>(v[i]);
    if (std::find(c.joints.begin(), c.joints.end(), name) != c.joints.end()) {
      throw ConfigError("joints", "lists '" + name + "' twice");
    }
    c.joints.push_back(name);
  }
}

/// A ROS parameter as the bridge's table reader takes it (a NaN is
/// refused here, where .inf is allowed: limits where infinity means off).
fdcc_bridge::ParamValue ros_value(const Reader& r, const std::string& key) {
  using Kind = fdcc_bridge::ParamValue::Kind;
  XmlRpc::XmlRpcValue v;
  if (!r.nh().getParam(key, v)) return {};
  switch (v.getType()) {
    case XmlRpc::XmlRpcValue::TypeInt:
      return {Kind::kNumber, static_cast<double>(static_cast<int>(v)), false};
    case XmlRpc::XmlRpcValue::TypeDouble:
      if (std::isnan(static_cast<double>(v))) throw ConfigError(key, "must be finite");
      return {Kind::kNumber, static_cast<double>(v), false};
    case XmlRpc::XmlRpcValue::TypeBoolean:
      return {Kind::kFlag, 0.0, static_cast<bool>(v)};
    default:
      return {Kind::kOther, 0.0, false};
  }
}

/// Every row of the engine's table, through the bridge (one reader for
/// every framework: fdcc_bridge::read_table).
void read_engine_params(const Reader& r, Config& c) {
  fdcc_bridge::EngineParams engine;
  engine.params = c.params;
  try {
    fdcc_bridge::read_table([&](const std::string& key) { return ros_value(r, key); }, engine);
  } catch (const fdcc_bridge::ParamError& e) {
    throw ConfigError(e.path(), e.what());
  }
  c.params = engine.params;
  c.controller_params = engine.by_path;
}

/// The children of every group of the configuration must be known ones
/// (typos are errors), and a group must be a mapping; unknown top-level
/// names are only warned about (other nodes share namespaces).
void check_groups(const ros::NodeHandle& nh, const std::map<std::string, std::set<std::string>>& groups) {
  std::vector<std::string> full;
  if (!nh.getParamNames(full)) return;
  const std::string ns = nh.getNamespace() + "/";
  std::vector<std::string> names;
  for (const std::string& f : full) {
    if (f.compare(0, ns.size(), ns) == 0) names.push_back(f.substr(ns.size()));
  }
  try {
    fdcc_bridge::check_names(names, groups);
  } catch (const fdcc_bridge::ParamError& e) {
    throw ConfigError(e.path(), e.what());
  }
}

/// tcp_offset/{x,y,z,qx,qy,qz,qw}: the tool point in end_effector_link.
void read_tcp_offset(const Reader& r, Config& c) {
  // Its keys are checked with every other group's (check_groups); only a
  // given one makes a tool point.
  const char* const keys[] = {"x", "y", "z", "qx", "qy", "qz", "qw"};
  if (std::none_of(std::begin(keys), std::end(keys), [&](const char* k) { return r.has(std::string("tcp_offset/") + k); })) {
    return;
  }
  fdcc_pose& t = c.params.tcp_offset;
  r.number("tcp_offset/x", t.position[0]);
  r.number("tcp_offset/y", t.position[1]);
  r.number("tcp_offset/z", t.position[2]);
  r.number("tcp_offset/qx", t.orientation[0]);
  r.number("tcp_offset/qy", t.orientation[1]);
  r.number("tcp_offset/qz", t.orientation[2]);
  r.number("tcp_offset/qw", t.orientation[3]);
  c.has_tcp_offset = true;
}

/// nullspace/posture: one position per entry of `joints`, in that order.
void read_posture(const Reader& r, Config& c) {
  XmlRpc::XmlRpcValue v;
  if (!r.nh().getParam("nullspace/posture", v)) return;
  if (v.getType() != XmlRpc::XmlRpcValue::TypeArray || v.size() != static_cast<int>(c.joints.size())) {
    throw ConfigError("nullspace/posture", "must be a list of " + std::to_string(c.joints.size()) +
                                               " joint positions, in the order of 'joints'");
  }
  for (int i = 0; i < v.size(); ++i) {
    double x = 0.0;
    if (v[i].getType() == XmlRpc::XmlRpcValue::TypeInt) {
      x = static_cast<int>(v[i]);
    } else if (v[i].getType() == XmlRpc::XmlRpcValue::TypeDouble) {
      x = static_cast<double>(v[i]);
    } else {
      throw ConfigError("nullspace/posture", "must contain only numbers");
    }
    if (!std::isfinite(x)) throw ConfigError("nullspace/posture", "must contain only finite numbers");
    c.posture.push_back(x);
  }
}

void warn_about_unknown_keys(const ros::NodeHandle& nh, const std::set<std::string>& known,
                             const std::vector<std::string>& extra) {
  std::vector<std::string> names;
  if (!nh.getParamNames(names)) return;
  const std::string prefix = nh.getNamespace() + "/";
  std::set<std::string> reported;
  for (const std::string& name : names) {
    if (name.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string key = name.substr(prefix.size(), name.find('/', prefix.size()) - prefix.size());
    if (known.count(key) || std::find(extra.begin(), extra.end(), key) != extra.end()) continue;
    if (reported.insert(key).second) ROS_WARN("%s: ignoring unknown parameter '%s'", nh.getNamespace().c_str(), key.c_str());
  }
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

Config read_config(const ros::NodeHandle& nh, Mode mode, const std::vector<std::string>& extra_keys) {
  Reader r(nh);
  Config c;
  c.mode = mode;
  c.params = fdcc_params_default();

  std::string description_key;
  if (!nh.searchParam("robot_description", description_key) || !nh.getParam(description_key, c.robot_description) ||
      c.robot_description.empty()) {
    throw ConfigError("robot_description", "no URDF found (searched upwards from " + nh.getNamespace() + ")");
  }
  c.robot_base_link = r.required_text("robot_base_link");
  c.end_effector_link = r.required_text("end_effector_link");
  c.compliance_ref_link = c.end_effector_link;
  r.text("compliance_ref_link", c.compliance_ref_link);
  c.ft_sensor_ref_link = c.end_effector_link;
  if (mode != Mode::kMotion) {
    c.ft_sensor_ref_link_given = r.text("ft_sensor_ref_link", c.ft_sensor_ref_link);
    r.text("ft_sensor_handle", c.ft_sensor_handle);
  } else if (nh.hasParam("ft_sensor_handle")) {
    ROS_WARN("%s: ft_sensor_handle ignored: a motion controller reads no sensor", nh.getNamespace().c_str());
  }
  read_joints(r, c);
  r.text("target_frame_topic", c.target_frame_topic);
  if (r.number("publish_rate", c.publish_rate) && !(c.publish_rate > 0.0 && c.publish_rate <= 10000.0)) {
    throw ConfigError("publish_rate", "must be in (0, 10000] Hz");
  }
  if (r.number("ft_sensor_timeout", c.ft_sensor_timeout) && !(c.ft_sensor_timeout > 0.0)) {
    throw ConfigError("ft_sensor_timeout", "must be > 0 s");
  }
  int32_t averaging = 1;
  if (r.flag("ft_sensor_averaging", averaging)) c.ft_sensor_averaging = averaging != 0;
  const auto groups = fdcc_bridge::groups_of(fdcc_bridge::known_paths(kOwnKeys));
  check_groups(nh, groups);
  read_engine_params(r, c);
  read_tcp_offset(r, c);
  if (c.has_tcp_offset && c.compliance_ref_link != c.end_effector_link) {
    throw ConfigError("tcp_offset", "is the tool point in end_effector_link; it cannot be combined with a compliance_ref_link ('" +
                                        c.compliance_ref_link + "') other than end_effector_link ('" +
                                        c.end_effector_link + "')");
  }
  read_posture(r, c);
  if (fdcc_params_validate(&c.params) != FDCC_OK) throw ConfigError(last_error_parameter(), fdcc_last_error());
  // The force controller has no spring: the engine's choice of what that is.
  if (mode == Mode::kForce && fdcc_params_force_control(&c.params) != FDCC_OK) {
    throw ConfigError(last_error_parameter(), fdcc_last_error());
  }
  warn_about_unknown_keys(nh, groups.at(""), extra_keys);
  return c;
}

std::string last_error_parameter() {
  const char* path = fdcc_last_error_parameter();
  return path ? path : "tcp_offset";
}

}  // namespace fdcc_controllers
