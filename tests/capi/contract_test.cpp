// The C ABI contract (docs/architecture.md, Layers; include/fdcc/fdcc.h): NULL pointers, wrong sizes, bad URDFs,
// unknown links, NaN/Inf in every input, bad periods, free(NULL), the
// last-error text, outputs untouched on error, panic poisoning, many
// controllers on many threads, version macros, and the C++ wrapper.
#include <fdcc/fdcc.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();
const double kSentinel = -12345.678;

std::string read(const std::string& name) {
  std::ifstream f(std::string(FDCC_ROBOTS_DIR) + "/" + name);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

const std::string& ur10() {
  static const std::string text = read("ur10.urdf");
  return text;
}

std::string last_error() { return fdcc_last_error(); }

struct Fixture : ::testing::Test {
  void SetUp() override {
    ASSERT_EQ(fdcc_model_from_urdf(ur10().c_str(), "base_link", "tcp", &model), FDCC_OK) << last_error();
    params = fdcc_params_default();
    ASSERT_EQ(fdcc_controller_new(model, "tcp", "sensor_link", &params, &ctrl), FDCC_OK) << last_error();
    ASSERT_EQ(fdcc_controller_reset(ctrl, q, 6), FDCC_OK);
    // Put the controller in motion so a held command is visible.
    fdcc_state s;
    ASSERT_EQ(fdcc_controller_state(ctrl, &s), FDCC_OK);
    fdcc_pose target = s.pose;
    target.position[0] += 0.05;
    ASSERT_EQ(fdcc_controller_set_target_pose(ctrl, &target), FDCC_OK);
    for (int i = 0; i < 10; ++i) ASSERT_EQ(fdcc_controller_update(ctrl, q, 6, &zero, 0.008, q, nullptr), FDCC_OK);
  }
  void TearDown() override {
    fdcc_controller_free(ctrl);
    fdcc_model_free(model);
  }
  std::vector<double> command() const {
    std::vector<double> c(6);
    EXPECT_EQ(fdcc_controller_command(ctrl, c.data(), nullptr, 6), FDCC_OK);
    return c;
  }

  fdcc_model* model = nullptr;
  fdcc_controller* ctrl = nullptr;
  fdcc_params params{};
  double q[6] = {0.3, -1.2, 1.5, -1.9, -1.57, 0.2};
  fdcc_wrench zero{};
};

using Contract = Fixture;

TEST(Version, MacrosMatchTheLibrary) {
  EXPECT_EQ(fdcc_abi_version(), static_cast<uint32_t>(FDCC_ABI_VERSION));
  unsigned major = 0, minor = 0, patch = 0;
  ASSERT_EQ(std::sscanf(fdcc_version(), "%u.%u.%u", &major, &minor, &patch), 3);
  EXPECT_EQ(major, static_cast<unsigned>(FDCC_VERSION_MAJOR));
  EXPECT_EQ(minor, static_cast<unsigned>(FDCC_VERSION_MINOR));
  EXPECT_EQ(patch, static_cast<unsigned>(FDCC_VERSION_PATCH));
  EXPECT_EQ(static_cast<unsigned>(FDCC_VERSION_NUMBER), (major << 16) | (minor << 8) | patch);
}

TEST(Free, NullIsANoOp) {
  fdcc_model_free(nullptr);
  fdcc_controller_free(nullptr);
}

TEST(LastError, StartsAsNoError) {
  std::thread([] { EXPECT_STREQ(fdcc_last_error(), "no error"); EXPECT_EQ(fdcc_last_status(), FDCC_OK); }).join();
}

TEST(Urdf, BadDocumentsAndLinksGetTheirOwnStatus) {
  fdcc_model* m = reinterpret_cast<fdcc_model*>(0x1);  // must stay untouched
  fdcc_model* const before = m;
  EXPECT_EQ(fdcc_model_from_urdf("", "base_link", "tcp", &m), FDCC_ERR_URDF);
  EXPECT_EQ(fdcc_model_from_urdf("<robot name='x'><link name='a'></robot>", "a", "a", &m), FDCC_ERR_URDF);
  EXPECT_EQ(fdcc_model_from_urdf("not xml", "base_link", "tcp", &m), FDCC_ERR_URDF);
  EXPECT_NE(last_error().find("malformed URDF"), std::string::npos) << last_error();
  EXPECT_EQ(fdcc_model_from_urdf(ur10().c_str(), "base_link", "no_such_link", &m), FDCC_ERR_UNKNOWN_LINK);
  EXPECT_EQ(last_error(), "unknown link `no_such_link` (given as the tip link)");
  EXPECT_EQ(fdcc_model_from_urdf(ur10().c_str(), "tcp", "base_link", &m), FDCC_ERR_CHAIN);
  std::string floating = ur10();
  floating.replace(floating.find("type=\"revolute\""), 15, "type=\"floating\"");
  EXPECT_EQ(fdcc_model_from_urdf(floating.c_str(), "base_link", "tcp", &m), FDCC_ERR_UNSUPPORTED_JOINT);
  EXPECT_NE(last_error().find("shoulder_pan_joint"), std::string::npos) << last_error();
  std::string zero_axis = ur10();
  zero_axis.replace(zero_axis.find("<axis xyz=\"0 0 1\"/>"), 19, "<axis xyz=\"0 0 0\"/>");
  EXPECT_EQ(fdcc_model_from_urdf(zero_axis.c_str(), "base_link", "tcp", &m), FDCC_ERR_URDF);
  EXPECT_NE(last_error().find("zero axis"), std::string::npos) << last_error();
  const char bad_utf8[] = {'b', 'a', static_cast<char>(0xff), 0};
  EXPECT_EQ(fdcc_model_from_urdf(ur10().c_str(), bad_utf8, "tcp", &m), FDCC_ERR_UTF8);
  EXPECT_EQ(last_error(), "argument `base_link` is not valid UTF-8");
  EXPECT_EQ(m, before);
}

TEST_F(Contract, EveryPointerNullInTurn) {
  double out[36];
  fdcc_pose pose{};
  size_t n = 0;
  const char* name = nullptr;
  const double g[3] = {0, 0, -9.81};
  fdcc_model* m = nullptr;
  fdcc_controller* c = nullptr;
  fdcc_state st{};
  const std::string x = ur10();
  struct Case {
    const char* arg;
    std::function<fdcc_status()> call;
  };
  const std::vector<Case> cases = {
      {"urdf_xml", [&] { return fdcc_model_from_urdf(nullptr, "base_link", "tcp", &m); }},
      {"base_link", [&] { return fdcc_model_from_urdf(x.c_str(), nullptr, "tcp", &m); }},
      {"tip_link", [&] { return fdcc_model_from_urdf(x.c_str(), "base_link", nullptr, &m); }},
      {"model_out", [&] { return fdcc_model_from_urdf(x.c_str(), "base_link", "tcp", nullptr); }},
      {"model", [&] { return fdcc_model_dof(nullptr, &n); }},
      {"model", [&] { return fdcc_model_joint_limits(nullptr, 0, out, out, out, out); }},
      {"model", [&] { return fdcc_model_check_positions(nullptr, q, 6, 0.1); }},
      {"q", [&] { return fdcc_model_check_positions(model, nullptr, 6, 0.1); }},
      {"dof_out", [&] { return fdcc_model_dof(model, nullptr); }},
      {"model", [&] { return fdcc_model_joint_name(nullptr, 0, &name); }},
      {"name_out", [&] { return fdcc_model_joint_name(model, 0, nullptr); }},
      {"model", [&] { return fdcc_model_forward_kinematics(nullptr, q, 6, &pose); }},
      {"q", [&] { return fdcc_model_forward_kinematics(model, nullptr, 6, &pose); }},
      {"pose_out", [&] { return fdcc_model_forward_kinematics(model, q, 6, nullptr); }},
      {"link", [&] { return fdcc_model_link_pose(model, nullptr, q, 6, &pose); }},
      {"q", [&] { return fdcc_model_jacobian(model, nullptr, 6, out); }},
      {"out6n", [&] { return fdcc_model_jacobian(model, q, 6, nullptr); }},
      {"out_nn", [&] { return fdcc_model_mass_matrix(model, q, 6, nullptr); }},
      {"qd", [&] { return fdcc_model_inverse_dynamics(model, q, nullptr, q, g, 6, out); }},
      {"qdd", [&] { return fdcc_model_inverse_dynamics(model, q, q, nullptr, g, 6, out); }},
      {"gravity3", [&] { return fdcc_model_inverse_dynamics(model, q, q, q, nullptr, 6, out); }},
      {"tau_out", [&] { return fdcc_model_inverse_dynamics(model, q, q, q, g, 6, nullptr); }},
      {"tau", [&] { return fdcc_model_forward_dynamics(model, q, q, nullptr, g, 6, out); }},
      {"qdd_out", [&] { return fdcc_model_forward_dynamics(model, q, q, q, g, 6, nullptr); }},
      {"params", [&] { return fdcc_model_virtual_forward_dynamics(model, "tcp", nullptr, q, q, q, &zero, 6, out); }},
      {"wrench", [&] { return fdcc_model_virtual_forward_dynamics(model, "tcp", &params, q, q, q, nullptr, 6, out); }},
      {"model", [&] { return fdcc_controller_new(nullptr, "tcp", "sensor_link", &params, &c); }},
      {"compliance_link", [&] { return fdcc_controller_new(model, nullptr, "sensor_link", &params, &c); }},
      {"sensor_link", [&] { return fdcc_controller_new(model, "tcp", nullptr, &params, &c); }},
      {"params", [&] { return fdcc_controller_new(model, "tcp", "sensor_link", nullptr, &c); }},
      {"ctrl_out", [&] { return fdcc_controller_new(model, "tcp", "sensor_link", &params, nullptr); }},
      {"ctrl", [&] { return fdcc_controller_update(nullptr, q, 6, &zero, 0.008, out, nullptr); }},
      {"q_measured", [&] { return fdcc_controller_update(ctrl, nullptr, 6, &zero, 0.008, out, nullptr); }},
      {"sensor_wrench", [&] { return fdcc_controller_update(ctrl, q, 6, nullptr, 0.008, out, nullptr); }},
      {"q_cmd_out", [&] { return fdcc_controller_update(ctrl, q, 6, &zero, 0.008, nullptr, nullptr); }},
      {"ctrl", [&] { return fdcc_controller_reset(nullptr, q, 6); }},
      {"q", [&] { return fdcc_controller_set_state(ctrl, nullptr, q, 6); }},
      {"qd", [&] { return fdcc_controller_set_state(ctrl, q, nullptr, 6); }},
      {"q", [&] { return fdcc_controller_reset(ctrl, nullptr, 6); }},
      {"params", [&] { return fdcc_controller_set_params(ctrl, nullptr); }},
      {"params_out", [&] { return fdcc_controller_get_params(ctrl, nullptr); }},
      {"pose", [&] { return fdcc_controller_set_target_pose(ctrl, nullptr); }},
      {"wrench", [&] { return fdcc_controller_set_target_wrench(ctrl, nullptr); }},
      {"ctrl", [&] { return fdcc_controller_tare(nullptr); }},
      {"q_cmd_out", [&] { return fdcc_controller_command(ctrl, nullptr, nullptr, 6); }},
      {"state_out", [&] { return fdcc_controller_state(ctrl, nullptr); }},
      {"ctrl", [&] { return fdcc_controller_state(nullptr, &st); }},
      {"dof_out", [&] { return fdcc_controller_dof(ctrl, nullptr); }},
      {"ctrl", [&] { return fdcc_testing_panic_next_update(nullptr); }},
      {"q_rest", [&] { return fdcc_controller_set_posture(ctrl, nullptr, 6); }},
      {"twist", [&] { return fdcc_controller_set_target_twist(ctrl, nullptr, 0); }},
      {"ctrl", [&] { return fdcc_controller_set_target_twist(nullptr, q, 0); }},
      {"ctrl", [&] { return fdcc_controller_set_posture(nullptr, q, 6); }},
  };
  const std::vector<double> before = command();
  for (const auto& c_ : cases) {
    EXPECT_EQ(c_.call(), FDCC_ERR_NULL) << c_.arg;
    EXPECT_EQ(last_error(), std::string("argument `") + c_.arg + "` is NULL");
  }
  EXPECT_EQ(m, nullptr);
  EXPECT_EQ(c, nullptr);
  EXPECT_EQ(command(), before);
}

TEST_F(Contract, WrongSizesAreRejectedAndOutputsUntouched) {
  for (size_t n : {size_t{0}, size_t{5}, size_t{7}, size_t{1000000}}) {
    std::vector<double> big(n > 100 ? 7 : n + 1, 0.0);
    double out[64];
    std::fill(std::begin(out), std::end(out), kSentinel);
    fdcc_pose pose{};
    const double g[3] = {0, 0, -9.81};
    const double* v = big.data();
    EXPECT_EQ(fdcc_model_forward_kinematics(model, v, n, &pose), FDCC_ERR_SIZE);
    EXPECT_EQ(fdcc_model_jacobian(model, v, n, out), FDCC_ERR_SIZE);
    EXPECT_EQ(fdcc_model_mass_matrix(model, v, n, out), FDCC_ERR_SIZE);
    EXPECT_EQ(fdcc_model_inverse_dynamics(model, v, v, v, g, n, out), FDCC_ERR_SIZE);
    EXPECT_EQ(fdcc_model_forward_dynamics(model, v, v, v, g, n, out), FDCC_ERR_SIZE);
    EXPECT_EQ(fdcc_controller_update(ctrl, v, n, &zero, 0.008, out, out), FDCC_ERR_SIZE);
    EXPECT_EQ(fdcc_controller_reset(ctrl, v, n), FDCC_ERR_SIZE);
    EXPECT_EQ(fdcc_controller_set_state(ctrl, v, v, n), FDCC_ERR_SIZE);
    EXPECT_EQ(fdcc_controller_command(ctrl, out, nullptr, n), FDCC_ERR_SIZE);
    EXPECT_NE(last_error().find("expected 6"), std::string::npos) << last_error();
    for (double o : out) EXPECT_EQ(o, kSentinel);
    EXPECT_EQ(pose.position[0], 0.0);
  }
  const char* name = "untouched";
  EXPECT_EQ(fdcc_model_joint_name(model, 6, &name), FDCC_ERR_INDEX);
  EXPECT_STREQ(name, "untouched");
}

TEST_F(Contract, NonFiniteModelInputsAreRejected) {
  const double g[3] = {0, 0, -9.81};
  double out[36];
  for (int which = 0; which < 4; ++which) {
    for (double bad : {kNaN, kInf, -kInf}) {
      double a[6], b[6], c[6], gg[3] = {0, 0, -9.81};
      std::copy(q, q + 6, a);
      std::copy(q, q + 6, b);
      std::copy(q, q + 6, c);
      if (which == 0) a[2] = bad;
      if (which == 1) b[4] = bad;
      if (which == 2) c[0] = bad;
      if (which == 3) gg[1] = bad;
      std::fill(std::begin(out), std::end(out), kSentinel);
      EXPECT_EQ(fdcc_model_inverse_dynamics(model, a, b, c, gg, 6, out), FDCC_ERR_NON_FINITE) << which;
      EXPECT_EQ(fdcc_model_forward_dynamics(model, a, b, c, gg, 6, out), FDCC_ERR_NON_FINITE) << which;
      for (double o : out) EXPECT_EQ(o, kSentinel);
      if (which == 0) {
        fdcc_pose pose{};
        EXPECT_EQ(fdcc_model_forward_kinematics(model, a, 6, &pose), FDCC_ERR_NON_FINITE);
        EXPECT_EQ(fdcc_model_jacobian(model, a, 6, out), FDCC_ERR_NON_FINITE);
        EXPECT_EQ(fdcc_model_mass_matrix(model, a, 6, out), FDCC_ERR_NON_FINITE);
        EXPECT_EQ(last_error(), "q contains NaN or infinity");
      }
    }
  }
  (void)g;
}

TEST_F(Contract, NonFiniteControllerInputsHoldTheCommand) {
  fdcc_state before_state;
  ASSERT_EQ(fdcc_controller_state(ctrl, &before_state), FDCC_OK);
  const std::vector<double> before = command();
  double out[6];
  for (double bad : {kNaN, kInf, -kInf}) {
    for (int i = 0; i < 6; ++i) {
      double qm[6];
      std::copy(q, q + 6, qm);
      qm[i] = bad;
      std::fill(std::begin(out), std::end(out), kSentinel);
      EXPECT_EQ(fdcc_controller_update(ctrl, qm, 6, &zero, 0.008, out, out), FDCC_ERR_NON_FINITE);
      fdcc_wrench w{};
      (i < 3 ? w.force[i] : w.torque[i - 3]) = bad;
      EXPECT_EQ(fdcc_controller_update(ctrl, q, 6, &w, 0.008, out, out), FDCC_ERR_NON_FINITE);
      EXPECT_EQ(fdcc_controller_set_target_wrench(ctrl, &w), FDCC_ERR_NON_FINITE);
      for (double o : out) EXPECT_EQ(o, kSentinel);
    }
    for (int i = 0; i < 7; ++i) {
      fdcc_pose p = before_state.pose;
      (i < 3 ? p.position[i] : p.orientation[i - 3]) = bad;
      EXPECT_EQ(fdcc_controller_set_target_pose(ctrl, &p), FDCC_ERR_NON_FINITE) << i;
    }
    EXPECT_EQ(fdcc_controller_reset(ctrl, std::vector<double>(6, bad).data(), 6), FDCC_ERR_NON_FINITE);
  }
  fdcc_pose not_unit = before_state.pose;
  for (double& o : not_unit.orientation) o *= 1.5;
  EXPECT_EQ(fdcc_controller_set_target_pose(ctrl, &not_unit), FDCC_ERR_NON_FINITE);
  EXPECT_NE(last_error().find("unit quaternion"), std::string::npos);
  fdcc_pose zero_q = before_state.pose;
  for (double& o : zero_q.orientation) o = 0.0;
  EXPECT_EQ(fdcc_controller_set_target_pose(ctrl, &zero_q), FDCC_ERR_NON_FINITE);
  EXPECT_EQ(command(), before);
  fdcc_state after;
  ASSERT_EQ(fdcc_controller_state(ctrl, &after), FDCC_OK);
  EXPECT_EQ(std::memcmp(&after, &before_state, sizeof after), 0);
}

struct Field {
  const char* name;
  double* value;
};

// Every double of an fdcc_params with the name its error message uses.
std::vector<Field> fields_of(fdcc_params& p) {
  std::vector<Field> fields = {{"link_mass", &p.link_mass},
                               {"end_effector_mass", &p.end_effector_mass},
                               {"pd_d_filter_time", &p.pd_d_filter_time},
                               {"nullspace_damping", &p.nullspace_damping},
                               {"internal_rate", &p.internal_rate},
                               {"error_scale", &p.error_scale},
                               {"resync_tolerance", &p.resync_tolerance},
                               {"joint_limit_tolerance", &p.joint_limit_tolerance},
                               {"max_period", &p.max_period},
                               {"max_joint_velocity", &p.max_joint_velocity},
                               {"max_joint_acceleration", &p.max_joint_acceleration},
                               {"tool_mass", &p.tool_mass},
                               {"nullspace_stiffness", &p.nullspace_stiffness},
                               {"twist_timeout", &p.twist_timeout}};
  for (int i = 0; i < 6; ++i) {
    fields.push_back({"end_effector_inertia", &p.end_effector_inertia[i]});
    fields.push_back({"stiffness", &p.stiffness[i]});
    fields.push_back({"damping", &p.damping[i]});
    fields.push_back({"pd_p", &p.pd_p[i]});
    fields.push_back({"pd_d", &p.pd_d[i]});
  }
  for (int i = 0; i < 3; ++i) {
    fields.push_back({"tool_com", &p.tool_com[i]});
    fields.push_back({"gravity", &p.gravity[i]});
    fields.push_back({"workspace_min", &p.workspace_min[i]});
    fields.push_back({"workspace_max", &p.workspace_max[i]});
  }
  for (int i = 0; i < 2; ++i) {
    fields.push_back({"max_cartesian_velocity", &p.max_cartesian_velocity[i]});
    fields.push_back({"max_spring_wrench", &p.max_spring_wrench[i]});
  }
  for (int i = 0; i < 3; ++i) fields.push_back({"tcp_offset", &p.tcp_offset.position[i]});
  for (int i = 0; i < 4; ++i) fields.push_back({"tcp_offset", &p.tcp_offset.orientation[i]});
  return fields;
}

// Field-wise equality (memcmp would compare padding bytes too).
bool same_params(fdcc_params a, fdcc_params b) {
  const auto fa = fields_of(a), fb = fields_of(b);
  for (size_t i = 0; i < fa.size(); ++i)
    if (*fa[i].value != *fb[i].value) return false;
  return a.exact_force_control == b.exact_force_control && a.hand_frame_control == b.hand_frame_control &&
         a.sync_to_measured == b.sync_to_measured && a.invert_sensor_wrench == b.invert_sensor_wrench &&
         a.solver_iterations == b.solver_iterations && a.workspace_enabled == b.workspace_enabled;
}

TEST_F(Contract, EveryParameterIsValidated) {
  // Every double of fdcc_params set to NaN must be rejected with the field named.
  const fdcc_params good = fdcc_params_default();
  fdcc_params p = good;
  const std::vector<Field> fields = fields_of(p);
  ASSERT_EQ(fields.size(), 14u + 30u + 12u + 4u + 7u);
  for (const Field& f : fields) {
    p = good;
    *f.value = kNaN;
    EXPECT_EQ(fdcc_params_validate(&p), FDCC_ERR_INVALID_PARAM) << f.name;
    EXPECT_NE(last_error().find(f.name), std::string::npos) << last_error();
    EXPECT_EQ(fdcc_controller_set_params(ctrl, &p), FDCC_ERR_INVALID_PARAM) << f.name;
    EXPECT_NE(last_error().find(f.name), std::string::npos) << last_error();
    fdcc_controller* c = nullptr;
    EXPECT_EQ(fdcc_controller_new(model, "tcp", "sensor_link", &p, &c), FDCC_ERR_INVALID_PARAM);
    EXPECT_EQ(c, nullptr);
  }
  p = good;
  p.exact_force_control = 2;
  EXPECT_EQ(fdcc_controller_set_params(ctrl, &p), FDCC_ERR_INVALID_PARAM);
  EXPECT_EQ(last_error(), "invalid parameter `exact_force_control`: a flag must be 0 or 1");
  p = good;
  p.link_mass = 0.0;
  EXPECT_EQ(fdcc_controller_set_params(ctrl, &p), FDCC_ERR_INVALID_PARAM);
  fdcc_params now{};
  ASSERT_EQ(fdcc_controller_get_params(ctrl, &now), FDCC_OK);
  EXPECT_TRUE(same_params(now, good)) << "rejected parameters must not be applied";
  EXPECT_EQ(fdcc_params_validate(&good), FDCC_OK);
  EXPECT_EQ(fdcc_params_validate(nullptr), FDCC_ERR_NULL);
  p = good;
  p.stiffness[0] = 800.0;
  p.exact_force_control = 1;
  ASSERT_EQ(fdcc_controller_set_params(ctrl, &p), FDCC_OK);
  ASSERT_EQ(fdcc_controller_get_params(ctrl, &now), FDCC_OK);
  EXPECT_EQ(now.stiffness[0], 800.0);
  EXPECT_EQ(now.exact_force_control, 1);
}

TEST_F(Contract, TheNewParametersRoundTripAndAreChecked) {
  fdcc_params p = fdcc_params_default();
  EXPECT_EQ(p.nullspace_stiffness, 0.0);
  EXPECT_EQ(p.workspace_enabled, 0);
  EXPECT_TRUE(std::isinf(p.max_cartesian_velocity[0]) && std::isinf(p.max_spring_wrench[1]));
  p.nullspace_stiffness = 2.5;
  p.max_cartesian_velocity[0] = 0.25;
  p.max_cartesian_velocity[1] = 0.5;
  p.max_spring_wrench[0] = 40.0;
  p.max_spring_wrench[1] = 4.0;
  p.workspace_enabled = 1;
  for (int i = 0; i < 3; ++i) {
    p.workspace_min[i] = -2.0 - i;
    p.workspace_max[i] = 2.0 + i;
  }
  ASSERT_EQ(fdcc_controller_set_params(ctrl, &p), FDCC_OK) << last_error();
  fdcc_params now{};
  ASSERT_EQ(fdcc_controller_get_params(ctrl, &now), FDCC_OK);
  EXPECT_TRUE(same_params(now, p));
  // Negative limits, an empty box and a flag other than 0 or 1.
  fdcc_params bad = p;
  bad.max_spring_wrench[1] = -1.0;
  EXPECT_EQ(fdcc_controller_set_params(ctrl, &bad), FDCC_ERR_INVALID_PARAM);
  EXPECT_NE(last_error().find("max_spring_wrench[1]"), std::string::npos) << last_error();
  bad = p;
  bad.workspace_max[2] = bad.workspace_min[2];
  EXPECT_EQ(fdcc_controller_set_params(ctrl, &bad), FDCC_ERR_INVALID_PARAM);
  EXPECT_NE(last_error().find("workspace_max[2]"), std::string::npos) << last_error();
  bad = p;
  bad.workspace_enabled = 2;
  EXPECT_EQ(fdcc_controller_set_params(ctrl, &bad), FDCC_ERR_INVALID_PARAM);
  EXPECT_NE(last_error().find("workspace_enabled"), std::string::npos) << last_error();
  ASSERT_EQ(fdcc_controller_get_params(ctrl, &now), FDCC_OK);
  EXPECT_TRUE(same_params(now, p)) << "rejected parameters must not be applied";
}

TEST_F(Contract, ATcpOffsetIsTheCompliancePointAndFixedAfterConstruction) {
  fdcc_params p = fdcc_params_default();
  EXPECT_EQ(p.tcp_offset.orientation[3], 1.0);
  p.tcp_offset.position[2] = 0.1;  // 100 mm along the tcp's z axis
  fdcc_controller* c = nullptr;
  ASSERT_EQ(fdcc_controller_new(model, "tcp", "sensor_link", &p, &c), FDCC_OK) << fdcc_last_error();
  ASSERT_EQ(fdcc_controller_reset(c, q, 6), FDCC_OK);
  fdcc_state s{};
  ASSERT_EQ(fdcc_controller_state(c, &s), FDCC_OK);
  fdcc_pose tcp{};
  ASSERT_EQ(fdcc_model_forward_kinematics(model, q, 6, &tcp), FDCC_OK);
  // tcp + R_tcp (0, 0, 0.1): the third column of the tcp's rotation.
  const double* o = tcp.orientation;
  const double z[3] = {2 * (o[0] * o[2] + o[1] * o[3]), 2 * (o[1] * o[2] - o[0] * o[3]),
                       1 - 2 * (o[0] * o[0] + o[1] * o[1])};
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(s.pose.position[i], tcp.position[i] + 0.1 * z[i], 1e-12) << i;
  // The same offset again (a get/set round trip) is fine; another is not.
  fdcc_params now{};
  ASSERT_EQ(fdcc_controller_get_params(c, &now), FDCC_OK);
  now.stiffness[0] = 700;
  EXPECT_EQ(fdcc_controller_set_params(c, &now), FDCC_OK) << last_error();
  now.tcp_offset.position[2] = 0.2;
  EXPECT_EQ(fdcc_controller_set_params(c, &now), FDCC_ERR_INVALID_PARAM);
  EXPECT_NE(last_error().find("tcp_offset"), std::string::npos) << last_error();
  now.tcp_offset.position[2] = 0.1;
  now.tcp_offset.orientation[3] = 2.0;  // not a unit quaternion
  EXPECT_EQ(fdcc_controller_set_params(c, &now), FDCC_ERR_INVALID_PARAM);
  fdcc_controller_free(c);
}

TEST_F(Contract, TheWorkspaceBoxHoldsThroughTheCAbi) {
  // A box whose +x wall is 20 mm ahead of the tool, a target 100 mm beyond it.
  fdcc_state s{};
  ASSERT_EQ(fdcc_controller_reset(ctrl, q, 6), FDCC_OK);
  ASSERT_EQ(fdcc_controller_state(ctrl, &s), FDCC_OK);
  fdcc_params p = fdcc_params_default();
  p.workspace_enabled = 1;
  for (int i = 0; i < 3; ++i) {
    p.workspace_min[i] = s.pose.position[i] - 0.2;
    p.workspace_max[i] = s.pose.position[i] + (i == 0 ? 0.02 : 0.2);
  }
  ASSERT_EQ(fdcc_controller_set_params(ctrl, &p), FDCC_OK) << last_error();
  fdcc_pose target = s.pose;
  target.position[0] += 0.1;
  ASSERT_EQ(fdcc_controller_set_target_pose(ctrl, &target), FDCC_OK);
  double cmd[6];
  std::copy(std::begin(q), std::end(q), cmd);
  double furthest = -kInf;
  for (int k = 0; k < 500; ++k) {
    ASSERT_EQ(fdcc_controller_update(ctrl, cmd, 6, &zero, 0.008, cmd, nullptr), FDCC_OK);
    fdcc_pose at{};
    ASSERT_EQ(fdcc_model_forward_kinematics(model, cmd, 6, &at), FDCC_OK);
    furthest = std::max(furthest, at.position[0]);
  }
  EXPECT_LE(furthest, p.workspace_max[0] + 1e-6);
  EXPECT_GE(furthest, p.workspace_max[0] - 1e-4) << "the tool should reach the wall";
}

TEST_F(Contract, ThePostureIsCheckedAndCanReturnToTheDefault) {
  const std::vector<double> before = command();
  double rest[6] = {0.1, -1.0, 1.2, -1.5, -1.5, 0.0};
  EXPECT_EQ(fdcc_controller_set_posture(ctrl, rest, 6), FDCC_OK) << last_error();
  EXPECT_EQ(fdcc_controller_set_posture(ctrl, rest, 5), FDCC_ERR_SIZE);
  rest[2] = kNaN;
  EXPECT_EQ(fdcc_controller_set_posture(ctrl, rest, 6), FDCC_ERR_NON_FINITE);
  rest[2] = 100.0;
  EXPECT_EQ(fdcc_controller_set_posture(ctrl, rest, 6), FDCC_ERR_MEASUREMENT);
  EXPECT_NE(last_error().find("posture"), std::string::npos) << last_error();
  EXPECT_EQ(fdcc_controller_set_posture(ctrl, nullptr, 0), FDCC_OK) << "NULL, 0: back to the default";
  EXPECT_EQ(command(), before);
}

TEST_F(Contract, ATargetTwistMovesTheTargetUntilItsDeadManStopsIt) {
  ASSERT_EQ(fdcc_controller_reset(ctrl, q, 6), FDCC_OK);
  fdcc_state s{};
  ASSERT_EQ(fdcc_controller_state(ctrl, &s), FDCC_OK);
  const double start_x = s.pose.position[0];
  const double bad[][6] = {{kNaN, 0, 0, 0, 0, 0}, {0, 0, 0, kInf, 0, 0}, {11, 0, 0, 0, 0, 0}, {0, 0, 0, 0, 0, 11}};
  EXPECT_EQ(fdcc_controller_set_target_twist(ctrl, bad[0], 0), FDCC_ERR_NON_FINITE);
  EXPECT_EQ(fdcc_controller_set_target_twist(ctrl, bad[1], 0), FDCC_ERR_NON_FINITE);
  EXPECT_EQ(fdcc_controller_set_target_twist(ctrl, bad[2], 0), FDCC_ERR_INVALID_PARAM);
  EXPECT_EQ(fdcc_controller_set_target_twist(ctrl, bad[3], 0), FDCC_ERR_INVALID_PARAM);
  EXPECT_NE(last_error().find("twist"), std::string::npos) << last_error();
  const double twist[6] = {0.05, 0, 0, 0, 0, 0};
  EXPECT_EQ(fdcc_controller_set_target_twist(ctrl, twist, 2), FDCC_ERR_INVALID_PARAM);
  EXPECT_NE(last_error().find("in_compliance_frame"), std::string::npos) << last_error();
  // 2 s of a 50 mm/s stream in base axes, then nothing: the dead-man (0.1 s).
  double cmd[6];
  std::copy(std::begin(q), std::end(q), cmd);
  for (int k = 0; k < 250; ++k) {
    ASSERT_EQ(fdcc_controller_set_target_twist(ctrl, twist, 0), FDCC_OK);
    ASSERT_EQ(fdcc_controller_update(ctrl, cmd, 6, &zero, 0.008, cmd, nullptr), FDCC_OK);
  }
  for (int k = 0; k < 500; ++k) ASSERT_EQ(fdcc_controller_update(ctrl, cmd, 6, &zero, 0.008, cmd, nullptr), FDCC_OK);
  ASSERT_EQ(fdcc_controller_state(ctrl, &s), FDCC_OK);
  // The target went 0.05 m/s for 2 s plus the dead-man's 0.1 s less the last
  // streamed period; the tool settled there.
  EXPECT_NEAR(s.pose.position[0] - start_x, 0.05 * (2.0 + 0.1 - 0.008), 0.2e-3);
}

TEST_F(Contract, BadPeriodsAreRejectedAndTheCommandHolds) {
  const std::vector<double> before = command();
  double out[6];
  for (double period : {0.0, -0.008, 10.0, 0.2, kNaN, kInf, -kInf}) {
    std::fill(std::begin(out), std::end(out), kSentinel);
    EXPECT_EQ(fdcc_controller_update(ctrl, q, 6, &zero, period, out, nullptr), FDCC_ERR_INVALID_PERIOD) << period;
    EXPECT_NE(last_error().find("period"), std::string::npos);
    for (double o : out) EXPECT_EQ(o, kSentinel);
  }
  EXPECT_EQ(command(), before);
  EXPECT_EQ(fdcc_controller_update(ctrl, q, 6, &zero, 0.008, out, nullptr), FDCC_OK);
}

TEST_F(Contract, UnknownLinksForTheController) {
  fdcc_controller* c = nullptr;
  EXPECT_EQ(fdcc_controller_new(model, "nowhere", "sensor_link", &params, &c), FDCC_ERR_CHAIN);
  EXPECT_NE(last_error().find("`nowhere`"), std::string::npos);
  EXPECT_EQ(fdcc_controller_new(model, "tcp", "no_sensor", &params, &c), FDCC_ERR_CHAIN);
  EXPECT_EQ(c, nullptr);
  fdcc_pose pose{};
  EXPECT_EQ(fdcc_model_link_pose(model, "no_link", q, 6, &pose), FDCC_ERR_UNKNOWN_LINK);
}

TEST_F(Contract, APanicPoisonsTheControllerUntilReset) {
  double cmd_before[6], qd_before[6];
  ASSERT_EQ(fdcc_controller_command(ctrl, cmd_before, qd_before, 6), FDCC_OK);
  double out[6];
  std::fill(std::begin(out), std::end(out), kSentinel);
  ASSERT_EQ(fdcc_testing_panic_next_update(ctrl), FDCC_OK);
  EXPECT_EQ(fdcc_controller_update(ctrl, q, 6, &zero, 0.008, out, nullptr), FDCC_ERR_PANIC);
  EXPECT_NE(last_error().find("poisoned"), std::string::npos) << last_error();
  for (double o : out) EXPECT_EQ(o, kSentinel);
  EXPECT_EQ(fdcc_controller_update(ctrl, q, 6, &zero, 0.008, out, nullptr), FDCC_ERR_POISONED);
  fdcc_pose p{};
  EXPECT_EQ(fdcc_controller_set_target_pose(ctrl, &p), FDCC_ERR_POISONED);
  EXPECT_EQ(fdcc_controller_tare(ctrl), FDCC_ERR_POISONED);
  // The last good command is still there to keep sending.
  double cmd[6], qd[6];
  ASSERT_EQ(fdcc_controller_command(ctrl, cmd, qd, 6), FDCC_OK);
  EXPECT_EQ(std::memcmp(cmd, cmd_before, sizeof cmd), 0);
  EXPECT_EQ(std::memcmp(qd, qd_before, sizeof qd), 0);
  ASSERT_EQ(fdcc_controller_reset(ctrl, cmd, 6), FDCC_OK);
  EXPECT_EQ(fdcc_controller_update(ctrl, cmd, 6, &zero, 0.008, out, nullptr), FDCC_OK);
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(out[i], cmd[i], 1e-12) << "reset holds still";
}

TEST_F(Contract, AForceControllersParametersHaveNoSpring) {
  EXPECT_EQ(fdcc_params_force_control(nullptr), FDCC_ERR_NULL);
  fdcc_params p = fdcc_params_default();
  p.damping[2] = 900.0;
  p.hand_frame_control = 1;
  ASSERT_EQ(fdcc_params_force_control(&p), FDCC_OK);
  for (double s : p.stiffness) EXPECT_EQ(s, 0.0);
  EXPECT_EQ(p.damping[2], 900.0) << "the rest is kept";
  EXPECT_EQ(p.hand_frame_control, 1);
  EXPECT_EQ(fdcc_params_validate(&p), FDCC_OK);
  fdcc_params bad = fdcc_params_default();
  bad.damping[0] = -1.0;
  EXPECT_EQ(fdcc_params_force_control(&bad), FDCC_ERR_INVALID_PARAM);
  EXPECT_EQ(bad.damping[0], -1.0) << "unchanged";
  EXPECT_EQ(bad.stiffness[0], fdcc_params_default().stiffness[0]);
}

TEST_F(Contract, TheEngineSaysWhenAnUpdateReSynced) {
  std::int32_t resynced = -1;
  EXPECT_EQ(fdcc_controller_resynced(ctrl, nullptr), FDCC_ERR_NULL);
  EXPECT_EQ(fdcc_controller_resynced(nullptr, &resynced), FDCC_ERR_NULL);
  ASSERT_EQ(fdcc_controller_resynced(ctrl, &resynced), FDCC_OK);
  EXPECT_EQ(resynced, 0);
  double out[6], stopped[6];
  std::copy(q, q + 6, stopped);
  stopped[1] += 0.3;  // a protective stop moved the arm
  ASSERT_EQ(fdcc_controller_update(ctrl, stopped, 6, &zero, 0.008, out, nullptr), FDCC_OK);
  ASSERT_EQ(fdcc_controller_resynced(ctrl, &resynced), FDCC_OK);
  EXPECT_EQ(resynced, 1);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(out[i], stopped[i]);
  ASSERT_EQ(fdcc_controller_update(ctrl, stopped, 6, &zero, 0.008, out, nullptr), FDCC_OK);
  ASSERT_EQ(fdcc_controller_resynced(ctrl, &resynced), FDCC_OK);
  EXPECT_EQ(resynced, 0);
}

TEST_F(Contract, AFailedResetLeavesTheControllerPoisoned) {
  // The binding contract (rust/fdcc/src/binding.rs), as in Python's
  // test_a_failed_reset_leaves_the_controller_poisoned: the reset runs on a
  // poisoned controller, and clears the poison only once it succeeds.
  double out[6];
  ASSERT_EQ(fdcc_testing_panic_next_update(ctrl), FDCC_OK);
  ASSERT_EQ(fdcc_controller_update(ctrl, q, 6, &zero, 0.008, out, nullptr), FDCC_ERR_PANIC);
  double bad[6];
  std::copy(q, q + 6, bad);
  bad[2] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(fdcc_controller_reset(ctrl, bad, 6), FDCC_ERR_NON_FINITE) << last_error();
  EXPECT_EQ(fdcc_controller_update(ctrl, q, 6, &zero, 0.008, out, nullptr), FDCC_ERR_POISONED);
  EXPECT_EQ(fdcc_controller_reset(ctrl, q, 5), FDCC_ERR_SIZE);
  EXPECT_EQ(fdcc_controller_update(ctrl, q, 6, &zero, 0.008, out, nullptr), FDCC_ERR_POISONED);
  bad[2] = q[2];
  bad[0] = 10.0;  // beyond the UR10's +-2 pi
  EXPECT_EQ(fdcc_controller_reset(ctrl, bad, 6), FDCC_ERR_MEASUREMENT) << last_error();
  EXPECT_EQ(fdcc_controller_update(ctrl, q, 6, &zero, 0.008, out, nullptr), FDCC_ERR_POISONED);
  ASSERT_EQ(fdcc_controller_reset(ctrl, q, 6), FDCC_OK);
  EXPECT_EQ(fdcc_controller_update(ctrl, q, 6, &zero, 0.008, out, nullptr), FDCC_OK);
}

TEST_F(Contract, JacobianIsColumnMajorRowsVThenW) {
  // Column j of the 6 x n result is at out[6 j .. 6 j + 5]; its first three
  // entries are the tip's linear velocity per unit joint-j velocity.
  double j[36];
  ASSERT_EQ(fdcc_model_jacobian(model, q, 6, j), FDCC_OK);
  const double h = 1e-6;
  for (int col = 0; col < 6; ++col) {
    double qp[6], qm[6];
    std::copy(q, q + 6, qp);
    std::copy(q, q + 6, qm);
    qp[col] += h;
    qm[col] -= h;
    fdcc_pose a{}, b{};
    ASSERT_EQ(fdcc_model_forward_kinematics(model, qp, 6, &a), FDCC_OK);
    ASSERT_EQ(fdcc_model_forward_kinematics(model, qm, 6, &b), FDCC_OK);
    for (int r = 0; r < 3; ++r) EXPECT_NEAR(j[6 * col + r], (a.position[r] - b.position[r]) / (2 * h), 1e-7);
  }
  double hmat[36];
  ASSERT_EQ(fdcc_model_mass_matrix(model, q, 6, hmat), FDCC_OK);
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 6; ++c) EXPECT_NEAR(hmat[6 * c + r], hmat[6 * r + c], 1e-12);
  // Inverse and forward dynamics invert each other through the ABI.
  const double g[3] = {0, 0, -9.81}, qd[6] = {0.1, -0.2, 0.3, 0.0, 0.5, -0.4}, tau[6] = {10, -20, 5, 1, 0.5, -0.2};
  double qdd[6], back[6];
  ASSERT_EQ(fdcc_model_forward_dynamics(model, q, qd, tau, g, 6, qdd), FDCC_OK);
  ASSERT_EQ(fdcc_model_inverse_dynamics(model, q, qd, qdd, g, 6, back), FDCC_OK);
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(back[i], tau[i], 1e-9);
}

