// trajectory_goal.h: a FollowJointTrajectory goal without the framework
// (docs/architecture.md, "Trajectories"): the goal's joints mapped to the
// chain, its tolerances, and the verdict on each progress snapshot, as
// control_msgs defines them and ros_controllers' joint_trajectory_controller
// applies them: a position or velocity tolerance > 0 is checked, 0 takes
// the controller's default (unchecked), < 0 is unchecked; the path
// tolerance while the trajectory runs, the goal tolerance from its end for
// goal_time_tolerance (0: trajectory/goal_time).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "fdcc_bridge/joint_order.h"
#include "fdcc_bridge/trajectory_follower.h"

namespace fdcc_bridge {

/// A tolerance per joint as a goal names it.
struct NamedTolerance {
  std::string joint;
  double position = 0.0, velocity = 0.0;
};

/// What a goal comes to.
enum class GoalOutcome {
  kRunning,
  kSucceeded,
  kPathToleranceViolated,
  kGoalToleranceViolated,
  kCancelled,
  kAborted,  // taken over, the sensor lost, the controller restarted
};

struct GoalVerdict {
  GoalOutcome outcome = GoalOutcome::kRunning;
  std::string text;  // why, for the result's error_string
};

class TrajectoryGoal {
 public:
  TrajectoryGoal() = default;
  /// `names`: the goal's joints, which must be the chain's (`chain`) in
  /// any order (else JointOrderError: INVALID_JOINTS); the tolerances by
  /// joint name (a name not on the chain: TrajectoryError); `goal_time_s`:
  /// how long after the end the goal tolerance may take. Not real-time
  /// safe.
  TrajectoryGoal(const std::vector<std::string>& names, const std::vector<std::string>& chain,
                 const std::vector<NamedTolerance>& path, const std::vector<NamedTolerance>& goal, double goal_time_s);

  /// The last point's positions, chain order: what the goal tolerance
  /// measures against.
  void set_final(std::vector<double> q_chain) { q_final_ = std::move(q_chain); }

  /// The follower's id of the plan that runs this goal.
  void set_id(std::uint64_t id) noexcept { id_ = id; }
  std::uint64_t id() const noexcept { return id_; }
  const JointOrder& order() const noexcept { return order_; }

  /// The verdict on the follower's progress of this goal (its id). Not
  /// real-time: builds text.
  GoalVerdict judge(const TrajectoryProgress& p);

 private:
  struct Tolerance {
    double position = -1.0, velocity = -1.0;
  };
  std::vector<Tolerance> tolerances(const std::vector<NamedTolerance>& given) const;
  /// The first joint out of `t` ("" if none), with what it was off by.
  std::string out_of(const std::vector<Tolerance>& t, const double* q_error, const double* qd) const;

  std::uint64_t id_ = 0;
  std::vector<std::string> chain_;
  JointOrder order_;
  std::vector<Tolerance> path_, goal_;
  double goal_time_ = 1.0;
  std::vector<double> q_final_;
  double ended_at_ = -1.0;  // the progress' elapsed time when it first was at its end
};

}  // namespace fdcc_bridge
