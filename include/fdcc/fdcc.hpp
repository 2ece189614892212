// fdcc.hpp: header-only C++17 wrapper over the C ABI in fdcc.h.
//
// Handles are owned by std::unique_ptr with the C free functions as
// deleters. Calls outside the real-time path (loading a model, creating a
// controller, the model's dynamics queries) throw fdcc::Error; the
// real-time calls (update, the setters, tare, reset, state) are noexcept and
// return the fdcc_status, so a control loop can hold its last command on
// any non-OK status without exceptions.
//
// The constructors check that the loaded library's ABI version equals the
// header's (FDCC_ABI_VERSION) and throw if it does not.
#ifndef FDCC_HPP
#define FDCC_HPP

#include <fdcc/fdcc.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace fdcc {

/// A failed call: its status and the library's message.
class Error : public std::runtime_error {
 public:
  Error(fdcc_status status, const std::string& message)
      : std::runtime_error(message), status_(status) {}
  /// The fdcc_status of the failed call.
  fdcc_status status() const noexcept { return status_; }

 private:
  fdcc_status status_;
};

namespace detail {

inline void check(fdcc_status status) {
  if (status != FDCC_OK) throw Error(status, fdcc_last_error());
}

inline void check_abi() {
  if (fdcc_abi_version() != FDCC_ABI_VERSION) {
    throw Error(FDCC_ERR_INDEX,
                "libfdcc ABI version " + std::to_string(fdcc_abi_version()) +
                    " does not match the header's " + std::to_string(FDCC_ABI_VERSION));
  }
}

struct ModelDeleter {
  void operator()(fdcc_model* m) const noexcept { fdcc_model_free(m); }
};
struct ControllerDeleter {
  void operator()(fdcc_controller* c) const noexcept { fdcc_controller_free(c); }
};

}  // namespace detail

/// The controller parameters (plain C struct, engine names and units).
using Params = fdcc_params;

/// The paper's parameters (see fdcc_params_default).
inline Params default_params() noexcept { return fdcc_params_default(); }

/// FDCC_OK if params are valid, else FDCC_ERR_INVALID_PARAM (the message,
/// fdcc_last_error(), names the field). Real-time safe.
inline fdcc_status validate(const Params& params) noexcept { return fdcc_params_validate(&params); }

/// The crate version of the loaded library, e.g. "0.1.0".
inline std::string version() { return fdcc_version(); }

/// One row of the parameter table (fdcc_param_info_at, fdcc_param_kind_at,
/// fdcc_param_alias_at): a parameter by its YAML/ROS path.
struct ParamRow {
  std::string path;                  ///< e.g. "stiffness/trans_x"
  std::string unit;                  ///< "N/m", "s"; "" for flags and factors
  std::string doc;                   ///< one line
  double min_value = 0.0;            ///< closed range of the valid values
  double max_value = 0.0;
  double default_value = 0.0;
  bool live = false;                 ///< may change while the controller runs
  int32_t kind = FDCC_PARAM_NUMBER;  ///< FDCC_PARAM_NUMBER, _FLAG or _COUNT
  std::vector<std::string> aliases;  ///< older paths of the same parameter
  const char* c_path = nullptr;      ///< path, static in the library (for real-time calls)
};

/// The whole parameter table, in its order. Not real-time safe (allocates).
inline std::vector<ParamRow> param_table() {
  std::vector<ParamRow> rows;
  for (size_t i = 0; i < fdcc_param_count(); ++i) {
    fdcc_param_info info{};
    detail::check(fdcc_param_info_at(i, &info));
    ParamRow row;
    row.path = info.path;
    row.c_path = info.path;
    row.unit = info.unit;
    row.doc = info.doc;
    row.min_value = info.min_value;
    row.max_value = info.max_value;
    row.default_value = info.default_value;
    row.live = info.live != 0;
    detail::check(fdcc_param_kind_at(i, &row.kind));
    for (size_t k = 0; const char* alias = fdcc_param_alias_at(i, k); ++k) row.aliases.emplace_back(alias);
    rows.push_back(std::move(row));
  }
  return rows;
}

