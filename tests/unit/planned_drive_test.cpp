// The planned drive closed loop (talus sim --drive planned): the planners find the gap in
// a wall they can pass and stop before one they cannot, get out of four of the classic
// traps, recover where no way leads and stop safely, and every run replays bit for bit
// without allocating after start-up.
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
// pole_field: 250 poles 2-5 cm thin, 1.5 m apart, across the whole way; wall_beside:
// started 0.2 m from a wall with the goal behind it, the Husky must not turn on the spot
// into the wall, which its lidar sees only from 0.4 m up (before the ground segmentation
// knew its blind radius, the wall's lowest returns passed for ground and the rest for
// obstacles 0.1 m high, and the Husky hit the wall 1.6 s in).
INSTANTIATE_TEST_SUITE_P(PlannedDrive, Trap,
                         testing::Values("goal_behind", "v_dead_end", "cliff_beside", "pole_field", "wall_beside"),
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

// The health monitor's whole ladder, as the recording has it: in a pen with no way out,
// no route three times — clear the maps (the fresh maps show no way either: failed), then
// follow a wall twice (4 m each: succeeded) — and on the fourth, every recovery tried, the
// safe stop, which ends the mission with no critical failure.
TEST(PlannedDrive, BoxedInTheHuskyClimbsTheNoRouteLadderAndStopsSafely) {
  const std::string dir = fresh_dir("planned-boxed-in");
  ASSERT_EQ(record_sim(dir, test_world("boxed_in"), "husky", 0, std::nullopt, true, "", "planned"), 0);
  const std::string summary = read_text(dir + "/summary.json");
  EXPECT_EQ(summary_number(summary, "critical_failures"), 0.0) << summary;
  EXPECT_EQ(summary_number(summary, "goals_reached"), 0.0) << summary;
  EXPECT_NE(summary.find("\"troubles\": {\"nothing_safe\": 0, \"no_progress\": 0, \"no_route\": 3, \"tip_over\": 0}"), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"recoveries_started\": {\"clear_maps\": 1, \"backtrack\": 0, \"max_clearance\": 0, \"wall_follow\": 2}"),
            std::string::npos) << summary;
  EXPECT_EQ(summary_number(summary, "recoveries"), 3.0) << summary;
  EXPECT_EQ(summary_number(summary, "recoveries_succeeded"), 2.0) << summary;
  EXPECT_EQ(summary_number(summary, "recoveries_failed"), 1.0) << summary;
  EXPECT_NE(summary.find("\"safe_stop\": true"), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"safe_stop_reason\": \"every recovery tried\""), std::string::npos) << summary;
  EXPECT_EQ(summary_number(summary, "safe_stop_time_s"), 29.0) << summary;
  EXPECT_LT(summary_number(summary, "sim_time_s"), 29.5) << summary;  // over at rest, not at the 120 s limit
  EXPECT_NE(summary.find("\"replay_verified\": true"), std::string::npos) << summary;
  EXPECT_EQ(summary_number(summary, "heap_allocations_after_init"), 0.0) << summary;
}

