// health_report.h: what to tell the user about the real-time core's health,
// and when: once when something goes wrong, a reminder while it lasts, a
// note when it is over. The adapter logs the notices with its framework's
// logger (and may publish them as diagnostics).
#pragma once

#include <fdcc/fdcc.hpp>

#include <cstdint>
#include <string>
#include <vector>

#include "fdcc_bridge/realtime_core.h"

namespace fdcc_bridge {

struct Notice {
  bool warning;  // else information
  std::string text;
};

/// A status's short description for the user ("invalid period").
const char* status_text(fdcc_status status) noexcept;

class HealthReport {
 public:
  /// sensor: how messages name the sensor's source ("ft_sensor_wrench");
  /// handle: a hardware sensor handle's name, for its refused readings
  /// (empty: none); timeout_s: ft_sensor_timeout; freeze_s:
  /// ft_sensor_freeze_timeout (0: off).
  void configure(std::string sensor, std::string handle, double timeout_s, double freeze_s = 0.0);

  /// What to say at now_s (s, a steady clock), from core's health: appended
  /// to out. Called periodically off the real-time thread; the model
  /// names a joint that could not be true.
  void check(RealtimeCore& core, const fdcc::Model& model, double now_s, std::vector<Notice>& out);

 private:
  /// Whether a reminder may go out at now_s, at most one per period.
  static bool due(double& last, double period, double now_s);
  void check_measurements(RealtimeCore& core, const Health& health, const fdcc::Model& model, double now_s,
                          std::vector<Notice>& out);
  void check_sensor(const Health& health, double now_s, std::vector<Notice>& out);

  std::string sensor_, handle_;
  double timeout_s_ = 0.0, freeze_s_ = 0.0;
  std::uint64_t failures_reported_ = 0;
  std::uint64_t rejected_reported_ = 0;
  bool sensor_reported_lost_ = false;
  bool sensor_reported_absent_ = false;
  bool hold_reported_ = false;
  bool measurement_reported_ = false;
  // When each kind of reminder last went out (-inf: never).
  double failures_said_ = -1e300, stale_said_ = -1e300, rejected_said_ = -1e300, measurement_said_ = -1e300;
};

}  // namespace fdcc_bridge
