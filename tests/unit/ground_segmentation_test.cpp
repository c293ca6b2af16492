// Line-fit ground segmentation: analytic terrain labelled as it is (a plane at the sensor's
// height, a gentle slope, a box, a wall, a steep ramp, the floor beyond a ramp's foot, a
// floor below the robot's plinth, the floor seen again past an edge, a wall's foot beside
// the sensor), its scoring against SemanticKITTI
// class ids, the real labelled KITTI scan, and no allocation per scan.
#include "nav/ground_segmentation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <numbers>
#include <vector>

#include "../support/run_command.hpp"
#include "drivers/kitti_bin.hpp"
#include "drivers_test_support.hpp"
#include "rt/allocation_counter.hpp"
#include "tools/eval/ground_score.hpp"

namespace talus::nav {
namespace {

struct Point {
  float x_m, y_m, z_m;
};

// A ring scan like a 32-beam lidar's at `height` above terrain `z(x, y)`: each ray meets
// the terrain where it first dips below it (marching in 2 cm steps).
template <class Terrain>
std::vector<Point> ring_scan(double height_m, Terrain z) {
  std::vector<Point> points;
  for (int beam = 0; beam < 32; ++beam) {
    const double elevation = (-25.0 + 0.75 * beam) * std::numbers::pi / 180.0;
    for (int a = 0; a < 900; ++a) {
      const double azimuth = 2 * std::numbers::pi * a / 900;
      const double dx = std::cos(elevation) * std::cos(azimuth), dy = std::cos(elevation) * std::sin(azimuth);
      const double dz = std::sin(elevation);
      for (double t = 0.5; t < 60.0; t += 0.02) {
        const double x = t * dx, y = t * dy, h = t * dz;  // sensor frame: ground near -height_m
        if (h <= z(x, y) - height_m) {
          points.push_back({static_cast<float>(x), static_cast<float>(y), static_cast<float>(h)});
          break;
        }
      }
    }
  }
  return points;
}

std::vector<GroundLabel> label_all(GroundSegmentation& segmentation, const std::vector<Point>& points) {
  std::vector<GroundLabel> labels(points.size());
  segmentation.label(std::span<const Point>(points), std::span(labels));
  return labels;
}

// The library's defaults but for the sensor height (and, for the platforms' ramps, the
// steepest ground line: navigation.yaml allows 0.30).
GroundSegmentationConfig config_at(double height_m, double max_slope = GroundSegmentationConfig{}.max_slope) {
  GroundSegmentationConfig config;
  config.sensor_height_m = height_m;
  config.max_slope = max_slope;
  return config;
}

// Points of one region of a scene, and how many of them were labelled ground.
struct GroundTally {
  std::size_t points = 0, ground = 0;
};

template <class Region>
GroundTally tally(const std::vector<Point>& points, const std::vector<GroundLabel>& labels, Region in_region) {
  GroundTally t;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!in_region(points[i])) continue;
    ++t.points;
    t.ground += labels[i] == GroundLabel::kGround;
  }
  return t;
}

TEST(GroundSegmentation, FlatGroundIsGroundAndABoxOnItIsNot) {
  // A 0.6 m box 6-8 m ahead, 2 m wide.
  const auto terrain = [](double x, double y) { return x > 6 && x < 8 && std::abs(y) < 1 ? 0.6 : 0.0; };
  const auto points = ring_scan(1.0, terrain);
  GroundSegmentation segmentation(config_at(1.0));
  const auto labels = label_all(segmentation, points);
  std::size_t box_points = 0, ground_points = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    // Ground is what the platform steps over: the floor, and the box's face up to 0.10 m.
    const float height = points[i].z_m + 1.0f;
    if (height > 0.11f) {
      ++box_points;
      EXPECT_EQ(labels[i], GroundLabel::kObstacle) << points[i].x_m << " " << points[i].y_m << " " << points[i].z_m;
    } else if (height < 0.09f) {
      ++ground_points;
      EXPECT_EQ(labels[i], GroundLabel::kGround) << points[i].x_m << " " << points[i].y_m << " " << points[i].z_m;
    }
  }
  EXPECT_GT(box_points, 200u);
  EXPECT_GT(ground_points, 10000u);
  // The ground line under the sensor is the plane 1 m down.
  EXPECT_NEAR(segmentation.ground_z(0, 5.0f), -1.0f, 0.01f);
}

