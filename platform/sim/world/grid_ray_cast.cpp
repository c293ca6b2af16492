// GridWorld::cast: a two-level digital differential analyser (Amanatides & Woo 1987) over
// tiles, then cells. Cell and tile boundaries are computed the same way (boundary index
// times resolution, never by accumulation), so a tile's exit is exactly the last cell's
// exit and the two walks agree to the bit.
#include <algorithm>
#include <cmath>
#include <limits>

#include "platform/sim/ray_slab.hpp"
#include "platform/sim/world/grid_world.hpp"

namespace talus::platform::sim {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Ray parameter of the grid line `boundary` (a cell index) along one axis.
inline double crossing(std::int64_t boundary, double resolution_m, double o, double inverse) noexcept {
  return (static_cast<double>(boundary) * resolution_m - o) * inverse;
}

// Parameter of the next grid line a ray crosses from cell `cell` (stepping `step` cells of
// `stride`), or +infinity when the ray does not move along this axis.
inline double next_crossing(std::int64_t cell, int step, std::int64_t stride, double resolution_m,
                            double o, double inverse) noexcept {
  if (step == 0) return kInf;
  return crossing(step > 0 ? (cell + 1) * stride : cell * stride, resolution_m, o, inverse);
}

}  // namespace

RayHit GridWorld::cast(const double origin[3], const double direction[3],
                       double max_range_m) const noexcept {
  // Grid frame: x, y from the corner of cell (0, 0).
  const double o[3] = {origin[0] - info_.origin_x_m, origin[1] - info_.origin_y_m, origin[2]};
  const double* d = direction;
  const double res = info_.resolution_m;
  double t0 = 0.0, t1 = max_range_m;
  if (!(t1 > 0.0)) return {};
  const double inverse[3] = {d[0] != 0.0 ? 1.0 / d[0] : 0.0, d[1] != 0.0 ? 1.0 / d[1] : 0.0, d[2] != 0.0 ? 1.0 / d[2] : 0.0};
  if (!clip_slab(o[0], d[0], inverse[0], info_.cells_x * res, t0, t1) ||
      !clip_slab(o[1], d[1], inverse[1], info_.cells_y * res, t0, t1)) {
    return {};
  }
  if (min_ceiling_ == std::numeric_limits<float>::infinity()) {
    // Open sky: nothing to hit above the highest ground.
    const double top = max_ground_;
    if (d[2] >= 0.0) {
      if (o[2] + t0 * d[2] > top) return {};
      if (d[2] > 0.0) t1 = std::min(t1, (top - o[2]) * inverse[2]);
    } else if (o[2] + t0 * d[2] > top) {
      t0 = std::max(t0, (top - o[2]) * inverse[2]);
    }
    if (t0 > t1) return {};
  }

  const int step_x = d[0] > 0.0 ? 1 : (d[0] < 0.0 ? -1 : 0);
  const int step_y = d[1] > 0.0 ? 1 : (d[1] < 0.0 ? -1 : 0);
  const double per_tile = inverse_resolution_ / kTileCells;
  std::int64_t tx = std::clamp<std::int64_t>(static_cast<std::int64_t>(std::floor((o[0] + t0 * d[0]) * per_tile)), 0, tiles_x_ - 1);
  std::int64_t ty = std::clamp<std::int64_t>(static_cast<std::int64_t>(std::floor((o[1] + t0 * d[1]) * per_tile)), 0, tiles_y_ - 1);
  double next_x = next_crossing(tx, step_x, kTileCells, res, o[0], inverse[0]);
  double next_y = next_crossing(ty, step_y, kTileCells, res, o[1], inverse[1]);
  double t_enter = t0;
  for (;;) {
    const double t_exit = std::min({next_x, next_y, t1});
    const std::size_t tile = static_cast<std::size_t>(ty) * tiles_x_ + static_cast<std::size_t>(tx);
    const double za = o[2] + t_enter * d[2], zb = o[2] + t_exit * d[2];
    const bool clear = std::min(za, zb) > tile_max_ground_[tile] && std::max(za, zb) < tile_min_ceiling_[tile];
    if (!clear) {
      const double t = cast_in_tile(o, d, inverse, static_cast<std::uint32_t>(tx), static_cast<std::uint32_t>(ty), t_enter, t_exit);
      if (t >= 0.0) return {true, t};
    }
    if (t_exit >= t1) return {};
    if (next_x <= next_y) {
      tx += step_x;
      if (tx < 0 || tx >= tiles_x_) return {};
      next_x = next_crossing(tx, step_x, kTileCells, res, o[0], inverse[0]);
    } else {
      ty += step_y;
      if (ty < 0 || ty >= tiles_y_) return {};
      next_y = next_crossing(ty, step_y, kTileCells, res, o[1], inverse[1]);
    }
    t_enter = t_exit;
  }
}

double GridWorld::cast_in_tile(const double o[3], const double d[3], const double inverse[3],
                               std::uint32_t tile_x, std::uint32_t tile_y, double t_enter,
                               double t_exit) const noexcept {
  const double res = info_.resolution_m;
  const std::int64_t x0 = std::int64_t{tile_x} * kTileCells, y0 = std::int64_t{tile_y} * kTileCells;
  const std::int64_t x1 = std::min<std::int64_t>(x0 + kTileCells, info_.cells_x) - 1;
  const std::int64_t y1 = std::min<std::int64_t>(y0 + kTileCells, info_.cells_y) - 1;
  const int step_x = d[0] > 0.0 ? 1 : (d[0] < 0.0 ? -1 : 0);
  const int step_y = d[1] > 0.0 ? 1 : (d[1] < 0.0 ? -1 : 0);
  // The entry point lies on the tile's border, so rounding may put it one cell outside.
  std::int64_t cx = std::clamp<std::int64_t>(static_cast<std::int64_t>(std::floor((o[0] + t_enter * d[0]) * inverse_resolution_)), x0, x1);
  std::int64_t cy = std::clamp<std::int64_t>(static_cast<std::int64_t>(std::floor((o[1] + t_enter * d[1]) * inverse_resolution_)), y0, y1);
  double next_x = next_crossing(cx, step_x, 1, res, o[0], inverse[0]);
  double next_y = next_crossing(cy, step_y, 1, res, o[1], inverse[1]);
  double t_in = t_enter, z_in = o[2] + t_in * d[2];
  for (;;) {
    const double t_out = std::min({next_x, next_y, t_exit});
    const std::size_t i = static_cast<std::size_t>(cy) * info_.cells_x + static_cast<std::size_t>(cx);
    const double ground = ground_[i], ceiling = ceiling_[i];
    // Entering through the side of the column or of the ceiling slab.
    if (z_in <= ground || z_in >= ceiling) return t_in;
    // Reaching the column's top or the ceiling's underside inside the cell (z is linear
    // in t, so the exit height tells; the division is paid only for the hit).
    const double z_out = o[2] + t_out * d[2];
    if (z_out <= ground) return (ground - o[2]) * inverse[2];
    if (z_out >= ceiling) return (ceiling - o[2]) * inverse[2];
    if (t_out >= t_exit) return -1.0;
    z_in = z_out;
    if (next_x <= next_y) {
      cx += step_x;
      if (cx < x0 || cx > x1) return -1.0;
      next_x = next_crossing(cx, step_x, 1, res, o[0], inverse[0]);
    } else {
      cy += step_y;
      if (cy < y0 || cy > y1) return -1.0;
      next_y = next_crossing(cy, step_y, 1, res, o[1], inverse[1]);
    }
    t_in = t_out;
  }
}

}  // namespace talus::platform::sim
