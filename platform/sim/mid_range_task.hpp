#pragma once
// The mid-range layer's two tasks (nav/mid_range_layer.hpp), thin wrappers both:
// mid_range_scans, straight after short_range, hands every labelled scan with its pose to
// the layer's window; mid_range, at its own slower rate in the same group, settles the
// window into the rolling grid. Splitting them keeps each task's work the same every time
// it runs, so its budget means something.
#include <cstdint>

#include "nav/mid_range_layer.hpp"
#include "platform/sim/short_range_task.hpp"
#include "rt/recorded_channel.hpp"
#include "rt/task.hpp"

namespace talus::platform::sim {

struct MidRangeSummary {
  std::uint64_t updates, points_left_out;
  std::int64_t stamp_ns;  // the latest scan of the window
  std::uint32_t scans_in_window, lethal, unknown, traversable;  // cells by their worst heading
};

class MidRangeScansTask final : public rt::Task {
 public:
  MidRangeScansTask(const ShortRangeTask& short_range, nav::MidRangeLayer& layer);
  void step(const rt::TaskContext& context) override;

 private:
  const ShortRangeTask& short_range_;
  nav::MidRangeLayer& layer_;
  std::uint64_t next_sequence_ = 0;  // the first short-range costmap not yet handed on
};

class MidRangeTask final : public rt::Task {
 public:
  MidRangeTask(rt::Journal& journal, const nav::MidRangeConfig& config, const ShortRangeTask& short_range);
  void step(const rt::TaskContext& context) override;
  const nav::MidRangeLayer& layer() const noexcept { return layer_; }
  void clear() noexcept { layer_.clear(); }  // a recovery rebuilds the maps
  MidRangeScansTask& scans() noexcept { return scans_; }
  rt::RecordedChannel<MidRangeSummary>& output() noexcept { return output_; }

 private:
  nav::MidRangeLayer layer_;
  MidRangeScansTask scans_;
  MidRangeSummary summary_{};
  rt::RecordedChannel<MidRangeSummary> output_;
};

}  // namespace talus::platform::sim
