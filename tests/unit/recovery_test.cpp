// The recovery behaviours' parts: the trail the robot came by, the escalation ladder, the
// behaviours' progress fields and the costmap scans that aim them.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "nav/clearance_scan.hpp"
#include "nav/pose_trail.hpp"
#include "nav/recovery_field.hpp"
#include "nav/recovery_ladder.hpp"

namespace {

using namespace talus::nav;

TEST(PoseTrail, KeepsAPoseEverySpacingAndOverwritesTheOldest) {
  PoseTrail trail(4, 0.5);
  for (int i = 0; i <= 30; ++i) trail.record({0.1 * i, 0, 0});  // 3 m along x
  // Kept at 0, 0.5, ..., 3.0 (7 poses); the ring holds the newest 4.
  ASSERT_EQ(trail.size(), 4u);
  EXPECT_NEAR(trail.newest().x_m, 3.0, 1e-9);
  EXPECT_NEAR(trail.at(3).x_m, 1.5, 1e-9);
}

TEST(PoseTrail, FindsThePoseADistanceBackAndForgetsWhatWasRetraced) {
  PoseTrail trail(100, 0.25);
  for (int i = 0; i <= 40; ++i) trail.record({0.25 * i, 0, 0});  // 0 to 10 m
  // From x = 10.1: 0.1 m to the newest (10), then 0.25 m a pose: 2 m back is reached at x = 8.
  const std::size_t age = trail.age_back_along(10.1, 0, 2.0);
  EXPECT_EQ(age, 8u);
  EXPECT_NEAR(trail.at(age).x_m, 8.0, 1e-9);
  // Past the oldest, the oldest.
  EXPECT_EQ(trail.age_back_along(10, 0, 100), 40u);
  trail.forget_newest(age);
  EXPECT_NEAR(trail.newest().x_m, 8.0, 1e-9);
  trail.forget_newest(1000);
  ASSERT_EQ(trail.size(), 1u);  // the oldest stays
  EXPECT_NEAR(trail.newest().x_m, 0.0, 1e-9);
}

TEST(RecoveryLadder, ClimbsEachTroublesRungsTryByTryThenIsSpentUntilReset) {
  Ladders ladders;
  ladders[static_cast<std::size_t>(Trouble::kNoProgress) - 1] = {{Recovery::kBacktrack, 2}, {Recovery::kWallFollow, 1}};
  ladders[static_cast<std::size_t>(Trouble::kNothingSafe) - 1] = {{Recovery::kClearMaps, 1}};
  RecoveryLadder ladder(ladders);
  EXPECT_EQ(ladder.next(Trouble::kNoProgress), Recovery::kBacktrack);
  EXPECT_EQ(ladder.next(Trouble::kNothingSafe), Recovery::kClearMaps);  // each trouble climbs its own
  EXPECT_EQ(ladder.next(Trouble::kNoProgress), Recovery::kBacktrack);
  EXPECT_EQ(ladder.next(Trouble::kNoProgress), Recovery::kWallFollow);
  EXPECT_EQ(ladder.next(Trouble::kNoProgress), Recovery::kNone);
  EXPECT_EQ(ladder.next(Trouble::kNothingSafe), Recovery::kNone);
  EXPECT_EQ(ladder.next(Trouble::kNoRoute), Recovery::kNone);  // an empty ladder is spent from the start
  ladder.reset();
  EXPECT_EQ(ladder.next(Trouble::kNoProgress), Recovery::kBacktrack);
  EXPECT_EQ(ladder.next(Trouble::kNothingSafe), Recovery::kClearMaps);
}

TEST(RecoveryLadder, NamesRoundTrip) {
  for (std::size_t i = 1; i <= kRecoveries; ++i) {
    Recovery r = Recovery::kNone;
    ASSERT_TRUE(recovery_named(to_string(static_cast<Recovery>(i)), r));
    EXPECT_EQ(r, static_cast<Recovery>(i));
  }
  Recovery r = Recovery::kNone;
  EXPECT_FALSE(recovery_named("none", r));
  EXPECT_FALSE(recovery_named("reboot", r));
  Trouble t = Trouble::kNone;
  ASSERT_TRUE(trouble_named("no_progress", t));
  EXPECT_EQ(t, Trouble::kNoProgress);
}

TEST(RecoveryField, TowardAlongAndAlongAWall) {
  const RecoveryField toward({FieldKind::kToward, {}, 3, 4, 0, 0});
  EXPECT_DOUBLE_EQ(toward.at(0, 0), 5.0);
  EXPECT_FALSE(toward.penalises_reversing());
  // Along +y from (1, 1): a metre up is a metre less to go, sideways changes nothing.
  const RecoveryField along({FieldKind::kAlong, {}, 1, 1, std::numbers::pi / 2, 0});
  EXPECT_NEAR(along.at(1, 2) - along.at(1, 1), -1.0, 1e-12);
  EXPECT_NEAR(along.at(5, 1) - along.at(1, 1), 0.0, 1e-12);
  // A wall along +x through (0, 1), kept at 0.5 m: on the line y = 0.5 progress is along x;
  // each metre off the wanted distance counts one.
  const RecoveryField wall({FieldKind::kAlongWall, {}, 0, 1, 0, 0.5});
  EXPECT_NEAR(wall.at(2, 0.5), -2.0, 1e-12);
  EXPECT_NEAR(wall.at(2, 0.0), -1.5, 1e-12);
  EXPECT_NEAR(wall.at(2, 0.9), -1.6, 1e-12);
}

// A 20 m costmap at 0.1 m, every cell seen and traversable but where made lethal.
constexpr std::size_t kSide = 200;
constexpr double kRes = 0.1;

Costmap open_costmap() {
  Costmap c;
  c.cells.assign(kSide * kSide * kHeadings, CellCost{0, 0});
  return c;
}

void lethal(Costmap& c, double x0, double y0, double x1, double y1) {
  for (std::size_t cy = 0; cy < kSide; ++cy) {
    for (std::size_t cx = 0; cx < kSide; ++cx) {
      const double x = (static_cast<double>(cx) + 0.5) * kRes - 10, y = (static_cast<double>(cy) + 0.5) * kRes - 10;
      if (x < x0 || x >= x1 || y < y0 || y >= y1) continue;
      c.cells[(cy * kSide + cx) * kHeadings + 3] = {kCostLethal, kReasonStep};  // one heading is enough
    }
  }
}

TEST(ClearanceScan, TheClearestBearingIsTheOpenEndOfADeadEnd) {
  // A dead end open to the rear: walls left (y >= 1), right (y < -1) and ahead (x >= 2).
  Costmap c = open_costmap();
  lethal(c, -10, 1, 10, 10);
  lethal(c, -10, -10, 10, -1);
  lethal(c, 2, -10, 10, 10);
  const ClearBearing clear = clearest_bearing(c, kSide, kRes, 72, 0.1, 0.3);
  EXPECT_NEAR(std::abs(clear.bearing_rad), std::numbers::pi, 1e-9);
  EXPECT_GT(clear.clear_m, 9.9);  // out to half the costmap's side
  // Open everywhere: straight ahead wins the tie.
  const ClearBearing open = clearest_bearing(open_costmap(), kSide, kRes, 72, 0.1, 0.3);
  EXPECT_NEAR(open.bearing_rad, 0.0, 1e-12);
}

TEST(ClearanceScan, TheNearestObstacleOnEachSide) {
  Costmap c = open_costmap();
  lethal(c, -10, 1.5, 10, 10);    // left wall from y = 1.5
  lethal(c, 3, -10, 3.1, -0.5);   // a post on the right, ahead
  const NearestObstacle left = nearest_obstacle(c, kSide, kRes, true, 0.3);
  ASSERT_TRUE(left.found);
  EXPECT_NEAR(left.y_m, 1.55, 1e-9);
  EXPECT_NEAR(left.x_m, -0.05, 1e-9);  // of the two cells 1.55 m away, the first scanned
  const NearestObstacle right = nearest_obstacle(c, kSide, kRes, false, 0.3);
  ASSERT_TRUE(right.found);
  EXPECT_NEAR(right.x_m, 3.05, 1e-9);
  EXPECT_NEAR(right.y_m, -0.55, 1e-9);
  EXPECT_FALSE(nearest_obstacle(open_costmap(), kSide, kRes, true, 0.3).found);
}

}  // namespace
