#pragma once
// Scoring a short-range costmap against the simulator's ground truth (DESIGN.md §7): each
// cell within the radius is placed in the world by the robot's true pose at the scan (so
// localisation error does not count against perception), and the costmap's verdict at its
// worst heading is compared with the hazard map's (also judged over every heading).
//
// Cells on the boundary between traversable and hazardous ground — a truth cell with a
// neighbour of the other class — are not scored: there the truth itself is uncertain by
// half a cell (the hazard map pools the world into its cells) and a costmap of the same
// resolution, placed by a pose a few centimetres off, by another. They are counted.
//
// Recall is over the hazard cells the costmap has seen: a cell no return has reached is
// unknown, neither found nor missed, and its share is reported beside the recall.
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "nav/short_range_layer.hpp"
#include "platform/sim/robot_sim.hpp"
#include "platform/sim/world/hazard_map.hpp"
#include "tools/eval/error_map.hpp"

namespace talus::eval {

// The hazard map with its traversable/hazardous boundary marked.
class ScoredTruth {
 public:
  explicit ScoredTruth(const platform::sim::HazardMap& hazards);
  struct Cell {
    platform::sim::Hazard hazard;
    bool boundary;
    std::size_t index;  // into the hazard map's cells
  };
  // The truth at a world point; nullopt outside the map.
  std::optional<Cell> at(double x_m, double y_m) const noexcept;

 private:
  const platform::sim::HazardMap& hazards_;
  std::vector<bool> boundary_;
};

struct HazardTally {
  std::uint64_t cells = 0;    // ground-truth cells of this kind within the radius
  std::uint64_t lethal = 0;   // ... the costmap calls lethal
  std::uint64_t unknown = 0;  // ... the costmap has not seen
  // The rest the costmap calls traversable: the misses.
  std::uint64_t missed() const noexcept { return cells - lethal - unknown; }
  // lethal over the cells seen; 1 when none was seen.
  double recall() const noexcept;
  double unknown_share() const noexcept;
};

struct TraversabilityScore {
  std::uint64_t costmaps = 0;
  std::array<HazardTally, platform::sim::kHazardKinds> by_hazard{};  // index: Hazard; 0 unused
  // Ground-truth traversable cells the costmap has seen, and those it calls lethal.
  std::uint64_t safe_seen = 0, safe_lethal = 0;
  // The false positives by the reason bits they carry (slope, step, negative, roughness).
  std::array<std::uint64_t, 4> safe_lethal_by_reason{};
  std::uint64_t boundary_cells = 0;  // within the radius, on the boundary: not scored

  HazardTally hazards() const noexcept;  // every kind together
  double false_positive_rate() const noexcept;
};

// Adds `costmap`, taken with the robot at `truth`, to `score`, and its errors to `errors`
// when given.
void score_costmap(const nav::Costmap& costmap, std::size_t cells_per_side, double resolution_m,
                   const platform::sim::TruePose& truth, const ScoredTruth& hazards, double radius_m,
                   TraversabilityScore& score, ErrorMap* errors = nullptr) noexcept;

}  // namespace talus::eval
