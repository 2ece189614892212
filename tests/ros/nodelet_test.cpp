// nodelet_test.cpp: fdcc_controllers/ComplianceNodelet running in a real
// nodelet manager (started by nodelet.test) and commanding
// fdcc_controllers/sim_robot.
// The test only talks ROS: it watches joint_states, commands and /rosout,
// publishes targets and sensor data, and calls the simulation's services and
// the manager's load service.
#include <diagnostic_msgs/DiagnosticArray.h>
#if FDCC_TRAJECTORY_ACTION
#include <actionlib/client/simple_action_client.h>
#include <control_msgs/FollowJointTrajectoryAction.h>
#endif
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/TwistStamped.h>
#include <geometry_msgs/WrenchStamped.h>
#include <gtest/gtest.h>
#include <nodelet/NodeletLoad.h>
#include <nodelet/NodeletUnload.h>
#include <rosgraph_msgs/Log.h>
#include <sensor_msgs/JointState.h>
#include <std_msgs/Float64MultiArray.h>
#include <std_srvs/SetBool.h>
#include <std_srvs/Trigger.h>
#include <trajectory_msgs/JointTrajectory.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <memory>

#include "fdcc_controllers/immediate_queue.h"
#include "ros_test_support.h"

using namespace fdcc_test;

namespace {

/// What the test observes of the running cell.
class Observer {
 public:
  Observer() {
    std::string urdf;
    ros::param::get("/robot_description", urdf);
    model_ = std::make_unique<fdcc::Model>(fdcc::Model::from_urdf(urdf, "base_link", "tcp"));
    joints_ = nh_.subscribe("/joint_states", 50, &Observer::on_joints, this);
    commands_ = nh_.subscribe("/fdcc/command", 50, &Observer::on_command, this);
    rosout_ = nh_.subscribe("/rosout", 200, &Observer::on_log, this);
  }

  std::vector<double> q() {
    std::lock_guard<std::mutex> lock(mutex_);
    return q_;
  }
  fdcc_pose tip() { return model_->forward_kinematics(q()); }
  fdcc_pose tip_at(const std::vector<double>& q) { return model_->forward_kinematics(q); }
  fdcc_pose link(const std::string& name) { return model_->link_pose(name, q()); }
  int commands() const { return commands_seen_.load(); }
  std::vector<double> last_command() {
    std::lock_guard<std::mutex> lock(mutex_);
    return last_command_;
  }
  /// How many /rosout messages so far contain needle.
  int times_said(const std::string& needle) {
    std::lock_guard<std::mutex> lock(mutex_);
    int n = 0;
    for (const auto& l : logs_) n += l.find(needle) != std::string::npos;
    return n;
  }
  bool said(const std::string& needle) { return times_said(needle) > 0; }
  std::string logs() {
    std::lock_guard<std::mutex> lock(mutex_);
    std::string out;
    for (const auto& l : logs_) out += l + "\n";
    return out;
  }
  std::function<void(const fdcc_pose&)> on_tip;

 private:
  void on_joints(const sensor_msgs::JointState::ConstPtr& msg) {
    std::vector<double> q(ur10_joints().size(), 0.0);
    for (std::size_t k = 0; k < q.size(); ++k) {
      for (std::size_t i = 0; i < msg->name.size(); ++i) {
        if (msg->name[i] == ur10_joints()[k]) q[k] = msg->position[i];
      }
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      q_ = q;
    }
    if (on_tip) on_tip(model_->forward_kinematics(q));
  }
  void on_command(const trajectory_msgs::JointTrajectory::ConstPtr& msg) {
    ASSERT_EQ(msg->points.size(), 1u);
    for (double v : msg->points[0].positions) ASSERT_TRUE(std::isfinite(v));
    std::lock_guard<std::mutex> lock(mutex_);
    last_command_ = msg->points[0].positions;
    ++commands_seen_;
  }
  void on_log(const rosgraph_msgs::Log::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    logs_.push_back(msg->name + ": " + msg->msg);
  }

  ros::NodeHandle nh_;
  std::unique_ptr<fdcc::Model> model_;
  std::mutex mutex_;
  std::vector<double> q_, last_command_;
  std::atomic<int> commands_seen_{0};
  std::vector<std::string> logs_;
  ros::Subscriber joints_, commands_, rosout_;
};

Observer* g_obs = nullptr;

void sleep_s(double s) { std::this_thread::sleep_for(std::chrono::duration<double>(s)); }

/// Publishes a sensor wrench (in sensor_link) at 100 Hz for seconds.
void push_for(ros::Publisher& pub, const Vec3& force, double seconds) {
  for (int i = 0; i < static_cast<int>(seconds * 100); ++i) {
    pub.publish(wrench_msg(force, {0, 0, 0}, "sensor_link"));
    sleep_s(0.01);
  }
}

bool set_pause(bool on) {
  std_srvs::SetBool srv;
  srv.request.data = on;
  return ros::service::call("/sim_robot/pause", srv) && srv.response.success;
}

}  // namespace

