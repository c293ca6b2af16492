#include "platform/sim/world/hazard_map.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

namespace talus::platform::sim {

namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr double kDefaultBodyAboveClearanceM = 0.5;
// Distinct footprints among the 8 headings (a rectangle is symmetric under 180 degrees).
constexpr int kOrientations = 4;

// One output-resolution cell of the world, pooled from its world cells.
struct Pooled {
  double ground_sum_m = 0;  // over the non-solid world cells
  int ground_cells = 0;
  float top_max_m = -kInf, top_min_m = kInf, step_max_m = 0, ceiling_min_m = kInf, lowered_max_m = 0;
};

struct Offset {
  std::ptrdiff_t index;  // in the pooled grid
  double u_m, v_m;       // body frame: along, across
};

// Every pooled cell counts: the truth itself.
struct AllShown {
  bool operator()(std::ptrdiff_t) const noexcept { return true; }
};

}  // namespace

class HazardEvaluator {
 public:
  HazardEvaluator(const World& world, const PlatformEnvelope& p, const HazardOptions& o)
      : world_(world), info_(world.info()), platform_(p) {
    body_height_m_ = o.body_height_m > 0 ? o.body_height_m : p.clearance_m + kDefaultBodyAboveClearanceM;
    k_ = std::max<long>(1, std::lround(o.resolution_m / info_.resolution_m));
    resolution_m_ = static_cast<double>(k_) * info_.resolution_m;
    const bool whole = !(o.max_x_m > o.min_x_m && o.max_y_m > o.min_y_m);
    const auto first = [&](double v, double origin, std::uint32_t n) {
      return std::clamp<long>(static_cast<long>(std::floor((v - origin) / info_.resolution_m)), 0, n);
    };
    x0_ = whole ? 0 : first(o.min_x_m, info_.origin_x_m, info_.cells_x);
    y0_ = whole ? 0 : first(o.min_y_m, info_.origin_y_m, info_.cells_y);
    const long x1 = whole ? info_.cells_x : first(o.max_x_m, info_.origin_x_m, info_.cells_x);
    const long y1 = whole ? info_.cells_y : first(o.max_y_m, info_.origin_y_m, info_.cells_y);
    nx_ = std::max<long>(0, (x1 - x0_ + k_ - 1) / k_);
    ny_ = std::max<long>(0, (y1 - y0_ + k_ - 1) / k_);
    margin_ = static_cast<long>(std::ceil(0.5 * std::hypot(p.length_m, p.width_m) / resolution_m_)) + 1;
    pw_ = nx_ + 2 * margin_;
    ph_ = ny_ + 2 * margin_;
    pool();
    footprints();
    std::size_t largest = 0;  // the footprints' cells differ with the orientation
    for (const std::vector<Offset>& footprint : offsets_) largest = std::max(largest, footprint.size());
    scratch_.reserve(largest);
  }

  HazardMap run() const {
    HazardMap map;
    map.origin_x_m = info_.origin_x_m + static_cast<double>(x0_) * info_.resolution_m;
    map.origin_y_m = info_.origin_y_m + static_cast<double>(y0_) * info_.resolution_m;
    map.resolution_m = resolution_m_;
    map.cells_x = static_cast<std::uint32_t>(nx_);
    map.cells_y = static_cast<std::uint32_t>(ny_);
    map.cells.assign(static_cast<std::size_t>(nx_ * ny_), Hazard::kSafe);
    for (long j = 0; j < ny_; ++j) {
      for (long i = 0; i < nx_; ++i) {
        map.cells[static_cast<std::size_t>(j * nx_ + i)] = evaluate((j + margin_) * pw_ + (i + margin_), AllShown{});
      }
    }
    return map;
  }

  Hazard shown(std::size_t cell, std::span<const std::uint64_t> last_shown, std::uint64_t since) const noexcept {
    const long i = static_cast<long>(cell) % nx_, j = static_cast<long>(cell) / nx_;
    // A pooled cell is shown if it lies on the map (the margin beyond the world never
    // returns anything) and was reached since `since`.
    const auto reached = [&](std::ptrdiff_t pooled) {
      const long p = pooled % pw_ - margin_, q = pooled / pw_ - margin_;
      return p >= 0 && q >= 0 && p < nx_ && q < ny_ && last_shown[static_cast<std::size_t>(q * nx_ + p)] >= since;
    };
    return evaluate((j + margin_) * pw_ + (i + margin_), reached);
  }

 private:
  // World cell (wx, wy): false outside the grid.
  bool inside(long wx, long wy) const {
    return wx >= 0 && wy >= 0 && wx < static_cast<long>(info_.cells_x) && wy < static_cast<long>(info_.cells_y);
  }
  double cx(long wx) const { return info_.origin_x_m + (static_cast<double>(wx) + 0.5) * info_.resolution_m; }
  double cy(long wy) const { return info_.origin_y_m + (static_cast<double>(wy) + 0.5) * info_.resolution_m; }