TEST_F(Contract, VirtualForwardDynamicsChecksItsInputs) {
  const double zeros[6] = {0, 0, 0, 0, 0, 0};
  double qdd[6];
  // A push along base x at the compliance point accelerates it along x.
  const fdcc_wrench push = {{10.0, 0.0, 0.0}, {0.0, 0.0, 0.0}};
  ASSERT_EQ(fdcc_model_virtual_forward_dynamics(model, "tcp", &params, q, zeros, zeros, &push, 6, qdd), FDCC_OK);
  double j[36];
  ASSERT_EQ(fdcc_model_jacobian(model, q, 6, j), FDCC_OK);
  double a[6] = {0, 0, 0, 0, 0, 0};
  for (int c = 0; c < 6; ++c)
    for (int r = 0; r < 6; ++r) a[r] += j[6 * c + r] * qdd[c];
  // Mostly the end-effector mass: a_x close to F / m (the links weigh grams).
  EXPECT_NEAR(a[0], 10.0 / params.end_effector_mass, 0.5);
  EXPECT_NEAR(a[1], 0.0, 0.5);
  double out[6];
  std::fill(std::begin(out), std::end(out), kSentinel);
  fdcc_wrench bad = push;
  bad.torque[1] = kNaN;
  EXPECT_EQ(fdcc_model_virtual_forward_dynamics(model, "tcp", &params, q, zeros, zeros, &bad, 6, out), FDCC_ERR_NON_FINITE);
  fdcc_params p = params;
  p.link_mass = -1.0;
  EXPECT_EQ(fdcc_model_virtual_forward_dynamics(model, "tcp", &p, q, zeros, zeros, &push, 6, out), FDCC_ERR_INVALID_PARAM);
  EXPECT_EQ(fdcc_model_virtual_forward_dynamics(model, "nowhere", &params, q, zeros, zeros, &push, 6, out), FDCC_ERR_UNKNOWN_LINK);
  EXPECT_EQ(fdcc_model_virtual_forward_dynamics(model, "tcp", &params, q, zeros, zeros, &push, 5, out), FDCC_ERR_SIZE);
  for (double o : out) EXPECT_EQ(o, kSentinel);
}

