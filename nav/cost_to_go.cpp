#include "nav/cost_to_go.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace talus::nav {

namespace {
// A diagonal step costs √2 of a straight one: 181/128 = 1.41406.
constexpr std::uint32_t diagonal(std::uint32_t straight) noexcept { return (straight * 181) >> 7; }

// A cell crossed along an axis: the footprint at that heading or its reverse (they settle
// alike; the worse of the two, to be sure).
CellCost along(const std::array<CellCost, kHeadings>& headings, std::size_t axis) noexcept {
  return worst_of(std::array{headings[axis], headings[axis + kHeadings / 2]});
}
}  // namespace

double CostToGo::centre_m(std::int64_t lattice) const noexcept {
  return (static_cast<double>(lattice) + 0.5) * resolution_m_;
}

CostToGo::CostToGo(const CostToGoConfig& config, std::size_t cells_per_side, double resolution_m)
    : config_(config),
      side_(cells_per_side),
      resolution_m_(resolution_m),
      step_(cells_per_side * cells_per_side * kAxes),
      step_seen_near_({cells_per_side, cells_per_side}, resolution_m, 0),
      slipped_({cells_per_side, cells_per_side}, resolution_m, 0),
      seen_traversable_({cells_per_side, cells_per_side}, resolution_m,
                        [] {
                          std::array<std::uint16_t, kAxes> none;
                          none.fill(kNotSeen);
                          return none;
                        }()),
      distance_(cells_per_side * cells_per_side, kInfinite),
      next_(cells_per_side * cells_per_side),
      previous_(cells_per_side * cells_per_side) {
  // Every distance in the queue lies within the edge seeds' spread plus one step of the
  // smallest, so that many buckets never wrap onto a live one.
  const double steepest = std::max(1 + config.cost_weight, config.unknown_factor) * kUnitsPerCell;
  const double spread = config.unknown_factor * kUnitsPerCell * std::numbers::sqrt2 * static_cast<double>(side_);
  buckets_.assign(static_cast<std::size_t>(spread + 2 * steepest) + 2, kNone);
}

bool CostToGo::wall_at(const WallGrid& walls, std::int64_t u, std::int64_t v) const noexcept {
  return walls.get({walls.lattice(centre_m(origin_[0] + u)), walls.lattice(centre_m(origin_[1] + v))}).cost == kCostLethal;
}

bool CostToGo::blocked(std::uint32_t cell) const noexcept {
  const std::uint16_t* steps = &step_[static_cast<std::size_t>(cell) * kAxes];
  return std::all_of(steps, steps + kAxes, [](std::uint16_t step) { return step == 0; });
}

std::uint32_t CostToGo::cell_at(double x_m, double y_m) const noexcept {
  const double u = std::floor(x_m / resolution_m_) - static_cast<double>(origin_[0]);
  const double v = std::floor(y_m / resolution_m_) - static_cast<double>(origin_[1]);
  const auto side = static_cast<double>(side_);
  if (!(u >= 0 && v >= 0 && u < side && v < side)) return kNone;
  return static_cast<std::uint32_t>(static_cast<std::size_t>(v) * side_ + static_cast<std::size_t>(u));
}

void CostToGo::link(std::uint32_t cell, std::uint32_t distance) noexcept {
  std::uint32_t& head = buckets_[distance % buckets_.size()];
  distance_[cell] = distance;
  next_[cell] = head;
  previous_[cell] = kNone;
  if (head != kNone) previous_[head] = cell;
  head = cell;
}

void CostToGo::unlink(std::uint32_t cell) noexcept {
  if (previous_[cell] != kNone) {
    next_[previous_[cell]] = next_[cell];
  } else {
    buckets_[distance_[cell] % buckets_.size()] = next_[cell];
  }
  if (next_[cell] != kNone) previous_[next_[cell]] = previous_[cell];
}

std::uint16_t CostToGo::traversable_step(std::uint8_t cost) const noexcept {
  return static_cast<std::uint16_t>(std::lround((1 + config_.cost_weight * cost / kCostMaxTraversable) * kUnitsPerCell));
}

