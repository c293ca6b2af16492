#pragma once
// Traversability by settling (DESIGN.md §4): the robot's footprint is set down on the
// ground points beneath it at a pose (x, y, heading), the least-squares plane is its
// settled attitude, and the pose is judged —
//   tip-over:  the plane's tilt against the platform's limit;
//   step:      points inside the settled body, above the clearance and below its top;
//   negative:  points more than a step below the ground under the footprint (the floor of
//              a hole, the foot of a drop) — lethal; or too few ground points under a
//              part of the footprint (its length in support_parts, its width halved — a
//              footprint overhanging a rim), or none under it with ground seen in the ring
//              around it (an occluded hole, a shadow) — unknown with the negative reason:
//              a single scan of a sparse lidar leaves gaps between its rings that only
//              the ring of scans (or the mid-range layer) can tell from holes;
//   roughness: the points' residual about the plane — a cost, and lethal beyond a limit.
// In stair mode (tracked robots) the attitude is instead the worse of two planes, one
// through the highest and one through the lowest ground point of each cell — the upper
// and lower contact envelopes — and the roughness limit is half the platform's step: a
// track bridges steps that an averaged plane would call rough.
//
// Every query costs O(1): the scan's points go once into summed-area tables of their
// moments, in a grid aligned with the robot and one turned 45°, so each of the 8 headings
// (4 footprints: a heading and its reverse settle alike) is an axis-aligned rectangle.
//
// Body points are judged by their height above the ground the segmentation found under
// them, not above the settled plane: the two agree to within the plane's residual, and
// the first is what summed-area tables can count. Sized at construction; a scan
// allocates nothing.
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <span>
#include <vector>

#include "nav/cell_cost.hpp"
#include "nav/point_moments.hpp"
#include "nav/summed_area_table.hpp"
#include "nav/turned_grid.hpp"

namespace talus::nav {

struct SettlingConfig {
  double length_m = 1.0, width_m = 0.6;  // the footprint
  double clearance_m = 0.13;             // belly above the ground
  double body_height_m = 0.26;           // chassis above the clearance
  double max_tilt_rad = 0.44;
  double max_roughness_m = 0.04;         // RMS about the plane beyond which it is lethal
  double max_step_m = 0.10;              // stair mode's roughness limit is half this
  std::uint32_t max_body_points = 2;     // tolerated inside the body (noise, dust)
  std::uint32_t min_support_points = 3;  // ground points under each part of the footprint:
  std::uint32_t support_parts = 2;       // its length cut into this many, its width halved
  double surround_m = 0.5;               // the ring around a footprint that tells a hole from unseen
  bool stair_mode = false;
  std::size_t cells_per_side = 200;      // the grid, centred on the robot
  double resolution_m = 0.1;
};

inline constexpr std::size_t kHeadings = 8;  // every 45°, heading 0 along the robot's x

// How many headings round (0 .. kHeadings - 1, the nearest) a frame turned by yaw_rad is:
// heading h of the turned frame is heading h + headings_turned(yaw_rad) of the other.
inline std::size_t headings_turned(double yaw_rad) noexcept {
  const auto n = static_cast<long>(kHeadings);
  return static_cast<std::size_t>((std::lround(yaw_rad / (std::numbers::pi / 4)) % n + n) % n);
}

struct SettledPose {
  PlaneFit plane;           // in the grid of the heading (robot frame for even headings)
  double tilt_rad = 0;
  std::uint32_t ground_points = 0, body_points = 0;
  std::uint32_t below_points = 0;     // points more than max_step_m below the ground
  std::uint32_t weakest_support = 0;  // ground points under the least supported part
  std::uint32_t surround_points = 0;  // ground points in the ring around the footprint
  CellCost cost;
};

class Settler {
 public:
  explicit Settler(const SettlingConfig& config);

  void clear() noexcept;
  // Points of the robot frame (gravity-aligned, origin on the ground below the base).
  void add_ground(double x, double y, double z) noexcept;
  // A point that is not ground, `height_m` above the ground beneath it (negative below).
  void add_obstacle(double x, double y, double height_m) noexcept;
  void build() noexcept;

  // The footprint centred at (x, y) of the robot frame, along heading index `heading`.
  SettledPose settle(double x, double y, std::size_t heading) const noexcept;
  // Every cell of the robot-aligned grid within the inscribed disc (the short range) at
  // every heading: out[cell * kHeadings + h], cells row by row (y outer); cells outside
  // the disc are kCostUnknown. `out` holds cells_per_side^2 * kHeadings entries.
  void settle_all(std::span<CellCost> out) const noexcept;

  const SettlingConfig& config() const noexcept { return config_; }

 private:
  struct Tables {
    Tables(const SettlingConfig& config, double rotation_rad);
    TurnedGrid geometry;
    SummedAreaTable<PointMoments> ground, upper, lower;  // upper, lower: stair mode only
    SummedAreaTable<std::uint32_t> ground_count, body, below;
    // Per cell, the highest and lowest ground point (stair mode's envelopes).
    std::vector<float> highest, lowest;
  };
  // The footprint covering `footprint` (cells) in `t`, centred at grid coordinates (gx, gy).
  SettledPose settle_cells(const Tables& t, const CellRect& footprint, double gx, double gy) const noexcept;
  CellRect footprint_cells(const Tables& t, double gx, double gy, bool along_x) const noexcept;
  CellCost judge(SettledPose& pose) const noexcept;

  SettlingConfig config_;
  std::array<Tables, 2> grids_;  // aligned with the robot, and turned 45°
  std::int64_t surround_cells_;
};

}  // namespace talus::nav
