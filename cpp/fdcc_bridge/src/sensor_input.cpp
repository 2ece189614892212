#include "fdcc_bridge/sensor_input.h"

#include <cmath>

namespace fdcc_bridge {

namespace {

bool finite(const fdcc_wrench& w) {
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(w.force[i]) || !std::isfinite(w.torque[i])) return false;
  }
  return true;
}

}  // namespace

bool SensorInput::push(const fdcc_wrench& w, double now_s) {
  if (!finite(w)) return false;
  std::lock_guard<std::mutex> lock(push_mutex_);
  Sample& s = totals_;
  s.wrench = w;
  s.received = now_s;
  for (int i = 0; i < 3; ++i) {
    s.total[i] += w.force[i];
    s.total[i + 3] += w.torque[i];
  }
  ++s.count;
  in_.write(s);
  return true;
}

bool SensorInput::read_hardware(double now_s, const double* force, const double* torque) noexcept {
  fdcc_wrench w{};
  for (int i = 0; i < 3; ++i) {
    w.force[i] = force != nullptr ? force[i] : 0.0;
    w.torque[i] = torque != nullptr ? torque[i] : 0.0;
  }
  if (!finite(w)) {
    rejected_.fetch_add(1, std::memory_order_relaxed);
    return false;
  }
  current_.wrench = w;
  current_.received = now_s;
  return true;
}

void SensorInput::restart() noexcept {
  Sample newest;
  if (in_.read(newest)) current_ = newest;
  used_total_ = current_.total;
  used_count_ = current_.count;
}

void SensorInput::collect() noexcept {
  if (in_.read(current_) && averaging_ && current_.count > used_count_ + 1) {
    // More than one message since the last update: their mean (a box
    // filter before the decimation to the control rate).
    const double n = static_cast<double>(current_.count - used_count_);
    for (int i = 0; i < 3; ++i) {
      current_.wrench.force[i] = (current_.total[i] - used_total_[i]) / n;
      current_.wrench.torque[i] = (current_.total[i + 3] - used_total_[i + 3]) / n;
    }
  }
  used_total_ = current_.total;
  used_count_ = current_.count;
}

fdcc_wrench SensorInput::reading(double now_s) noexcept {
  const bool stale = now_s - current_.received > timeout_s_;
  stale_.store(stale, std::memory_order_relaxed);
  return stale ? fdcc_wrench{} : current_.wrench;
}

}  // namespace fdcc_bridge
