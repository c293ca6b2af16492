#pragma once
// A square grid of cells centred on the robot and turned by a fixed angle about its
// centre, so that footprints at that heading are axis-aligned in it. Geometry only.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <algorithm>

#include "nav/summed_area_table.hpp"

namespace talus::nav {

class TurnedGrid {
 public:
  TurnedGrid(std::size_t cells_per_side, double resolution_m, double rotation_rad) noexcept
      : side_(cells_per_side),
        resolution_m_(resolution_m),
        half_extent_m_(0.5 * resolution_m * static_cast<double>(cells_per_side)),
        cos_(std::cos(rotation_rad)),
        sin_(std::sin(rotation_rad)) {}

  // The grid's coordinates (metres from its centre, along its turned axes) of a point of
  // the robot frame.
  void to_grid(double x, double y, double& gx, double& gy) const noexcept {
    gx = cos_ * x + sin_ * y;
    gy = -sin_ * x + cos_ * y;
  }
  // The cell holding grid coordinates (gx, gy), or nothing outside (and for NaN).
  bool cell_of(double gx, double gy, std::size_t& cx, std::size_t& cy) const noexcept {
    const double fx = (gx + half_extent_m_) / resolution_m_, fy = (gy + half_extent_m_) / resolution_m_;
    if (!(fx >= 0 && fy >= 0 && fx < static_cast<double>(side_) && fy < static_cast<double>(side_))) return false;
    cx = static_cast<std::size_t>(fx);
    cy = static_cast<std::size_t>(fy);
    return true;
  }
  // Grid coordinates of a cell's centre.
  double centre(std::size_t c) const noexcept { return (static_cast<double>(c) + 0.5) * resolution_m_ - half_extent_m_; }
  // The cells whose centres lie in a rectangle of grid coordinates, clipped to the grid.
  CellRect rect(double cx, double cy, double half_x, double half_y) const noexcept {
    const auto first = [&](double lo) {
      return std::max<std::int64_t>(0, static_cast<std::int64_t>(std::ceil((lo + half_extent_m_) / resolution_m_ - 0.5)));
    };
    const auto last = [&](double hi) {
      return std::min<std::int64_t>(static_cast<std::int64_t>(side_) - 1,
                                    static_cast<std::int64_t>(std::floor((hi + half_extent_m_) / resolution_m_ - 0.5)));
    };
    return {first(cx - half_x), first(cy - half_y), last(cx + half_x), last(cy + half_y)};
  }

 private:
  std::size_t side_;
  double resolution_m_, half_extent_m_;
  double cos_, sin_;
};

}  // namespace talus::nav
