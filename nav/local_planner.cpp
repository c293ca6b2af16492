#include "nav/local_planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace talus::nav {

namespace {

// Chamfer steps in half cells: 2 straight, 3 diagonal (within 6 % of Euclid).
constexpr unsigned kStraight = 2, kDiagonal = 3;

// What the short range sees this many sweeps' reach around the robot is remembered: the
// places the robot reaches next were seen from about that far.
constexpr double kRememberReaches = 2.0;

// An obstacle is remembered where the short range last saw its cell lethal at every
// heading: within the footprint's inscribed radius of it, which the 45° steps between the
// costmap's headings and the odometry frame's cannot misplace. (Remembering each heading's
// verdict on its own, the robot later read a heading's neighbour as lethal and dithered on
// rough ground, where lethal entries come and go.) Ground last seen traversable at every
// heading is, by the same token, ground at any heading, even beside an obstacle; and so
// is the ground under the robot.
constexpr unsigned kEveryHeading = (1u << kHeadings) - 1;

// last_seen_'s bits past the headings': a cell unseen where level ground would have lain
// below the beams of a tilted body (past a crest), and one unseen where it lay in view —
// evidence of a drop, which stands until the cell is seen, whatever tilts the body later.
constexpr std::uint32_t kBelowBeamsBit = 1u << (2 * kHeadings), kInViewBit = kBelowBeamsBit << 1;

// remembered_'s values.
constexpr std::uint8_t kForgotten = 0, kGround = 1, kObstacle = 2, kSureGround = 3;

struct SweepTotals {
  std::uint32_t cost = 0, entries = 0;
  std::uint32_t clearance = 255;
};

// What a sweep walks: the costmap's entries, the posture's cost for unknown ones, and the
// clearance of each entry's cell.
struct ScoringView {
  const CellCost* cells;
  const std::uint8_t* clearance;
  std::uint32_t unknown_cost;
  std::uint32_t unknown_near_lethal;  // half cells: closer, an unknown entry is lethal
  const std::uint8_t* remembered;     // per entry, when unseen now: what is remembered there
  const std::uint8_t* rim;            // per cell: distance to unseen ground it should have seen
  std::uint32_t rim_margin;           // half cells: closer, an entry is lethal
};

// Adds a sweep's entries to `totals`; false at the first lethal one.
bool walk(std::span<const std::uint32_t> sweep, const ScoringView& view, SweepTotals& totals) noexcept {
  std::uint32_t cost = 0, clearance = totals.clearance;
  for (const std::uint32_t entry : sweep) {
    const CellCost cell = view.cells[entry];
    const std::uint32_t c = cell.cost, near = view.clearance[entry / kHeadings];
    const bool enterable = view.remembered[entry] == kSureGround ||
                           (view.remembered[entry] == kGround && near >= view.unknown_near_lethal);
    const std::uint32_t judged = view.rim[entry / kHeadings] < view.rim_margin ? kCostLethal
                                 : c != kCostUnknown                          ? c
                                 : enterable                                  ? view.unknown_cost
                                                                              : kCostLethal;
    if (judged == kCostLethal) return false;
    cost += judged;
    clearance = std::min(clearance, near);
  }
  totals.cost += cost;
  totals.entries += static_cast<std::uint32_t>(sweep.size());
  totals.clearance = clearance;
  return true;
}

// Turns a field of 0 (the seeds) and 255 into the chamfer distance to the nearest seed in
// half cells, capped at 255: two passes, each row in two steps — from the row before
// (independent cells, which vectorise), then along the row.
void chamfer(std::vector<std::uint8_t>& field, std::size_t side) noexcept {
  const auto plus = [](std::uint8_t d, unsigned step) {
    return static_cast<std::uint8_t>(std::min<unsigned>(255, d + step));
  };
  const auto from_row = [&](std::uint8_t* row, const std::uint8_t* other) {
    for (std::size_t x = 0; x < side; ++x) {
      std::uint8_t d = std::min(row[x], plus(other[x], kStraight));
      if (x > 0) d = std::min(d, plus(other[x - 1], kDiagonal));
      if (x + 1 < side) d = std::min(d, plus(other[x + 1], kDiagonal));
      row[x] = d;
    }
  };
  for (std::size_t y = 0; y < side; ++y) {
    std::uint8_t* row = &field[y * side];
    if (y > 0) from_row(row, row - side);
    for (std::size_t x = 1; x < side; ++x) row[x] = std::min(row[x], plus(row[x - 1], kStraight));
  }
  for (std::size_t y = side; y-- > 0;) {
    std::uint8_t* row = &field[y * side];
    if (y + 1 < side) from_row(row, row + side);
    for (std::size_t x = side - 1; x-- > 0;) row[x] = std::min(row[x], plus(row[x + 1], kStraight));
  }
}

}  // namespace

