#include "fdcc_bridge/sensor_input.h"

#include <cmath>
#include <cstring>

namespace fdcc_bridge {

namespace {

bool finite(const fdcc_wrench& w) {
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(w.force[i]) || !std::isfinite(w.torque[i])) return false;
  }
  return true;
}

/// Whether two readings are the same bit for bit (a driver that died and
/// left its last value repeats it exactly; a live sensor's noise does not).
bool same(const fdcc_wrench& a, const fdcc_wrench& b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

}  // namespace

bool SensorInput::push(const fdcc_wrench& w, double now_s) {
  if (!finite(w)) return false;
  std::lock_guard<std::mutex> lock(push_mutex_);
  Sample& s = totals_;
  if (s.count == 0 || !same(s.wrench, w)) s.changed = now_s;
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
  // (A hardware sensor sends no messages: the count is its readings'.)
  if (current_.count++ == 0 || !same(current_.wrench, w)) current_.changed = now_s;
  current_.wrench = w;
  current_.received = now_s;
  ever_.store(true, std::memory_order_relaxed);
  return true;
}

void SensorInput::restart() noexcept {
  Sample newest;
  if (in_.read(newest)) {
    current_ = newest;
    ever_.store(true, std::memory_order_relaxed);
  }
  used_total_ = current_.total;
  used_count_ = current_.count;
}

void SensorInput::collect() noexcept {
  const bool fresh = in_.read(current_);
  if (fresh) ever_.store(true, std::memory_order_relaxed);
  if (fresh && averaging_ && current_.count > used_count_ + 1) {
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
  frozen_.store(!stale && freeze_s_ > 0.0 && now_s - current_.changed > freeze_s_, std::memory_order_relaxed);
  return stale ? fdcc_wrench{} : current_.wrench;
}

}  // namespace fdcc_bridge