TEST(Nodelet, IsCommandingTheRobot) {
  // (Its start-up message may precede this test's /rosout subscription;
  // the outage test below checks the message on resumption.)
  ASSERT_TRUE(wait_for([] { return g_obs->commands() > 10; }, 20.0)) << g_obs->logs();
}

// The nodelet reports on /diagnostics as the controllers do: one status
// named after its namespace.
TEST(Nodelet, PublishesItsHealthOnDiagnostics) {
  ros::NodeHandle nh;
  std::mutex mutex;
  std::string summary;
  int level = -1;
  ros::Subscriber sub = nh.subscribe<diagnostic_msgs::DiagnosticArray>(
      "/diagnostics", 20, [&](const diagnostic_msgs::DiagnosticArray::ConstPtr& m) {
        for (const auto& s : m->status) {
          if (s.name.find("fdcc") == std::string::npos) continue;
          std::lock_guard<std::mutex> lock(mutex);
          summary = s.message;
          level = s.level;
        }
      });
  ASSERT_TRUE(wait_for(
      [&] {
        std::lock_guard<std::mutex> lock(mutex);
        return level >= 0;
      },
      10.0))
      << "no status of /fdcc on /diagnostics";
  std::lock_guard<std::mutex> lock(mutex);
  // No sensor has published yet (the sensor tests below do): a warning
  // that says so, not an error (nothing to hold).
  EXPECT_EQ(level, diagnostic_msgs::DiagnosticStatus::WARN) << summary;
  EXPECT_EQ(summary, "no sensor reading yet: a zero wrench");
}

#if FDCC_TRAJECTORY_ACTION
// follow_joint_trajectory on the nodelet, as MoveIt's controller manager
// sends a plan: positions, velocities and accelerations, the goal tolerance.
TEST(Nodelet, FollowsAJointTrajectoryGoalToSucceeded) {
  using Client = actionlib::SimpleActionClient<control_msgs::FollowJointTrajectoryAction>;
  Client client("/fdcc/follow_joint_trajectory", true);
  ASSERT_TRUE(client.waitForServer(ros::Duration(10.0)));
  const std::vector<double> q0 = g_obs->q();
  ASSERT_EQ(q0.size(), ur10_joints().size());
  control_msgs::FollowJointTrajectoryGoal goal;
  goal.trajectory.joint_names = ur10_joints();
  for (int k = 1; k <= 2; ++k) {
    trajectory_msgs::JointTrajectoryPoint p;
    p.positions = q0;
    p.positions[0] += 0.03 * k;
    p.velocities.assign(q0.size(), 0.0);
    p.velocities[0] = k == 1 ? 0.03 / 1.5 : 0.0;
    p.accelerations.assign(q0.size(), 0.0);
    p.time_from_start = ros::Duration(1.5 * k);
    goal.trajectory.points.push_back(p);
  }
  for (const std::string& j : ur10_joints()) {
    control_msgs::JointTolerance t;
    t.name = j;
    t.position = 0.005;
    goal.goal_tolerance.push_back(t);
  }
  client.sendGoal(goal);
  ASSERT_TRUE(client.waitForResult(ros::Duration(15.0)));
  EXPECT_EQ(client.getState(), actionlib::SimpleClientGoalState::SUCCEEDED) << client.getState().getText();
  const std::vector<double> q = g_obs->q();
  for (std::size_t j = 0; j < q.size(); ++j) EXPECT_NEAR(q[j], goal.trajectory.points.back().positions[j], 0.005) << j;
}
#endif

TEST(Nodelet, ReachesA50mmTargetWithoutOvershoot) {
  ros::NodeHandle nh;
  ros::Publisher pub = nh.advertise<geometry_msgs::PoseStamped>("/fdcc/target_frame", 1);
  ASSERT_TRUE(wait_for([&] { return pub.getNumSubscribers() > 0; }, 10.0));
  const fdcc_pose start = g_obs->tip();
  fdcc_pose target = start;
  target.position[0] += 0.05;
  std::mutex m;
  double progress_max = 0.0;
  g_obs->on_tip = [&](const fdcc_pose& tip) {
    std::lock_guard<std::mutex> lock(m);
    progress_max = std::max(progress_max, tip.position[0] - start.position[0]);
  };
  pub.publish(pose_msg(target, "base_link"));
  sleep_s(4.0);
  g_obs->on_tip = nullptr;
  EXPECT_LT(norm(sub(position(g_obs->tip()), position(target))), 0.5e-3);
  std::lock_guard<std::mutex> lock(m);
  EXPECT_LT(progress_max, 0.05 + 0.2e-3) << "overshoot (m)";
}