TEST(GroundSegmentation, AGentleSlopeIsGroundASteepWallIsNot) {
  // Rising 8 % ahead (below max_slope 0.15); a 2 m wall 20 m behind.
  const auto terrain = [](double x, double) { return x > 0 ? 0.08 * x : (x < -20 ? 2.0 : 0.0); };
  const auto points = ring_scan(1.2, terrain);
  GroundSegmentation segmentation(config_at(1.2));
  const auto labels = label_all(segmentation, points);
  const GroundTally slope = tally(points, labels, [](const Point& p) { return p.x_m > 1 && p.x_m < 25 && std::abs(p.y_m) < 5; });
  // Face on. Seen edge-on, far out along a segment, the prototypes of a wall's foot climb
  // a few centimetres a bin and read as a slope: a limit of fitting lines per segment.
  const GroundTally wall = tally(points, labels, [](const Point& p) {
    return p.x_m < -20.0f && std::abs(p.y_m) < 10 && p.z_m > -1.2f + 0.3f;
  });
  ASSERT_GT(slope.points, 1000u);
  ASSERT_GT(wall.points, 100u);
  EXPECT_EQ(slope.ground, slope.points);
  EXPECT_EQ(wall.ground, 0u);
}

TEST(GroundSegmentation, ARampSteeperThanTheLimitIsObstacle) {
  // A 30 % ramp from 5 m to 10 m ahead, 4 m wide.
  const auto terrain = [](double x, double y) { return x > 5 && x < 10 && std::abs(y) < 2 ? 0.3 * (x - 5) : 0.0; };
  const auto points = ring_scan(1.0, terrain);
  GroundSegmentation segmentation(config_at(1.0));
  const auto labels = label_all(segmentation, points);
  // On the ramp's upper part, well clear of its foot, and face on (see above).
  const GroundTally ramp = tally(points, labels, [](const Point& p) {
    return p.z_m > -1.0f + 0.4f && p.x_m < 10 && std::abs(p.y_m) < 1.5f;
  });
  ASSERT_GT(ramp.points, 100u);
  EXPECT_EQ(ramp.ground, 0u);
}

TEST(GroundSegmentation, TheFloorBeyondTheFootOfARampTheRobotStandsOnIsGround) {
  // The robot 4.6 m up a 12° ramp (the mine's): behind it the ramp runs down to a floor
  // 0.98 m below its wheels, which a flat line starting near the sensor's ground cannot
  // reach; it is ground because it continues the ramp's line. A 0.5 m box stands on it.
  const double rise = std::tan(12.0 * std::numbers::pi / 180.0);
  const auto terrain = [&](double x, double y) {
    const double ground = std::max(x, -4.6) * rise;
    return x > -8.5 && x < -7.5 && std::abs(y) < 0.5 ? ground + 0.5 : ground;
  };
  const auto points = ring_scan(0.55, terrain);
  GroundSegmentation segmentation(config_at(0.55, 0.30));
  const auto labels = label_all(segmentation, points);
  const auto behind = [](const Point& p) { return p.x_m <= -7.0f && p.x_m >= -12.0f && std::abs(p.y_m) <= 1.5f; };
  const auto raised = [&](const Point& p) { return p.z_m + 0.55f > -4.6f * static_cast<float>(rise) + 0.15f; };
  const GroundTally box = tally(points, labels, [&](const Point& p) { return behind(p) && raised(p); });
  const GroundTally floor = tally(points, labels, [&](const Point& p) {
    return behind(p) && !raised(p) && (p.x_m > -7.4f || p.x_m < -8.6f || std::abs(p.y_m) > 0.6f);
  });
  ASSERT_GT(floor.points, 200u);
  ASSERT_GT(box.points, 20u);
  EXPECT_EQ(floor.ground, floor.points);
  EXPECT_EQ(box.ground, 0u);
}

