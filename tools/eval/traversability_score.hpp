#pragma once
// Scoring a short-range costmap against the simulator's ground truth (DESIGN.md §7): each
// cell within the radius is placed in the world by the robot's true pose at the scan (so
// localisation error does not count against perception), and the costmap's verdict at its
// worst heading is compared with the hazard map's (also judged over every heading).
#include <array>
#include <cstdint>
#include <string>

#include "nav/short_range_layer.hpp"
#include "platform/sim/robot_sim.hpp"
#include "platform/sim/world/hazard_map.hpp"

namespace talus::eval {

struct HazardTally {
  std::uint64_t cells = 0;       // ground-truth cells of this kind, within the radius
  std::uint64_t lethal = 0;      // ... the costmap calls lethal
  std::uint64_t unknown = 0;     // ... the costmap has not seen
};

struct TraversabilityScore {
  std::uint64_t costmaps = 0;
  std::array<HazardTally, platform::sim::kHazardKinds> by_hazard{};  // index: Hazard
  // Ground-truth traversable cells the costmap has seen, and those it calls lethal.
  std::uint64_t safe_seen = 0, safe_lethal = 0;
  // The false positives by the reason bits they carry (slope, step, negative, roughness).
  std::array<std::uint64_t, 4> safe_lethal_by_reason{};

  // Over every hazard kind: lethal / cells.
  double recall() const noexcept;
  double recall(platform::sim::Hazard kind) const noexcept;
  double false_positive_rate() const noexcept;
};

// Adds `costmap`, taken with the robot at `truth`, to `score`.
void score_costmap(const nav::Costmap& costmap, std::size_t cells_per_side, double resolution_m,
                   const platform::sim::TruePose& truth, const platform::sim::HazardMap& hazards, double radius_m,
                   TraversabilityScore& score) noexcept;

}  // namespace talus::eval