/// Zero readings at 100 Hz on the nodelet's sensor topic from a thread of
/// its own, for the tests after the sensor's loss (a sensor that went
/// silent holds the nodelet until it is back).
class SensorHeartbeat {
 public:
  explicit SensorHeartbeat(ros::Publisher pub) : pub_(std::move(pub)), thread_([this] {
      while (running_) {
        pub_.publish(wrench_msg({0, 0, 1e-6 * (beats_++ % 2)}, {0, 0, 0}, "sensor_link"));
        sleep_s(0.01);
      }
    }) {}
  ~SensorHeartbeat() {
    running_ = false;
    thread_.join();
  }

 private:
  ros::Publisher pub_;
  std::atomic<bool> running_{true};
  int beats_ = 0;
  std::thread thread_;
};
std::unique_ptr<SensorHeartbeat> g_heartbeat;

/// Another process, ended (SIGINT, then waited for) however the test leaves
/// its scope.
struct Child {
  pid_t pid;
  ~Child() {
    if (pid > 0) {
      kill(pid, SIGINT);
      waitpid(pid, nullptr, 0);
    }
  }
};

TEST(Nodelet, ASensorPushDeflectsByForceOverStiffnessAndALostSensorHolds) {
  ros::NodeHandle nh;
  ros::Publisher pub = nh.advertise<geometry_msgs::WrenchStamped>("/fdcc/ft_sensor_wrench", 10);
  ASSERT_TRUE(wait_for([&] { return pub.getNumSubscribers() > 0; }, 10.0));
  const fdcc_pose rest = g_obs->tip();
  const Vec3 dir = axis(g_obs->link("sensor_link"), 2);
  const int lost_before = g_obs->times_said("no ft_sensor_wrench for more than 0.1 s: sensor lost");
  push_for(pub, {0, 0, 10.0}, 4.0);
  const double yielded = dot(sub(position(g_obs->tip()), position(rest)), dir);
  EXPECT_NEAR(yielded, 10.0 / 500.0, 0.3e-3) << "F / c";
  // The sensor goes silent mid-push: after ft_sensor_timeout it is lost and
  // the nodelet holds the tool where it is (it does not spring back).
  sleep_s(2.0);
  EXPECT_NEAR(dot(sub(position(g_obs->tip()), position(rest)), dir), yielded, 0.5e-3) << "held";
  EXPECT_GT(g_obs->times_said("no ft_sensor_wrench for more than 0.1 s: sensor lost"), lost_before) << g_obs->logs();
  // Back (zeros from now on): the hold lasts until a target arrives.
  g_heartbeat = std::make_unique<SensorHeartbeat>(pub);
  EXPECT_TRUE(wait_for([&] { return g_obs->said("ft_sensor_wrench is back"); }, 3.0)) << g_obs->logs();
  sleep_s(1.0);
  EXPECT_NEAR(dot(sub(position(g_obs->tip()), position(rest)), dir), yielded, 0.5e-3) << "held until a target";
  ros::Publisher target = nh.advertise<geometry_msgs::PoseStamped>("/fdcc/target_frame", 1, true);
  ASSERT_TRUE(wait_for([&] { return target.getNumSubscribers() > 0; }, 5.0));
  target.publish(pose_msg(rest, "base_link"));
  EXPECT_TRUE(wait_for([&] { return g_obs->said("the hold is over"); }, 3.0)) << g_obs->logs();
  sleep_s(3.0);
  EXPECT_LT(norm(sub(position(g_obs->tip()), position(rest))), 0.5e-3) << "back at the target";

  // A second publisher on the sensor's topic (another process): neither is
  // taken, the sensor is lost and the nodelet holds until one is left.
  const int lost = g_obs->times_said("sensor lost, holding");
  int back = 0;
  {
    Child second{fork()};
    if (second.pid == 0) {
      execlp("rostopic", "rostopic", "pub", "-r", "20", "/fdcc/ft_sensor_wrench", "geometry_msgs/WrenchStamped",
             "{header: {frame_id: sensor_link}}", static_cast<char*>(nullptr));
      _exit(127);
    }
    ASSERT_GT(second.pid, 0);
    EXPECT_TRUE(wait_for([&] { return g_obs->said("ft_sensor_wrench has 2 publishers"); }, 10.0)) << g_obs->logs();
    EXPECT_TRUE(wait_for([&] { return g_obs->times_said("sensor lost, holding") > lost; }, 3.0)) << g_obs->logs();
    back = g_obs->times_said("ft_sensor_wrench is back");
  }  // the second publisher ends
  EXPECT_TRUE(wait_for([&] { return g_obs->times_said("ft_sensor_wrench is back") > back; }, 5.0)) << g_obs->logs();
  const int over = g_obs->times_said("the hold is over");
  target.publish(pose_msg(rest, "base_link"));
  EXPECT_TRUE(wait_for([&] { return g_obs->times_said("the hold is over") > over; }, 3.0)) << g_obs->logs();
}

