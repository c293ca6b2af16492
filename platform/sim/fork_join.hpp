#pragma once
// Runs the items of a batch on the calling thread and a few helper threads started once,
// then returns when all are done: the simulator's ray casts use the machine's other cores
// while the executive, single-threaded under virtual time, waits for its devices anyway.
// Items are claimed one at a time from a shared counter, so which thread runs which item
// varies from run to run; callers keep results deterministic by making items pure and
// writing each item's result to its own place. Allocation-free after construction.
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <mutex>
#include <thread>
#include <vector>

namespace talus::platform::sim {

class ForkJoin {
 public:
  // `threads` counts the caller: 1 runs everything inline and starts no thread.
  explicit ForkJoin(std::size_t threads);
  ~ForkJoin();
  ForkJoin(const ForkJoin&) = delete;
  ForkJoin& operator=(const ForkJoin&) = delete;

  std::size_t threads() const noexcept { return helpers_.size() + 1; }

  // Calls item(i) once for every i in [0, items), then returns. One caller at a time.
  template <class Item>
  void run(std::size_t items, Item& item) {
    run_erased(items, [](void* context, std::size_t i) { (*static_cast<Item*>(context))(i); }, &item);
  }

 private:
  using ItemFunction = void (*)(void* context, std::size_t i);
  void run_erased(std::size_t items, ItemFunction function, void* context);
  void claim_items() noexcept;
  void helper_loop();

  std::vector<std::thread> helpers_;
  std::mutex mutex_;
  std::condition_variable wake_, finished_;
  std::uint64_t batch_ = 0;       // guarded by mutex_: the helpers wake on its change
  std::size_t helpers_busy_ = 0;  // guarded by mutex_
  bool stop_ = false;             // guarded by mutex_
  // The batch; written by the caller before it publishes batch_ under the mutex.
  std::size_t items_ = 0;
  ItemFunction function_ = nullptr;
  void* context_ = nullptr;
  std::atomic<std::size_t> next_{0};
};

}  // namespace talus::platform::sim