// The two KR16 cases through the C ABI (joint a1: +-3.2289 rad,
// 3.49 rad/s; a 12 ms cycle, ideal position tracking).
struct Kr16 : ::testing::Test {
  void SetUp() override {
    ASSERT_EQ(fdcc_model_from_urdf(read("kr16.urdf").c_str(), "base_link", "tcp", &model), FDCC_OK);
    const fdcc_params p = fdcc_params_default();
    ASSERT_EQ(fdcc_controller_new(model, "tcp", "sensor_link", &p, &ctrl), FDCC_OK);
    ASSERT_EQ(fdcc_model_joint_limits(model, 0, &lower, &upper, &velocity, nullptr), FDCC_OK);
  }
  void TearDown() override {
    fdcc_controller_free(ctrl);
    fdcc_model_free(model);
  }
  fdcc_model* model = nullptr;
  fdcc_controller* ctrl = nullptr;
  double lower = 0, upper = 0, velocity = 0;
  double q[6] = {3.30, 0.3, -0.3, 0.1, 0.8, 0.1};
  fdcc_wrench zero{};
  const double period = 0.012;
};

TEST_F(Kr16, StartingBeyondALimitNeitherJumpsNorGoesFurtherOut) {
  EXPECT_DOUBLE_EQ(upper, 3.2288591161895095);
  EXPECT_DOUBLE_EQ(velocity, 3.490658503988659);
  ASSERT_EQ(fdcc_controller_reset(ctrl, q, 6), FDCC_OK) << last_error();
  // Pull a1 further out: the spring's target is where a1 = 3.45.
  double out[6] = {3.45, 0.3, -0.3, 0.1, 0.8, 0.1};
  fdcc_pose target{};
  ASSERT_EQ(fdcc_model_forward_kinematics(model, out, 6, &target), FDCC_OK);
  ASSERT_EQ(fdcc_controller_set_target_pose(ctrl, &target), FDCC_OK);
  double last = q[0];
  for (int k = 0; k < 200; ++k) {
    double cmd[6];
    ASSERT_EQ(fdcc_controller_update(ctrl, q, 6, &zero, period, cmd, nullptr), FDCC_OK) << last_error();
    ASSERT_LE(std::abs(cmd[0] - last), velocity * period + 1e-12) << "update " << k;
    ASSERT_LE(cmd[0], 3.30) << "further out at update " << k;
    last = cmd[0];
    std::copy(cmd, cmd + 6, q);
  }
  // Pulled back inside: it returns within the velocity limit.
  double in[6] = {3.0, 0.3, -0.3, 0.1, 0.8, 0.1};
  ASSERT_EQ(fdcc_model_forward_kinematics(model, in, 6, &target), FDCC_OK);
  ASSERT_EQ(fdcc_controller_set_target_pose(ctrl, &target), FDCC_OK);
  for (int k = 0; k < 300; ++k) {
    double cmd[6];
    ASSERT_EQ(fdcc_controller_update(ctrl, q, 6, &zero, period, cmd, nullptr), FDCC_OK);
    ASSERT_LE(std::abs(cmd[0] - last), velocity * period + 1e-12);
    last = cmd[0];
    std::copy(cmd, cmd + 6, q);
  }
  EXPECT_LT(q[0], upper);
}