TEST(GroundSegmentation, AFlatFloorBelowTheSensorsGroundIsGroundAFlatTopAboveItIsNot) {
  // The robot on a 2 m square plinth 0.5 m above a floor: every ring meets the floor
  // (the steepest beam lands 1.18 m out), so the segment's first line is the floor. A
  // 0.5 m box on the floor 6-8 m ahead has its top at the plinth's height.
  const auto terrain = [](double x, double y) {
    if (std::abs(x) < 1 && std::abs(y) < 1) return 0.0;
    return x > 6 && x < 8 && std::abs(y) < 1 ? 0.0 : -0.5;
  };
  const auto points = ring_scan(0.55, terrain);
  GroundSegmentation segmentation(config_at(0.55, 0.30));
  const auto labels = label_all(segmentation, points);
  const auto on_box = [](const Point& p) { return p.x_m > 5.9f && p.x_m < 8.1f && std::abs(p.y_m) < 1.1f; };
  const GroundTally top = tally(points, labels, [&](const Point& p) { return on_box(p) && p.z_m > -0.55f - 0.1f; });
  const GroundTally floor = tally(points, labels, [&](const Point& p) {
    return !on_box(p) && p.z_m < -1.0f && std::hypot(p.x_m, p.y_m) < 15.0f;
  });
  ASSERT_GT(floor.points, 5000u);
  ASSERT_GT(top.points, 50u);
  EXPECT_EQ(floor.ground, floor.points);
  EXPECT_EQ(top.ground, 0u);
}

TEST(GroundSegmentation, TheFloorBelowAnEdgeSeenAgainFartherOutIsGround) {
  // Flat ground to 2 m ahead, then a 0.5 m drop to a floor: no beam sees the drop's face,
  // and the floor reappears 3.8 m out, too far down for a line bridging the unseen
  // stretch (0.27 against max_slope 0.15). It is ground because the steepest ground could
  // have fallen that far over the stretch; the drop itself is the settling's to judge.
  const auto terrain = [](double x, double) { return x < 2 ? 0.0 : -0.5; };
  const auto points = ring_scan(0.55, terrain);
  GroundSegmentation segmentation(config_at(0.55));
  const auto labels = label_all(segmentation, points);
  const GroundTally floor = tally(points, labels, [](const Point& p) { return p.x_m > 4 && p.x_m < 12 && std::abs(p.y_m) < 1; });
  ASSERT_GT(floor.points, 300u);
  EXPECT_EQ(floor.ground, floor.points);
}

TEST(GroundSegmentation, AWallsFootInsideTheBlindRadiusIsNotGround) {
  // A VLP-16 0.55 m up (the Husky's) sees no ground within 2.05 m (15° down). Beside a wall
  // there — which hides the floor behind it — its lowest returns fit a flat line 0.33 m
  // above the ground below it, near enough for a first line, and the wall above them passed
  // for obstacles a few centimetres high: the Husky, started 0.2 m from a wall, turned into
  // it. Here, straight ahead, that line from 0.5 to 1.5 m and the wall 0.2 m above it.
  std::vector<Point> points;
  for (int k = 0; k <= 20; ++k) {
    const auto r = static_cast<float>(0.5 + 0.05 * k);
    points.push_back({r, 0.01f, -0.22f});
    points.push_back({r, 0.01f, -0.02f});
  }
  GroundSegmentationConfig config = config_at(0.55, 0.30);
  config.step_height_m = 0.10;
  GroundSegmentation unaware(config);
  const auto fooled = label_all(unaware, points);
  EXPECT_EQ(std::count(fooled.begin(), fooled.end(), GroundLabel::kGround), 21);  // the line's own points
  EXPECT_NEAR(unaware.height_above_ground(1), 0.2f, 1e-4f);
  config.blind_radius_m = 0.55 / std::tan(15 * std::numbers::pi / 180);
  GroundSegmentation segmentation(config);
  const auto labels = label_all(segmentation, points);
  EXPECT_EQ(std::count(labels.begin(), labels.end(), GroundLabel::kUnknown), 42);  // no ground seen there
  // Ground rising from under the sensor at up to max_slope is still ground there: a 12°
  // ramp from 0.3 m on.
  std::vector<Point> ramp;
  for (int k = 0; k <= 60; ++k) {
    const double r = 0.5 + 0.1 * k;
    ramp.push_back({static_cast<float>(r), 0.01f, static_cast<float>(-0.55 + 0.21 * (r - 0.3))});
  }
  const auto on_ramp = label_all(segmentation, ramp);
  EXPECT_EQ(std::count(on_ramp.begin(), on_ramp.end(), GroundLabel::kGround), 61);
}

