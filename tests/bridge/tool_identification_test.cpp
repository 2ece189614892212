// The bridge's tool identification (cpp/fdcc_bridge/tool_identification.h)
// on a simulated UR10 without ROS: a known tool below a sensor with offsets
// and 0.1 N of noise, the arm following its commands with a servo lag in a
// real-time thread. The fit is judged against the tool the simulation
// weighs (mass within 2 %, centre of mass within 2 mm), the motion against
// the settings (turn rate, the box), and the compensated reading after a
// reorientation against zero.
#include <fdcc_bridge/joint_order.h>
#include <fdcc_bridge/realtime_core.h>
#include <fdcc_bridge/tool_identification.h>
#include <gtest/gtest.h>

#include "ur10.h"

#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <fstream>
#include <mutex>
#include <random>
#include <sstream>
#include <thread>
#include <vector>

namespace {

using fdcc_bridge::JointOrder;
using fdcc_bridge::RealtimeCore;
using Vec3 = std::array<double, 3>;

constexpr double kMass = 1.3;                   // kg
constexpr Vec3 kCom{0.012, -0.018, 0.064};      // m, in sensor_link
constexpr Vec3 kForceBias{1.5, -0.7, 2.0};      // N
constexpr Vec3 kTorqueBias{0.05, 0.02, -0.03};  // N m
constexpr Vec3 kGravity{0.0, 0.0, -9.81};
constexpr double kPeriod = 0.002;  // s: 500 Hz
constexpr double kLag = 0.005;     // s: the joint servos' time constant

Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

/// v in the frame of orientation q (x, y, z, w): R^T v.
Vec3 into(const double* q, const Vec3& v) {
  const double x = q[0], y = q[1], z = q[2], w = q[3];
  const double r[9] = {1 - 2 * (y * y + z * z), 2 * (x * y - w * z),     2 * (x * z + w * y),
                       2 * (x * y + w * z),     1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
                       2 * (x * z - w * y),     2 * (y * z + w * x),     1 - 2 * (x * x + y * y)};
  return {r[0] * v[0] + r[3] * v[1] + r[6] * v[2], r[1] * v[0] + r[4] * v[1] + r[7] * v[2],
          r[2] * v[0] + r[5] * v[1] + r[8] * v[2]};
}

double angle_between(const double* a, const double* b) {
  const double d = std::abs(a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]);
  return 2.0 * std::acos(std::min(1.0, d));
}

/// tool_identification/* for a test.
fdcc_bridge::ToolIdentificationSettings settings(double angle, double speed, std::size_t poses, double window_s) {
  fdcc_bridge::ToolIdentificationSettings s;
  s.angle = angle;
  s.speed = speed;
  s.poses = poses;
  s.window_s = window_s;
  return s;
}

class ToolIdentification : public ::testing::Test {
 protected:
  void SetUp() override {
    model_ = std::make_unique<fdcc::Model>(fdcc_bridge_test::ur10());
    fdcc_params p = fdcc::default_params();
    p.max_cartesian_velocity[0] = 0.1;  // caps: m/s, rad/s
    p.max_cartesian_velocity[1] = 1.0;
    // A stiffer wrist than the presets' (30 N m/rad, 75 N m s/rad: D/K of
    // 2.5 s, so that each orientation takes seconds to creep to): D/K 0.2 s.
    for (int i = 3; i < 6; ++i) {
      p.stiffness[i] = 300.0;
      p.damping[i] = 60.0;
    }
    q_ = {0.3, -1.3, 1.7, -1.9, -1.57, 0.4};
    start_ = model_->forward_kinematics(q_);
    // The box: 5 cm about the start on every axis.
    p.workspace_enabled = 1;
    for (int i = 0; i < 3; ++i) {
      p.workspace_min[i] = start_.position[i] - 0.05;
      p.workspace_max[i] = start_.position[i] + 0.05;
    }
    params_ = p;
    ctrl_ = std::make_unique<fdcc::Controller>(*model_, "tcp", "sensor_link", p);
    core_.bind(ctrl_.get(), JointOrder(model_->joint_names(), model_->joint_names()), true);
    core_.sensor().configure(0.1, true);
    ASSERT_EQ(core_.start(q_.data()), FDCC_OK);
    rt_ = std::thread([this] { loop(); });
  }

