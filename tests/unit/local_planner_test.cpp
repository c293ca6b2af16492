// Local primitive selection on hand-made costmaps: progress, the acceleration limit,
// walls, the risk posture, and the explicit stops.
#include "nav/local_planner.hpp"

#include <gtest/gtest.h>

#include "../support/husky_primitives.hpp"

#include <cmath>
#include <numbers>

#include "rt/allocation_counter.hpp"

namespace {

using namespace talus::nav;

constexpr std::size_t kSide = 200;
constexpr double kRes = 0.1;

MotionPrimitiveConfig husky() { return talus::testing::husky_primitives(); }

// A short-range costmap at `pose`, every cell and heading `cost`.
Costmap costmap(std::uint8_t cost, const CostmapPose& pose = {}) {
  Costmap c;
  c.pose = pose;
  c.sequence = 7;
  c.cells.assign(kSide * kSide * kHeadings, CellCost{cost, cost == kCostUnknown ? std::uint8_t{kReasonUnknown} : std::uint8_t{0}});
  return c;
}

// The robot on a cell centre of the 0.25 m cost to go.
constexpr CostmapPose kOnACentre{0.125, 0.125, 0, 0, 0};

// Cells of the robot frame whose centres lie in [x0, x1) x [y0, y1), at every heading.
void fill(Costmap& c, double x0, double y0, double x1, double y1, std::uint8_t cost) {
  for (std::size_t cy = 0; cy < kSide; ++cy) {
    for (std::size_t cx = 0; cx < kSide; ++cx) {
      const double x = (static_cast<double>(cx) + 0.5) * kRes - 10, y = (static_cast<double>(cy) + 0.5) * kRes - 10;
      if (x < x0 || x >= x1 || y < y0 || y >= y1) continue;
      for (std::size_t h = 0; h < kHeadings; ++h) c.cells[(cy * kSide + cx) * kHeadings + h] = {cost, cost == kCostUnknown ? std::uint8_t{kReasonUnknown} : std::uint8_t{kReasonStep}};
    }
  }
}

// The cost to go toward (gx, gy) over open, seen ground (0.25 m cells, 50 m), with a
// lethal rectangle [x0, x1) x [y0, y1) where given.
struct ToGo {
  CostToGo::CostGrid grid{{200, 200}, 0.25, {}};
  CostToGo::WallGrid walls{{1, 1}, 1.0, {}};  // the long range saw nothing
  CostToGo planner{CostToGoConfig{}, 200, 0.25};
  ToGo(double gx, double gy, double x0 = 0, double y0 = 0, double x1 = 0, double y1 = 0) {
    grid.centre_on({0.0, 0.0});
    for (auto iy = grid.origin()[1]; iy < grid.origin()[1] + 200; ++iy) {
      for (auto ix = grid.origin()[0]; ix < grid.origin()[0] + 200; ++ix) {
        const bool wall = ix >= grid.lattice(x0) && ix < grid.lattice(x1) && iy >= grid.lattice(y0) && iy < grid.lattice(y1);
        grid.at({ix, iy}).fill(wall ? CellCost{kCostLethal, kReasonStep} : CellCost{0, 0});
      }
    }
    planner.plan(grid, walls, nullptr, gx, gy, 0.0, 0.0);
  }
};

struct Planner {
  MotionPrimitiveLibrary library;
  LocalPlanner planner;
  explicit Planner(const MotionPrimitiveConfig& m = husky(), const LocalPlannerConfig& c = {}) : library(m), planner(library, c) {}
};

TEST(LocalPlanner, OpenGroundGoesStraightAtFullSpeed) {
  Planner p;
  const ToGo to_go(8.125, 0.125);  // a cell centre of the cost to go, level with the robot
  const LocalPlan plan = p.planner.select(costmap(0, kOnACentre), to_go.grid, to_go.planner, {1.0, 0, 0});
  ASSERT_EQ(plan.status, LocalPlanStatus::kMoving);
  EXPECT_DOUBLE_EQ(plan.twist.speed_mps, 1.0);
  EXPECT_DOUBLE_EQ(plan.twist.yaw_rate_radps, 0.0);
  EXPECT_EQ(plan.safe_continuations, 11u);
  // From 1 m/s the speeds within the window's 0.5 m/s (1 m/s^2 x 0.5 s: 0.5, 0.75 and
  // 1.0) at every curvature (the yaw window is the top rate); turning on the spot and
  // reversing are out of reach.
  EXPECT_EQ(plan.safe_first_motions, 3u * 31);
  EXPECT_EQ(plan.costmap_sequence, 7u);
  // 3 m in 3 s straight down the cost to go.
  EXPECT_NEAR(plan.score, 1.0, 0.02);
}

TEST(LocalPlanner, FromRestNoFasterThanTheAccelerationAllows) {
  MotionPrimitiveConfig m = husky();
  m.max_accel_mps2 = 0.5;  // 0.5 m/s within the 1 s first motion
  Planner p(m);
  const ToGo to_go(8.125, 0.125);
  const LocalPlan plan = p.planner.select(costmap(0, kOnACentre), to_go.grid, to_go.planner, {});
  ASSERT_EQ(plan.status, LocalPlanStatus::kMoving);
  EXPECT_DOUBLE_EQ(plan.twist.speed_mps, 0.5);
  EXPECT_DOUBLE_EQ(plan.twist.yaw_rate_radps, 0.0);
}

// Told to turn on the spot, while the tracks still carry the robot on at 0.6 m/s: the
// window is about the measured twist, so the plan goes on at 0.25 m/s or faster — a turn
// on the spot's sweep would leave out the ground the robot covers before it stands. Had
// the robot been standing, as it was told, every first motion would have been within reach.
TEST(LocalPlanner, ChoosesFromWhereThePlatformIsNotWhereItWasTold) {
  Planner p;
  const ToGo to_go(0.125, 8.125);  // on the left
  const LocalPlan lagging = p.planner.select(costmap(0, kOnACentre), to_go.grid, to_go.planner, {0, 0, 1.5}, {0.6, 0, 0});
  ASSERT_EQ(lagging.status, LocalPlanStatus::kMoving);
  // Slowing by the window's 0.5 m/s at most: every forward speed, at every curvature.
  EXPECT_EQ(lagging.admissible_first_motions, 4u * 31);
  EXPECT_GE(lagging.twist.speed_mps, 0.25);
  EXPECT_GT(lagging.twist.yaw_rate_radps, 0.0);
  const LocalPlan standing = p.planner.select(costmap(0, kOnACentre), to_go.grid, to_go.planner, {0, 0, 1.5}, {});
  // 4 speeds x 31 curvatures, 4 turns on the spot, 31 reverse arcs.
  EXPECT_EQ(standing.admissible_first_motions, 4u * 31 + 4 + 31);
}

TEST(LocalPlanner, SteersThroughTheGapBesideAWall) {
  Planner p;
  Costmap c = costmap(0);
  fill(c, 2.0, -10, 2.5, 0.8, kCostLethal);  // a wall ahead; the way past it is on the left
  const ToGo to_go(8, 0, 2.0, -25, 2.5, 0.75);  // and the mid range sees it too
  const LocalPlan plan = p.planner.select(c, to_go.grid, to_go.planner, {1.0, 0, 0});
  ASSERT_EQ(plan.status, LocalPlanStatus::kMoving);
  EXPECT_GT(plan.twist.yaw_rate_radps, 0.0);
  // The whole primitive keeps its centre off the wall's cells.
  for (double t = 0; t <= p.library.duration_s(plan.first, plan.continuation); t += 0.02) {
    const Pose2D q = p.library.pose_at(plan.first, plan.continuation, t);
    EXPECT_FALSE(q.x_m >= 1.95 && q.x_m < 2.55 && q.y_m < 0.85) << "t " << t << ": " << q.x_m << ", " << q.y_m;
  }
}

TEST(LocalPlanner, NothingSafeIsAStopWithItsReason) {
  Planner p;
  const ToGo to_go(8, 0);
  const LocalPlan plan = p.planner.select(costmap(kCostLethal), to_go.grid, to_go.planner, {0.5, 0, 0});
  EXPECT_EQ(plan.status, LocalPlanStatus::kNothingSafe);
  EXPECT_STREQ(to_string(plan.status), "nothing safe");
  EXPECT_EQ(plan.twist, Twist2D{});
  EXPECT_EQ(plan.safe_first_motions, 0u);
}

TEST(LocalPlanner, UnknownGroundIsWhatTheRiskPostureSays) {
  const ToGo to_go(8, 0);
  Planner bold;
  EXPECT_EQ(bold.planner.select(costmap(kCostUnknown), to_go.grid, to_go.planner, {0.5, 0, 0}).status, LocalPlanStatus::kMoving);
  LocalPlannerConfig cautious;
  cautious.unknown_cost = kCostLethal;
  Planner careful(husky(), cautious);
  EXPECT_EQ(careful.planner.select(costmap(kCostUnknown), to_go.grid, to_go.planner, {0.5, 0, 0}).status, LocalPlanStatus::kNothingSafe);
}

TEST(LocalPlanner, UnseenGroundWhereTheLidarShouldSeeIsADrop) {
  Planner p;
  const ToGo to_go(8.125, 0.125);
  // No return beyond x = 3 m: the ground ends there.
  Costmap cliff = costmap(0, kOnACentre);
  fill(cliff, 3.0, -10, 10, 10, kCostUnknown);
  const LocalPlan plan = p.planner.select(cliff, to_go.grid, to_go.planner, {1.0, 0, 0});
  ASSERT_EQ(plan.status, LocalPlanStatus::kMoving);
  for (double t = 0; t <= p.library.duration_s(plan.first, plan.continuation); t += 0.02) {
    EXPECT_LT(p.library.pose_at(plan.first, plan.continuation, t).x_m, 3.05) << "t " << t;
  }
  // Unseen within 2 m, where the lidar cannot see the ground: crossed at full speed.
  Costmap blind = costmap(0, kOnACentre);
  fill(blind, 0.5, -1.0, 1.5, 1.0, kCostUnknown);
  const LocalPlan through = p.planner.select(blind, to_go.grid, to_go.planner, {1.0, 0, 0});
  ASSERT_EQ(through.status, LocalPlanStatus::kMoving);
  EXPECT_DOUBLE_EQ(through.twist.speed_mps, 1.0);
  EXPECT_DOUBLE_EQ(through.twist.yaw_rate_radps, 0.0);
}

TEST(LocalPlanner, UnderWayUnseenGroundNeedsTheMidRangesMemory) {
  Planner p;
  const ToGo to_go(8.125, 0.125);
  // Under way: the first plan was made 3 m back, farther than the lidar's blind radius,
  // on a costmap that did not see the ground ahead either (robot frame x 1 to 5 m).
  Costmap before = costmap(0, {-3.0, 0.125, 0, 0, 0});
  fill(before, 0.9, -2.2, 5.1, 2.2, kCostUnknown);
  p.planner.select(before, to_go.grid, to_go.planner, {1.0, 0, 0});
  Costmap blind = costmap(0, kOnACentre);
  fill(blind, -2.0, -2.0, 2.0, 2.0, kCostUnknown);  // nothing of the last second's scans there
  // The mid range saw that ground coming: driven over at full speed.
  const LocalPlan seen = p.planner.select(blind, to_go.grid, to_go.planner, {1.0, 0, 0});
  ASSERT_EQ(seen.status, LocalPlanStatus::kMoving);
  EXPECT_DOUBLE_EQ(seen.twist.speed_mps, 1.0);
  // It saw none of it either: not even the robot's own place is safe.
  ToGo forgotten(8.125, 0.125);
  for (auto iy = forgotten.grid.lattice(-2.0); iy < forgotten.grid.lattice(2.0); ++iy) {
    for (auto ix = forgotten.grid.lattice(-2.0); ix < forgotten.grid.lattice(2.0); ++ix) forgotten.grid.at({ix, iy}).fill(CellCost{});
  }
  EXPECT_EQ(p.planner.select(blind, forgotten.grid, to_go.planner, {1.0, 0, 0}).status, LocalPlanStatus::kNothingSafe);

  // Had the short range seen it on the way, its memory would do.
  Planner q;
  q.planner.select(costmap(0, {-3.0, 0.125, 0, 0, 0}), to_go.grid, to_go.planner, {1.0, 0, 0});
  const LocalPlan remembered = q.planner.select(blind, forgotten.grid, to_go.planner, {1.0, 0, 0});
  ASSERT_EQ(remembered.status, LocalPlanStatus::kMoving);
  EXPECT_DOUBLE_EQ(remembered.twist.speed_mps, 1.0);
}

// A pole the short range saw 1.5 m ahead, then lost (it dropped into the lidar's blind
// radius, the ring forgot it) while the mid range, blind to something that thin, calls the
// place ground: the planner remembers the pole until it sees the place free.
TEST(LocalPlanner, RemembersAnObstacleTheShortRangeNoLongerSees) {
  Planner p;
  const ToGo to_go(8.125, 0.125);
  const auto crosses_the_pole = [&](const LocalPlan& plan) {
    for (double t = 0; t <= p.library.duration_s(plan.first, plan.continuation); t += 0.02) {
      const Pose2D q = compose(plan.origin, p.library.pose_at(plan.first, plan.continuation, t));
      if (q.x_m >= 1.25 && q.x_m < 2.15 && q.y_m >= -0.55 && q.y_m < 0.75) return true;
    }
    return false;
  };
  // Far from the start, so that the start's blind radius does not cover the pole.
  p.planner.select(costmap(0, {-20.0, 0.125, 0, 0, 0}), to_go.grid, to_go.planner, {1.0, 0, 0});
  Costmap seen = costmap(0, kOnACentre);
  fill(seen, 1.2, -0.6, 2.2, 0.8, kCostLethal);  // the pole, in configuration space
  const LocalPlan round = p.planner.select(seen, to_go.grid, to_go.planner, {1.0, 0, 0});
  ASSERT_EQ(round.status, LocalPlanStatus::kMoving);
  EXPECT_FALSE(crosses_the_pole(round));

  Costmap lost = costmap(0, kOnACentre);
  fill(lost, 1.2, -0.6, 2.2, 0.8, kCostUnknown);
  const LocalPlan remembered = p.planner.select(lost, to_go.grid, to_go.planner, {1.0, 0, 0});
  ASSERT_EQ(remembered.status, LocalPlanStatus::kMoving);
  EXPECT_FALSE(crosses_the_pole(remembered));

  // Seen free again: forgotten, and driven straight through.
  const LocalPlan free = p.planner.select(costmap(0, kOnACentre), to_go.grid, to_go.planner, {1.0, 0, 0});
  p.planner.select(lost, to_go.grid, to_go.planner, {1.0, 0, 0});
  EXPECT_TRUE(crosses_the_pole(free));
  const LocalPlan after = p.planner.select(lost, to_go.grid, to_go.planner, {1.0, 0, 0});
  EXPECT_TRUE(crosses_the_pole(after));

  // Lethal at all headings but one (the edge of an obstacle's configuration space, which
  // the 45° steps of heading would misplace): not remembered as an obstacle, and the
  // straight primitive (heading 0) crosses it once it is out of sight.
  Planner q;
  q.planner.select(costmap(0, {-20.0, 0.125, 0, 0, 0}), to_go.grid, to_go.planner, {1.0, 0, 0});
  Costmap edge = costmap(0, kOnACentre);
  for (std::size_t cy = 0; cy < kSide; ++cy) {
    for (std::size_t cx = 0; cx < kSide; ++cx) {
      const double x = (static_cast<double>(cx) + 0.5) * kRes - 10, y = (static_cast<double>(cy) + 0.5) * kRes - 10;
      if (x >= 1.2 && x < 2.2 && y >= -0.6 && y < 0.8) {
        for (std::size_t h = 0; h + 1 < kHeadings; ++h) edge.cells[(cy * kSide + cx) * kHeadings + h] = {kCostLethal, kReasonStep};
      }
    }
  }
  q.planner.select(edge, to_go.grid, to_go.planner, {1.0, 0, 0});
  EXPECT_TRUE(crosses_the_pole(q.planner.select(lost, to_go.grid, to_go.planner, {1.0, 0, 0})));
}

// A lane 0.8 m wide (in configuration space) between two rows of poles, seen clear at
// every heading from 3 m back and then fallen into the lidar's blind radius: remembered
// as ground even within unknown_near_lethal_m of the poles, and driven straight down.
// Seen clear at one heading only, it is not: that verdict, moved by the 45° steps
// between the costmap's headings and the odometry frame's, could belong to a footprint
// turned into a pole.
TEST(LocalPlanner, ALaneSeenClearAtEveryHeadingIsRememberedBesidePoles) {
  const ToGo to_go(8.125, 0.125);
  ToGo unseen(8.125, 0.125);  // and the mid range, blind to the lane, never saw it
  for (auto iy = unseen.grid.lattice(-0.5); iy < unseen.grid.lattice(0.5); ++iy) {
    for (auto ix = unseen.grid.lattice(-2.0); ix < unseen.grid.lattice(6.0); ++ix) unseen.grid.at({ix, iy}).fill(CellCost{});
  }
  const auto lane = [](std::uint8_t cost) {
    Costmap c = costmap(0, kOnACentre);
    fill(c, -10, 0.5, 10, 10, kCostLethal);
    fill(c, -10, -10, 10, -0.3, kCostLethal);
    fill(c, 0.5, -0.3, 3.0, 0.5, cost);
    return c;
  };
  const auto from_3m_back = [&](Costmap c) {
    c.pose = {-2.875, 0.125, 0, 0, 0};
    return c;
  };
  const Costmap blind = lane(kCostUnknown);

  Planner seen_clear;
  seen_clear.planner.select(costmap(0, {-20.0, 0.125, 0, 0, 0}), unseen.grid, to_go.planner, {1.0, 0, 0});
  seen_clear.planner.select(from_3m_back(lane(0)), unseen.grid, to_go.planner, {1.0, 0, 0});
  const LocalPlan down = seen_clear.planner.select(blind, unseen.grid, to_go.planner, {1.0, 0, 0});
  ASSERT_EQ(down.status, LocalPlanStatus::kMoving);
  EXPECT_DOUBLE_EQ(down.twist.speed_mps, 1.0);
  EXPECT_DOUBLE_EQ(down.twist.yaw_rate_radps, 0.0);

  Planner one_heading;
  one_heading.planner.select(costmap(0, {-20.0, 0.125, 0, 0, 0}), unseen.grid, to_go.planner, {1.0, 0, 0});
  Costmap partly = from_3m_back(lane(0));
  for (std::size_t e = 0; e < partly.cells.size(); ++e) {
    if (e % kHeadings != 0 && partly.cells[e].cost == 0) partly.cells[e] = {kCostLethal, kReasonStep};
  }
  one_heading.planner.select(partly, unseen.grid, to_go.planner, {1.0, 0, 0});
  const LocalPlan held = one_heading.planner.select(blind, unseen.grid, to_go.planner, {1.0, 0, 0});
  if (held.status == LocalPlanStatus::kMoving) {
    // At most a creep that stops short of the unseen lane.
    for (double t = 0; t <= one_heading.library.duration_s(held.first, held.continuation); t += 0.02) {
      EXPECT_LT(one_heading.library.pose_at(held.first, held.continuation, t).x_m, 0.5) << "t " << t;
    }
  }
}

// Standing in the lidar's blind radius with a rock's configuration space 0.1 m ahead of
// its centre: the ground under the robot is where it stands, not unseen ground beside an
// obstacle, so it can turn away; forward, beside the rock, stays closed.
TEST(LocalPlanner, TheGroundUnderTheRobotIsWhereItStands) {
  Planner p;
  const ToGo to_go(8.125, 0.125);
  p.planner.select(costmap(0, {-20.0, 0.125, 0, 0, 0}), to_go.grid, to_go.planner, {});
  Costmap blind = costmap(0, kOnACentre);
  fill(blind, -2.0, -2.0, 2.0, 2.0, kCostUnknown);
  fill(blind, 0.2, -0.8, 1.0, 1.0, kCostLethal);
  const LocalPlan plan = p.planner.select(blind, to_go.grid, to_go.planner, {});
  ASSERT_EQ(plan.status, LocalPlanStatus::kMoving);
  EXPECT_LE(plan.twist.speed_mps, 0.0);
}

// Turning right at the top yaw rate, with the goal ahead on the left: the planner may
// straighten up this decision, not yet turn left — the drives could not follow a sweep
// that reverses the turn at once.
TEST(LocalPlanner, NeverReversesAFullTurnInOneDecision) {
  Planner p;
  const ToGo to_go(4.125, 4.125);
  const double top = husky().max_yaw_rate_radps;
  const LocalPlan plan = p.planner.select(costmap(0, kOnACentre), to_go.grid, to_go.planner, {1.0, 0, -top});
  ASSERT_EQ(plan.status, LocalPlanStatus::kMoving);
  // Of the 31 curvatures, the 16 turning right or straight (the yaw window is the top
  // rate), at the 3 speeds within the 0.5 m/s window of 1 m/s.
  EXPECT_DOUBLE_EQ(plan.twist.yaw_rate_radps, 0.0);
  EXPECT_EQ(plan.admissible_first_motions, 3u * 16);
  const LocalPlan from_straight = p.planner.select(costmap(0, kOnACentre), to_go.grid, to_go.planner, {1.0, 0, 0});
  EXPECT_GT(from_straight.twist.yaw_rate_radps, 0.0);
}

TEST(LocalPlanner, KeepsOffTheRimOfGroundItShouldHaveSeen) {
  Planner p;
  const ToGo to_go(8.125, 3.125);  // ahead and to the left
  // Ground to y = 1 m, nothing beyond, seen by neither layer: a drop along the left.
  Costmap edge = costmap(0, kOnACentre);
  fill(edge, -10, 1.0, 10, 10, kCostUnknown);
  ToGo beyond(8.125, 3.125);
  for (auto iy = beyond.grid.lattice(1.0); iy < beyond.grid.lattice(10.0); ++iy) {
    for (auto ix = beyond.grid.lattice(-10.0); ix < beyond.grid.lattice(10.0); ++ix) beyond.grid.at({ix, iy}).fill(CellCost{});
  }
  p.planner.select(costmap(0, {-3.0, 0.125, 0, 0, 0}), beyond.grid, to_go.planner, {1.0, 0, 0});  // under way
  const LocalPlan plan = p.planner.select(edge, beyond.grid, to_go.planner, {1.0, 0, 0});
  ASSERT_EQ(plan.status, LocalPlanStatus::kMoving);
  // The costmap calls every cell up to y = 1 traversable; the plan keeps 0.3 m off it
  // (the rim margin, less a cell for the chamfer's centre-to-centre distance).
  for (double t = 0; t <= p.library.duration_s(plan.first, plan.continuation); t += 0.02) {
    EXPECT_LT(p.library.pose_at(plan.first, plan.continuation, t).y_m, 1.0 - 0.3 + 0.1) << "t " << t;
  }
}

// Unseen cells of [x0, x1) x [y0, y1) told why (sight_lines.hpp).
void explain(Costmap& c, double x0, double y0, double x1, double y1, std::uint8_t why) {
  for (std::size_t cy = 0; cy < kSide; ++cy) {
    for (std::size_t cx = 0; cx < kSide; ++cx) {
      const double x = (static_cast<double>(cx) + 0.5) * kRes - 10, y = (static_cast<double>(cy) + 0.5) * kRes - 10;
      if (x < x0 || x >= x1 || y < y0 || y >= y1) continue;
      for (std::size_t h = 0; h < kHeadings; ++h) {
        CellCost& cell = c.cells[(cy * kSide + cx) * kHeadings + h];
        if (cell.cost == kCostUnknown) cell.reasons = static_cast<std::uint8_t>(cell.reasons | why);
      }
    }
  }
}

// Past a crest, no return from x = 2 to 2.6 m, as at a ditch, and the mid range saw nothing
// there either (KeepsOffTheRimOfGroundItShouldHaveSeen); the lowest beam meets the landing
// beyond. But the ground lay below the beams of a body pitched up the ramp: no evidence of
// a drop, so it is unknown ground, crossed at the risk posture's cost. Had the lidar looked there before, with nothing coming back, it
// stays a drop however the body tilts later.
TEST(LocalPlanner, GroundBelowTheBeamsPastACrestIsNoDrop) {
  ToGo to_go(8.125, 0.125);
  for (auto iy = to_go.grid.lattice(-10.0); iy < to_go.grid.lattice(10.0); ++iy) {
    for (auto ix = to_go.grid.lattice(2.0); ix < to_go.grid.lattice(2.6); ++ix) to_go.grid.at({ix, iy}).fill(CellCost{});
  }
  // Under way, the start out of reach; from 3 m back the stretch was hidden by the ramp.
  const CostmapPose back{-3.0, 0.125, 0, 0, 0};
  Costmap below_the_crest = costmap(0, back);
  fill(below_the_crest, 5.0, -10, 5.6, 10, kCostUnknown);
  Costmap crest = costmap(0, kOnACentre);
  fill(crest, 2.0, -10, 2.6, 10, kCostUnknown);
  explain(crest, 2.0, -10, 2.6, 10, kReasonBelowBeams);
  Planner p;
  p.planner.select(below_the_crest, to_go.grid, to_go.planner, {1.0, 0, 0});
  const LocalPlan over = p.planner.select(crest, to_go.grid, to_go.planner, {1.0, 0, 0});
  ASSERT_EQ(over.status, LocalPlanStatus::kMoving);
  EXPECT_DOUBLE_EQ(over.twist.speed_mps, 1.0);
  EXPECT_DOUBLE_EQ(over.twist.yaw_rate_radps, 0.0);
  EXPECT_DOUBLE_EQ(p.library.end(over.first, over.continuation).x_m, 3.0);  // over it

  Planner q;
  q.planner.select(below_the_crest, to_go.grid, to_go.planner, {1.0, 0, 0});
  Costmap drop = costmap(0, kOnACentre);
  fill(drop, 2.0, -10, 2.6, 10, kCostUnknown);
  explain(drop, 2.0, -10, 2.6, 10, kReasonInView);
  q.planner.select(drop, to_go.grid, to_go.planner, {1.0, 0, 0});
  const LocalPlan held = q.planner.select(crest, to_go.grid, to_go.planner, {1.0, 0, 0});
  ASSERT_EQ(held.status, LocalPlanStatus::kMoving);
  EXPECT_LT(q.library.end(held.first, held.continuation).x_m, 2.0);
  for (double t = 0; t <= q.library.duration_s(held.first, held.continuation); t += 0.02) {
    EXPECT_LT(q.library.pose_at(held.first, held.continuation, t).x_m, 2.0) << "t " << t;
  }
}

TEST(LocalPlanner, GoalBehindTurnsTowardIt) {
  Planner p;
  const ToGo to_go(-8, 0);
  const LocalPlan plan = p.planner.select(costmap(0), to_go.grid, to_go.planner, {});
  ASSERT_EQ(plan.status, LocalPlanStatus::kMoving);
  EXPECT_NE(plan.twist.yaw_rate_radps, 0.0);
  const Pose2D end = p.library.end(plan.first, plan.continuation);
  EXPECT_LT(to_go.planner.at(end.x_m, end.y_m), to_go.planner.at(0, 0));
}

TEST(LocalPlanner, PrimitivesStartAtTheCostmapsPose) {
  Planner p;
  // The robot at (3, 1) facing +y; the goal 8 m along +y. Straight ahead is +y.
  const CostmapPose pose{3.0, 1.0, std::numbers::pi / 2, 123'000'000, 0.0};
  const ToGo to_go(3, 9);
  const LocalPlan plan = p.planner.select(costmap(0, pose), to_go.grid, to_go.planner, {1.0, 0, 0});
  ASSERT_EQ(plan.status, LocalPlanStatus::kMoving);
  EXPECT_DOUBLE_EQ(plan.twist.yaw_rate_radps, 0.0);
  EXPECT_EQ(plan.stamp_ns, 123'000'000);
  EXPECT_DOUBLE_EQ(plan.origin.x_m, 3.0);
  EXPECT_DOUBLE_EQ(plan.origin.yaw_rad, std::numbers::pi / 2);
}

TEST(LocalPlanner, NoWayToTheGoalIsNoRoute) {
  Planner p;
  ToGo to_go(8, 0);
  // Wall the robot in, beyond the planner's free radius, and plan again.
  for (auto iy = to_go.grid.lattice(-3.0); iy < to_go.grid.lattice(3.0); ++iy) {
    for (auto ix = to_go.grid.lattice(-3.0); ix < to_go.grid.lattice(3.0); ++ix) {
      const bool pocket = ix >= to_go.grid.lattice(-2.0) && ix < to_go.grid.lattice(2.0) && iy >= to_go.grid.lattice(-2.0) &&
                          iy < to_go.grid.lattice(2.0);
      if (!pocket) to_go.grid.at({ix, iy}).fill(CellCost{kCostLethal, kReasonStep});
    }
  }
  to_go.planner.plan(to_go.grid, to_go.walls, nullptr, 8, 0, 0, 0);
  const LocalPlan plan = p.planner.select(costmap(0), to_go.grid, to_go.planner, {0.5, 0, 0});
  EXPECT_EQ(plan.status, LocalPlanStatus::kNoRoute);
  EXPECT_EQ(plan.twist, Twist2D{});
}

TEST(LocalPlanner, SelectingAllocatesNothing) {
  Planner p;
  Costmap c = costmap(0);
  fill(c, 2.0, -10, 2.5, 0.8, kCostLethal);
  const ToGo to_go(8, 0);
  const std::uint64_t before = talus::rt::allocation_counter::count();
  talus::rt::allocation_counter::arm();
  const LocalPlan plan = p.planner.select(c, to_go.grid, to_go.planner, {1.0, 0, 0});
  talus::rt::allocation_counter::disarm();
  EXPECT_EQ(talus::rt::allocation_counter::count(), before);
  EXPECT_EQ(plan.status, LocalPlanStatus::kMoving);
}

}  // namespace
