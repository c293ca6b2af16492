#include "nav/short_range_layer.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace talus::nav {

CellCost Costmap::worst(std::size_t cell) const noexcept {
  return worst_of(std::span<const CellCost>(cells).subspan(cell * kHeadings, kHeadings));
}

namespace {

SightConfig sight_config(const ShortRangeConfig& config) {
  SightConfig sight;
  sight.lidars = config.lidars;
  sight.cells_per_side = config.settling.cells_per_side;
  sight.resolution_m = config.settling.resolution_m;
  return sight;
}

}  // namespace

ShortRangeLayer::ShortRangeLayer(const ShortRangeConfig& config)
    : config_(config),
      segmentation_(config.segmentation),
      settler_(config.settling),
      sight_(sight_config(config)),
      shifted_(config.segmentation.max_points),
      labels_(config.segmentation.max_points),
      labelled_(config.segmentation.max_points),
      ring_(std::max<std::size_t>(1, config.ring)) {
  const std::size_t side = config.settling.cells_per_side;
  for (Costmap& costmap : ring_) costmap.cells.assign(side * side * kHeadings, CellCost{});
  fused_.cells.assign(side * side * kHeadings, CellCost{});
}

namespace {

void count_cells(Costmap& costmap) noexcept {
  costmap.lethal = costmap.unknown = costmap.traversable = 0;
  const std::size_t cells = costmap.cells.size() / kHeadings;
  for (std::size_t cell = 0; cell < cells; ++cell) {
    const CellCost c = costmap.worst(cell);
    if (c.cost == kCostLethal) ++costmap.lethal;
    else if (c.cost == kCostUnknown) ++costmap.unknown;
    else ++costmap.traversable;
  }
}

}  // namespace

void ShortRangeLayer::fuse() noexcept {
  const Costmap& latest = at(0);
  const std::size_t side = cells_per_side();
  const double res = config_.settling.resolution_m, half = 0.5 * res * static_cast<double>(side);
  fused_.pose = latest.pose;
  fused_.sequence = latest.sequence;
  std::copy(latest.cells.begin(), latest.cells.end(), fused_.cells.begin());
  for (std::size_t age = 1; age < filled_; ++age) {
    const Costmap& older = at(age);
    // latest frame -> odometry frame -> the older costmap's frame.
    const double dyaw = latest.pose.yaw_rad - older.pose.yaw_rad;
    const double c = std::cos(dyaw), s = std::sin(dyaw);
    const double co = std::cos(older.pose.yaw_rad), so = std::sin(older.pose.yaw_rad);
    const double dx = latest.pose.x_m - older.pose.x_m, dy = latest.pose.y_m - older.pose.y_m;
    const double tx = co * dx + so * dy, ty = -so * dx + co * dy;  // latest's origin in older's frame
    const std::size_t shift = headings_turned(dyaw);  // latest's headings in the older frame
    for (std::size_t cy = 0; cy < side; ++cy) {
      const double y = (static_cast<double>(cy) + 0.5) * res - half;
      for (std::size_t cx = 0; cx < side; ++cx) {
        CellCost* cell = &fused_.cells[(cy * side + cx) * kHeadings];
        bool missing = false;
        for (std::size_t h = 0; h < kHeadings; ++h) missing = missing || cell[h].cost == kCostUnknown;
        if (!missing) continue;
        const double x = (static_cast<double>(cx) + 0.5) * res - half;
        const double ox = c * x - s * y + tx, oy = s * x + c * y + ty;
        const double fx = (ox + half) / res, fy = (oy + half) / res;
        if (!(fx >= 0 && fy >= 0 && fx < static_cast<double>(side) && fy < static_cast<double>(side))) continue;
        const CellCost* seen =
            &older.cells[(static_cast<std::size_t>(fy) * side + static_cast<std::size_t>(fx)) * kHeadings];
        for (std::size_t h = 0; h < kHeadings; ++h) {
          const CellCost& then = seen[(h + shift) % kHeadings];
          if (cell[h].cost == kCostUnknown && then.cost != kCostUnknown) cell[h] = then;
        }
      }
    }
  }
  count_cells(fused_);
}

void ShortRangeLayer::tell_why_unseen(Costmap& costmap) const noexcept {
  const std::size_t cells = costmap.cells.size() / kHeadings;
  for (std::size_t cell = 0; cell < cells; ++cell) {
    CellCost* headings = &costmap.cells[cell * kHeadings];
    if (!std::all_of(headings, headings + kHeadings, [](const CellCost& c) { return c.cost == kCostUnknown; })) continue;
    const Sight sight = sight_.at(cell);
    const std::uint8_t why = sight == Sight::kInView ? kReasonInView : sight == Sight::kBelowBeams ? kReasonBelowBeams : 0;
    for (std::size_t h = 0; h < kHeadings; ++h) headings[h].reasons = static_cast<std::uint8_t>(headings[h].reasons | why);
  }
}

void ShortRangeLayer::settle_into_ring(const CostmapPose& pose) noexcept {
  Costmap& costmap = ring_[next_];
  settler_.settle_all(costmap.cells);
  if (sight_.any_lidar()) tell_why_unseen(costmap);
  costmap.pose = pose;
  costmap.sequence = sequence_++;
  count_cells(costmap);
  next_ = (next_ + 1) % ring_.size();
  filled_ = std::min(filled_ + 1, ring_.size());
  fuse();
}

}  // namespace talus::nav