void CostToGo::overlay(const NearView& near, const CostGrid& costs, const WallGrid& walls, std::uint16_t unknown) noexcept {
  const Costmap& map = near.costmap;
  const double c = std::cos(map.pose.yaw_rad), s = std::sin(map.pose.yaw_rad);
  const std::size_t turn = headings_turned(map.pose.yaw_rad);  // costmap -> odometry frame
  const double half = 0.5 * near.resolution_m * static_cast<double>(near.cells_per_side);
  const double inside = half - resolution_m_;  // a mid cell's samples all fall in the costmap
  const auto span = static_cast<std::int64_t>(std::ceil(half / resolution_m_)) + 1;
  const auto pu = static_cast<std::int64_t>(std::floor(map.pose.x_m / resolution_m_)) - origin_[0];
  const auto pv = static_cast<std::int64_t>(std::floor(map.pose.y_m / resolution_m_)) - origin_[1];
  const auto side = static_cast<std::int64_t>(side_);
  for (std::int64_t v = std::max<std::int64_t>(0, pv - span); v <= std::min(side - 1, pv + span); ++v) {
    for (std::int64_t u = std::max<std::int64_t>(0, pu - span); u <= std::min(side - 1, pu + span); ++u) {
      const double x = centre_m(origin_[0] + u) - map.pose.x_m, y = centre_m(origin_[1] + v) - map.pose.y_m;
      const double rx = c * x + s * y, ry = -s * x + c * y;  // the robot frame
      if (std::abs(rx) > inside || std::abs(ry) > inside) continue;
      // The fine cells under a 3 x 3 pattern across the mid cell, at every heading: the
      // best of them is the way through it (a gap the coarse footprint closes), and the
      // cell is blocked only where every one the short range saw is lethal.
      std::array<std::uint8_t, kAxes> best;
      best.fill(kCostUnknown);
      for (int j = -1; j <= 1; ++j) {
        for (int i = -1; i <= 1; ++i) {
          const double ox = rx + (c * i + s * j) * resolution_m_ / 3, oy = ry + (c * j - s * i) * resolution_m_ / 3;
          const auto fx = static_cast<std::size_t>((ox + half) / near.resolution_m);
          const auto fy = static_cast<std::size_t>((oy + half) / near.resolution_m);
          const CellCost* headings = &map.cells[(fy * near.cells_per_side + fx) * kHeadings];
          for (std::size_t h = 0; h < kHeadings; ++h) {
            // The costmap's heading h is the odometry frame's h + turn; lethal (254) is
            // below unknown (255), so the least is the best seen.
            std::uint8_t& b = best[(h + turn) % kAxes];
            b = std::min(b, headings[h].cost);
          }
        }
      }
      const CostGrid::Index at{origin_[0] + u, origin_[1] + v};
      const auto& coarse = costs.at(at);
      auto& remembered = seen_traversable_.at(at);
      for (std::size_t axis = 0; axis < kAxes; ++axis) {
        std::uint16_t& step = step_[static_cast<std::size_t>(v * side + u) * kAxes + axis];
        if (best[axis] == kCostUnknown) {
          // Hidden from the short range now — within its blind radius, a shadow, the far
          // side of a crest. The coarse layer's negatives still block (a rim, seen from
          // above, whatever the short range made of it from afar). Otherwise, where the
          // short range last saw the cell traversable, that stands: the coarse layer's
          // footprint, and the long range's metre voxels, close a gap the robot fits
          // through (a 1.4 m gap in 2 m walls for the Husky, 0.67 m wide, once the gap
          // was inside the blind radius). Where it never did, the coarse layer's step came
          // from grazing views and is no better than unknown, unless the long range sees
          // a wall there.
          const CellCost seen = along(coarse, axis);
          if ((seen.reasons & kReasonNegative) != 0) continue;
          if (remembered[axis] != kNotSeen) {
            step = remembered[axis];
          } else if (seen.cost == kCostLethal && !wall_at(walls, u, v)) {
            step = unknown;
          }
          continue;
        }
        step = best[axis] <= kCostMaxTraversable ? traversable_step(best[axis]) : std::uint16_t{0};
        remembered[axis] = step != 0 ? step : kNotSeen;
      }
    }
  }
}

