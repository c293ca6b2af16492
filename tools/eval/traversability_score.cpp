#include "tools/eval/traversability_score.hpp"

#include <cmath>

namespace talus::eval {

using platform::sim::Hazard;

ScoredTruth::ScoredTruth(const platform::sim::ShownHazards& shown) : ScoredTruth(shown.map()) {
  shown_ = &shown;
  last_return_.assign(hazards_.cells.size(), 0);
}

ScoredTruth::ScoredTruth(const platform::sim::HazardMap& hazards)
    : hazards_(hazards), boundary_(hazards.cells.size(), false) {
  const std::size_t nx = hazards.cells_x, ny = hazards.cells_y;
  const auto safe = [&](std::size_t ix, std::size_t iy) { return hazards.cells[iy * nx + ix] == Hazard::kSafe; };
  for (std::size_t iy = 0; iy < ny; ++iy) {
    for (std::size_t ix = 0; ix < nx; ++ix) {
      const bool here = safe(ix, iy);
      for (std::size_t jy = iy > 0 ? iy - 1 : 0; jy <= std::min(iy + 1, ny - 1) && !boundary_[iy * nx + ix]; ++jy) {
        for (std::size_t jx = ix > 0 ? ix - 1 : 0; jx <= std::min(ix + 1, nx - 1); ++jx) {
          if (safe(jx, jy) != here) {
            boundary_[iy * nx + ix] = true;
            break;
          }
        }
      }
    }
  }
}

std::optional<ScoredTruth::Cell> ScoredTruth::at(double x_m, double y_m) const noexcept {
  const double fx = (x_m - hazards_.origin_x_m) / hazards_.resolution_m;
  const double fy = (y_m - hazards_.origin_y_m) / hazards_.resolution_m;
  if (!(fx >= 0 && fy >= 0 && fx < hazards_.cells_x && fy < hazards_.cells_y)) return std::nullopt;
  const std::size_t i = static_cast<std::size_t>(fy) * hazards_.cells_x + static_cast<std::size_t>(fx);
  return Cell{hazards_.cells[i], boundary_[i], i};
}

void ScoredTruth::add_returns(std::span<const nav::LabelledPoint> points, const platform::sim::TruePose& truth,
                              std::uint64_t sequence) noexcept {
  if (!shown_) return;
  const double c = std::cos(truth.yaw_rad), s = std::sin(truth.yaw_rad);
  for (const nav::LabelledPoint& p : points) {
    const auto cell = at(truth.x_m + c * p.x_m - s * p.y_m, truth.y_m + s * p.x_m + c * p.y_m);
    if (cell) last_return_[cell->index] = sequence + 1;
  }
}

bool ScoredTruth::shown(std::size_t cell, std::uint64_t first_sequence) const noexcept {
  return shown_ && shown_->at(cell, last_return_, first_sequence + 1) != Hazard::kSafe;
}

double HazardTally::recall() const noexcept {
  const std::uint64_t seen = cells - unknown;
  return seen == 0 ? 1.0 : static_cast<double>(lethal) / static_cast<double>(seen);
}

double HazardTally::shown_recall() const noexcept {
  return shown == 0 ? 1.0 : static_cast<double>(shown_lethal) / static_cast<double>(shown);
}

double HazardTally::unknown_share() const noexcept {
  return cells == 0 ? 0.0 : static_cast<double>(unknown) / static_cast<double>(cells);
}

HazardTally TraversabilityScore::hazards() const noexcept {
  HazardTally all;
  for (std::size_t k = 1; k < by_hazard.size(); ++k) {
    all.cells += by_hazard[k].cells;
    all.lethal += by_hazard[k].lethal;
    all.unknown += by_hazard[k].unknown;
    all.shown += by_hazard[k].shown;
    all.shown_lethal += by_hazard[k].shown_lethal;
  }
  return all;
}

double TraversabilityScore::false_positive_rate() const noexcept {
  return safe_seen == 0 ? 0.0 : static_cast<double>(safe_lethal) / static_cast<double>(safe_seen);
}

namespace {
// The costmap's verdict on a cell as the truth's is given: traversable only if every
// heading was judged and none is lethal, as the truth calls a cell safe only at every
// heading. Costmap::worst() takes the known headings for the cell (what a planner without
// a heading goes by); the planners read the headings themselves.
nav::CellCost judged(const nav::Costmap& costmap, std::size_t cell) noexcept {
  const nav::CellCost worst = costmap.worst(cell);
  if (worst.cost == nav::kCostLethal) return worst;
  for (std::size_t h = 0; h < nav::kHeadings; ++h) {
    if (costmap.cells[cell * nav::kHeadings + h].cost == nav::kCostUnknown) return {};
  }
  return worst;
}
}  // namespace

void score_costmap(const nav::Costmap& costmap, std::size_t cells_per_side, double resolution_m,
                   const platform::sim::TruePose& truth, const ScoredTruth& hazards, std::uint64_t first_sequence,
                   double radius_m, TraversabilityScore& score, ErrorMap* errors) noexcept {
  ++score.costmaps;
  const double c = std::cos(truth.yaw_rad), s = std::sin(truth.yaw_rad);
  const double half = 0.5 * resolution_m * static_cast<double>(cells_per_side);
  for (std::size_t cy = 0; cy < cells_per_side; ++cy) {
    for (std::size_t cx = 0; cx < cells_per_side; ++cx) {
      const double x = (static_cast<double>(cx) + 0.5) * resolution_m - half;
      const double y = (static_cast<double>(cy) + 0.5) * resolution_m - half;
      if (x * x + y * y > radius_m * radius_m) continue;
      const double wx = truth.x_m + c * x - s * y, wy = truth.y_m + s * x + c * y;
      const auto truth_here = hazards.at(wx, wy);
      if (!truth_here) continue;
      if (truth_here->boundary) {
        ++score.boundary_cells;
        continue;
      }
      const nav::CellCost verdict = judged(costmap, cy * cells_per_side + cx);
      if (truth_here->hazard == Hazard::kSafe) {
        if (verdict.cost == nav::kCostUnknown) continue;
        ++score.safe_seen;
        if (verdict.cost == nav::kCostLethal) {
          ++score.safe_lethal;
          if (errors) errors->add_false_positive(truth_here->index);
          for (std::size_t bit = 0; bit < score.safe_lethal_by_reason.size(); ++bit) {
            if (verdict.reasons & (1u << bit)) ++score.safe_lethal_by_reason[bit];
          }
        }
        continue;
      }
      HazardTally& tally = score.by_hazard[static_cast<std::size_t>(truth_here->hazard)];
      ++tally.cells;
      if (verdict.cost == nav::kCostLethal) ++tally.lethal;
      if (verdict.cost == nav::kCostUnknown) {
        ++tally.unknown;
      } else if (hazards.shown(truth_here->index, first_sequence)) {
        ++tally.shown;
        if (verdict.cost == nav::kCostLethal) ++tally.shown_lethal;
      }
      if (errors && verdict.cost != nav::kCostLethal && verdict.cost != nav::kCostUnknown) {
        errors->add_miss(truth_here->index);
      }
    }
  }
}

}  // namespace talus::eval
