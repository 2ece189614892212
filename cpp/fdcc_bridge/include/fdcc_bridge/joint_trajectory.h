// joint_trajectory.h: a joint trajectory as control_msgs/FollowJointTrajectory
// hands it over, sampled in time (docs/architecture.md, "Trajectories"):
// between two points the polynomial of the order the later one gives, as
// ros_controllers' joint_trajectory_controller does: positions only, a
// straight line; with velocities, a cubic; with accelerations too, a
// quintic (what the earlier one leaves out is zero). Built off the real-time thread; sampled on it without
// allocating.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace fdcc_bridge {

/// One point: the time from the trajectory's start (s) and, per joint in
/// the chain's order, the position and, where given, velocity and
/// acceleration (empty: not given).
struct TrajectoryPoint {
  double time = 0.0;
  std::vector<double> q, qd, qdd;
};

/// A trajectory that cannot be followed, and why (for INVALID_GOAL).
class TrajectoryError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class JointTrajectory {
 public:
  JointTrajectory() = default;

  /// From the state the arm is in (`start`: its time is 0, velocities and
  /// accelerations as known, usually zero) through `points`, whose times
  /// must increase from above 0 and whose sizes must be the chain's
  /// (velocities and accelerations all or none per point); every value
  /// finite. A first point at time 0 is a planner's start state (MoveIt's
  /// plans begin with one): it is checked and skipped. Throws TrajectoryError saying which point and what. Not
  /// real-time safe.
  JointTrajectory(const TrajectoryPoint& start, const std::vector<TrajectoryPoint>& points);

  std::size_t dof() const noexcept { return dof_; }
  bool empty() const noexcept { return segments_.empty(); }
  /// The last point's time (s).
  double duration() const noexcept { return segments_.empty() ? 0.0 : segments_.back().t1; }
  /// The points as given (the start first).
  const std::vector<TrajectoryPoint>& points() const noexcept { return points_; }

  /// The state at time t (s from the start): before 0 the start, after the
  /// end the last point at rest. q, qd, qdd: dof() writable doubles each (qd
  /// and qdd may be null). Real-time safe.
  void sample(double t, double* q, double* qd, double* qdd) const noexcept;

 private:
  /// One joint's polynomial on [t0, t1]: c[0] + c[1] s + ... + c[5] s^5, s = t - t0.
  struct Segment {
    double t0, t1;
    std::size_t first;  // its first joint's coefficients in coefficients_
  };
  std::size_t dof_ = 0;
  std::vector<TrajectoryPoint> points_;
  std::vector<Segment> segments_;
  std::vector<double> coefficients_;  // 6 per joint per segment
};

}  // namespace fdcc_bridge