void CostToGo::plan(const CostGrid& costs, const WallGrid& walls, const NearView* near, double goal_x_m,
                    double goal_y_m, double robot_x_m, double robot_y_m) noexcept {
  origin_ = costs.origin();
  const auto units = [](double per_cell) { return static_cast<std::uint16_t>(std::lround(per_cell * kUnitsPerCell)); };
  const std::uint16_t unknown = units(config_.unknown_factor), hardest = units(1 + config_.cost_weight);
  const double trusted_cells = config_.trusted_m / resolution_m_;
  const double robot_u = robot_x_m / resolution_m_ - static_cast<double>(origin_[0]) - 0.5;
  const double robot_v = robot_y_m / resolution_m_ - static_cast<double>(origin_[1]) - 0.5;
  const auto within = [&](std::size_t u, std::size_t v) {
    const double du = static_cast<double>(u) - robot_u, dv = static_cast<double>(v) - robot_v;
    return du * du + dv * dv <= trusted_cells * trusted_cells;
  };
  step_seen_near_.move_to(origin_);
  for (std::size_t v = 0; v < side_; ++v) {
    for (std::size_t u = 0; u < side_; ++u) {
      const CostGrid::Index at{origin_[0] + static_cast<std::int64_t>(u), origin_[1] + static_cast<std::int64_t>(v)};
      const auto& headings = costs.at(at);
      const CellCost worst = worst_of(headings);
      const bool step_now = worst.cost == kCostLethal && (worst.reasons & kReasonStep) != 0;
      std::uint8_t& seen_near = step_seen_near_.at(at);
      const bool close_by = within(u, v);
      if (close_by) seen_near = step_now ? 1 : 0;
      const bool trusted = close_by || (seen_near != 0 && step_now);
      // Beyond trusted_m only the long range's walls block (see the header).
      const bool far_wall = !trusted && worst.cost == kCostLethal &&
                            wall_at(walls, static_cast<std::int64_t>(u), static_cast<std::int64_t>(v));
      for (std::size_t axis = 0; axis < kAxes; ++axis) {
        const CellCost c = along(headings, axis);
        std::uint16_t& step = step_[(v * side_ + u) * kAxes + axis];
        if (c.cost == kCostLethal) {
          const bool blocks = trusted ? (c.reasons & ~(kReasonRoughness | kReasonSlope)) != 0 : far_wall;
          step = blocks ? 0 : hardest;
        } else if (c.cost == kCostUnknown) {
          // A rim, a hole or a shadow near the robot: the local planner will not enter it.
          step = (c.reasons & kReasonNegative) != 0 && trusted ? 0 : unknown;
        } else {
          step = traversable_step(c.cost);
        }
      }
    }
  }
  seen_traversable_.move_to(origin_);
  if (near != nullptr) overlay(*near, costs, walls, unknown);
  slipped_.move_to(origin_);
  const std::uint16_t slippery = units(config_.slip_factor);
  for (std::size_t cell = 0; cell < side_ * side_; ++cell) {
    const CostGrid::Index at{origin_[0] + static_cast<std::int64_t>(cell % side_),
                             origin_[1] + static_cast<std::int64_t>(cell / side_)};
    if (slipped_.at(at) == 0) continue;
    for (std::size_t axis = 0; axis < kAxes; ++axis) {
      std::uint16_t& step = step_[cell * kAxes + axis];
      if (step != 0) step = std::max(step, slippery);
    }
  }
  const std::uint32_t robot = cell_at(robot_x_m, robot_y_m);
  if (robot != kNone) {
    const auto reach = static_cast<std::int64_t>(std::ceil(config_.free_radius_m / resolution_m_));
    const auto ru = static_cast<std::int64_t>(robot % side_), rv = static_cast<std::int64_t>(robot / side_);
    const auto last = static_cast<std::int64_t>(side_) - 1;
    for (std::int64_t v = std::max<std::int64_t>(0, rv - reach); v <= std::min(last, rv + reach); ++v) {
      for (std::int64_t u = std::max<std::int64_t>(0, ru - reach); u <= std::min(last, ru + reach); ++u) {
        if ((u - ru) * (u - ru) + (v - rv) * (v - rv) > reach * reach) continue;
        for (std::size_t axis = 0; axis < kAxes; ++axis) {
          std::uint16_t& step = step_[(static_cast<std::size_t>(v) * side_ + static_cast<std::size_t>(u)) * kAxes + axis];
          if (step == 0 && !wall_at(walls, u, v)) step = hardest;
        }
      }
    }
  }

  std::fill(distance_.begin(), distance_.end(), kInfinite);
  std::fill(buckets_.begin(), buckets_.end(), kNone);
  std::size_t queued = 0;
  std::uint32_t current = kInfinite;
  const auto seed = [&](std::uint32_t cell, std::uint32_t d) {
    link(cell, d);
    ++queued;
    current = std::min(current, d);
  };
  // The goal, and every edge cell at the unknown rate on to it: beyond the window nothing
  // is known, so a way may leave it and come back (a tunnel that turns outside it).
  const std::uint32_t goal = cell_at(goal_x_m, goal_y_m);
  goal_in_window_ = goal != kNone;
  for (std::size_t v = 0; v < side_; ++v) {
    for (std::size_t u = 0; u < side_; ++u) {
      if (u != 0 && v != 0 && u != side_ - 1 && v != side_ - 1) continue;
      const auto cell = static_cast<std::uint32_t>(v * side_ + u);
      if (blocked(cell) || cell == goal) continue;
      const double x = centre_m(origin_[0] + static_cast<std::int64_t>(u));
      const double y = centre_m(origin_[1] + static_cast<std::int64_t>(v));
      const double cells_on = std::hypot(goal_x_m - x, goal_y_m - y) / resolution_m_;
      seed(cell, static_cast<std::uint32_t>(std::lround(config_.unknown_factor * kUnitsPerCell * cells_on)));
    }
  }
  if (goal_in_window_) {
    if (distance_[goal] != kInfinite) {
      unlink(goal);
      --queued;
    }
    seed(goal, 0);  // even on a lethal cell: the way leads up to it
  }

  const auto reach_units = static_cast<std::uint32_t>(std::max<double>(hardest, unknown) * config_.reach_m / resolution_m_);
  std::uint32_t stop_after = kInfinite;
  settled_ = 0;
  const auto side = static_cast<std::int64_t>(side_);
  while (queued > 0 && current <= stop_after) {
    std::uint32_t cell = buckets_[current % buckets_.size()];
    if (cell == kNone) {
      ++current;
      continue;
    }
    unlink(cell);
    --queued;
    ++settled_;
    if (cell == robot) stop_after = current + reach_units;
    const auto u = static_cast<std::int64_t>(cell % side_), v = static_cast<std::int64_t>(cell / side_);
    for (std::int64_t dv = -1; dv <= 1; ++dv) {
      for (std::int64_t du = -1; du <= 1; ++du) {
        if ((du == 0 && dv == 0) || u + du < 0 || v + dv < 0 || u + du >= side || v + dv >= side) continue;
        const auto n = static_cast<std::uint32_t>((v + dv) * side + u + du);
        // The robot crosses n along the move, at the move's heading (either way round).
        const std::size_t axis = dv == 0 ? 0 : du == 0 ? 2 : du == dv ? 1 : 3;
        std::uint32_t cost = step_[n * kAxes + axis];
        if (cost == 0) continue;
        if (du != 0 && dv != 0) {
          // No cutting a blocked corner.
          if (step_[static_cast<std::size_t>(v * side + u + du) * kAxes + axis] == 0 ||
              step_[static_cast<std::size_t>((v + dv) * side + u) * kAxes + axis] == 0) {
            continue;
          }
          cost = diagonal(cost);
        }
        const std::uint32_t d = current + cost;
        if (d >= distance_[n]) continue;
        if (distance_[n] != kInfinite) unlink(n);  // queued: settled cells are never nearer
        else ++queued;
        link(n, d);
      }
    }
  }
}