/// One key a framework adapter reads itself (fdcc_adapter_key_at,
/// fdcc_adapter_key_choice_at): links, joints, topics, the sensor's timing.
struct AdapterKey {
  std::string path;                       ///< e.g. "publish_rate"
  std::string unit;                       ///< of a number or a list's numbers
  std::string doc;                        ///< one line
  int32_t kind = FDCC_PARAM_NUMBER;       ///< FDCC_PARAM_NUMBER, _FLAG, _TEXT, _LIST or _CHOICE
  int32_t item_kind = FDCC_PARAM_NUMBER;  ///< a list's elements (NUMBER or TEXT)
  uint32_t scope = 0;                     ///< FDCC_SCOPE_* bits
  bool required = false;
  double min_value = 0.0;  ///< closed range of a number
  double max_value = 0.0;
  bool min_excluded = false;     ///< min_value itself is not allowed
  double default_value = 0.0;    ///< a number's or flag's; NaN when none
  bool has_default_text = false;
  std::string default_text;      ///< a text's or choice's
  std::vector<std::string> choices;

  /// Whether `adapter` (FDCC_SCOPE_CONTROLLER or _NODELET) reads it in
  /// `mode` (FDCC_SCOPE_MOTION, _COMPLIANCE or _FORCE).
  bool applies(uint32_t adapter, uint32_t mode) const noexcept {
    return (scope & adapter) != 0 && (scope & mode) != 0;
  }
};

/// Every adapter key, in the schema's order. Not real-time safe.
inline std::vector<AdapterKey> adapter_keys() {
  std::vector<AdapterKey> keys;
  for (size_t i = 0; i < fdcc_adapter_key_count(); ++i) {
    fdcc_adapter_key info{};
    detail::check(fdcc_adapter_key_at(i, &info));
    AdapterKey key;
    key.path = info.path;
    key.unit = info.unit;
    key.doc = info.doc;
    key.kind = info.kind;
    key.item_kind = info.item_kind;
    key.scope = info.scope;
    key.required = info.required != 0;
    key.min_value = info.min_value;
    key.max_value = info.max_value;
    key.min_excluded = info.min_excluded != 0;
    key.default_value = info.default_value;
    key.has_default_text = info.default_text != nullptr;
    if (info.default_text) key.default_text = info.default_text;
    for (size_t k = 0; const char* word = fdcc_adapter_key_choice_at(i, k); ++k) key.choices.emplace_back(word);
    keys.push_back(std::move(key));
  }
  return keys;
}

/// One reading at rest for identify_tool: the sensor frame's orientation
/// in the base (x, y, z, w) and its wrench there (untared).
struct ToolSample {
  std::array<double, 4> orientation;
  std::array<double, 6> wrench;
};

/// The tool's mass and centre of mass and the sensor's offsets fitted to
/// readings at rest (fdcc_identify_tool; throws fdcc::Error, FDCC_ERR_POSES
/// for too few or too alike orientations). Not real-time safe.
inline fdcc_tool_estimate identify_tool(const std::vector<ToolSample>& samples,
                                        const std::array<double, 3>& gravity = {0.0, 0.0, -9.81}) {
  std::vector<double> q, w;
  for (const ToolSample& s : samples) {
    q.insert(q.end(), s.orientation.begin(), s.orientation.end());
    w.insert(w.end(), s.wrench.begin(), s.wrench.end());
  }
  fdcc_tool_estimate e{};
  detail::check(fdcc_identify_tool(q.data(), w.data(), samples.size(), gravity.data(), &e));
  return e;
}

