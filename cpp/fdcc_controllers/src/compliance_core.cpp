// compliance_core.cpp: ComplianceCore's configuration and engine: the ROS
// parameters read, the sensor's frame resolved, the chain, the controller,
// its frames and live parameters built, the ROS interfaces started
// (compliance_io.cpp: the topics and services).
#include "fdcc_controllers/compliance_core.h"

#include <ros/console.h>

#include <algorithm>
#include <cmath>
#include <set>

namespace fdcc_controllers {

namespace {

using fdcc_bridge::Rigid;

/// Which of the two link parameters an engine message about links refers to.
/// The parameter of the link the last fdcc failure named
/// (fdcc_last_error_link): first_key if it is first, else second_key.
std::string which_link(const std::string& first_key, const std::string& first, const std::string& second_key) {
  const char* link = fdcc_last_error_link();
  return link && first == link ? first_key : second_key;
}

/// Whether the URDF has a link of that name, on the chain or not: the
/// engine's parser, asked for the chain from that link to itself, knows.
bool urdf_has_link(const Config& c, const std::string& link) {
  try {
    fdcc::Model::from_urdf(c.robot_description, link, link);
  } catch (const fdcc::Error& e) {
    if (e.status() == FDCC_ERR_UNKNOWN_LINK) return false;
    if (e.status() == FDCC_ERR_CHAIN) return true;
    throw ConfigError("robot_description", e.what());
  }
  return true;
}

}  // namespace

/// A joint commanded this close to a position limit (rad or m) is a WARN on
/// /diagnostics.
constexpr double kNearLimit = 0.05;

ComplianceCore::~ComplianceCore() {
  // Stop every callback before the members they use go away (a running
  // tool identification first: it ends at its next step).
  cancel_identification_ = true;
  tool_service_.reset();
#if FDCC_TRAJECTORY_ACTION
  trajectory_.reset();
#endif
  publish_timer_.stop();
  subscribers_.clear();
  sensor_sub_.shutdown();
  taring_.shutdown();
  reconfigure_.clear();
  diagnostics_.reset();
}

void ComplianceCore::init(ros::NodeHandle& nh, uint32_t adapter, Mode mode, const SensorLookup& lookup) {
  ns_ = nh.getNamespace();
  config_ = read_config(nh, adapter, mode);
  resolve_sensor_frame(lookup);
  build_engine();
  // A hardware handle's reading is one per cycle: nothing to average.
  core_.sensor().configure(config_.ft_sensor_timeout, config_.ft_sensor_averaging && !sensor_from_hardware_,
                           config_.ft_sensor_freeze_timeout);
  report_.configure(sensor_from_hardware_ ? "good reading from sensor handle '" + config_.ft_sensor_handle + "'"
                                          : std::string("ft_sensor_wrench"),
                    config_.ft_sensor_handle, config_.ft_sensor_timeout, config_.ft_sensor_freeze_timeout);
  start_ros(nh);
}

void ComplianceCore::resolve_sensor_frame(const SensorLookup& lookup) {
  Config& c = config_;
  sensor_from_hardware_ = false;
  if (c.ft_sensor_handle.empty()) return;
  if (!lookup) {
    throw ConfigError("ft_sensor_handle", "only the ros_control controllers read a sensor handle; the nodelet reads "
                                          "the ft_sensor_wrench topic");
  }
  std::string frame = lookup(c.ft_sensor_handle);
  sensor_from_hardware_ = true;
  const std::string handle = "sensor handle '" + c.ft_sensor_handle + "'";
  if (!frame.empty() && frame[0] == '/') frame.erase(0, 1);  // a tf name's leading slash
  if (frame.empty()) {
    ROS_WARN("%s: the %s names no frame: its readings are taken to be in ft_sensor_ref_link '%s'", ns_.c_str(),
             handle.c_str(), c.ft_sensor_ref_link.c_str());
    return;
  }
  if (frame == c.ft_sensor_ref_link) return;
  const bool in_urdf = urdf_has_link(c, frame);
  if (c.ft_sensor_ref_link_given) {
    // A frame the URDF does not know (a driver's own, such as the UR
    // driver's tool0_controller) is taken as the link the user names; a
    // URDF link other than that is a contradiction.
    if (in_urdf) {
      throw ConfigError("ft_sensor_ref_link", "is '" + c.ft_sensor_ref_link + "' but the " + handle +
                                                  " reads in the link '" + frame +
                                                  "'; leave ft_sensor_ref_link out or set it to '" + frame + "'");
    }
    ROS_INFO("%s: the %s reads in '%s', which robot_description does not have: taken as ft_sensor_ref_link '%s'",
             ns_.c_str(), handle.c_str(), frame.c_str(), c.ft_sensor_ref_link.c_str());
    return;
  }
  if (!in_urdf) {
    throw ConfigError("ft_sensor_handle", "the " + handle + " reads in '" + frame +
                                              "', which is not a link of robot_description; set ft_sensor_ref_link "
                                              "to the link that frame coincides with");
  }
  c.ft_sensor_ref_link = frame;
}

void ComplianceCore::build_engine() {
  const Config& c = config_;
  // The engine's chain must hold all three links. The sensor (and the
  // compliance frame) often hang below the end effector on fixed joints
  // (FZI allows that): the engine extends the chain to them as long as
  // that adds no moving joint.
  try {
    model_ = std::make_unique<fdcc::Model>(fdcc::Model::from_urdf(
        c.robot_description, c.robot_base_link, c.end_effector_link,
        {c.end_effector_link, c.compliance_ref_link, c.ft_sensor_ref_link}));
  } catch (const fdcc::Error& e) {
    switch (e.status()) {
      case FDCC_ERR_UNKNOWN_LINK:
        throw ConfigError(which_link("end_effector_link", c.end_effector_link, "robot_base_link"),
                          e.what());
      case FDCC_ERR_CHAIN:
        throw ConfigError("end_effector_link", e.what());
      default:
        throw ConfigError("robot_description", e.what());
    }
  }
  const std::vector<std::string> chain = model_->joint_names();
  std::string chain_list;
  for (const std::string& j : chain) chain_list += (chain_list.empty() ? "" : ", ") + j;
  const std::string chain_text = "the chain from '" + c.robot_base_link + "' to '" + c.end_effector_link +
                                 "' has the joints [" + chain_list + "]";
  fdcc_bridge::JointOrder order;
  try {
    order = fdcc_bridge::JointOrder(c.joints, chain);
  } catch (const fdcc_bridge::JointOrderError& e) {
    throw ConfigError("joints", std::string(e.what()) + ": " + chain_text);
  }
  try {
    ctrl_ = std::make_unique<fdcc::Controller>(*model_, c.compliance_ref_link, c.ft_sensor_ref_link, c.params);
  } catch (const fdcc::Error& e) {
    if (e.status() == FDCC_ERR_INVALID_PARAM) throw ConfigError(last_error_parameter(), e.what());
    // The sensor's link from a handle's frame_id: that parameter's fault.
    const std::string sensor_key =
        sensor_from_hardware_ && !c.ft_sensor_ref_link_given ? "ft_sensor_handle" : "ft_sensor_ref_link";
    throw ConfigError(which_link("compliance_ref_link", c.compliance_ref_link, sensor_key), e.what());
  }
  for (const auto& [path, value] : c.controller_params) {
    if (ctrl_->set_param(path.c_str(), value) != FDCC_OK) throw ConfigError(path, fdcc_last_error());
  }
  // The target_frame is the end effector's; the engine's target is the
  // compliance frame's. Both are on the chain; require them rigidly joined
  // (on one body: the engine knows) so that one constant transform
  // converts between them.
  const std::size_t n = chain.size();
  if (!model_->rigidly_attached(c.end_effector_link, c.compliance_ref_link)) {
    throw ConfigError("compliance_ref_link", "'" + c.compliance_ref_link + "' moves relative to end_effector_link '" +
                                                 c.end_effector_link + "'; it must be rigidly attached to it");
  }
  const std::vector<double> q(n, 0.0);
  const Rigid ee_to_compliance = Rigid::of(model_->link_pose(c.end_effector_link, q)).inverse() *
                                 Rigid::of(model_->link_pose(c.compliance_ref_link, q));
  frames_ = fdcc_bridge::Frames(ee_to_compliance, c.has_tcp_offset ? Rigid::of(c.params.tcp_offset) : Rigid{});
  if (!c.posture.empty()) {
    // nullspace/posture is in the order of joints; the engine's is the chain's.
    std::vector<double> rest(n, 0.0);
    order.to_chain(c.posture.data(), rest.data());
    if (ctrl_->set_posture(rest.data()) != FDCC_OK) throw ConfigError("nullspace/posture", fdcc_last_error());
  }
  if (n > kMaxPostureJoints) {
    ROS_WARN("%s: %zu joints: the posture topic takes at most %zu", ns_.c_str(), n, kMaxPostureJoints);
  }
  core_.bind(ctrl_.get(), std::move(order), c.mode != Mode::kMotion);
  core_.watch_limits(*model_, kNearLimit);
  live_.start(c.params);
}

void ComplianceCore::start_ros(ros::NodeHandle& nh) {
  const Mode mode = config_.mode;
  tf_buffer_ = std::make_unique<tf2_ros::Buffer>();
  tf_listener_ = std::make_unique<tf2_ros::TransformListener>(*tf_buffer_, nh);
  if (mode != Mode::kForce) {
    subscribers_.push_back(nh.subscribe(config_.target_frame_topic, 3, &ComplianceCore::on_target_frame, this));
    subscribers_.push_back(nh.subscribe("target_twist", 3, &ComplianceCore::on_target_twist, this));
  }
  if (mode != Mode::kMotion) {
    subscribers_.push_back(nh.subscribe("target_wrench", 3, &ComplianceCore::on_target_wrench, this));
    // Deep enough for a 7 kHz sensor and a 125 Hz cycle: every message of a
    // cycle goes into its mean (ft_sensor_averaging).
    if (!sensor_from_hardware_) {
      sensor_sub_ = nh.subscribe("ft_sensor_wrench", 64, &ComplianceCore::on_sensor_wrench, this);
    }
    taring_ = nh.advertiseService("signal_taring", &ComplianceCore::on_taring, this);
  }
  subscribers_.push_back(nh.subscribe("posture", 3, &ComplianceCore::on_posture, this));
  pose_pub_ = nh.advertise<geometry_msgs::PoseStamped>("current_pose", 3);
  twist_pub_ = nh.advertise<geometry_msgs::TwistStamped>("current_twist", 3);
  wrench_pub_ = nh.advertise<geometry_msgs::WrenchStamped>("net_wrench", 3);
  if (mode != Mode::kMotion) measured_pub_ = nh.advertise<geometry_msgs::WrenchStamped>("measured_wrench", 3);
  stabilizer_pub_ = nh.advertise<std_msgs::Float64MultiArray>("stabilizer", 3);
  add_reconfigure(nh);
  diagnostics_ = std::make_unique<diagnostic_updater::Updater>();
  diagnostics_->setHardwareID(ns_);
  diagnostics_->add(ns_, [this](diagnostic_updater::DiagnosticStatusWrapper& status) {
    using Level = fdcc_bridge::Diagnosis::Level;
    const Level l = diagnosis_.level;
    status.summary(l == Level::kError  ? diagnostic_msgs::DiagnosticStatus::ERROR
                   : l == Level::kWarn ? diagnostic_msgs::DiagnosticStatus::WARN
                                       : diagnostic_msgs::DiagnosticStatus::OK,
                   diagnosis_.summary);
    for (const auto& [key, value] : diagnosis_.values) status.add(key, value);
  });
  publish_timer_ = nh.createTimer(ros::Duration(1.0 / config_.publish_rate), &ComplianceCore::on_publish_timer, this);
  // Last: they use what is bound above, from threads of their own.
  if (mode == Mode::kCompliance) {
    tool_service_ = std::make_unique<ToolService>(nh, [this](std::string& message) { return identify_tool(message); });
  }
#if FDCC_TRAJECTORY_ACTION
  if (mode != Mode::kForce) {
    core_.trajectory().set_hold_back_distance(config_.trajectory_hold_back);
    trajectory_ = std::make_unique<TrajectoryAction>(
        nh, TrajectoryAction::Context{ns_, &core_, model_.get(), frames_, config_.joints, config_.trajectory_goal_time,
                                      [this] {
                                        return busy_identifying() ? std::string("identify_tool is running")
                                                                  : std::string();
                                      }});
  }
#endif
}

void ComplianceCore::add_reconfigure(ros::NodeHandle& nh) {
  // One server per group of the table's live rows ("" the namespace
  // itself), with the table's ranges and docs; a force controller's
  // stiffness is the engine's (zero) and not served.
  std::set<std::string> fixed;
  if (config_.mode == Mode::kForce) fixed = fdcc_bridge::LiveParams::set_by_force_control();
  auto apply = [this](std::string& why) { return live_.apply(core_, why); };
  for (const std::string& group : fdcc_bridge::LiveParams::live_groups()) {
    std::vector<ReconfigureGroup::Entry> entries;
    for (const fdcc_bridge::LiveParams::Entry& e : live_.bind_group(group, *ctrl_, fixed)) {
      entries.push_back({e.name, e.description, e.min_value, e.max_value, e.value, e.kind});
    }
    if (entries.empty()) continue;
    const ros::NodeHandle at = group.empty() ? nh : ros::NodeHandle(nh, group);
    reconfigure_.push_back(std::make_unique<ReconfigureGroup>(at, entries, live_mutex_, apply));
  }
  if (live_.skipped() > 0) {
    ROS_WARN("%s: %zu parameters without an fdcc_params field are not in rqt_reconfigure (at most %zu are)",
             ns_.c_str(), live_.skipped(), kMaxExtraParams);
  }
}

fdcc_status ComplianceCore::start(const double* q) noexcept { return core_.start(q); }

fdcc_status ComplianceCore::update(const ros::Time& now, const double* q, double period_s, double* q_cmd,
                                   double* qd_cmd) noexcept {
  return core_.update(now.toSec(), q, period_s, q_cmd, qd_cmd);
}

void ComplianceCore::read_sensor(const ros::Time& now, const double* force, const double* torque) noexcept {
  core_.sensor().read_hardware(now.toSec(), force, torque);
}

void ComplianceCore::hold(double* q_cmd, double* qd_cmd) noexcept { core_.hold(q_cmd, qd_cmd); }

}  // namespace fdcc_controllers