TEST_F(Kr16, MeasurementsThatCannotBeTrueAreRejectedAndTheCommandHolds) {
  q[0] = 1.0;
  ASSERT_EQ(fdcc_controller_reset(ctrl, q, 6), FDCC_OK);
  for (double bad : {7.0, 1e308, -1e308, upper + 0.1 + 1e-9}) {
    double held[6], held_qd[6];
    ASSERT_EQ(fdcc_controller_command(ctrl, held, held_qd, 6), FDCC_OK);
    double measured[6];
    std::copy(q, q + 6, measured);
    measured[0] = bad;
    double cmd[6] = {kSentinel, kSentinel, kSentinel, kSentinel, kSentinel, kSentinel};
    EXPECT_EQ(fdcc_controller_update(ctrl, measured, 6, &zero, period, cmd, nullptr), FDCC_ERR_MEASUREMENT);
    EXPECT_EQ(fdcc_last_status(), FDCC_ERR_MEASUREMENT);
    const std::string text = last_error();
    EXPECT_NE(text.find("joint `joint_a1` (index 0)"), std::string::npos) << text;
    EXPECT_NE(text.find("[-3.2288591161895095, 3.2288591161895095] rad"), std::string::npos) << text;
    EXPECT_EQ(cmd[0], kSentinel) << "outputs untouched";
    double now[6], now_qd[6];
    ASSERT_EQ(fdcc_controller_command(ctrl, now, now_qd, 6), FDCC_OK);
    EXPECT_TRUE(std::equal(now, now + 6, held) && std::equal(now_qd, now_qd + 6, held_qd)) << bad;
    EXPECT_EQ(fdcc_controller_reset(ctrl, measured, 6), FDCC_ERR_MEASUREMENT);
    const double still[6] = {0, 0, 0, 0, 0, 0};
    EXPECT_EQ(fdcc_controller_set_state(ctrl, measured, still, 6), FDCC_ERR_MEASUREMENT);
    EXPECT_EQ(fdcc_model_check_positions(model, measured, 6, 0.1), FDCC_ERR_MEASUREMENT);
    EXPECT_EQ(last_error(), text) << "the same check";
  }
  EXPECT_NE(last_error().find("at 3.3288591"), std::string::npos) << last_error();
  double m[6];
  std::copy(q, q + 6, m);
  m[0] = 7.0;
  EXPECT_EQ(fdcc_controller_update(ctrl, m, 6, &zero, period, m, nullptr), FDCC_ERR_MEASUREMENT);
  EXPECT_NE(last_error().find("is at 7 rad"), std::string::npos) << last_error();
  m[0] = 1e308;
  EXPECT_EQ(fdcc_model_check_positions(model, m, 6, 0.1), FDCC_ERR_MEASUREMENT);
  EXPECT_NE(last_error().find("is at 1e308 rad"), std::string::npos) << last_error();
  // Within the tolerance is a measurement; a wider tolerance accepts more.
  m[0] = upper + 0.09;
  EXPECT_EQ(fdcc_model_check_positions(model, m, 6, 0.1), FDCC_OK);
  m[0] = 7.0;
  EXPECT_EQ(fdcc_model_check_positions(model, m, 6, 4.0), FDCC_OK);
  EXPECT_EQ(fdcc_model_check_positions(model, m, 5, 0.1), FDCC_ERR_SIZE);
  EXPECT_EQ(fdcc_model_check_positions(model, m, 6, kNaN), FDCC_ERR_INVALID_PARAM);
  m[0] = kNaN;
  EXPECT_EQ(fdcc_model_check_positions(model, m, 6, 0.1), FDCC_ERR_NON_FINITE);
  EXPECT_EQ(fdcc_model_joint_limits(model, 6, nullptr, nullptr, nullptr, nullptr), FDCC_ERR_INDEX);
  // Sane readings carry on from the held command.
  double cmd[6];
  EXPECT_EQ(fdcc_controller_update(ctrl, q, 6, &zero, period, cmd, nullptr), FDCC_OK);
  EXPECT_LE(std::abs(cmd[0] - q[0]), velocity * period);
}

