// talus-eval traversability end to end: the Husky driven at the wall of the purpose-built
// world; the short-range costmap, scored against the ground truth scan by scan, finds the
// wall wherever it sees it and calls little traversable ground lethal; the last line is
// the JSON record; with --out it keeps the run and draws errors.png.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "../support/run_command.hpp"
#include "../support/sim_run.hpp"

namespace {

TEST(TalusEvalTraversability, FindsTheWallAndEndsWithJson) {
  const std::string tool = std::string(TALUS_BINARY_DIR) + "/talus-eval traversability ";
  const std::string out = talus::testing::fresh_dir("eval-wall");
  const auto run = talus::testing::run_command(tool + "--world " + TALUS_SOURCE_DIR + "/tests/worlds/wall_ahead.yaml" +
                                               " --platform husky --out " + out);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const std::string last = run.output.substr(run.output.rfind('\n', run.output.size() - 2) + 1);
  ASSERT_EQ(last.rfind("{\"costmaps\": ", 0), 0u) << last;
  using talus::testing::summary_number;
  EXPECT_GT(summary_number(last, "costmaps"), 100.0);
  // The wall is an obstacle: of its cells within 10 m the costmap has seen, it calls all
  // but a few lethal; little of the open ground is called lethal. The wall's far side
  // and the ground behind it are never seen.
  EXPECT_GT(summary_number(last, "obstacle_recall"), 0.99);
  EXPECT_GT(summary_number(last, "obstacle_unknown"), 0.05);
  EXPECT_GT(summary_number(last, "boundary_cells"), 0.0);
  EXPECT_LT(summary_number(last, "false_positive_rate"), 0.05);
  // The hazards the returns showed are all found; the negative cells it misses are the
  // world's edge, which no return can show.
  EXPECT_GT(summary_number(last, "obstacle_shown"), 0.0);
  EXPECT_GT(summary_number(last, "negative_missed"), 0.0);
  EXPECT_EQ(summary_number(last, "negative_shown_missed"), 0.0);
  EXPECT_EQ(summary_number(last, "hazards_shown_recall"), 1.0);
  // The run is kept, with the picture of where it went wrong.
  EXPECT_TRUE(std::filesystem::exists(out + "/run.tlog"));
  EXPECT_GT(std::filesystem::file_size(out + "/errors.png"), 1000u);
  // Bad usage: exit code 2.
  EXPECT_EQ(talus::testing::run_command(tool + "--world moon").exit_code, 2);
}

}  // namespace
