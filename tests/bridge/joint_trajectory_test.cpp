// The bridge's joint trajectory (cpp/fdcc_bridge/joint_trajectory.h)
// against closed forms: points taken from a polynomial of the segment's
// order are followed exactly between them (a line, a cubic, a quintic),
// each segment meets the points it was given, and a trajectory that cannot
// be followed is refused saying which point and why.
#include <fdcc_bridge/joint_trajectory.h>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace {

using fdcc_bridge::JointTrajectory;
using fdcc_bridge::TrajectoryError;
using fdcc_bridge::TrajectoryPoint;

/// A point of the polynomial p (coefficients, lowest first) at time t, for
/// two joints (the second the first's negative), with `order` derivatives.
TrajectoryPoint from(const std::vector<double>& p, double t, int order) {
  double q = 0, v = 0, a = 0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    q += p[k] * std::pow(t, k);
    if (k >= 1) v += k * p[k] * std::pow(t, k - 1);
    if (k >= 2) a += k * (k - 1) * p[k] * std::pow(t, k - 2);
  }
  TrajectoryPoint pt;
  pt.time = t;
  pt.q = {q, -q};
  if (order >= 1) pt.qd = {v, -v};
  if (order >= 2) pt.qdd = {a, -a};
  return pt;
}

void follows_exactly(const std::vector<double>& p, int order) {
  const std::vector<double> times{0.4, 1.1, 1.5};
  std::vector<TrajectoryPoint> points;
  for (double t : times) points.push_back(from(p, t, order));
  const JointTrajectory traj(from(p, 0.0, order), points);
  EXPECT_DOUBLE_EQ(traj.duration(), 1.5);
  for (double t = 0.0; t <= 1.5; t += 0.01) {
    double q[2], qd[2], qdd[2];
    traj.sample(t, q, qd, qdd);
    const TrajectoryPoint want = from(p, t, 2);
    EXPECT_NEAR(q[0], want.q[0], 1e-12) << "t " << t;
    EXPECT_NEAR(q[1], want.q[1], 1e-12) << "t " << t;
    if (order >= 1) {
      EXPECT_NEAR(qd[0], want.qd[0], 1e-10) << "t " << t;
    }
    if (order >= 2) {
      EXPECT_NEAR(qdd[0], want.qdd[0], 1e-9) << "t " << t;
    }
  }
}

TEST(JointTrajectory, PositionsOnlyFollowALineBetweenThePoints) { follows_exactly({0.3, -0.7}, 0); }

TEST(JointTrajectory, WithVelocitiesACubicIsFollowedExactly) { follows_exactly({0.3, -0.7, 0.9, -0.4}, 1); }

TEST(JointTrajectory, WithAccelerationsAQuinticIsFollowedExactly) {
  follows_exactly({0.3, -0.7, 0.9, -0.4, 0.25, -0.08}, 2);
}

TEST(JointTrajectory, PositionsOnlyBetweenTwoPointsOfACubicAreLinear) {
  // Only positions: the segments are straight, whatever lies between.
  const std::vector<double> p{0.0, 1.0, -2.0, 1.0};
  const JointTrajectory traj(from(p, 0.0, 0), {from(p, 1.0, 0), from(p, 2.0, 0)});
  double q[2], qd[2];
  traj.sample(0.5, q, qd, nullptr);
  const double q1 = from(p, 1.0, 0).q[0];
  EXPECT_NEAR(q[0], 0.5 * q1, 1e-15);
  EXPECT_NEAR(qd[0], q1, 1e-15);
}

