// Settling on analytic terrain: a plane at a known slope gives that slope at every
// heading; the whole grid at once agrees with each pose settled alone; a box under the
// belly is found at the cells whose footprint covers it; a hole
// wider than the footprint reads negative (lethal when its floor is seen, unknown when
// occluded) and unseen ground unknown; a stair flight
// passes in stair mode for the tracked robot and fails in average mode; the moments'
// plane fit and the summed-area tables are exact.
#include "nav/settling.hpp"
#include "nav/short_range_layer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "rt/allocation_counter.hpp"

namespace talus::nav {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// Husky-like: 1.0 x 0.6 m, 0.13 m clearance, 25° tilt limit.
SettlingConfig husky() {
  SettlingConfig c;
  c.length_m = 1.0;
  c.width_m = 0.6;
  c.clearance_m = 0.13;
  c.body_height_m = 0.26;
  c.max_tilt_rad = 25 * kDeg;
  c.max_step_m = 0.10;
  return c;
}

// Telemax-like: 1.1 x 0.46 m, 0.12 m clearance, 45° tilt limit, 0.40 m step.
SettlingConfig telemax(bool stair_mode) {
  SettlingConfig c;
  c.length_m = 1.1;
  c.width_m = 0.46;
  c.clearance_m = 0.12;
  c.body_height_m = 0.60;
  c.max_tilt_rad = 45 * kDeg;
  c.max_step_m = 0.40;
  c.stair_mode = stair_mode;
  return c;
}

// Ground points every 5 cm over the grid where `z` is finite (NaN: a hole, no return).
template <class Terrain>
void lay_ground(Settler& settler, Terrain z) {
  for (double x = -9.975; x < 10; x += 0.05) {
    for (double y = -9.975; y < 10; y += 0.05) {
      const double h = z(x, y);
      if (!std::isnan(h)) settler.add_ground(x, y, h);
    }
  }
}

TEST(PlaneFit, RecoversAPlaneExactlyAndItsResidual) {
  PointMoments m;
  for (int i = 0; i < 10; ++i) {
    for (int j = 0; j < 10; ++j) m.add(100.0 + i * 0.1, -50.0 + j * 0.1, 0.3 * (100.0 + i * 0.1) - 0.2 * (-50.0 + j * 0.1) + 4);
  }
  const PlaneFit fit = fit_plane(m, 100.5, -49.5);
  ASSERT_TRUE(fit.valid);
  EXPECT_NEAR(fit.slope_x, 0.3, 1e-9);
  EXPECT_NEAR(fit.slope_y, -0.2, 1e-9);
  EXPECT_NEAR(fit.z_at(100, -50), 0.3 * 100 + 0.2 * 50 + 4, 1e-7);
  EXPECT_NEAR(fit.rms_m, 0.0, 1e-6);
  // A checkerboard ±1 cm about a level plane (no plane fits it better): residual 1 cm.
  PointMoments rough;
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) rough.add(i * 0.1, j * 0.1, (i + j) % 2 == 0 ? 0.01 : -0.01);
  }
  EXPECT_NEAR(fit_plane(rough, 0.15, 0.15).rms_m, 0.01, 1e-9);
  // Collinear points determine no plane.
  PointMoments line;
  for (int i = 0; i < 5; ++i) line.add(i, 2 * i, 1);
  EXPECT_FALSE(fit_plane(line, 2, 4).valid);
}

TEST(SummedAreaTable, SumsAnyRectangleInFourLookups) {
  SummedAreaTable<std::uint32_t> table(5);
  for (std::size_t y = 0; y < 5; ++y) {
    for (std::size_t x = 0; x < 5; ++x) table.cell(x, y) = static_cast<std::uint32_t>(10 * y + x);
  }
  table.build();
  EXPECT_EQ(table.sum({0, 0, 4, 4}), 500u + 50u);  // 10 y over the 25 cells, then x
  EXPECT_EQ(table.sum({1, 2, 2, 3}), 21u + 22u + 31u + 32u);
  EXPECT_EQ(table.sum({3, 3, 2, 4}), 0u);  // empty
}