TEST(Nodelet, ATwistStreamMovesTheToolAtItsSpeedAndStopsWithTheStream) {
  ros::NodeHandle nh;
  ros::Publisher pub = nh.advertise<geometry_msgs::TwistStamped>("/fdcc/target_twist", 10);
  ASSERT_TRUE(wait_for([&] { return pub.getNumSubscribers() > 0; }, 10.0));
  std::mutex m;
  std::vector<std::pair<double, Vec3>> tips;  // (wall time, tool position)
  g_obs->on_tip = [&](const fdcc_pose& tip) {
    std::lock_guard<std::mutex> lock(m);
    tips.emplace_back(ros::WallTime::now().toSec(), position(tip));
  };
  const fdcc_pose start = g_obs->tip();
  geometry_msgs::TwistStamped msg;  // empty frame_id: base axes
  msg.twist.linear.y = 0.04;
  // 5 s of 40 mm/s at 50 Hz (the tool is 25 mm behind the target at this
  // speed with this damping, reached after ~3 s), then silence.
  const double first = ros::WallTime::now().toSec();
  double last = first;
  for (int i = 0; i < 250; ++i) {
    last = ros::WallTime::now().toSec();
    pub.publish(msg);
    sleep_s(0.02);
  }
  const double streamed = last - first;  // a little over 5 s of wall time
  ASSERT_LT(streamed, 6.0);
  {
    std::lock_guard<std::mutex> lock(m);
    ASSERT_GT(tips.size(), 200u);
    const auto& b = tips.back();
    auto a = tips.begin();
    while (a->first < b.first - 1.0) ++a;
    const double speed = (b.second[1] - a->second[1]) / (b.first - a->first);
    EXPECT_NEAR(speed, 0.04, 0.02 * 0.04) << "tool speed over the last second (m/s)";
  }
  g_obs->on_tip = nullptr;
  sleep_s(5.0);
  // The target moved while the messages came and at most twist_timeout
  // (0.1 s) longer; the tool settled on it.
  const double moved = g_obs->tip().position[1] - start.position[1];
  EXPECT_GT(moved, 0.04 * (streamed - 0.05));
  EXPECT_LT(moved, 0.04 * (streamed + 0.1) + 1e-3);
  const double before = g_obs->tip().position[1];
  sleep_s(0.5);
  EXPECT_NEAR(g_obs->tip().position[1], before, 2e-4) << "stopped";
}

TEST(Nodelet, StopsCommandingWithoutJointStatesAndResumesWithoutAJump) {
  ASSERT_TRUE(set_pause(true));
  sleep_s(1.0);  // > joint_states_timeout (0.5 s)
  const int before = g_obs->commands();
  sleep_s(0.5);
  EXPECT_EQ(g_obs->commands(), before) << "no commands while joint_states are missing";
  EXPECT_TRUE(g_obs->said("stopped commanding")) << g_obs->logs();
  const std::vector<double> q = g_obs->q();
  const int resumed_before = g_obs->times_said("commanding from the measured joints");
  ASSERT_TRUE(set_pause(false));
  ASSERT_TRUE(wait_for([&] { return g_obs->commands() > before + 10; }, 5.0));
  EXPECT_TRUE(wait_for(
      [&] { return g_obs->times_said("commanding from the measured joints") > resumed_before; }, 5.0))
      << g_obs->logs();
  // The first commands after the outage start from the measured joints.
  EXPECT_LT(norm(sub(position(g_obs->tip()), position(g_obs->tip_at(q)))), 0.5e-3);
}

TEST(Nodelet, AJumpOfTheMeasuredJointsReSyncsInsteadOfYankingBack) {
  const double before = g_obs->q()[0];
  std_srvs::Trigger jump;
  ASSERT_TRUE(ros::service::call("/sim_robot/jump", jump));
  sleep_s(1.5);
  EXPECT_NEAR(g_obs->q()[0], before + 0.3, 0.01) << "the arm stays where it was moved";
  EXPECT_NEAR(g_obs->last_command()[0], before + 0.3, 0.01) << "commands follow the new position";
  EXPECT_TRUE(g_obs->said("re-syncing")) << g_obs->logs();
}

TEST(Nodelet, AJointReadingFarOutOfItsLimitsHoldsTheCommandAndNamesTheJoint) {
  std_srvs::SetBool glitch;
  glitch.request.data = true;
  ASSERT_TRUE(ros::service::call("/sim_robot/glitch", glitch));
  sleep_s(0.3);
  const int during = g_obs->commands();
  const std::vector<double> held = g_obs->last_command();
  sleep_s(1.0);
  EXPECT_GT(g_obs->commands(), during + 50) << "it keeps publishing";
  EXPECT_EQ(g_obs->last_command(), held) << "the held command";
  EXPECT_TRUE(wait_for([] { return g_obs->said("joint `shoulder_lift_joint`"); }, 3.0)) << g_obs->logs();
  EXPECT_TRUE(g_obs->said("is at 7 rad, outside its limits")) << g_obs->logs();
  EXPECT_EQ(g_obs->times_said("joint `shoulder_lift_joint`"), 1) << "once per episode: " << g_obs->logs();
  glitch.request.data = false;
  ASSERT_TRUE(ros::service::call("/sim_robot/glitch", glitch));
  EXPECT_TRUE(wait_for([] { return g_obs->said("within their limits again"); }, 3.0)) << g_obs->logs();
  // Control carries on from where the arm is: the tool stays put.
  const fdcc_pose before = g_obs->tip_at(held);
  sleep_s(0.5);
  EXPECT_LT(norm(sub(position(g_obs->tip()), position(before))), 1e-3);
}

