#include "platform/sim/fork_join.hpp"

namespace talus::platform::sim {

ForkJoin::ForkJoin(std::size_t threads) {
  for (std::size_t t = 1; t < threads; ++t) helpers_.emplace_back([this] { helper_loop(); });
}

ForkJoin::~ForkJoin() {
  {
    const std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (std::thread& helper : helpers_) helper.join();
}

void ForkJoin::claim_items() noexcept {
  for (std::size_t i = next_.fetch_add(1, std::memory_order_relaxed); i < items_;
       i = next_.fetch_add(1, std::memory_order_relaxed)) {
    function_(context_, i);
  }
}

void ForkJoin::run_erased(std::size_t items, ItemFunction function, void* context) {
  // A batch of one is not worth two wake-ups.
  if (helpers_.empty() || items < 2) {
    for (std::size_t i = 0; i < items; ++i) function(context, i);
    return;
  }
  {
    const std::lock_guard lock(mutex_);
    items_ = items;
    function_ = function;
    context_ = context;
    next_.store(0, std::memory_order_relaxed);
    helpers_busy_ = helpers_.size();
    ++batch_;
  }
  wake_.notify_all();
  claim_items();
  std::unique_lock lock(mutex_);
  finished_.wait(lock, [this] { return helpers_busy_ == 0; });
}

void ForkJoin::helper_loop() {
  std::uint64_t seen = 0;
  for (;;) {
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return stop_ || batch_ != seen; });
      if (stop_) return;
      seen = batch_;
    }
    claim_items();
    bool last = false;
    {
      const std::lock_guard lock(mutex_);
      last = --helpers_busy_ == 0;
    }
    if (last) finished_.notify_one();
  }
}

}  // namespace talus::platform::sim
