// trajectory_action_test.cpp: follow_joint_trajectory
// (control_msgs/FollowJointTrajectory) on the controllers in a host doing
// what controller_manager does, under a real roscore, driven by actionlib's
// SimpleActionClient as MoveIt's controller manager drives a trajectory
// controller. The cells: a UR10 (compliance and motion controllers) and a
// seven-joint arm with the posture spring, at 500 Hz in real time, the
// joints following their commands through a 5 ms servo lag, a wrist sensor
// on a ros_control handle that the test pushes with.
//
// Judged: the result codes; the tool (the measured joints' forward
// kinematics) against the trajectory's Cartesian path; the final joints
// against the goal tolerance; the trajectory's time (the feedback's
// desired.time_from_start) during a push; the no-jump rule on every cycle;
// no allocation in update while a goal runs.
#include <actionlib/client/simple_action_client.h>
#include <control_msgs/FollowJointTrajectoryAction.h>
#include <controller_interface/controller_base.h>
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "allocation_counter.h"
#include "controller_test_main.h"
#include "fdcc_bridge/joint_trajectory.h"
#include "ros_test_support.h"
#include "sim_robot_hw.h"

using namespace fdcc_test;
using controller_interface::ControllerBase;
using Client = actionlib::SimpleActionClient<control_msgs::FollowJointTrajectoryAction>;
using Goal = control_msgs::FollowJointTrajectoryGoal;
using Result = control_msgs::FollowJointTrajectoryResult;
using State = actionlib::SimpleClientGoalState;

namespace {

ControllerLoader* g_loader = nullptr;
constexpr double kPeriod = 0.002;  // s: 500 Hz
constexpr double kLag = 0.005;     // s: the servos' time constant

/// A controller on a simulated arm, updated at 500 Hz on a thread of its own.
class Cell {
 public:
  Cell(const std::string& ns, const std::string& type, const std::string& urdf_param, const std::vector<double>& q0)
      : ns_(ns) {
    std::string urdf;
    EXPECT_TRUE(ros::param::get(urdf_param, urdf)) << urdf_param;
    model_ = std::make_unique<fdcc::Model>(fdcc::Model::from_urdf(urdf, "base_link", "tcp"));
    joints_ = model_->joint_names();
    hw_ = std::make_unique<SimRobotHW>(joints_, q0, kLag, "sensor_link");
    controller_ = g_loader->createSharedInstance(type);
    ros::NodeHandle root, nh(ns);
    ControllerBase::ClaimedResources claims;
    EXPECT_TRUE(controller_->initRequest(hw_.get(), root, nh, claims)) << ns << ": init failed, see the log";
    EXPECT_TRUE(controller_->startRequest(ros::Time::now()));
    thread_ = std::thread([this] { loop(); });
  }

  ~Cell() {
    stop_ = true;
    thread_.join();
    controller_->stopRequest(ros::Time::now());
  }

  const fdcc::Model& model() const { return *model_; }
  const std::vector<std::string>& joints() const { return joints_; }

  /// The force on the tool (N, base axes) the sensor reads from now on.
  void push(const Vec3& f) {
    std::lock_guard<std::mutex> lock(mutex_);
    push_ = f;
  }
  std::vector<double> q() {
    std::lock_guard<std::mutex> lock(mutex_);
    return hw_->q;
  }
  /// The measured joints of every cycle since the last call.
  std::vector<std::vector<double>> take_history() {
    std::lock_guard<std::mutex> lock(mutex_);
    return std::move(history_);
  }
  /// The largest command step over its joint's velocity limit times the
  /// period since the start (<= 1: no jump).
  double worst_step() {
    std::lock_guard<std::mutex> lock(mutex_);
    return worst_step_;
  }
  /// Allocations inside update() while counting.
  long allocations() const { return allocations_.load(); }
  void count_allocations(bool on) { counting_ = on; }