TEST(Command, ThereIsNoCommandBeforeTheFirstGoodOne) {
  fdcc_model* model = nullptr;
  ASSERT_EQ(fdcc_model_from_urdf(ur10().c_str(), "base_link", "tcp", &model), FDCC_OK);
  const fdcc_params p = fdcc_params_default();
  fdcc_controller* ctrl = nullptr;
  ASSERT_EQ(fdcc_controller_new(model, "tcp", "sensor_link", &p, &ctrl), FDCC_OK);
  double cmd[6] = {kSentinel, kSentinel, kSentinel, kSentinel, kSentinel, kSentinel};
  EXPECT_EQ(fdcc_controller_command(ctrl, cmd, nullptr, 6), FDCC_ERR_NO_COMMAND);
  EXPECT_NE(last_error().find("no command yet"), std::string::npos) << last_error();
  EXPECT_EQ(cmd[0], kSentinel) << "not a vector of zeros";
  // A first update with a reading that cannot be true: still none.
  double q[6] = {0.3, -1.2, 9.0, -1.9, -1.57, 0.2};
  const fdcc_wrench zero{};
  EXPECT_EQ(fdcc_controller_update(ctrl, q, 6, &zero, 0.008, cmd, nullptr), FDCC_ERR_MEASUREMENT);
  EXPECT_NE(last_error().find("`elbow_joint`"), std::string::npos) << last_error();
  EXPECT_EQ(fdcc_controller_command(ctrl, cmd, nullptr, 6), FDCC_ERR_NO_COMMAND);
  q[2] = 1.5;
  EXPECT_EQ(fdcc_controller_update(ctrl, q, 6, &zero, 0.008, cmd, nullptr), FDCC_OK);
  EXPECT_EQ(fdcc_controller_command(ctrl, cmd, nullptr, 6), FDCC_OK);
  EXPECT_NEAR(cmd[2], 1.5, 1e-9) << "it starts where the arm is";
  fdcc_controller_free(ctrl);
  fdcc_model_free(model);
}