TEST(Settling, APlaneAtAKnownSlopeGivesThatSlopeAtEveryHeading) {
  Settler settler(husky());
  lay_ground(settler, [](double x, double) { return std::tan(10 * kDeg) * x; });
  settler.build();
  for (std::size_t h = 0; h < kHeadings; ++h) {
    const SettledPose pose = settler.settle(2.0, 1.0, h);
    ASSERT_TRUE(pose.plane.valid) << h;
    EXPECT_NEAR(pose.tilt_rad, 10 * kDeg, 1e-6) << h;
    EXPECT_NEAR(pose.plane.rms_m, 0.0, 1e-6) << h;
    // Cost in proportion to the tilt limit: 252 * 10 / 25.
    EXPECT_EQ(pose.cost, (CellCost{101, kReasonNone})) << h;
  }
  Settler steep(husky());
  lay_ground(steep, [](double x, double y) { return std::tan(30 * kDeg) * (x + y) / std::sqrt(2.0); });
  steep.build();
  for (std::size_t h = 0; h < kHeadings; ++h) {
    const SettledPose pose = steep.settle(-3.0, 2.0, h);
    EXPECT_NEAR(pose.tilt_rad, 30 * kDeg, 1e-6) << h;
    EXPECT_EQ(pose.cost, (CellCost{kCostLethal, kReasonSlope})) << h;
  }
}

TEST(Settling, ABoxUnderTheBellyIsFoundAtTheCellsWhoseFootprintCoversIt) {
  // A 0.3 x 0.3 m box 0.20 m high centred at (3, 0): its top is above the 0.13 m clearance.
  Settler settler(husky());
  const auto on_box = [](double x, double y) { return std::abs(x - 3) < 0.15 && std::abs(y) < 0.15; };
  lay_ground(settler, [&](double x, double y) { return on_box(x, y) ? NAN : 0.0; });
  for (double x = 2.875; x < 3.15; x += 0.05) {
    for (double y = -0.125; y < 0.15; y += 0.05) settler.add_obstacle(x, y, 0.20);
  }
  settler.build();
  // Heading 0: the footprint reaches 0.5 m fore and aft of its centre, 0.3 m to the sides.
  EXPECT_EQ(settler.settle(3.0, 0.0, 0).cost, (CellCost{kCostLethal, kReasonStep}));
  EXPECT_EQ(settler.settle(3.6, 0.0, 0).cost, (CellCost{kCostLethal, kReasonStep}));   // the box under its rear
  EXPECT_EQ(settler.settle(3.7, 0.0, 0).cost, (CellCost{0, kReasonNone}));          // clear of it
  EXPECT_EQ(settler.settle(3.0, 0.4, 0).cost, (CellCost{kCostLethal, kReasonStep}));   // under its side
  EXPECT_EQ(settler.settle(3.0, 0.5, 0).cost, (CellCost{0, kReasonNone}));
  // Heading 90°: the footprint is turned, so 0.4 m to the side now covers the box.
  EXPECT_EQ(settler.settle(3.6, 0.0, 2).cost, (CellCost{0, kReasonNone}));
  EXPECT_EQ(settler.settle(3.0, 0.6, 2).cost, (CellCost{kCostLethal, kReasonStep}));
  // The whole grid: exactly the cells within reach of the box at heading 0.
  std::vector<CellCost> all(200 * 200 * kHeadings);
  settler.settle_all(all);
  const auto cell = [&](double x, double y, std::size_t h) {
    const auto cx = static_cast<std::size_t>((x + 10) / 0.1), cy = static_cast<std::size_t>((y + 10) / 0.1);
    return all[(cy * 200 + cx) * kHeadings + h];
  };
  EXPECT_EQ(cell(3.05, 0.05, 0).cost, kCostLethal);
  EXPECT_EQ(cell(3.05, 0.05, 4).cost, kCostLethal);  // the reverse heading alike
  EXPECT_EQ(cell(3.75, 0.05, 0).cost, 0);
  // A box lower than the clearance passes beneath.
  Settler low(husky());
  lay_ground(low, [&](double x, double y) { return on_box(x, y) ? NAN : 0.0; });
  for (double x = 2.875; x < 3.15; x += 0.05) {
    for (double y = -0.125; y < 0.15; y += 0.05) low.add_obstacle(x, y, 0.10);
  }
  low.build();
  EXPECT_EQ(low.settle(3.0, 0.0, 0).cost, (CellCost{0, kReasonNone}));
}