 private:
  void loop() {
    std::vector<double> last_cmd;
    auto next = std::chrono::steady_clock::now();
    while (!stop_) {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        // The push into the sensor's frame.
        const fdcc_pose s = model_->link_pose("sensor_link", hw_->q);
        for (int i = 0; i < 3; ++i) hw_->force[i] = dot(axis(s, i), push_);
      }
      g_allocations = 0;
      t_counting = counting_.load();
      controller_->updateRequest(ros::Time::now(), ros::Duration(kPeriod));
      t_counting = false;
      allocations_ += g_allocations.load();
      {
        std::lock_guard<std::mutex> lock(mutex_);
        if (!last_cmd.empty()) {
          for (std::size_t j = 0; j < joints_.size(); ++j) {
            const double limit = model_->joint_limits(j).velocity * kPeriod;
            worst_step_ = std::max(worst_step_, std::abs(hw_->position_cmd[j] - last_cmd[j]) / limit);
          }
        }
        last_cmd = hw_->position_cmd;
        hw_->step(kPeriod, false);
        history_.push_back(hw_->q);
      }
      next += std::chrono::microseconds(2000);
      std::this_thread::sleep_until(next);
    }
  }

  std::string ns_;
  std::unique_ptr<fdcc::Model> model_;
  std::vector<std::string> joints_;
  std::unique_ptr<SimRobotHW> hw_;
  std::shared_ptr<ControllerBase> controller_;
  std::thread thread_;
  std::atomic<bool> stop_{false}, counting_{false};
  std::atomic<long> allocations_{0};
  std::mutex mutex_;
  Vec3 push_{0.0, 0.0, 0.0};
  std::vector<std::vector<double>> history_;
  double worst_step_ = 0.0;
};

/// A three-point trajectory as MoveIt's time parameterisation gives one
/// (positions, velocities, accelerations; the start state first, at time
/// 0), from q0 by `pan` of the first joint and `bend` of the third, over
/// `seconds`.
Goal three_points(const Cell& cell, const std::vector<double>& q0, double pan, double bend, double seconds) {
  Goal goal;
  const std::size_t n = q0.size();
  goal.trajectory.joint_names = cell.joints();
  const double share[4] = {0.0, 0.3, 0.75, 1.0};  // of the way, at
  const double at[4] = {0.0, 0.35, 0.75, 1.0};    // these shares of the time
  for (int k = 0; k <= 3; ++k) {  // (k = 0: the start state at time 0, as MoveIt's plans begin)
    trajectory_msgs::JointTrajectoryPoint p;
    p.positions = q0;
    p.positions[0] += pan * share[k];
    p.positions[2] += bend * share[k];
    p.velocities.assign(n, 0.0);
    p.accelerations.assign(n, 0.0);
    if (k > 0 && k < 3) {  // the mean slope through the point; at rest at the start and the end
      const double slope = (share[k + 1] - share[k - 1]) / (seconds * (at[k + 1] - at[k - 1]));
      p.velocities[0] = pan * slope;
      p.velocities[2] = bend * slope;
    }
    p.time_from_start = ros::Duration(seconds * at[k]);
    goal.trajectory.points.push_back(p);
  }
  return goal;
}

/// The goal's joints over time as the controller interpolates them, from
/// the arm at rest at q0 (chain order = the goal's order here).
fdcc_bridge::JointTrajectory as_joint_trajectory(const Goal& goal, const std::vector<double>& q0) {
  std::vector<fdcc_bridge::TrajectoryPoint> points;
  for (const auto& p : goal.trajectory.points) {
    points.push_back({p.time_from_start.toSec(), p.positions, p.velocities, p.accelerations});
  }
  return fdcc_bridge::JointTrajectory({0.0, q0, {}, {}}, points);
}

/// The farthest the tool of each measured joint vector was from the path
/// (the forward kinematics of the trajectory sampled at 1 ms).
double farthest_from_path(const fdcc::Model& model, const fdcc_bridge::JointTrajectory& t,
                          const std::vector<std::vector<double>>& history) {
  std::vector<Vec3> curve;
  std::vector<double> q(t.dof());
  for (double s = 0.0; s <= t.duration() + 1e-9; s += 0.001) {
    t.sample(s, q.data(), nullptr, nullptr);
    curve.push_back(position(model.forward_kinematics(q)));
  }
  double farthest = 0.0;
  std::size_t hint = 0;
  for (const auto& qm : history) {
    const Vec3 tool = position(model.forward_kinematics(qm));
    double nearest = 1e9;
    // The path's points near the last nearest one (the tool moves on along it).
    const std::size_t from = hint > 400 ? hint - 400 : 0;
    for (std::size_t k = from; k < curve.size(); ++k) {
      const double d = norm(sub(tool, curve[k]));
      if (d < nearest) {
        nearest = d;
        hint = k;
      }
    }
    farthest = std::max(farthest, nearest);
  }
  return farthest;
}