TEST(Threads, ManyControllersOnManyThreadsAgreeWithOneThread) {
  fdcc_model* model = nullptr;
  ASSERT_EQ(fdcc_model_from_urdf(ur10().c_str(), "base_link", "tcp", &model), FDCC_OK);
  auto run = [model](int k, std::vector<double>* result) {
    fdcc_params p = fdcc_params_default();
    p.stiffness[0] = 300.0 + 50.0 * k;
    fdcc_controller* c = nullptr;
    if (fdcc_controller_new(model, "tcp", "sensor_link", &p, &c) != FDCC_OK) return;
    double q[6] = {0.3, -1.2, 1.5, -1.9, -1.57, 0.2};
    fdcc_controller_reset(c, q, 6);
    const fdcc_wrench push = {{5.0 + k, -2.0, 1.0}, {0.0, 0.0, 0.0}};
    for (int i = 0; i < 400; ++i) {
      if (fdcc_controller_update(c, q, 6, &push, 0.008, q, nullptr) != FDCC_OK) break;
      // Rejected inputs on other threads must not disturb anyone's error state.
      fdcc_controller_update(c, q, 6, &push, -1.0, q, nullptr);
    }
    fdcc_controller_free(c);
    result->assign(q, q + 6);
  };
  const int kThreads = 8;
  std::vector<std::vector<double>> reference(kThreads), parallel(kThreads);
  for (int k = 0; k < kThreads; ++k) run(k, &reference[k]);
  std::vector<std::thread> threads;
  for (int k = 0; k < kThreads; ++k) threads.emplace_back(run, k, &parallel[k]);
  for (auto& t : threads) t.join();
  for (int k = 0; k < kThreads; ++k) {
    ASSERT_EQ(reference[k].size(), 6u);
    EXPECT_EQ(parallel[k], reference[k]) << "thread " << k;
  }
  EXPECT_NE(reference[0], reference[1]) << "different parameters give different motion";
  fdcc_model_free(model);
}

TEST(Cpp, WrapperThrowsOutsideAndReturnsStatusInside) {
  try {
    fdcc::Model::from_urdf("<robot", "a", "b");
    FAIL() << "expected fdcc::Error";
  } catch (const fdcc::Error& e) {
    EXPECT_EQ(e.status(), FDCC_ERR_URDF);
  }
  const fdcc::Model model = fdcc::Model::from_urdf(ur10(), "base_link", "tcp");
  EXPECT_EQ(model.dof(), 6u);
  EXPECT_EQ(model.joint_names().front(), "shoulder_pan_joint");
  EXPECT_THROW(model.forward_kinematics({0.0, 0.0}), fdcc::Error);
  EXPECT_THROW(fdcc::Controller(model, "tcp", "nowhere"), fdcc::Error);
  fdcc::Controller ctrl(model, "tcp", "sensor_link");
  std::vector<double> q = {0.3, -1.2, 1.5, -1.9, -1.57, 0.2}, cmd(6, kSentinel);
  static_assert(noexcept(ctrl.update(q.data(), fdcc_wrench{}, 0.008, cmd.data())), "update is noexcept");
  EXPECT_EQ(ctrl.reset(q.data()), FDCC_OK);
  EXPECT_EQ(ctrl.update(q.data(), fdcc_wrench{}, -1.0, cmd.data()), FDCC_ERR_INVALID_PERIOD);
  EXPECT_EQ(cmd, std::vector<double>(6, kSentinel));
  EXPECT_EQ(ctrl.update(q.data(), fdcc_wrench{}, 0.008, cmd.data()), FDCC_OK);
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(cmd[i], q[i], 1e-12);
  const auto qdd = model.forward_dynamics(q, std::vector<double>(6, 0.0), std::vector<double>(6, 0.0), {0, 0, -9.81});
  const auto tau = model.inverse_dynamics(q, std::vector<double>(6, 0.0), qdd, {0, 0, -9.81});
  for (double t : tau) EXPECT_NEAR(t, 0.0, 1e-9);
}

}  // namespace

// The adapter keys through the C ABI: each readable, none a table row,
// its kind, scope and default consistent; bad indices and NULL refused.
TEST_F(Contract, TheAdapterKeysAreRowsOfTheSchemaBesideTheTable) {
  const size_t count = fdcc_adapter_key_count();
  ASSERT_GT(count, 10u);
  bool saw_choice = false, saw_list = false;
  for (size_t i = 0; i < count; ++i) {
    fdcc_adapter_key key{};
    ASSERT_EQ(fdcc_adapter_key_at(i, &key), FDCC_OK);
    ASSERT_NE(key.path, nullptr);
    ASSERT_NE(key.unit, nullptr);
    EXPECT_GT(std::strlen(key.doc), 10u) << key.path;
    double v = 0.0;
    EXPECT_EQ(fdcc_params_get(&params, key.path, &v), FDCC_ERR_UNKNOWN_PARAM) << key.path << " is no table row";
    EXPECT_NE(key.scope & (FDCC_SCOPE_CONTROLLER | FDCC_SCOPE_NODELET), 0u) << key.path;
    EXPECT_NE(key.scope & (FDCC_SCOPE_MOTION | FDCC_SCOPE_COMPLIANCE | FDCC_SCOPE_FORCE), 0u) << key.path;
    if (key.kind == FDCC_PARAM_NUMBER && !std::isnan(key.default_value)) {
      EXPECT_TRUE(key.default_value >= key.min_value && key.default_value <= key.max_value) << key.path;
    }
    if (key.kind == FDCC_PARAM_CHOICE) {
      saw_choice = true;
      ASSERT_NE(key.default_text, nullptr) << key.path;
      ASSERT_NE(fdcc_adapter_key_choice_at(i, 0), nullptr) << key.path;
      EXPECT_STREQ(fdcc_adapter_key_choice_at(i, 0), key.default_text) << "the first word is the default";
    } else {
      EXPECT_EQ(fdcc_adapter_key_choice_at(i, 0), nullptr) << key.path;
    }
    if (key.kind == FDCC_PARAM_LIST) {
      saw_list = true;
      EXPECT_TRUE(key.item_kind == FDCC_PARAM_NUMBER || key.item_kind == FDCC_PARAM_TEXT) << key.path;
    } else {
      EXPECT_EQ(key.item_kind, key.kind) << key.path;
    }
  }
  EXPECT_TRUE(saw_choice && saw_list);
  fdcc_adapter_key none{};
  EXPECT_EQ(fdcc_adapter_key_at(count, &none), FDCC_ERR_INDEX);
  EXPECT_NE(std::string(fdcc_last_error()).find("fdcc_adapter_key_count"), std::string::npos);
  EXPECT_EQ(fdcc_adapter_key_at(0, nullptr), FDCC_ERR_NULL);
  EXPECT_EQ(fdcc_adapter_key_choice_at(count, 0), nullptr);
}

