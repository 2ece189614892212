#include "fdcc_bridge/joint_trajectory.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace fdcc_bridge {
namespace {

using Coefficients = std::array<double, 6>;

/// The polynomial from (p0, v0, a0) to (p1, v1, a1) over a duration T: a
/// quintic; with the accelerations unknown (pass has_acc false) a cubic;
/// with the velocities unknown too a straight line.
Coefficients segment(double p0, double v0, double a0, double p1, double v1, double a1, double T, bool has_vel,
                     bool has_acc) {
  Coefficients c{p0, 0.0, 0.0, 0.0, 0.0, 0.0};
  if (!has_vel) {
    c[1] = (p1 - p0) / T;
    return c;
  }
  const double T2 = T * T, T3 = T2 * T;
  if (!has_acc) {
    c[1] = v0;
    c[2] = (3.0 * (p1 - p0) - (2.0 * v0 + v1) * T) / T2;
    c[3] = (2.0 * (p0 - p1) + (v0 + v1) * T) / T3;
    return c;
  }
  const double T4 = T3 * T, T5 = T4 * T;
  c[1] = v0;
  c[2] = 0.5 * a0;
  c[3] = (20.0 * (p1 - p0) - (8.0 * v1 + 12.0 * v0) * T - (3.0 * a0 - a1) * T2) / (2.0 * T3);
  c[4] = (30.0 * (p0 - p1) + (14.0 * v1 + 16.0 * v0) * T + (3.0 * a0 - 2.0 * a1) * T2) / (2.0 * T4);
  c[5] = (12.0 * (p1 - p0) - 6.0 * (v1 + v0) * T - (a0 - a1) * T2) / (2.0 * T5);
  return c;
}

void check_point(const TrajectoryPoint& p, std::size_t index, std::size_t dof) {
  const std::string at = "point " + std::to_string(index);
  if (p.q.size() != dof) {
    throw TrajectoryError(at + " has " + std::to_string(p.q.size()) + " positions for " + std::to_string(dof) +
                          " joints");
  }
  if (!p.qd.empty() && p.qd.size() != dof) throw TrajectoryError(at + ": velocities for some joints only");
  if (!p.qdd.empty() && p.qdd.size() != dof) throw TrajectoryError(at + ": accelerations for some joints only");
  if (!p.qdd.empty() && p.qd.empty()) throw TrajectoryError(at + ": accelerations without velocities");
  const auto finite = [](const std::vector<double>& v) {
    return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
  };
  if (!std::isfinite(p.time) || !finite(p.q) || !finite(p.qd) || !finite(p.qdd)) {
    throw TrajectoryError(at + " has a NaN or an infinite value");
  }
}

}  // namespace

JointTrajectory::JointTrajectory(const TrajectoryPoint& start, const std::vector<TrajectoryPoint>& points)
    : dof_(start.q.size()) {
  if (points.empty()) throw TrajectoryError("no points");
  points_.reserve(points.size() + 1);
  points_.push_back(start);
  points_.front().time = 0.0;
  check_point(points_.front(), 0, dof_);
  // A first point at time 0 is a planner's start state (MoveIt's plans
  // begin so): the trajectory starts from `start`, the arm's state, instead.
  std::size_t first = 0;
  if (points.front().time == 0.0) {
    check_point(points.front(), 1, dof_);
    first = 1;
    if (points.size() == 1) throw TrajectoryError("no point after the start state at time 0");
  }
  double last = 0.0;
  for (std::size_t i = first; i < points.size(); ++i) {
    check_point(points[i], i + 1, dof_);
    if (!(points[i].time > last)) {
      throw TrajectoryError("point " + std::to_string(i + 1) + "'s time_from_start (" +
                            std::to_string(points[i].time) + " s) is not after the one before");
    }
    last = points[i].time;
    points_.push_back(points[i]);
  }
  coefficients_.reserve(6 * dof_ * points.size());
  for (std::size_t s = 0; s + 1 < points_.size(); ++s) {
    const TrajectoryPoint& a = points_[s];
    const TrajectoryPoint& b = points_[s + 1];
    // The segment's order is what its end point gives; what the point it
    // starts from leaves out is zero (the arm's state at rest).
    const bool has_vel = !b.qd.empty();
    const bool has_acc = has_vel && !b.qdd.empty();
    const auto at = [](const std::vector<double>& v, std::size_t j) { return v.empty() ? 0.0 : v[j]; };
    segments_.push_back({a.time, b.time, coefficients_.size()});
    for (std::size_t j = 0; j < dof_; ++j) {
      const Coefficients c = segment(a.q[j], at(a.qd, j), at(a.qdd, j), b.q[j], at(b.qd, j), at(b.qdd, j),
                                     b.time - a.time, has_vel, has_acc);
      coefficients_.insert(coefficients_.end(), c.begin(), c.end());
    }
  }
}

void JointTrajectory::sample(double t, double* q, double* qd, double* qdd) const noexcept {
  if (segments_.empty()) return;
  if (!std::isfinite(t)) t = 0.0;  // (a caller's fault: the start, never NaN)
  // Before the start: the start; after the end: the last point, at rest.
  const bool after = t >= segments_.back().t1;
  t = std::max(t, 0.0);
  auto seg = std::upper_bound(segments_.begin(), segments_.end(), t,
                              [](double x, const Segment& s) { return x < s.t1; });
  if (seg == segments_.end()) --seg;
  const double s = std::min(t, seg->t1) - seg->t0;
  for (std::size_t j = 0; j < dof_; ++j) {
    const double* c = &coefficients_[seg->first + 6 * j];
    q[j] = c[0] + s * (c[1] + s * (c[2] + s * (c[3] + s * (c[4] + s * c[5]))));
    if (qd) qd[j] = after ? 0.0 : c[1] + s * (2.0 * c[2] + s * (3.0 * c[3] + s * (4.0 * c[4] + s * 5.0 * c[5])));
    if (qdd) qdd[j] = after ? 0.0 : 2.0 * c[2] + s * (6.0 * c[3] + s * (12.0 * c[4] + s * 20.0 * c[5]));
  }
}

}  // namespace fdcc_bridge
