#include "nav/short_range_layer.hpp"

#include <algorithm>

namespace talus::nav {

CellCost Costmap::worst(std::size_t cell) const noexcept {
  std::uint8_t cost = 0, reasons = kReasonNone, lethal_reasons = kReasonNone;
  bool known = false, any_lethal = false;
  for (std::size_t h = 0; h < kHeadings; ++h) {
    const CellCost c = cells[cell * kHeadings + h];
    if (c.cost == kCostLethal) {
      any_lethal = true;
      lethal_reasons |= c.reasons;
    } else if (c.cost != kCostUnknown) {
      known = true;
      cost = std::max(cost, c.cost);
      reasons |= c.reasons;
    }
  }
  if (any_lethal) return {kCostLethal, lethal_reasons};
  if (!known) return {kCostUnknown, kReasonUnknown};
  return {cost, reasons};
}

ShortRangeLayer::ShortRangeLayer(const ShortRangeConfig& config)
    : config_(config),
      segmentation_(config.segmentation),
      settler_(config.settling),
      shifted_(config.segmentation.max_points),
      labels_(config.segmentation.max_points),
      ring_(std::max<std::size_t>(1, config.ring)) {
  const std::size_t side = config.settling.cells_per_side;
  for (Costmap& costmap : ring_) costmap.cells.assign(side * side * kHeadings, CellCost{});
}

void ShortRangeLayer::settle_into_ring(const CostmapPose& pose) noexcept {
  Costmap& costmap = ring_[next_];
  settler_.settle_all(costmap.cells);
  costmap.pose = pose;
  costmap.sequence = sequence_++;
  costmap.lethal = costmap.unknown = costmap.traversable = 0;
  const std::size_t cells = costmap.cells.size() / kHeadings;
  for (std::size_t cell = 0; cell < cells; ++cell) {
    const CellCost c = costmap.worst(cell);
    if (c.cost == kCostLethal) ++costmap.lethal;
    else if (c.cost == kCostUnknown) ++costmap.unknown;
    else ++costmap.traversable;
  }
  next_ = (next_ + 1) % ring_.size();
  filled_ = std::min(filled_ + 1, ring_.size());
}

}  // namespace talus::nav