// The parameter table through the C ABI: every row readable, each settable by
// its path in fdcc_params and on a controller, rejections named by path
// (fdcc_last_error_parameter), never found in message text.
TEST_F(Contract, TheParameterTableNamesEveryParameterByPath) {
  const fdcc_params good = fdcc_params_default();
  const size_t count = fdcc_param_count();
  ASSERT_GT(count, 60u);
  std::vector<std::string> paths;
  for (size_t i = 0; i < count; ++i) {
    fdcc_param_info info{};
    ASSERT_EQ(fdcc_param_info_at(i, &info), FDCC_OK);
    ASSERT_NE(info.path, nullptr);
    ASSERT_NE(info.unit, nullptr);
    ASSERT_NE(info.doc, nullptr);
    EXPECT_GT(std::strlen(info.doc), 10u) << info.path;
    EXPECT_LE(info.min_value, info.default_value) << info.path;
    EXPECT_GE(info.max_value, info.default_value) << info.path;
    EXPECT_TRUE(std::find(paths.begin(), paths.end(), info.path) == paths.end()) << info.path << " twice";
    paths.push_back(info.path);
    double v = kNaN;
    const fdcc_status in_struct = fdcc_params_get(&good, info.path, &v);
    if (in_struct == FDCC_ERR_UNKNOWN_PARAM) {
      // Added after ABI 3: no field in fdcc_params, on the controller only.
      ASSERT_EQ(fdcc_controller_get_param(ctrl, info.path, &v), FDCC_OK) << info.path;
    } else {
      ASSERT_EQ(in_struct, FDCC_OK) << info.path;
    }
    EXPECT_EQ(v, info.default_value) << info.path;
    int32_t kind = -1;
    ASSERT_EQ(fdcc_param_kind_at(i, &kind), FDCC_OK);
    EXPECT_TRUE(kind == FDCC_PARAM_NUMBER || kind == FDCC_PARAM_FLAG || kind == FDCC_PARAM_COUNT);
    if (kind == FDCC_PARAM_FLAG) {
      EXPECT_TRUE(info.min_value == 0.0 && info.max_value == 1.0) << info.path;
    }
  }
  fdcc_param_info none{};
  EXPECT_EQ(fdcc_param_info_at(count, &none), FDCC_ERR_INDEX);
  EXPECT_EQ(fdcc_param_info_at(0, nullptr), FDCC_ERR_NULL);
  EXPECT_EQ(fdcc_param_alias_at(count, 0), nullptr);

  // Set by path in the struct: the field and nothing else changes.
  fdcc_params p = good;
  ASSERT_EQ(fdcc_params_set(&p, "stiffness/trans_y", 700.0), FDCC_OK) << last_error();
  EXPECT_EQ(p.stiffness[1], 700.0);
  p.stiffness[1] = good.stiffness[1];
  EXPECT_TRUE(same_params(p, good));
  ASSERT_EQ(fdcc_params_set(&p, "workspace/enabled", 1.0), FDCC_OK);
  EXPECT_EQ(p.workspace_enabled, 1);
  ASSERT_EQ(fdcc_params_set(&p, "nullspace/damping", 0.4), FDCC_OK) << "an alias";
  EXPECT_EQ(p.nullspace_damping, 0.4);
  p = good;
  // Rejections keep the struct and name the parameter by path.
  EXPECT_EQ(fdcc_params_set(&p, "stiffness/trans_y", -1.0), FDCC_ERR_INVALID_PARAM);
  EXPECT_STREQ(fdcc_last_error_parameter(), "stiffness/trans_y");
  EXPECT_EQ(fdcc_params_set(&p, "workspace/enabled", 0.5), FDCC_ERR_INVALID_PARAM);
  EXPECT_STREQ(fdcc_last_error_parameter(), "workspace/enabled");
  EXPECT_EQ(fdcc_params_set(&p, "stiffness/trans_w", 1.0), FDCC_ERR_UNKNOWN_PARAM);
  EXPECT_EQ(fdcc_last_error_parameter(), nullptr);
  EXPECT_EQ(fdcc_params_set(&p, nullptr, 1.0), FDCC_ERR_NULL);
  EXPECT_TRUE(same_params(p, good));
  // Validation names the row of the field it rejects.
  p.damping[3] = kNaN;
  EXPECT_EQ(fdcc_params_validate(&p), FDCC_ERR_INVALID_PARAM);
  EXPECT_STREQ(fdcc_last_error_parameter(), "damping/rot_x");
  p = good;
  p.workspace_enabled = 2;
  EXPECT_EQ(fdcc_params_validate(&p), FDCC_ERR_INVALID_PARAM);
  EXPECT_STREQ(fdcc_last_error_parameter(), "workspace/enabled");

  // On a running controller: as set_params with one change.
  ASSERT_EQ(fdcc_controller_set_param(ctrl, "damping/trans_x", 500.0), FDCC_OK) << last_error();
  double v = 0.0;
  ASSERT_EQ(fdcc_controller_get_param(ctrl, "damping/trans_x", &v), FDCC_OK);
  EXPECT_EQ(v, 500.0);
  fdcc_params before{};
  ASSERT_EQ(fdcc_controller_get_params(ctrl, &before), FDCC_OK);
  EXPECT_EQ(before.damping[0], 500.0);
  EXPECT_EQ(fdcc_controller_set_param(ctrl, "workspace/max_x", -5000.0), FDCC_ERR_INVALID_PARAM);
  EXPECT_STREQ(fdcc_last_error_parameter(), "workspace/max_x");
  EXPECT_EQ(fdcc_controller_set_param(ctrl, "no/such", 1.0), FDCC_ERR_UNKNOWN_PARAM);
  EXPECT_EQ(fdcc_controller_get_param(ctrl, "no/such", &v), FDCC_ERR_UNKNOWN_PARAM);
  EXPECT_EQ(fdcc_controller_set_param(nullptr, "damping/trans_x", 1.0), FDCC_ERR_NULL);
  fdcc_params after{};
  ASSERT_EQ(fdcc_controller_get_params(ctrl, &after), FDCC_OK);
  EXPECT_TRUE(same_params(after, before)) << "rejected parameters must not be applied";
}

// The engine finds a sensor below the flange and knows which frames ride on
// one body (the ROS plugins no longer search or sample poses themselves).
TEST(Urdf, LinksBelowTheTipJoinTheChainAndRigidityIsPerBody) {
  const char* links[] = {"tcp", "sensor_link"};
  fdcc_model* m = nullptr;
  ASSERT_EQ(fdcc_model_from_urdf_with_links(ur10().c_str(), "base_link", "tool0", links, 2, &m), FDCC_OK)
      << last_error();
  size_t dof = 0;
  ASSERT_EQ(fdcc_model_dof(m, &dof), FDCC_OK);
  EXPECT_EQ(dof, 6u);
  const double q[6] = {0.1, -1.0, 1.2, -1.5, -1.5, 0.3};
  fdcc_pose pose{};
  EXPECT_EQ(fdcc_model_link_pose(m, "tcp", q, 6, &pose), FDCC_OK) << "tcp is on the extended chain";
  int32_t attached = -1;
  ASSERT_EQ(fdcc_model_rigidly_attached(m, "tool0", "tcp", &attached), FDCC_OK);
  EXPECT_EQ(attached, 1);
  ASSERT_EQ(fdcc_model_rigidly_attached(m, "tool0", "upper_arm_link", &attached), FDCC_OK);
  EXPECT_EQ(attached, 0);
  EXPECT_EQ(fdcc_model_rigidly_attached(m, "tool0", "nowhere", &attached), FDCC_ERR_UNKNOWN_LINK);
  EXPECT_NE(last_error().find("nowhere"), std::string::npos) << last_error();
  EXPECT_EQ(fdcc_model_rigidly_attached(m, nullptr, "tcp", &attached), FDCC_ERR_NULL);
  fdcc_model_free(m);
  fdcc_model* none = nullptr;
  EXPECT_EQ(fdcc_model_from_urdf_with_links(ur10().c_str(), "base_link", "tool0", nullptr, 1, &none), FDCC_ERR_NULL);
  const char* many[17] = {};
  EXPECT_EQ(fdcc_model_from_urdf_with_links(ur10().c_str(), "base_link", "tool0", many, 17, &none), FDCC_ERR_SIZE);
  EXPECT_EQ(none, nullptr);
}

// A failure that names a link says which one, without parsing the message.
TEST(Urdf, TheLinkAFailureNamesIsGivenByName) {
  fdcc_model* m = nullptr;
  EXPECT_EQ(fdcc_model_from_urdf(ur10().c_str(), "base_link", "no_such_tip", &m), FDCC_ERR_UNKNOWN_LINK);
  ASSERT_NE(fdcc_last_error_link(), nullptr);
  EXPECT_STREQ(fdcc_last_error_link(), "no_such_tip");
  ASSERT_EQ(fdcc_model_from_urdf(ur10().c_str(), "base_link", "tcp", &m), FDCC_OK);
  fdcc_params p = fdcc_params_default();
  fdcc_controller* c = nullptr;
  EXPECT_NE(fdcc_controller_new(m, "tcp", "camera_link", &p, &c), FDCC_OK);
  EXPECT_STREQ(fdcc_last_error_link(), "camera_link");
  p.damping[0] = -1.0;
  EXPECT_EQ(fdcc_controller_new(m, "tcp", "sensor_link", &p, &c), FDCC_ERR_INVALID_PARAM);
  EXPECT_EQ(fdcc_last_error_link(), nullptr) << "a parameter failure names no link";
  fdcc_model_free(m);
}

namespace {

// v rotated by the inverse of the unit quaternion [x, y, z, w]: base axes to
// the frame's axes.
std::array<double, 3> to_frame(const double q[4], const std::array<double, 3>& v) {
  const double x = -q[0], y = -q[1], z = -q[2], w = q[3];
  // t = 2 (u x v), v' = v + w t + u x t, with u = (x, y, z).
  const double t[3] = {2 * (y * v[2] - z * v[1]), 2 * (z * v[0] - x * v[2]), 2 * (x * v[1] - y * v[0])};
  return {v[0] + w * t[0] + (y * t[2] - z * t[1]), v[1] + w * t[1] + (z * t[0] - x * t[2]),
          v[2] + w * t[2] + (x * t[1] - y * t[0])};
}

// A floor across the base's z `gap` below the tool at q0, of stiffness k:
// the tool's depth and the sensor's reading (the normal force in the tool's
// axes) for the measured joints.
struct Floor {
  fdcc_model* model;
  double k;
  double height;
  Floor(fdcc_model* m, double stiffness, const double q0[6], double gap) : model(m), k(stiffness), height(0.0) {
    fdcc_pose start{};
    EXPECT_EQ(fdcc_model_forward_kinematics(model, q0, 6, &start), FDCC_OK);
    height = start.position[2] - gap;
  }
  /// How far below the floor's height the tool is (m), and the reading.
  double read(const double* q, fdcc_wrench& reading, double& normal) const {
    fdcc_pose at{};
    EXPECT_EQ(fdcc_model_forward_kinematics(model, q, 6, &at), FDCC_OK);
    const double depth = height - at.position[2];
    normal = std::max(0.0, k * depth);
    const auto f = to_frame(at.orientation, {0.0, 0.0, normal});
    reading = fdcc_wrench{{f[0], f[1], f[2]}, {0.0, 0.0, 0.0}};
    return depth;
  }
};

// A 20 N press (exact force control) on a 1e6 N/m floor 2 mm below the
// tool, the robot one cycle behind the command, at 125 Hz: the normal force
// per cycle after the first touch.
std::vector<double> press_the_floor(fdcc_model* model, fdcc_controller* ctrl, const double q0[6]) {
  EXPECT_EQ(fdcc_controller_reset(ctrl, q0, 6), FDCC_OK);
  EXPECT_EQ(fdcc_controller_set_param(ctrl, "hand_frame_control", 0.0), FDCC_OK);
  EXPECT_EQ(fdcc_controller_set_param(ctrl, "exact_force_control", 1.0), FDCC_OK);
  const Floor floor(model, 1e6, q0, 0.002);
  fdcc_wrench push{};
  push.force[2] = -20.0;
  EXPECT_EQ(fdcc_controller_set_target_wrench(ctrl, &push), FDCC_OK);
  std::vector<double> measured(q0, q0 + 6), cmd(6), forces;
  bool touched = false;
  for (int k = 0; k < 250; ++k) {
    fdcc_wrench reading{};
    double normal = 0.0;
    floor.read(measured.data(), reading, normal);
    touched = touched || normal > 1.0;
    if (touched) forces.push_back(normal);
    EXPECT_EQ(fdcc_controller_update(ctrl, measured.data(), 6, &reading, 0.008, cmd.data(), nullptr), FDCC_OK)
        << last_error();
    measured = cmd;
  }
  return forces;
}

}  // namespace

