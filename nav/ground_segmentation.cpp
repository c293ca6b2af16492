#include "nav/ground_segmentation.hpp"

#include <numbers>

namespace talus::nav {
namespace {

// Least-squares line z = slope * r + offset over points added one at a time.
struct LineFit {
  double n = 0, r = 0, z = 0, rr = 0, rz = 0, zz = 0;

  void add(double pr, double pz) noexcept {
    n += 1;
    r += pr;
    z += pz;
    rr += pr * pr;
    rz += pr * pz;
    zz += pz * pz;
  }
  // False for fewer than two distinct ranges.
  bool solve(double& slope, double& offset, double& rms) const noexcept {
    const double det = n * rr - r * r;
    if (n < 2 || det <= 1e-12) return false;
    slope = (n * rz - r * z) / det;
    offset = (z - slope * r) / n;
    const double sse = zz - 2 * slope * rz - 2 * offset * z + slope * slope * rr + 2 * slope * offset * r +
                       n * offset * offset;
    rms = std::sqrt(std::max(0.0, sse) / n);
    return true;
  }
};

// atan2 to within 2e-6 rad (a segment is a hundredth of a radian or more), without the
// library call: an odd minimax polynomial on [0, 1] and the octant symmetries.
double fast_atan2(double y, double x) noexcept {
  const double ax = std::abs(x), ay = std::abs(y);
  const double lo = std::min(ax, ay), hi = std::max(ax, ay);
  if (hi == 0.0) return 0.0;
  const double t = lo / hi, t2 = t * t;
  double a = t * (0.99997726 + t2 * (-0.33262347 + t2 * (0.19354346 + t2 * (-0.11643287 + t2 * (0.05265332 - t2 * 0.01172120)))));
  if (ay > ax) a = std::numbers::pi / 2 - a;
  if (x < 0) a = std::numbers::pi - a;
  return y < 0 ? -a : a;
}

}  // namespace

GroundSegmentation::GroundSegmentation(const GroundSegmentationConfig& config)
    : config_(config),
      bins_(static_cast<std::size_t>(std::ceil(config.max_range_m / config.bin_m))),
      segments_per_rad_(static_cast<double>(config.segments) / (2 * std::numbers::pi)),
      bins_per_m_(1.0 / config.bin_m),
      point_cell_(config.max_points),
      point_range_(config.max_points),
      point_height_(config.max_points),
      lowest_z_(config.segments * bins_),
      lowest_r_(config.segments * bins_),
      line_slope_(config.segments * bins_),
      line_offset_(config.segments * bins_) {}

bool GroundSegmentation::cell_of(float x, float y, std::uint32_t& cell, float& range) const noexcept {
  range = std::sqrt(x * x + y * y);
  if (!(range < config_.max_range_m)) return false;  // also NaN
  const double angle = fast_atan2(static_cast<double>(y), static_cast<double>(x)) + std::numbers::pi;
  const auto segment = std::min(static_cast<std::size_t>(angle * segments_per_rad_), config_.segments - 1);
  const auto bin = std::min(static_cast<std::size_t>(range * bins_per_m_), bins_ - 1);
  cell = static_cast<std::uint32_t>(segment * bins_ + bin);
  return true;
}

float GroundSegmentation::ground_z(std::size_t segment, float range_m) const noexcept {
  const auto bin = static_cast<std::size_t>(range_m * bins_per_m_);
  if (segment >= config_.segments || bin >= bins_) return std::numeric_limits<float>::quiet_NaN();
  const std::size_t cell = segment * bins_ + bin;
  return line_slope_[cell] * range_m + line_offset_[cell];
}

void GroundSegmentation::fit_segment(std::size_t segment) noexcept {
  const std::size_t first = segment * bins_;
  std::fill_n(line_slope_.begin() + static_cast<std::ptrdiff_t>(first), bins_, std::numeric_limits<float>::quiet_NaN());
  const double ground_below_sensor = -config_.sensor_height_m;
  // The segment's last ground line, which the next must continue.
  bool have_ground = false;
  double ground_slope = 0, ground_offset = 0, ground_end_m = 0;
  // Marks a fitted line's bins, widened by extend_bins, as ground there if it is ground.
  const auto commit = [&](const LineFit& fit, std::size_t from_bin, std::size_t to_bin) {
    double slope = 0, offset = 0, rms = 0;
    if (!fit.solve(slope, offset, rms)) return;
    if (std::abs(slope) > config_.max_slope) return;
    const double start_m = (static_cast<double>(from_bin) + 0.5) * config_.bin_m;
    const double start_z = slope * start_m + offset;
    if (have_ground) {
      // Ground goes on from ground: a line must start near where the segment's last
      // ground line reaches — the floor beyond the foot of a ramp the robot is on, far
      // below the sensor's own ground, is; the top of a box or a car beside it is not.
      // Lower is allowed by as much more as the steepest ground falls over the stretch
      // between the two lines: past a crest or into a trench the ground falls out of the
      // beams' sight and is seen again lower down.
      const double rise = start_z - (ground_slope * start_m + ground_offset);
      const double unseen_m = std::max(0.0, start_m - ground_end_m);
      if (rise > config_.max_start_height_m || rise < -(config_.max_start_height_m + config_.max_slope * unseen_m)) {
        return;
      }
    } else {
      // The first must start no higher above the ground below the sensor than a step if
      // it is flat (the top of a box is not ground; a floor below the foot of the ramp the
      // robot stands on is), and no higher or lower than the steepest ground could have
      // taken it from there: a sloping tunnel roof seen between two rings is not ground.
      if (std::abs(slope) < config_.flat_slope && offset - ground_below_sensor > config_.max_start_height_m) return;
      if (std::abs(start_z - ground_below_sensor) > config_.max_start_height_m + config_.max_slope * start_m) return;
      // Inside the blind radius the lowest beam passes above the ground: a line starting
      // there is on ground only as high as ground rising from under the sensor could have
      // reached (the foot of a ramp), not on the bottom of a wall beside the robot.
      if (static_cast<double>(from_bin) * config_.bin_m < config_.blind_radius_m &&
          start_z - ground_below_sensor > config_.step_height_m + config_.max_slope * start_m) {
        return;
      }
    }
    have_ground = true;
    ground_slope = slope;
    ground_offset = offset;
    ground_end_m = (static_cast<double>(to_bin) + 0.5) * config_.bin_m;
    const std::size_t lo = from_bin > config_.extend_bins ? from_bin - config_.extend_bins : 0;
    const std::size_t hi = std::min(bins_ - 1, to_bin + config_.extend_bins);
    for (std::size_t bin = lo; bin <= hi; ++bin) {
      // A line's widening never takes bins another line already covers.
      const bool own = bin >= from_bin && bin <= to_bin;
      if (!own && !std::isnan(line_slope_[first + bin])) continue;
      line_slope_[first + bin] = static_cast<float>(slope);
      line_offset_[first + bin] = static_cast<float>(offset);
    }
  };

  LineFit fit;
  std::size_t from_bin = 0, last_bin = 0;
  double last_r = 0, last_z = 0;
  for (std::size_t bin = 0; bin < bins_; ++bin) {
    const float z = lowest_z_[first + bin];
    if (std::isinf(z)) continue;
    const double r = lowest_r_[first + bin];
    if (fit.n >= 2) {
      double line_slope = 0, line_offset = 0, line_rms = 0;
      const bool on_line = fit.solve(line_slope, line_offset, line_rms) &&
                           std::abs(z - (line_slope * r + line_offset)) <= config_.max_jump_m;
      LineFit extended = fit;
      extended.add(r, z);
      double slope = 0, offset = 0, rms = 0;
      if (on_line && extended.solve(slope, offset, rms) && std::abs(slope) <= config_.max_slope &&
          rms <= config_.max_fit_error_m) {
        fit = extended;
        last_bin = bin;
        last_r = r;
        last_z = z;
        continue;
      }
      commit(fit, from_bin, last_bin);
      // The next line starts where this one ended.
      fit = {};
      fit.add(last_r, last_z);
      from_bin = last_bin;
    } else if (fit.n == 0) {
      from_bin = bin;
    }
    fit.add(r, z);
    last_bin = bin;
    last_r = r;
    last_z = z;
  }
  commit(fit, from_bin, last_bin);
}

}  // namespace talus::nav