std::unique_ptr<Client> client_for(const std::string& ns) {
  auto client = std::make_unique<Client>(ns + "/follow_joint_trajectory", true);
  EXPECT_TRUE(client->waitForServer(ros::Duration(10.0))) << ns << "/follow_joint_trajectory";
  return client;
}

void with_goal_tolerance(Goal& goal, double position) {
  for (const std::string& j : goal.trajectory.joint_names) {
    control_msgs::JointTolerance t;
    t.name = j;
    t.position = position;
    goal.goal_tolerance.push_back(t);
  }
}

/// Sends a goal and waits for its result; the farthest the tool was from
/// its Cartesian path (from q0 at rest) meanwhile, in m.
double follow(Cell& cell, Client& client, const Goal& goal, const std::vector<double>& q0) {
  const fdcc_bridge::JointTrajectory path = as_joint_trajectory(goal, q0);
  cell.take_history();
  client.sendGoal(goal);
  EXPECT_TRUE(client.waitForResult(ros::Duration(15.0)));
  EXPECT_EQ(client.getState(), State::SUCCEEDED) << client.getState().getText();
  return farthest_from_path(cell.model(), path, cell.take_history());
}

const std::string kCompliance = "/trajectory_cell/cartesian_compliance_controller";
const std::string kMotion = "/trajectory_cell/cartesian_motion_controller";
const std::string kArm7 = "/arm7_cell/cartesian_compliance_controller";  // robot_description in /arm7_cell

}  // namespace

TEST(Trajectory, AThreePointTrajectorySucceedsOnThePathWithinTheGoalToleranceWithoutAllocating) {
  const std::vector<double> q0 = ur10_start();
  Cell cell(kCompliance, "fdcc_controllers/CartesianComplianceController", "/robot_description", q0);
  auto client = client_for(kCompliance);
  Goal goal = three_points(cell, q0, 0.1, -0.08, 4.0);
  with_goal_tolerance(goal, 0.005);
  cell.count_allocations(true);
  const double farthest = follow(cell, *client, goal, q0);
  cell.count_allocations(false);
  EXPECT_EQ(client->getResult()->error_code, Result::SUCCESSFUL);
  const std::vector<double> q = cell.q();
  for (std::size_t j = 0; j < q.size(); ++j) {
    EXPECT_NEAR(q[j], goal.trajectory.points.back().positions[j], 0.005) << cell.joints()[j];
  }
  EXPECT_LT(farthest, 0.002) << "m from the trajectory's Cartesian path";
  EXPECT_LE(cell.worst_step(), 1.0 + 1e-9) << "the command never jumps";
  if (FDCC_COUNTS_ALLOCATIONS) {
    EXPECT_EQ(cell.allocations(), 0) << "allocations in update() while the goal ran";
  }
  std::printf("trajectory: UR10 compliance, the tool within %.3f mm of the path, SUCCEEDED\n", farthest * 1e3);
}