TEST(Nodelet, PublishesItsPoseAndTares) {
  ros::NodeHandle nh;
  std::mutex m;
  geometry_msgs::PoseStamped pose;
  int poses = 0;
  ros::Subscriber sub = nh.subscribe<geometry_msgs::PoseStamped>(
      "/fdcc/current_pose", 5, [&](const geometry_msgs::PoseStamped::ConstPtr& p) {
        std::lock_guard<std::mutex> lock(m);
        pose = *p;
        ++poses;
      });
  ASSERT_TRUE(wait_for([&] { std::lock_guard<std::mutex> lock(m); return poses > 3; }, 5.0));
  {
    std::lock_guard<std::mutex> lock(m);
    EXPECT_EQ(pose.header.frame_id, "base_link");
    const fdcc_pose tip = g_obs->tip();
    EXPECT_NEAR(pose.pose.position.x, tip.position[0], 1e-3);
    EXPECT_NEAR(pose.pose.position.z, tip.position[2], 1e-3);
  }
  // F_net at rest: the spring balances nothing, so it is zero, in tcp's axes.
  geometry_msgs::WrenchStamped net;
  int nets = 0;
  ros::Subscriber net_sub = nh.subscribe<geometry_msgs::WrenchStamped>(
      "/fdcc/net_wrench", 5, [&](const geometry_msgs::WrenchStamped::ConstPtr& w) {
        std::lock_guard<std::mutex> lock(m);
        net = *w;
        ++nets;
      });
  ASSERT_TRUE(wait_for([&] { std::lock_guard<std::mutex> lock(m); return nets > 3; }, 5.0));
  {
    std::lock_guard<std::mutex> lock(m);
    EXPECT_EQ(net.header.frame_id, "tcp");
    EXPECT_LT(std::abs(net.wrench.force.x) + std::abs(net.wrench.force.y) + std::abs(net.wrench.force.z), 0.5);
  }
  std_srvs::Trigger tare;
  ASSERT_TRUE(ros::service::call("/fdcc/signal_taring", tare));
  EXPECT_TRUE(tare.response.success) << tare.response.message;
}

TEST(Nodelet, CommandsCanBeAFloat64MultiArray) {
  // A second instance in the same manager, publishing arrays.
  XmlRpc::XmlRpcValue good;
  ASSERT_TRUE(ros::param::get("/fdcc", good));
  ros::param::set("/fdcc_array", good);
  ros::param::set("/fdcc_array/command_type", "array");
  ros::NodeHandle nh;
  std::mutex m;
  std::vector<double> data;
  ros::Subscriber sub = nh.subscribe<std_msgs::Float64MultiArray>(
      "/fdcc_array/command", 5, [&](const std_msgs::Float64MultiArray::ConstPtr& msg) {
        std::lock_guard<std::mutex> lock(m);
        data = msg->data;
      });
  nodelet::NodeletLoad load;
  load.request.name = "/fdcc_array";
  load.request.type = "fdcc_controllers/ComplianceNodelet";
  ASSERT_TRUE(ros::service::call("/fdcc_manager/load_nodelet", load)) << g_obs->logs();
  ASSERT_TRUE(wait_for([&] { std::lock_guard<std::mutex> lock(m); return !data.empty(); }, 5.0));
  std::lock_guard<std::mutex> lock(m);
  const std::vector<double> q = g_obs->q();
  ASSERT_EQ(data.size(), q.size());
  for (std::size_t i = 0; i < q.size(); ++i) EXPECT_NEAR(data[i], q[i], 1e-2) << "joint order as in joints";
}

