// identify_tool_test.cpp: the compliance controller's identify_tool service
// (std_srvs/Trigger) in a host doing what controller_manager does, under a
// real roscore: a UR10 whose wrist sensor (a ros_control handle) weighs a
// known tool, with offsets and 0.1 N of noise. The call turns the wrist
// within tool_identification/speed and the workspace box, returns the tool
// as YAML (mass within 2 %, centre of mass within 2 mm), applies tool/*
// live (the parameter server says so) and tares: a wrist turned afterwards
// reads less than 0.5 N on measured_wrench.
#include <controller_interface/controller_base.h>
#include <gtest/gtest.h>
#include <pluginlib/class_loader.hpp>
#include <std_srvs/Trigger.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <random>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include "controller_test_main.h"
#include "ros_test_support.h"
#include "sim_robot_hw.h"

using namespace fdcc_test;
using controller_interface::ControllerBase;

namespace {

ControllerLoader* g_loader = nullptr;
const std::string kNs = "/identify_tool_cell/cartesian_compliance_controller";
constexpr double kMass = 0.9;                // kg
constexpr Vec3 kCom{-0.015, 0.01, 0.07};     // m, in sensor_link
constexpr Vec3 kForceBias{-2.0, 0.8, 1.2};   // N
constexpr Vec3 kTorqueBias{0.03, -0.04, 0.02};
constexpr double kPeriod = 0.002;

Vec3 cross3(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

double angle_between(const double* a, const double* b) {
  const double d = std::abs(a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]);
  return 2.0 * std::acos(std::min(1.0, d));
}

double number_after(const std::string& text, const std::string& key) {
  std::smatch m;
  if (!std::regex_search(text, m, std::regex(key + ": (-?[0-9.]+)"))) return NAN;
  return std::stod(m[1]);
}

}  // namespace