/// A kinematic chain from URDF with the rigid-body algorithms. Immutable;
/// its const methods may be called from several threads.
class Model {
 public:
  /// The chain from base_link down to tip_link of the URDF text urdf_xml.
  static Model from_urdf(const std::string& urdf_xml, const std::string& base_link,
                         const std::string& tip_link) {
    detail::check_abi();
    fdcc_model* raw = nullptr;
    detail::check(fdcc_model_from_urdf(urdf_xml.c_str(), base_link.c_str(), tip_link.c_str(), &raw));
    return Model(raw);
  }

  /// The chain from base_link down to tip_link, extended below the tip
  /// along fixed joints to one of links that hangs there (a sensor or a
  /// tool frame below the flange); see fdcc_model_from_urdf_with_links.
  static Model from_urdf(const std::string& urdf_xml, const std::string& base_link, const std::string& tip_link,
                         const std::vector<std::string>& links) {
    detail::check_abi();
    std::vector<const char*> names;
    for (const std::string& l : links) names.push_back(l.c_str());
    fdcc_model* raw = nullptr;
    detail::check(fdcc_model_from_urdf_with_links(urdf_xml.c_str(), base_link.c_str(), tip_link.c_str(),
                                                  names.data(), names.size(), &raw));
    return Model(raw);
  }

  /// Whether two chain links ride on one body (a constant transform between
  /// them at every posture). Throws if one is not on the chain.
  bool rigidly_attached(const std::string& link_a, const std::string& link_b) const {
    int32_t attached = 0;
    detail::check(fdcc_model_rigidly_attached(get(), link_a.c_str(), link_b.c_str(), &attached));
    return attached != 0;
  }

  /// Number of moving joints.
  std::size_t dof() const {
    std::size_t n = 0;
    detail::check(fdcc_model_dof(get(), &n));
    return n;
  }

  /// Joint names in chain order from the base.
  std::vector<std::string> joint_names() const {
    std::vector<std::string> names;
    for (std::size_t i = 0; i < dof(); ++i) {
      const char* name = nullptr;
      detail::check(fdcc_model_joint_name(get(), i, &name));
      names.emplace_back(name);
    }
    return names;
  }

  /// Pose of the tip in the base frame.
  fdcc_pose forward_kinematics(const std::vector<double>& q) const {
    fdcc_pose pose{};
    detail::check(fdcc_model_forward_kinematics(get(), q.data(), q.size(), &pose));
    return pose;
  }

  /// Pose of any chain link in the base frame.
  fdcc_pose link_pose(const std::string& link, const std::vector<double>& q) const {
    fdcc_pose pose{};
    detail::check(fdcc_model_link_pose(get(), link.c_str(), q.data(), q.size(), &pose));
    return pose;
  }

  /// Tip Jacobian, 6 x n column-major, rows [v; w], base frame.
  std::vector<double> jacobian(const std::vector<double>& q) const {
    std::vector<double> j(6 * q.size());
    detail::check(fdcc_model_jacobian(get(), q.data(), q.size(), j.data()));
    return j;
  }

  /// Joint-space inertia H(q), n x n column-major.
  std::vector<double> mass_matrix(const std::vector<double>& q) const {
    std::vector<double> h(q.size() * q.size());
    detail::check(fdcc_model_mass_matrix(get(), q.data(), q.size(), h.data()));
    return h;
  }

  /// Joint torques for accelerations qdd at (q, qd) under gravity.
  std::vector<double> inverse_dynamics(const std::vector<double>& q, const std::vector<double>& qd,
                                       const std::vector<double>& qdd,
                                       const std::array<double, 3>& gravity) const {
    require_same(q, qd);
    require_same(q, qdd);
    std::vector<double> tau(q.size());
    detail::check(fdcc_model_inverse_dynamics(get(), q.data(), qd.data(), qdd.data(), gravity.data(),
                                              q.size(), tau.data()));
    return tau;
  }

