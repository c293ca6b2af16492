// The planned drive closed loop (talus sim --drive planned): the planners find the gap in
// a wall they can pass and stop before one they cannot, get out of four of the classic
// traps, and every run replays bit for bit without allocating after start-up.
#include <gtest/gtest.h>

#include "../support/sim_run.hpp"

namespace {

using talus::testing::fresh_dir;
using talus::testing::read_text;
using talus::testing::record_sim;
using talus::testing::summary_number;
using talus::testing::test_world;


// The wall spans the world. The cost to go leads round it through the unknown beyond the
// window, so the robot looks for a way along the wall — and must not take the world's
// edge, a drop the lidar sees no ground beyond, for one (the settled costmap calls the
// last cells before such a rim traversable: issue 4's rim misses). For the robots that
// turn on the spot: the X-Maxx circles before the wall at up to 4 m/s, in circles tight
// enough that the simulator's stuck detector calls it stuck (35 s).
class TurnsOnTheSpot : public testing::TestWithParam<const char*> {};

TEST_P(TurnsOnTheSpot, StopsBeforeAWallAcrossTheWayAndOffTheWorldsEdge) {
  const std::string robot = GetParam();
  const std::string dir = fresh_dir("planned-wall-ahead-" + robot);
  ASSERT_EQ(record_sim(dir, test_world("wall_ahead"), robot, 0, std::nullopt, true, "", "planned"), 0);
  const std::string summary = read_text(dir + "/summary.json");
  EXPECT_EQ(summary_number(summary, "critical_failures"), 0.0) << summary;
  EXPECT_EQ(summary_number(summary, "goals_reached"), 0.0) << summary;
  EXPECT_GT(summary_number(summary, "distance_m"), 5.0) << summary;  // it went to look
  EXPECT_NE(summary.find("\"drive\": \"planned\""), std::string::npos);
  EXPECT_NE(summary.find("\"replay_verified\": true"), std::string::npos) << summary;
  EXPECT_EQ(summary_number(summary, "heap_allocations_after_init"), 0.0) << summary;
}

INSTANTIATE_TEST_SUITE_P(PlannedDrive, TurnsOnTheSpot, testing::Values("husky", "telemax", "spot"),
                         [](const auto& robot) { return std::string(robot.param); });

// The traps where local planners are known to fail, for the Husky: each world's goal
// reached with no critical failure, within its time limit.
class Trap : public testing::TestWithParam<const char*> {};

TEST_P(Trap, HuskyReachesTheGoal) {
  const std::string world = GetParam();
  const std::string dir = fresh_dir("planned-trap-" + world);
  ASSERT_EQ(record_sim(dir, test_world(world), "husky", 0, std::nullopt, true, "", "planned"), 0);
  const std::string summary = read_text(dir + "/summary.json");
  EXPECT_EQ(summary_number(summary, "critical_failures"), 0.0) << summary;
  EXPECT_EQ(summary_number(summary, "goals_reached"), 1.0) << summary;
  EXPECT_NE(summary.find("\"replay_verified\": true"), std::string::npos) << summary;
  EXPECT_EQ(summary_number(summary, "heap_allocations_after_init"), 0.0) << summary;
}

// goal_behind: the goal behind the robot in a 3 m corridor; v_dead_end: a V-shaped dead
// end on the straight line to the goal; cliff_beside: a 3 m drop 1.2 m from the goal;
// pole_field: 250 poles 2-5 cm thin, 1.5 m apart, across the whole way.
INSTANTIATE_TEST_SUITE_P(PlannedDrive, Trap, testing::Values("goal_behind", "v_dead_end", "cliff_beside", "pole_field"),
                         [](const auto& world) { return std::string(world.param); });

class EveryRobot : public testing::TestWithParam<const char*> {};

TEST_P(EveryRobot, FindsTheGapInAWallAndReachesTheGoal) {
  const std::string robot = GetParam();
  const std::string dir = fresh_dir("planned-wall-gap-" + robot);
  ASSERT_EQ(record_sim(dir, test_world("wall_gap"), robot, 0, std::nullopt, true, "", "planned"), 0);
  const std::string summary = read_text(dir + "/summary.json");
  EXPECT_EQ(summary_number(summary, "critical_failures"), 0.0) << summary;
  EXPECT_EQ(summary_number(summary, "goals_reached"), 1.0) << summary;
  EXPECT_LT(summary_number(summary, "sim_time_s"), 40.0) << summary;  // 22 m round the wall, at a walk or faster
  EXPECT_NE(summary.find("\"replay_verified\": true"), std::string::npos) << summary;
  EXPECT_EQ(summary_number(summary, "heap_allocations_after_init"), 0.0) << summary;
}

INSTANTIATE_TEST_SUITE_P(PlannedDrive, EveryRobot, testing::Values("husky", "telemax", "xmaxx", "spot"),
                         [](const auto& robot) { return std::string(robot.param); });

}  // namespace
