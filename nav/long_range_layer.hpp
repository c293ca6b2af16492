#pragma once
// The long-range, low-resolution layer (DESIGN.md §3): an occupancy belief over a volume
// of voxels (about 1 m) that rolls with the robot, 100 m and more each way. Each scan
// raises the log-odds of the voxels its returns end in and lowers those its rays pass
// through, clamped so the belief can change its mind; the layer sees only large
// obstacles — a column of occupied voxels at least a wall's height — and leaves the
// ground's detail to the short- and mid-range layers.
//
// A scan updates every voxel it touches once, occupied winning over free — the semantics
// of OctoMap's insertPointCloud, with the same default probabilities. Instead of OctoMap's
// hash sets of keys, each voxel carries the number of the last scan that touched it, and
// the endpoints are marked before the rays are walked. With `merge_after_voxels` 0 the
// result is OctoMap's voxel for voxel (long_range_test). Otherwise each ray is walked
// back from its end towards the sensor only until it has run that many voxels through
// what other rays of the scan have already cleared — rays from one origin that meet stay
// within a voxel of each other from there on — and a return ending in the voxel the one
// before it ended in is not walked at all. The work is then about the voxels cleared
// rather than the voxels crossed; what it misses are voxels near the sensor that the
// merged rays' walks passed beside (measured in long_range_test and BENCHMARKS.md). It
// never clears a voxel no ray crossed, so it errs towards the unknown.
//
// Voxels are stored column-major (z fastest) so that the wall projection reads each
// column in one sweep. Sized at construction; a scan allocates nothing.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "nav/cell_cost.hpp"
#include "nav/rolling_grid.hpp"

namespace talus::nav {

struct LongRangeConfig {
  double resolution_m = 1.0;
  std::size_t cells_per_side = 256;  // horizontally, centred on the robot
  std::size_t cells_high = 32;       // vertically, centred on the robot
  double max_range_m = 100.0;        // returns beyond clear their ray to here and no further
  // OctoMap's defaults.
  double hit_probability = 0.7, miss_probability = 0.4;
  double min_probability = 0.1192, max_probability = 0.971;
  double wall_height_m = 3.0;  // occupied voxels stacked this high make a column a wall
  std::size_t max_rays = 65'536;  // walks a scan keeps track of (merging); beyond, it walks all
  std::uint32_t merge_after_voxels = 2;  // 0: walk every ray to the sensor
};

struct Voxel {
  float log_odds = 0;
  // 2 * the last scan that touched it, + 1 when that scan cleared it; 0: never observed.
  std::uint32_t touched = 0;
  bool known() const noexcept { return touched != 0; }
  bool occupied() const noexcept { return touched != 0 && log_odds > 0; }
};

class LongRangeLayer {
 public:
  using Volume = RollingGrid<Voxel, 3>;   // axes z, x, y
  using Walls = RollingGrid<CellCost, 2>;  // axes x, y: the projection

  explicit LongRangeLayer(const LongRangeConfig& config);

  // Moves the volume (and the wall grid) to centre on (x, y, z) of the odometry frame.
  void follow(double x_m, double y_m, double z_m) noexcept;
  // One cloud (P: float or double x_m, y_m, z_m; the odometry frame) seen from `origin`.
  // Non-finite points are skipped; rays are walked only inside the volume.
  template <class P>
  void insert(std::span<const P> points, double origin_x_m, double origin_y_m, double origin_z_m) noexcept;
  // The wall grid brought up to date with the volume: LETHAL (step) where a column holds
  // a wall, 0 where anything of it is known, UNKNOWN elsewhere. Only the columns scans
  // have touched since the last projection are looked at again.
  void project() noexcept;

  // Forgets the volume and the walls (a recovery rebuilds from fresh scans).
  void clear() noexcept;

  const Volume& volume() const noexcept { return volume_; }
  const Walls& walls() const noexcept { return walls_; }
  // The voxel holding a point of the odometry frame (an unobserved one outside).
  const Voxel& voxel_at(double x_m, double y_m, double z_m) const noexcept;
  std::uint64_t scans() const noexcept { return scan_; }
  std::uint64_t voxel_updates() const noexcept { return updates_; }

 private:
  struct Lattice {
    std::int64_t x, y, z;
    bool operator==(const Lattice&) const = default;
  };
  Lattice lattice_of(double x_m, double y_m, double z_m) const noexcept {
    return {volume_.lattice(x_m), volume_.lattice(y_m), volume_.lattice(z_m)};
  }
  // A return (dx, dy, dz) from the origin is within the maximum range (NaN is not).
  bool in_range(double dx, double dy, double dz) const noexcept {
    return dx * dx + dy * dy + dz * dz <= config_.max_range_m * config_.max_range_m;
  }
  // Raises the belief of the voxel a return ended in.
  void mark_end(const Lattice& end) noexcept;
  // Clears the voxels from the origin's to the end's, the end's excluded, inside the volume.
  void clear_ray(double ox, double oy, double oz, double ex, double ey, double ez) noexcept;
  // Amanatides and Woo's walk from (ax, ay, az) towards (bx, by, bz) inside the volume:
  // visit(voxel, its column's slot) for each voxel from a's (if `from_a`) to b's (if `to_b`), while it
  // returns true.
  template <class Visit>
  void walk(const double (&a)[3], const double (&b)[3], bool from_a, bool to_b, Visit visit) noexcept;

  LongRangeConfig config_;
  float hit_, miss_, min_, max_;
  std::int64_t wall_voxels_;
  Volume volume_;
  Walls walls_;
  std::vector<std::uint32_t> ray_points_;  // this scan's returns whose rays are walked
  std::vector<std::uint8_t> dirty_;        // per column slot: touched since the last projection
  std::uint32_t scan_ = 0;
  std::uint64_t updates_ = 0;
};

template <class P>
void LongRangeLayer::insert(std::span<const P> points, double origin_x_m, double origin_y_m,
                            double origin_z_m) noexcept {
  ++scan_;
  // First every return's end, then the rays: occupied wins. A return ending in the voxel
  // the previous one ended in needs no second look at its end, nor (merging) a walk.
  const bool merging = config_.merge_after_voxels > 0;
  std::size_t rays = 0;
  bool every_ray = !merging;
  Lattice previous{0, 0, std::numeric_limits<std::int64_t>::min()};
  for (std::size_t i = 0; i < points.size(); ++i) {
    const P& p = points[i];
    if (in_range(p.x_m - origin_x_m, p.y_m - origin_y_m, p.z_m - origin_z_m)) {
      const Lattice end = lattice_of(p.x_m, p.y_m, p.z_m);
      if (end == previous) continue;
      previous = end;
      mark_end(end);
    }
    if (rays < ray_points_.size()) ray_points_[rays++] = static_cast<std::uint32_t>(i);
    else every_ray = true;  // more walks than room: walk them all
  }
  const auto clear_towards = [&](const P& p) {
    const double dx = p.x_m - origin_x_m, dy = p.y_m - origin_y_m, dz = p.z_m - origin_z_m;
    const double range = std::sqrt(dx * dx + dy * dy + dz * dz);
    if (!std::isfinite(range) || range == 0) return;
    const double reach = std::min(1.0, config_.max_range_m / range);
    clear_ray(origin_x_m, origin_y_m, origin_z_m, origin_x_m + dx * reach, origin_y_m + dy * reach,
              origin_z_m + dz * reach);
  };
  if (every_ray) {
    for (const P& p : points) clear_towards(p);
  } else {
    for (std::size_t k = 0; k < rays; ++k) clear_towards(points[ray_points_[k]]);
  }
}

}  // namespace talus::nav