TEST(JointTrajectory, AStartWithoutVelocitiesStartsAtRestIntoACubic) {
  // The arm's state gives positions only; the goal's point a velocity: the
  // cubic from rest, p(t) = 3 t^2 - 2 t^3 + v (t^3 - t^2) on [0, 1].
  TrajectoryPoint start;
  start.q = {0.0, 0.0};
  TrajectoryPoint end;
  end.time = 1.0;
  end.q = {1.0, 1.0};
  end.qd = {0.5, 0.0};
  const JointTrajectory traj(start, {end});
  for (double t = 0.0; t <= 1.0; t += 0.05) {
    double q[2], qd[2];
    traj.sample(t, q, qd, nullptr);
    EXPECT_NEAR(q[0], 3 * t * t - 2 * t * t * t + 0.5 * (t * t * t - t * t), 1e-14) << t;
    EXPECT_NEAR(qd[0], 6 * t - 6 * t * t + 0.5 * (3 * t * t - 2 * t), 1e-13) << t;
  }
  double q[2], qd[2];
  traj.sample(std::numeric_limits<double>::quiet_NaN(), q, qd, nullptr);
  EXPECT_EQ(q[0], 0.0) << "a NaN time is the start, never a NaN position";
}

TEST(JointTrajectory, BeforeTheStartIsTheStartAndAfterTheEndTheLastPointAtRest) {
  TrajectoryPoint start;
  start.q = {0.0, 1.0};
  TrajectoryPoint end;
  end.time = 2.0;
  end.q = {1.0, 0.0};
  end.qd = {0.3, 0.0};
  const JointTrajectory traj(start, {end});
  double q[2], qd[2], qdd[2];
  traj.sample(-1.0, q, qd, qdd);
  EXPECT_DOUBLE_EQ(q[0], 0.0);
  EXPECT_DOUBLE_EQ(q[1], 1.0);
  traj.sample(5.0, q, qd, qdd);
  EXPECT_NEAR(q[0], 1.0, 1e-15);
  EXPECT_NEAR(q[1], 0.0, 1e-15);
  EXPECT_EQ(qd[0], 0.0);
  EXPECT_EQ(qdd[0], 0.0);
}

TEST(JointTrajectory, ATrajectoryThatCannotBeFollowedIsRefusedSayingWhy) {
  TrajectoryPoint start;
  start.q = {0.0, 0.0};
  const auto why = [&](const std::vector<TrajectoryPoint>& points) {
    try {
      JointTrajectory traj(start, points);
    } catch (const TrajectoryError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  TrajectoryPoint ok;
  ok.time = 1.0;
  ok.q = {0.1, 0.2};
  EXPECT_EQ(why({ok}), "accepted");
  EXPECT_EQ(why({}), "no points");
  TrajectoryPoint p = ok;
  p.q = {0.1};
  EXPECT_EQ(why({p}), "point 1 has 1 positions for 2 joints");
  p = ok;
  p.qd = {0.0};
  EXPECT_EQ(why({p}), "point 1: velocities for some joints only");
  p = ok;
  p.qdd = {0.0, 0.0};
  EXPECT_EQ(why({p}), "point 1: accelerations without velocities");
  p = ok;
  p.q[1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(why({p}), "point 1 has a NaN or an infinite value");
  TrajectoryPoint later = ok;
  later.time = 1.0;
  EXPECT_EQ(why({ok, later}), "point 2's time_from_start (1.000000 s) is not after the one before");
  p = ok;
  p.time = -0.5;
  EXPECT_EQ(why({p}), "point 1's time_from_start (-0.500000 s) is not after the one before");
  // A planner's start state at time 0 (MoveIt's first point) is skipped:
  // the trajectory starts from the arm's state.
  p = ok;
  p.time = 0.0;
  p.q = {5.0, 5.0};
  EXPECT_EQ(why({p}), "no point after the start state at time 0");
  EXPECT_EQ(why({p, ok}), "accepted");
  JointTrajectory from_start(start, {p, ok});
  EXPECT_EQ(from_start.points().size(), 2u) << "the arm's state and the one point after";
  double q[2];
  from_start.sample(0.5, q, nullptr, nullptr);
  EXPECT_NEAR(q[1], 0.1, 1e-12) << "halfway from the arm's state, not from the start state given";
  EXPECT_EQ(why({p, later, ok}), "point 3's time_from_start (1.000000 s) is not after the one before");
}

}  // namespace