TEST(Trajectory, APushInTheMiddlePausesTheTrajectorysTimeAndTheGoalSucceedsAfterTheRelease) {
  const std::vector<double> q0 = ur10_start();
  Cell cell(kCompliance, "fdcc_controllers/CartesianComplianceController", "/robot_description", q0);
  auto client = client_for(kCompliance);
  const Goal goal = three_points(cell, q0, 0.1, -0.08, 4.0);
  std::mutex mutex;
  std::vector<std::pair<double, double>> times;  // (clock, the trajectory's time) from the feedback
  client->sendGoal(goal, Client::SimpleDoneCallback(), Client::SimpleActiveCallback(),
                   [&](const control_msgs::FollowJointTrajectoryFeedbackConstPtr& f) {
                     std::lock_guard<std::mutex> lock(mutex);
                     times.emplace_back(f->actual.time_from_start.toSec(), f->desired.time_from_start.toSec());
                   });
  std::this_thread::sleep_for(std::chrono::milliseconds(1800));
  // 20 N against the motion: the tool's direction of travel now.
  const fdcc_pose a = cell.model().forward_kinematics(cell.q());
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  const fdcc_pose b = cell.model().forward_kinematics(cell.q());
  const Vec3 travel = sub(position(b), position(a));
  const double speed = norm(travel);
  ASSERT_GT(speed, 1e-4) << "moving";
  cell.push({-20.0 * travel[0] / speed, -20.0 * travel[1] / speed, -20.0 * travel[2] / speed});
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  double clock_at = 0.0, time_at = 0.0;
  {
    std::lock_guard<std::mutex> lock(mutex);
    ASSERT_FALSE(times.empty());
    std::tie(clock_at, time_at) = times.back();
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(1000));
  double clock_end = 0.0, time_end = 0.0;
  {
    std::lock_guard<std::mutex> lock(mutex);
    std::tie(clock_end, time_end) = times.back();
  }
  EXPECT_EQ(client->getState(), State::ACTIVE) << "paused, not aborted";
  EXPECT_GT(clock_end - clock_at, 0.8);
  EXPECT_LT(time_end - time_at, 0.05) << "s: the trajectory's time waits while the tool is held back";
  cell.push({0.0, 0.0, 0.0});
  ASSERT_TRUE(client->waitForResult(ros::Duration(15.0)));
  EXPECT_EQ(client->getState(), State::SUCCEEDED) << client->getState().getText();
  EXPECT_LE(cell.worst_step(), 1.0 + 1e-9) << "the command never jumps";
  std::lock_guard<std::mutex> lock(mutex);
  std::printf("trajectory: pushed 20 N, its time moved %.3f s in %.2f s of the clock; goal took %.2f s for 4 s\n",
              time_end - time_at, clock_end - clock_at, times.back().first);
  EXPECT_GT(times.back().first, 5.0) << "s: the goal took the pause longer";
}

TEST(Trajectory, ACancelStopsTheArmAndASecondGoalPreemptsTheFirstWithoutAJump) {
  const std::vector<double> q0 = ur10_start();
  Cell cell(kCompliance, "fdcc_controllers/CartesianComplianceController", "/robot_description", q0);
  auto client = client_for(kCompliance);
  client->sendGoal(three_points(cell, q0, 0.1, -0.08, 4.0));
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  client->cancelGoal();
  ASSERT_TRUE(client->waitForResult(ros::Duration(5.0)));
  EXPECT_EQ(client->getState(), State::PREEMPTED);
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  const std::vector<double> rest = cell.q();
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const std::vector<double> later = cell.q();
  for (std::size_t j = 0; j < rest.size(); ++j) EXPECT_NEAR(later[j], rest[j], 2e-4) << "at rest: " << j;

  // A goal, then another before it ends: the first is preempted, the second
  // goes on from where the first had reached.
  Client second(kCompliance + "/follow_joint_trajectory", true);
  ASSERT_TRUE(second.waitForServer(ros::Duration(5.0)));
  // The desired joints of the first goal's last feedback and the second's
  // first: the second goes on from where the first's point was.
  std::mutex mutex;
  std::vector<double> first_last, second_first;
  client->sendGoal(three_points(cell, rest, 0.08, 0.05, 3.0), Client::SimpleDoneCallback(),
                   Client::SimpleActiveCallback(), [&](const control_msgs::FollowJointTrajectoryFeedbackConstPtr& f) {
                     std::lock_guard<std::mutex> lock(mutex);
                     first_last = f->desired.positions;
                   });
  std::this_thread::sleep_for(std::chrono::milliseconds(1200));
  Goal back = three_points(cell, rest, 0.0, 0.0, 3.0);  // back to where it began
  second.sendGoal(back, Client::SimpleDoneCallback(), Client::SimpleActiveCallback(),
                  [&](const control_msgs::FollowJointTrajectoryFeedbackConstPtr& f) {
                    std::lock_guard<std::mutex> lock(mutex);
                    if (second_first.empty()) second_first = f->desired.positions;
                  });
  ASSERT_TRUE(client->waitForResult(ros::Duration(5.0)));
  EXPECT_EQ(client->getState(), State::PREEMPTED);
  ASSERT_TRUE(second.waitForResult(ros::Duration(15.0)));
  EXPECT_EQ(second.getState(), State::SUCCEEDED) << second.getState().getText();
  {
    std::lock_guard<std::mutex> lock(mutex);
    ASSERT_EQ(first_last.size(), rest.size());
    ASSERT_EQ(second_first.size(), rest.size());
    double step = 0.0;
    for (std::size_t j = 0; j < rest.size(); ++j) step = std::max(step, std::abs(second_first[j] - first_last[j]));
    // (25 Hz feedback of joints moving at most 0.04 rad/s: 2 mrad apart;
    // the first goal had gone 0.04 rad from where the second ends.)
    EXPECT_LT(step, 5e-3) << "rad: the second goal's point starts where the first's was";
  }
  const std::vector<double> q = cell.q();
  for (std::size_t j = 0; j < q.size(); ++j) EXPECT_NEAR(q[j], rest[j], 0.01) << cell.joints()[j];
  EXPECT_LE(cell.worst_step(), 1.0 + 1e-9) << "the command never jumps at the cancel, the preemption, the end";
}