double CostToGo::at(double x_m, double y_m) const noexcept {
  const double fx = x_m / resolution_m_ - static_cast<double>(origin_[0]) - 0.5;
  const double fy = y_m / resolution_m_ - static_cast<double>(origin_[1]) - 0.5;
  const auto side = static_cast<double>(side_);
  if (!(fx > -0.5 && fy > -0.5 && fx < side - 0.5 && fy < side - 0.5)) return std::numeric_limits<double>::infinity();
  const double u0 = std::floor(fx), v0 = std::floor(fy), tu = fx - u0, tv = fy - v0;
  const auto value = [&](double u, double v) {
    if (u < 0 || v < 0 || u >= side || v >= side) return kInfinite;
    return distance_[static_cast<std::size_t>(v) * side_ + static_cast<std::size_t>(u)];
  };
  const std::uint32_t corners[4] = {value(u0, v0), value(u0 + 1, v0), value(u0, v0 + 1), value(u0 + 1, v0 + 1)};
  const double to_metres = resolution_m_ / kUnitsPerCell;
  if (std::find(std::begin(corners), std::end(corners), kInfinite) != std::end(corners)) {
    // Near a wall or the window's edge: the nearest cell alone — or, where the search did
    // not reach it, the best the search reached within kNearbyCells, plus the way there
    // at the unknown rate. A primitive the short range has just found safe may end where
    // the coarse layer calls the ground blocked (a gap narrower than its cells); the way
    // on from there is through the cells beside it.
    const double nu = std::round(fx), nv = std::round(fy);
    const std::uint32_t nearest = value(nu, nv);
    if (nearest != kInfinite) return nearest * to_metres;
    double best = std::numeric_limits<double>::infinity();
    for (int dv = -kNearbyCells; dv <= kNearbyCells; ++dv) {
      for (int du = -kNearbyCells; du <= kNearbyCells; ++du) {
        const std::uint32_t d = value(nu + du, nv + dv);
        if (d == kInfinite) continue;
        best = std::min(best, d * to_metres + config_.unknown_factor * resolution_m_ * std::hypot(du, dv));
      }
    }
    return best;
  }
  const double bottom = (1 - tu) * corners[0] + tu * corners[1], top = (1 - tu) * corners[2] + tu * corners[3];
  return ((1 - tv) * bottom + tv * top) * to_metres;
}

