// diagnosis.h: the controller's health as one status for a framework's
// diagnostics (ROS 1 diagnostic_updater, ROS 2's the same): OK, WARN or
// ERROR with the reason and the values behind it, from the real-time core's
// Health snapshot. The adapter only publishes it.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "fdcc_bridge/realtime_core.h"

namespace fdcc_bridge {

struct Diagnosis {
  enum class Level { kOk, kWarn, kError };
  Level level = Level::kOk;
  std::string summary;
  std::vector<std::pair<std::string, std::string>> values;
};

class Diagnoser {
 public:
  /// The status at now_s (s, a steady clock) from `health`; the counts
  /// since the last call decide what is new. Off the real-time thread.
  ///
  /// ERROR: holding for a lost sensor, the engine poisoned, control cycles
  /// failing. WARN: a measured joint that cannot be true, no sensor reading
  /// yet, sensor readings refused, a joint commanded near a position limit,
  /// an update longer than its period, the stabilizer raising the damping.
  /// OK otherwise (also while stopped).
  Diagnosis diagnose(const Health& health, double now_s);

  /// The same with the update times of `core` (the p99 over the last
  /// window of at least a second, and overruns: WARN).
  Diagnosis diagnose(const RealtimeCore& core, double now_s);

 private:
  std::uint64_t failed_ = 0, rejected_ = 0, overruns_ = 0;
  // When each kind of event was last seen: its level holds for a second
  // (no flapping at the publish rate).
  double failed_s_ = -1e300, rejected_s_ = -1e300, overrun_s_ = -1e300;
  std::uint64_t failed_count_ = 0, rejected_count_ = 0, overrun_count_ = 0;
  std::array<std::uint64_t, RealtimeCore::kUpdateTimeBuckets> times_{}, window_times_{};
  double p99_us_ = 0.0;
  // The control rate over windows of at least a second.
  std::uint64_t window_updates_ = 0;
  double window_s_ = -1.0;
  double rate_hz_ = 0.0;
};

}  // namespace fdcc_bridge
