#include "fdcc_bridge/trajectory_goal.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace fdcc_bridge {

TrajectoryGoal::TrajectoryGoal(const std::vector<std::string>& names, const std::vector<std::string>& chain,
                               const std::vector<NamedTolerance>& path, const std::vector<NamedTolerance>& goal,
                               double goal_time_s)
    : chain_(chain), order_(names, chain), goal_time_(goal_time_s), q_final_(chain.size(), 0.0) {
  path_ = tolerances(path);
  goal_ = tolerances(goal);
}

std::vector<TrajectoryGoal::Tolerance> TrajectoryGoal::tolerances(const std::vector<NamedTolerance>& given) const {
  std::vector<Tolerance> t(chain_.size());
  for (const NamedTolerance& g : given) {
    const auto it = std::find(chain_.begin(), chain_.end(), g.joint);
    if (it == chain_.end()) throw TrajectoryError("a tolerance for '" + g.joint + "', which is not on the chain");
    if (!std::isfinite(g.position) || !std::isfinite(g.velocity)) {
      throw TrajectoryError("the tolerance for '" + g.joint + "' is not finite");
    }
    // 0 is the controller's default, which checks nothing (as
    // joint_trajectory_controller's defaults); < 0 checks nothing either.
    Tolerance& k = t[static_cast<std::size_t>(it - chain_.begin())];
    k.position = g.position > 0.0 ? g.position : -1.0;
    k.velocity = g.velocity > 0.0 ? g.velocity : -1.0;
  }
  return t;
}

std::string TrajectoryGoal::out_of(const std::vector<Tolerance>& t, const double* q_error, const double* qd) const {
  char text[200];
  for (std::size_t j = 0; j < t.size(); ++j) {
    if (t[j].position > 0.0 && std::abs(q_error[j]) > t[j].position) {
      std::snprintf(text, sizeof text, "'%s' is %.6g rad (or m) off, beyond its tolerance of %.6g", chain_[j].c_str(),
                    q_error[j], t[j].position);
      return text;
    }
    if (t[j].velocity > 0.0 && std::abs(qd[j]) > t[j].velocity) {
      std::snprintf(text, sizeof text, "'%s' moves at %.6g rad/s (or m/s), beyond its tolerance of %.6g",
                    chain_[j].c_str(), qd[j], t[j].velocity);
      return text;
    }
  }
  return "";
}

GoalVerdict TrajectoryGoal::judge(const TrajectoryProgress& p) {
  if (p.id != id_) return {};
  const std::size_t n = std::min(p.n, chain_.size());
  std::vector<double> error(n), zero(n, 0.0);
  switch (p.state) {
    case Following::kIdle:
      return {};
    case Following::kRunning: {
      // The path tolerance: the measured joints against the trajectory's
      // at its time (a push that holds the time back still counts).
      for (std::size_t j = 0; j < n; ++j) error[j] = p.q_desired[j] - p.q_measured[j];
      const std::string off = out_of(path_, error.data(), zero.data());
      if (off.empty()) return {};
      return {GoalOutcome::kPathToleranceViolated, "path tolerance violated: " + off};
    }
    case Following::kEnded: {
      if (ended_at_ < 0.0) ended_at_ = p.elapsed;
      for (std::size_t j = 0; j < n; ++j) error[j] = q_final_[j] - p.q_measured[j];
      const std::string off = out_of(goal_, error.data(), p.qd_command.data());
      if (off.empty()) return {GoalOutcome::kSucceeded, ""};
      if (p.elapsed - ended_at_ <= goal_time_) return {};
      char after[80];
      std::snprintf(after, sizeof after, " %.3g s after the trajectory's end", p.elapsed - ended_at_);
      return {GoalOutcome::kGoalToleranceViolated, "goal tolerance violated" + std::string(after) + ": " + off};
    }
    case Following::kCancelled:
      return {GoalOutcome::kCancelled, "cancelled: the target holds where the trajectory had reached"};
    case Following::kInterrupted:
      return {GoalOutcome::kAborted,
              "a target_frame (or target_twist) message took over: the trajectory was stopped where it was"};
    case Following::kSensorLost:
      return {GoalOutcome::kAborted, "the force-torque sensor was lost: the controller holds"};
    case Following::kRestarted:
      return {GoalOutcome::kAborted, "the controller was stopped or restarted"};
  }
  return {};
}

}  // namespace fdcc_bridge
