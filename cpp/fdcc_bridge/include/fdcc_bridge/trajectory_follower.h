// trajectory_follower.h: a joint trajectory executed compliantly
// (docs/architecture.md, "Trajectories"). Each update the engine's target
// pose is the forward kinematics of the trajectory's joints at the
// trajectory's time, led by the spring's lag so that the virtual tool is on
// the path rather than behind it; on a redundant arm the posture spring's
// rest posture is the trajectory's joints. The trajectory's time runs slower
// as the virtual tool falls behind its point and stops at
// trajectory/hold_back_distance: a push pauses the motion instead of
// building up a spring force.
//
// The plan (joints and the Cartesian path on a fine grid) is built off the
// real-time thread and handed over through a triple buffer the real-time side never
// allocates or frees.
#pragma once

#include <fdcc/fdcc.hpp>

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

#include "fdcc_bridge/frames.h"
#include "fdcc_bridge/joint_trajectory.h"
#include "fdcc_bridge/mailbox.h"

namespace fdcc_bridge {

/// The most joints a followed trajectory has (a progress snapshot's size).
constexpr std::size_t kMaxTrajectoryJoints = 32;

/// A trajectory ready to follow: its joints (chain order) and the
/// compliance frame's path (pose and twist, base frame) sampled every
/// `grid()` seconds, interpolated between.
class TrajectoryPlan {
 public:
  /// The compliance frame of the end effector pose model.forward_kinematics
  /// gives, through frames (the tool point and tcp_offset as for a target
  /// pose); `start_time`: the trajectory's time at the first update (s, > 0
  /// for a goal stamped in the past, < 0 for one that starts later). Throws TrajectoryError for more than
  /// kMaxTrajectoryJoints joints or a dof other than the model's, and
  /// fdcc::Error from the kinematics. Not real-time safe.
  TrajectoryPlan(JointTrajectory joints, const fdcc::Model& model, const Frames& frames, double start_time = 0.0);

  const JointTrajectory& joints() const noexcept { return joints_; }
  double start_time() const noexcept { return start_time_; }

  /// A plan that replaces plan `id`, built from its state at its time
  /// `time` (a progress snapshot): the update that takes it over starts it
  /// as much later as `id`'s time has run on since, so the point does not
  /// step back. Not real-time safe.
  void continue_from(std::uint64_t id, double time) noexcept {
    replaces_ = id;
    replaced_time_ = time;
  }
  std::uint64_t replaces() const noexcept { return replaces_; }
  double replaced_time() const noexcept { return replaced_time_; }
  double grid() const noexcept { return h_; }

  /// The compliance frame's pose and twist ([v; w], base axes) at time t,
  /// clamped to the trajectory. Real-time safe.
  void path(double t, fdcc_pose& pose, double twist[6]) const noexcept;

 private:
  JointTrajectory joints_;
  double start_time_ = 0.0;
  std::uint64_t replaces_ = 0;
  double replaced_time_ = 0.0;
  double h_ = 0.0;
  std::vector<std::array<double, 7>> poses_;   // position, quaternion (x, y, z, w)
  std::vector<std::array<double, 6>> twists_;  // central differences of poses_
};

/// What the follower is doing.
enum class Following : std::uint8_t {
  kIdle,         // no trajectory since the start
  kRunning,      // the trajectory's time runs (or waits, held back)
  kEnded,        // at its end: the target holds the last point
  kCancelled,    // cancel(): the target holds the point it had reached
  kInterrupted,  // a target pose or twist from elsewhere took over
  kSensorLost,   // the engine holds for a lost sensor; the trajectory stopped
  kRestarted,    // the controller was stopped or restarted
};

/// The follower's state after an update, for one non-real-time reader.
struct TrajectoryProgress {
  std::uint64_t id = 0;                // the plan's, 0: none
  Following state = Following::kIdle;
  double time = 0.0;                   // the trajectory's time (s)
  double rate = 1.0;                   // its speed against the clock, [0, 1]
  double distance = 0.0;               // virtual tool to the trajectory's point (m)
  double elapsed = 0.0;                // clock time since the plan began (s)
  bool cycled = false;                 // an update ran since the (re)start: the command is the arm's
  std::size_t n = 0;
  // Chain order: the trajectory's joints and velocities at its time (the
  // velocities at the held-back rate), the measured joints, the virtual
  // ones (the command) and the commanded velocities.
  std::array<double, kMaxTrajectoryJoints> q_desired{}, qd_desired{}, q_measured{}, q_command{}, qd_command{};
};

class TrajectoryFollower {
 public:
  TrajectoryFollower() = default;
  TrajectoryFollower(const TrajectoryFollower&) = delete;
  TrajectoryFollower& operator=(const TrajectoryFollower&) = delete;