TEST(GroundSegmentation, PointsOutOfRangeOrNotFiniteAreUnknown) {
  std::vector<Point> points = {{100.0f, 0.0f, -1.0f}, {NAN, 0.0f, 0.0f}, {0.0f, INFINITY, 0.0f}};
  GroundSegmentation segmentation(config_at(1.0));
  for (const GroundLabel label : label_all(segmentation, points)) EXPECT_EQ(label, GroundLabel::kUnknown);
}

TEST(GroundSegmentation, LabellingAScanAllocatesNothing) {
  const auto points = ring_scan(1.0, [](double, double) { return 0.0; });
  GroundSegmentation segmentation(config_at(1.0));
  std::vector<GroundLabel> labels(points.size());
  const std::uint64_t before = rt::allocation_counter::count();
  rt::allocation_counter::arm();
  segmentation.label(std::span<const Point>(points), std::span(labels));
  rt::allocation_counter::disarm();
  EXPECT_EQ(rt::allocation_counter::count(), before);
}

TEST(GroundScore, CountsEachCaseAndSkipsUnlabelled) {
  using L = GroundLabel;
  const std::vector<L> labels = {L::kGround, L::kGround, L::kObstacle, L::kUnknown, L::kObstacle, L::kGround};
  const std::vector<std::uint16_t> classes = {40, 10, 72, 48, 50, 0};
  const eval::GroundScore s = eval::score_ground(labels, classes);
  EXPECT_EQ(s.true_positives, 1u);   // road as ground
  EXPECT_EQ(s.false_positives, 1u);  // a car as ground
  EXPECT_EQ(s.false_negatives, 2u);  // terrain as obstacle, sidewalk left unknown
  EXPECT_EQ(s.true_negatives, 1u);   // a building as obstacle
  EXPECT_EQ(s.not_scored, 1u);       // unlabelled
  EXPECT_DOUBLE_EQ(s.precision(), 0.5);
  EXPECT_DOUBLE_EQ(s.recall(), 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(s.f1(), 0.4);
}

// Regression bound on the one labelled scan (BENCHMARKS.md has the figures).
TEST(GroundSegmentationRealScan, KittiScanScoresAsRecorded) {
  TALUS_REQUIRE_DATA_FILE(bin, "kitti/semantic_000000.bin");
  TALUS_REQUIRE_DATA_FILE(label, "kitti/semantic_000000.label");
  std::string error;
  const auto cloud = drivers::read_kitti_bin(bin, error);
  ASSERT_TRUE(cloud) << error;
  const auto classes = eval::read_semantic_kitti_labels(label, error);
  ASSERT_TRUE(classes) << error;
  ASSERT_EQ(classes->size(), 122'626u);
  ASSERT_EQ(classes->size(), cloud->points.size());
  GroundSegmentation segmentation(GroundSegmentationConfig{});
  std::vector<GroundLabel> labels(cloud->points.size());
  segmentation.label(std::span<const drivers::CloudPoint>(cloud->points), std::span(labels));
  const eval::GroundScore s = eval::score_ground(labels, *classes);
  EXPECT_EQ(s.not_scored, 918u);
  EXPECT_EQ(s.true_positives, 49'576u);
  EXPECT_EQ(s.false_positives, 3'412u);
  EXPECT_EQ(s.false_negatives, 620u);
  EXPECT_GT(s.f1(), 0.95);
}

TEST(TalusEvalGround, ScoresADirectoryAndEndsWithJson) {
  TALUS_REQUIRE_DATA_FILE(bin, "kitti/semantic_000000.bin");
  const std::string tool = std::string(TALUS_BINARY_DIR) + "/talus-eval ground ";
  const auto dir = std::filesystem::path(bin).parent_path().string();
  const auto run = testing::run_command(tool + "--dir " + dir + " --repeat 1");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const std::string last = run.output.substr(run.output.rfind('\n', run.output.size() - 2) + 1);
  EXPECT_EQ(last.rfind("{\"scans\": 1, \"precision\": 0.9356, \"recall\": 0.9876, \"f1\": 0.9609, ", 0), 0u) << last;
  // A label file that does not match its scan is refused with exit code 2.
  const auto mismatch = testing::run_command(tool + "--bin " + bin + " --label " + bin);
  EXPECT_EQ(mismatch.exit_code, 2);
  EXPECT_NE(mismatch.output.find("labels for 122626 points"), std::string::npos) << mismatch.output;
  EXPECT_EQ(testing::run_command(tool).exit_code, 2);
}

}  // namespace
}  // namespace talus::nav
