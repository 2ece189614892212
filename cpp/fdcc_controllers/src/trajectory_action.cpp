#include "fdcc_controllers/trajectory_action.h"

#include <ros/console.h>

#include <algorithm>
#include <cmath>

namespace fdcc_controllers {
namespace {

/// A goal refused: the result code and why.
struct Refusal {
  int code;
  std::string text;
};

/// Feedback and monitoring rate (Hz), as joint_trajectory_controller's
/// action_monitor_rate.
constexpr double kMonitorRate = 25.0;

}  // namespace

TrajectoryAction::TrajectoryAction(const ros::NodeHandle& nh, Context context)
    : c_(std::move(context)), chain_(c_.model->joint_names()), nh_(nh) {
  nh_.setCallbackQueue(&queue_);
  server_ = std::make_unique<Server>(
      nh_, "follow_joint_trajectory", [this](GoalHandle h) { on_goal(h); }, [this](GoalHandle h) { on_cancel(h); },
      false);
  server_->start();
  timer_ = nh_.createTimer(ros::Duration(1.0 / kMonitorRate), &TrajectoryAction::on_timer, this);
  spinner_ = std::make_unique<ros::AsyncSpinner>(1, &queue_);
  spinner_->start();
}

TrajectoryAction::~TrajectoryAction() {
  spinner_->stop();
  timer_.stop();
  if (active_) cancel_active("the controller stopped", true);
  server_.reset();
}

void TrajectoryAction::refresh() {
  fdcc_bridge::TrajectoryProgress p;
  while (c_.core->trajectory().take_progress(p)) last_ = p;
}

std::unique_ptr<fdcc_bridge::TrajectoryPlan> TrajectoryAction::plan(
    const control_msgs::FollowJointTrajectoryGoal& goal, std::optional<fdcc_bridge::TrajectoryGoal>& judge) {
  const trajectory_msgs::JointTrajectory& t = goal.trajectory;
  const std::size_t n = chain_.size();
  if (!c_.core->health().running) throw Refusal{Result::INVALID_GOAL, "the controller is not running"};
  if (c_.busy) {
    const std::string why = c_.busy();
    if (!why.empty()) throw Refusal{Result::INVALID_GOAL, why};
  }
  if (t.points.empty()) throw Refusal{Result::INVALID_GOAL, "no points"};
  std::vector<fdcc_bridge::NamedTolerance> path, at_goal;
  for (const auto& k : goal.path_tolerance) path.push_back({k.name, k.position, k.velocity});
  for (const auto& k : goal.goal_tolerance) at_goal.push_back({k.name, k.position, k.velocity});
  try {
    const double goal_time = goal.goal_time_tolerance.toSec() > 0.0 ? goal.goal_time_tolerance.toSec() : c_.goal_time;
    judge.emplace(t.joint_names, chain_, path, at_goal, goal_time);
  } catch (const fdcc_bridge::JointOrderError& e) {
    throw Refusal{Result::INVALID_JOINTS, std::string("the goal's joints: ") + e.what()};
  } catch (const fdcc_bridge::TrajectoryError& e) {
    throw Refusal{Result::INVALID_GOAL, e.what()};
  }
  const fdcc_bridge::JointOrder& order = judge->order();
  // Where the trajectory starts: a running one's point (its velocity too),
  // else the virtual arm, at rest.
  refresh();
  const bool running = active_ && last_.id == judge_->id() && last_.state == fdcc_bridge::Following::kRunning;
  fdcc_bridge::TrajectoryPoint start;
  const auto& from = running ? last_.q_desired : last_.q_command;
  start.q.assign(from.begin(), from.begin() + n);
  if (running) start.qd.assign(last_.qd_desired.begin(), last_.qd_desired.begin() + n);
  if (!last_.cycled || last_.n != n) {
    // No update yet since the (re)start: the command is not the arm's yet.
    throw Refusal{Result::INVALID_GOAL, "the controller has not run a cycle since it started"};
  }
  std::vector<fdcc_bridge::TrajectoryPoint> points(t.points.size());
  for (std::size_t k = 0; k < t.points.size(); ++k) {
    const auto& in = t.points[k];
    const auto chain_order = [&](const std::vector<double>& v, const char* what) {
      if (v.empty()) return std::vector<double>();
      if (v.size() != n) {
        throw Refusal{Result::INVALID_GOAL, "point " + std::to_string(k) + ": " + std::to_string(v.size()) + " " +
                                                what + " for " + std::to_string(n) + " joints"};
      }
      std::vector<double> out(n);
      order.to_chain(v.data(), out.data());
      return out;
    };
    points[k].time = in.time_from_start.toSec();
    points[k].q = chain_order(in.positions, "positions");
    points[k].qd = chain_order(in.velocities, "velocities");
    points[k].qdd = chain_order(in.accelerations, "accelerations");
    if (points[k].q.size() == n && c_.model->check_positions(points[k].q.data(), 0.0) != FDCC_OK) {
      throw Refusal{Result::INVALID_GOAL, "point " + std::to_string(k) + ": " + fdcc_last_error()};
    }
  }
  // The trajectory's clock: from its stamp (0: now), as
  // joint_trajectory_controller takes it.
  const ros::Time now = ros::Time::now();
  const ros::Time begins = t.header.stamp.isZero() ? now : t.header.stamp;
  double start_time = (now - begins).toSec();
  if (start_time >= points.back().time) {
    throw Refusal{Result::OLD_HEADER_TIMESTAMP,
                  "the trajectory ended " + std::to_string(start_time - points.back().time) + " s ago"};
  }
  if (start_time > 0.0) {
    // Begun already: from where the arm is now to the points still ahead,
    // on the trajectory's clock (what is past is skipped, not jumped to).
    points.erase(std::remove_if(points.begin(), points.end(),
                                [&](const fdcc_bridge::TrajectoryPoint& p) { return p.time <= start_time; }),
                 points.end());
    for (auto& p : points) p.time -= start_time;
    start_time = 0.0;
  }
  try {
    auto p = std::make_unique<fdcc_bridge::TrajectoryPlan>(fdcc_bridge::JointTrajectory(start, points), *c_.model,
                                                           c_.frames, start_time);
    judge->set_final(points.back().q);
    if (running) p->continue_from(last_.id, last_.time);
    return p;
  } catch (const fdcc_bridge::TrajectoryError& e) {
    throw Refusal{Result::INVALID_GOAL, e.what()};
  } catch (const fdcc::Error& e) {
    throw Refusal{Result::INVALID_GOAL, e.what()};
  }
}

void TrajectoryAction::on_goal(GoalHandle handle) {
  std::optional<fdcc_bridge::TrajectoryGoal> judge;
  std::unique_ptr<fdcc_bridge::TrajectoryPlan> p;
  try {
    p = plan(*handle.getGoal(), judge);
  } catch (const Refusal& r) {
    Result result;
    result.error_code = r.code;
    result.error_string = r.text;
    ROS_WARN("%s: follow_joint_trajectory goal rejected: %s", c_.ns.c_str(), r.text.c_str());
    handle.setRejected(result, r.text);
    return;
  }
  handle.setAccepted();
  // (The new plan takes over from the running one where it is.)
  if (active_) cancel_active("replaced by a newer goal", false);
  judge->set_id(c_.core->trajectory().post(std::move(p)));
  active_ = handle;
  judge_ = std::move(judge);
}

void TrajectoryAction::on_cancel(GoalHandle handle) {
  if (!active_ || *active_ != handle) return;
  cancel_active("cancelled: the target holds where the trajectory had reached", true);
}

void TrajectoryAction::cancel_active(const std::string& why, bool stop) {
  if (stop) c_.core->trajectory().cancel(judge_->id());
  Result result;
  result.error_code = Result::SUCCESSFUL;
  result.error_string = why;
  active_->setCanceled(result, why);
  active_.reset();
}

void TrajectoryAction::on_timer(const ros::TimerEvent&) {
  refresh();
  if (!active_ || last_.id != judge_->id()) return;
  publish_feedback();
  const fdcc_bridge::GoalVerdict verdict = judge_->judge(last_);
  if (verdict.outcome != fdcc_bridge::GoalOutcome::kRunning) finish(verdict);
}

void TrajectoryAction::publish_feedback() {
  const std::size_t n = chain_.size();
  control_msgs::FollowJointTrajectoryFeedback f;
  f.header.stamp = ros::Time::now();
  f.joint_names = c_.joints;
  const fdcc_bridge::JointOrder& driver = c_.core->joint_order();
  const auto in_driver_order = [&](const std::array<double, fdcc_bridge::kMaxTrajectoryJoints>& chain_values) {
    std::vector<double> out(n);
    driver.to_driver(chain_values.data(), out.data());
    return out;
  };
  f.desired.positions = in_driver_order(last_.q_desired);
  f.desired.velocities = in_driver_order(last_.qd_desired);
  // The trajectory's own time: behind the clock's while held back.
  f.desired.time_from_start = ros::Duration(std::max(0.0, last_.time));
  f.actual.positions = in_driver_order(last_.q_measured);
  f.actual.velocities = in_driver_order(last_.qd_command);
  f.actual.time_from_start = ros::Duration(last_.elapsed);
  f.error.positions.resize(n);
  f.error.velocities.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    f.error.positions[k] = f.desired.positions[k] - f.actual.positions[k];
    f.error.velocities[k] = f.desired.velocities[k] - f.actual.velocities[k];
  }
  f.error.time_from_start = f.actual.time_from_start - f.desired.time_from_start;
  active_->publishFeedback(f);
}

