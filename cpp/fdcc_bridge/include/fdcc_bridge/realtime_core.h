// realtime_core.h: one control cycle of a framework's adapter, without the
// framework: the inputs posted from other threads (targets, posture,
// parameters, taring) handed to the real-time update through mailboxes,
// the sensor (sensor_input.h), the joint order (joint_order.h), the
// engine's update and the last good command, and what the update hands back
// (state, stabilizer, health) for the adapter to publish.
#pragma once

#include <fdcc/fdcc.hpp>

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

#include "fdcc_bridge/joint_order.h"
#include "fdcc_bridge/mailbox.h"
#include "fdcc_bridge/reading_average.h"
#include "fdcc_bridge/sensor_input.h"
#include "fdcc_bridge/trajectory_follower.h"

namespace fdcc_bridge {

/// The most joints a posture request carries.
constexpr std::size_t kMaxPostureJoints = 32;

/// Parameters without an fdcc_params field (added after ABI 3), set with
/// fdcc_controller_set_param: the table's static path and the value.
constexpr std::size_t kMaxExtraParams = 16;
struct ExtraParams {
  std::array<const char*, kMaxExtraParams> path;
  std::array<double, kMaxExtraParams> value;
  std::size_t n;
};

/// What the stabilizer does: the damping scale per compliance axis and the
/// oscillation index.
struct StabilizerSample {
  std::array<double, 6> scale;
  double index;
};

/// The counters and flags of the update, for diagnostics (any thread).
struct Health {
  bool running;                          // started, the last start accepted
  bool measurement_bad;                  // the last update's joints could not be true
  std::uint64_t failed_updates;          // failed updates so far, but for
  std::uint64_t measurement_rejections;  // joints that could not be true (each counted once)
  fdcc_status last_failure;              // the last other failure's status
  bool sensor_stale;
  bool sensor_frozen;                    // the same reading bit for bit past ft_sensor_freeze_timeout
  bool sensor_lost;                      // stale or frozen after a good reading: the engine holds
  bool holding;                          // the engine holds for a lost sensor
  std::uint64_t updates;                 // update() calls so far
  std::uint64_t overruns;                // updates that took longer than their period
  int near_limit;                        // a joint (chain index) commanded near a position limit; -1: none
  double stabilizer_scale;               // the largest damping scale of the last update (1: untouched)
  std::uint64_t rejected_readings;       // hardware sensor readings refused
};

class RealtimeCore {
 public:
  RealtimeCore() = default;
  RealtimeCore(const RealtimeCore&) = delete;
  RealtimeCore& operator=(const RealtimeCore&) = delete;

  /// The engine to drive (owned by the caller, outliving this), the
  /// driver's joint order, and whether the update feeds the sensor's
  /// reading (false: the motion controller, a zero wrench). Not real-time
  /// safe.
  void bind(fdcc::Controller* ctrl, JointOrder order, bool use_sensor);

  /// Watch the command against `model`'s position limits (the chain's,
  /// its joint order): a joint commanded within `margin` (rad or m) of one
  /// is in Health::near_limit. Not real-time safe.
  void watch_limits(const fdcc::Model& model, double margin);

  const JointOrder& joint_order() const noexcept { return order_; }
  SensorInput& sensor() noexcept { return sensor_; }
  const SensorInput& sensor() const noexcept { return sensor_; }

  // Posting, from any non-real-time thread (serialised inside); the next
  // update takes the newest of each.
  void post_target_pose(const fdcc_pose& pose);
  void post_target_wrench(const fdcc_wrench& wrench);
  /// A target twist ([v; w], base axes or the compliance frame's): refused
  /// unless finite and within FDCC_MAX_TARGET_SPEED and
  /// FDCC_MAX_TARGET_TURN_RATE, the engine's own limits; why says so ("with
  /// NaN/Inf rejected", "of ... rejected: at most ...").
  enum class Twist { kPosted, kNonFinite, kTooFast };
  Twist post_target_twist(const double twist[6], bool in_compliance_frame, std::string& why);
  /// The rest posture in chain order (checked by the caller), or nullptr:
  /// back to the posture at start. Refused (false) for a chain of more
  /// than kMaxPostureJoints joints.
  bool post_posture(const double* q_chain);
  void post_params(const fdcc_params& params, const ExtraParams& extra);

  /// Makes the reading of the next update the sensor's zero and waits (off
  /// the real-time thread) until an update has done so.
  /// kLost: the sensor is lost or the controller holds; a lost sensor's
  /// last reading is no zero to keep.
  enum class Tare { kDone, kNotRunning, kNoCycle, kLost };
  Tare tare(double timeout_s);

  /// While muted the sensor's wrench does not act in the engine
  /// (fdcc_controller_set_sensor_muted, told by the next update), though
  /// it is still read, watched for loss, tared and averaged by readings():
  /// tool identification turns the tool so. Any thread.
  void mute_sensor(bool muted) noexcept { muted_.store(muted); }

  /// The joint trajectory the updates follow (a target pose or twist
  /// posted, or a restart, stops it).
  TrajectoryFollower& trajectory() noexcept { return trajectory_; }

  /// How many times start() was accepted: a caller that waits across
  /// updates sees a restart.
  std::uint64_t starts() const noexcept { return starts_.load(); }

