#include "nav/mid_range_layer.hpp"

#include <algorithm>
#include <cmath>

namespace talus::nav {

MidRangeLayer::MidRangeLayer(const MidRangeConfig& config)
    : config_(config),
      settler_(config.settling),
      window_(std::max<std::size_t>(1, config.scans)),
      settled_(config.settling.cells_per_side * config.settling.cells_per_side * kHeadings),
      grid_({config.settling.cells_per_side, config.settling.cells_per_side}, config.settling.resolution_m, Headings{}) {
  for (WindowScan& scan : window_) scan.points.resize(config.max_points_per_scan);
}

void MidRangeLayer::add_scan(std::span<const LabelledPoint> points, const CostmapPose& pose) noexcept {
  WindowScan& scan = window_[next_];
  const std::size_t n = std::min(points.size(), scan.points.size());
  points_left_out_ += points.size() - n;
  const double c = std::cos(pose.yaw_rad), s = std::sin(pose.yaw_rad);
  for (std::size_t i = 0; i < n; ++i) {
    const LabelledPoint& p = points[i];
    scan.points[i] = {static_cast<float>(pose.x_m + c * p.x_m - s * p.y_m),
                      static_cast<float>(pose.y_m + s * p.x_m + c * p.y_m), static_cast<float>(pose.z_m + p.z_m),
                      p.height_m, p.label};
  }
  scan.size = n;
  latest_ = pose;
  next_ = (next_ + 1) % window_.size();
  filled_ = std::min(filled_ + 1, window_.size());
}

void MidRangeLayer::clear() noexcept {
  filled_ = 0;
  grid_.forget();
}

void MidRangeLayer::update() noexcept {
  if (filled_ == 0) return;
  // The settler's grid is centred on the lattice corner nearest the robot, so that its
  // cells are cells of the rolling grid: the window starts side / 2 cells below it.
  const double res = config_.settling.resolution_m;
  const std::size_t side = config_.settling.cells_per_side;
  const std::int64_t corner_x = std::llround(latest_.x_m / res), corner_y = std::llround(latest_.y_m / res);
  const double centre_x = static_cast<double>(corner_x) * res, centre_y = static_cast<double>(corner_y) * res;
  settler_.clear();
  for (std::size_t k = 0; k < filled_; ++k) {
    const WindowScan& scan = window_[k];
    for (std::size_t i = 0; i < scan.size; ++i) {
      const LabelledPoint& p = scan.points[i];
      const double x = p.x_m - centre_x, y = p.y_m - centre_y;
      if (p.label == GroundLabel::kGround) settler_.add_ground(x, y, p.z_m - latest_.z_m);
      else if (p.label == GroundLabel::kObstacle) settler_.add_obstacle(x, y, p.height_m);
    }
  }
  settler_.build();
  settler_.settle_all(settled_);

  const auto half = static_cast<std::int64_t>(side / 2);
  grid_.move_to({corner_x - half, corner_y - half});
  for (std::size_t cy = 0; cy < side; ++cy) {
    for (std::size_t cx = 0; cx < side; ++cx) {
      const std::span<const CellCost> seen(&settled_[(cy * side + cx) * kHeadings], kHeadings);
      Headings& cell = grid_.at({corner_x - half + static_cast<std::int64_t>(cx),
                                 corner_y - half + static_cast<std::int64_t>(cy)});
      for (std::size_t h = 0; h < kHeadings; ++h) {
        if (seen[h].cost != kCostUnknown) cell[h] = seen[h];
      }
    }
  }
  ++updates_;
}

CellCost MidRangeLayer::worst(double x_m, double y_m) const noexcept {
  const Headings& cell = grid_.get({grid_.lattice(x_m), grid_.lattice(y_m)});
  return worst_of(cell);
}

}  // namespace talus::nav