// A non-geometric hazard: mud no layer sees. The Husky drives in and its wheels slip; the
// odometry multiplexer says so, and the cost to go marks the ground round it. No progress
// twice, three recoveries (two backtracks and one along the clearest bearing), two of which
// got it out; then the way leads round the marked mud, and the Husky reaches the goal.
TEST(PlannedDrive, WhereItsWheelsSlippedTheHuskyGoesRoundAfterwards) {
  const std::string dir = fresh_dir("planned-mud-detour");
  ASSERT_EQ(record_sim(dir, test_world("mud_detour"), "husky", 0, std::nullopt, true, "", "planned"), 0);
  const std::string summary = read_text(dir + "/summary.json");
  EXPECT_EQ(summary_number(summary, "critical_failures"), 0.0) << summary;
  EXPECT_EQ(summary_number(summary, "goals_reached"), 1.0) << summary;
  EXPECT_NE(summary.find("\"wheel_inertial\": [\"inconsistent\", \"wheel_slip\"]"), std::string::npos) << summary;
  EXPECT_EQ(summary_number(summary, "slip_marks"), 55.0) << summary;
  EXPECT_NE(summary.find("\"troubles\": {\"nothing_safe\": 0, \"no_progress\": 2, \"no_route\": 0, \"tip_over\": 0}"), std::string::npos)
      << summary;
  EXPECT_NE(summary.find("\"recoveries_started\": {\"clear_maps\": 0, \"backtrack\": 2, \"max_clearance\": 1, \"wall_follow\": 0}"),
            std::string::npos) << summary;
  EXPECT_EQ(summary_number(summary, "recoveries_succeeded"), 2.0) << summary;
  EXPECT_NE(summary.find("\"replay_verified\": true"), std::string::npos) << summary;
}

// Up a ramp within the Husky's tilt limit but within the monitor's margin of it. Three
// times it leans more than 20 degrees (24.24 at the peak, a plan before the monitor sees
// it: at 10 Hz the margin cannot take back the first lean) and backs down the trail it
// came by, once besides it makes no progress at the ramp's foot, and with its tip-over
// ladder spent it stops safely, never past its limit. (Before the ground segmentation knew
// its lidar's blind radius, it leant over 20 degrees once, at 23.93, and waited at the
// foot until the 90 s limit.)
TEST(PlannedDrive, LeaningWithinItsTiltMarginTheHuskyBacksDownAndNeverTips) {
  const std::string dir = fresh_dir("planned-lean-ramp");
  ASSERT_EQ(record_sim(dir, test_world("lean_ramp"), "husky", 0, std::nullopt, true, "", "planned"), 0);
  const std::string summary = read_text(dir + "/summary.json");
  EXPECT_EQ(summary_number(summary, "critical_failures"), 0.0) << summary;
  EXPECT_EQ(summary_number(summary, "max_tilt_deg"), 24.24) << summary;
  EXPECT_NE(summary.find("\"troubles\": {\"nothing_safe\": 0, \"no_progress\": 1, \"no_route\": 0, \"tip_over\": 3}"),
            std::string::npos) << summary;
  EXPECT_NE(summary.find("\"recoveries_started\": {\"clear_maps\": 0, \"backtrack\": 3, \"max_clearance\": 0, \"wall_follow\": 0}"),
            std::string::npos) << summary;
  EXPECT_EQ(summary_number(summary, "recoveries_succeeded"), 3.0) << summary;
  EXPECT_NE(summary.find("\"safe_stop_reason\": \"every recovery tried\""), std::string::npos) << summary;
  EXPECT_EQ(summary_number(summary, "safe_stop_time_s"), 51.7) << summary;
  EXPECT_NE(summary.find("\"replay_verified\": true"), std::string::npos) << summary;
}

// Under the scripted drive the planners move nothing: in the same pen the script drives
// into the wall, and the health monitor, judging nothing, recovers nothing.
TEST(PlannedDrive, UnderTheScriptedDriveTheMonitorRecoversNothing) {
  const std::string dir = fresh_dir("scripted-boxed-in");
  ASSERT_EQ(record_sim(dir, test_world("boxed_in"), "husky", 0, std::nullopt, true, "", "scripted"), 0);
  const std::string summary = read_text(dir + "/summary.json");
  EXPECT_EQ(summary_number(summary, "critical_failures"), 1.0) << summary;  // the pen's wall
  EXPECT_NE(summary.find("\"troubles\": {\"nothing_safe\": 0, \"no_progress\": 0, \"no_route\": 0, \"tip_over\": 0}"), std::string::npos) << summary;
  EXPECT_EQ(summary_number(summary, "recoveries"), 0.0) << summary;
  EXPECT_NE(summary.find("\"safe_stop\": false"), std::string::npos) << summary;
}