  /// The raw readings, measured joints and virtual speed of the accepted
  /// updates over a window, for one non-real-time reader.
  ReadingAverage& readings() noexcept { return readings_; }

  /// Restarts the engine at rest at q (driver order): holds still there,
  /// the target here, the targets posted before dropped. Real-time safe.
  fdcc_status start(const double* q) noexcept;

  /// The adapter stops calling update (its controller is stopped): not
  /// running until the next start, the trajectory stopped. Real-time safe.
  void stop() noexcept {
    running_.store(false);
    trajectory_.restart();
  }

  /// One control cycle at now_s (s, the clock of the sensor's stamps):
  /// takes the posted inputs and the sensor's reading, runs the engine and
  /// writes the commands in driver order (q_cmd, qd_cmd may be null). On
  /// any failure writes the last good command. Real-time safe: no
  /// allocation, lock, blocking or logging.
  fdcc_status update(double now_s, const double* q, double period_s, double* q_cmd, double* qd_cmd) noexcept;

  /// The last good command. Real-time safe.
  void hold(double* q_cmd, double* qd_cmd) noexcept;

  /// Whether there is a command to send: false until a start or an update
  /// is accepted; until then send nothing, so the robot holds where it is.
  bool has_command() const noexcept { return has_command_; }

  /// Whether the last accepted update re-synced to the measured joints (the
  /// engine's decision: fdcc_controller_resynced). Real-time safe.
  bool resynced() const noexcept { return ctrl_->resynced(); }

  // What the updates handed back, for one non-real-time reader each.
  bool take_state(fdcc_state& out) noexcept { return state_out_.read(out); }
  bool take_stabilizer(StabilizerSample& out) noexcept { return stabilizer_out_.read(out); }
  /// How many posted parameters the engine refused since the last call.
  std::uint64_t take_rejected_params() noexcept { return rejected_extras_.exchange(0); }
  Health health() const noexcept;

  /// How long update() took: counts per bucket of kUpdateTimeBucketUs
  /// microseconds (the last bucket: longer), for a percentile over any
  /// window (the difference of two copies). Any thread.
  static constexpr std::size_t kUpdateTimeBuckets = 500;
  static constexpr double kUpdateTimeBucketUs = 2.0;
  void update_times(std::array<std::uint64_t, kUpdateTimeBuckets>& out) const noexcept {
    for (std::size_t i = 0; i < kUpdateTimeBuckets; ++i) out[i] = update_times_[i].load(std::memory_order_relaxed);
  }

  /// The measured joints (chain order) and the joint limit tolerance of the
  /// first update of an episode whose joints could not be true, once; the
  /// reader calls end_fault() once the episode is over. Non-real-time.
  bool fault(std::vector<double>& q_chain, double& tolerance) const;
  void end_fault() noexcept { fault_ready_.store(false, std::memory_order_release); }

 private:
  struct PostureRequest {
    std::array<double, kMaxPostureJoints> q;
    std::size_t n;
  };
  struct TwistRequest {
    double twist[6];
    std::int32_t in_compliance_frame;
  };

  void take_inputs() noexcept;
  void note_measurement(fdcc_status status) noexcept;

  fdcc::Controller* ctrl_ = nullptr;
  JointOrder order_;
  bool use_sensor_ = true;
  SensorInput sensor_;
  std::vector<double> q_, q_cmd_, qd_cmd_;
  bool has_command_ = false;

  std::mutex post_mutex_;  // serialises the writers of the mailboxes below
  Mailbox<fdcc_pose> target_pose_;
  Mailbox<fdcc_wrench> target_wrench_;
  Mailbox<TwistRequest> twist_in_;
  Mailbox<PostureRequest> posture_in_;
  Mailbox<fdcc_params> params_in_;
  Mailbox<ExtraParams> extra_in_;
  std::atomic<std::uint32_t> tare_requests_{0};
  std::atomic<std::uint32_t> tares_done_{0};

  TrajectoryFollower trajectory_;
  Mailbox<fdcc_state> state_out_;
  ReadingAverage readings_;
  std::atomic<bool> muted_{false};
  bool engine_muted_ = false;  // as last told to the engine
  std::atomic<std::uint64_t> starts_{0};
  Mailbox<StabilizerSample> stabilizer_out_;
  std::atomic<std::uint64_t> rejected_extras_{0};
  // The sensor's loss as last told to the engine, and whether it holds.
  bool sensor_lost_ = false;
  std::atomic<bool> holding_{false};
  std::atomic<std::uint64_t> updates_{0};
  std::atomic<std::uint64_t> overruns_{0};  // updates that took longer than their period
  std::vector<double> lower_, upper_;       // watch_limits: the bands' inner edges
  std::atomic<int> near_limit_{-1};
  std::array<std::atomic<std::uint64_t>, kUpdateTimeBuckets> update_times_{};
  std::atomic<double> stabilizer_scale_{1.0};
  std::atomic<std::uint64_t> failed_updates_{0};
  std::atomic<std::uint64_t> measurement_rejections_{0};
  std::atomic<fdcc_status> last_failure_{FDCC_OK};
  std::atomic<bool> running_{false};
  std::atomic<bool> measurement_bad_{false};
  std::atomic<bool> fault_ready_{false};
  std::vector<double> fault_q_;
  double fault_tolerance_ = 0.0;
};

}  // namespace fdcc_bridge