std::size_t CostToGo::path(double x_m, double y_m, std::span<Pose2D> out) const noexcept {
  std::uint32_t cell = cell_at(x_m, y_m);
  std::size_t count = 0;
  const auto side = static_cast<std::int64_t>(side_);
  while (cell != kNone && distance_[cell] != kInfinite && count < out.size()) {
    const auto u = static_cast<std::int64_t>(cell % side_), v = static_cast<std::int64_t>(cell / side_);
    out[count++] = {centre_m(origin_[0] + u), centre_m(origin_[1] + v), 0};
    std::uint32_t best = cell;
    for (std::int64_t dv = -1; dv <= 1; ++dv) {
      for (std::int64_t du = -1; du <= 1; ++du) {
        if (u + du < 0 || v + dv < 0 || u + du >= side || v + dv >= side) continue;
        const auto n = static_cast<std::uint32_t>((v + dv) * side + u + du);
        if (distance_[n] < distance_[best]) best = n;
      }
    }
    if (best == cell) break;  // the goal, or an edge cell the goal lies beyond
    cell = best;
  }
  return count;
}

void CostToGo::mark_slip(double x_m, double y_m) noexcept {
  const double radius_m = config_.slip_mark_m;
  const auto reach = static_cast<std::int64_t>(std::ceil(radius_m / resolution_m_));
  const std::int64_t cu = slipped_.lattice(x_m), cv = slipped_.lattice(y_m);
  for (std::int64_t dv = -reach; dv <= reach; ++dv) {
    for (std::int64_t du = -reach; du <= reach; ++du) {
      const CostGrid::Index at{cu + du, cv + dv};
      const double dx = (static_cast<double>(at[0]) + 0.5) * resolution_m_ - x_m;
      const double dy = (static_cast<double>(at[1]) + 0.5) * resolution_m_ - y_m;
      if (slipped_.contains(at) && dx * dx + dy * dy <= radius_m * radius_m) slipped_.at(at) = 1;
    }
  }
}

bool CostToGo::slipped_at(double x_m, double y_m) const noexcept {
  return slipped_.get({slipped_.lattice(x_m), slipped_.lattice(y_m)}) != 0;
}

}  // namespace talus::nav