const char* to_string(LocalPlanStatus status) noexcept {
  switch (status) {
    case LocalPlanStatus::kMoving: return "moving";
    case LocalPlanStatus::kNothingSafe: return "nothing safe";
    case LocalPlanStatus::kNoRoute: return "no route";
    case LocalPlanStatus::kHeld: return "held";
  }
  return "?";
}

LocalPlanner::LocalPlanner(const MotionPrimitiveLibrary& library, const LocalPlannerConfig& config)
    : library_(library),
      config_(config),
      // Wide enough for the costmap's corners at any yaw (half a side times √2, and a cell).
      last_seen_({library.config().cells_per_side * 3 / 2 + 2, library.config().cells_per_side * 3 / 2 + 2},
                 library.config().resolution_m, 0) {
  const std::size_t side = library.config().cells_per_side;
  clearance_.assign(side * side, 0);
  rim_.assign(side * side, 0);
  reach_.assign(side * side, 0);
  remembers_.assign(side * side, 0);
  underneath_.assign(side * side, 0);
  // The farthest a sweep's entry can lie: the longest primitive and a cell.
  double reach_m = 0;
  for (std::size_t f = 0; f < library.first_motions(); ++f) {
    for (std::size_t k = 0; k < library.continuations(); ++k) reach_m = std::max(reach_m, library.reach_m(f, k));
  }
  reach_m += library.config().resolution_m * std::numbers::sqrt2;
  remembered_.assign(side * side * kHeadings, 0);
  const double res = library.config().resolution_m, half = 0.5 * res * static_cast<double>(side);
  for (std::size_t y = 0; y < side; ++y) {
    for (std::size_t x = 0; x < side; ++x) {
      const double cx = (static_cast<double>(x) + 0.5) * res - half, cy = (static_cast<double>(y) + 0.5) * res - half;
      reach_[y * side + x] = std::hypot(cx, cy) <= reach_m ? 1 : 0;
      remembers_[y * side + x] = std::hypot(cx, cy) <= kRememberReaches * reach_m ? 1 : 0;
      underneath_[y * side + x] = std::hypot(cx, cy) <= config.underneath_m ? 1 : 0;
    }
  }
}

