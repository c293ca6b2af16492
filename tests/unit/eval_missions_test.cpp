// talus-eval missions: the per-robot table from every mission's summary (pure), and the
// command end to end on the wall-with-a-gap world: a line per mission, the table with the
// seed system's figures, the JSON record last; bad usage exits 2.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "../support/run_command.hpp"
#include "../support/sim_run.hpp"
#include "tools/eval/mission_table.hpp"

namespace {

using talus::eval::MissionResult;

TEST(MissionTable, TalliesPerRobotAsTheSeedsFieldTableDoes) {
  // 1.2 km in 1500 s moving and 0.8 km in 500 s: 2 km in 2000 s, 1 m/s; 3 recoveries, one
  // critical failure; one of the two missions reached every goal.
  const std::vector<MissionResult> missions = {
      {"husky", "mine", 1, 1200.0, 0.8, 1600.0, 3, 3, 2, 0},
      {"husky", "rough", 1, 800.0, 1.6, 600.0, 1, 0, 1, 1},
      {"spot", "mine", 1, 0.0, 0.0, 10.0, 3, 0, 0, 0},
  };
  const auto robots = talus::eval::tally(missions);
  ASSERT_EQ(robots.size(), 2u);
  EXPECT_EQ(robots[0].platform, "husky");
  EXPECT_EQ(robots[0].missions, 2u);
  EXPECT_DOUBLE_EQ(robots[0].distance_m, 2000.0);
  EXPECT_DOUBLE_EQ(robots[0].avg_speed_mps(), 1.0);
  EXPECT_DOUBLE_EQ(robots[0].recoveries_per_km(), 1.5);
  EXPECT_DOUBLE_EQ(robots[0].critical_failures_per_km(), 0.5);
  EXPECT_DOUBLE_EQ(robots[0].success_rate(), 0.5);
  EXPECT_DOUBLE_EQ(robots[1].critical_failures_per_km(), 0.0);  // no distance, no rate
  const std::string table = talus::eval::format_table(robots);
  EXPECT_NE(table.find("5.98 km, 0.93 m/s, recoveries/km 6.9, critical failures/km 0.2"), std::string::npos) << table;
  EXPECT_NE(table.find("success 1/2 (50 %)"), std::string::npos) << table;
  EXPECT_EQ(talus::eval::format_json(robots, "planned").rfind("{\"drive\": \"planned\", \"robots\": [{\"platform\": \"husky\"", 0), 0u);
}

TEST(MissionTable, ReadsASummaryAndNamesWhatIsMissing) {
  std::string error;
  const auto m = talus::eval::read_mission_summary(
      "{\n  \"world\": \"mine\",\n  \"platform\": \"husky\",\n  \"goals_reached\": 3,\n  \"goals\": 3,\n"
      "  \"distance_m\": 379.980,\n  \"avg_speed_mps\": 0.559,\n  \"recoveries\": 0,\n  \"critical_failures\": 0,\n"
      "  \"sim_time_s\": 681.2\n}",
      error);
  ASSERT_TRUE(m) << error;
  EXPECT_EQ(m->world, "mine");
  EXPECT_DOUBLE_EQ(m->distance_m, 379.98);
  EXPECT_TRUE(m->completed());
  EXPECT_FALSE(talus::eval::read_mission_summary("{\"world\": \"mine\"}", error));
  EXPECT_EQ(error, "summary.json has no platform");
}

TEST(TalusEvalMissions, RunsEveryPairingAndEndsWithJson) {
  const std::string tool = std::string(TALUS_BINARY_DIR) + "/talus-eval missions ";
  const std::string out = talus::testing::fresh_dir("eval-missions");
  const auto run = talus::testing::run_command(tool + "--platforms husky --worlds " +
                                               talus::testing::test_world("wall_gap") + " --out " + out);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("[1/1] husky    wall_gap   seed 1:"), std::string::npos) << run.output;
  const std::string last = run.output.substr(run.output.rfind('\n', run.output.size() - 2) + 1);
  ASSERT_EQ(last.rfind("{\"drive\": \"planned\"", 0), 0u) << last;
  using talus::testing::summary_number;
  EXPECT_EQ(summary_number(last, "missions"), 1.0);
  EXPECT_EQ(summary_number(last, "success_rate"), 1.0);
  EXPECT_EQ(summary_number(last, "critical_failures_per_km"), 0.0);
  EXPECT_TRUE(std::filesystem::exists(out + "/husky/wall_gap/seed1/summary.json"));
  EXPECT_EQ(talus::testing::run_command(tool + "--drive remote").exit_code, 2);
  EXPECT_EQ(talus::testing::run_command(tool + "--platforms moon").exit_code, 2);
}

}  // namespace