  /// The chain's joints (at most kMaxTrajectoryJoints are reported). Not
  /// real-time safe.
  void bind(std::size_t n) noexcept;

  /// Hands a plan to the next update, which follows it from then on
  /// (replacing the one it followed). Returns its id (> 0). Any
  /// non-real-time thread.
  std::uint64_t post(std::unique_ptr<TrajectoryPlan> plan);
  /// Stops the plan `id` where its time has reached (no effect on another
  /// plan). Any thread.
  void cancel(std::uint64_t id) noexcept { cancel_.store(id); }
  /// The newest progress; false until an update wrote one since the last
  /// call. One non-real-time reader.
  bool take_progress(TrajectoryProgress& out) noexcept { return progress_.read(out); }

  /// The distance at which the trajectory's time stops (m, 0: never).
  void set_hold_back_distance(double d) noexcept { hold_back_.store(d); }

  // The real-time side (RealtimeCore::update).

  /// A target pose or twist came from elsewhere: the trajectory stops.
  void interrupt() noexcept;
  /// The controller stopped or restarted: the trajectory stops (a plan
  /// posted since is followed).
  void restart() noexcept;
  /// Before the engine's update: sets the target (and the posture) of the
  /// trajectory at its time, advanced by period_s at the held-back rate.
  /// q_measured: chain order. Real-time safe.
  void before_update(fdcc::Controller& ctrl, double period_s, const double* q_measured) noexcept;
  /// After each update: the command (chain order, the last good one) for
  /// the progress, which it publishes. Real-time safe.
  void after_update(const double* q_command, const double* qd_command) noexcept;

 private:
  void take_posted() noexcept;
  void stop(Following why) noexcept;
  void set_target(fdcc::Controller& ctrl, bool lead) noexcept;

  // The plans' hand-over: a triple buffer as Mailbox's (post() owns
  // slots_[back_], the real-time side slots_[front_], neither the middle
  // one), with the plans owned here so the real-time side frees nothing.
  struct Slot {
    std::unique_ptr<TrajectoryPlan> plan;
    std::uint64_t id = 0;
  };
  static constexpr std::uint8_t kIndex = 0x3;
  static constexpr std::uint8_t kFresh = 0x4;
  std::mutex post_mutex_;  // serialises post()
  std::array<Slot, 3> slots_;
  std::uint8_t back_ = 0;                // post()'s, under post_mutex_
  std::atomic<std::uint8_t> middle_{1};  // the handed-over slot and the fresh bit
  std::uint8_t front_ = 2;               // the real-time side's
  std::uint64_t next_id_ = 0;            // under post_mutex_
  std::atomic<std::uint64_t> cancel_{0};
  std::atomic<double> hold_back_{0.05};

  // The real-time side's own.
  const TrajectoryPlan* plan_ = nullptr;
  TrajectoryProgress now_;
  std::array<double, kMaxTrajectoryJoints> qdd_{};
  Mailbox<TrajectoryProgress> progress_;
};

}  // namespace fdcc_bridge
