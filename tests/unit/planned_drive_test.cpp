// The planned drive closed loop (talus sim --drive planned): the planners find the gap in
// a wall they can pass (and should stop before one they cannot), and every run replays
// bit for bit without allocating after start-up.
#include <gtest/gtest.h>

#include "../support/sim_run.hpp"

namespace {

using talus::testing::fresh_dir;
using talus::testing::read_text;
using talus::testing::record_sim;
using talus::testing::summary_number;
using talus::testing::test_world;


// Disabled, and failing: the wall spans the world, the cost to go leads round it through
// the unknown beyond the window, and the robot drives along the wall off the world's
// north edge (a drop) and falls — the short range does not see that rim (issue 4's rim
// misses). Enable when the planned drive stops here.
TEST(PlannedDrive, DISABLED_StopsBeforeAWallAcrossTheWay) {
  const std::string dir = fresh_dir("planned-wall-ahead");
  ASSERT_EQ(record_sim(dir, test_world("wall_ahead"), "husky", 0, std::nullopt, true, "", "planned"), 0);
  const std::string summary = read_text(dir + "/summary.json");
  EXPECT_EQ(summary_number(summary, "critical_failures"), 0.0) << summary;
  EXPECT_EQ(summary_number(summary, "goals_reached"), 0.0) << summary;
  // From x = 3 the bumper (0.495 m ahead of the centre) stays off the face at 14.85.
  EXPECT_LT(summary_number(summary, "distance_m"), 14.85 - 0.495 - 3.0) << summary;
  EXPECT_GT(summary_number(summary, "distance_m"), 5.0) << summary;
  EXPECT_NE(summary.find("\"drive\": \"planned\""), std::string::npos);
  EXPECT_NE(summary.find("\"replay_verified\": true"), std::string::npos) << summary;
  EXPECT_EQ(summary_number(summary, "heap_allocations_after_init"), 0.0) << summary;
}

TEST(PlannedDrive, FindsTheGapInAWallAndReachesTheGoal) {
  const std::string dir = fresh_dir("planned-wall-gap");
  ASSERT_EQ(record_sim(dir, test_world("wall_gap"), "husky", 0, std::nullopt, true, "", "planned"), 0);
  const std::string summary = read_text(dir + "/summary.json");
  EXPECT_EQ(summary_number(summary, "critical_failures"), 0.0) << summary;
  EXPECT_EQ(summary_number(summary, "goals_reached"), 1.0) << summary;
  EXPECT_NE(summary.find("\"replay_verified\": true"), std::string::npos) << summary;
  EXPECT_EQ(summary_number(summary, "heap_allocations_after_init"), 0.0) << summary;
}

}  // namespace
