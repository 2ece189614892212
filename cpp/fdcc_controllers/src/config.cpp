// config.cpp: reading the parameter server. Values are type-checked here;
// ranges are checked by the engine (fdcc_params_validate), whose message is
// translated back to the ROS name, so there is one definition of "valid".
#include "fdcc_controllers/config.h"

#include <ros/console.h>
#include <xmlrpcpp/XmlRpcValue.h>

#include <algorithm>
#include <cmath>
#include <set>

namespace fdcc_controllers {

const char* const kAxes[6] = {"trans_x", "trans_y", "trans_z", "rot_x", "rot_y", "rot_z"};

namespace {

const char* const kInertia[6] = {"xx", "yy", "zz", "xy", "xz", "yz"};
const char* const kXyz[3] = {"x", "y", "z"};

/// Top-level names every controller understands.
const std::set<std::string> kKnownKeys = {
    "type", "joints", "robot_base_link", "end_effector_link", "compliance_ref_link", "ft_sensor_ref_link",
    "target_frame_topic", "publish_rate", "ft_sensor_timeout", "stiffness", "damping", "pd_gains", "solver",
    "end_effector", "gravity", "tool", "link_mass", "exact_force_control", "hand_frame_control",
    "nullspace_damping", "internal_rate", "sync_to_measured", "resync_tolerance", "joint_limit_tolerance", "max_period",
    "max_joint_velocity", "max_joint_acceleration", "invert_sensor_wrench", "pd_d_filter_time", "nullspace", "limits",
    "workspace", "twist_timeout", "tcp_offset"};

const char* const kLimits[4] = {"linear_velocity", "angular_velocity", "spring_force", "spring_torque"};
const char* const kMin[3] = {"min_x", "min_y", "min_z"};
const char* const kMax[3] = {"max_x", "max_y", "max_z"};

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

