#pragma once
// A task's own deadline misses as one of its inputs: the executive's count for it,
// delivered as an 8-byte packet whenever it has grown since the last poll. A miss is
// counted when the late instance completes, so the next instance learns of it. Timing is
// the one thing a replay cannot recompute, so it comes in through a recorded port, as the
// health task's observations do.
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>

#include "rt/executive.hpp"
#include "rt/input_port.hpp"

namespace talus::rt {

class DeadlineMissSource final : public LiveSource {
 public:
  // Once the executive exists (it is built from the tasks).
  void attach(const Executive& executive, std::size_t task) noexcept {
    executive_ = &executive;
    task_ = task;
  }
  std::size_t pop(const TaskContext&, std::span<std::byte> into) override {
    if (executive_ == nullptr || into.size() < sizeof(std::uint64_t)) return 0;
    const std::uint64_t misses = executive_->accounting(task_).deadline_misses.load(std::memory_order_relaxed);
    if (misses == reported_) return 0;
    reported_ = misses;
    std::memcpy(into.data(), &misses, sizeof misses);
    return sizeof misses;
  }
  std::size_t max_packet_bytes() const override { return sizeof(std::uint64_t); }

 private:
  const Executive* executive_ = nullptr;
  std::size_t task_ = 0;
  std::uint64_t reported_ = 0;
};

}  // namespace talus::rt