void LocalPlanner::prepare(const Costmap& costmap, const CostToGo::CostGrid& mid_range) noexcept {
  if (!has_start_) {
    start_ = {costmap.pose.x_m, costmap.pose.y_m, costmap.pose.yaw_rad};
    has_start_ = true;
  }
  const std::size_t side = library_.config().cells_per_side;
  const double res = library_.config().resolution_m, half = 0.5 * res * static_cast<double>(side);
  const double c = std::cos(costmap.pose.yaw_rad), s = std::sin(costmap.pose.yaw_rad);
  const std::size_t turn = headings_turned(costmap.pose.yaw_rad);  // robot frame -> odometry frame
  last_seen_.centre_on({costmap.pose.x_m, costmap.pose.y_m});
  for (std::size_t cell = 0; cell < side * side; ++cell) {
    const CellCost* headings = &costmap.cells[cell * kHeadings];
    bool lethal = false, unseen = true, partly_unseen = false;
    for (std::size_t h = 0; h < kHeadings; ++h) {
      lethal |= headings[h].cost == kCostLethal;
      unseen &= headings[h].cost == kCostUnknown;
      partly_unseen |= headings[h].cost == kCostUnknown;
    }
    std::uint8_t* remembered = &remembered_[cell * kHeadings];
    std::fill_n(remembered, kHeadings, kForgotten);
    bool any_remembered = false;
    if (remembers_[cell] != 0) {
      const double x = (static_cast<double>(cell % side) + 0.5) * res - half;
      const double y = (static_cast<double>(cell / side) + 0.5) * res - half;
      const double ox = costmap.pose.x_m + c * x - s * y, oy = costmap.pose.y_m + s * x + c * y;
      // What the short range sees now goes into its memory; what it does not, comes out.
      std::uint32_t& last = last_seen_.at({last_seen_.lattice(ox), last_seen_.lattice(oy)});
      for (std::size_t h = 0; h < kHeadings; ++h) {
        const std::uint32_t lethal_bit = 1u << ((h + turn) % kHeadings), free_bit = lethal_bit << kHeadings;
        if (headings[h].cost == kCostLethal) last = (last | lethal_bit) & ~free_bit;
        else if (headings[h].cost != kCostUnknown) last = (last | free_bit) & ~lethal_bit;
      }
      const std::uint8_t why = headings[0].reasons;  // an unseen cell's, the same at every heading
      if (!unseen) last &= ~(kInViewBit | kBelowBeamsBit);
      else if ((why & kReasonInView) != 0) last = (last | kInViewBit) & ~kBelowBeamsBit;
      else if ((why & kReasonBelowBeams) != 0 && (last & kInViewBit) == 0) last |= kBelowBeamsBit;
      if (partly_unseen && reach_[cell] != 0) {
        // Where the mid range, which keeps what the robot saw coming, has ground for the
        // footprint at that heading (its headings are the odometry frame's).
        const auto& seen = mid_range.get({mid_range.lattice(ox), mid_range.lattice(oy)});
        const bool start_area = std::hypot(ox - start_.x_m, oy - start_.y_m) <= config_.unknown_free_radius_m;
        for (std::size_t h = 0; h < kHeadings; ++h) {
          if (headings[h].cost != kCostUnknown) continue;
          const std::size_t at = (h + turn) % kHeadings;
          const std::uint8_t then = seen[at].cost;
          // A small footprint at the mid range's coarse cells often finds too few points at
          // one heading and enough at the next: the ground was seen all the same.
          const bool beside = seen[(at + 1) % kHeadings].cost <= kCostMaxTraversable &&
                              seen[(at + kHeadings - 1) % kHeadings].cost <= kCostMaxTraversable;
          if ((last & kEveryHeading) == kEveryHeading) {
            remembered[h] = kObstacle;
            lethal = true;
          } else if (((last >> kHeadings) & kEveryHeading) == kEveryHeading || underneath_[cell] != 0) {
            remembered[h] = kSureGround;
          } else if ((last >> (at + kHeadings)) & 1u || then <= kCostMaxTraversable ||
                     (then == kCostUnknown && (beside || start_area)) || (last & kBelowBeamsBit) != 0) {
            remembered[h] = kGround;
          }
          any_remembered = any_remembered || remembered[h] != kForgotten;
        }
      }
    }
    clearance_[cell] = lethal ? 0 : 255;
    rim_[cell] = unseen && !any_remembered ? 0 : 255;
  }
  chamfer(clearance_, side);
  chamfer(rim_, side);
}

LocalPlan LocalPlanner::select(const Costmap& costmap, const CostToGo::CostGrid& mid_range, const ProgressField& to_go,
                               const Twist2D& command, const Twist2D& measured) noexcept {
  prepare(costmap, mid_range);
  return score(costmap, to_go, command, measured);
}

