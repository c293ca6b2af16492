#include "nav/long_range_layer.hpp"

#include <algorithm>
#include <limits>

namespace talus::nav {
namespace {

// As OctoMap computes its log-odds: in float, from double probabilities.
float log_odds(double probability) { return static_cast<float>(std::log(probability / (1 - probability))); }

}  // namespace

LongRangeLayer::LongRangeLayer(const LongRangeConfig& config)
    : config_(config),
      hit_(log_odds(config.hit_probability)),
      miss_(log_odds(config.miss_probability)),
      min_(log_odds(config.min_probability)),
      max_(log_odds(config.max_probability)),
      wall_voxels_(std::max<std::int64_t>(2, std::llround(config.wall_height_m / config.resolution_m))),
      volume_({config.cells_high, config.cells_per_side, config.cells_per_side}, config.resolution_m, Voxel{}),
      walls_({config.cells_per_side, config.cells_per_side}, config.resolution_m, CellCost{}),
      ray_points_(config.max_rays),
      dirty_(config.cells_per_side * config.cells_per_side, 1) {
  follow(0, 0, 0);
}

void LongRangeLayer::follow(double x_m, double y_m, double z_m) noexcept {
  const std::int64_t bottom = volume_.origin()[0];
  volume_.centre_on({z_m, x_m, y_m});
  // Columns that left went with the wall cells they project to; a vertical move changes
  // every column.
  walls_.move_to({volume_.origin()[1], volume_.origin()[2]});
  if (volume_.origin()[0] != bottom) std::fill(dirty_.begin(), dirty_.end(), 1);
}

const Voxel& LongRangeLayer::voxel_at(double x_m, double y_m, double z_m) const noexcept {
  const Lattice l = lattice_of(x_m, y_m, z_m);
  return volume_.get({l.z, l.x, l.y});
}

void LongRangeLayer::mark_end(const Lattice& end) noexcept {
  const Volume::Index i{end.z, end.x, end.y};
  if (!volume_.contains(i)) return;
  const std::size_t slot = volume_.slot(i);
  Voxel& v = volume_.at_slot(slot);
  if (v.touched == 2 * scan_) return;
  dirty_[slot / volume_.sides()[0]] = 1;
  v.touched = 2 * scan_;
  v.log_odds = std::min(v.log_odds + hit_, max_);
  ++updates_;
}

void LongRangeLayer::clear_ray(double ox, double oy, double oz, double ex, double ey, double ez) noexcept {
  const double origin[3] = {oz, ox, oy}, end[3] = {ez, ex, ey};
  const std::uint32_t ended = 2 * scan_, cleared = 2 * scan_ + 1;
  const std::uint32_t merge_after = config_.merge_after_voxels;
  std::uint32_t through_cleared = 0;
  const auto clear = [&](Voxel& v, std::size_t column) {
    if (v.touched == cleared) return merge_after == 0 || ++through_cleared < merge_after;
    through_cleared = 0;
    if (v.touched != ended) {
      dirty_[column] = 1;
      v.touched = cleared;
      v.log_odds = std::max(v.log_odds + miss_, min_);
      ++updates_;
    }
    return true;
  };
  if (merge_after > 0) walk(end, origin, false, true, clear);
  else walk(origin, end, true, false, clear);
}

template <class Visit>
void LongRangeLayer::walk(const double (&a)[3], const double (&b)[3], bool from_a, bool to_b, Visit visit) noexcept {
  const double res = config_.resolution_m;
  // Clip the segment to the volume (Liang and Barsky); a clipped end is crossed, not ended.
  double t0 = 0, t1 = 1, delta[3];
  std::int64_t lowest[3], highest[3];
  for (std::size_t d = 0; d < 3; ++d) {
    delta[d] = b[d] - a[d];
    lowest[d] = volume_.origin()[d];
    highest[d] = lowest[d] + static_cast<std::int64_t>(volume_.sides()[d]) - 1;
    const double lo = static_cast<double>(lowest[d]) * res, hi = static_cast<double>(highest[d] + 1) * res;
    if (delta[d] == 0) {
      if (!(a[d] >= lo && a[d] < hi)) return;
      continue;
    }
    double enter = (lo - a[d]) / delta[d], leave = (hi - a[d]) / delta[d];
    if (enter > leave) std::swap(enter, leave);
    t0 = std::max(t0, enter);
    t1 = std::min(t1, leave);
  }
  if (!(t0 <= t1)) return;
  from_a = from_a || t0 > 0;
  to_b = to_b || t1 < 1;
  double start[3];
  Volume::Index at{}, last{};
  for (std::size_t d = 0; d < 3; ++d) {
    start[d] = t0 > 0 ? a[d] + t0 * delta[d] : a[d];
    const double stop = t1 < 1 ? a[d] + t1 * delta[d] : b[d];
    // A clipped point lies on the volume's face: its voxel is the one inside.
    at[d] = std::clamp(volume_.lattice(start[d]), lowest[d], highest[d]);
    last[d] = std::clamp(volume_.lattice(stop), lowest[d], highest[d]);
  }
  const double length = (t1 - t0) * std::sqrt(delta[0] * delta[0] + delta[1] * delta[1] + delta[2] * delta[2]);
  constexpr double kNever = std::numeric_limits<double>::infinity();
  std::int64_t step[3];
  double t_next[3], t_delta[3];  // along the ray, in metres from `start`
  std::size_t slot[3];
  for (std::size_t d = 0; d < 3; ++d) {
    slot[d] = volume_.wrap(at[d], d);
    const double direction = length > 0 ? (t1 - t0) * delta[d] / length : 0;
    if (direction > 0) {
      step[d] = 1;
      t_next[d] = (static_cast<double>(at[d] + 1) * res - start[d]) / direction;
      t_delta[d] = res / direction;
    } else if (direction < 0) {
      step[d] = -1;
      t_next[d] = (static_cast<double>(at[d]) * res - start[d]) / direction;
      t_delta[d] = -res / direction;
    } else {
      step[d] = 0;
      t_next[d] = t_delta[d] = kNever;
    }
  }
  const std::size_t side[3] = {volume_.sides()[0], volume_.sides()[1], volume_.sides()[2]};
  bool first = true;
  while (true) {
    const bool at_last = at == last;
    if ((!first || from_a) && (!at_last || to_b)) {
      const std::size_t column = slot[1] + slot[2] * side[1];
      if (!visit(volume_.at_slot(slot[0] + column * side[0]), column)) return;
    }
    if (at_last) return;
    first = false;
    const std::size_t d = t_next[0] < t_next[1] ? (t_next[0] < t_next[2] ? 0 : 2) : (t_next[1] < t_next[2] ? 1 : 2);
    if (t_next[d] > length) return;  // rounding: the end lies in this voxel after all
    at[d] += step[d];
    if (at[d] < lowest[d] || at[d] > highest[d]) return;
    t_next[d] += t_delta[d];
    if (step[d] > 0) slot[d] = slot[d] + 1 == side[d] ? 0 : slot[d] + 1;
    else slot[d] = (slot[d] == 0 ? side[d] : slot[d]) - 1;
  }
}

void LongRangeLayer::clear() noexcept {
  volume_.forget();
  walls_.forget();
  std::fill(dirty_.begin(), dirty_.end(), 0);
}

void LongRangeLayer::project() noexcept {
  const std::size_t high = volume_.sides()[0];
  const std::size_t columns = volume_.sides()[1] * volume_.sides()[2];
  // Column (slot x, slot y) of the volume is cell (slot x, slot y) of the wall grid: both
  // wrap the same lattice coordinates with the same sides. Slots wrap, so a column's
  // bottom is the slot of the window's lowest z.
  const std::size_t bottom = volume_.wrap(volume_.origin()[0], 0);
  for (std::size_t column = 0; column < columns; ++column) {
    if (dirty_[column] == 0) continue;
    dirty_[column] = 0;
    const Voxel* v = &volume_.at_slot(column * high);
    bool known = false;
    std::int64_t run = 0, longest = 0;
    for (std::size_t k = 0, z = bottom; k < high; ++k, z = z + 1 == high ? 0 : z + 1) {
      const Voxel& voxel = v[z];
      known = known || voxel.known();
      run = voxel.occupied() ? run + 1 : 0;
      longest = std::max(longest, run);
    }
    CellCost& cell = walls_.at_slot(column);
    if (longest >= wall_voxels_) cell = {kCostLethal, kReasonStep};
    else if (known) cell = {0, kReasonNone};
    else cell = {kCostUnknown, kReasonUnknown};
  }
}

}  // namespace talus::nav
