// The bridge's trajectory follower (cpp/fdcc_bridge/trajectory_follower.h)
// on a simulated UR10 without ROS: the arm follows its commands through a
// first-order servo lag, the sensor reads what the test pushes with. The
// path is judged against the forward kinematics of the trajectory's joints
// sampled densely (the tool within 2 mm of it), the command against the
// no-jump rule at every start, replacement, cancel and end, and the update
// against allocation while a trajectory runs.
#include <fdcc_bridge/frames.h>
#include <fdcc_bridge/joint_order.h>
#include <fdcc_bridge/realtime_core.h>
#include <fdcc_bridge/trajectory_follower.h>
#include <fdcc_bridge/trajectory_goal.h>
#include <gtest/gtest.h>

#include "ur10.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <vector>

#include "allocation_counter.h"

namespace {

using fdcc_bridge::Following;
using fdcc_bridge::JointOrder;
using fdcc_bridge::JointTrajectory;
using fdcc_bridge::RealtimeCore;
using fdcc_bridge::TrajectoryPlan;
using fdcc_bridge::TrajectoryPoint;
using fdcc_bridge::TrajectoryProgress;
using Vec3 = std::array<double, 3>;

constexpr double kPeriod = 0.002;  // s: 500 Hz
constexpr double kLag = 0.005;     // s: the joint servos' time constant

Vec3 position(const fdcc_pose& p) { return {p.position[0], p.position[1], p.position[2]}; }
double distance(const Vec3& a, const Vec3& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

class Follower : public ::testing::Test {
 protected:
  void SetUp() override {
    model_ = std::make_unique<fdcc::Model>(fdcc_bridge_test::ur10());
    fdcc_params p = fdcc_params_default();
    // The presets' gains and first-run caps (cpp/fdcc_controllers/config).
    for (int i = 0; i < 3; ++i) {
      p.stiffness[i] = 500.0;
      p.stiffness[3 + i] = 30.0;
      p.damping[i] = 310.0;
      p.damping[3 + i] = 75.0;
    }
    p.max_cartesian_velocity[0] = 0.1;
    p.max_cartesian_velocity[1] = 0.5;
    p.max_spring_wrench[0] = 30.0;
    p.max_spring_wrench[1] = 3.0;
    ctrl_ = std::make_unique<fdcc::Controller>(*model_, "tcp", "sensor_link", p);
    const std::vector<std::string> chain = model_->joint_names();
    core_.bind(ctrl_.get(), JointOrder(chain, chain), true);
    core_.sensor().configure(0.1, true);
    q_ = {0.0, -1.2, 1.5, -1.9, -1.57, 0.0};
    ASSERT_EQ(core_.start(q_.data()), FDCC_OK);
    core_.trajectory().set_hold_back_distance(0.01);
  }

  /// Three points as MoveIt times them (positions and velocities), from
  /// q_ by `scale` of a 0.1 rad turn of the shoulder and the elbow.
  std::vector<TrajectoryPoint> three_points(double scale = 1.0) const {
    std::vector<TrajectoryPoint> points(3);
    const double t[3] = {3.0, 6.0, 8.0};  // the lead within the 3 N m spring cap
    const double pan[3] = {0.06, 0.12, 0.14}, elbow[3] = {-0.05, -0.09, -0.1};
    for (int k = 0; k < 3; ++k) {
      points[k].time = t[k];
      points[k].q = q_;
      points[k].q[0] += scale * pan[k];
      points[k].q[2] += scale * elbow[k];
      points[k].qd.assign(6, 0.0);
    }
    for (int k = 0; k < 2; ++k) {  // the mean of the neighbouring slopes, as a time parameterisation gives
      const TrajectoryPoint& before = k == 0 ? TrajectoryPoint{0.0, q_, {}, {}} : points[k - 1];
      for (int j = 0; j < 6; ++j) {
        points[k].qd[j] = 0.5 * ((points[k].q[j] - before.q[j]) / (points[k].time - before.time) +
                                 (points[k + 1].q[j] - points[k].q[j]) / (points[k + 1].time - points[k].time));
      }
    }
    return points;
  }

  /// A plan from the arm's command (at rest) through points.
  std::unique_ptr<TrajectoryPlan> plan(const std::vector<TrajectoryPoint>& points) const {
    std::vector<double> q(6);
    ctrl_->command(q.data());
    return std::make_unique<TrajectoryPlan>(JointTrajectory({0.0, q, {}, {}}, points), *model_,
                                            fdcc_bridge::Frames());
  }

  /// One cycle: the sensor reads `push` (base axes, on the tool), the
  /// update runs, the servos follow for a period. Checks the no-jump rule.
  void cycle(const Vec3& push = {0, 0, 0}) {
    // The push in the sensor's frame (the bridge's own frame math).
    const Vec3 f = fdcc_bridge::Rigid::of(model_->link_pose("sensor_link", q_)).rotate_back(push);
    core_.sensor().push(fdcc_wrench{{f[0], f[1], f[2]}, {0, 0, 0}}, now_);
    std::vector<double> cmd(6), qd(6);
    ASSERT_EQ(core_.update(now_, q_.data(), kPeriod, cmd.data(), qd.data()), FDCC_OK);
    if (!last_cmd_.empty()) {
      for (int j = 0; j < 6; ++j) {
        const fdcc::Model::JointLimits l = model_->joint_limits(j);
        worst_step_ = std::max(worst_step_, std::abs(cmd[j] - last_cmd_[j]) / (l.velocity * kPeriod));
      }
    }
    last_cmd_ = cmd;
    const TrajectoryProgress before = last_;
    EXPECT_TRUE(core_.trajectory().take_progress(last_)) << "each update hands its progress over";
    // The trajectory's point moves on smoothly through every start, cancel,
    // replacement and end (these trajectories move a joint by at most
    // 0.05 rad/s: 1e-4 rad a cycle); a step back or ahead would be more.
    if (before.id != 0 && last_.id != 0) {
      for (int j = 0; j < 6; ++j) {
        worst_desired_step_ = std::max(worst_desired_step_, std::abs(last_.q_desired[j] - before.q_desired[j]));
      }
    }
    if (record_) {
      const fdcc_pose tool = model_->forward_kinematics(q_);
      std::vector<double> q(6);
      std::copy(last_.q_desired.begin(), last_.q_desired.begin() + 6, q.begin());
      const fdcc_pose point = model_->forward_kinematics(q);
      recorded_.push_back({now_, last_.time, last_.rate, last_.distance, tool.position[0], tool.position[1],
                           tool.position[2], point.position[0], point.position[1], point.position[2],
                           std::sqrt(push[0] * push[0] + push[1] * push[1] + push[2] * push[2])});
    }
    const double alpha = 1.0 - std::exp(-kPeriod / kLag);
    for (int j = 0; j < 6; ++j) q_[j] += alpha * (cmd[j] - q_[j]);
    now_ += kPeriod;
  }

  /// The progress of the last cycle.
  TrajectoryProgress progress() const { return last_; }

  /// The farthest the tool (the measured joints' forward kinematics) was
  /// from the path of `points` (sampled at 1 ms) over `cycles` cycles.
  double farthest_from(const JointTrajectory& path, int cycles) {
    std::vector<Vec3> curve;
    std::vector<double> q(6);
    for (double t = 0.0; t <= path.duration(); t += 0.001) {
      path.sample(t, q.data(), nullptr, nullptr);
      curve.push_back(position(model_->forward_kinematics(q)));
    }
    double farthest = 0.0;
    for (int i = 0; i < cycles; ++i) {
      cycle();
      const Vec3 tool = position(model_->forward_kinematics(q_));
      double nearest = 1e9;
      for (const Vec3& c : curve) nearest = std::min(nearest, distance(tool, c));
      farthest = std::max(farthest, nearest);
    }
    return farthest;
  }

  std::unique_ptr<fdcc::Model> model_;
  std::unique_ptr<fdcc::Controller> ctrl_;
  RealtimeCore core_;
  std::vector<double> q_, last_cmd_;
  double now_ = 0.0;
  double worst_step_ = 0.0;  // the largest command step over its velocity limit's
  TrajectoryProgress last_;
  double worst_desired_step_ = 0.0;  // the largest step of the trajectory's point in a cycle (rad)
  bool record_ = false;  // each cycle into recorded_
  std::vector<std::array<double, 11>> recorded_;
};

TEST_F(Follower, ThePlansPathIsTheForwardKinematicsOfItsJoints) {
  const auto p = plan(three_points());
  std::vector<double> q(6);
  double worst = 0.0, worst_turn = 0.0;
  for (double t = 0.0; t <= p->joints().duration(); t += 0.0137) {
    fdcc_pose pose;
    double twist[6];
    p->path(t, pose, twist);
    p->joints().sample(t, q.data(), nullptr, nullptr);
    const fdcc_pose fk = model_->forward_kinematics(q);
    worst = std::max(worst, distance(position(pose), position(fk)));
    double d = 0.0;
    for (int i = 0; i < 4; ++i) d += pose.orientation[i] * fk.orientation[i];
    worst_turn = std::max(worst_turn, 2.0 * std::acos(std::min(1.0, std::abs(d))));
  }
  EXPECT_LT(worst, 1e-6) << "m";
  EXPECT_LT(worst_turn, 1e-6) << "rad";
}

TEST_F(Follower, TheToolFollowsThePathInFreeMotionAndEndsAtTheLastPoint) {
  const auto points = three_points();
  auto p = plan(points);
  const JointTrajectory path = p->joints();
  const std::uint64_t id = core_.trajectory().post(std::move(p));
  const double farthest = farthest_from(path, static_cast<int>(path.duration() / kPeriod));
  EXPECT_LT(farthest, 0.002) << "m from the path";
  for (int i = 0; i < 500; ++i) cycle();  // 1 s to settle
  const TrajectoryProgress done = progress();
  EXPECT_EQ(done.id, id);
  EXPECT_EQ(done.state, Following::kEnded);
  EXPECT_DOUBLE_EQ(done.time, path.duration());
  for (int j = 0; j < 6; ++j) EXPECT_NEAR(q_[j], points.back().q[j], 1e-3) << "joint " << j;
  EXPECT_LE(worst_step_, 1.0 + 1e-9) << "the command never jumps";
  EXPECT_LT(worst_desired_step_, 2e-4) << "rad: the trajectory's point never steps";
  std::printf("follower: the tool within %.3f mm of the path\n", farthest * 1e3);
}

TEST_F(Follower, APushPausesTheTrajectorysTimeAndItGoesOnAfterTheRelease) {
  record_ = true;
  const auto p = plan(three_points());
  const double duration = p->joints().duration();
  core_.trajectory().post(plan(three_points()));
  for (int i = 0; i < 2000; ++i) cycle();  // 4 s: in the middle
  // 20 N against the motion (the path's direction now, base axes).
  fdcc_pose point;
  double twist[6];
  const TrajectoryProgress before = progress();
  p->path(before.time, point, twist);
  const double speed = std::sqrt(twist[0] * twist[0] + twist[1] * twist[1] + twist[2] * twist[2]);
  const Vec3 push{-20.0 * twist[0] / speed, -20.0 * twist[1] / speed, -20.0 * twist[2] / speed};
  for (int i = 0; i < 500; ++i) cycle(push);
  const TrajectoryProgress held = progress();
  for (int i = 0; i < 500; ++i) cycle(push);  // 1 s more, still pushed
  const TrajectoryProgress still = progress();
  EXPECT_EQ(still.state, Following::kRunning);
  EXPECT_LT(still.time - held.time, 0.02) << "s: the time stands while pushed";
  EXPECT_EQ(still.rate, 0.0);
  EXPECT_GE(still.distance, 0.01) << "m: held back at hold_back_distance";
  // Released, it goes on to the end.
  for (int i = 0; i < static_cast<int>((duration - still.time) / kPeriod) + 1000; ++i) cycle();
  const TrajectoryProgress done = progress();
  EXPECT_EQ(done.state, Following::kEnded);
  EXPECT_GT(done.elapsed, duration + 1.0) << "s: the clock ran on while the time waited";
  EXPECT_LE(worst_step_, 1.0 + 1e-9) << "the command never jumps";
  EXPECT_LT(worst_desired_step_, 2e-4) << "rad: the trajectory's point never steps";
  std::printf("follower: pushed 20 N, the time moved %.4f s in 1 s, the tool %.1f mm behind\n", still.time - held.time,
              still.distance * 1e3);
  // The figure of docs/ros.md ("Time that waits"): tests/bridge/plot_hold_back.py.
  if (const char* csv = std::getenv("FDCC_HOLD_BACK_CSV")) {
    std::FILE* f = std::fopen(csv, "w");
    ASSERT_NE(f, nullptr) << csv;
    std::fprintf(f, "clock,time,rate,distance,tool_x,tool_y,tool_z,point_x,point_y,point_z,push\n");
    for (const auto& r : recorded_) {
      for (std::size_t i = 0; i < r.size(); ++i) std::fprintf(f, i + 1 < r.size() ? "%.6g," : "%.6g\n", r[i]);
    }
    std::fclose(f);
  }
}

TEST_F(Follower, ACancelStopsWhereTheTrajectoryWasAndTheToolComesToRest) {
  const std::uint64_t id = core_.trajectory().post(plan(three_points()));
  for (int i = 0; i < 1000; ++i) cycle();
  core_.trajectory().cancel(id);
  cycle();
  const TrajectoryProgress cancelled = progress();
  EXPECT_EQ(cancelled.state, Following::kCancelled);
  for (int i = 0; i < 1000; ++i) cycle();
  const std::vector<double> rest = q_;
  for (int i = 0; i < 50; ++i) cycle();
  for (int j = 0; j < 6; ++j) EXPECT_NEAR(q_[j], rest[j], 1e-5) << "at rest, joint " << j;
  std::vector<double> q(6);
  const TrajectoryProgress after = progress();
  EXPECT_EQ(after.time, cancelled.time) << "the time stopped";
  for (int j = 0; j < 6; ++j) q[j] = after.q_desired[j];
  const double off = distance(position(model_->forward_kinematics(q_)), position(model_->forward_kinematics(q)));
  EXPECT_LT(off, 0.002) << "m: the tool stops at the point the trajectory had reached";
  EXPECT_LE(worst_step_, 1.0 + 1e-9) << "the command never jumps";
  EXPECT_LT(worst_desired_step_, 2e-4) << "rad: the trajectory's point never steps";
}

TEST_F(Follower, ASecondPlanReplacesTheFirstFromItsPointWithoutAStep) {
  core_.trajectory().post(plan(three_points()));
  for (int i = 0; i < 800; ++i) cycle();
  const TrajectoryProgress at = progress();
  ASSERT_EQ(at.state, Following::kRunning);
  // From the first plan's point and velocity, on past its end (a goal
  // that extends it, made while it runs).
  TrajectoryPoint from{0.0, std::vector<double>(at.q_desired.begin(), at.q_desired.begin() + 6),
                       std::vector<double>(at.qd_desired.begin(), at.qd_desired.begin() + 6), {}};
  TrajectoryPoint further = three_points().back();
  further.time = 6.0;
  further.q[0] += 0.03;
  auto second = std::make_unique<TrajectoryPlan>(JointTrajectory(from, {further}), *model_, fdcc_bridge::Frames());
  for (int i = 0; i < 50; ++i) cycle();  // the first plan runs on while the second is made
  const TrajectoryProgress last_of_first = progress();
  second->continue_from(at.id, at.time);
  const std::uint64_t id = core_.trajectory().post(std::move(second));
  cycle();
  const TrajectoryProgress first_of_second = progress();
  EXPECT_EQ(first_of_second.id, id);
  double step = 0.0, along = 0.0;
  for (int j = 0; j < 6; ++j) {
    const double d = first_of_second.q_desired[j] - last_of_first.q_desired[j];
    step = std::max(step, std::abs(d));
    along += d * last_of_first.qd_desired[j];
  }
  // (Without the snapshot's time made up the point would step back by the
  // 50 cycles' worth, about 2e-3 rad.)
  EXPECT_LT(step, 2e-4) << "rad: the point moves on by about a period's worth";
  EXPECT_GT(along, 0.0) << "on, not back to the snapshot's point 50 cycles before";
  for (int i = 0; i < 3500; ++i) cycle();  // to its end, 6 s after the snapshot
  EXPECT_EQ(progress().state, Following::kEnded);
  EXPECT_LE(worst_step_, 1.0 + 1e-9) << "the command never jumps";
  EXPECT_LT(worst_desired_step_, 2e-4) << "rad: the trajectory's point never steps";
}

TEST_F(Follower, ATargetPoseTakesOverAndALostSensorStopsIt) {
  core_.trajectory().post(plan(three_points()));
  for (int i = 0; i < 500; ++i) cycle();
  core_.post_target_pose(ctrl_->state().pose);
  cycle();
  EXPECT_EQ(progress().state, Following::kInterrupted);

  core_.trajectory().post(plan(three_points()));
  for (int i = 0; i < 500; ++i) cycle();
  EXPECT_EQ(progress().state, Following::kRunning);
  for (int i = 0; i < 100; ++i) {  // the sensor falls silent: lost after its 0.1 s timeout
    std::vector<double> cmd(6);
    ASSERT_EQ(core_.update(now_, q_.data(), kPeriod, cmd.data(), nullptr), FDCC_OK);
    core_.trajectory().take_progress(last_);
    now_ += kPeriod;
  }
  EXPECT_EQ(progress().state, Following::kSensorLost);
  EXPECT_TRUE(ctrl_->holding());
}

TEST_F(Follower, APlanPostedBeforeAStopIsStoppedWithItAndAGoalWaitsForTheFirstUpdate) {
  EXPECT_FALSE(progress().cycled) << "no update yet";
  cycle();
  EXPECT_TRUE(progress().cycled);
  const std::uint64_t id = core_.trajectory().post(plan(three_points()));
  core_.stop();  // before any update took the plan
  TrajectoryProgress stopped;
  ASSERT_TRUE(core_.trajectory().take_progress(stopped)) << "a stop hands its progress over at once";
  EXPECT_EQ(stopped.id, id) << "the plan's goal hears of the stop";
  EXPECT_EQ(stopped.state, Following::kRestarted);
  EXPECT_FALSE(stopped.cycled);
  ASSERT_EQ(core_.start(q_.data()), FDCC_OK);
  for (int i = 0; i < 100; ++i) cycle();
  EXPECT_EQ(progress().state, Following::kRestarted) << "not followed after the restart";
  EXPECT_TRUE(progress().cycled);
}

TEST_F(Follower, TheUpdateAllocatesNothingWhileATrajectoryRuns) {
  if (!FDCC_COUNTS_ALLOCATIONS) GTEST_SKIP() << "a sanitizer's malloc is not counted";
  core_.trajectory().post(plan(three_points()));
  std::vector<double> cmd(6), qd(6);
  long allocations = 0;
  for (int i = 0; i < 4500; ++i) {  // through the end
    core_.sensor().push(fdcc_wrench{{0, 0, 0}, {0, 0, 0}}, now_);
    g_allocations = 0;
    t_counting = true;
    const fdcc_status status = core_.update(now_, q_.data(), kPeriod, cmd.data(), qd.data());
    t_counting = false;
    allocations += g_allocations;
    ASSERT_EQ(status, FDCC_OK);
    core_.trajectory().take_progress(last_);
    q_ = cmd;
    now_ += kPeriod;
  }
  EXPECT_EQ(allocations, 0);
  EXPECT_EQ(progress().state, Following::kEnded);
}

}  // namespace

namespace {

using fdcc_bridge::GoalOutcome;
using fdcc_bridge::NamedTolerance;
using fdcc_bridge::TrajectoryGoal;

const std::vector<std::string> kChain{"a", "b", "c"};

TrajectoryProgress at(Following state, double elapsed, std::vector<double> q_measured,
                      std::vector<double> q_desired = {0, 0, 0}) {
  TrajectoryProgress p;
  p.id = 7;
  p.state = state;
  p.elapsed = elapsed;
  p.n = 3;
  std::copy(q_measured.begin(), q_measured.end(), p.q_measured.begin());
  std::copy(q_desired.begin(), q_desired.end(), p.q_desired.begin());
  return p;
}

TEST(Goal, ItsJointsMustBeTheChainsInAnyOrderAndItsTolerancesNameThem) {
  EXPECT_NO_THROW(TrajectoryGoal({"c", "a", "b"}, kChain, {}, {}, 1.0));
  EXPECT_THROW(TrajectoryGoal({"a", "b"}, kChain, {}, {}, 1.0), fdcc_bridge::JointOrderError);
  EXPECT_THROW(TrajectoryGoal({"a", "b", "x"}, kChain, {}, {}, 1.0), fdcc_bridge::JointOrderError);
  EXPECT_THROW(TrajectoryGoal(kChain, kChain, {{"x", 0.1, 0.0}}, {}, 1.0), fdcc_bridge::TrajectoryError);
  EXPECT_THROW(TrajectoryGoal(kChain, kChain, {}, {{"a", NAN, 0.0}}, 1.0), fdcc_bridge::TrajectoryError);
}

TEST(Goal, PathAndGoalTolerancesAsControlMsgsDefinesThem) {
  // A path tolerance on b only; a goal tolerance on a and c (c's 0: the
  // default, unchecked), 0.5 s to come within it.
  TrajectoryGoal goal(kChain, kChain, {{"b", 0.01, 0.0}}, {{"a", 0.02, 0.0}, {"c", 0.0, 0.0}}, 0.5);
  goal.set_id(7);
  goal.set_final({1.0, 2.0, 3.0});
  EXPECT_EQ(goal.judge(at(Following::kRunning, 1.0, {0.5, 0.005, 9.0})).outcome, GoalOutcome::kRunning)
      << "a and c have no path tolerance; b is within its";
  const auto off = goal.judge(at(Following::kRunning, 1.1, {0.0, 0.02, 0.0}));
  EXPECT_EQ(off.outcome, GoalOutcome::kPathToleranceViolated);
  EXPECT_NE(off.text.find("'b'"), std::string::npos) << off.text;
  TrajectoryProgress other = at(Following::kRunning, 1.1, {0.0, 0.02, 0.0});
  other.id = 8;
  EXPECT_EQ(goal.judge(other).outcome, GoalOutcome::kRunning) << "another plan's progress";
  // At the end: a 0.03 off (beyond 0.02), for up to 0.5 s.
  EXPECT_EQ(goal.judge(at(Following::kEnded, 4.0, {0.97, 2.0, 0.0})).outcome, GoalOutcome::kRunning);
  EXPECT_EQ(goal.judge(at(Following::kEnded, 4.4, {0.97, 2.0, 0.0})).outcome, GoalOutcome::kRunning);
  const auto late = goal.judge(at(Following::kEnded, 4.6, {0.97, 2.0, 0.0}));
  EXPECT_EQ(late.outcome, GoalOutcome::kGoalToleranceViolated);
  EXPECT_NE(late.text.find("'a'"), std::string::npos) << late.text;
  TrajectoryGoal settles(kChain, kChain, {}, {{"a", 0.02, 0.0}}, 0.5);
  settles.set_id(7);
  settles.set_final({1.0, 2.0, 3.0});
  EXPECT_EQ(settles.judge(at(Following::kEnded, 4.0, {0.97, 2.0, 0.0})).outcome, GoalOutcome::kRunning);
  EXPECT_EQ(settles.judge(at(Following::kEnded, 4.3, {0.99, 2.0, 0.0})).outcome, GoalOutcome::kSucceeded);
  EXPECT_EQ(settles.judge(at(Following::kInterrupted, 4.3, {0, 0, 0})).outcome, GoalOutcome::kAborted);
  EXPECT_EQ(settles.judge(at(Following::kSensorLost, 4.3, {0, 0, 0})).outcome, GoalOutcome::kAborted);
  EXPECT_EQ(settles.judge(at(Following::kCancelled, 4.3, {0, 0, 0})).outcome, GoalOutcome::kCancelled);
}

}  // namespace
