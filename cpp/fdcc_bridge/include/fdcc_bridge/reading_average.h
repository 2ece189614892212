// reading_average.h: the sensor's raw readings (the sensor frame, untared,
// uncompensated: what the engine is given), the measured joints and the
// virtual tool's speed over a window of real-time updates, handed to one
// non-real-time thread: what tool identification (tool_identification.h)
// needs of each pose at rest.
#pragma once

#include <fdcc/fdcc.h>

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>

#include "fdcc_bridge/mailbox.h"

namespace fdcc_bridge {

/// The most joints a window records (as many as a posture carries).
constexpr std::size_t kMaxWindowJoints = 32;

class ReadingAverage {
 public:
  struct Window {
    std::array<double, 6> wrench;                      ///< mean raw reading [f; t], the sensor frame
    std::array<double, kMaxWindowJoints> q_first;      ///< measured joints at its first update (chain order)
    std::array<double, kMaxWindowJoints> q_last;       ///< and at its last
    std::size_t n;                                     ///< joints
    fdcc_pose pose;                                    ///< the virtual compliance frame at its last update
    double max_speed;                                  ///< the virtual tool's largest speed in it (m/s)
    double max_turn;                                   ///< and turn rate (rad/s)
    double seconds;                                    ///< the updates' periods summed
    std::uint32_t ticket;
  };

  /// Asks for the next `seconds` of accepted updates; returns the ticket
  /// that take() hands back. One request at a time. Any non-real-time
  /// thread.
  std::uint32_t request(double seconds) noexcept;

  /// The window of `ticket` once the updates have filled it. The one
  /// non-real-time reader.
  bool take(std::uint32_t ticket, Window& out) noexcept;

  /// One accepted update: the raw reading, the measured joints (chain
  /// order), the virtual twist [v; w] and pose, the period. Real-time safe.
  void add(const fdcc_wrench& raw, const double* q, std::size_t n, const double* twist, const fdcc_pose& pose,
           double period_s) noexcept;

 private:
  std::atomic<double> seconds_{0.0};
  std::atomic<std::uint32_t> requested_{0};
  // The real-time side.
  std::uint32_t serving_ = 0;
  Window acc_{};
  Mailbox<Window> out_;
};

}  // namespace fdcc_bridge
