// spawner_test.cpp: a driver preset's launch file run for real
// (spawner.test, one per preset). sim_driver is the driver: a simulated arm
// with a controller manager in the driver's namespace, its own joint
// controller running (as the driver's bring-up starts it). The preset's
// launch file loads the FDCC YAML there and its spawner loads the controller
// stopped. This test then runs docs/drivers.md's switch_controller command
// for that driver as written (rosservice), checks that the FDCC controller
// runs and the driver's controller stopped, and sends a 20 mm target: the
// tool, from the driver's joint_states, reaches it within the preset's
// first-run speed cap.
#include <controller_manager_msgs/ListControllers.h>
#include <gtest/gtest.h>
#include <sensor_msgs/JointState.h>

#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <mutex>
#include <sstream>
#include <string>
#include <vector>

#include "ros_test_support.h"

using namespace fdcc_test;

namespace {

/// The manager's word on a controller: "" when it is not loaded.
std::string state_of(const std::string& ns, const std::string& name) {
  controller_manager_msgs::ListControllers list;
  if (!ros::service::call(ns + "controller_manager/list_controllers", list)) return "";
  for (const auto& c : list.response.controller) {
    if (c.name == name) return c.state;
  }
  return "";
}

/// docs/drivers.md's shell block that calls <ns>controller_manager/switch_controller
/// and stops `stop` (the driver's controller; "" for none), with the line
/// continuations joined.
std::string documented_switch(const std::string& docs, const std::string& ns, const std::string& stop) {
  const std::string text = read_file(docs);
  const std::string call = "rosservice call " + ns + "controller_manager/switch_controller";
  const std::string stops = "stop_controllers: [" + stop + "]";
  for (std::size_t at = text.find("```sh\n"); at != std::string::npos; at = text.find("```sh\n", at + 1)) {
    const std::size_t end = text.find("```", at + 6);
    std::string block = text.substr(at + 6, end - at - 6);
    if (block.find(call) == std::string::npos || block.find(stops) == std::string::npos) continue;
    for (std::size_t c = block.find("\\\n"); c != std::string::npos; c = block.find("\\\n")) block.replace(c, 2, " ");
    while (!block.empty() && std::isspace(static_cast<unsigned char>(block.back()))) block.pop_back();
    return block;
  }
  return "";
}

}  // namespace

TEST(Spawner, ThePresetsLaunchFileBringsItsControllerUpAndTheDocumentedSwitchHandsItTheArm) {
  ros::NodeHandle pnh("~");
  std::string ns, controller, driver_controller, docs;
  ASSERT_TRUE(pnh.getParam("ns", ns) && pnh.getParam("controller", controller) && pnh.getParam("docs", docs));
  pnh.getParam("driver_controller", driver_controller);
  if (ns.back() != '/') ns += "/";
  // The spawner of the preset's launch file loads the controller, stopped.
  ASSERT_TRUE(wait_for([&] { return !state_of(ns, controller).empty(); }, 60.0))
      << controller << " never loaded into " << ns << "controller_manager";
  EXPECT_NE(state_of(ns, controller), "running") << "the preset loads it stopped";
  if (!driver_controller.empty()) {
    ASSERT_TRUE(wait_for([&] { return state_of(ns, driver_controller) == "running"; }, 30.0));
  }

  const std::string cns = ns + controller;
  std::vector<std::string> joints;
  std::string base, tip, urdf;
  ASSERT_TRUE(ros::param::get(cns + "/joints", joints));
  ASSERT_TRUE(ros::param::get(cns + "/robot_base_link", base));
  ASSERT_TRUE(ros::param::get(cns + "/end_effector_link", tip));
  ASSERT_TRUE(ros::param::get("/robot_description", urdf)) << "the driver's description, at the root as its bring-up loads it";
  const fdcc::Model model = fdcc::Model::from_urdf(urdf, base, tip);
  std::mutex mutex;
  std::vector<double> q;
  double fastest = 0.0, stamp = 0.0;
  fdcc_pose last{};
  ros::NodeHandle nh(ns);
  ros::Subscriber states = nh.subscribe<sensor_msgs::JointState>(
      "joint_states", 10, [&](const sensor_msgs::JointState::ConstPtr& msg) {
        std::vector<double> now;
        for (const std::string& j : model.joint_names()) {
          for (std::size_t i = 0; i < msg->name.size(); ++i) {
            if (msg->name[i] == j) now.push_back(msg->position[i]);
          }
        }
        if (now.size() != model.joint_names().size()) return;
        const fdcc_pose pose = model.forward_kinematics(now);
        std::lock_guard<std::mutex> lock(mutex);
        const double t = msg->header.stamp.toSec();
        if (!q.empty() && t > stamp) fastest = std::max(fastest, norm(sub(position(pose), position(last))) / (t - stamp));
        q = now;
        last = pose;
        stamp = t;
      });
  ASSERT_TRUE(wait_for([&] { std::lock_guard<std::mutex> lock(mutex); return !q.empty(); }, 10.0));

  // docs/drivers.md's command, as a user types it.
  const std::string command = documented_switch(docs, ns, driver_controller);
  ASSERT_FALSE(command.empty()) << "docs/drivers.md has no switch_controller call on " << ns
                                << "controller_manager stopping [" << driver_controller << "]";
  ASSERT_EQ(std::system(("set -e; " + command + " | grep -q 'ok: True'").c_str()), 0) << command;
  EXPECT_EQ(state_of(ns, controller), "running");
  if (!driver_controller.empty()) {
    EXPECT_EQ(state_of(ns, driver_controller), "stopped");
  }

  // A 20 mm target along the base's x from where the tool is.
  fdcc_pose start;
  {
    std::lock_guard<std::mutex> lock(mutex);
    start = last;
    fastest = 0.0;
  }
  fdcc_pose target = start;
  target.position[0] += 0.02;
  std::string topic = "target_frame";
  ros::param::get(cns + "/target_frame_topic", topic);
  ros::NodeHandle cnh(cns);
  ros::Publisher pub = cnh.advertise<geometry_msgs::PoseStamped>(topic, 1, true);
  pub.publish(pose_msg(target, base));
  const auto off = [&] {
    std::lock_guard<std::mutex> lock(mutex);
    return norm(sub(position(last), position(target)));
  };
  const ros::WallTime sent = ros::WallTime::now();
  EXPECT_TRUE(wait_for([&] { return off() < 0.5e-3; }, 6.0)) << "the 20 mm target, " << off() * 1e3 << " mm off";
  const double took = (ros::WallTime::now() - sent).toSec();
  double cap = 0.0;
  ASSERT_TRUE(ros::param::get(cns + "/limits/linear_velocity", cap));
  std::lock_guard<std::mutex> lock(mutex);
  EXPECT_LT(fastest, 1.05 * cap) << "the first-run speed cap";
  std::printf("spawner: %s in %s: the 20 mm target within 0.5 mm after %.2f s, at most %.3f m/s (cap %.2f)\n",
              controller.c_str(), ns.c_str(), took, fastest, cap);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "spawner_test");
  HangWatch watch(100.0, {});
  ros::AsyncSpinner spinner(2);
  spinner.start();
  const int result = RUN_ALL_TESTS();
  spinner.stop();
  return result;
}