  /// Joint accelerations under torques tau at (q, qd) and gravity.
  std::vector<double> forward_dynamics(const std::vector<double>& q, const std::vector<double>& qd,
                                       const std::vector<double>& tau,
                                       const std::array<double, 3>& gravity) const {
    require_same(q, qd);
    require_same(q, tau);
    std::vector<double> qdd(q.size());
    detail::check(fdcc_model_forward_dynamics(get(), q.data(), qd.data(), tau.data(), gravity.data(),
                                              q.size(), qdd.data()));
    return qdd;
  }

  /// The limits of joint index as the URDF gives them (inf where none).
  struct JointLimits {
    double lower, upper, velocity, acceleration;
  };
  JointLimits joint_limits(std::size_t index) const {
    JointLimits l{};
    detail::check(fdcc_model_joint_limits(get(), index, &l.lower, &l.upper, &l.velocity, &l.acceleration));
    return l;
  }

  /// FDCC_OK if every joint of q (dof values) is within its position limits
  /// widened by tolerance, else FDCC_ERR_MEASUREMENT (fdcc_last_error()
  /// names the joint, its value and limits). Real-time safe.
  fdcc_status check_positions(const double* q, double tolerance) const noexcept {
    std::size_t n = 0;
    const fdcc_status s = fdcc_model_dof(get(), &n);
    return s != FDCC_OK ? s : fdcc_model_check_positions(get(), q, n, tolerance);
  }

  /// The C handle, owned by this object.
  const fdcc_model* get() const noexcept { return model_.get(); }

 private:
  explicit Model(fdcc_model* raw) : model_(raw) {}

  static void require_same(const std::vector<double>& a, const std::vector<double>& b) {
    if (a.size() != b.size()) throw Error(FDCC_ERR_SIZE, "input vectors differ in length");
  }

  std::unique_ptr<fdcc_model, detail::ModelDeleter> model_;
};

/// An FDCC controller. Construct and configure outside the real-time loop;
/// the real-time methods are noexcept and return the fdcc_status.
class Controller {
 public:
  /// A controller on a copy of model, compliance point at compliance_link,
  /// force-torque sensor at sensor_link.
  Controller(const Model& model, const std::string& compliance_link, const std::string& sensor_link,
             const Params& params = default_params()) {
    detail::check_abi();
    fdcc_controller* raw = nullptr;
    detail::check(
        fdcc_controller_new(model.get(), compliance_link.c_str(), sensor_link.c_str(), &params, &raw));
    ctrl_.reset(raw);
    detail::check(fdcc_controller_dof(ctrl_.get(), &dof_));
  }

  /// Number of joints.
  std::size_t dof() const noexcept { return dof_; }

  /// One control cycle (see fdcc_controller_update). Real-time safe.
  fdcc_status update(const double* q_measured, const fdcc_wrench& sensor_wrench, double period_s,
                     double* q_cmd, double* qd_cmd = nullptr) noexcept {
    return fdcc_controller_update(ctrl_.get(), q_measured, dof_, &sensor_wrench, period_s, q_cmd, qd_cmd);
  }

  /// Restart at rest from q (dof values), holding still. Real-time safe.
  fdcc_status reset(const double* q) noexcept { return fdcc_controller_reset(ctrl_.get(), q, dof_); }

  /// Target pose of the compliance frame (base frame). Real-time safe.
  fdcc_status set_target_pose(const fdcc_pose& pose) noexcept {
    return fdcc_controller_set_target_pose(ctrl_.get(), &pose);
  }

  /// Target wrench. Real-time safe.
  fdcc_status set_target_wrench(const fdcc_wrench& wrench) noexcept {
    return fdcc_controller_set_target_wrench(ctrl_.get(), &wrench);
  }

  /// New parameters without a jump. Real-time safe.
  fdcc_status set_params(const Params& params) noexcept {
    return fdcc_controller_set_params(ctrl_.get(), &params);
  }

  /// One parameter by its path in the parameter table (fdcc_param_info_at),
  /// e.g. "stiffness/trans_x"; flags 0 or 1. Real-time safe.
  fdcc_status set_param(const char* path, double value) noexcept {
    return fdcc_controller_set_param(ctrl_.get(), path, value);
  }

