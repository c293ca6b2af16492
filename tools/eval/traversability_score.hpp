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
// unknown, neither found nor missed, and its share is reported beside the recall. The
// truth calls a cell traversable only if it is safe at every heading, so the costmap is
// taken to call it traversable only if it judged every heading (none lethal): a cell
// with a heading unknown is not seen. (Costmap::worst() goes by the known headings; the
// planners read each heading.)
//
// A cell the costmap has seen may still hide its hazard from every return: the returns
// under a footprint may miss the rock between a sparse lidar's rings, or the floor of a
// hole behind its rim. So each hazard cell seen is also judged on the world cells the
// returns of the fused scans reached (ShownHazards), and the recall is reported again
// over the hazards so shown: what perception missed of what the sensor showed it.
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "nav/labelled_point.hpp"
#include "nav/short_range_layer.hpp"
#include "platform/sim/robot_sim.hpp"
#include "platform/sim/world/hazard_map.hpp"
#include "tools/eval/error_map.hpp"

namespace talus::eval {

// The hazard map with its traversable/hazardous boundary marked, and the map cells the
// scans' returns reached.
class ScoredTruth {
 public:
  // Without the world's shown hazards nothing is shown: the shown tallies stay zero.
  explicit ScoredTruth(const platform::sim::HazardMap& hazards);
  explicit ScoredTruth(const platform::sim::ShownHazards& shown);
  struct Cell {
    platform::sim::Hazard hazard;
    bool boundary;
    std::size_t index;  // into the hazard map's cells
  };
  // The truth at a world point; nullopt outside the map.
  std::optional<Cell> at(double x_m, double y_m) const noexcept;

  // Scan `sequence`'s points (the robot frame), taken with the robot at `truth`.
  void add_returns(std::span<const nav::LabelledPoint> points, const platform::sim::TruePose& truth,
                   std::uint64_t sequence) noexcept;
  // Whether the returns of the scans from `first_sequence` on show a hazard at `cell`.
  bool shown(std::size_t cell, std::uint64_t first_sequence) const noexcept;

 private:
  const platform::sim::HazardMap& hazards_;
  const platform::sim::ShownHazards* shown_ = nullptr;
  std::vector<bool> boundary_;
  std::vector<std::uint64_t> last_return_;  // per map cell: 1 + the last scan reaching it, 0: none
};

struct HazardTally {
  std::uint64_t cells = 0;    // ground-truth cells of this kind within the radius
  std::uint64_t lethal = 0;   // ... the costmap calls lethal
  std::uint64_t unknown = 0;  // ... the costmap has not seen
  // Of the seen, those whose hazard the returns showed, and of these the lethal.
  std::uint64_t shown = 0, shown_lethal = 0;
  // The rest the costmap calls traversable: the misses.
  std::uint64_t missed() const noexcept { return cells - lethal - unknown; }
  std::uint64_t shown_missed() const noexcept { return shown - shown_lethal; }
  // lethal over the cells seen; 1 when none was seen.
  double recall() const noexcept;
  // lethal over the hazards shown; 1 when none was.
  double shown_recall() const noexcept;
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

// Adds `costmap`, taken with the robot at `truth` and fused from the scans from
// `first_sequence` on, to `score`, and its errors to `errors` when given.
void score_costmap(const nav::Costmap& costmap, std::size_t cells_per_side, double resolution_m,
                   const platform::sim::TruePose& truth, const ScoredTruth& hazards, std::uint64_t first_sequence,
                   double radius_m, TraversabilityScore& score, ErrorMap* errors = nullptr) noexcept;

}  // namespace talus::eval
