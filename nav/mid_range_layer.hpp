#pragma once
// The mid-range, mid-resolution layer (DESIGN.md §3): the last N scans, registered into
// the odometry frame through the poses they were taken at, settled together with a
// coarser model — 0.3 m cells and a clearance raised to the noise floor, so rocks under
// it (30 cm) are left to the short-range layer — out to about 50 m. The result is kept in
// a grid of the odometry frame that rolls with the robot: each update overwrites the
// cells the window saw and leaves the rest as they were last seen, so the planner keeps
// what the robot has driven past.
//
// The grid is aligned with the odometry frame, and so are its 8 headings (heading 0 along
// +x). Sized at construction; adding a scan and updating allocate nothing.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "nav/cell_cost.hpp"
#include "nav/labelled_point.hpp"
#include "nav/rolling_grid.hpp"
#include "nav/settling.hpp"
#include "nav/short_range_layer.hpp"

namespace talus::nav {

struct MidRangeConfig {
  SettlingConfig settling;           // the coarse model; cells_per_side spans the range
  std::size_t scans = 10;            // the window
  std::size_t max_points_per_scan = 262'144;
};

class MidRangeLayer {
 public:
  using Headings = std::array<CellCost, kHeadings>;
  using Grid = RollingGrid<Headings, 2>;

  explicit MidRangeLayer(const MidRangeConfig& config);

  // One scan's labelled points in the gravity-aligned robot frame at `pose`; points past
  // max_points_per_scan are left out and counted. The oldest scan leaves the window.
  void add_scan(std::span<const LabelledPoint> points, const CostmapPose& pose) noexcept;
  // Settles the window about the latest scan's pose into the grid.
  void update() noexcept;

  const Grid& grid() const noexcept { return grid_; }
  // Forgets the window's scans and the grid (a recovery rebuilds from fresh scans).
  void clear() noexcept;
  // The cell's worst heading (see Costmap::worst), UNKNOWN outside the grid.
  CellCost worst(double x_m, double y_m) const noexcept;
  const CostmapPose& pose() const noexcept { return latest_; }
  std::size_t scans_in_window() const noexcept { return filled_; }
  std::uint64_t updates() const noexcept { return updates_; }
  std::uint64_t points_left_out() const noexcept { return points_left_out_; }

 private:
  struct WindowScan {
    std::vector<LabelledPoint> points;  // in the odometry frame
    std::size_t size = 0;
  };

  MidRangeConfig config_;
  Settler settler_;
  std::vector<WindowScan> window_;
  std::vector<CellCost> settled_;  // the settler's output, before it goes into the grid
  Grid grid_;
  CostmapPose latest_;
  std::size_t next_ = 0, filled_ = 0;
  std::uint64_t updates_ = 0, points_left_out_ = 0;
};

}  // namespace talus::nav