LocalPlan LocalPlanner::score(const Costmap& costmap, const ProgressField& to_go, const Twist2D& command,
                              const Twist2D& measured) const noexcept {
  LocalPlan plan;
  plan.origin = {costmap.pose.x_m, costmap.pose.y_m, costmap.pose.yaw_rad};
  plan.stamp_ns = costmap.pose.stamp_ns;
  plan.costmap_sequence = costmap.sequence;
  const double to_go_now = to_go.at(plan.origin.x_m, plan.origin.y_m);
  if (!std::isfinite(to_go_now)) return plan;  // kNoRoute
  plan.status = LocalPlanStatus::kNothingSafe;

  const MotionPrimitiveConfig& limits = library_.config();
  const bool penalise_reversing = to_go.penalises_reversing();
  const double wanted_clearance = std::max(1e-9, config_.clearance_m / limits.resolution_m * kStraight);
  const std::size_t continuations = library_.continuations();
  const ScoringView view{costmap.cells.data(), clearance_.data(),
                         config_.unknown_cost >= kCostLethal ? std::uint32_t{kCostLethal} : config_.unknown_cost,
                         static_cast<std::uint32_t>(std::lround(config_.unknown_near_lethal_m / limits.resolution_m * kStraight)),
                         remembered_.data(), rim_.data(),
                         static_cast<std::uint32_t>(std::lround(config_.rim_margin_m / limits.resolution_m * kStraight))};
  // The dynamic window about the measured twist (see the header), never narrower than the
  // library's steps, and never wider in yaw rate than the top rate.
  const double slowing = std::max(limits.max_accel_mps2 * config_.reach_s, library_.speed_step_mps()) + 1e-9;
  // Speeding up: whatever the first motion reaches; its sweep is ahead of the robot on its path.
  const double speeding = limits.max_accel_mps2 * limits.first_s + 1e-9;
  const double yaw_window =
      std::max(std::min(limits.max_yaw_accel_radps2 * config_.reach_s, limits.max_yaw_rate_radps), library_.yaw_rate_step_radps()) +
      1e-9;
  const auto reachable = [&](double wanted, double now) {
    // How much of the motion now must be given up, and how much gained: all of it, and
    // all of the wanted, when the wanted goes the other way.
    const bool onward = wanted * now >= 0;
    const double given_up = onward ? std::max(0.0, std::abs(now) - std::abs(wanted)) : std::abs(now);
    const double gained = onward ? std::max(0.0, std::abs(wanted) - std::abs(now)) : std::abs(wanted);
    return given_up <= slowing && gained <= speeding;
  };
  double best_value = -std::numeric_limits<double>::infinity();
  for (std::size_t f = 0; f < library_.first_motions(); ++f) {
    const Twist2D& first = library_.first(f).twist;
    if (!reachable(first.speed_mps, measured.speed_mps) || !reachable(first.lateral_mps, measured.lateral_mps) ||
        std::abs(first.yaw_rate_radps - measured.yaw_rate_radps) > yaw_window) {
      continue;
    }
    ++plan.admissible_first_motions;
    SweepTotals head;
    if (!walk(library_.first_sweep(f), view, head)) continue;
    const double steering = config_.smoothness_weight * std::abs(first.yaw_rate_radps - command.yaw_rate_radps) +
                            (first.speed_mps < 0 && penalise_reversing ? config_.reverse_weight : 0.0);
    std::uint32_t safe = 0, best_k = 0;
    double best_score = -std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < continuations; ++k) {
      SweepTotals totals = head;
      if (!walk(library_.continuation_sweep(f, k), view, totals)) continue;
      ++safe;
      const Pose2D end = compose(plan.origin, library_.end(f, k));
      const double to_go_end = to_go.at(end.x_m, end.y_m);
      const double progress = std::isfinite(to_go_end) ? (to_go_now - to_go_end) / library_.duration_s(f, k)
                                                       : -library_.top_speed_mps();
      const double mean_cost = totals.entries == 0 ? 0.0 : static_cast<double>(totals.cost) / totals.entries / kCostMaxTraversable;
      const double crowding = std::max(0.0, wanted_clearance - totals.clearance) / wanted_clearance;
      const double score = progress - config_.cost_weight * mean_cost - config_.clearance_weight * crowding - steering;
      if (score > best_score) {
        best_score = score;
        best_k = static_cast<std::uint32_t>(k);
      }
    }
    if (safe == 0) continue;
    ++plan.safe_first_motions;
    const double value = best_score + config_.safe_weight * safe / static_cast<double>(continuations);
    if (value > best_value) {
      best_value = value;
      plan.status = LocalPlanStatus::kMoving;
      plan.first = static_cast<std::uint32_t>(f);
      plan.continuation = best_k;
      plan.safe_continuations = safe;
      plan.twist = first;
      plan.score = best_score;
    }
  }
  return plan;
}

}  // namespace talus::nav
