// mailbox.h: hand the newest value from non-real-time threads to one
// real-time reader (or from the real-time thread to one non-real-time
// reader) without locks on either side.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <type_traits>

namespace fdcc_bridge {

/// A wait-free triple buffer for one writer thread and one reader thread
/// (callers with several writers serialise them themselves). Neither side
/// locks, waits or allocates: write() and read() each swap their private
/// slot with the middle one in one atomic exchange, so update() can be the
/// reader (targets, parameters) or the writer (state for publishing). T must
/// be trivially copyable so that copies cannot allocate.
template <class T>
class Mailbox {
  static_assert(std::is_trivially_copyable<T>::value, "Mailbox needs a trivially copyable T");

 public:
  /// Publishes value; the reader sees it at its next read(). One writer only.
  void write(const T& value) noexcept {
    slots_[back_] = value;
    const std::uint8_t previous = middle_.exchange(static_cast<std::uint8_t>(back_ | kFresh), std::memory_order_acq_rel);
    back_ = previous & kIndex;
  }

  /// Copies the newest value into out if one arrived since the last read().
  /// Returns false (out untouched) otherwise. Real-time safe; one reader only.
  bool read(T& out) noexcept {
    if ((middle_.load(std::memory_order_acquire) & kFresh) == 0) return false;
    const std::uint8_t previous = middle_.exchange(front_, std::memory_order_acq_rel);
    front_ = previous & kIndex;
    out = slots_[front_];
    return true;
  }

 private:
  static constexpr std::uint8_t kIndex = 0x3;
  static constexpr std::uint8_t kFresh = 0x4;

  std::array<T, 3> slots_{};
  std::uint8_t back_ = 0;                 // writer's slot
  std::atomic<std::uint8_t> middle_{1};   // handed-over slot + fresh bit
  std::uint8_t front_ = 2;                // reader's slot
};

}  // namespace fdcc_bridge
