#include "fdcc_bridge/reading_average.h"

#include <algorithm>
#include <cmath>

namespace fdcc_bridge {

std::uint32_t ReadingAverage::request(double seconds) noexcept {
  seconds_.store(seconds, std::memory_order_relaxed);
  // The ticket last: the update that sees it sees the window's length too.
  return requested_.fetch_add(1, std::memory_order_release) + 1;
}

bool ReadingAverage::take(std::uint32_t ticket, Window& out) noexcept {
  Window w;
  if (!out_.read(w) || w.ticket != ticket) return false;
  out = w;
  return true;
}

void ReadingAverage::add(const fdcc_wrench& raw, const double* q, std::size_t n, const double* twist,
                         const fdcc_pose& pose, double period_s) noexcept {
  const std::uint32_t requested = requested_.load(std::memory_order_acquire);
  if (requested == serving_ && acc_.seconds == 0.0) return;  // nothing asked
  n = std::min(n, kMaxWindowJoints);
  if (requested != serving_) {
    // A new request: start its window here.
    serving_ = requested;
    acc_ = Window{};
    acc_.ticket = requested;
    acc_.n = n;
    std::copy(q, q + n, acc_.q_first.begin());
  }
  for (int i = 0; i < 3; ++i) {
    acc_.wrench[i] += raw.force[i] * period_s;
    acc_.wrench[3 + i] += raw.torque[i] * period_s;
  }
  acc_.max_speed = std::max(acc_.max_speed, std::hypot(twist[0], twist[1], twist[2]));
  acc_.max_turn = std::max(acc_.max_turn, std::hypot(twist[3], twist[4], twist[5]));
  acc_.seconds += period_s;
  if (acc_.seconds + 1e-9 < seconds_.load(std::memory_order_relaxed)) return;
  // Full: the time-weighted mean, handed over; idle until the next request.
  Window done = acc_;
  for (double& v : done.wrench) v /= done.seconds;
  std::copy(q, q + n, done.q_last.begin());
  done.pose = pose;
  out_.write(done);
  acc_.seconds = 0.0;
}

}  // namespace fdcc_bridge
