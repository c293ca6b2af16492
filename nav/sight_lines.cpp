#include "nav/sight_lines.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace talus::nav {

namespace {

constexpr float kNothing = -1e9f;  // a horizon with no return: nothing stands above any line

// Roll, then pitch, then yaw, each about the fixed axes (drivers::RigidTransform's order).
Eigen::Matrix3d rotation(double roll_rad, double pitch_rad, double yaw_rad) {
  return (Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch_rad, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll_rad, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

}  // namespace

SightLines::SightLines(const SightConfig& config) : config_(config) {
  const std::size_t side = config.cells_per_side;
  const double half = 0.5 * config.resolution_m * static_cast<double>(side);
  for (const MountedLidar& mount : config.lidars) {
    Lidar lidar;
    lidar.mount = mount;
    // Far enough for the grid's corners from the lidar, wherever the base tilts it.
    const double reach_m = half * std::numbers::sqrt2 + std::hypot(mount.x_m, mount.y_m) + mount.z_m;
    bins_ = std::max(bins_, static_cast<std::size_t>(std::ceil(reach_m / config.bin_m)) + 1);
    lidars_.push_back(std::move(lidar));
  }
  for (Lidar& lidar : lidars_) {
    for (auto* edges : {&lidar.lowest_level, &lidar.highest_level, &lidar.lowest, &lidar.highest}) {
      edges->assign(config.sectors, 0.0f);
    }
    beam_edges(lidar.mount, 0, 0, lidar.lowest_level, lidar.highest_level);
    lidar.horizon.assign(config.sectors * bins_, kNothing);
    lidar.ground_z.assign(config.sectors * bins_, kNothing);
    lidar.cell_sector.resize(side * side);
    lidar.cell_range_m.resize(side * side);
    for (std::size_t cell = 0; cell < side * side; ++cell) {
      const double x = (static_cast<double>(cell % side) + 0.5) * config.resolution_m - half - lidar.mount.x_m;
      const double y = (static_cast<double>(cell / side) + 0.5) * config.resolution_m - half - lidar.mount.y_m;
      lidar.cell_sector[cell] = static_cast<std::uint16_t>(sector_of(x, y));
      lidar.cell_range_m[cell] = static_cast<float>(std::hypot(x, y));
    }
  }
}

// A pseudo-angle (the "diamond angle": monotonic in the angle, no trigonometry), cut into
// sectors: a little narrower along the axes than across the diagonals.
std::size_t SightLines::sector_of(double dx, double dy) const noexcept {
  const double ax = std::abs(dx), ay = std::abs(dy);
  if (ax + ay <= 0) return 0;
  double p = dy >= 0 ? (dx >= 0 ? dy / (ax + ay) : 1 + ax / (ax + ay)) : (dx < 0 ? 2 + ay / (ax + ay) : 3 + ax / (ax + ay));
  p = std::clamp(p * 0.25, 0.0, 1.0);
  return std::min(config_.sectors - 1, static_cast<std::size_t>(p * static_cast<double>(config_.sectors)));
}

void SightLines::beam_edges(const MountedLidar& m, double roll_rad, double pitch_rad, std::vector<float>& lowest,
                            std::vector<float>& highest) const noexcept {
  const Eigen::Matrix3d r = rotation(roll_rad, pitch_rad, 0) * rotation(m.roll_rad, m.pitch_rad, m.yaw_rad);
  std::fill(lowest.begin(), lowest.end(), 1e9f);
  std::fill(highest.begin(), highest.end(), -1e9f);
  // Four samples a sector round the lidar's own axis: a tilt spreads them unevenly.
  const std::size_t samples = 4 * config_.sectors;
  for (std::size_t i = 0; i < samples; ++i) {
    const double phi = 2 * std::numbers::pi * static_cast<double>(i) / static_cast<double>(samples);
    for (const double elevation : {m.lowest_rad, m.highest_rad}) {
      const Eigen::Vector3d d =
          r * Eigen::Vector3d(std::cos(elevation) * std::cos(phi), std::cos(elevation) * std::sin(phi), std::sin(elevation));
      const double across = std::hypot(d.x(), d.y());
      if (across < 1e-6) continue;  // straight up or down: no azimuth
      const std::size_t s = sector_of(d.x(), d.y());
      const auto t = static_cast<float>(d.z() / across);
      lowest[s] = std::min(lowest[s], t);
      highest[s] = std::max(highest[s], t);
    }
  }
  // A sector no sample fell in takes its neighbour's edges.
  for (std::size_t pass = 0; pass < 2; ++pass) {
    for (std::size_t s = 0; s < config_.sectors; ++s) {
      const std::size_t before = (s + config_.sectors - 1) % config_.sectors;
      if (lowest[s] > highest[s] && lowest[before] <= highest[before]) {
        lowest[s] = lowest[before];
        highest[s] = highest[before];
      }
    }
  }
}

void SightLines::look(std::span<const LabelledPoint> points, double roll_rad, double pitch_rad) noexcept {
  const Eigen::Matrix3d level = rotation(roll_rad, pitch_rad, 0);
  for (Lidar& lidar : lidars_) {
    beam_edges(lidar.mount, roll_rad, pitch_rad, lidar.lowest, lidar.highest);
    const Eigen::Vector3d at = level * Eigen::Vector3d(lidar.mount.x_m, lidar.mount.y_m, lidar.mount.z_m);
    lidar.x_m = at.x();
    lidar.y_m = at.y();
    lidar.z_m = at.z();
    std::fill(lidar.horizon.begin(), lidar.horizon.end(), kNothing);
    std::fill(lidar.ground_z.begin(), lidar.ground_z.end(), kNothing);
    for (const LabelledPoint& p : points) {
      const double dx = p.x_m - lidar.x_m, dy = p.y_m - lidar.y_m;
      const double range_m = std::sqrt(dx * dx + dy * dy);
      const double bin = range_m / config_.bin_m;
      if (!(range_m > 1e-3 && bin < static_cast<double>(bins_))) continue;
      const std::size_t at_bin = sector_of(dx, dy) * bins_ + static_cast<std::size_t>(bin);
      lidar.horizon[at_bin] = std::max(lidar.horizon[at_bin], static_cast<float>((p.z_m - lidar.z_m) / range_m));
      if (p.label == GroundLabel::kGround) lidar.ground_z[at_bin] = std::max(lidar.ground_z[at_bin], p.z_m);
    }
    // Each bin's entries become what lies nearer: the highest return, and the ground the
    // farthest one of the bins before it with ground found (none: the robot's own).
    for (std::size_t s = 0; s < config_.sectors; ++s) {
      float* row = &lidar.horizon[s * bins_];
      float* ground = &lidar.ground_z[s * bins_];
      float nearer = kNothing, last_ground = 0;
      for (std::size_t b = 0; b < bins_; ++b) {
        const float here = row[b], ground_here = ground[b];
        row[b] = nearer;
        ground[b] = last_ground;
        nearer = std::max(nearer, here);
        if (ground_here != kNothing) last_ground = ground_here;
      }
    }
  }
}

Sight SightLines::at(std::size_t cell) const noexcept {
  const auto tolerance = static_cast<float>(config_.tolerance_rad);
  const auto grazing = static_cast<float>(std::tan(config_.grazing_rad));
  bool below = false;
  for (const Lidar& lidar : lidars_) {
    const float range_m = lidar.cell_range_m[cell];
    const auto bin = static_cast<std::size_t>(range_m / static_cast<float>(config_.bin_m));
    if (range_m < 1e-3f || bin >= bins_) continue;
    const std::size_t s = lidar.cell_sector[cell];
    // To level ground at the cell: as high as the last ground seen nearer (past a crest,
    // its top; the ramp up to it stands above the robot's own ground, and would hide it).
    const auto line = (lidar.ground_z[s * bins_ + bin] - static_cast<float>(lidar.z_m)) / range_m;
    // Behind something nearer, in its sector or either neighbour (a scan's returns are
    // as far apart in azimuth as a sector is wide).
    const std::size_t before = (s + config_.sectors - 1) % config_.sectors, after = (s + 1) % config_.sectors;
    const float nearer = std::max({lidar.horizon[s * bins_ + bin], lidar.horizon[before * bins_ + bin],
                                   lidar.horizon[after * bins_ + bin]});
    // Level ground at or above the lidar shows it no surface (a landing seen from below).
    if (nearer > line + tolerance || line > -tolerance) continue;
    if (line >= lidar.lowest[s] + tolerance && line <= std::min(lidar.highest[s] - tolerance, -grazing)) return Sight::kInView;
    below = below || (line < lidar.lowest[s] - tolerance && line >= lidar.lowest_level[s] && line <= lidar.highest_level[s]);
  }
  return below ? Sight::kBelowBeams : Sight::kNeither;
}

}  // namespace talus::nav
