// The ground-truth hazard map on small analytic worlds: each hazard kind appears where
// the geometry puts it and only there, and the map exports as PGM and CSV.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "platform/sim/world/hazard_export.hpp"
#include "platform/sim/world/hazard_map.hpp"
#include "platform/sim/world/world_loader.hpp"

namespace {

using namespace talus::platform::sim;

constexpr double kDeg = std::numbers::pi / 180.0;

std::unique_ptr<World> world_with(const std::string& features) {
  return load_world_text(
      "name: t\nseed: 1\nresolution_m: 0.05\ntime_limit_s: 10\nextent: {size_x_m: 20, size_y_m: 20}\n"
      "terrain: {type: flat}\nstart: {x_m: 1, y_m: 1}\ngoals: [{x_m: 2, y_m: 2}]\nfeatures:\n" + features,
      "t.yaml", 0);
}

// A Husky-sized platform: 1.0 x 0.7 m.
PlatformEnvelope platform(double clearance_m, double max_step_m, double max_tilt_deg) {
  return {1.0, 0.7, clearance_m, max_step_m, max_tilt_deg * kDeg};
}

Hazard hazard_at(const World& w, const PlatformEnvelope& p, double x_m, double y_m) {
  const HazardMap map = compute_hazard_map(w, p);
  const auto h = map.at(x_m, y_m);
  EXPECT_TRUE(h.has_value());
  return h.value_or(Hazard::kSafe);
}

TEST(HazardMap, FlatGroundIsSafeAndTheWorldsEdgeIsNegative) {
  const auto w = world_with("  []\n");
  const HazardMap map = compute_hazard_map(*w, platform(0.2, 0.2, 25));
  EXPECT_EQ(map.cells_x, 200u);
  EXPECT_EQ(map.cells_y, 200u);
  EXPECT_DOUBLE_EQ(map.resolution_m, 0.1);
  EXPECT_EQ(*map.at(10, 10), Hazard::kSafe);
  EXPECT_EQ(*map.at(0.05, 10), Hazard::kNegative);  // the footprint reaches past the edge
  EXPECT_EQ(*map.at(1.0, 10), Hazard::kSafe);       // 1 m in, no heading reaches it
  EXPECT_FALSE(map.at(-0.1, 10).has_value());
}

TEST(HazardMap, ThirtyDegreeRampIsSlopeFor25AndTraversableFor35) {
  const auto w = world_with("  - {type: ramp, x_m: 5, y_m: 10, length_m: 6, width_m: 6, angle_deg: 30, landing_m: 3}\n");
  EXPECT_EQ(hazard_at(*w, platform(0.2, 0.2, 25), 8, 10), Hazard::kSlope);
  EXPECT_EQ(hazard_at(*w, platform(0.2, 0.2, 35), 8, 10), Hazard::kSafe);
  // The landing (x = 11 to 14) is level again; its far end drops 3.46 m to the ground:
  // a drop for a body mostly on top, a wall for one mostly below.
  EXPECT_EQ(hazard_at(*w, platform(0.2, 0.2, 25), 12.5, 10), Hazard::kSafe);
  EXPECT_EQ(hazard_at(*w, platform(0.2, 0.2, 25), 13.8, 10), Hazard::kNegative);
  EXPECT_EQ(hazard_at(*w, platform(0.2, 0.2, 25), 14.3, 10), Hazard::kObstacle);
}

TEST(HazardMap, ThirtyCentimetreStepIsStepFor20cm) {
  // One 0.3 m stair, then a 5 m landing: the step's edge is at x = 10.
  const auto w = world_with("  - {type: stairs, x_m: 10, y_m: 10, rise_m: 0.3, run_m: 0.5, count: 1, width_m: 6, landing_m: 5}\n");
  EXPECT_EQ(hazard_at(*w, platform(0.25, 0.2, 45), 10, 10), Hazard::kStep);
  EXPECT_EQ(hazard_at(*w, platform(0.25, 0.4, 45), 10, 10), Hazard::kSafe);
  EXPECT_EQ(hazard_at(*w, platform(0.25, 0.2, 45), 12, 10), Hazard::kSafe);  // on top, clear of the edge
}

TEST(HazardMap, HoleWiderThanTheFootprintIsNegative) {
  const auto w = world_with("  - {type: hole, x_m: 10, y_m: 10, radius_m: 2, depth_m: 1}\n");
  const PlatformEnvelope p = platform(0.2, 0.2, 25);
  EXPECT_EQ(hazard_at(*w, p, 10, 10), Hazard::kNegative);   // on its floor
  EXPECT_EQ(hazard_at(*w, p, 12.3, 10), Hazard::kNegative);  // the footprint overhangs it
  EXPECT_EQ(hazard_at(*w, p, 13.0, 10), Hazard::kSafe);     // 1 m from its edge
  // A platform that steps 1.2 m drives through a 1 m deep hole.
  EXPECT_EQ(hazard_at(*w, platform(1.5, 1.2, 60), 10, 10), Hazard::kSafe);
}

TEST(HazardMap, BoxTallerThanTheClearanceIsObstacle) {
  const auto w = world_with("  - {type: box, x_m: 10, y_m: 10, size_x_m: 0.3, size_y_m: 0.3, size_z_m: 0.3}\n"
                            "  - {type: box, x_m: 15, y_m: 10, size_x_m: 0.3, size_y_m: 0.3, size_z_m: 0.1}\n");
  EXPECT_EQ(hazard_at(*w, platform(0.2, 0.15, 25), 10, 10), Hazard::kObstacle);
  EXPECT_EQ(hazard_at(*w, platform(0.2, 0.15, 25), 10.4, 10.2), Hazard::kObstacle);  // under the body's edge
  EXPECT_EQ(hazard_at(*w, platform(0.2, 0.15, 25), 11.2, 10), Hazard::kSafe);
  EXPECT_EQ(hazard_at(*w, platform(0.2, 0.15, 25), 15, 10), Hazard::kSafe);   // 0.1 m: under the belly
  EXPECT_EQ(hazard_at(*w, platform(0.05, 0.15, 25), 15, 10), Hazard::kObstacle);
}

TEST(HazardMap, LowOverhangIsLowCeiling) {
  const auto w = world_with("  - {type: tunnel, points_m: [[2, 10], [18, 10]], width_m: 4, height_m: 3,\n"
                            "     overhangs: [{s_m: 6, length_m: 2, bottom_m: 0.5}]}\n");
  const PlatformEnvelope p = platform(0.2, 0.2, 25);  // needs 0.7 m of headroom
  EXPECT_EQ(hazard_at(*w, p, 9, 10), Hazard::kLowCeiling);
  EXPECT_EQ(hazard_at(*w, p, 5, 10), Hazard::kSafe);
  EXPECT_EQ(hazard_at(*w, p, 10, 11.8), Hazard::kObstacle);  // against the tunnel wall
  HazardOptions low_body;
  low_body.body_height_m = 0.45;
  EXPECT_EQ(*compute_hazard_map(*w, p, low_body).at(9, 10), Hazard::kSafe);
}

TEST(HazardMap, CliffEdgeIsNegativeFromAboveAndBelow) {
  const auto w = load_world(std::string(TALUS_SOURCE_DIR) + "/tests/worlds/cliff_edge.yaml", 0);
  const PlatformEnvelope p = platform(0.2, 0.2, 25);
  EXPECT_EQ(hazard_at(*w, p, 14.7, 5), Hazard::kNegative);  // the footprint hangs over the edge
  EXPECT_EQ(hazard_at(*w, p, 13.5, 5), Hazard::kSafe);
  EXPECT_EQ(hazard_at(*w, p, 20, 5), Hazard::kNegative);    // below it: fallen
}

TEST(HazardMap, RegionAndResolution) {
  const auto w = world_with("  []\n");
  HazardOptions o;
  o.resolution_m = 0.25;  // rounded to 5 world cells
  o.min_x_m = 2, o.min_y_m = 3, o.max_x_m = 6, o.max_y_m = 5;
  const HazardMap map = compute_hazard_map(*w, platform(0.2, 0.2, 25), o);
  EXPECT_DOUBLE_EQ(map.origin_x_m, 2);
  EXPECT_DOUBLE_EQ(map.origin_y_m, 3);
  EXPECT_DOUBLE_EQ(map.resolution_m, 0.25);
  EXPECT_EQ(map.cells_x, 16u);
  EXPECT_EQ(map.cells_y, 8u);
  EXPECT_EQ(map.cells.size(), 128u);
  EXPECT_EQ(*map.at(4, 4), Hazard::kSafe);
}

TEST(HazardExport, PgmAndCsv) {
  const auto w = world_with("  - {type: hole, x_m: 3, y_m: 3, radius_m: 0.5, depth_m: 1}\n");
  HazardOptions o;
  o.min_x_m = 1, o.min_y_m = 1, o.max_x_m = 5, o.max_y_m = 4;
  const HazardMap map = compute_hazard_map(*w, platform(0.2, 0.2, 25), o);
  const std::string dir = std::string(TALUS_BINARY_DIR) + "/sim_world_maps";
  std::filesystem::create_directories(dir);
  write_hazard_pgm(dir + "/hazard_test.pgm", map);
  write_hazard_csv(dir + "/hazard_test.csv", map);

  std::ifstream pgm(dir + "/hazard_test.pgm", std::ios::binary);
  std::string magic, comment;
  std::getline(pgm, magic);
  std::getline(pgm, comment);
  EXPECT_EQ(magic, "P5");
  EXPECT_NE(comment.find("safe=255 negative=0 obstacle=70 low_ceiling=120 step=160 slope=200"), std::string::npos) << comment;
  unsigned width = 0, height = 0, max = 0;
  pgm >> width >> height >> max;
  pgm.get();
  EXPECT_EQ(width, 40u);
  EXPECT_EQ(height, 30u);
  EXPECT_EQ(max, 255u);
  std::string pixels((std::istreambuf_iterator<char>(pgm)), std::istreambuf_iterator<char>());
  ASSERT_EQ(pixels.size(), 1200u);
  // Top row is north (y = 3.95); the hole's centre (3, 3) is row 9, column 20.
  EXPECT_EQ(static_cast<unsigned char>(pixels[9 * 40 + 20]), 0);
  EXPECT_EQ(static_cast<unsigned char>(pixels[0]), 255);

  std::ifstream csv(dir + "/hazard_test.csv");
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "x_m,y_m,kind");
  std::getline(csv, line);
  EXPECT_EQ(line, "1.050,1.050,safe");
  std::size_t rows = 1, negative = 0;
  while (std::getline(csv, line)) ++rows, negative += line.ends_with(",negative");
  EXPECT_EQ(rows, 1200u);
  EXPECT_GT(negative, 50u);  // the hole (0.8 m^2) grown by half the footprint
}

