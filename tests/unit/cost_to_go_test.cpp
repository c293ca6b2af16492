// The mid-range planner's cost to go: distances on open ground, detours round walls,
// goals beyond the window, the robot's own cell, and no allocation per plan.
#include "nav/cost_to_go.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "rt/allocation_counter.hpp"

namespace {

using talus::nav::CellCost;
using talus::nav::Costmap;
using talus::nav::CostToGo;
using talus::nav::CostToGoConfig;
using talus::nav::kCostLethal;
using talus::nav::kCostUnknown;
using talus::nav::kHeadings;
using talus::nav::kReasonNegative;
using talus::nav::kReasonRoughness;
using talus::nav::kReasonSlope;
using talus::nav::kReasonStep;
using talus::nav::Pose2D;

constexpr std::size_t kSide = 200;  // 50 m at 0.25 m
constexpr double kRes = 0.25;

struct Field {
  CostToGo::CostGrid grid{{kSide, kSide}, kRes, {}};
  CostToGo::WallGrid walls{{64, 64}, 1.0, {}};  // the long range's: nothing seen
  Field() {
    grid.centre_on({0.0, 0.0});  // cells -100 .. 99: the window spans [-25, 25) m
    walls.centre_on({0.0, 0.0});
    fill(-25, -25, 25, 25, 0);
  }
  // Every cell whose centre lies in [x0, x1) x [y0, y1), at every heading (lethal for a step).
  void fill(double x0, double y0, double x1, double y1, std::uint8_t cost) {
    for (auto iy = grid.lattice(y0); iy < grid.lattice(y1); ++iy) {
      for (auto ix = grid.lattice(x0); ix < grid.lattice(x1); ++ix) {
        if (!grid.contains({ix, iy})) continue;
        auto& cell = grid.at({ix, iy});
        cell.fill(CellCost{cost, cost == kCostLethal ? std::uint8_t{kReasonStep} : std::uint8_t{0}});
      }
    }
  }
};

CostToGoConfig config() {
  CostToGoConfig c;
  c.reach_m = 100;    // settle the whole window
  c.trusted_m = 100;  // and trust all of it
  return c;
}

TEST(CostToGo, OpenGroundIsTheDistance) {
  Field f;
  CostToGo planner(config(), kSide, kRes);
  planner.plan(f.grid, f.walls, nullptr, 10.125, 0.125, 0.125, 0.125);
  EXPECT_TRUE(planner.goal_in_window());
  // 40 straight cells of 0.25 m.
  EXPECT_NEAR(planner.at(0.125, 0.125), 10.0, 1e-9);
  // Octile distance: 30 straight and 10 diagonal steps (141 units to a straight step's 100).
  EXPECT_NEAR(planner.at(0.125, 2.625), (30 + 10 * 1.41) * kRes, 1e-9);
  EXPECT_NEAR(planner.at(10.125, 0.125), 0.0, 1e-9);
  // Between cell centres: linear along a straight line.
  EXPECT_NEAR(planner.at(0.25, 0.125), 10.0 - 0.125, 1e-9);
}

TEST(CostToGo, CostlyGroundCostsMore) {
  Field f;
  f.fill(2, -25, 8, 25, 126);  // half the worst traversable cost: 1 + 2 * 0.5 per metre
  CostToGo planner(config(), kSide, kRes);
  planner.plan(f.grid, f.walls, nullptr, 10.125, 0.125, 0.125, 0.125);
  EXPECT_NEAR(planner.at(0.125, 0.125), 4.0 + 6.0 * 2.0, 1e-9);
}

TEST(CostToGo, WayLeadsRoundAWallThroughItsGap) {
  Field f;
  f.fill(5, -25, 5.5, 25, kCostLethal);  // a wall across the window ...
  f.fill(5, 10, 5.5, 12, 0);             // ... with a 2 m gap at y = 10 to 12
  CostToGo planner(config(), kSide, kRes);
  planner.plan(f.grid, f.walls, nullptr, 10.125, 0.125, 0.125, 0.125);
  const double straight = 10.0, detour = 2 * std::hypot(5.0, 10.0);
  EXPECT_GT(planner.at(0.125, 0.125), detour * 0.95);
  EXPECT_LT(planner.at(0.125, 0.125), detour * 1.1);
  EXPECT_GT(planner.at(0.125, 0.125), straight * 2);
  std::array<Pose2D, 400> path{};
  const std::size_t n = planner.path(0.125, 0.125, path);
  ASSERT_GT(n, 40u);
  EXPECT_NEAR(path[n - 1].x_m, 10.125, 1e-9);
  EXPECT_NEAR(path[n - 1].y_m, 0.125, 1e-9);
  bool through_gap = false;
  for (std::size_t i = 0; i < n; ++i) {
    const auto& headings = f.grid.get({f.grid.lattice(path[i].x_m), f.grid.lattice(path[i].y_m)});
    EXPECT_NE(headings[0].cost, kCostLethal) << "point " << i;
    through_gap = through_gap || (path[i].x_m > 5 && path[i].x_m < 5.5 && path[i].y_m > 10 && path[i].y_m < 12);
  }
  EXPECT_TRUE(through_gap);
}

TEST(CostToGo, GroundLethalForRoughnessOrSlopeAloneCostsTheMostAndIsCrossed) {
  Field f;
  f.fill(5, -25, 5.5, 25, 0);
  for (auto iy = f.grid.lattice(-25.0); iy < f.grid.lattice(25.0); ++iy) {
    for (auto ix = f.grid.lattice(5.0); ix < f.grid.lattice(5.5); ++ix) {
      f.grid.at({ix, iy}).fill(CellCost{kCostLethal, static_cast<std::uint8_t>(kReasonRoughness | kReasonSlope)});
    }
  }
  CostToGo planner(config(), kSide, kRes);
  planner.plan(f.grid, f.walls, nullptr, 10.125, 0.125, 0.125, 0.125);
  // Two cells at 1 + 2 per metre instead of 1: 10 m + 2 x 0.25 x 2.
  EXPECT_NEAR(planner.at(0.125, 0.125), 11.0, 1e-9);
}

// A wall across the way with a gap the robot fits through only lengthwise: its cells are
// free at headings 0 and 4 (along x) and lethal at the others. A move costs a cell at its
// own heading, so the way leads straight through.
TEST(CostToGo, AGapPassableOnlyLengthwiseIsCrossedLengthwise) {
  Field f;
  f.fill(5, -25, 5.5, 25, kCostLethal);
  for (auto iy = f.grid.lattice(-0.25); iy < f.grid.lattice(0.25); ++iy) {
    for (auto ix = f.grid.lattice(5.0); ix < f.grid.lattice(5.5); ++ix) {
      auto& cell = f.grid.at({ix, iy});
      cell[0] = cell[4] = CellCost{0, 0};
    }
  }
  CostToGo planner(config(), kSide, kRes);
  planner.plan(f.grid, f.walls, nullptr, 10.125, 0.125, 0.125, 0.125);
  EXPECT_NEAR(planner.at(0.125, 0.125), 10.0, 1e-9);

  // Free only along y, the same cells do not let the robot through along x: the way
  // leads out of the window and round.
  for (auto iy = f.grid.lattice(-0.25); iy < f.grid.lattice(0.25); ++iy) {
    for (auto ix = f.grid.lattice(5.0); ix < f.grid.lattice(5.5); ++ix) {
      auto& cell = f.grid.at({ix, iy});
      cell.fill(CellCost{kCostLethal, kReasonStep});
      cell[2] = cell[6] = CellCost{0, 0};
    }
  }
  planner.plan(f.grid, f.walls, nullptr, 10.125, 0.125, 0.125, 0.125);
  EXPECT_GT(planner.at(0.125, 0.125), 40.0);
}

// A primitive the short range found safe may end in a cell the coarse layer blocks: the
// cost to go there is the best reached cell within two, plus the way to it at the
// unknown rate; deeper inside, none.
TEST(CostToGo, ABlockedCellReadsFromTheReachedCellsBesideIt) {
  Field f;
  f.fill(5, -5, 7, 5, kCostLethal);  // a block 2 m thick, 10 m wide: the way leads round
  CostToGo planner(config(), kSide, kRes);
  planner.plan(f.grid, f.walls, nullptr, 10.125, 0.125, 0.125, 0.125);
  // The reached cells are those west of x = 5 (cell centres at 4.875 and 4.625 here).
  const auto from_beside = [&](double x, double y) {
    double best = std::numeric_limits<double>::infinity();
    for (int dv = -2; dv <= 2; ++dv) {
      for (int du = -2; du <= 2; ++du) {
        const double nx = x + 0.25 * du, ny = y + 0.25 * dv;
        if (nx < 5.0) best = std::min(best, planner.at(nx, ny) + 1.5 * 0.25 * std::hypot(du, dv));
      }
    }
    return best;
  };
  ASSERT_TRUE(std::isfinite(planner.at(4.875, 0.125)));
  EXPECT_NEAR(planner.at(5.125, 0.125), from_beside(5.125, 0.125), 1e-9);
  EXPECT_NEAR(planner.at(5.375, 0.125), from_beside(5.375, 0.125), 1e-9);
  EXPECT_GT(planner.at(5.375, 0.125), planner.at(5.125, 0.125));
  EXPECT_EQ(planner.at(5.625, 0.125), std::numeric_limits<double>::infinity());  // three cells in
}

// The short range's fused costmap (0.1 m, 20 m a side) about the robot at (0.125, 0.125),
// every entry `cost`, and `band` for the cells whose centres lie in x [5, 5.5).
Costmap near_costmap(std::uint8_t cost, std::uint8_t band) {
  Costmap c;
  c.pose = {0.125, 0.125, 0, 0, 0};
  c.cells.resize(200 * 200 * kHeadings);
  for (std::size_t cy = 0; cy < 200; ++cy) {
    for (std::size_t cx = 0; cx < 200; ++cx) {
      const double x = 0.125 + (static_cast<double>(cx) + 0.5) * 0.1 - 10;
      const std::uint8_t here = x >= 5.0 && x < 5.5 ? band : cost;
      for (std::size_t h = 0; h < kHeadings; ++h) c.cells[(cy * 200 + cx) * kHeadings + h] = CellCost{here, 0};
    }
  }
  return c;
}

// Where the short range has seen a cell, its verdict replaces the mid range's; where it has
// not, within its view, the mid range's step is a guess from grazing views (the far side of
// a crest) and costs the unknown rate — but its negatives still block.
TEST(CostToGo, TheShortRangeJudgesWhatItSees) {
  Field f;
  f.fill(5, -25, 5.5, 25, kCostLethal);  // a step across the way, in the mid range only
  const auto plan_with = [&](const Costmap& costmap) {
    CostToGo planner(config(), kSide, kRes);  // fresh: remembering nothing the short range saw
    const CostToGo::NearView near{costmap, 200, 0.1};
    planner.plan(f.grid, f.walls, &near, 10.125, 0.125, 0.125, 0.125);
    return planner.at(0.125, 0.125);
  };
  // Seen free: straight through.
  EXPECT_NEAR(plan_with(near_costmap(0, 0)), 10.0, 1e-9);
  // Not seen: through at the unknown rate, 0.5 m of it.
  EXPECT_NEAR(plan_with(near_costmap(0, kCostUnknown)), 10.0 + 0.5 * 0.5, 1e-9);
  // Seen lethal: out of the window and round.
  EXPECT_GT(plan_with(near_costmap(0, kCostLethal)), 40.0);
  // A negative the short range does not see keeps blocking.
  for (auto iy = f.grid.lattice(-25.0); iy < f.grid.lattice(25.0); ++iy) {
    for (auto ix = f.grid.lattice(5.0); ix < f.grid.lattice(5.5); ++ix) f.grid.at({ix, iy}).fill(CellCost{kCostLethal, kReasonNegative});
  }
  EXPECT_GT(plan_with(near_costmap(0, kCostUnknown)), 40.0);
}

// A gap the robot fits through in a wall the long range sees, closed in the mid range (its
// coarse footprint): seen traversable by the short range, it stays open once the short
// range no longer sees it (within its blind radius, say), until the short range sees it
// lethal, or the maps are cleared, or where the mid range sees a negative.
TEST(CostToGo, WhatTheShortRangeLastSawTraversableStaysOpenWhenItNoLongerSeesIt) {
  Field f;
  f.fill(5, -25, 5.5, 25, kCostLethal);
  for (auto iy = f.walls.lattice(-25.0); iy < f.walls.lattice(25.0); ++iy) f.walls.at({5, iy}) = CellCost{kCostLethal, kReasonStep};
  CostToGo planner(config(), kSide, kRes);
  const auto plan_with = [&](const Costmap& costmap) {
    const CostToGo::NearView near{costmap, 200, 0.1};
    planner.plan(f.grid, f.walls, &near, 10.125, 0.125, 0.125, 0.125);
    return planner.at(0.125, 0.125);
  };
  const Costmap unseen = near_costmap(0, kCostUnknown);
  EXPECT_GT(plan_with(unseen), 40.0);                     // never seen: the wall's, out and round
  EXPECT_NEAR(plan_with(near_costmap(0, 0)), 10.0, 1e-9);  // seen traversable: through
  EXPECT_NEAR(plan_with(unseen), 10.0, 1e-9);              // no longer seen: still through
  EXPECT_GT(plan_with(near_costmap(0, kCostLethal)), 40.0);  // seen lethal since
  EXPECT_GT(plan_with(unseen), 40.0);                      // unseen again: the wall's
  plan_with(near_costmap(0, 0));
  planner.forget();
  EXPECT_GT(plan_with(unseen), 40.0);  // the maps cleared
  // The mid range's negatives block whatever the short range made of the ground from afar.
  EXPECT_NEAR(plan_with(near_costmap(0, 0)), 10.0, 1e-9);
  for (auto iy = f.grid.lattice(-25.0); iy < f.grid.lattice(25.0); ++iy) {
    for (auto ix = f.grid.lattice(5.0); ix < f.grid.lattice(5.5); ++ix) f.grid.at({ix, iy}).fill(CellCost{kCostLethal, kReasonNegative});
  }
  EXPECT_GT(plan_with(unseen), 40.0);
}

// A tunnel's wall 1.25 m beside the robot, where the short range's ring has no return
// (its beams passed over it): no grazing view, as the long range sees a wall there, so the
// mid range's steps stay shut — also within the free radius. Opened, they led the way to
// the goal through the wall into the unseen rock behind.
TEST(CostToGo, WhereTheLongRangeSeesAWallTheMidRangesStepsStayShut) {
  Field f;
  f.fill(1.25, -25, 1.75, 25, kCostLethal);
  // The short range sees the wall, except within 2 m of the robot, where it sees nothing.
  Costmap blind = near_costmap(0, 0);
  for (std::size_t cy = 0; cy < 200; ++cy) {
    for (std::size_t cx = 0; cx < 200; ++cx) {
      const double x = (static_cast<double>(cx) + 0.5) * 0.1 - 10, y = (static_cast<double>(cy) + 0.5) * 0.1 - 10;
      const bool wall = x + 0.125 >= 1.25 && x + 0.125 < 1.75;
      const CellCost seen = std::hypot(x, y) < 2.0 ? CellCost{kCostUnknown, 0}
                            : wall                  ? CellCost{kCostLethal, kReasonStep}
                                                    : CellCost{0, 0};
      for (std::size_t h = 0; h < kHeadings; ++h) blind.cells[(cy * 200 + cx) * kHeadings + h] = seen;
    }
  }
  const CostToGo::NearView near{blind, 200, 0.1};
  CostToGoConfig c = config();
  c.free_radius_m = 1.5;  // reaching across the wall
  CostToGo planner(c, kSide, kRes);
  // Taken for a grazing view, the wall's unseen part costs the unknown rate.
  planner.plan(f.grid, f.walls, &near, 10.125, 0.125, 0.125, 0.125);
  EXPECT_NEAR(planner.at(0.125, 0.125), 10.0 + 0.5 * 0.5, 1e-9);
  // With the long range's wall there (its 1 m cells from x = 1 to 2): out of the window and round.
  for (auto iy = f.walls.lattice(-25.0); iy < f.walls.lattice(25.0); ++iy) f.walls.at({1, iy}) = CellCost{kCostLethal, kReasonStep};
  planner.plan(f.grid, f.walls, &near, 10.125, 0.125, 0.125, 0.125);
  EXPECT_GT(planner.at(0.125, 0.125), 40.0);
}

// A step across the way 15 m out, two cells thick: beyond trusted_m (10 m) of the robot
// the mid range's lethal cells only cost the most, unless the long range sees a wall there.
TEST(CostToGo, FarLethalCellsBlockOnlyWhereTheLongRangeSeesAWall) {
  Field f;
  f.fill(15, -25, 15.5, 25, kCostLethal);
  CostToGoConfig c = config();
  c.trusted_m = 10;
  CostToGo planner(c, kSide, kRes);
  planner.plan(f.grid, f.walls, nullptr, 20.125, 0.125, 0.125, 0.125);
  // 20 m, two cells of them at 1 + 2 per metre.
  EXPECT_NEAR(planner.at(0.125, 0.125), 21.0, 1e-9);

  // With the wall seen, the step blocks as if it were near: the way leads out through the
  // window's edge and round.
  for (auto iy = f.walls.lattice(-25.0); iy < f.walls.lattice(25.0); ++iy) {
    f.walls.at({15, iy}) = CellCost{kCostLethal, kReasonStep};
  }
  planner.plan(f.grid, f.walls, nullptr, 20.125, 0.125, 0.125, 0.125);
  CostToGo trusting(config(), kSide, kRes);
  trusting.plan(f.grid, Field{}.walls, nullptr, 20.125, 0.125, 0.125, 0.125);
  EXPECT_DOUBLE_EQ(planner.at(0.125, 0.125), trusting.at(0.125, 0.125));
  EXPECT_GT(planner.at(0.125, 0.125), 40.0);
}

// The same step, judged from within trusted_m — the robot driving along it 7 m away —
// stays shut when the robot is back 15 m away, for as long as the mid range calls it a
// step, with no wall seen by the long range (its grid has gaps); once the mid range calls
// it ground, the memory does not hold it shut.
TEST(CostToGo, AStepSeenFromNearStaysShutOnceTheRobotIsFar) {
  Field f;
  f.fill(15, -25, 15.5, 25, kCostLethal);
  CostToGoConfig c = config();
  c.trusted_m = 10;
  CostToGo planner(c, kSide, kRes);
  for (double y = -24.875; y < 25; y += 5) planner.plan(f.grid, f.walls, nullptr, 20.125, 0.125, 8.125, y);
  planner.plan(f.grid, f.walls, nullptr, 20.125, 0.125, 0.125, 0.125);  // 15 m from it
  CostToGo trusting(config(), kSide, kRes);
  trusting.plan(f.grid, f.walls, nullptr, 20.125, 0.125, 0.125, 0.125);
  EXPECT_DOUBLE_EQ(planner.at(0.125, 0.125), trusting.at(0.125, 0.125));
  // Ground now: the straight way, at once.
  f.fill(15, -25, 15.5, 25, 0);
  planner.plan(f.grid, f.walls, nullptr, 20.125, 0.125, 0.125, 0.125);
  EXPECT_NEAR(planner.at(0.125, 0.125), 20.0, 1e-9);
}

TEST(CostToGo, GoalBeyondTheWindowIsReachedThroughItsEdge) {
  Field f;
  CostToGo planner(config(), kSide, kRes);
  planner.plan(f.grid, f.walls, nullptr, 100.0, 0.125, 0.125, 0.125);
  EXPECT_FALSE(planner.goal_in_window());
  // To the edge cell's centre at x = 24.875 on seen ground, then 75.125 m at the unknown rate.
  EXPECT_NEAR(planner.at(0.125, 0.125), 24.75 + 1.5 * 75.125, 0.01);
}

TEST(CostToGo, UnseenGroundCostsTheUnknownRate) {
  const Field f;
  CostToGo::CostGrid unknown{{kSide, kSide}, kRes, {}};
  unknown.centre_on({0.0, 0.0});
  CostToGo planner(config(), kSide, kRes);
  planner.plan(unknown, f.walls, nullptr, 10.125, 0.125, 0.125, 0.125);
  EXPECT_NEAR(planner.at(0.125, 0.125), 1.5 * 10.0, 1e-9);
}

TEST(CostToGo, RobotOnALethalCellStillHasAWay) {
  Field f;
  f.fill(-0.5, -0.5, 0.5, 0.5, kCostLethal);  // the coarse layer calls the robot's own place lethal
  CostToGo planner(config(), kSide, kRes);
  planner.plan(f.grid, f.walls, nullptr, 10.125, 0.125, 0.125, 0.125);
  EXPECT_TRUE(std::isfinite(planner.at(0.125, 0.125)));
}

TEST(CostToGo, WalledInGoalIsApproachedFromBeyondTheWindow) {
  Field f;
  f.fill(8, -2, 12, 2, kCostLethal);
  f.fill(9, -1, 11, 1, 0);  // a pocket round the goal, walled in within the window
  CostToGo planner(config(), kSide, kRes);
  planner.plan(f.grid, f.walls, nullptr, 10.125, 0.125, 0.125, 0.125);
  // Nothing inside the window leads there; what lies beyond it is unknown: out through the
  // east edge (x = 24.875, the nearest to the goal), round the pocket's wall on the way,
  // and back to the goal at the unknown rate.
  const double edge = 24.75 + 1.5 * (24.875 - 10.125);
  EXPECT_GT(planner.at(0.125, 0.125), edge);
  EXPECT_LT(planner.at(0.125, 0.125), 1.05 * edge);
}

TEST(CostToGo, WalledInRobotHasNoWay) {
  Field f;
  f.fill(-3, -3, 3, 3, kCostLethal);
  f.fill(-2, -2, 2, 2, 0);  // the robot's pocket, beyond the free radius
  CostToGo planner(config(), kSide, kRes);
  planner.plan(f.grid, f.walls, nullptr, 10.125, 0.125, 0.125, 0.125);
  EXPECT_EQ(planner.at(0.125, 0.125), std::numeric_limits<double>::infinity());
  std::array<Pose2D, 8> path{};
  EXPECT_EQ(planner.path(0.125, 0.125, path), 0u);
}

TEST(CostToGo, StopsOnceTheRobotsSurroundingsAreSettled) {
  Field f;
  CostToGoConfig c = config();
  c.reach_m = 5;
  CostToGo near(c, kSide, kRes), whole(config(), kSide, kRes);
  near.plan(f.grid, f.walls, nullptr, 10.125, 0.125, 0.125, 0.125);
  whole.plan(f.grid, f.walls, nullptr, 10.125, 0.125, 0.125, 0.125);
  EXPECT_LT(near.cells_settled(), whole.cells_settled());
  EXPECT_EQ(whole.cells_settled(), kSide * kSide);
  // What the local planner reads is the same.
  for (double x = -4; x <= 4; x += 0.5) {
    for (double y = -4; y <= 4; y += 0.5) EXPECT_DOUBLE_EQ(near.at(x, y), whole.at(x, y)) << x << ", " << y;
  }
}

TEST(CostToGo, PlanningAllocatesNothing) {
  Field f;
  f.fill(5, -25, 5.5, 25, kCostLethal);
  CostToGo planner(config(), kSide, kRes);
  const std::uint64_t before = talus::rt::allocation_counter::count();
  talus::rt::allocation_counter::arm();
  planner.plan(f.grid, f.walls, nullptr, 10.125, 0.125, 0.125, 0.125);
  planner.plan(f.grid, f.walls, nullptr, 100.0, 40.0, 0.125, 0.125);
  talus::rt::allocation_counter::disarm();
  EXPECT_EQ(talus::rt::allocation_counter::count(), before);
}

}  // namespace
