// The long-range occupancy layer: one ray frees the voxels it crosses and marks the one it
// ends in, by OctoMap's log-odds; occupied wins within a scan and each voxel is updated
// once; beliefs clamp; a return past the maximum range only clears; a wall's column is
// lethal, the ground's traversable, the rest unknown; the volume rolls with the robot;
// on the real KITTI scan the volume agrees with OctoMap's insertPointCloud voxel for
// voxel; a scan allocates nothing.
#include "nav/long_range_layer.hpp"

#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "drivers/kitti_bin.hpp"
#include "rt/allocation_counter.hpp"
#include "tests/support/real_data.hpp"

namespace talus::nav {
namespace {

struct Point {
  double x_m, y_m, z_m;
};

const float kHit = static_cast<float>(std::log(0.7 / 0.3));
const float kMiss = static_cast<float>(std::log(0.4 / 0.6));

LongRangeConfig small() {
  LongRangeConfig c;
  c.cells_per_side = 64;
  c.cells_high = 16;
  c.max_range_m = 25;
  return c;
}

void insert(LongRangeLayer& layer, const std::vector<Point>& points, double ox = 0.5, double oy = 0.5,
            double oz = 0.5) {
  layer.insert(std::span<const Point>(points), ox, oy, oz);
}

TEST(LongRangeLayer, ARayFreesWhatItCrossesAndMarksWhereItEnds) {
  LongRangeLayer layer(small());
  insert(layer, {{10.5, 0.5, 0.5}});
  for (int x = 0; x < 10; ++x) {
    const Voxel& v = layer.voxel_at(x + 0.5, 0.5, 0.5);
    EXPECT_TRUE(v.known()) << x;
    EXPECT_FLOAT_EQ(v.log_odds, kMiss) << x;
  }
  EXPECT_FLOAT_EQ(layer.voxel_at(10.5, 0.5, 0.5).log_odds, kHit);
  EXPECT_TRUE(layer.voxel_at(10.5, 0.5, 0.5).occupied());
  EXPECT_FALSE(layer.voxel_at(11.5, 0.5, 0.5).known());
  EXPECT_FALSE(layer.voxel_at(5.5, 1.5, 0.5).known());
  EXPECT_EQ(layer.voxel_updates(), 11u);
}

TEST(LongRangeLayer, OccupiedWinsAndEachVoxelIsUpdatedOncePerScan) {
  LongRangeLayer layer(small());
  // The second ray passes through the first one's end; both cross x = 0..4.
  insert(layer, {{5.5, 0.5, 0.5}, {9.5, 0.5, 0.5}, {9.6, 0.6, 0.6}});
  EXPECT_FLOAT_EQ(layer.voxel_at(5.5, 0.5, 0.5).log_odds, kHit);
  EXPECT_FLOAT_EQ(layer.voxel_at(2.5, 0.5, 0.5).log_odds, kMiss);
  EXPECT_FLOAT_EQ(layer.voxel_at(9.5, 0.5, 0.5).log_odds, kHit);
  EXPECT_EQ(layer.voxel_updates(), 10u);  // x = 0..9, each once
}

TEST(LongRangeLayer, BeliefsClampAtOctoMapsLimits) {
  LongRangeLayer layer(small());
  for (int scan = 0; scan < 20; ++scan) insert(layer, {{3.5, 0.5, 0.5}});
  EXPECT_FLOAT_EQ(layer.voxel_at(3.5, 0.5, 0.5).log_odds, static_cast<float>(std::log(0.971 / 0.029)));
  EXPECT_FLOAT_EQ(layer.voxel_at(1.5, 0.5, 0.5).log_odds, static_cast<float>(std::log(0.1192 / 0.8808)));
  EXPECT_EQ(layer.scans(), 20u);
}

TEST(LongRangeLayer, AReturnPastTheMaximumRangeOnlyClears) {
  LongRangeLayer layer(small());
  insert(layer, {{30.5, 0.5, 0.5}});  // max_range_m 25: the ray ends at x = 25.5
  EXPECT_FLOAT_EQ(layer.voxel_at(24.5, 0.5, 0.5).log_odds, kMiss);
  EXPECT_FALSE(layer.voxel_at(25.5, 0.5, 0.5).known());
  EXPECT_FALSE(layer.voxel_at(30.5, 0.5, 0.5).known());
  insert(layer, {{std::nan(""), 0.0, 0.0}});  // nothing, no crash
  EXPECT_EQ(layer.voxel_updates(), 25u);
}

TEST(LongRangeLayer, WallsAreLethalGroundIsTraversableTheRestUnknown) {
  LongRangeLayer layer(small());
  std::vector<Point> scan;
  for (double z = -0.9; z < 4.0; z += 0.25) scan.push_back({12.3, 4.2, z});  // a wall at x = 12
  for (double x = 2; x < 10; x += 0.5) scan.push_back({x, -3.2, -0.7});      // ground, one voxel high
  insert(layer, scan, 0.5, 0.5, 0.7);
  layer.project();
  const auto cell = [&](double x, double y) { return layer.walls().get({layer.walls().lattice(x), layer.walls().lattice(y)}); };
  EXPECT_EQ(cell(12.5, 4.5), (CellCost{kCostLethal, kReasonStep}));
  EXPECT_EQ(cell(6.5, -3.5), (CellCost{0, kReasonNone}));
  EXPECT_EQ(cell(-6.5, 9.5), (CellCost{kCostUnknown, kReasonUnknown}));
}

TEST(LongRangeLayer, TheVolumeRollsWithTheRobot) {
  LongRangeLayer layer(small());  // 64 voxels a side: x in [-32, 32) about the robot
  insert(layer, {{10.5, 0.5, 0.5}});
  layer.follow(20.2, 0.0, 0.0);  // now x in [-12, 52)
  EXPECT_TRUE(layer.voxel_at(10.5, 0.5, 0.5).occupied());
  EXPECT_FALSE(layer.voxel_at(-15.5, 0.5, 0.5).known());
  layer.follow(60.0, 0.0, 0.0);  // x in [28, 92): the wall is gone
  EXPECT_FALSE(layer.voxel_at(10.5, 0.5, 0.5).known());
  insert(layer, {{70.5, 0.5, 0.5}}, 60.5, 0.5, 0.5);
  EXPECT_TRUE(layer.voxel_at(70.5, 0.5, 0.5).occupied());
  EXPECT_FLOAT_EQ(layer.voxel_at(65.5, 0.5, 0.5).log_odds, kMiss);
}

TEST(LongRangeLayer, AScanAllocatesNothing) {
  LongRangeLayer layer(small());
  std::vector<Point> scan;
  for (int i = 0; i < 2000; ++i) scan.push_back({20 * std::cos(i * 0.01), 20 * std::sin(i * 0.01), 0.001 * i - 1});
  const std::uint64_t before = rt::allocation_counter::count();
  rt::allocation_counter::arm();
  layer.follow(1.0, 2.0, 0.0);
  insert(layer, scan);
  layer.project();
  rt::allocation_counter::disarm();
  EXPECT_EQ(rt::allocation_counter::count(), before);
}

struct Comparison {
  std::uint64_t ours_known = 0, theirs_known = 0, agree = 0;
  std::uint64_t only_theirs = 0;      // known to OctoMap, unknown to us
  std::uint64_t ours_wrongly_free = 0;  // free to us, not free to OctoMap
};

// The real scan through both, at 1 m: every voxel of the volume compared.
Comparison compare_with_octomap(const std::string& bin, std::uint32_t merge_after_voxels) {
  std::string error;
  const auto cloud = drivers::read_kitti_bin(bin, error);
  EXPECT_TRUE(cloud) << error;
  if (!cloud) return {};
  LongRangeConfig config;
  config.cells_per_side = 128;
  config.cells_high = 16;
  config.max_range_m = 60;
  config.merge_after_voxels = merge_after_voxels;
  LongRangeLayer layer(config);
  layer.insert(std::span<const drivers::CloudPoint>(cloud->points), 0.0, 0.0, 0.0);

  octomap::OcTree tree(config.resolution_m);
  octomap::Pointcloud octo_cloud;
  for (const drivers::CloudPoint& p : cloud->points) octo_cloud.push_back(p.x_m, p.y_m, p.z_m);
  tree.insertPointCloud(octo_cloud, octomap::point3d(0, 0, 0), config.max_range_m);

  Comparison c;
  const auto& origin = layer.volume().origin();  // z, x, y
  for (std::int64_t z = origin[0]; z < origin[0] + 16; ++z) {
    for (std::int64_t y = origin[2]; y < origin[2] + 128; ++y) {
      for (std::int64_t x = origin[1]; x < origin[1] + 128; ++x) {
        const double cx = static_cast<double>(x) + 0.5, cy = static_cast<double>(y) + 0.5, cz = static_cast<double>(z) + 0.5;
        const Voxel& ours = layer.voxel_at(cx, cy, cz);
        const octomap::OcTreeNode* theirs = tree.search(cx, cy, cz);
        c.ours_known += ours.known();
        c.theirs_known += theirs != nullptr;
        const bool theirs_occupied = theirs != nullptr && tree.isNodeOccupied(theirs);
        if (ours.known() && theirs != nullptr && ours.occupied() == theirs_occupied) ++c.agree;
        if (!ours.known() && theirs != nullptr) ++c.only_theirs;
        if (ours.known() && !ours.occupied() && (theirs == nullptr || theirs_occupied)) ++c.ours_wrongly_free;
      }
    }
  }
  std::printf("long range (merge after %u) vs OctoMap: ours %llu known, OctoMap %llu, agree %llu, only OctoMap %llu, "
              "free only to us %llu\n", merge_after_voxels, static_cast<unsigned long long>(c.ours_known),
              static_cast<unsigned long long>(c.theirs_known), static_cast<unsigned long long>(c.agree),
              static_cast<unsigned long long>(c.only_theirs), static_cast<unsigned long long>(c.ours_wrongly_free));
  return c;
}

TEST(LongRangeLayerRealScan, WalkingEveryRayAgreesWithOctoMapVoxelForVoxel) {
  TALUS_REQUIRE_DATA_FILE(bin, "kitti/semantic_000000.bin");
  const Comparison c = compare_with_octomap(bin, 0);
  EXPECT_EQ(c.ours_known, 7'620u);
  EXPECT_EQ(c.theirs_known, 7'620u);
  EXPECT_EQ(c.agree, 7'620u);
}

TEST(LongRangeLayerRealScan, MergingRaysMissesAFewVoxelsAndClearsNoneWrongly) {
  TALUS_REQUIRE_DATA_FILE(bin, "kitti/semantic_000000.bin");
  const Comparison c = compare_with_octomap(bin, 2);
  EXPECT_EQ(c.theirs_known, 7'620u);
  EXPECT_EQ(c.ours_known, 7'046u);  // 92.5 %: the rest near the sensor, left unknown
  EXPECT_EQ(c.agree, c.ours_known);
  EXPECT_EQ(c.ours_wrongly_free, 0u);
}

}  // namespace
}  // namespace talus::nav