TEST(Nodelet, BadParametersAreRejectedAtLoad) {
  XmlRpc::XmlRpcValue good;
  ASSERT_TRUE(ros::param::get("/fdcc", good));
  struct Case {
    std::string key;
    XmlRpc::XmlRpcValue value;
    std::string parameter;
  };
  const std::vector<Case> cases = {
      {"stiffness/trans_x", XmlRpc::XmlRpcValue(-1.0), "stiffness/trans_x"},
      {"command_type", XmlRpc::XmlRpcValue("banana"), "command_type"},
      {"end_effector_link", XmlRpc::XmlRpcValue("nowhere"), "end_effector_link"},
      {"joint_states_timeout", XmlRpc::XmlRpcValue(0.0), "joint_states_timeout"},
      {"mode", XmlRpc::XmlRpcValue("gentle"), "mode"},
      {"cycle", XmlRpc::XmlRpcValue("sometimes"), "cycle"},
      {"control_rate", XmlRpc::XmlRpcValue(-5.0), "control_rate"},
      // The nodelet has no hardware: its sensor is the topic.
      {"ft_sensor_handle", XmlRpc::XmlRpcValue("wrench"), "ft_sensor_handle"},
  };
  ASSERT_TRUE(ros::service::waitForService("/fdcc_manager/load_nodelet", ros::Duration(10.0)));
  int i = 0;
  for (const Case& c : cases) {
    SCOPED_TRACE(c.key);
    const std::string name = "/bad_fdcc_" + std::to_string(i++);
    ros::param::set(name, good);
    ros::param::set(name + "/" + c.key, c.value);
    nodelet::NodeletLoad load;
    load.request.name = name;
    load.request.type = "fdcc_controllers/ComplianceNodelet";
    // The manager's load service fails the call when the nodelet's onInit throws.
    const bool called = ros::service::call("/fdcc_manager/load_nodelet", load);
    EXPECT_FALSE(called && load.response.success) << "a bad configuration must not load";
    EXPECT_TRUE(wait_for([&] { return g_obs->said(name + ": parameter '" + c.parameter + "'"); }, 5.0))
        << g_obs->logs();
  }
  // A misspelt key fails the load too, naming the nearest known one.
  {
    const std::string name = "/bad_fdcc_typo";
    ros::param::set(name, good);
    ros::param::set(name + "/publish_rat", 50.0);
    nodelet::NodeletLoad load;
    load.request.name = name;
    load.request.type = "fdcc_controllers/ComplianceNodelet";
    const bool called = ros::service::call("/fdcc_manager/load_nodelet", load);
    EXPECT_FALSE(called && load.response.success) << "an unknown key must not load";
    EXPECT_TRUE(wait_for([&] { return g_obs->said("unknown parameter 'publish_rat' (did you mean 'publish_rate'?)"); },
                         5.0))
        << g_obs->logs();
  }
  // The running nodelet is unaffected.
  const int before = g_obs->commands();
  EXPECT_TRUE(wait_for([&] { return g_obs->commands() > before + 10; }, 5.0));
}

namespace {

/// The running nodelet's parameters copied to name, with another cycle.
void nodelet_config(const std::string& name, const std::string& cycle) {
  XmlRpc::XmlRpcValue config;
  ASSERT_TRUE(ros::param::get("/fdcc", config));
  ros::param::set(name, config);
  ros::param::set(name + "/cycle", cycle);
}

/// Unloads the nodelet called name from the manager.
bool unload_nodelet(const std::string& name) {
  nodelet::NodeletUnload unload;
  unload.request.name = name;
  return ros::service::call("/fdcc_manager/unload_nodelet", unload);
}

/// Loads a ComplianceNodelet called name (its parameters set there) into
/// the manager, reading joint_states from the topic joints.
bool load_nodelet_on(const std::string& name, const std::string& joints) {
  nodelet::NodeletLoad load;
  load.request.name = name;
  load.request.type = "fdcc_controllers/ComplianceNodelet";
  load.request.remap_source_args = {"/joint_states"};
  load.request.remap_target_args = {joints};
  return ros::service::waitForService("/fdcc_manager/load_nodelet", ros::Duration(10.0)) &&
         ros::service::call("/fdcc_manager/load_nodelet", load) && load.response.success;
}

struct Latency {
  double median_ms = 0.0, p99_ms = 0.0;
  std::size_t commands = 0, messages = 0;
};

/// A second nodelet in the manager (cycle, control_rate = rate) driven by a
/// simulated driver in this test: joint_states at rate (the arm held at its
/// start posture, stamped when sent). The latency of each command is its
/// arrival minus the sending of the newest joint_states before it: exact
/// with cycle joint_states (one command per message, long before the next);
/// with the timer it can only come out too small (a message sent between the
/// timer's cycle and the command's arrival is taken for the one it used).
Latency command_latency(const std::string& cycle, double rate) {
  const std::string name = "/latency_" + cycle + "_" + std::to_string(static_cast<int>(rate));
  nodelet_config(name, cycle);
  ros::param::set(name + "/control_rate", rate);
  // The commands are taken as they arrive, on the receiving thread (as a
  // driver's socket would), not after a spinner thread wakes up.
  fdcc_controllers::ImmediateQueue arrivals;
  ros::NodeHandle nh;
  ros::NodeHandle arrivals_nh;
  arrivals_nh.setCallbackQueue(&arrivals);
  using Clock = std::chrono::steady_clock;
  std::mutex m;
  std::vector<Clock::time_point> sent;
  std::vector<double> latency_ms;
  bool recording = false;
  ros::Subscriber sub = arrivals_nh.subscribe<trajectory_msgs::JointTrajectory>(
      name + "/command", 1000,
      [&](const trajectory_msgs::JointTrajectory::ConstPtr&) {
        const Clock::time_point arrived = Clock::now();
        std::lock_guard<std::mutex> lock(m);
        if (!recording || sent.empty()) return;
        const auto newest = std::upper_bound(sent.begin(), sent.end(), arrived);
        if (newest == sent.begin()) return;
        latency_ms.push_back(std::chrono::duration<double, std::milli>(arrived - *(newest - 1)).count());
      },
      ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay());
  ros::Publisher joints = nh.advertise<sensor_msgs::JointState>("/latency/joint_states", 10);
  EXPECT_TRUE(load_nodelet_on(name, "/latency/joint_states")) << g_obs->logs();
  EXPECT_TRUE(wait_for([&] { return joints.getNumSubscribers() > 0 && sub.getNumPublishers() > 0; }, 5.0));
  sensor_msgs::JointState msg;
  msg.name = ur10_joints();
  msg.position = {0.3, -1.3, 1.7, -1.9, -1.57, 0.4};
  const auto period = std::chrono::nanoseconds(static_cast<long>(1e9 / rate));
  auto next = Clock::now();
  const int total = static_cast<int>(3.5 * rate), warm_up = static_cast<int>(0.5 * rate);
  for (int i = 0; i < total; ++i) {
    msg.header.stamp = ros::Time::now();
    {
      std::lock_guard<std::mutex> lock(m);
      if (i == warm_up) recording = true;
      sent.push_back(Clock::now());
    }
    joints.publish(msg);
    next += period;
    std::this_thread::sleep_until(next);
  }
  {
    // The timer goes on commanding until joint_states_timeout: not a
    // response to a message.
    std::lock_guard<std::mutex> lock(m);
    recording = false;
  }
  EXPECT_TRUE(unload_nodelet(name));
  sub.shutdown();
  std::lock_guard<std::mutex> lock(m);
  Latency out;
  out.messages = static_cast<std::size_t>(total - warm_up);
  out.commands = latency_ms.size();
  if (latency_ms.empty()) return out;
  std::sort(latency_ms.begin(), latency_ms.end());
  out.median_ms = latency_ms[latency_ms.size() / 2];
  out.p99_ms = latency_ms[std::min(latency_ms.size() - 1, latency_ms.size() * 99 / 100)];
  return out;
}

}  // namespace