void TrajectoryAction::finish(const fdcc_bridge::GoalVerdict& verdict) {
  using fdcc_bridge::GoalOutcome;
  Result result;
  result.error_string = verdict.text;
  switch (verdict.outcome) {
    case GoalOutcome::kSucceeded:
      result.error_code = Result::SUCCESSFUL;
      active_->setSucceeded(result, verdict.text);
      break;
    case GoalOutcome::kCancelled:
      result.error_code = Result::SUCCESSFUL;
      active_->setCanceled(result, verdict.text);
      break;
    case GoalOutcome::kPathToleranceViolated:
    case GoalOutcome::kGoalToleranceViolated:
      // Stop where the trajectory has reached, as joint_trajectory_controller
      // holds on a violation.
      c_.core->trajectory().cancel(judge_->id());
      result.error_code = verdict.outcome == GoalOutcome::kPathToleranceViolated ? Result::PATH_TOLERANCE_VIOLATED
                                                                                 : Result::GOAL_TOLERANCE_VIOLATED;
      ROS_WARN("%s: follow_joint_trajectory aborted: %s", c_.ns.c_str(), verdict.text.c_str());
      active_->setAborted(result, verdict.text);
      break;
    case GoalOutcome::kAborted:
    case GoalOutcome::kRunning:
      // control_msgs has no code for a goal the controller stopped: the
      // text says why.
      result.error_code = Result::PATH_TOLERANCE_VIOLATED;
      ROS_WARN("%s: follow_joint_trajectory aborted: %s", c_.ns.c_str(), verdict.text.c_str());
      active_->setAborted(result, verdict.text);
      break;
  }
  active_.reset();
}

}  // namespace fdcc_controllers