// The force controller presses 10 N; after 4 s its sensor dies (silent:
// zeros). Told so (fdcc_controller_set_sensor_valid), the controller holds:
// the tool goes at most 0.5 mm further in the next 3 s at every floor from
// 1e4 to 1e6 N/m, and still presses; the sensor back and a target set end
// the hold.
TEST(SensorLoss, APressWhoseSensorDiesHoldsWhereItIs) {
  fdcc_model* model = nullptr;
  ASSERT_EQ(fdcc_model_from_urdf(ur10().c_str(), "base_link", "tcp", &model), FDCC_OK) << last_error();
  const double q0[6] = {0.3, -1.2, 1.5, -1.9, -1.57, 0.2};
  for (double k : {1e4, 1e5, 1e6}) {
    SCOPED_TRACE(k);
    fdcc_params p = fdcc_params_default();
    p.hand_frame_control = 0;
    ASSERT_EQ(fdcc_params_force_control(&p), FDCC_OK);
    fdcc_controller* ctrl = nullptr;
    ASSERT_EQ(fdcc_controller_new(model, "tcp", "sensor_link", &p, &ctrl), FDCC_OK) << last_error();
    ASSERT_EQ(fdcc_controller_reset(ctrl, q0, 6), FDCC_OK);
    const Floor floor(model, k, q0, 0.002);
    fdcc_wrench push{};
    push.force[2] = -10.0;
    ASSERT_EQ(fdcc_controller_set_target_wrench(ctrl, &push), FDCC_OK);
    std::vector<double> measured(q0, q0 + 6), cmd(6);
    auto run = [&](int n, bool alive, double& deepest, double& normal) {
      deepest = -1.0;
      for (int i = 0; i < n; ++i) {
        fdcc_wrench reading{};
        const double depth = floor.read(measured.data(), reading, normal);
        if (!alive) reading = fdcc_wrench{};
        ASSERT_EQ(fdcc_controller_update(ctrl, measured.data(), 6, &reading, 0.008, cmd.data(), nullptr), FDCC_OK)
            << last_error();
        measured = cmd;
        deepest = std::max(deepest, depth);
      }
    };
    double deepest = 0.0, normal = 0.0;
    run(500, true, deepest, normal);
    ASSERT_NEAR(normal, 10.0, 1.0) << "pressing";
    fdcc_wrench reading{};
    const double at_loss = floor.read(measured.data(), reading, normal);
    int32_t holding = -1;
    ASSERT_EQ(fdcc_controller_holding(ctrl, &holding), FDCC_OK);
    EXPECT_EQ(holding, 0);
    ASSERT_EQ(fdcc_controller_set_sensor_valid(ctrl, 0), FDCC_OK);
    ASSERT_EQ(fdcc_controller_holding(ctrl, &holding), FDCC_OK);
    EXPECT_EQ(holding, 1);
    run(375, false, deepest, normal);
    EXPECT_LT(deepest - at_loss, 0.5e-3) << "further into the part after the loss";
    EXPECT_GT(normal, 5.0) << "still pressing as it was";
    ASSERT_EQ(fdcc_controller_set_sensor_valid(ctrl, 1), FDCC_OK);
    ASSERT_EQ(fdcc_controller_set_target_wrench(ctrl, &push), FDCC_OK);
    ASSERT_EQ(fdcc_controller_holding(ctrl, &holding), FDCC_OK);
    EXPECT_EQ(holding, 0) << "the first target with the sensor back ends the hold";
    run(500, true, deepest, normal);
    EXPECT_NEAR(normal, 10.0, 1.0) << "pressing again";
    EXPECT_EQ(fdcc_controller_set_sensor_valid(ctrl, 2), FDCC_ERR_INVALID_PARAM);
    fdcc_controller_free(ctrl);
  }
  int32_t holding = 0;
  EXPECT_EQ(fdcc_controller_set_sensor_valid(nullptr, 0), FDCC_ERR_NULL);
  EXPECT_EQ(fdcc_controller_holding(nullptr, &holding), FDCC_ERR_NULL);
  fdcc_model_free(model);
}

// A muted sensor's readings do not act (fdcc_controller_set_sensor_muted):
// a 30 N reading leaves the command where it is; unmuted it moves it.
TEST(SensorMuted, AMutedReadingDoesNotActAndBadValuesAreRefused) {
  fdcc_model* model = nullptr;
  ASSERT_EQ(fdcc_model_from_urdf(ur10().c_str(), "base_link", "tcp", &model), FDCC_OK) << last_error();
  fdcc_controller* ctrl = nullptr;
  const fdcc_params p = fdcc_params_default();
  ASSERT_EQ(fdcc_controller_new(model, "tcp", "sensor_link", &p, &ctrl), FDCC_OK) << last_error();
  const double q[6] = {0.3, -1.3, 1.7, -1.9, -1.57, 0.4};
  ASSERT_EQ(fdcc_controller_reset(ctrl, q, 6), FDCC_OK);
  const fdcc_wrench push = {{0.0, 0.0, 30.0}, {0.0, 0.0, 0.0}};
  double cmd[6];
  ASSERT_EQ(fdcc_controller_set_sensor_muted(ctrl, 1), FDCC_OK);
  for (int i = 0; i < 50; ++i) ASSERT_EQ(fdcc_controller_update(ctrl, q, 6, &push, 0.008, cmd, nullptr), FDCC_OK);
  for (int j = 0; j < 6; ++j) EXPECT_NEAR(cmd[j], q[j], 1e-12) << "muted, joint " << j;
  ASSERT_EQ(fdcc_controller_set_sensor_muted(ctrl, 0), FDCC_OK);
  ASSERT_EQ(fdcc_controller_update(ctrl, q, 6, &push, 0.008, cmd, nullptr), FDCC_OK);
  double moved = 0.0;
  for (int j = 0; j < 6; ++j) moved += std::abs(cmd[j] - q[j]);
  EXPECT_GT(moved, 1e-6) << "unmuted, the reading acts";
  EXPECT_EQ(fdcc_controller_set_sensor_muted(ctrl, 2), FDCC_ERR_INVALID_PARAM);
  EXPECT_EQ(fdcc_controller_set_sensor_muted(nullptr, 1), FDCC_ERR_NULL);
  fdcc_controller_free(ctrl);
  fdcc_model_free(model);
}

TEST(Stabilizer, ItsStateComesThroughTheCAbiAndItCalmsAStiffPress) {
  fdcc_model* model = nullptr;
  fdcc_controller* ctrl = nullptr;
  ASSERT_EQ(fdcc_model_from_urdf(ur10().c_str(), "base_link", "tcp", &model), FDCC_OK) << last_error();
  const fdcc_params params = fdcc_params_default();
  ASSERT_EQ(fdcc_controller_new(model, "tcp", "tcp", &params, &ctrl), FDCC_OK) << last_error();
  const double q0[6] = {0.3, -1.2, 1.5, -1.9, -1.57, 0.2};
  double scale[6], index = kSentinel;
  EXPECT_EQ(fdcc_controller_stabilizer(nullptr, scale, &index), FDCC_ERR_NULL);
  ASSERT_EQ(fdcc_controller_stabilizer(ctrl, nullptr, nullptr), FDCC_OK);
  ASSERT_EQ(fdcc_controller_stabilizer(ctrl, scale, &index), FDCC_OK);
  for (double s : scale) EXPECT_EQ(s, 1.0);
  EXPECT_EQ(index, 0.0);
  double enabled = 0.0;
  ASSERT_EQ(fdcc_controller_get_param(ctrl, "stabilizer/enabled", &enabled), FDCC_OK);
  EXPECT_EQ(enabled, 1.0) << "on by default";

  // Without it the floor throws the tool off again and again.
  ASSERT_EQ(fdcc_controller_set_param(ctrl, "stabilizer/enabled", 0.0), FDCC_OK);
  const auto bouncing = press_the_floor(model, ctrl, q0);
  ASSERT_GT(bouncing.size(), 100u);
  EXPECT_TRUE(std::any_of(bouncing.begin() + 30, bouncing.end(), [](double f) { return f == 0.0; }))
      << "expected contact lost after the first touch without the stabilizer";

  ASSERT_EQ(fdcc_controller_set_param(ctrl, "stabilizer/enabled", 1.0), FDCC_OK);
  const auto calm = press_the_floor(model, ctrl, q0);
  ASSERT_GT(calm.size(), 100u);
  EXPECT_TRUE(std::none_of(calm.begin() + 25, calm.end(), [](double f) { return f == 0.0; }))
      << "contact lost after the first touch with the stabilizer";
  for (auto f = calm.end() - 50; f != calm.end(); ++f) EXPECT_NEAR(*f, 20.0, 2.0);
  ASSERT_EQ(fdcc_controller_stabilizer(ctrl, scale, &index), FDCC_OK);
  EXPECT_GT(index, 1.0) << "a 1e6 N/m floor one cycle away is past the edge";
  EXPECT_GT(*std::max_element(scale, scale + 6), 2.0);
  for (double s : scale) EXPECT_GE(s, 1.0);
  fdcc_controller_free(ctrl);
  fdcc_model_free(model);
}
