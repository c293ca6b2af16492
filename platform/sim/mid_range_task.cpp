#include "platform/sim/mid_range_task.hpp"

namespace talus::platform::sim {

MidRangeScansTask::MidRangeScansTask(const ShortRangeTask& short_range, nav::MidRangeLayer& layer)
    : short_range_(short_range), layer_(layer) {}

void MidRangeScansTask::step(const rt::TaskContext&) {
  const nav::ShortRangeLayer& short_range = short_range_.layer();
  if (short_range.size() == 0 || short_range.at(0).sequence < next_sequence_) return;
  layer_.add_scan(short_range.labelled(), short_range.at(0).pose);
  next_sequence_ = short_range.at(0).sequence + 1;
}

MidRangeTask::MidRangeTask(rt::Journal& journal, const nav::MidRangeConfig& config, const ShortRangeTask& short_range)
    : layer_(config), scans_(short_range, layer_), output_(journal, "mid_range_summary", "mid_range") {}

void MidRangeTask::step(const rt::TaskContext& context) {
  if (layer_.scans_in_window() > 0) {
    layer_.update();
    summary_ = {layer_.updates(), layer_.points_left_out(), layer_.pose().stamp_ns,
                static_cast<std::uint32_t>(layer_.scans_in_window()), 0, 0, 0};
    const nav::MidRangeLayer::Grid& grid = layer_.grid();
    const std::size_t cells = grid.sides()[0] * grid.sides()[1];
    for (std::size_t slot = 0; slot < cells; ++slot) {
      const nav::CellCost c = nav::worst_of(grid.at_slot(slot));
      if (c.cost == nav::kCostLethal) ++summary_.lethal;
      else if (c.cost == nav::kCostUnknown) ++summary_.unknown;
      else ++summary_.traversable;
    }
  }
  output_.publish(context, summary_);
}

}  // namespace talus::platform::sim
