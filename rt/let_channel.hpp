#pragma once
// A latest-value channel with logical-execution-time visibility (DESIGN.md §1).
//
// The writer publishes each value as soon as its task instance finishes, stamped with the
// tick at which it becomes visible (the instance's deadline). A reader released at tick k
// takes the newest value stamped <= k. Because the stamp, not the moment of writing,
// decides visibility, a threaded run and a single-threaded virtual-time run read the same
// values, so long as no deadline is missed.
//
// Values live in a ring of seqlocked slots. The ring is deep enough that a reader still
// finds the value of its release tick when the writer has run ahead: the wiring sizes it
// from the writer's and readers' periods. Payload words are copied with atomics, so
// concurrent access is well defined (and clean under ThreadSanitizer). Lock-free: a reader
// never blocks a writer; a reader retries only while the slot it reads is being rewritten.
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>
#include <type_traits>

#include "rt/tick.hpp"

namespace talus::rt {

class LetChannelBase {
 public:
  virtual ~LetChannelBase() = default;
  // Start-up only, before any publish: allocates `depth` slots.
  virtual void reserve(std::size_t depth) = 0;
  // Reads that found the value of their tick already overwritten (reader far too late).
  std::uint64_t stale_reads() const noexcept { return stale_reads_.load(std::memory_order_relaxed); }

 protected:
  mutable std::atomic<std::uint64_t> stale_reads_{0};
};

template <class T>
class LetChannel final : public LetChannelBase {
  static_assert(std::is_trivially_copyable_v<T>, "LET channels carry plain values");

 public:
  static constexpr std::size_t kWords = (sizeof(T) + 7) / 8;

  // Two slots suffice under virtual time; the wiring reserves what real time needs.
  LetChannel() { reserve(2); }

  void reserve(std::size_t depth) override {
    depth_ = depth < 2 ? 2 : depth;
    slots_ = std::make_unique<Slot[]>(depth_);
  }
  std::size_t depth() const noexcept { return depth_; }
  // Values published so far.
  std::uint64_t published() const noexcept { return published_.load(std::memory_order_acquire); }

  // Single writer. `visible_at` must not decrease between calls.
  void publish(const T& value, Tick visible_at) noexcept {
    const std::uint64_t n = published_.load(std::memory_order_relaxed);
    Slot& slot = slots_[n % depth_];
    const std::uint64_t seq = slot.seq.load(std::memory_order_relaxed);
    // Release stores (not a fence, which ThreadSanitizer cannot model): no reader can see a
    // new word without also seeing the odd sequence number stored before it.
    slot.seq.store(seq + 1, std::memory_order_relaxed);
    slot.visible_at.store(visible_at, std::memory_order_release);
    std::uint64_t words[kWords] = {};
    std::memcpy(words, &value, sizeof(T));
    for (std::size_t i = 0; i < kWords; ++i) slot.words[i].store(words[i], std::memory_order_release);
    slot.seq.store(seq + 2, std::memory_order_release);
    published_.store(n + 1, std::memory_order_release);
  }

  // The newest value visible at `tick`; false if none has become visible yet.
  bool read(Tick tick, T& out) const noexcept {
    for (;;) {
      const std::uint64_t n = published_.load(std::memory_order_acquire);
      if (n == 0) return false;
      const std::uint64_t oldest = n > depth_ ? n - depth_ : 0;
      bool torn = false;
      for (std::uint64_t i = n; i-- > oldest;) {
        const Slot& slot = slots_[i % depth_];
        const std::uint64_t before = slot.seq.load(std::memory_order_acquire);
        // Value i is the slot's (i / depth + 1)-th write. An odd sequence is a write in
        // progress; a larger even one means the writer has lapped the ring since `n` was
        // read, and taking that newer value could hand a later read an older one than this.
        if (before != 2 * (i / depth_ + 1)) {
          torn = true;
          break;
        }
        // Acquire loads keep the second sequence read after every payload read.
        const Tick stamp = slot.visible_at.load(std::memory_order_acquire);
        std::uint64_t words[kWords];
        for (std::size_t w = 0; w < kWords; ++w) words[w] = slot.words[w].load(std::memory_order_acquire);
        if (slot.seq.load(std::memory_order_relaxed) != before) {
          torn = true;
          break;
        }
        if (stamp <= tick) {
          std::memcpy(&out, words, sizeof(T));
          return true;
        }
        if (i == oldest && n > depth_) {
          // Every retained value is newer than the reader's tick: the one it should see
          // has been overwritten. Hand out the oldest retained one and count it.
          stale_reads_.fetch_add(1, std::memory_order_relaxed);
          std::memcpy(&out, words, sizeof(T));
          return true;
        }
      }
      if (!torn) return false;
    }
  }

 private:
  struct Slot {
    std::atomic<std::uint64_t> seq{0};
    std::atomic<Tick> visible_at{0};
    std::atomic<std::uint64_t> words[kWords] = {};
  };

  std::size_t depth_ = 0;
  std::unique_ptr<Slot[]> slots_;
  std::atomic<std::uint64_t> published_{0};
};

}  // namespace talus::rt
