#include "fdcc_bridge/diagnosis.h"

#include <cmath>
#include <cstdio>
#include <limits>

#include "fdcc_bridge/health_report.h"

namespace fdcc_bridge {

namespace {

std::string number(double x) {
  if (std::isinf(x)) return "> 1000";
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", x);
  return text;
}

}  // namespace

Diagnosis Diagnoser::diagnose(const RealtimeCore& core, double now_s) {
  const bool new_window = window_s_ < 0.0 || now_s - window_s_ >= 1.0;
  if (new_window) {
    core.update_times(times_);
    std::uint64_t total = 0;
    for (std::size_t i = 0; i < times_.size(); ++i) total += times_[i] - window_times_[i];
    if (total > 0) {
      // The bucket the 99th percentile falls in, by its upper end.
      const std::uint64_t want = total - total / 100;
      std::uint64_t seen = 0;
      for (std::size_t i = 0; i < times_.size(); ++i) {
        seen += times_[i] - window_times_[i];
        if (seen >= want) {
          // The last bucket holds every longer update: no upper end.
          p99_us_ = i + 1 == times_.size() ? std::numeric_limits<double>::infinity()
                                           : static_cast<double>(i + 1) * RealtimeCore::kUpdateTimeBucketUs;
          break;
        }
      }
    }
    window_times_ = times_;
  }
  Diagnosis d = diagnose(core.health(), now_s);
  d.values.insert(d.values.begin() + 1, {"update time p99 (us)", number(p99_us_)});
  return d;
}

Diagnosis Diagnoser::diagnose(const Health& h, double now_s) {
  Diagnosis d;
  using Level = Diagnosis::Level;
  if (window_s_ < 0.0 || now_s - window_s_ >= 1.0) {
    if (window_s_ >= 0.0) rate_hz_ = static_cast<double>(h.updates - window_updates_) / (now_s - window_s_);
    window_updates_ = h.updates;
    window_s_ = now_s;
  }
  // New events since the last call; each kind counts for a second after
  // its last one.
  auto seen = [&](std::uint64_t total, std::uint64_t& last, double& when, std::uint64_t& count) {
    if (total > last) {
      count = (now_s - when < 1.0 ? count : 0) + (total - last);
      when = now_s;
    }
    last = total;
    return now_s - when < 1.0 ? count : std::uint64_t{0};
  };
  const std::uint64_t failed = seen(h.failed_updates, failed_, failed_s_, failed_count_);
  const std::uint64_t rejected = seen(h.rejected_readings, rejected_, rejected_s_, rejected_count_);
  const std::uint64_t overruns = seen(h.overruns, overruns_, overrun_s_, overrun_count_);
  auto raise = [&](Level level, const std::string& why) {
    if (level > d.level) {
      d.level = level;
      d.summary = why;
    } else if (level == d.level && level != Level::kOk) {
      d.summary += "; " + why;
    }
  };
  if (!h.running) {
    d.summary = "stopped";
  } else {
    d.summary = "running";
    if (h.last_failure == FDCC_ERR_POISONED || h.last_failure == FDCC_ERR_PANIC) {
      raise(Level::kError, "the engine is poisoned: restart the controller");
    } else if (failed > 0) {
      raise(Level::kError, std::to_string(failed) + " control cycles failed (" + status_text(h.last_failure) + ")");
    }
    if (h.holding) raise(Level::kError, "holding: the sensor was lost");
    if (h.measurement_bad) raise(Level::kWarn, "a measured joint outside its limits: command held");
    if (h.sensor_stale && !h.sensor_lost) raise(Level::kWarn, "no sensor reading yet: a zero wrench");
    if (rejected > 0) raise(Level::kWarn, std::to_string(rejected) + " sensor readings refused");
    if (h.near_limit >= 0) {
      raise(Level::kWarn, "joint " + std::to_string(h.near_limit) + " (chain order) commanded near its position limit");
    }
    if (overruns > 0) raise(Level::kWarn, std::to_string(overruns) + " updates took longer than their period");
    if (h.stabilizer_scale > 1.0) {
      raise(Level::kWarn, "the stabilizer raises the damping " + number(h.stabilizer_scale) + " times");
    }
  }
  d.values = {
      {"control rate (Hz)", number(rate_hz_)},
      {"holding (lost sensor)", h.holding ? "yes" : "no"},
      {"sensor", h.sensor_lost ? (h.sensor_frozen ? "lost (frozen)" : "lost (silent)")
                               : (h.sensor_stale ? "no reading yet" : "ok")},
      {"failed control cycles", std::to_string(h.failed_updates)},
      {"overruns", std::to_string(h.overruns)},
      {"joint near a limit", h.near_limit >= 0 ? std::to_string(h.near_limit) : "none"},
      {"rejected joint readings", std::to_string(h.measurement_rejections)},
      {"rejected sensor readings", std::to_string(h.rejected_readings)},
      {"stabilizer damping scale", number(h.stabilizer_scale)},
  };
  return d;
}

}  // namespace fdcc_bridge
