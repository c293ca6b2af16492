// The mid-range layer on analytic scenes: a rock under the noise floor is ignored where a
// boulder is lethal; scans register through their poses (a scan taken turned and moved
// puts the boulder at its world cell); the window forgets a scan N scans later; what the
// window no longer sees stays as last seen until the grid rolls past it; an update
// allocates nothing.
#include "nav/mid_range_layer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "rt/allocation_counter.hpp"

namespace talus::nav {
namespace {

struct Box {
  double x_m, y_m, half_m, height_m;  // robot frame
};

// Ground every 0.1 m within 20 m of the robot, z = 0, and the tops of `boxes` as
// obstacle points their height above it.
std::vector<LabelledPoint> scan(const std::vector<Box>& boxes) {
  std::vector<LabelledPoint> points;
  for (double x = -19.95; x < 20; x += 0.1) {
    for (double y = -19.95; y < 20; y += 0.1) {
      bool on_box = false;
      for (const Box& b : boxes) {
        if (std::abs(x - b.x_m) <= b.half_m && std::abs(y - b.y_m) <= b.half_m) {
          points.push_back({static_cast<float>(x), static_cast<float>(y), static_cast<float>(b.height_m),
                            static_cast<float>(b.height_m), GroundLabel::kObstacle});
          on_box = true;
        }
      }
      if (!on_box) points.push_back({static_cast<float>(x), static_cast<float>(y), 0.f, 0.f, GroundLabel::kGround});
    }
  }
  return points;
}

// A Husky's footprint over the mid-range model: 0.3 m cells to 50 m, clearance raised to
// the 0.3 m noise floor.
MidRangeConfig husky() {
  MidRangeConfig c;
  c.settling.length_m = 1.0;
  c.settling.width_m = 0.6;
  c.settling.clearance_m = 0.3;
  c.settling.body_height_m = 0.4;
  c.settling.max_tilt_rad = 25 * std::numbers::pi / 180;
  c.settling.max_roughness_m = 0.1;
  c.settling.max_step_m = 0.3;
  c.settling.resolution_m = 0.3;
  c.settling.cells_per_side = 334;
  c.scans = 3;
  c.max_points_per_scan = 200'000;
  return c;
}

void add(MidRangeLayer& layer, const std::vector<LabelledPoint>& points, const CostmapPose& pose) {
  layer.add_scan(std::span<const LabelledPoint>(points), pose);
}

TEST(MidRangeLayer, ARockUnderTheNoiseFloorIsIgnoredABoulderIsLethal) {
  MidRangeLayer layer(husky());
  add(layer, scan({{8, 3, 0.2, 0.2}, {12, -4, 0.3, 0.6}}), {});
  layer.update();
  const CellCost rock = layer.worst(8, 3), boulder = layer.worst(12, -4), open = layer.worst(-5, 5);
  EXPECT_LE(rock.cost, kCostMaxTraversable);
  EXPECT_EQ(rock.reasons & kReasonStep, 0);
  EXPECT_EQ(boulder, (CellCost{kCostLethal, kReasonStep}));
  EXPECT_LE(open.cost, kCostMaxTraversable);
  EXPECT_EQ(layer.worst(60, 0), (CellCost{kCostUnknown, kReasonUnknown}));  // beyond the grid
  EXPECT_EQ(layer.worst(0, 45), (CellCost{kCostUnknown, kReasonUnknown}));  // in the grid, never seen
}

TEST(MidRangeLayer, AScanRegistersThroughItsPose) {
  MidRangeLayer layer(husky());
  // Taken at (5, 2) turned 90° left: the boulder at (12, -4) of the odometry frame is at
  // (-6, -7) of the robot's.
  add(layer, scan({{-6, -7, 0.3, 0.6}}), {5, 2, std::numbers::pi / 2, 0, 0});
  layer.update();
  EXPECT_EQ(layer.worst(12, -4).cost, kCostLethal);
  EXPECT_LE(layer.worst(-6, -7).cost, kCostMaxTraversable);
}

TEST(MidRangeLayer, TheWindowForgetsAScanNScansLater) {
  MidRangeLayer layer(husky());  // 3 scans
  add(layer, scan({{12, -4, 0.3, 0.6}}), {});
  const auto open = scan({});
  add(layer, open, {});
  add(layer, open, {});
  layer.update();
  EXPECT_EQ(layer.worst(12, -4).cost, kCostLethal);
  add(layer, open, {});  // the boulder's scan leaves the window
  layer.update();
  EXPECT_LE(layer.worst(12, -4).cost, kCostMaxTraversable);
  EXPECT_EQ(layer.scans_in_window(), 3u);
}

TEST(MidRangeLayer, CellsOutOfSightStayAsLastSeenUntilTheGridRollsPast) {
  MidRangeLayer layer(husky());
  add(layer, scan({{12, -4, 0.3, 0.6}}), {});
  layer.update();
  // 40 m on, the boulder is beyond the new scans' 20 m but still in the 50 m grid.
  const auto open = scan({});
  for (int k = 0; k < 3; ++k) add(layer, open, {40, 0, 0, k, 0});
  layer.update();
  EXPECT_EQ(layer.worst(12, -4).cost, kCostLethal);
  // 80 m on, the grid (x from 30 to 130 m) has rolled past it.
  for (int k = 0; k < 3; ++k) add(layer, open, {80, 0, 0, k, 0});
  layer.update();
  EXPECT_EQ(layer.worst(12, -4), (CellCost{kCostUnknown, kReasonUnknown}));
  EXPECT_LE(layer.worst(85, 3).cost, kCostMaxTraversable);
}

TEST(MidRangeLayer, AnUpdateAllocatesNothing) {
  MidRangeLayer layer(husky());
  const auto points = scan({{12, -4, 0.3, 0.6}});
  const std::uint64_t before = rt::allocation_counter::count();
  rt::allocation_counter::arm();
  add(layer, points, {1, 2, 0.3, 0, 0});
  layer.update();
  rt::allocation_counter::disarm();
  EXPECT_EQ(rt::allocation_counter::count(), before);
}

}  // namespace
}  // namespace talus::nav