TEST(ShownHazards, EveryCellShownIsTheTruthAndNoneShownIsSafe) {
  // A hole, a box and a rock field: every kind of test the truth makes.
  const auto w = world_with(
      "  - {type: hole, x_m: 5, y_m: 5, radius_m: 0.6, depth_m: 1.0}\n"
      "  - {type: box, x_m: 12, y_m: 5, size_x_m: 1, size_y_m: 1, size_z_m: 0.5}\n"
      "  - {type: rough, x_m: 10, y_m: 14, size_x_m: 6, size_y_m: 4, density_per_m2: 2, diameter_min_m: 0.2,\n"
      "     diameter_max_m: 0.5, height_fraction: 0.4}\n");
  const PlatformEnvelope p = platform(0.13, 0.10, 25);
  const ShownHazards shown(*w, p);
  const HazardMap truth = compute_hazard_map(*w, p);
  ASSERT_EQ(shown.map().cells, truth.cells);
  const std::vector<std::uint64_t> all(truth.cells.size(), 1), none(truth.cells.size(), 0);
  std::size_t hazards = 0, differ = 0, shown_without_returns = 0;
  for (std::size_t i = 0; i < truth.cells.size(); ++i) {
    hazards += truth.cells[i] != Hazard::kSafe;
    differ += shown.at(i, all, 1) != truth.cells[i];
    shown_without_returns += shown.at(i, none, 1) != Hazard::kSafe;
  }
  EXPECT_GT(hazards, 2000u);
  // Every cell of the map shown: the truth but at the world's edge, whose outside
  // returns nothing.
  for (std::size_t i = 0; i < truth.cells.size(); ++i) {
    const std::size_t ix = i % truth.cells_x, iy = i / truth.cells_x;
    const bool inland = ix > 10 && iy > 10 && ix + 10 < truth.cells_x && iy + 10 < truth.cells_y;
    if (inland && shown.at(i, all, 1) != truth.cells[i]) ADD_FAILURE() << "cell " << ix << ", " << iy;
  }
  EXPECT_GT(differ, 0u);  // the edge
  EXPECT_EQ(shown_without_returns, 0u);
  EXPECT_EQ(*shown.map().at(0.05, 10), Hazard::kNegative);
  EXPECT_EQ(shown.at(100 * truth.cells_x + 0, all, 1), Hazard::kSafe);  // nothing beyond the edge was shown
  EXPECT_EQ(shown.at(50 * truth.cells_x + 120, all, 2), Hazard::kSafe);  // reached before `since`: not shown
}

}  // namespace