  void TearDown() override {
    stop_ = true;
    rt_.join();
  }

  /// The arm and its sensor at 500 Hz, in real time.
  void loop() {
    std::mt19937 rng(7);
    std::normal_distribution<double> noise(0.0, 0.1);
    std::vector<double> cmd(6), q = q_;
    double t = 0.0;
    auto next = std::chrono::steady_clock::now();
    fdcc_pose was = model_->link_pose("sensor_link", q);
    while (!stop_) {
      const fdcc_pose sensor = model_->link_pose("sensor_link", q);
      const Vec3 weight = into(sensor.orientation, {kMass * kGravity[0], kMass * kGravity[1], kMass * kGravity[2]});
      const Vec3 moment = cross(kCom, weight);
      fdcc_wrench w{};
      for (int i = 0; i < 3; ++i) {
        w.force[i] = weight[i] + kForceBias[i] + noise(rng);
        w.torque[i] = moment[i] + kTorqueBias[i] + 0.01 * noise(rng);
      }
      core_.sensor().push(w, t);
      core_.update(t, q.data(), kPeriod, cmd.data(), nullptr);
      for (int j = 0; j < 6; ++j) q[j] += (cmd[j] - q[j]) * (1.0 - std::exp(-kPeriod / kLag));
      const fdcc_pose tool = model_->forward_kinematics(q);
      {
        std::lock_guard<std::mutex> lock(mutex_);
        fastest_turn_ = std::max(fastest_turn_, angle_between(was.orientation, sensor.orientation) / kPeriod);
        for (int i = 0; i < 3; ++i) farthest_ = std::max(farthest_, std::abs(tool.position[i] - start_.position[i]));
        q_now_ = q;
      }
      was = sensor;
      t += kPeriod;
      next += std::chrono::microseconds(2000);
      std::this_thread::sleep_until(next);
    }
  }

  std::unique_ptr<fdcc::Model> model_;
  std::unique_ptr<fdcc::Controller> ctrl_;
  fdcc_params params_{};
  RealtimeCore core_;
  std::vector<double> q_;
  fdcc_pose start_{};
  std::thread rt_;
  std::atomic<bool> stop_{false};
  std::mutex mutex_;
  double fastest_turn_ = 0.0, farthest_ = 0.0;
  std::vector<double> q_now_;
};