TEST(Settling, TheWholeGridAgreesWithEachPoseSettledAlone) {
  // A sparse scene, as a lidar leaves most of the grid: a 3 m patch of ground around
  // (4, 2) with a rock in it, points below ground in a pit at (-5, -5), and nothing else.
  // settle_all() skips the cells with no point within reach; every cell must read as the
  // same pose settled alone would, at every heading. (A footprint of 0.97 x 0.63 m: its
  // edges never fall on a cell's centre, where the two could round a tie apart.)
  SettlingConfig config = husky();
  config.length_m = 0.97;
  config.width_m = 0.63;
  Settler settler(config);
  for (double x = 2.525; x < 5.5; x += 0.05) {
    for (double y = 0.525; y < 3.5; y += 0.05) settler.add_ground(x, y, 0.01 * x);
  }
  for (double x = 3.9; x < 4.1; x += 0.05) settler.add_obstacle(x, 2.0, 0.3);
  for (double x = -5.2; x < -4.8; x += 0.05) settler.add_obstacle(x, -5.0, -0.8);
  settler.build();
  std::vector<CellCost> all(200 * 200 * kHeadings);
  settler.settle_all(all);
  std::size_t known = 0, compared = 0;
  for (std::size_t cy = 0; cy < 200; ++cy) {
    for (std::size_t cx = 0; cx < 200; ++cx) {
      const double x = -9.95 + 0.1 * static_cast<double>(cx), y = -9.95 + 0.1 * static_cast<double>(cy);
      if (x * x + y * y > 100) continue;
      for (std::size_t h = 0; h < kHeadings; ++h) {
        const CellCost alone = settler.settle(x, y, h).cost;
        ASSERT_EQ(all[(cy * 200 + cx) * kHeadings + h], alone) << x << " " << y << " heading " << h;
        known += alone.cost != kCostUnknown || alone.reasons != kReasonUnknown;
        ++compared;
      }
    }
  }
  EXPECT_GT(compared, 200'000u);
  EXPECT_GT(known, 3'000u);  // the patch, the rock and the pit, at every heading
}

TEST(Settling, AHoleWiderThanTheFootprintReadsNegativeUnseenGroundUnknown) {
  // Two holes 2 m across: at (4, 0) its floor is seen 0.5 m down (points below the ground
  // around it), at (4, 5) it is occluded (no returns at all). Beyond x = 8: never seen.
  Settler settler(husky());
  const auto in_hole = [](double x, double y, double cy) { return std::hypot(x - 4, y - cy) < 1.0; };
  lay_ground(settler, [&](double x, double y) { return in_hole(x, y, 0) || in_hole(x, y, 5) || x > 8 ? NAN : 0.0; });
  for (double x = 3.025; x < 5; x += 0.05) {
    for (double y = -0.975; y < 1; y += 0.05) {
      if (in_hole(x, y, 0)) settler.add_obstacle(x, y, -0.5);
    }
  }
  settler.build();
  for (std::size_t h = 0; h < kHeadings; ++h) {
    // Seen: lethal.
    EXPECT_EQ(settler.settle(4.0, 0.0, h).cost, (CellCost{kCostLethal, kReasonNegative})) << h;
    // Occluded: a single scan cannot tell it from a gap between lidar rings, so unknown,
    // with the reason that it may be a hole (ground seen all around).
    EXPECT_EQ(settler.settle(4.0, 5.0, h).cost, (CellCost{kCostUnknown, kReasonNegative})) << h;
  }
  // Half over the occluded hole's edge: a quarter without support.
  EXPECT_EQ(settler.settle(3.2, 5.0, 0).cost, (CellCost{kCostUnknown, kReasonNegative}));
  EXPECT_EQ(settler.settle(3.2, 0.0, 0).cost, (CellCost{kCostLethal, kReasonNegative}));
  EXPECT_EQ(settler.settle(2.2, 0.0, 0).cost, (CellCost{0, kReasonNone}));
  EXPECT_EQ(settler.settle(9.0, 0.0, 0).cost, (CellCost{kCostUnknown, kReasonUnknown}));
}

TEST(Settling, FinerSupportPartsCatchAFootprintOverhangingARimByLessThanAQuarter) {
  // An occluded drop beyond x = 5 (no returns). The footprint centred at 4.7 overhangs it
  // by 0.2 of its 1 m: every quarter still holds ground, so quarters call it traversable;
  // cut in four along its length, its front part is bare and it is unknown, perhaps a hole.
  const auto drop = [](double x, double) { return x > 5.0 ? NAN : 0.0; };
  SettlingConfig config = husky();
  Settler quarters(config);
  lay_ground(quarters, drop);
  quarters.build();
  config.support_parts = 4;
  Settler fourths(config);
  lay_ground(fourths, drop);
  fourths.build();
  EXPECT_EQ(quarters.settle(4.7, 0.0, 0).cost, (CellCost{0, kReasonNone}));
  EXPECT_EQ(fourths.settle(4.7, 0.0, 0).cost, (CellCost{kCostUnknown, kReasonNegative}));
  // Wholly on the ground both agree; turned across the rim (0.6 m wide, 0.1 m over), a
  // footprint's length runs along the rim and the width's halves decide alike.
  EXPECT_EQ(fourths.settle(4.4, 0.0, 0).cost, (CellCost{0, kReasonNone}));
  EXPECT_EQ(quarters.settle(4.8, 0.0, 2).cost, fourths.settle(4.8, 0.0, 2).cost);
}

// A flight of 0.17 m rises and 0.28 m treads (31°) from x = 1 to x = 6.
double stairs(double x, double) {
  if (x < 1) return 0.0;
  return 0.17 * std::floor((std::min(x, 6.0) - 1) / 0.28 + 1);
}

TEST(Settling, AStairFlightPassesInStairModeAndFailsInAverageMode) {
  Settler average(telemax(false));
  lay_ground(average, stairs);
  average.build();
  const SettledPose averaged = average.settle(3.5, 0.0, 0);
  EXPECT_NEAR(averaged.tilt_rad, std::atan(0.17 / 0.28), 2 * kDeg);
  EXPECT_GT(averaged.plane.rms_m, 0.04);  // steps about their mean slope
  EXPECT_EQ(averaged.cost, (CellCost{kCostLethal, kReasonRoughness}));

  Settler stair(telemax(true));
  lay_ground(stair, stairs);
  stair.build();
  const SettledPose climbed = stair.settle(3.5, 0.0, 0);
  EXPECT_NEAR(climbed.tilt_rad, std::atan(0.17 / 0.28), 3 * kDeg);
  EXPECT_LT(climbed.cost.cost, kCostMaxTraversable);
  EXPECT_EQ(climbed.cost.reasons & (kReasonSlope | kReasonStep | kReasonNegative), 0);
  // Across the flight (heading 90°) the attitude is the same slope, rolled: still within
  // the tracked robot's 45°.
  EXPECT_LT(stair.settle(3.5, 0.0, 2).cost.cost, kCostMaxTraversable);
}

TEST(Settling, ASceneAllocatesNothing) {
  Settler settler(husky());
  std::vector<CellCost> all(200 * 200 * kHeadings);
  const std::uint64_t before = rt::allocation_counter::count();
  rt::allocation_counter::arm();
  settler.clear();
  lay_ground(settler, [](double x, double) { return 0.1 * x; });
  settler.add_obstacle(1, 1, 0.2);
  settler.build();
  settler.settle_all(all);
  rt::allocation_counter::disarm();
  EXPECT_EQ(rt::allocation_counter::count(), before);
}

}  // namespace
}  // namespace talus::nav