TEST(IdentifyTool, TheServiceMeasuresAppliesAndTaresAKnownToolWithinItsSpeedAndTheBox) {
  std::string urdf;
  ASSERT_TRUE(ros::param::get("/robot_description", urdf));
  const fdcc::Model model = fdcc::Model::from_urdf(urdf, "base_link", "tcp");
  const std::vector<double> q0 = ur10_start();
  const fdcc_pose start = model.forward_kinematics(q0);
  const char* axes[3] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {  // the box: 5 cm about the start
    ros::param::set(kNs + "/workspace/min_" + axes[i], start.position[i] - 0.05);
    ros::param::set(kNs + "/workspace/max_" + axes[i], start.position[i] + 0.05);
  }
  ros::param::set(kNs + "/workspace/enabled", true);
  SimRobotHW hw(model.joint_names(), q0, 0.005, "sensor_link");
  std::shared_ptr<ControllerBase> c =
      g_loader->createSharedInstance("fdcc_controllers/CartesianComplianceController");
  ros::NodeHandle root, nh(kNs);
  ControllerBase::ClaimedResources claims;
  ASSERT_TRUE(c->initRequest(&hw, root, nh, claims)) << "init failed: see the log above";
  ASSERT_TRUE(c->startRequest(ros::Time::now()));

  // The cell at 500 Hz: the sensor weighs the tool at the measured joints.
  std::atomic<bool> stop{false};
  std::mutex mutex;
  double fastest_turn = 0.0, farthest = 0.0;
  std::thread cell([&] {
    std::mt19937 rng(11);
    std::normal_distribution<double> noise(0.0, 0.1);
    fdcc_pose was = model.link_pose("sensor_link", hw.q);
    auto next = std::chrono::steady_clock::now();
    while (!stop) {
      const fdcc_pose sensor = model.link_pose("sensor_link", hw.q);
      const Vec3 down{0.0, 0.0, -9.81 * kMass};
      const Vec3 weight{dot(axis(sensor, 0), down), dot(axis(sensor, 1), down), dot(axis(sensor, 2), down)};
      const Vec3 moment = cross3(kCom, weight);
      for (int i = 0; i < 3; ++i) {
        hw.force[i] = weight[i] + kForceBias[i] + noise(rng);
        hw.torque[i] = moment[i] + kTorqueBias[i] + 0.01 * noise(rng);
      }
      c->updateRequest(ros::Time::now(), ros::Duration(kPeriod));
      hw.step(kPeriod, false);
      const fdcc_pose tool = model.forward_kinematics(hw.q);
      {
        std::lock_guard<std::mutex> lock(mutex);
        fastest_turn = std::max(fastest_turn, angle_between(was.orientation, sensor.orientation) / kPeriod);
        for (int i = 0; i < 3; ++i) farthest = std::max(farthest, std::abs(tool.position[i] - start.position[i]));
      }
      was = sensor;
      next += std::chrono::microseconds(2000);
      std::this_thread::sleep_until(next);
    }
  });

  std_srvs::Trigger call;
  ASSERT_TRUE(ros::service::waitForService(kNs + "/identify_tool", 5000));
  ASSERT_TRUE(ros::service::call(kNs + "/identify_tool", call));
  EXPECT_TRUE(call.response.success) << call.response.message;
  const std::string& yaml = call.response.message;
  std::printf("identify_tool answered:\n%s", yaml.c_str());
  EXPECT_NEAR(number_after(yaml, "mass"), kMass, 0.02 * kMass) << yaml;
  EXPECT_NEAR(number_after(yaml, "com_x"), kCom[0], 2e-3) << yaml;
  EXPECT_NEAR(number_after(yaml, "com_y"), kCom[1], 2e-3) << yaml;
  EXPECT_NEAR(number_after(yaml, "com_z"), kCom[2], 2e-3) << yaml;
  {
    std::lock_guard<std::mutex> lock(mutex);
    EXPECT_LT(fastest_turn, 1.1 * 0.8) << "no faster than tool_identification/speed";
    EXPECT_GT(fastest_turn, 0.1) << "it turned the wrist";
    EXPECT_LT(farthest, 0.05 + 1e-4) << "inside the workspace box";
  }
  double applied = 0.0;
  ASSERT_TRUE(ros::param::get(kNs + "/tool/mass", applied)) << "tool/* applied live, on the parameter server";
  EXPECT_NEAR(applied, number_after(yaml, "mass"), 1e-3);

  // A wrist turned 0.35 rad after it reads (compensated, tared) < 0.5 N.
  std::vector<Vec3> forces;
  ros::Subscriber sub = nh.subscribe<geometry_msgs::WrenchStamped>(
      "measured_wrench", 100, [&](const geometry_msgs::WrenchStamped::ConstPtr& m) {
        std::lock_guard<std::mutex> lock(mutex);
        const auto& f = m->wrench.force;
        forces.push_back({f.x, f.y, f.z});
      });
  fdcc_pose turned = start;
  const double h = 0.35 / 2;  // about the base's y
  const double* o = start.orientation;
  turned.orientation[0] = std::cos(h) * o[0] + std::sin(h) * o[2];
  turned.orientation[1] = std::cos(h) * o[1] + std::sin(h) * o[3];
  turned.orientation[2] = std::cos(h) * o[2] - std::sin(h) * o[0];
  turned.orientation[3] = std::cos(h) * o[3] - std::sin(h) * o[1];
  ros::Publisher pub = nh.advertise<geometry_msgs::PoseStamped>("target_frame", 1, true);
  pub.publish(pose_msg(turned, "base_link"));
  std::this_thread::sleep_for(std::chrono::milliseconds(2500));
  {
    std::lock_guard<std::mutex> lock(mutex);
    forces.clear();
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  stop = true;
  cell.join();
  const fdcc_pose now = model.forward_kinematics(hw.q);
  EXPECT_GT(angle_between(now.orientation, start.orientation), 0.3) << "the wrist turned";
  std::lock_guard<std::mutex> lock(mutex);
  ASSERT_FALSE(forces.empty()) << "measured_wrench";
  // The mean over 0.5 s: what is left of the weight (each reading has the
  // sensor's 0.1 N of noise on every axis besides).
  Vec3 mean{0.0, 0.0, 0.0};
  for (const Vec3& f : forces) {
    for (int i = 0; i < 3; ++i) mean[i] += f[i] / static_cast<double>(forces.size());
  }
  EXPECT_LT(norm(mean), 0.5) << "the tool's weight is compensated after the turn";
  std::printf("identify_tool: after a 0.35 rad turn measured_wrench reads %.3f N (the mean of %zu)\n", norm(mean),
              forces.size());
  c->stopRequest(ros::Time::now());
}

int main(int argc, char** argv) { return run_controller_tests(argc, argv, "identify_tool_test", 200.0, g_loader); }