TEST(Trajectory, AGoalStampedInThePastStartsFromTheArmAndOneInTheFutureWaits) {
  const std::vector<double> q0 = ur10_start();
  Cell cell(kCompliance, "fdcc_controllers/CartesianComplianceController", "/robot_description", q0);
  auto client = client_for(kCompliance);
  std::mutex mutex;
  std::vector<std::pair<double, std::vector<double>>> desired;  // (the trajectory's time, joints)
  const auto record = [&](const control_msgs::FollowJointTrajectoryFeedbackConstPtr& f) {
    std::lock_guard<std::mutex> lock(mutex);
    desired.emplace_back(f->desired.time_from_start.toSec(), f->desired.positions);
  };
  // Begun 1.5 s ago: from where the arm is to the points still ahead, no
  // step towards where the trajectory would be by now.
  Goal past = three_points(cell, q0, 0.06, 0.0, 3.0);
  past.trajectory.header.stamp = ros::Time::now() - ros::Duration(1.5);
  const auto began = std::chrono::steady_clock::now();
  client->sendGoal(past, Client::SimpleDoneCallback(), Client::SimpleActiveCallback(), record);
  ASSERT_TRUE(client->waitForResult(ros::Duration(10.0)));
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  EXPECT_EQ(client->getState(), State::SUCCEEDED) << client->getState().getText();
  EXPECT_LT(took, 2.5) << "s: what was left of it, 1.5 s, and the goal check";
  {
    std::lock_guard<std::mutex> lock(mutex);
    ASSERT_FALSE(desired.empty());
    EXPECT_LT(std::abs(desired.front().second[0] - q0[0]), 0.005) << "rad: its first point is the arm's";
    desired.clear();
  }
  // Stamped 1 s ahead: the arm waits at the start, then goes.
  const std::vector<double> q1 = cell.q();
  Goal future = three_points(cell, q1, -0.06, 0.0, 2.0);
  future.trajectory.header.stamp = ros::Time::now() + ros::Duration(1.0);
  client->sendGoal(future, Client::SimpleDoneCallback(), Client::SimpleActiveCallback(), record);
  std::this_thread::sleep_for(std::chrono::milliseconds(700));
  for (std::size_t j = 0; j < q1.size(); ++j) EXPECT_NEAR(cell.q()[j], q1[j], 1e-3) << "still waiting: " << j;
  ASSERT_TRUE(client->waitForResult(ros::Duration(10.0)));
  EXPECT_EQ(client->getState(), State::SUCCEEDED) << client->getState().getText();
  EXPECT_NEAR(cell.q()[0], q1[0] - 0.06, 0.005);
  EXPECT_LE(cell.worst_step(), 1.0 + 1e-9) << "the command never jumps";
}

