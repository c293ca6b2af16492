#pragma once
// Ground truth: where a platform can stand, computed from the world itself (no sensing),
// to score costmaps against and to draw on the run's map. A cell is traversable only if
// the platform centred there is safe at each of 8 headings (a rectangle looks the same
// from yaw and yaw + 180 degrees, so 4 footprints are evaluated); otherwise the cell
// reports the highest-ranked hazard found at any heading.
//
// Per heading, on the world sampled at the output resolution (each output cell pooling
// its world cells: mean ground, highest and lowest top, largest step to a neighbour,
// lowest ceiling, deepest hole or cliff), over the output cells whose centre lies in the
// footprint, a settled plane is fitted — least squares through the mean ground of the
// non-solid cells: the platform rests on ground, not on the top of a wall or a box — and
// the tests, in rank order, are:
//   negative       a hole or a cliff's low side (Surface::lowered_m) deeper than
//                  max_step_m under the footprint, or the world's edge;
//   obstacle       any top more than clearance_m above the plane (rocks, walls, boxes,
//                  poles under the body), or no ground at all under the footprint;
//   negative       ground more than max_step_m below the plane: a drop under the body.
//                  With an obstacle too (an edge, or a rock lifting the plane off the
//                  ground around it) the larger departure from the footprint's median
//                  ground names the hazard: a drop for a body mostly above the edge;
//   low_ceiling    a ceiling less than the body height above the plane;
//   step           a height jump between neighbouring world cells larger than max_step_m;
//   slope          the plane tilted more than max_tilt_rad.
// Pooling makes the test conservative by up to half an output cell at hazard edges.
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "platform/sim/world.hpp"

namespace talus::platform::sim {

struct PlatformEnvelope {
  double length_m = 0, width_m = 0;  // footprint
  double clearance_m = 0;            // belly above the ground
  double max_step_m = 0;             // largest step (and drop) it drives over
  double max_tilt_rad = 0;           // steepest settled attitude it holds
};

enum class Hazard : std::uint8_t { kSafe = 0, kNegative, kObstacle, kLowCeiling, kStep, kSlope };
inline constexpr int kHazardKinds = 6;
const char* to_string(Hazard h) noexcept;  // "safe", "negative", "obstacle", "low_ceiling", "step", "slope"

struct HazardOptions {
  double resolution_m = 0.1;  // rounded to a whole number of world cells
  double body_height_m = 0;   // free height the body needs above the ground; 0: clearance + 0.5 m
  // The region to evaluate in world coordinates; an empty box (max <= min) is the whole world.
  double min_x_m = 0, min_y_m = 0, max_x_m = 0, max_y_m = 0;
};

struct HazardMap {
  double origin_x_m = 0, origin_y_m = 0;  // corner of cell (0, 0)
  double resolution_m = 0;
  std::uint32_t cells_x = 0, cells_y = 0;
  std::vector<Hazard> cells;  // row-major, index = iy * cells_x + ix

  // nullopt outside the map.
  std::optional<Hazard> at(double x_m, double y_m) const noexcept;
};

HazardMap compute_hazard_map(const World& world, const PlatformEnvelope& platform,
                             const HazardOptions& options = {});

class HazardEvaluator;

// The truth, and the truth judged again from part of the world only — the map cells a
// sensor's returns reached — to tell a hazard the returns showed from one no return could
// have: a rock between a sparse lidar's rings, a hole's floor behind its rim, the world's
// edge. Each footprint is judged on its shown cells alone (the same tests; a footprint
// with none shown is safe: nothing to judge). Built once; a query allocates nothing.
class ShownHazards {
 public:
  ShownHazards(const World& world, const PlatformEnvelope& platform, const HazardOptions& options = {});
  ~ShownHazards();
  const HazardMap& map() const noexcept { return map_; }
  // Map cell `cell` (an index into map().cells) from the cells i with last_shown[i] >= since
  // (last_shown: one entry per map cell).
  Hazard at(std::size_t cell, std::span<const std::uint64_t> last_shown, std::uint64_t since) const noexcept;

 private:
  std::unique_ptr<HazardEvaluator> evaluator_;
  HazardMap map_;
};

}  // namespace talus::platform::sim
