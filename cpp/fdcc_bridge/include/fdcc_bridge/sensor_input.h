// sensor_input.h: the force-torque sensor's readings on their way to the
// real-time update: messages from another thread averaged over a control
// cycle, or a hardware reading; a reading older than the timeout is none.
#pragma once

#include <fdcc/fdcc.h>

#include <array>
#include <atomic>
#include <cstdint>
#include <mutex>

#include "fdcc_bridge/mailbox.h"

namespace fdcc_bridge {

class SensorInput {
 public:
  /// timeout_s: a reading older than this is no reading (ft_sensor_timeout);
  /// averaging: the update takes the mean of the messages since the last
  /// one, else the newest (ft_sensor_averaging); freeze_s > 0: a reading
  /// that repeats bit for bit this long is a dead driver's last value
  /// (ft_sensor_freeze_timeout; 0: never). Not real-time safe.
  void configure(double timeout_s, bool averaging, double freeze_s = 0.0) noexcept {
    timeout_s_ = timeout_s;
    averaging_ = averaging;
    freeze_s_ = freeze_s;
  }

  /// A message that arrived at now_s (s, any clock the updates use), from
  /// any non-real-time thread (serialised inside). A non-finite wrench is
  /// refused (false): the caller says so.
  bool push(const fdcc_wrench& w, double now_s);

  /// A hardware reading for the next update (a ros_control sensor handle,
  /// read on the real-time thread); a null half reads as zero. A
  /// non-finite one is refused and counted: the last good one stays, and
  /// goes stale as a silent topic does. Real-time safe.
  bool read_hardware(double now_s, const double* force, const double* torque) noexcept;

  /// At the controller's start: the messages before it are not averaged
  /// into the first update, which takes the newest and the mean of those
  /// after it. Real-time safe.
  void restart() noexcept;

  /// Each update, first: takes the messages that arrived since the last
  /// one (their mean, with averaging). Real-time safe.
  void collect() noexcept;

  /// The reading for an update at now_s: the collected one, or zero (and
  /// stale()) when it is older than the timeout. Real-time safe.
  fdcc_wrench reading(double now_s) noexcept;

  /// Whether the last reading() found the sensor stale. Any thread.
  bool stale() const noexcept { return stale_.load(std::memory_order_relaxed); }

  /// Whether the last reading() found it frozen: the same reading bit for
  /// bit for longer than the freeze timeout. Any thread.
  bool frozen() const noexcept { return frozen_.load(std::memory_order_relaxed); }

  /// Stale or frozen after it gave a good reading: its readings can no
  /// longer be trusted. (A sensor that never gave one is not yet there:
  /// its reading is zero, as before it is connected.) Any thread.
  bool lost() const noexcept {
    return ever_.load(std::memory_order_relaxed) && (stale() || frozen());
  }

  /// A sensor is there but its readings cannot be taken (two publishers on
  /// one topic): their absence is a loss, not a sensor not there yet. Any
  /// thread.
  void disputed() noexcept { ever_.store(true, std::memory_order_relaxed); }

  /// How many hardware readings were refused so far. Any thread.
  std::uint64_t rejected() const noexcept { return rejected_.load(std::memory_order_relaxed); }

 private:
  struct Sample {
    fdcc_wrench wrench;
    double received;  // s
    /// Every message's wrench summed since the start, and how many: the
    /// update takes the mean of those since the one before from the
    /// difference (wait-free: one snapshot, no reset across threads).
    std::array<double, 6> total;
    std::uint64_t count;
    /// When the wrench last differed from the one before it, bit for bit.
    double changed;
  };

  double timeout_s_ = 0.0;
  bool averaging_ = false;
  double freeze_s_ = 0.0;
  std::mutex push_mutex_;  // serialises push()
  Sample totals_{};        // push()'s running totals
  Mailbox<Sample> in_;
  // The real-time side.
  Sample current_{};
  std::array<double, 6> used_total_{};  // what the updates consumed so far
  std::uint64_t used_count_ = 0;
  std::atomic<bool> stale_{false};
  std::atomic<bool> frozen_{false};
  std::atomic<bool> ever_{false};  // a good reading reached an update
  std::atomic<std::uint64_t> rejected_{0};
};

}  // namespace fdcc_bridge