TEST_F(ToolIdentification, AKnownToolIsMeasuredWithinItsSpeedAndTheBoxAndThenCompensated) {
  // A wrong tool configured and the sensor tared with it: while the wrist
  // turns, its compensation would push the tool about unless the sensor is
  // muted in the engine.
  params_.tool_mass = 0.5;
  params_.tool_com[2] = 0.02;
  core_.post_params(params_, fdcc_bridge::ExtraParams{});
  ASSERT_EQ(core_.tare(2.0), RealtimeCore::Tare::kDone);
  const fdcc_bridge::ToolIdentificationSettings s = settings(0.4, 0.8, 5, 0.2);
  const std::atomic<bool> cancel{false};
  const fdcc_bridge::ToolIdentificationOutcome out =
      fdcc_bridge::identify_tool(core_, *model_, "sensor_link", kGravity, s, cancel);
  ASSERT_TRUE(out.ok) << out.why;
  EXPECT_EQ(out.samples, 5u);
  EXPECT_NEAR(out.estimate.mass, kMass, 0.02 * kMass);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(out.estimate.com[i], kCom[i], 2e-3) << "com " << i;
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(out.estimate.force_bias[i], kForceBias[i], 0.05) << "force bias " << i;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    EXPECT_LT(fastest_turn_, 1.1 * s.speed) << "the sensor turns no faster than tool_identification/speed";
    EXPECT_LT(farthest_, 0.05 + 1e-4) << "the tool stays in the box";
    EXPECT_LT(farthest_, 2e-3) << "the tool's point held (no push from the wrong tool or the tare)";
    std::printf("tool identification: %.2f kg (%.2f), com [%.4f %.4f %.4f] m, in %.1f s; turned at most %.3f rad/s "
                "(%.2f), %.2f mm from the start\n",
                out.estimate.mass, kMass, out.estimate.com[0], out.estimate.com[1], out.estimate.com[2], out.seconds,
                fastest_turn_, s.speed, farthest_ * 1e3);
  }
  // Back at the start (within the servo's rest), the target there.
  std::vector<double> q;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    q = q_now_;
  }
  const fdcc_pose back = model_->forward_kinematics(q);
  EXPECT_LT(angle_between(back.orientation, start_.orientation), 1e-2) << "it returns to the start";
  // Applied and tared, a wrist turned 0.35 rad reads (compensated) less than 0.5 N.
  // (Posted: the real-time thread takes them, and the tare, in its next update.)
  params_.tool_mass = out.estimate.mass;
  std::copy(out.estimate.com, out.estimate.com + 3, params_.tool_com);
  core_.post_params(params_, fdcc_bridge::ExtraParams{});
  ASSERT_EQ(core_.tare(2.0), RealtimeCore::Tare::kDone);
  fdcc_pose turned = back;
  const double half = 0.35 / 2;
  const double tilt[4] = {std::sin(half), 0.0, 0.0, std::cos(half)};  // about the base's x
  const double* o = back.orientation;
  turned.orientation[0] = tilt[3] * o[0] + tilt[0] * o[3] + tilt[1] * o[2] - tilt[2] * o[1];
  turned.orientation[1] = tilt[3] * o[1] - tilt[0] * o[2] + tilt[1] * o[3] + tilt[2] * o[0];
  turned.orientation[2] = tilt[3] * o[2] + tilt[0] * o[1] - tilt[1] * o[0] + tilt[2] * o[3];
  turned.orientation[3] = tilt[3] * o[3] - tilt[0] * o[0] - tilt[1] * o[1] - tilt[2] * o[2];
  core_.post_target_pose(turned);
  std::this_thread::sleep_for(std::chrono::milliseconds(2500));
  fdcc_state state{};
  ASSERT_TRUE(core_.take_state(state));
  const double residual = std::hypot(state.sensor_wrench[0], state.sensor_wrench[1], state.sensor_wrench[2]);
  EXPECT_LT(residual, 0.5) << "the reoriented tool's weight is compensated";
}

TEST_F(ToolIdentification, OrientationsTooAlikeAreRefusedSayingSoAndTheToolComesBack) {
  // A fifth of a degree: noise, not a tilt.
  const fdcc_bridge::ToolIdentificationSettings s = settings(0.003, 0.4, 4, 0.2);
  const std::atomic<bool> cancel{false};
  const fdcc_bridge::ToolIdentificationOutcome out =
      fdcc_bridge::identify_tool(core_, *model_, "sensor_link", kGravity, s, cancel);
  EXPECT_FALSE(out.ok);
  EXPECT_NE(out.why.find("too alike"), std::string::npos) << out.why;
  EXPECT_EQ(core_.tare(1.0), RealtimeCore::Tare::kDone) << "the sensor is the engine's again";
}

TEST_F(ToolIdentification, ALostSensorEndsItAndTheControllerHolds) {
  const fdcc_bridge::ToolIdentificationSettings s = settings(0.4, 0.4, 5, 0.5);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // the sensor has spoken
  stop_ = true;  // the arm (and its sensor) stop: the reading goes stale
  rt_.join();
  stop_ = false;
  rt_ = std::thread([this] {
    std::vector<double> cmd(6), q = q_;
    for (double t = 0.0; !stop_; t += kPeriod) {  // updates without readings
      core_.update(10.0 + t, q.data(), kPeriod, cmd.data(), nullptr);
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
  });
  const std::atomic<bool> cancel{false};
  const fdcc_bridge::ToolIdentificationOutcome out =
      fdcc_bridge::identify_tool(core_, *model_, "sensor_link", kGravity, s, cancel);
  EXPECT_FALSE(out.ok);
  EXPECT_NE(out.why.find("the sensor was lost"), std::string::npos) << out.why;
  EXPECT_TRUE(core_.health().holding) << "the engine holds";
}

}  // namespace
