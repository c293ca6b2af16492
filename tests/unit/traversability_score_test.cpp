// Scoring a costmap against the ground truth, cell by cell, on a hand-made case: a band of
// obstacle across a small hazard map, and a costmap whose every verdict is chosen, so each
// tally has a value worked out by hand. The boundary cells of the band are not scored;
// the error map holds each error at its truth cell; a cell is called traversable only if
// every heading was judged. On a small world, a hazard counts as shown only where the
// returns of the fused scans reached what makes it one.
#include "tools/eval/traversability_score.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "platform/sim/world/world_loader.hpp"

namespace {

using talus::nav::CellCost;
using talus::nav::kHeadings;
using talus::platform::sim::Hazard;

constexpr std::size_t kSide = 20;  // 2 m at 0.1 m, both grids
constexpr double kResolution = 0.1;

// Truth: obstacle in columns 13-16 (x in [0.3, 0.7) m), traversable elsewhere.
talus::platform::sim::HazardMap band_map() {
  talus::platform::sim::HazardMap map;
  map.origin_x_m = -1.0;
  map.origin_y_m = -1.0;
  map.resolution_m = kResolution;
  map.cells_x = map.cells_y = kSide;
  map.cells.assign(kSide * kSide, Hazard::kSafe);
  for (std::size_t iy = 0; iy < kSide; ++iy) {
    for (std::size_t ix = 13; ix <= 16; ++ix) map.cells[iy * kSide + ix] = Hazard::kObstacle;
  }
  return map;
}

void set(talus::nav::Costmap& costmap, std::size_t cx, std::size_t cy, CellCost cost) {
  for (std::size_t h = 0; h < kHeadings; ++h) costmap.cells[(cy * kSide + cx) * kHeadings + h] = cost;
}

TEST(TraversabilityScore, TalliesEachVerdictAgainstTheTruthOffItsBoundaries) {
  const auto map = band_map();
  const talus::eval::ScoredTruth truth(map);
  talus::nav::Costmap costmap;
  costmap.cells.assign(kSide * kSide * kHeadings, CellCost{10, talus::nav::kReasonNone});
  for (std::size_t cy = 0; cy < kSide; ++cy) {
    // Lethal one column early (12, a boundary cell: not held against it) through 16.
    for (std::size_t cx = 12; cx <= 16; ++cx) set(costmap, cx, cy, {talus::nav::kCostLethal, talus::nav::kReasonStep});
  }
  set(costmap, 14, 3, CellCost{20, talus::nav::kReasonNone});  // a miss inside the band
  set(costmap, 2, 2, {talus::nav::kCostLethal, talus::nav::kReasonRoughness});  // a false positive
  for (std::size_t cy = 15; cy < kSide; ++cy) {
    for (std::size_t cx = 0; cx < kSide; ++cx) set(costmap, cx, cy, {});  // unseen
  }

  talus::eval::TraversabilityScore score;
  talus::eval::ErrorMap errors(map);
  talus::eval::score_costmap(costmap, kSide, kResolution, {}, truth, 0, 10.0, score, &errors);

  EXPECT_EQ(score.costmaps, 1u);
  EXPECT_EQ(score.boundary_cells, 4u * kSide);  // columns 12, 13, 16, 17
  const talus::eval::HazardTally& obstacle = score.by_hazard[static_cast<std::size_t>(Hazard::kObstacle)];
  EXPECT_EQ(obstacle.cells, 2u * kSide);  // columns 14 and 15
  EXPECT_EQ(obstacle.unknown, 2u * 5);
  EXPECT_EQ(obstacle.lethal, 29u);
  EXPECT_EQ(obstacle.missed(), 1u);
  EXPECT_DOUBLE_EQ(obstacle.recall(), 29.0 / 30.0);
  EXPECT_DOUBLE_EQ(obstacle.unknown_share(), 10.0 / 40.0);
  EXPECT_EQ(score.hazards().lethal, 29u);
  EXPECT_EQ(score.safe_seen, 14u * 15);  // columns 0-11 and 18-19, rows 0-14
  EXPECT_EQ(score.safe_lethal, 1u);
  EXPECT_EQ(score.safe_lethal_by_reason[3], 1u);  // roughness
  EXPECT_EQ(score.safe_lethal_by_reason[1], 0u);
  EXPECT_DOUBLE_EQ(score.false_positive_rate(), 1.0 / 210.0);
  // The error map holds the two errors where they are in the truth, and nothing else.
  std::uint32_t false_positives = 0, misses = 0;
  for (std::size_t i = 0; i < kSide * kSide; ++i) {
    false_positives += errors.false_positives(i);
    misses += errors.misses(i);
  }
  EXPECT_EQ(false_positives, 1u);
  EXPECT_EQ(errors.false_positives(2 * kSide + 2), 1u);
  EXPECT_EQ(misses, 1u);
  EXPECT_EQ(errors.misses(3 * kSide + 14), 1u);
}

TEST(TraversabilityScore, PlacesCellsByTheTruePose) {
  // The robot turned a half turn about the map's centre: the costmap's column 5 (x = -0.45
  // m in the robot frame) lands on the map's column 14, inside the band.
  const auto map = band_map();
  const talus::eval::ScoredTruth truth(map);
  talus::nav::Costmap costmap;
  costmap.cells.assign(kSide * kSide * kHeadings, CellCost{10, talus::nav::kReasonNone});
  for (std::size_t cy = 0; cy < kSide; ++cy) set(costmap, 5, cy, {talus::nav::kCostLethal, talus::nav::kReasonStep});
  talus::platform::sim::TruePose pose;
  pose.yaw_rad = 3.141592653589793;
  talus::eval::TraversabilityScore score;
  talus::eval::score_costmap(costmap, kSide, kResolution, pose, truth, 0, 10.0, score);
  const talus::eval::HazardTally& obstacle = score.by_hazard[static_cast<std::size_t>(Hazard::kObstacle)];
  EXPECT_EQ(obstacle.lethal, kSide);      // column 14 found
  EXPECT_EQ(obstacle.missed(), kSide);    // column 15 (the costmap's 4) called traversable
  EXPECT_EQ(score.safe_lethal, 0u);
}

TEST(TraversabilityScore, CallsACellTraversableOnlyWhenEveryHeadingWasJudged) {
  const auto map = band_map();
  const talus::eval::ScoredTruth truth(map);
  talus::nav::Costmap costmap;
  costmap.cells.assign(kSide * kSide * kHeadings, CellCost{});  // unseen everywhere
  // In the band (14, 5) and off it (5, 5): two headings judged traversable, the rest unseen.
  for (const std::size_t cx : {std::size_t{5}, std::size_t{14}}) {
    costmap.cells[(5 * kSide + cx) * kHeadings + 0] = CellCost{10, talus::nav::kReasonNone};
    costmap.cells[(5 * kSide + cx) * kHeadings + 4] = CellCost{10, talus::nav::kReasonNone};
  }
  // (5, 6): every heading judged, one lethal: a false positive, judged or not.
  set(costmap, 5, 6, CellCost{10, talus::nav::kReasonNone});
  costmap.cells[(6 * kSide + 5) * kHeadings + 2] = CellCost{talus::nav::kCostLethal, talus::nav::kReasonStep};
  talus::eval::TraversabilityScore score;
  talus::eval::score_costmap(costmap, kSide, kResolution, {}, truth, 0, 10.0, score);
  const talus::eval::HazardTally& obstacle = score.by_hazard[static_cast<std::size_t>(Hazard::kObstacle)];
  EXPECT_EQ(obstacle.unknown, obstacle.cells);  // (14, 5) is not a miss: it was not judged at every heading
  EXPECT_EQ(obstacle.missed(), 0u);
  EXPECT_EQ(score.safe_seen, 1u);  // (5, 6) alone
  EXPECT_EQ(score.safe_lethal, 1u);
}

TEST(TraversabilityScore, CountsAHazardAsShownWhereTheFusedScansReturnsReachedIt) {
  // A 0.4 m box (above a 0.13 m clearance) on flat ground; a Husky-sized platform.
  const auto world = talus::platform::sim::load_world_text(
      "name: t\nseed: 1\nresolution_m: 0.05\ntime_limit_s: 10\nextent: {size_x_m: 10, size_y_m: 10}\n"
      "terrain: {type: flat}\nstart: {x_m: 1, y_m: 1}\ngoals: [{x_m: 2, y_m: 2}]\nfeatures:\n"
      "  - {type: box, x_m: 5, y_m: 5, size_x_m: 0.4, size_y_m: 0.4, size_z_m: 0.4}\n",
      "t.yaml", 0);
  const talus::platform::sim::ShownHazards shown(*world, {1.0, 0.7, 0.13, 0.10, 0.44});
  talus::eval::ScoredTruth truth(shown);
  // The robot at (4, 5) facing +y: robot-frame (0, -1) is the world's (5, 5), the box's top.
  talus::platform::sim::TruePose pose;
  pose.x_m = 4;
  pose.y_m = 5;
  pose.yaw_rad = 1.5707963267948966;
  const std::vector<talus::nav::LabelledPoint> ground{{0.0f, 2.5f, 0.0f, 0.0f, talus::nav::GroundLabel::kGround}};
  const std::vector<talus::nav::LabelledPoint> box{{0.0f, -1.0f, 0.4f, 0.4f, talus::nav::GroundLabel::kObstacle}};
  const std::size_t near_box = truth.at(5.4, 5.0)->index;
  ASSERT_EQ(shown.map().cells[near_box], Hazard::kObstacle);  // the box under the footprint's end
  truth.add_returns(ground, pose, 7);  // the ground at (1.5, 5): far from the box
  EXPECT_FALSE(truth.shown(near_box, 7));
  truth.add_returns(box, pose, 8);
  EXPECT_TRUE(truth.shown(near_box, 8));
  EXPECT_TRUE(truth.shown(near_box, 5));
  EXPECT_FALSE(truth.shown(near_box, 9));  // scan 8 is no longer in the fused ring
  // Without the world the truth shows nothing.
  const talus::eval::ScoredTruth map_only(shown.map());
  EXPECT_FALSE(map_only.shown(near_box, 0));
}

}  // namespace