  void flag(const std::string& key, int32_t& out) const {
    XmlRpc::XmlRpcValue v;
    if (!nh_.getParam(key, v)) return;
    if (v.getType() != XmlRpc::XmlRpcValue::TypeBoolean) throw ConfigError(key, "must be true or false");
    out = static_cast<bool>(v) ? 1 : 0;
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

  /// The children of a mapping (none if absent); throws if it is not a mapping.
  std::vector<std::string> children(const std::string& key) const {
    XmlRpc::XmlRpcValue v;
    std::vector<std::string> names;
    if (!nh_.getParam(key, v)) return names;
    if (v.getType() != XmlRpc::XmlRpcValue::TypeStruct) throw ConfigError(key, "must be a mapping");
    for (const auto& child : v) names.push_back(child.first);
    return names;
  }

  /// Fails on a child of key that is not one of allowed (typos are errors).
  void only(const std::string& key, const std::vector<std::string>& allowed) const {
    for (const std::string& child : children(key)) {
      if (std::find(allowed.begin(), allowed.end(), child) == allowed.end()) {
        std::string list;
        for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
        throw ConfigError(key + "/" + child, "unknown (expected one of " + list + ")");
      }
    }
  }

  void array(const std::string& group, const char* const* names, int count, double* out) const {
    only(group, std::vector<std::string>(names, names + count));
    for (int i = 0; i < count; ++i) number(group + "/" + names[i], out[i]);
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

void read_engine_params(const Reader& r, Config& c) {
  fdcc_params& p = c.params;
  r.array("stiffness", kAxes, 6, p.stiffness);
  r.array("damping", kAxes, 6, p.damping);
  r.only("pd_gains", std::vector<std::string>(kAxes, kAxes + 6));
  for (int i = 0; i < 6; ++i) {
    const std::string axis = std::string("pd_gains/") + kAxes[i];
    r.only(axis, {"p", "d"});
    r.number(axis + "/p", p.pd_p[i]);
    r.number(axis + "/d", p.pd_d[i]);
  }
  r.only("solver", {"error_scale", "iterations", "publish_state_feedback", "forward_dynamics"});
  r.only("solver/forward_dynamics", {"link_mass"});
  r.number("solver/error_scale", p.error_scale);
  double iterations = p.solver_iterations;
  if (r.number("solver/iterations", iterations)) {
    if (iterations < 0 || iterations != std::floor(iterations) || iterations > 4294967295.0) {
      throw ConfigError("solver/iterations", "must be a whole number >= 0");
    }
    p.solver_iterations = static_cast<uint32_t>(iterations);
  }
  r.number("solver/forward_dynamics/link_mass", p.link_mass);
  r.number("link_mass", p.link_mass);
  r.only("end_effector", {"mass", "inertia"});
  r.number("end_effector/mass", p.end_effector_mass);
  r.array("end_effector/inertia", kInertia, 6, p.end_effector_inertia);
  r.array("gravity", kXyz, 3, p.gravity);
  r.only("tool", {"mass", "com_x", "com_y", "com_z"});
  r.number("tool/mass", p.tool_mass);
  r.number("tool/com_x", p.tool_com[0]);
  r.number("tool/com_y", p.tool_com[1]);
  r.number("tool/com_z", p.tool_com[2]);
  r.flag("exact_force_control", p.exact_force_control);
  r.flag("hand_frame_control", p.hand_frame_control);
  r.flag("sync_to_measured", p.sync_to_measured);
  r.flag("invert_sensor_wrench", p.invert_sensor_wrench);
  r.number("nullspace_damping", p.nullspace_damping);
  r.number("internal_rate", p.internal_rate);
  r.number("pd_d_filter_time", p.pd_d_filter_time);
  r.number("max_period", p.max_period);
  r.number_or_inf("resync_tolerance", p.resync_tolerance);
  r.number("joint_limit_tolerance", p.joint_limit_tolerance);
  r.number_or_inf("max_joint_velocity", p.max_joint_velocity);
  r.number_or_inf("max_joint_acceleration", p.max_joint_acceleration);
  // The posture spring (its rest posture is read by read_posture).
  r.only("nullspace", {"stiffness", "posture"});
  r.number("nullspace/stiffness", p.nullspace_stiffness);
  // Cartesian limits: 0 or .inf is no limit.
  r.only("limits", std::vector<std::string>(kLimits, kLimits + 4));
  r.number_or_inf("limits/linear_velocity", p.max_cartesian_velocity[0]);
  r.number_or_inf("limits/angular_velocity", p.max_cartesian_velocity[1]);
  r.number_or_inf("limits/spring_force", p.max_spring_wrench[0]);
  r.number_or_inf("limits/spring_torque", p.max_spring_wrench[1]);
  std::vector<std::string> box = {"enabled"};
  box.insert(box.end(), kMin, kMin + 3);
  box.insert(box.end(), kMax, kMax + 3);
  r.only("workspace", box);
  r.flag("workspace/enabled", p.workspace_enabled);
  for (int i = 0; i < 3; ++i) {
    r.number(std::string("workspace/") + kMin[i], p.workspace_min[i]);
    r.number(std::string("workspace/") + kMax[i], p.workspace_max[i]);
  }
}

/// tcp_offset/{x,y,z,qx,qy,qz,qw}: the tool point in end_effector_link.
void read_tcp_offset(const Reader& r, Config& c) {
  r.only("tcp_offset", {"x", "y", "z", "qx", "qy", "qz", "qw"});
  if (r.children("tcp_offset").empty()) return;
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

void warn_about_unknown_keys(const ros::NodeHandle& nh, const std::vector<std::string>& extra) {
  std::vector<std::string> names;
  if (!nh.getParamNames(names)) return;
  const std::string prefix = nh.getNamespace() + "/";
  std::set<std::string> reported;
  for (const std::string& name : names) {
    if (name.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string key = name.substr(prefix.size(), name.find('/', prefix.size()) - prefix.size());
    if (kKnownKeys.count(key) || std::find(extra.begin(), extra.end(), key) != extra.end()) continue;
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
  if (mode != Mode::kMotion) r.text("ft_sensor_ref_link", c.ft_sensor_ref_link);
  read_joints(r, c);
  r.text("target_frame_topic", c.target_frame_topic);
  if (r.number("publish_rate", c.publish_rate) && !(c.publish_rate > 0.0 && c.publish_rate <= 10000.0)) {
    throw ConfigError("publish_rate", "must be in (0, 10000] Hz");
  }
  if (r.number("ft_sensor_timeout", c.ft_sensor_timeout) && !(c.ft_sensor_timeout > 0.0)) {
    throw ConfigError("ft_sensor_timeout", "must be > 0 s");
  }
  read_engine_params(r, c);
  r.number("twist_timeout", c.params.twist_timeout);
  read_tcp_offset(r, c);
  if (c.has_tcp_offset && c.compliance_ref_link != c.end_effector_link) {
    throw ConfigError("tcp_offset", "is the tool point in end_effector_link; it cannot be combined with a compliance_ref_link ('" +
                                        c.compliance_ref_link + "') other than end_effector_link ('" +
                                        c.end_effector_link + "')");
  }
  read_posture(r, c);
  if (mode == Mode::kForce) {
    // The force controller has no spring (FZI's ForceController has no stiffness).
    for (double& s : c.params.stiffness) s = 0.0;
  }
  if (fdcc_params_validate(&c.params) != FDCC_OK) {
    const std::string message = fdcc_last_error();
    const std::string name = ros_parameter_of(message);
    throw ConfigError(name.empty() ? "?" : name, message);
  }
  warn_about_unknown_keys(nh, extra_keys);
  return c;
}

std::string ros_parameter_of(const std::string& engine_message) {
  const auto open = engine_message.find('`');
  if (open == std::string::npos) return "";
  const auto close = engine_message.find('`', open + 1);
  if (close == std::string::npos) return "";
  std::string field = engine_message.substr(open + 1, close - open - 1);
  int index = -1;
  const auto bracket = field.find('[');
  if (bracket != std::string::npos) {
    index = std::atoi(field.c_str() + bracket + 1);
    field.resize(bracket);
  }
  auto pick = [&](const char* group, const char* const* names, int count, const char* suffix = "") {
    std::string out = group;
    if (index >= 0 && index < count) out += std::string("/") + names[index] + suffix;
    return out;
  };
  if (field == "stiffness" || field == "damping") return pick(field.c_str(), kAxes, 6);
  if (field == "pd_p") return pick("pd_gains", kAxes, 6, "/p");
  if (field == "pd_d") return pick("pd_gains", kAxes, 6, "/d");
  if (field == "end_effector_inertia") return pick("end_effector/inertia", kInertia, 6);
  if (field == "end_effector_mass") return "end_effector/mass";
  if (field == "solver_iterations") return "solver/iterations";
  if (field == "error_scale") return "solver/error_scale";
  if (field == "tool_mass") return "tool/mass";
  if (field == "tool_com") return index >= 0 && index < 3 ? std::string("tool/com_") + kXyz[index] : "tool";
  if (field == "gravity") return pick("gravity", kXyz, 3);
  if (field == "nullspace_stiffness") return "nullspace/stiffness";
  if (field == "max_cartesian_velocity") return index == 1 ? "limits/angular_velocity" : "limits/linear_velocity";
  if (field == "max_spring_wrench") return index == 1 ? "limits/spring_torque" : "limits/spring_force";
  if (field == "workspace_min") return pick("workspace", kMin, 3);
  if (field == "workspace_max") return pick("workspace", kMax, 3);
  if (field == "workspace_enabled") return "workspace/enabled";
  if (field == "tcp_offset") return "tcp_offset";
  return field;
}

}  // namespace fdcc_controllers