  void pool() {
    pooled_.assign(static_cast<std::size_t>(pw_ * ph_), Pooled{});
    for (long q = 0; q < ph_; ++q) {
      for (long p = 0; p < pw_; ++p) {
        Pooled& c = pooled_[static_cast<std::size_t>(q * pw_ + p)];
        const long wx0 = x0_ + (p - margin_) * k_, wy0 = y0_ + (q - margin_) * k_;
        for (long wy = wy0; wy < wy0 + k_; ++wy) {
          for (long wx = wx0; wx < wx0 + k_; ++wx) add(c, wx, wy);
        }
      }
    }
  }

  void add(Pooled& c, long wx, long wy) const {
    if (!inside(wx, wy)) {
      c.lowered_max_m = kInf;  // the world's edge
      return;
    }
    const double x = cx(wx), y = cy(wy);
    const float z = world_.ground_z(x, y);
    const Surface& s = world_.surface(x, y);
    if (!s.solid) {
      c.ground_sum_m += z;
      ++c.ground_cells;
    }
    c.top_max_m = std::max(c.top_max_m, z);
    c.top_min_m = std::min(c.top_min_m, z);
    c.ceiling_min_m = std::min(c.ceiling_min_m, world_.ceiling_z(x, y));
    c.lowered_max_m = std::max(c.lowered_max_m, static_cast<float>(s.lowered_m));
    constexpr long kNeighbours[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
    for (const auto& n : kNeighbours) {
      if (inside(wx + n[0], wy + n[1])) {
        c.step_max_m = std::max(c.step_max_m, std::abs(z - world_.ground_z(cx(wx + n[0]), cy(wy + n[1]))));
      }
    }
  }

  // The pooled cells whose centre lies in the footprint, per distinct orientation.
  void footprints() {
    for (int o = 0; o < kOrientations; ++o) {
      const double yaw = o * std::numbers::pi / kOrientations;
      const double c = std::cos(yaw), s = std::sin(yaw);
      std::vector<Offset>& list = offsets_[static_cast<std::size_t>(o)];
      for (long dy = -margin_; dy <= margin_; ++dy) {
        for (long dx = -margin_; dx <= margin_; ++dx) {
          const double x = static_cast<double>(dx) * resolution_m_, y = static_cast<double>(dy) * resolution_m_;
          const double u = c * x + s * y, v = -s * x + c * y;
          const bool centre = dx == 0 && dy == 0;
          if (centre || (std::abs(u) <= 0.5 * platform_.length_m && std::abs(v) <= 0.5 * platform_.width_m)) {
            list.push_back({dy * pw_ + dx, u, v});
          }
        }
      }
    }
  }

  template <class Shown>
  Hazard evaluate(long centre, const Shown& shown) const {
    Hazard worst = Hazard::kSafe;
    for (const std::vector<Offset>& footprint : offsets_) {
      const Hazard h = evaluate(centre, footprint, shown);
      if (h != Hazard::kSafe && (worst == Hazard::kSafe || h < worst)) worst = h;
      if (worst == Hazard::kNegative) break;  // nothing ranks higher
    }
    return worst;
  }

  // Over the footprint's shown cells: none shown, nothing to say (safe).
  template <class Shown>
  Hazard evaluate(long centre, const std::vector<Offset>& footprint, const Shown& shown) const {
    // Weighted least squares z = a + b u + c v through the ground cells.
    double s = 0, su = 0, sv = 0, suu = 0, suv = 0, svv = 0, sz = 0, suz = 0, svz = 0;
    bool any = false;
    for (const Offset& f : footprint) {
      if (!shown(centre + f.index)) continue;
      any = true;
      const Pooled& c = pooled_[static_cast<std::size_t>(centre + f.index)];
      const double w = c.ground_cells;
      s += w, su += w * f.u_m, sv += w * f.v_m;
      suu += w * f.u_m * f.u_m, suv += w * f.u_m * f.v_m, svv += w * f.v_m * f.v_m;
      sz += c.ground_sum_m, suz += c.ground_sum_m * f.u_m, svz += c.ground_sum_m * f.v_m;
    }
    if (!any) return Hazard::kSafe;
    if (s == 0) return Hazard::kObstacle;  // standing on top of solids: no ground under it
    double a = sz / s, b = 0, cc = 0;
    const double det = s * (suu * svv - suv * suv) - su * (su * svv - suv * sv) + sv * (su * suv - suu * sv);
    // Ground cells along a line (or a point) leave the tilt undetermined: take it level.
    if (std::abs(det) > 1e-9 * s * s * s * std::pow(resolution_m_, 4)) {
      a = (sz * (suu * svv - suv * suv) - su * (suz * svv - suv * svz) + sv * (suz * suv - suu * svz)) / det;
      b = (s * (suz * svv - svz * suv) - sz * (su * svv - suv * sv) + sv * (su * svz - suz * sv)) / det;
      cc = (s * (suu * svz - suv * suz) - su * (su * svz - suz * sv) + sz * (su * suv - suu * sv)) / det;
    }
    bool lowered = false, low = false, step = false;
    double rise_m = 0, drop_m = 0;  // furthest above and below the plane
    for (const Offset& f : footprint) {
      if (!shown(centre + f.index)) continue;
      const Pooled& c = pooled_[static_cast<std::size_t>(centre + f.index)];
      const double plane = a + b * f.u_m + cc * f.v_m;
      lowered = lowered || c.lowered_max_m > platform_.max_step_m;
      rise_m = std::max(rise_m, c.top_max_m - plane);
      drop_m = std::max(drop_m, plane - c.top_min_m);
      low = low || c.ceiling_min_m - plane < body_height_m_;
      step = step || c.step_max_m > platform_.max_step_m;
    }
    if (lowered) return Hazard::kNegative;
    const bool obstacle = rise_m > platform_.clearance_m, drop = drop_m > platform_.max_step_m;
    if (obstacle && drop) return drop_or_obstacle(centre, footprint, shown);
    if (obstacle) return Hazard::kObstacle;
    if (drop) return Hazard::kNegative;
    if (low) return Hazard::kLowCeiling;
    if (step) return Hazard::kStep;
    if (std::atan(std::hypot(b, cc)) > platform_.max_tilt_rad) return Hazard::kSlope;
    return Hazard::kSafe;
  }

  // Both at an edge, or beside a rock (which lifts the plane off the ground around it).
  // The tilted plane splits an edge evenly, so the footprint's median ground says where
  // the body is: mostly above the lowest ground (a drop) or below the highest top (an
  // obstacle), whichever departure from it is larger.
  template <class Shown>
  Hazard drop_or_obstacle(long centre, const std::vector<Offset>& footprint, const Shown& shown) const {
    std::vector<float>& ground = scratch_;
    ground.clear();
    float top = -kInf, bottom = kInf;
    for (const Offset& f : footprint) {
      if (!shown(centre + f.index)) continue;
      const Pooled& c = pooled_[static_cast<std::size_t>(centre + f.index)];
      if (c.ground_cells > 0) ground.push_back(static_cast<float>(c.ground_sum_m / c.ground_cells));
      top = std::max(top, c.top_max_m);
      bottom = std::min(bottom, c.top_min_m);
    }
    const auto middle = ground.begin() + static_cast<std::ptrdiff_t>(ground.size() / 2);
    std::nth_element(ground.begin(), middle, ground.end());
    return *middle - bottom > top - *middle ? Hazard::kNegative : Hazard::kObstacle;
  }

  const World& world_;
  const WorldInfo& info_;
  PlatformEnvelope platform_;
  double body_height_m_ = 0, resolution_m_ = 0;
  long k_ = 1, x0_ = 0, y0_ = 0, nx_ = 0, ny_ = 0, margin_ = 0, pw_ = 0, ph_ = 0;
  std::vector<Pooled> pooled_;
  std::array<std::vector<Offset>, kOrientations> offsets_;
  mutable std::vector<float> scratch_;  // the evaluator runs on one thread
};

const char* to_string(Hazard h) noexcept {
  switch (h) {
    case Hazard::kSafe: return "safe";
    case Hazard::kNegative: return "negative";
    case Hazard::kObstacle: return "obstacle";
    case Hazard::kLowCeiling: return "low_ceiling";
    case Hazard::kStep: return "step";
    case Hazard::kSlope: return "slope";
  }
  return "?";
}

std::optional<Hazard> HazardMap::at(double x_m, double y_m) const noexcept {
  const double fx = (x_m - origin_x_m) / resolution_m, fy = (y_m - origin_y_m) / resolution_m;
  if (!(fx >= 0 && fy >= 0 && fx < cells_x && fy < cells_y)) return std::nullopt;
  return cells[static_cast<std::size_t>(fy) * cells_x + static_cast<std::size_t>(fx)];
}

HazardMap compute_hazard_map(const World& world, const PlatformEnvelope& platform, const HazardOptions& options) {
  return HazardEvaluator(world, platform, options).run();
}

ShownHazards::ShownHazards(const World& world, const PlatformEnvelope& platform, const HazardOptions& options)
    : evaluator_(std::make_unique<HazardEvaluator>(world, platform, options)), map_(evaluator_->run()) {}

ShownHazards::~ShownHazards() = default;

Hazard ShownHazards::at(std::size_t cell, std::span<const std::uint64_t> last_shown, std::uint64_t since) const noexcept {
  return evaluator_->shown(cell, last_shown, since);
}

}  // namespace talus::platform::sim
