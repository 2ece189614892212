// tool_identification_test.cpp: fdcc_identify_tool through the C ABI and
// the C++ wrapper against the closed form. Readings are synthesised from a
// known tool (its weight, the weight's moment about the sensor's origin,
// the sensor's offsets) at tilted orientations; the fit gives it back.
#include <fdcc/fdcc.hpp>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

namespace {

using V3 = std::array<double, 3>;

V3 cross(const V3& a, const V3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

/// The quaternion (x, y, z, w) of a rotation by angle about a unit axis.
std::array<double, 4> about(const V3& axis, double angle) {
  const double s = std::sin(angle / 2);
  return {axis[0] * s, axis[1] * s, axis[2] * s, std::cos(angle / 2)};
}

std::array<double, 4> times(const std::array<double, 4>& a, const std::array<double, 4>& b) {
  const V3 av{a[0], a[1], a[2]}, bv{b[0], b[1], b[2]};
  const V3 c = cross(av, bv);
  return {a[3] * b[0] + b[3] * a[0] + c[0], a[3] * b[1] + b[3] * a[1] + c[1], a[3] * b[2] + b[3] * a[2] + c[2],
          a[3] * b[3] - (a[0] * b[0] + a[1] * b[1] + a[2] * b[2])};
}

/// v in the frame of orientation q: R(q)^T v.
V3 into(const std::array<double, 4>& q, const V3& v) {
  const std::array<double, 4> inv{-q[0], -q[1], -q[2], q[3]};
  const std::array<double, 4> r = times(times(inv, {v[0], v[1], v[2], 0.0}), q);
  return {r[0], r[1], r[2]};
}

constexpr double kMass = 2.2;
const V3 kCom{-0.015, 0.03, 0.11};
const V3 kForceBias{-4.0, 2.5, 1.0};
const V3 kTorqueBias{0.3, 0.02, -0.15};
const V3 kGravity{0.0, 0.0, -9.81};

fdcc::ToolSample at(const std::array<double, 4>& q) {
  const V3 g = into(q, kGravity);
  const V3 weight{kMass * g[0], kMass * g[1], kMass * g[2]};
  const V3 moment = cross(kCom, weight);
  fdcc::ToolSample s{q, {}};
  for (int i = 0; i < 3; ++i) {
    s.wrench[i] = weight[i] + kForceBias[i];
    s.wrench[3 + i] = moment[i] + kTorqueBias[i];
  }
  return s;
}

/// The sensor pointing down, tilted by +-angle about x and y.
std::vector<fdcc::ToolSample> tilted(double angle) {
  const std::array<double, 4> down = about({1, 0, 0}, M_PI);
  std::vector<fdcc::ToolSample> out;
  for (int a = -1; a <= 1; ++a) {
    for (int b = -1; b <= 1; ++b) out.push_back(at(times(times(about({1, 0, 0}, a * angle), about({0, 1, 0}, b * angle)), down)));
  }
  return out;
}

}  // namespace

TEST(ToolIdentification, GivesAKnownToolBackThroughTheCAbi) {
  const std::vector<fdcc::ToolSample> samples = tilted(0.4);
  std::vector<double> q, w;
  for (const auto& s : samples) {
    q.insert(q.end(), s.orientation.begin(), s.orientation.end());
    w.insert(w.end(), s.wrench.begin(), s.wrench.end());
  }
  fdcc_tool_estimate e{};
  ASSERT_EQ(fdcc_identify_tool(q.data(), w.data(), samples.size(), kGravity.data(), &e), FDCC_OK)
      << fdcc_last_error();
  EXPECT_NEAR(e.mass, kMass, 1e-12);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(e.com[i], kCom[i], 1e-12) << i;
    EXPECT_NEAR(e.force_bias[i], kForceBias[i], 1e-11) << i;
    EXPECT_NEAR(e.torque_bias[i], kTorqueBias[i], 1e-12) << i;
  }
  EXPECT_LT(e.residual_force, 1e-11);
  EXPECT_LT(e.residual_torque, 1e-12);
  EXPECT_GT(e.condition, 1.0);
  EXPECT_LT(e.condition, 100.0);
  // The C++ wrapper: the same numbers.
  const fdcc_tool_estimate same = fdcc::identify_tool(samples);
  EXPECT_EQ(std::memcmp(&same, &e, sizeof e), 0);
}

TEST(ToolIdentification, RefusesTooFewOrTooAlikeOrientationsAndLeavesTheOutputAlone) {
  fdcc_tool_estimate e{};
  e.mass = 42.0;
  const std::vector<fdcc::ToolSample> nine = tilted(0.4);
  const std::vector<fdcc::ToolSample> two(nine.begin(), nine.begin() + 2);
  std::vector<double> q, w;
  for (const auto& s : two) {
    q.insert(q.end(), s.orientation.begin(), s.orientation.end());
    w.insert(w.end(), s.wrench.begin(), s.wrench.end());
  }
  EXPECT_EQ(fdcc_identify_tool(q.data(), w.data(), 2, kGravity.data(), &e), FDCC_ERR_POSES);
  EXPECT_NE(std::string(fdcc_last_error()).find("at least 3"), std::string::npos) << fdcc_last_error();
  EXPECT_EQ(fdcc_identify_tool(nullptr, nullptr, 0, kGravity.data(), &e), FDCC_ERR_POSES);
  EXPECT_EQ(e.mass, 42.0) << "untouched on failure";
  // Turning about the vertical only: the sensor weighs the same each time.
  std::vector<fdcc::ToolSample> yawed;
  for (int k = 0; k < 6; ++k) yawed.push_back(at(times(about({0, 0, 1}, k), about({1, 0, 0}, M_PI))));
  try {
    fdcc::identify_tool(yawed);
    ADD_FAILURE() << "too alike must throw";
  } catch (const fdcc::Error& err) {
    EXPECT_EQ(err.status(), FDCC_ERR_POSES);
    EXPECT_NE(std::string(err.what()).find("too alike"), std::string::npos) << err.what();
  }
  EXPECT_EQ(fdcc_identify_tool(q.data(), w.data(), 2, kGravity.data(), nullptr), FDCC_ERR_NULL);
  EXPECT_EQ(fdcc_identify_tool(q.data(), w.data(), 2, nullptr, &e), FDCC_ERR_NULL);
  EXPECT_EQ(fdcc_identify_tool(nullptr, w.data(), 2, kGravity.data(), &e), FDCC_ERR_NULL);
  std::vector<double> q9, w9;
  for (const auto& s : nine) {
    q9.insert(q9.end(), s.orientation.begin(), s.orientation.end());
    w9.insert(w9.end(), s.wrench.begin(), s.wrench.end());
  }
  w9[7] = NAN;
  EXPECT_EQ(fdcc_identify_tool(q9.data(), w9.data(), nine.size(), kGravity.data(), &e), FDCC_ERR_NON_FINITE);
  EXPECT_EQ(e.mass, 42.0);
}
