#pragma once
// The short-range, high-resolution layer (DESIGN.md §3): from the latest scan only, in
// the robot frame — ground segmentation, then settling at every cell and heading — kept
// in a ring of the last few instantaneous costmaps, each with the pose it was taken at.
// It is the layer that closes the loop, so it leans on nothing older than the ring (about
// a second) and on odometry only across that second.
//
// A single scan of a sparse lidar sees the ground in rings, with gaps between them wider
// than a footprint, and nothing within a couple of metres; fused() fills each cell from
// the newest costmap of the ring that saw it, found through the odometry between them.
//
// Points come in the gravity-aligned robot frame: x forward, z up, origin on the ground
// below the base (the base frame levelled by the odometry's roll and pitch). A cell unseen
// at every heading carries why, where the lidars' sight lines tell (sight_lines.hpp). Sized
// at construction: an update allocates nothing.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "nav/cell_cost.hpp"
#include "nav/ground_segmentation.hpp"
#include "nav/labelled_point.hpp"
#include "nav/settling.hpp"
#include "nav/sight_lines.hpp"

namespace talus::nav {

struct ShortRangeConfig {
  GroundSegmentationConfig segmentation;  // its sensor_height_m is the lidar above the ground
  SettlingConfig settling;
  double sensor_x_m = 0, sensor_y_m = 0;  // the lidar in the robot frame: centre of the segments
  std::size_t ring = 10;                  // instantaneous costmaps kept (a second at 10 Hz)
  std::vector<MountedLidar> lidars;       // to tell why a cell went unseen; none: nothing said
};

struct CostmapPose {
  double x_m = 0, y_m = 0, yaw_rad = 0;  // the robot in the odometry frame when it was taken
  std::int64_t stamp_ns = 0;
  double z_m = 0;  // the robot frame's origin, for the layers that register scans in 3D
  double roll_rad = 0, pitch_rad = 0;  // the base's attitude, which the robot frame is levelled by
};

// One instantaneous costmap: cells_per_side^2 cells at every heading, centred on the robot.
struct Costmap {
  CostmapPose pose;
  std::uint64_t sequence = 0;
  std::vector<CellCost> cells;  // [cell * kHeadings + heading], row by row from -x, -y
  std::uint32_t lethal = 0, unknown = 0, traversable = 0;  // cells by their worst heading

  // The cell's worst heading: what a planner without a heading must assume.
  CellCost worst(std::size_t cell) const noexcept;
};

class ShortRangeLayer {
 public:
  explicit ShortRangeLayer(const ShortRangeConfig& config);

  // A scan's points (P: float x_m, y_m, z_m) taken at `pose`. Points beyond the
  // segmentation's max_points are left out and counted.
  template <class P>
  void update(std::span<const P> points, const CostmapPose& pose) noexcept;

  std::size_t size() const noexcept { return filled_; }
  // Forgets every costmap (a recovery rebuilds from fresh scans); size() is 0 until the next.
  void clear() noexcept { filled_ = 0; }
  // The ring fused at the latest costmap's pose (its sequence and pose): every cell at
  // every heading from the newest costmap that saw it.
  const Costmap& fused() const noexcept { return fused_; }
  // age 0: the latest.
  const Costmap& at(std::size_t age) const noexcept { return ring_[(next_ + ring_.size() - 1 - age) % ring_.size()]; }
  std::uint64_t points_left_out() const noexcept { return points_left_out_; }
  // The latest scan as the segmentation labelled it, in the robot frame.
  std::span<const LabelledPoint> labelled() const noexcept { return {labelled_.data(), labelled_count_}; }
  const ShortRangeConfig& config() const noexcept { return config_; }
  std::size_t cells_per_side() const noexcept { return config_.settling.cells_per_side; }

 private:
  struct Shifted {
    float x_m, y_m, z_m;
  };
  void settle_into_ring(const CostmapPose& pose) noexcept;
  // Marks each cell unseen at every heading with why, as the sight lines tell.
  void tell_why_unseen(Costmap& costmap) const noexcept;
  void fuse() noexcept;

  ShortRangeConfig config_;
  GroundSegmentation segmentation_;
  Settler settler_;
  SightLines sight_;
  std::vector<Shifted> shifted_;  // the scan about the lidar, for the segments
  std::vector<GroundLabel> labels_;
  std::vector<LabelledPoint> labelled_;
  std::size_t labelled_count_ = 0;
  std::vector<Costmap> ring_;
  Costmap fused_;
  std::size_t next_ = 0, filled_ = 0;
  std::uint64_t sequence_ = 0, points_left_out_ = 0;
};

template <class P>
void ShortRangeLayer::update(std::span<const P> points, const CostmapPose& pose) noexcept {
  const std::size_t n = std::min(points.size(), shifted_.size());
  points_left_out_ += points.size() - n;
  const auto sx = static_cast<float>(config_.sensor_x_m), sy = static_cast<float>(config_.sensor_y_m);
  const auto below_sensor = static_cast<float>(config_.segmentation.sensor_height_m);
  for (std::size_t i = 0; i < n; ++i) shifted_[i] = {points[i].x_m - sx, points[i].y_m - sy, points[i].z_m - below_sensor};
  const std::span<const Shifted> scan(shifted_.data(), n);
  segmentation_.label(scan, std::span<GroundLabel>(labels_.data(), n));
  settler_.clear();
  for (std::size_t i = 0; i < n; ++i) {
    const double x = points[i].x_m, y = points[i].y_m;
    const auto height = static_cast<float>(segmentation_.height_above_ground(i));
    if (labels_[i] == GroundLabel::kGround) {
      settler_.add_ground(x, y, points[i].z_m);
    } else if (labels_[i] == GroundLabel::kObstacle) {
      settler_.add_obstacle(x, y, height);
    }
    labelled_[i] = {points[i].x_m, points[i].y_m, points[i].z_m, height, labels_[i]};
  }
  labelled_count_ = n;
  sight_.look(labelled(), pose.roll_rad, pose.pitch_rad);
  settler_.build();
  settle_into_ring(pose);
}

}  // namespace talus::nav