namespace talus::nav {
namespace {

struct Point {
  float x_m, y_m, z_m;
};

// Ground points every 5 cm in a square of side 2 * half_m about (cx, cy) of the robot frame.
void lay_patch(std::vector<Point>& points, double cx, double cy, double half_m, float z) {
  for (double x = cx - half_m; x < cx + half_m; x += 0.05) {
    for (double y = cy - half_m; y < cy + half_m; y += 0.05) {
      points.push_back({static_cast<float>(x), static_cast<float>(y), z});
    }
  }
}

TEST(ShortRangeLayer, TheRingFillsWhatTheLatestScanMissedThroughTheOdometry) {
  ShortRangeConfig config;
  config.settling = husky();
  config.segmentation.sensor_height_m = 0.5;
  config.ring = 3;
  ShortRangeLayer layer(config);
  // Scan 1 at the origin: ground around (3, 0) with a 0.3 m box on it at (3, 0).
  std::vector<Point> first;
  lay_patch(first, 3.0, 0.0, 1.5, 0.0f);
  for (double x = 2.9; x < 3.1; x += 0.05) {
    for (double y = -0.1; y < 0.1; y += 0.05) first.push_back({static_cast<float>(x), static_cast<float>(y), 0.3f});
  }
  layer.update(std::span<const Point>(first), {0.0, 0.0, 0.0, 0});
  const auto cell = [&](const Costmap& costmap, double x, double y) {
    const auto cx = static_cast<std::size_t>((x + 10) / 0.1), cy = static_cast<std::size_t>((y + 10) / 0.1);
    return costmap.worst(cy * 200 + cx);
  };
  EXPECT_EQ(cell(layer.fused(), 3.05, 0.05).cost, kCostLethal);
  // Scan 2, 1 m further on and turned 90° left: it sees only ground far off to its right.
  std::vector<Point> second;
  lay_patch(second, 0.0, -6.0, 1.0, 0.0f);
  layer.update(std::span<const Point>(second), {1.0, 0.0, std::numbers::pi / 2, 100'000'000});
  ASSERT_EQ(layer.size(), 2u);
  EXPECT_EQ(cell(layer.at(0), 0.05, -1.95).cost, kCostUnknown);  // the latest scan alone
  // The box, at (3, 0) of the first frame, is 2 m to the right of the second: (0, -2).
  EXPECT_EQ(cell(layer.fused(), 0.05, -1.95).cost, kCostLethal);
  EXPECT_EQ(cell(layer.fused(), 0.05, -1.95).reasons, kReasonStep);
  EXPECT_EQ(layer.fused().sequence, 1u);
}

}  // namespace
}  // namespace talus::nav