TEST(Trajectory, EveryResultCodeOfAGoalThatCannotBeFollowed) {
  const std::vector<double> q0 = ur10_start();
  Cell cell(kCompliance, "fdcc_controllers/CartesianComplianceController", "/robot_description", q0);
  auto client = client_for(kCompliance);
  const auto outcome = [&](const Goal& goal, double wait_s) {
    client->sendGoal(goal);
    EXPECT_TRUE(client->waitForResult(ros::Duration(wait_s)));
    return client->getState().toString() + " " + std::to_string(client->getResult()->error_code);
  };
  Goal wrong_joint = three_points(cell, q0, 0.05, 0.0, 2.0);
  wrong_joint.trajectory.joint_names[3] = "wrist_one_joint";
  EXPECT_EQ(outcome(wrong_joint, 5.0), "REJECTED " + std::to_string(Result::INVALID_JOINTS));
  Goal backwards = three_points(cell, q0, 0.05, 0.0, 2.0);
  backwards.trajectory.points[2].time_from_start = ros::Duration(0.1);
  EXPECT_EQ(outcome(backwards, 5.0), "REJECTED " + std::to_string(Result::INVALID_GOAL));
  Goal old = three_points(cell, q0, 0.05, 0.0, 2.0);
  old.trajectory.header.stamp = ros::Time::now() - ros::Duration(100.0);
  EXPECT_EQ(outcome(old, 5.0), "REJECTED " + std::to_string(Result::OLD_HEADER_TIMESTAMP));
  // The measured joints trail the trajectory's by the servo lag: a path
  // tolerance below it is violated at once.
  Goal tight_path = three_points(cell, q0, 0.05, 0.0, 2.0);
  control_msgs::JointTolerance t;
  t.name = "shoulder_pan_joint";
  t.position = 1e-6;
  tight_path.path_tolerance.push_back(t);
  EXPECT_EQ(outcome(tight_path, 5.0), "ABORTED " + std::to_string(Result::PATH_TOLERANCE_VIOLATED));
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  // A goal tolerance the compliant arm does not reach within the time given.
  Goal tight_goal = three_points(cell, cell.q(), 0.03, 0.0, 1.0);
  with_goal_tolerance(tight_goal, 1e-9);
  tight_goal.goal_time_tolerance = ros::Duration(0.2);
  EXPECT_EQ(outcome(tight_goal, 5.0), "ABORTED " + std::to_string(Result::GOAL_TOLERANCE_VIOLATED));
  // A target_frame while a goal runs: the user takes over.
  client->sendGoal(three_points(cell, cell.q(), 0.05, 0.0, 3.0));
  std::this_thread::sleep_for(std::chrono::milliseconds(800));
  ros::NodeHandle nh(kCompliance);
  ros::Publisher target = nh.advertise<geometry_msgs::PoseStamped>("target_frame", 1);
  ASSERT_TRUE(wait_for([&] { return target.getNumSubscribers() > 0; }, 5.0));
  target.publish(pose_msg(cell.model().forward_kinematics(cell.q()), "base_link"));
  ASSERT_TRUE(client->waitForResult(ros::Duration(5.0)));
  EXPECT_EQ(client->getState(), State::ABORTED);
  EXPECT_NE(client->getResult()->error_string.find("target_frame"), std::string::npos)
      << client->getResult()->error_string;
  EXPECT_LE(cell.worst_step(), 1.0 + 1e-9) << "the command never jumps";
}

TEST(Trajectory, TheMotionControllerFollowsTheSameTrajectory) {
  const std::vector<double> q0 = ur10_start();
  Cell cell(kMotion, "fdcc_controllers/CartesianMotionController", "/robot_description", q0);
  auto client = client_for(kMotion);
  Goal goal = three_points(cell, q0, 0.1, -0.08, 4.0);
  with_goal_tolerance(goal, 0.005);
  const double farthest = follow(cell, *client, goal, q0);
  EXPECT_LT(farthest, 0.002) << "m from the trajectory's Cartesian path";
  EXPECT_LE(cell.worst_step(), 1.0 + 1e-9) << "the command never jumps";
  std::printf("trajectory: UR10 motion, the tool within %.3f mm of the path, SUCCEEDED\n", farthest * 1e3);
}

TEST(Trajectory, ASevenJointArmFollowsTheJointsNotOnlyTheTool) {
  const std::vector<double> q0{0.2, 0.5, -0.3, -1.2, 0.4, 0.9, 0.1};
  Cell cell(kArm7, "fdcc_controllers/CartesianComplianceController", "/arm7_cell/robot_description", q0);
  auto client = client_for(kArm7);
  Goal goal = three_points(cell, q0, 0.1, 0.12, 4.0);  // the third joint: a self-motion share
  with_goal_tolerance(goal, 0.01);
  const double farthest = follow(cell, *client, goal, q0);
  EXPECT_LT(farthest, 0.002) << "m from the trajectory's Cartesian path";
  const std::vector<double> q = cell.q();
  for (std::size_t j = 0; j < q.size(); ++j) {
    EXPECT_NEAR(q[j], goal.trajectory.points.back().positions[j], 0.01) << "the posture followed: " << j;
  }
  EXPECT_LE(cell.worst_step(), 1.0 + 1e-9) << "the command never jumps";
  std::printf("trajectory: seven joints, the tool within %.3f mm of the path, SUCCEEDED\n", farthest * 1e3);
}

int main(int argc, char** argv) { return run_controller_tests(argc, argv, "trajectory_action_test", 280.0, g_loader); }