/// cycle joint_states runs each cycle when the driver's message arrives;
/// the timer (at the same rate) waits up to a period for its tick.
TEST(Nodelet, OnTheDriversClockTheCommandFollowsItsJointStatesAtOnce) {
  char line[200];
  std::string table =
      "latency from a joint_states message to the command it produced (ms), a real nodelet manager,\n"
      "the driver (this test) at the rate, the timer at the same rate\n";
  std::snprintf(line, sizeof line, "%6s %14s %10s %10s %10s\n", "rate", "cycle", "median", "p99", "commands");
  table += line;
  for (const double rate : {125.0, 500.0}) {
    const Latency driver = command_latency("joint_states", rate);
    const Latency timer = command_latency("timer", rate);
    for (const auto& [label, l] : {std::pair<const char*, Latency>{"joint_states", driver}, {"timer", timer}}) {
      std::snprintf(line, sizeof line, "%6.0f %14s %10.3f %10.3f %6zu/%zu\n", rate, label, l.median_ms, l.p99_ms,
                    l.commands, l.messages);
      table += line;
    }
    // One command per message, none lost or doubled.
    EXPECT_NEAR(static_cast<double>(driver.commands), static_cast<double>(driver.messages), 0.02 * driver.messages);
    EXPECT_GT(timer.commands, 0.8 * timer.messages);
    // The command answers its message, not a tick: well within the period.
    // (The timer's can be anything from 0 to a period, by its phase.)
    EXPECT_LT(driver.median_ms, 0.5 * 1000.0 / rate) << "the driver's clock needs no wait for a tick";
  }
  record_measurement("nodelet_latency", table);
}

