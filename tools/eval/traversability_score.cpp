#include "tools/eval/traversability_score.hpp"

#include <cmath>

namespace talus::eval {

using platform::sim::Hazard;

double TraversabilityScore::recall() const noexcept {
  std::uint64_t cells = 0, lethal = 0;
  for (std::size_t k = 1; k < by_hazard.size(); ++k) {
    cells += by_hazard[k].cells;
    lethal += by_hazard[k].lethal;
  }
  return cells == 0 ? 1.0 : static_cast<double>(lethal) / static_cast<double>(cells);
}

double TraversabilityScore::recall(Hazard kind) const noexcept {
  const HazardTally& t = by_hazard[static_cast<std::size_t>(kind)];
  return t.cells == 0 ? 1.0 : static_cast<double>(t.lethal) / static_cast<double>(t.cells);
}

double TraversabilityScore::false_positive_rate() const noexcept {
  return safe_seen == 0 ? 0.0 : static_cast<double>(safe_lethal) / static_cast<double>(safe_seen);
}

void score_costmap(const nav::Costmap& costmap, std::size_t cells_per_side, double resolution_m,
                   const platform::sim::TruePose& truth, const platform::sim::HazardMap& hazards, double radius_m,
                   TraversabilityScore& score) noexcept {
  ++score.costmaps;
  const double c = std::cos(truth.yaw_rad), s = std::sin(truth.yaw_rad);
  const double half = 0.5 * resolution_m * static_cast<double>(cells_per_side);
  for (std::size_t cy = 0; cy < cells_per_side; ++cy) {
    for (std::size_t cx = 0; cx < cells_per_side; ++cx) {
      const double x = (static_cast<double>(cx) + 0.5) * resolution_m - half;
      const double y = (static_cast<double>(cy) + 0.5) * resolution_m - half;
      if (x * x + y * y > radius_m * radius_m) continue;
      const auto truth_here = hazards.at(truth.x_m + c * x - s * y, truth.y_m + s * x + c * y);
      if (!truth_here) continue;
      const nav::CellCost verdict = costmap.worst(cy * cells_per_side + cx);
      if (*truth_here == Hazard::kSafe) {
        if (verdict.cost == nav::kCostUnknown) continue;
        ++score.safe_seen;
        if (verdict.cost == nav::kCostLethal) {
          ++score.safe_lethal;
          for (std::size_t bit = 0; bit < score.safe_lethal_by_reason.size(); ++bit) {
            if (verdict.reasons & (1u << bit)) ++score.safe_lethal_by_reason[bit];
          }
        }
        continue;
      }
      HazardTally& tally = score.by_hazard[static_cast<std::size_t>(*truth_here)];
      ++tally.cells;
      if (verdict.cost == nav::kCostLethal) ++tally.lethal;
      if (verdict.cost == nav::kCostUnknown) ++tally.unknown;
    }
  }
}

}  // namespace talus::eval
