#pragma once
// Ground segmentation by line fitting in polar segments (Himmelsbach, Hundelshausen and
// Wuensche, "Fast segmentation of 3D point clouds for ground vehicles", IV 2010).
//
// The plane around the sensor is cut into angular segments and each segment into range
// bins. A bin's prototype is its lowest point, seen in the segment's (range, height)
// plane. Along each segment, prototypes are joined into straight lines while the fit stays
// within `max_fit_error_m` and the slope within `max_slope`; a line is ground when it is
// no steeper than that and, if nearly flat, starts near the ground height below the
// sensor. A point is ground when it lies within `step_height_m` of its segment's ground
// line at its range — what the platform can step over is ground to it. Close to the
// sensor, where its beams do not reach the ground, the lowest returns from a wall beside
// it fit a line as flat as ground: there a first line must start no higher than ground
// rising from under the sensor could have reached (blind_radius_m).
//
// Points are in a gravity-aligned frame whose origin is `sensor_height_m` above the ground
// (the sensor frame of a level lidar; for a base frame with its origin on the ground, 0).
// All buffers are sized at construction: labelling a scan allocates nothing.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

namespace talus::nav {

struct GroundSegmentationConfig {
  double sensor_height_m = 1.73;     // frame origin above the ground
  double step_height_m = 0.10;       // points this close above the ground line are ground
  double below_ground_m = 0.15;      // ... and this close below it (noise, reflections)
  std::size_t segments = 180;
  double bin_m = 0.8;
  double max_range_m = 80.0;
  double max_slope = 0.15;           // rise over run of a ground line
  double flat_slope = 0.05;          // below this a line must start near the ground height
  double max_start_height_m = 0.35;  // how near
  // Within this range of the sensor no beam reaches the ground below it (its height over
  // the tangent of the lowest beam's depression; 0: none). A first line starting there is
  // ground only as high as a step plus ground rising at max_slope from under the sensor.
  double blind_radius_m = 0.0;
  double max_fit_error_m = 0.06;     // RMS height residual of a line's prototypes
  double max_jump_m = 0.05;          // a prototype this far off the line ends it
  std::size_t extend_bins = 1;       // a line covers this many empty bins past its ends
  std::size_t max_points = 262'144;  // a scan's points whose cells are kept between passes
};

enum class GroundLabel : std::uint8_t { kGround, kObstacle, kUnknown };

class GroundSegmentation {
 public:
  explicit GroundSegmentation(const GroundSegmentationConfig& config);

  // `labels` must be as long as `points`. P has float members x_m, y_m, z_m. Points
  // beyond max_range_m or in a segment without a ground line there are kUnknown.
  template <class P>
  void label(std::span<const P> points, std::span<GroundLabel> labels) noexcept;

  const GroundSegmentationConfig& config() const noexcept { return config_; }
  // After label(): point i's height above its ground line (i < max_points), NaN for an
  // unknown point.
  float height_above_ground(std::size_t i) const noexcept { return point_height_[i]; }
  // After label(): the ground height at range `range_m` in segment `segment` by its
  // ground line there, NaN where it has none.
  float ground_z(std::size_t segment, float range_m) const noexcept;

 private:
  // Cell of a point, or false beyond range; `range` is its horizontal distance.
  bool cell_of(float x, float y, std::uint32_t& cell, float& range) const noexcept;
  static constexpr std::uint32_t kNoCell = 0xFFFFFFFF;
  void fit_segment(std::size_t segment) noexcept;

  GroundSegmentationConfig config_;
  std::size_t bins_;
  double segments_per_rad_;
  double bins_per_m_;
  std::vector<std::uint32_t> point_cell_;  // per point of the scan (up to max_points)
  std::vector<float> point_range_;
  std::vector<float> point_height_;
  std::vector<float> lowest_z_;   // per cell; +inf when empty
  std::vector<float> lowest_r_;   // range of that lowest point
  // Per cell, the ground line covering it: z = slope * range + offset; NaN slope: none.
  std::vector<float> line_slope_, line_offset_;
};

template <class P>
void GroundSegmentation::label(std::span<const P> points, std::span<GroundLabel> labels) noexcept {
  std::fill(lowest_z_.begin(), lowest_z_.end(), std::numeric_limits<float>::infinity());
  // Each point's cell, computed once; a scan larger than max_points computes the rest twice.
  const auto locate = [&](std::size_t i, std::uint32_t& cell, float& range) {
    if (i < point_cell_.size()) {
      cell = point_cell_[i];
      range = point_range_[i];
      return cell != kNoCell;
    }
    return cell_of(points[i].x_m, points[i].y_m, cell, range);
  };
  for (std::size_t i = 0; i < points.size(); ++i) {
    const P& p = points[i];
    std::uint32_t cell = kNoCell;
    float range = 0;
    const bool inside = cell_of(p.x_m, p.y_m, cell, range);
    if (i < point_cell_.size()) {
      point_cell_[i] = inside ? cell : kNoCell;
      point_range_[i] = range;
    }
    if (inside && p.z_m < lowest_z_[cell]) {
      lowest_z_[cell] = p.z_m;
      lowest_r_[cell] = range;
    }
  }
  for (std::size_t segment = 0; segment < config_.segments; ++segment) fit_segment(segment);
  const auto above = static_cast<float>(config_.step_height_m);
  const auto below = static_cast<float>(config_.below_ground_m);
  for (std::size_t i = 0; i < points.size(); ++i) {
    std::uint32_t cell = kNoCell;
    float range = 0;
    float height = std::numeric_limits<float>::quiet_NaN();
    if (locate(i, cell, range) && !std::isnan(line_slope_[cell])) {
      height = points[i].z_m - (line_slope_[cell] * range + line_offset_[cell]);
      labels[i] = height <= above && height >= -below ? GroundLabel::kGround : GroundLabel::kObstacle;
    } else {
      labels[i] = GroundLabel::kUnknown;
    }
    if (i < point_height_.size()) point_height_[i] = height;
  }
}

}  // namespace talus::nav
