#include "fdcc_bridge/health_report.h"

#include <cstdio>
#include <utility>

namespace fdcc_bridge {

const char* status_text(fdcc_status status) noexcept {
  switch (status) {
    case FDCC_ERR_NON_FINITE:
      return "non-finite input";
    case FDCC_ERR_INVALID_PARAM:
      return "invalid parameters";
    case FDCC_ERR_INVALID_PERIOD:
      return "invalid period";
    case FDCC_ERR_NUMERICAL:
      return "numerical failure, rolled back";
    case FDCC_ERR_PANIC:
    case FDCC_ERR_POISONED:
      return "engine poisoned; restart the controller";
    case FDCC_ERR_SIZE:
      return "wrong size";
    case FDCC_ERR_MEASUREMENT:
      return "a measured joint outside its limits";
    default:
      return "error";
  }
}

void HealthReport::configure(std::string sensor, std::string handle, double timeout_s, double freeze_s) {
  sensor_ = std::move(sensor);
  handle_ = std::move(handle);
  timeout_s_ = timeout_s;
  freeze_s_ = freeze_s;
}

bool HealthReport::due(double& last, double period, double now_s) {
  if (now_s - last < period) return false;
  last = now_s;
  return true;
}

void HealthReport::check_measurements(RealtimeCore& core, const Health& health, const fdcc::Model& model,
                                      double now_s, std::vector<Notice>& out) {
  // One warning per episode, naming the joint; a reminder while it lasts;
  // a note when the readings are sane again.
  std::vector<double> q;
  double tolerance = 0.0;
  if (!measurement_reported_ && core.fault(q, tolerance)) {
    // The engine's own check on this thread gives its message.
    if (model.check_positions(q.data(), tolerance) == FDCC_ERR_MEASUREMENT) {
      out.push_back({true, std::string(fdcc_last_error()) + " (ignoring the readings until they are sane)"});
    } else {
      out.push_back({true, "a measured joint was outside its limits; holding the last command"});
    }
    measurement_reported_ = true;
    measurement_said_ = now_s;
  } else if (health.measurement_bad && measurement_reported_) {
    if (due(measurement_said_, 10.0, now_s)) {
      out.push_back({true, "measured joints still outside their limits; holding the last command"});
    }
  } else if (!health.measurement_bad && measurement_reported_) {
    out.push_back({false, "measured joints are within their limits again; control resumes"});
    measurement_reported_ = false;
    core.end_fault();
  }
}

void HealthReport::check_sensor(const Health& health, double now_s, std::vector<Notice>& out) {
  // Say so when the sensor is lost (naming how) or not there yet, and when
  // it is back; remind while it stays so; say when the hold ends.
  const bool lost = health.sensor_lost && health.running;
  const bool absent = health.sensor_stale && !health.sensor_lost && health.running;
  char text[256];
  if (lost && !sensor_reported_lost_) {
    if (health.sensor_stale) {
      std::snprintf(text, sizeof text, "no %s for more than %g s: sensor lost, holding the tool where it is",
                    sensor_.c_str(), timeout_s_);
    } else {
      std::snprintf(text, sizeof text,
                    "%s repeated one reading bit for bit for more than %g s (a dead driver?): sensor lost, holding "
                    "the tool where it is",
                    sensor_.c_str(), freeze_s_);
    }
    out.push_back({true, text});
    stale_said_ = now_s;
  } else if (absent && !sensor_reported_absent_) {
    std::snprintf(text, sizeof text, "no %s for more than %g s; using a zero wrench", sensor_.c_str(), timeout_s_);
    out.push_back({true, text});
    stale_said_ = now_s;
  } else if (lost || absent) {
    if (due(stale_said_, 10.0, now_s)) {
      out.push_back({true, lost ? "still no good " + sensor_ + "; holding" : "still no " + sensor_ + "; using a zero wrench"});
    }
  } else if ((sensor_reported_lost_ || sensor_reported_absent_) && health.running) {
    out.push_back({false, sensor_ + (health.holding ? " is back; the hold ends at the next target" : " is back")});
  }
  sensor_reported_lost_ = lost;
  sensor_reported_absent_ = absent;
  if (hold_reported_ && !health.holding && health.running) out.push_back({false, "a new target: the hold is over"});
  hold_reported_ = health.holding;
}

void HealthReport::check(RealtimeCore& core, const fdcc::Model& model, double now_s, std::vector<Notice>& out) {
  const Health health = core.health();
  check_measurements(core, health, model, now_s, out);
  char text[256];
  // Measurement rejections are reported above, by joint; the rest here,
  // counting every failure since the last message.
  const std::uint64_t failures = health.failed_updates;
  if (failures != failures_reported_ && due(failures_said_, 2.0, now_s)) {
    std::snprintf(text, sizeof text, "%llu control cycles failed (last status %d: %s); holding the last good command",
                  static_cast<unsigned long long>(failures - failures_reported_),
                  static_cast<int>(health.last_failure), status_text(health.last_failure));
    out.push_back({true, text});
    failures_reported_ = failures;
  }
  check_sensor(health, now_s, out);
  // At most one warning a second, counting every rejection since the last.
  if (health.rejected_readings != rejected_reported_ && due(rejected_said_, 1.0, now_s)) {
    std::snprintf(text, sizeof text, "%llu non-finite readings of sensor handle '%s' rejected; keeping the last good one",
                  static_cast<unsigned long long>(health.rejected_readings - rejected_reported_), handle_.c_str());
    out.push_back({true, text});
    rejected_reported_ = health.rejected_readings;
  }
  if (core.take_rejected_params() > 0) {
    out.push_back({true, "the controller rejected a reconfigured parameter; it keeps the last value"});
  }
}

}  // namespace fdcc_bridge
