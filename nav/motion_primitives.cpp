#include "nav/motion_primitives.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "nav/settling.hpp"

namespace talus::nav {

namespace {

// Sweeps are sampled finely enough that no cell or heading between samples is skipped.
constexpr double kMaxSampleTurnRad = 0.05;
// Within this fraction of a 45° step of one heading, a pose is judged at that one alone.
constexpr double kHeadingSnap = 0.25;
constexpr auto kEntriesPerCell = static_cast<std::uint32_t>(kHeadings);

double speed_of(const Twist2D& t) noexcept { return std::hypot(t.speed_mps, t.lateral_mps); }

// The tightest curvature at `speed_mps`: the minimum radius's, or the yaw rate's limit.
double max_curvature(const MotionPrimitiveConfig& c, double speed_mps) noexcept {
  double k = std::numeric_limits<double>::infinity();
  if (c.min_turn_radius_m > 0) k = 1 / c.min_turn_radius_m;
  if (speed_mps > 0) k = std::min(k, c.max_yaw_rate_radps / speed_mps);
  return k;
}

// Level j of n spread evenly over [-1, 1] (0 alone when n is 1).
double level(std::size_t j, std::size_t n) noexcept {
  return n < 2 ? 0.0 : 2.0 * static_cast<double>(j) / static_cast<double>(n - 1) - 1.0;
}

}  // namespace

MotionPrimitiveLibrary::MotionPrimitiveLibrary(const MotionPrimitiveConfig& config) : config_(config) {
  if (!(config.max_speed_mps > 0 && config.max_accel_mps2 > 0 && config.max_yaw_rate_radps > 0) || config.speeds == 0 ||
      config.curvatures == 0 || config.continuations == 0 || !(config.first_s > 0) ||
      !(config.min_horizon_s > config.first_s) || !(config.max_horizon_s >= config.min_horizon_s) ||
      !(config.max_length_m > 0) || config.cells_per_side == 0 || !(config.resolution_m > 0)) {
    throw std::invalid_argument("motion primitives: limits, counts and times must be positive, "
                                "and the horizon longer than the first motion");
  }
  top_speed_mps_ = std::min(config.max_speed_mps, config.max_length_m / config.min_horizon_s);
  speed_step_mps_ = top_speed_mps_ / static_cast<double>(config.speeds);
  for (std::size_t i = 1; i <= config.speeds; ++i) {
    const double v = top_speed_mps_ * static_cast<double>(i) / static_cast<double>(config.speeds);
    const double k = max_curvature(config, v);
    for (std::size_t j = 0; j < config.curvatures; ++j) add_first({v, 0, v * k * level(j, config.curvatures)});
  }
  if (config.min_turn_radius_m == 0) {
    for (std::size_t r = 1; r <= config.turn_rates; ++r) {
      const double w = config.max_yaw_rate_radps * static_cast<double>(r) / static_cast<double>(config.turn_rates);
      if (r == 1) yaw_rate_step_radps_ = w;
      add_first({0, 0, w});
      add_first({0, 0, -w});
    }
  }
  if (config.reverse_speed_mps > 0) {
    const double v = std::min(config.reverse_speed_mps, top_speed_mps_);
    speed_step_mps_ = std::max(speed_step_mps_, v);
    const double k = max_curvature(config, v);
    for (std::size_t j = 0; j < config.curvatures; ++j) add_first({-v, 0, v * k * level(j, config.curvatures)});
  }
  if (config.max_lateral_mps > 0) {
    const double lateral = std::min(config.max_lateral_mps, top_speed_mps_);
    for (std::size_t l = 1; l <= config.lateral_speeds; ++l) {
      const double vy = lateral * static_cast<double>(l) / static_cast<double>(config.lateral_speeds);
      if (l == 1) speed_step_mps_ = std::max(speed_step_mps_, vy);
      for (const double side : {vy, -vy}) {
        for (const double vx : {0.0, 0.5 * top_speed_mps_}) {
          for (const double w : {-0.25, 0.0, 0.25}) add_first({vx, side, w * config.max_yaw_rate_radps});
        }
      }
    }
  }
  std::vector<std::uint32_t> scratch;
  for (std::size_t f = 0; f < firsts_.size(); ++f) {
    first_sweeps_.push_back(sweep({}, firsts_[f], scratch));
    first_ends_.push_back(advance({}, firsts_[f].twist, firsts_[f].duration_s));
    for (std::size_t k = 0; k < config.continuations; ++k) {
      const Motion& next = continuations_[index(f, k)];
      continuation_sweeps_.push_back(sweep(first_ends_[f], next, scratch));
      ends_.push_back(advance(first_ends_[f], next.twist, next.duration_s));
      double farthest = 0;
      for (double t = 0; t <= duration_s(f, k) + 1e-9; t += 0.05) {
        const Pose2D p = pose_at(f, k, t);
        farthest = std::max(farthest, std::hypot(p.x_m, p.y_m));
      }
      reach_m_.push_back(farthest);
    }
  }
}

double MotionPrimitiveLibrary::horizon_s(double speed_mps) const noexcept {
  const double stopping_s = speed_mps / config_.max_accel_mps2;
  double h = std::clamp(2 * stopping_s + 1, config_.min_horizon_s, config_.max_horizon_s);
  if (speed_mps * h > config_.max_length_m) h = std::max(config_.min_horizon_s, config_.max_length_m / speed_mps);
  return h;
}

void MotionPrimitiveLibrary::add_first(const Twist2D& twist) {
  firsts_.push_back({twist, config_.first_s});
  // After a turn on the spot the robot drives off at the slowest speed.
  Twist2D base = twist;
  if (speed_of(twist) == 0) base = {top_speed_mps_ / static_cast<double>(config_.speeds), 0, 0};
  const double speed = speed_of(base), k = max_curvature(config_, speed);
  for (std::size_t j = 0; j < config_.continuations; ++j) {
    continuations_.push_back({{base.speed_mps, base.lateral_mps, speed * k * level(j, config_.continuations)},
                              horizon_s(speed) - config_.first_s});
  }
}

MotionPrimitiveLibrary::Sweep MotionPrimitiveLibrary::sweep(const Pose2D& start, const Motion& motion,
                                                            std::vector<std::uint32_t>& scratch) {
  const double res = config_.resolution_m, half = 0.5 * res * static_cast<double>(config_.cells_per_side);
  const double length = speed_of(motion.twist) * motion.duration_s;
  const double turn = std::abs(motion.twist.yaw_rate_radps) * motion.duration_s;
  const auto samples = static_cast<std::size_t>(std::ceil(std::max(length / (0.5 * res), turn / kMaxSampleTurnRad))) + 1;
  scratch.clear();
  for (std::size_t i = 1; i <= samples; ++i) {
    const Pose2D p = advance(start, motion.twist, motion.duration_s * static_cast<double>(i) / static_cast<double>(samples));
    const double fx = (p.x_m + half) / res, fy = (p.y_m + half) / res;
    if (!(fx >= 0 && fy >= 0 && fx < static_cast<double>(config_.cells_per_side) &&
          fy < static_cast<double>(config_.cells_per_side))) {
      continue;  // max_length_m within the grid keeps every sample inside
    }
    const auto cell = static_cast<std::uint32_t>(static_cast<std::size_t>(fy) * config_.cells_per_side +
                                                 static_cast<std::size_t>(fx));
    const double u = p.yaw_rad / (std::numbers::pi / 4), below = std::floor(u), frac = u - below;
    const auto h0 = static_cast<std::uint32_t>(((static_cast<long>(below) % 8) + 8) % 8);
    const std::uint32_t h1 = (h0 + 1) % 8;
    if (frac < 1 - kHeadingSnap) scratch.push_back(cell * kEntriesPerCell + h0);
    if (frac > kHeadingSnap) scratch.push_back(cell * kEntriesPerCell + h1);
  }
  std::sort(scratch.begin(), scratch.end());
  scratch.erase(std::unique(scratch.begin(), scratch.end()), scratch.end());
  const Sweep s{static_cast<std::uint32_t>(entries_.size()), static_cast<std::uint32_t>(scratch.size())};
  entries_.insert(entries_.end(), scratch.begin(), scratch.end());
  return s;
}

Pose2D MotionPrimitiveLibrary::pose_at(std::size_t f, std::size_t k, double t_s) const noexcept {
  const Motion& first = firsts_[f];
  if (t_s <= first.duration_s) return advance({}, first.twist, std::max(0.0, t_s));
  const Motion& next = continuations_[index(f, k)];
  return advance(first_ends_[f], next.twist, std::min(t_s - first.duration_s, next.duration_s));
}

const Twist2D& MotionPrimitiveLibrary::twist_at(std::size_t f, std::size_t k, double t_s) const noexcept {
  return t_s < firsts_[f].duration_s ? firsts_[f].twist : continuations_[index(f, k)].twist;
}

}  // namespace talus::nav