/// cycle joint_states with stamps that cannot all be right (none, repeated,
/// going back, jumping 80 ms ahead while the messages come every 8 ms): every
/// message is still a cycle, the commands stay finite and still (the arm is
/// held), and the nodelet says it used the arrival times. A second publisher
/// of joint_states stops it, with an error, until it is gone.
TEST(Nodelet, OnTheDriversClockBadStampsFallBackToArrivalTimesAndASecondDriverStopsIt) {
  const std::string name = "/stamps";
  nodelet_config(name, "joint_states");
  ros::NodeHandle nh;
  std::mutex m;
  std::vector<std::vector<double>> commands;
  ros::Subscriber sub = nh.subscribe<trajectory_msgs::JointTrajectory>(
      name + "/command", 1000, [&](const trajectory_msgs::JointTrajectory::ConstPtr& msg) {
        std::lock_guard<std::mutex> lock(m);
        commands.push_back(msg->points.at(0).positions);
      });
  ros::Publisher joints = nh.advertise<sensor_msgs::JointState>("/stamps_test/joint_states", 10);
  ASSERT_TRUE(load_nodelet_on(name, "/stamps_test/joint_states")) << g_obs->logs();
  ASSERT_TRUE(wait_for([&] { return joints.getNumSubscribers() > 0 && sub.getNumPublishers() > 0; }, 5.0));
  sensor_msgs::JointState msg;
  msg.name = ur10_joints();
  const std::vector<double> q0 = {0.3, -1.3, 1.7, -1.9, -1.57, 0.4};
  msg.position = q0;
  const ros::Time t0 = ros::Time::now();
  const int n = 250;
  for (int i = 0; i < n; ++i) {
    double offset = 0.008 * i;
    if (i >= 50 && i < 100) offset = 0.4;                  // repeated
    if (i >= 100 && i < 150) offset = 0.8 - 0.008 * i;     // going back
    if (i >= 150 && i < 200) offset = 0.008 * i + 0.08 * (i - 150);  // 80 ms ahead each message
    msg.header.stamp = i < 25 ? ros::Time() : t0 + ros::Duration(offset);
    joints.publish(msg);
    sleep_s(0.008);
  }
  sleep_s(0.1);
  {
    std::lock_guard<std::mutex> lock(m);
    EXPECT_GE(commands.size(), static_cast<std::size_t>(n - 5)) << "one command per message";
    double moved = 0.0;
    for (const auto& c : commands) {
      ASSERT_EQ(c.size(), q0.size());
      for (std::size_t k = 0; k < c.size(); ++k) {
        ASSERT_TRUE(std::isfinite(c[k]));
        moved = std::max(moved, std::abs(c[k] - q0[k]));
      }
    }
    EXPECT_LT(moved, 1e-3) << "held still (rad)";
  }
  EXPECT_TRUE(wait_for([] { return g_obs->said("using the arrival times"); }, 3.0)) << g_obs->logs();

  // A second driver (another process) publishing the same joint_states:
  // ignored with an error.
  XmlRpc::XmlRpcValue sim;
  ASSERT_TRUE(ros::param::get("/sim_robot", sim));
  ros::param::set("/second_driver", sim);
  ros::param::set("/second_driver/command_topic", "/second_driver/command");
  Child second{fork()};
  if (second.pid == 0) {
    execlp("rosrun", "rosrun", "fdcc_controllers", "sim_robot", "__name:=second_driver",
           "joint_states:=/stamps_test/joint_states", static_cast<char*>(nullptr));
    _exit(127);
  }
  ASSERT_GT(second.pid, 0);
  std::size_t before = 0;
  bool said = false;
  for (int i = 0; i < 1000 && !said; ++i) {  // up to 8 s for rostopic to start
    msg.header.stamp = ros::Time::now();
    joints.publish(msg);
    sleep_s(0.008);
    said = g_obs->said("joint_states has 2 publishers");
  }
  EXPECT_TRUE(said) << g_obs->logs();
  sleep_s(0.1);
  {
    std::lock_guard<std::mutex> lock(m);
    before = commands.size();
  }
  for (int i = 0; i < 60; ++i) {
    msg.header.stamp = ros::Time::now();
    joints.publish(msg);
    sleep_s(0.008);
  }
  {
    std::lock_guard<std::mutex> lock(m);
    EXPECT_EQ(commands.size(), before) << "no commands while two drivers publish";
  }

  EXPECT_TRUE(unload_nodelet(name));
}

/// A nodelet YAML from before control_rate: with cycle timer, publish_rate
/// still sets the control rate, with a deprecation warning.
TEST(Nodelet, PublishRateStillSetsTheTimersRateWithAWarning) {
  const std::string name = "/old_rate";
  nodelet_config(name, "timer");
  ros::param::del(name + "/control_rate");
  ros::param::set(name + "/publish_rate", 50.0);
  std::atomic<int> commands{0};
  ros::NodeHandle nh;
  ros::Subscriber sub = nh.subscribe<trajectory_msgs::JointTrajectory>(
      name + "/command", 100, [&](const trajectory_msgs::JointTrajectory::ConstPtr&) { ++commands; });
  ASSERT_TRUE(load_nodelet_on(name, "/joint_states")) << g_obs->logs();
  EXPECT_TRUE(wait_for([] { return g_obs->said("publish_rate as the nodelet's control rate is deprecated"); }, 5.0))
      << g_obs->logs();
  ASSERT_TRUE(wait_for([&] { return commands.load() > 0; }, 5.0));
  const int before = commands.load();
  sleep_s(2.0);
  EXPECT_NEAR(commands.load() - before, 100, 15) << "commands in 2 s at 50 Hz";
  EXPECT_TRUE(unload_nodelet(name));
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "nodelet_test");
  // A hang shows its stacks (this test's, the manager's) before rostest's
  // time limit (300 s; the run takes about a minute).
  HangWatch watch(240.0, {"__name:=fdcc_manager"});
  ros::AsyncSpinner spinner(2);
  spinner.start();
  int result = 1;
  {
    Observer observer;
    g_obs = &observer;
    result = RUN_ALL_TESTS();
    g_heartbeat.reset();
    g_obs = nullptr;
  }
  spinner.stop();
  return result;
}