  /// The value of the parameter at path, or NaN (and the status in
  /// fdcc_last_status) if there is none. Real-time safe.
  double param(const char* path) const noexcept {
    double value = 0.0;
    return fdcc_controller_get_param(ctrl_.get(), path, &value) == FDCC_OK ? value : std::nan("");
  }

  /// Rest posture of the null-space spring (dof values). Real-time safe.
  fdcc_status set_posture(const double* q_rest) noexcept {
    return fdcc_controller_set_posture(ctrl_.get(), q_rest, dof_);
  }

  /// Back to the default rest posture (the last reset's). Real-time safe.
  fdcc_status clear_posture() noexcept { return fdcc_controller_set_posture(ctrl_.get(), nullptr, 0); }

  /// Move the target at twist [vx vy vz wx wy wz] (base axes, or the
  /// target's own); a dead-man stops it twist_timeout after the last call.
  /// Real-time safe.
  fdcc_status set_target_twist(const double twist[6], bool in_compliance_frame = false) noexcept {
    return fdcc_controller_set_target_twist(ctrl_.get(), twist, in_compliance_frame ? 1 : 0);
  }

  /// Store the current sensor reading as bias. Real-time safe.
  fdcc_status tare() noexcept { return fdcc_controller_tare(ctrl_.get()); }

  /// The last good command; FDCC_ERR_NO_COMMAND (nothing written) if there
  /// is none yet. Real-time safe.
  fdcc_status command(double* q_cmd, double* qd_cmd = nullptr) const noexcept {
    return fdcc_controller_command(ctrl_.get(), q_cmd, qd_cmd, dof_);
  }

  /// Whether the last accepted update re-synced to the measured joints
  /// (fdcc_controller_resynced).
  bool resynced() const noexcept {
    std::int32_t r = 0;
    return fdcc_controller_resynced(ctrl_.get(), &r) == FDCC_OK && r != 0;
  }

  /// Readings taken but not acting (fdcc_controller_set_sensor_muted).
  fdcc_status set_sensor_muted(bool muted) noexcept {
    return fdcc_controller_set_sensor_muted(ctrl_.get(), muted ? 1 : 0);
  }
  /// The application's word on its sensor (fdcc_controller_set_sensor_valid):
  /// false starts the hold of a lost sensor. Real-time safe.
  fdcc_status set_sensor_valid(bool valid) noexcept {
    return fdcc_controller_set_sensor_valid(ctrl_.get(), valid ? 1 : 0);
  }

  /// Whether it holds because of a lost sensor (fdcc_controller_holding).
  bool holding() const noexcept {
    std::int32_t h = 0;
    return fdcc_controller_holding(ctrl_.get(), &h) == FDCC_OK && h != 0;
  }

  /// The state after the last update (zeroed if the call fails). Real-time safe.
  fdcc_state state() const noexcept {
    fdcc_state s{};
    fdcc_controller_state(ctrl_.get(), &s);
    return s;
  }

  /// What the contact stabilizer does: the damping scale per compliance
  /// axis (1: untouched) and the oscillation index. Real-time safe.
  struct Stabilizer {
    std::array<double, 6> damping_scale{{1, 1, 1, 1, 1, 1}};
    double oscillation_index = 0.0;
  };
  Stabilizer stabilizer() const noexcept {
    Stabilizer s;
    fdcc_controller_stabilizer(ctrl_.get(), s.damping_scale.data(), &s.oscillation_index);
    return s;
  }

  /// The current parameters.
  Params params() const {
    Params p{};
    detail::check(fdcc_controller_get_params(ctrl_.get(), &p));
    return p;
  }

  /// The C handle, owned by this object.
  fdcc_controller* get() const noexcept { return ctrl_.get(); }

 private:
  std::unique_ptr<fdcc_controller, detail::ControllerDeleter> ctrl_;
  std::size_t dof_ = 0;
};

}  // namespace fdcc

#endif  // FDCC_HPP
