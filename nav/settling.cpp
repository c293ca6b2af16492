#include "nav/settling.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

namespace talus::nav {
namespace {
constexpr float kInf = std::numeric_limits<float>::infinity();
}  // namespace

Settler::Tables::Tables(const SettlingConfig& config, double rotation_rad)
    : geometry(config.cells_per_side, config.resolution_m, rotation_rad),
      ground(config.cells_per_side),
      upper(config.stair_mode ? config.cells_per_side : 0),
      lower(config.stair_mode ? config.cells_per_side : 0),
      ground_count(config.cells_per_side),
      body(config.cells_per_side),
      below(config.cells_per_side),
      highest(config.stair_mode ? config.cells_per_side * config.cells_per_side : 0),
      lowest(config.stair_mode ? config.cells_per_side * config.cells_per_side : 0) {}

Settler::Settler(const SettlingConfig& config)
    : config_(config),
      grids_{Tables(config, 0.0), Tables(config, std::numbers::pi / 4)},
      surround_cells_(std::llround(config.surround_m / config.resolution_m)) {
  clear();
}

void Settler::clear() noexcept {
  for (Tables& t : grids_) {
    t.ground.clear();
    t.upper.clear();
    t.lower.clear();
    t.ground_count.clear();
    t.body.clear();
    t.below.clear();
    std::fill(t.highest.begin(), t.highest.end(), -kInf);
    std::fill(t.lowest.begin(), t.lowest.end(), kInf);
  }
}

void Settler::add_ground(double x, double y, double z) noexcept {
  for (Tables& t : grids_) {
    double gx = 0, gy = 0;
    std::size_t cx = 0, cy = 0;
    t.geometry.to_grid(x, y, gx, gy);
    if (!t.geometry.cell_of(gx, gy, cx, cy)) continue;
    t.ground.cell(cx, cy).add(gx, gy, z);
    ++t.ground_count.cell(cx, cy);
    if (config_.stair_mode) {
      const std::size_t i = cy * config_.cells_per_side + cx;
      t.highest[i] = std::max(t.highest[i], static_cast<float>(z));
      t.lowest[i] = std::min(t.lowest[i], static_cast<float>(z));
    }
  }
}

void Settler::add_obstacle(double x, double y, double height_m) noexcept {
  const bool in_body = height_m > config_.clearance_m && height_m <= config_.clearance_m + config_.body_height_m;
  const bool below = height_m < -config_.max_step_m;
  if (!in_body && !below) return;
  for (Tables& t : grids_) {
    double gx = 0, gy = 0;
    std::size_t cx = 0, cy = 0;
    t.geometry.to_grid(x, y, gx, gy);
    if (!t.geometry.cell_of(gx, gy, cx, cy)) continue;
    ++(in_body ? t.body : t.below).cell(cx, cy);
  }
}

void Settler::build() noexcept {
  for (Tables& t : grids_) {
    if (config_.stair_mode) {
      // One point per cell for each envelope, at the cell's centre.
      for (std::size_t cy = 0; cy < config_.cells_per_side; ++cy) {
        for (std::size_t cx = 0; cx < config_.cells_per_side; ++cx) {
          const std::size_t i = cy * config_.cells_per_side + cx;
          if (t.highest[i] == -kInf) continue;
          t.upper.cell(cx, cy).add(t.geometry.centre(cx), t.geometry.centre(cy), t.highest[i]);
          t.lower.cell(cx, cy).add(t.geometry.centre(cx), t.geometry.centre(cy), t.lowest[i]);
        }
      }
      t.upper.build();
      t.lower.build();
    }
    t.ground.build();
    t.ground_count.build();
    t.body.build();
    t.below.build();
  }
}

CellRect Settler::footprint_cells(const Tables& t, double gx, double gy, bool along_x) const noexcept {
  const double half_x = 0.5 * (along_x ? config_.length_m : config_.width_m);
  const double half_y = 0.5 * (along_x ? config_.width_m : config_.length_m);
  return t.geometry.rect(gx, gy, half_x, half_y);
}

SettledPose Settler::settle_cells(const Tables& t, const CellRect& footprint, double gx, double gy) const noexcept {
  SettledPose pose;
  const auto last = static_cast<std::int64_t>(config_.cells_per_side) - 1;
  const CellRect around{std::max<std::int64_t>(0, footprint.x0 - surround_cells_),
                        std::max<std::int64_t>(0, footprint.y0 - surround_cells_),
                        std::min(last, footprint.x1 + surround_cells_), std::min(last, footprint.y1 + surround_cells_)};
  const std::uint32_t under = t.ground_count.sum(footprint);
  pose.ground_points = under;
  pose.body_points = t.body.sum(footprint);
  pose.below_points = t.below.sum(footprint);
  pose.surround_points = t.ground_count.sum(around) - under;
  if (under == 0) {
    pose.cost = judge(pose);
    return pose;
  }
  // The parts: the footprint's length cut into support_parts, its width halved.
  const bool long_x = footprint.x1 - footprint.x0 >= footprint.y1 - footprint.y0;
  const std::int64_t l0 = long_x ? footprint.x0 : footprint.y0, l1 = long_x ? footprint.x1 : footprint.y1;
  const std::int64_t w0 = long_x ? footprint.y0 : footprint.x0, w1 = long_x ? footprint.y1 : footprint.x1;
  const std::int64_t w_mid = (w0 + w1) / 2, length = l1 - l0 + 1;
  const auto parts = static_cast<std::int64_t>(config_.support_parts);
  pose.weakest_support = std::numeric_limits<std::uint32_t>::max();
  for (std::int64_t k = 0, from = l0; k < parts; ++k) {
    const std::int64_t to = l0 + (length * (k + 1) - 1) / parts;
    for (const auto& [a, b] : {std::pair{w0, w_mid}, std::pair{w_mid + 1, w1}}) {
      const CellRect part = long_x ? CellRect{from, a, to, b} : CellRect{a, from, b, to};
      pose.weakest_support = std::min(pose.weakest_support, t.ground_count.sum(part));
    }
    from = to + 1;
  }
  pose.plane = fit_plane(t.ground.sum(footprint), gx, gy);
  pose.tilt_rad = pose.plane.tilt_rad();
  if (config_.stair_mode) {
    const PlaneFit upper = fit_plane(t.upper.sum(footprint), gx, gy);
    const PlaneFit lower = fit_plane(t.lower.sum(footprint), gx, gy);
    pose.tilt_rad = std::max(upper.valid ? upper.tilt_rad() : 0.0, lower.valid ? lower.tilt_rad() : 0.0);
  }
  pose.cost = judge(pose);
  return pose;
}

CellCost Settler::judge(SettledPose& pose) const noexcept {
  std::uint8_t lethal = kReasonNone;
  if (pose.body_points > config_.max_body_points) lethal |= kReasonStep;
  if (pose.below_points > config_.max_body_points) lethal |= kReasonNegative;
  const double rough_limit_m = config_.stair_mode ? 0.5 * config_.max_step_m : config_.max_roughness_m;
  const bool supported = pose.plane.valid && pose.weakest_support >= config_.min_support_points;
  if (supported) {
    if (pose.tilt_rad > config_.max_tilt_rad) lethal |= kReasonSlope;
    if (pose.plane.rms_m > rough_limit_m) lethal |= kReasonRoughness;
  }
  if (lethal != kReasonNone) return {kCostLethal, lethal};
  if (!supported) {
    const bool seen_near = pose.ground_points > 0 || pose.surround_points >= config_.min_support_points;
    return {kCostUnknown, seen_near ? kReasonNegative : kReasonUnknown};
  }
  std::uint8_t reasons = kReasonNone;
  const double tilt = pose.tilt_rad / config_.max_tilt_rad, rough = pose.plane.rms_m / rough_limit_m;
  if (rough > 0.5) reasons |= kReasonRoughness;
  return {static_cast<std::uint8_t>(std::lround(kCostMaxTraversable * std::clamp(std::max(tilt, rough), 0.0, 1.0))),
          reasons};
}

SettledPose Settler::settle(double x, double y, std::size_t heading) const noexcept {
  const Tables& t = grids_[heading % 2];
  double gx = 0, gy = 0;
  t.geometry.to_grid(x, y, gx, gy);
  return settle_cells(t, footprint_cells(t, gx, gy, (heading / 2) % 2 == 0), gx, gy);
}

void Settler::settle_all(std::span<CellCost> out) const noexcept {
  const Tables& aligned = grids_[0];
  const std::size_t side = config_.cells_per_side;
  const double radius_m = 0.5 * config_.resolution_m * static_cast<double>(side);
  // In the aligned grid a footprint is the same block of cells around every centre.
  const CellRect along = footprint_cells(aligned, aligned.geometry.centre(side / 2), aligned.geometry.centre(side / 2), true);
  const CellRect across = footprint_cells(aligned, aligned.geometry.centre(side / 2), aligned.geometry.centre(side / 2), false);
  const auto mid = static_cast<std::int64_t>(side / 2);
  const auto last = static_cast<std::int64_t>(side) - 1;
  const auto shifted = [&](const CellRect& r, std::int64_t cx, std::int64_t cy) {
    return CellRect{std::max<std::int64_t>(0, r.x0 + cx - mid), std::max<std::int64_t>(0, r.y0 + cy - mid),
                    std::min(last, r.x1 + cx - mid), std::min(last, r.y1 + cy - mid)};
  };
  // A square holding every footprint of a cell with its surround, in either grid (two
  // cells spare for their rounding). With no point in it the cell is unknown at every
  // heading, exactly as settling would find: most of a sparse scan's grid is such cells.
  const auto reach = static_cast<std::int64_t>(
      std::ceil((std::hypot(0.5 * config_.length_m, 0.5 * config_.width_m) + config_.surround_m) / config_.resolution_m)) + 2;
  const auto empty = [&](std::int64_t cx, std::int64_t cy) {
    const CellRect square{std::max<std::int64_t>(0, cx - reach), std::max<std::int64_t>(0, cy - reach),
                          std::min(last, cx + reach), std::min(last, cy + reach)};
    return aligned.ground_count.sum(square) == 0 && aligned.body.sum(square) == 0 && aligned.below.sum(square) == 0;
  };
  for (std::size_t cy = 0; cy < side; ++cy) {
    for (std::size_t cx = 0; cx < side; ++cx) {
      CellCost* cell = &out[(cy * side + cx) * kHeadings];
      const double x = aligned.geometry.centre(cx), y = aligned.geometry.centre(cy);
      if (x * x + y * y > radius_m * radius_m) {
        std::fill_n(cell, kHeadings, CellCost{});
        continue;
      }
      const auto icx = static_cast<std::int64_t>(cx), icy = static_cast<std::int64_t>(cy);
      if (empty(icx, icy)) {
        std::fill_n(cell, kHeadings, CellCost{kCostUnknown, kReasonUnknown});
        continue;
      }
      cell[0] = cell[4] = settle_cells(aligned, shifted(along, icx, icy), x, y).cost;
      cell[2] = cell[6] = settle_cells(aligned, shifted(across, icx, icy), x, y).cost;
      const Tables& turned = grids_[1];
      double gx = 0, gy = 0;
      turned.geometry.to_grid(x, y, gx, gy);
      cell[1] = cell[5] = settle_cells(turned, footprint_cells(turned, gx, gy, true), gx, gy).cost;
      cell[3] = cell[7] = settle_cells(turned, footprint_cells(turned, gx, gy, false), gx, gy).cost;
    }
  }
}

}  // namespace talus::nav
