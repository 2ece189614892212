// presets_test.cpp: each driver preset of cpp/fdcc_controllers/config
// (loaded by presets.test into a namespace of its own, with a URDF built
// from the arm's published kinematics under the description package's
// link and joint names) comes up on that driver's names: every FDCC
// controller of the file initialises on a simulated RobotHW that offers
// what the driver offers (its joint names, a position interface, its
// force-torque handle and frame), and each has a compliance controller.
// That its launch file brings that controller up through a spawner and
// moves the tool is spawner_test.cpp's (spawner.test.in).
#include <controller_interface/controller_base.h>
#include <gtest/gtest.h>
#include <pluginlib/class_loader.hpp>

#include <memory>
#include <string>
#include <vector>

#include "controller_test_main.h"
#include "ros_test_support.h"
#include "sim_robot_hw.h"

using namespace fdcc_test;
using controller_interface::ControllerBase;

namespace {

ControllerLoader* g_loader = nullptr;

/// What presets.test says of a preset (its namespace's `test/` keys): the
/// arm's start posture, the sensor handle and its frame.
struct Preset {
  std::string ns;
  std::vector<double> q0;
  std::string handle, handle_frame;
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

}  // namespace

TEST(Presets, EveryControllerOfEachComesUpOnItsDriversNames) {
  const std::vector<Preset> all = presets();
  ASSERT_GE(all.size(), 5u) << "UR e-series, UR CB3, KUKA RSI, ABB EGM, the template";
  for (const Preset& p : all) {
    SCOPED_TRACE(p.ns);
    const auto found = controllers(p.ns);
    ASSERT_FALSE(found.empty()) << "no FDCC controller in " << p.ns;
    std::string urdf;
    ASSERT_TRUE(ros::param::get(p.ns + "/robot_description", urdf));
    bool has_compliance = false;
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
      if (type == "fdcc_controllers/CartesianComplianceController") has_compliance = true;
    }
    EXPECT_TRUE(has_compliance) << "each preset has a compliance controller";
  }
}

int main(int argc, char** argv) { return run_controller_tests(argc, argv, "presets_test", 200.0, g_loader); }
