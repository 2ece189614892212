// presets_test.cpp: each driver preset of cpp/fdcc_controllers/config
// (loaded by presets.test into a namespace of its own, with a URDF built
// from the arm's published kinematics under the description package's
// link and joint names) comes up on that driver's names: every FDCC
// controller of the file initialises on a simulated RobotHW that offers
// what the driver offers (its joint names, a position interface, its
// force-torque handle and frame), and the compliance controller moves the
// tool to a 20 mm target within the preset's first-run speed cap.
#include <controller_interface/controller_base.h>
#include <gtest/gtest.h>
#include <pluginlib/class_loader.hpp>

#include <chrono>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "ros_test_support.h"
#include "sim_robot_hw.h"

using namespace fdcc_test;
using controller_interface::ControllerBase;

namespace {

pluginlib::ClassLoader<ControllerBase>* g_loader = nullptr;

/// What presets.test says of a preset (its namespace's `test/` keys): the
/// arm's start posture, the sensor handle's frame, the rate.
struct Preset {
  std::string ns;
  std::vector<double> q0;
  std::string handle, handle_frame;
  double rate = 125.0;
};

std::vector<Preset> presets() {
  std::vector<std::string> names;
  EXPECT_TRUE(ros::param::get("/presets", names)) << "presets.test lists the presets in /presets";
  std::vector<Preset> out;
  for (const std::string& n : names) {
    Preset p;
    p.ns = "/" + n;
    EXPECT_TRUE(ros::param::get(p.ns + "/test/q0", p.q0)) << n;
    ros::param::get(p.ns + "/test/handle", p.handle);
    ros::param::get(p.ns + "/test/handle_frame", p.handle_frame);
    EXPECT_TRUE(ros::param::get(p.ns + "/test/rate", p.rate)) << n;
    out.push_back(p);
  }
  return out;
}

/// The FDCC controllers of a preset's namespace: (name, type).
std::vector<std::pair<std::string, std::string>> controllers(const std::string& ns) {
  XmlRpc::XmlRpcValue all;
  std::vector<std::pair<std::string, std::string>> out;
  if (!ros::param::get(ns, all) || all.getType() != XmlRpc::XmlRpcValue::TypeStruct) return out;
  for (auto& [name, value] : all) {
    if (value.getType() == XmlRpc::XmlRpcValue::TypeStruct && value.hasMember("type")) {
      const std::string type = static_cast<std::string>(value["type"]);
      if (type.rfind("fdcc_controllers/", 0) == 0) out.emplace_back(name, type);
    }
  }
  return out;
}

double max_change(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, std::abs(a[i] - b[i]));
  return m;
}

}  // namespace

TEST(Presets, EachComesUpOnItsDriversNamesAndReachesA20mmTarget) {
  const std::vector<Preset> all = presets();
  ASSERT_GE(all.size(), 5u) << "UR e-series, UR CB3, KUKA RSI, ABB EGM, the template";
  for (const Preset& p : all) {
    SCOPED_TRACE(p.ns);
    const auto found = controllers(p.ns);
    ASSERT_FALSE(found.empty()) << "no FDCC controller in " << p.ns;
    std::string urdf;
    ASSERT_TRUE(ros::param::get(p.ns + "/robot_description", urdf));
    bool moved = false;
    for (const auto& [name, type] : found) {
      SCOPED_TRACE(name);
      const std::string cns = p.ns + "/" + name;
      std::vector<std::string> joints;
      ASSERT_TRUE(ros::param::get(cns + "/joints", joints));
      std::string base, tip;
      ASSERT_TRUE(ros::param::get(cns + "/robot_base_link", base));
      ASSERT_TRUE(ros::param::get(cns + "/end_effector_link", tip));
      // The model the test judges by: the chain's own joint order.
      const fdcc::Model model = fdcc::Model::from_urdf(urdf, base, tip);
      ASSERT_EQ(model.joint_names(), joints) << "the preset lists the chain's joints in the URDF's order";
      SimRobotHW hw(joints, p.q0, 0.01, p.handle_frame.empty() ? "none" : p.handle_frame, !p.handle.empty(),
                    p.handle.empty() ? "wrench" : p.handle);
      std::shared_ptr<ControllerBase> c = g_loader->createSharedInstance(type);
      ros::NodeHandle root, nh(cns);
      ControllerBase::ClaimedResources claims;
      ASSERT_TRUE(c->initRequest(&hw, root, nh, claims)) << "init failed: see the log above";
      if (type != "fdcc_controllers/CartesianComplianceController") continue;
      // A 20 mm target along the base's x from where the tool is.
      ASSERT_TRUE(c->startRequest(ros::Time::now()));
      const fdcc_pose start = model.forward_kinematics(hw.q);
      fdcc_pose target = start;
      target.position[0] += 0.02;
      std::string topic = "target_frame";
      ros::param::get(cns + "/target_frame_topic", topic);
      ros::Publisher pub = nh.advertise<geometry_msgs::PoseStamped>(topic, 1, true);
      pub.publish(pose_msg(target, base));
      ASSERT_TRUE(wait_for([&] { return pub.getNumSubscribers() > 0; }, 5.0));
      const double dt = 1.0 / p.rate;
      double linear_cap = 0.0;
      ASSERT_TRUE(ros::param::get(cns + "/limits/linear_velocity", linear_cap));
      double fastest = 0.0;
      std::vector<double> before = hw.q;
      auto next = std::chrono::steady_clock::now();
      for (int i = 0; i < static_cast<int>(4.0 / dt); ++i) {
        const fdcc_pose was = model.forward_kinematics(hw.q);
        c->updateRequest(ros::Time::now(), ros::Duration(dt));
        hw.step(dt, false);
        const fdcc_pose now = model.forward_kinematics(hw.q);
        fastest = std::max(fastest, norm(sub(position(now), position(was))) / dt);
        next += std::chrono::microseconds(static_cast<long>(dt * 1e6));
        std::this_thread::sleep_until(next);
      }
      const double off = norm(sub(position(model.forward_kinematics(hw.q)), position(target)));
      EXPECT_LT(off, 0.5e-3) << "the 20 mm target, " << off * 1e3 << " mm off";
      EXPECT_LT(fastest, 1.05 * linear_cap) << "the first-run speed cap";
      EXPECT_GT(max_change(before, hw.q), 1e-3) << "the arm moved";
      c->stopRequest(ros::Time::now());
      moved = true;
    }
    EXPECT_TRUE(moved) << "each preset has a compliance controller";
  }
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "presets_test");
  HangWatch watch(200.0, {});
  ros::AsyncSpinner spinner(2);
  spinner.start();
  int result = 1;
  {
    pluginlib::ClassLoader<ControllerBase> loader("controller_interface", "controller_interface::ControllerBase");
    g_loader = &loader;
    result = RUN_ALL_TESTS();
    g_loader = nullptr;
  }
  spinner.stop();
  return result;
}
