#pragma once
// The received frames a transport holds until they are taken: a FIFO sized at
// construction. When full, the newest frame is the one lost, as in a controller's receive
// FIFO; the caller counts it. Not thread-safe: its owner guards it where it must.
#include <algorithm>
#include <cstddef>
#include <vector>

#include "drivers/can_frame.hpp"

namespace talus::drivers {

class CanFrameRing {
 public:
  explicit CanFrameRing(std::size_t capacity) : frames_(std::max<std::size_t>(1, capacity)) {}

  // False when full: the frame is not kept.
  bool push(const CanFrame& frame) noexcept {
    if (count_ == frames_.size()) return false;
    frames_[(head_ + count_) % frames_.size()] = frame;
    ++count_;
    return true;
  }
  // The oldest, or false when empty.
  bool pop(CanFrame& frame) noexcept {
    if (count_ == 0) return false;
    frame = frames_[head_];
    head_ = (head_ + 1) % frames_.size();
    --count_;
    return true;
  }
  std::size_t size() const noexcept { return count_; }
  std::size_t room() const noexcept { return frames_.size() - count_; }

 private:
  std::vector<CanFrame> frames_;
  std::size_t head_ = 0, count_ = 0;
};

}  // namespace talus::drivers
