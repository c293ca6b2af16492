// Google Benchmark for nav/'s traversability stages on one core: ground segmentation of the
// real KITTI scan (HDL-64E, 122,626 points) and of VLP-16- and 128-beam-sized ring scans;
// settling every cell of the 200 x 200 short-range grid (0.1 m) at 8 headings; the whole
// short-range update (segmentation, settling, the ring fused); the mid-range update (a
// window of 10 scans settled at 0.3 m out to 50 m); and the long-range occupancy update
// beside OctoMap's insertPointCloud on the same scans at the same resolution.
//
//   build/release/tools/bench_nav --benchmark_min_time=1s
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "drivers/kitti_bin.hpp"
#include <octomap/OcTree.h>

#include "nav/ground_segmentation.hpp"
#include "nav/long_range_layer.hpp"
#include "nav/mid_range_layer.hpp"
#include "nav/settling.hpp"
#include "nav/short_range_layer.hpp"
#include "tools/ring_scan.hpp"

namespace {

using namespace talus::nav;

using Point = talus::tools::RingPoint;
using talus::tools::ring;

template <class P>
void segment(benchmark::State& state, const std::vector<P>& points, double sensor_height_m) {
  GroundSegmentationConfig config;
  config.sensor_height_m = sensor_height_m;
  GroundSegmentation segmentation(config);
  std::vector<GroundLabel> labels(points.size());
  for (auto _ : state) {
    segmentation.label(std::span<const P>(points), std::span(labels));
    benchmark::DoNotOptimize(labels.data());
  }
  state.counters["points"] = static_cast<double>(points.size());
}

void BM_GroundSegmentationKitti(benchmark::State& state) {
  std::string error;
  const auto cloud = talus::drivers::read_kitti_bin(std::string(TALUS_DEFAULT_DATA_DIR) + "/kitti/semantic_000000.bin", error);
  if (!cloud) {
    state.SkipWithError(("real data absent: " + error).c_str());
    return;
  }
  segment(state, cloud->points, 1.73);
}
BENCHMARK(BM_GroundSegmentationKitti)->Unit(benchmark::kMillisecond);

void BM_GroundSegmentationRing(benchmark::State& state) {
  segment(state, ring(state.range(0)), 0.7);
}
BENCHMARK(BM_GroundSegmentationRing)->Arg(16)->Arg(128)->Unit(benchmark::kMillisecond);

// Filling the tables from a segmented scan and settling all 40,000 cells x 8 headings.
void BM_SettleShortRange(benchmark::State& state) {
  const std::vector<Point>& points = ring(state.range(0));
  GroundSegmentationConfig segmentation_config;
  segmentation_config.sensor_height_m = 0.7;
  GroundSegmentation segmentation(segmentation_config);
  std::vector<GroundLabel> labels(points.size());
  segmentation.label(std::span<const Point>(points), std::span(labels));
  Settler settler(SettlingConfig{});
  std::vector<CellCost> costs(200 * 200 * kHeadings);
  for (auto _ : state) {
    settler.clear();
    for (std::size_t i = 0; i < points.size(); ++i) {
      // Robot frame: ground at z = 0, 0.7 m below the sensor.
      const Point& p = points[i];
      if (labels[i] == GroundLabel::kGround) settler.add_ground(p.x_m, p.y_m, p.z_m + 0.7);
      else settler.add_obstacle(p.x_m, p.y_m, p.z_m + 0.7);
    }
    settler.build();
    settler.settle_all(costs);
    benchmark::DoNotOptimize(costs.data());
  }
  state.counters["points"] = static_cast<double>(points.size());
}
BENCHMARK(BM_SettleShortRange)->Arg(16)->Arg(128)->Unit(benchmark::kMillisecond);

ShortRangeConfig short_range_config() {
  ShortRangeConfig config;
  config.segmentation.sensor_height_m = 0.7;
  MountedLidar lidar;  // the scan's: 0.7 m up, beams 15° either side, for where it looked
  lidar.z_m = 0.7;
  config.lidars = {lidar};
  return config;
}

// One scan through the whole short-range layer with its ring full: the robot moves 0.1 m
// and turns 1° between scans, so fusing the ring looks every older costmap up.
void BM_ShortRangeUpdate(benchmark::State& state) {
  const std::vector<Point>& points = ring(state.range(0));
  ShortRangeLayer layer(short_range_config());
  std::int64_t k = 0;
  for (auto _ : state) {
    const double d = static_cast<double>(k++);
    layer.update(std::span<const Point>(points), {0.1 * d, 0.0, 0.0175 * d, k, 0.0});
    benchmark::DoNotOptimize(layer.fused().cells.data());
  }
  state.counters["points"] = static_cast<double>(points.size());
}
BENCHMARK(BM_ShortRangeUpdate)->Arg(16)->Arg(128)->Unit(benchmark::kMillisecond);

// Settling a window of 10 scans (each 0.2 m further on) into the 0.3 m, 334-cell grid.
void BM_MidRangeUpdate(benchmark::State& state) {
  const std::vector<Point>& points = ring(state.range(0));
  ShortRangeLayer short_range(short_range_config());
  short_range.update(std::span<const Point>(points), {});
  MidRangeConfig config;
  config.settling.resolution_m = 0.3;
  config.settling.cells_per_side = 334;
  config.settling.clearance_m = 0.3;
  config.settling.max_roughness_m = 0.1;
  MidRangeLayer layer(config);
  for (int k = 0; k < 10; ++k) layer.add_scan(short_range.labelled(), {0.2 * k, 0.0, 0.0, k, 0.0});
  for (auto _ : state) {
    layer.update();
    benchmark::DoNotOptimize(layer.grid().at_slot(0).data());
  }
  state.counters["points"] = static_cast<double>(10 * points.size());
}
BENCHMARK(BM_MidRangeUpdate)->Arg(16)->Arg(128)->Unit(benchmark::kMillisecond);

// The scans the long-range layer and OctoMap both take: 0, KITTI; else a ring scan.
std::vector<Point> occupancy_scan(std::int64_t which) {
  if (which != 0) return ring(which);
  std::string error;
  const auto cloud = talus::drivers::read_kitti_bin(std::string(TALUS_DEFAULT_DATA_DIR) + "/kitti/semantic_000000.bin", error);
  std::vector<Point> points;
  if (cloud) {
    for (const auto& p : cloud->points) points.push_back({p.x_m, p.y_m, p.z_m});
  }
  return points;
}

constexpr double kLongRangeMaxM = 100.0;

// Steady state: the scan inserted again into a map that already holds it (each side
// measured the same way), at 1 m, rays to 100 m.
void BM_LongRangeInsert(benchmark::State& state) {
  const std::vector<Point> points = occupancy_scan(state.range(0));
  if (points.empty()) {
    state.SkipWithError("real data absent: kitti/semantic_000000.bin");
    return;
  }
  LongRangeConfig config;
  config.max_range_m = kLongRangeMaxM;
  config.merge_after_voxels = static_cast<std::uint32_t>(state.range(1));
  LongRangeLayer layer(config);
  layer.insert(std::span<const Point>(points), 0.0, 0.0, 0.0);
  for (auto _ : state) {
    layer.insert(std::span<const Point>(points), 0.0, 0.0, 0.0);
    benchmark::DoNotOptimize(layer.voxel_updates());
  }
  state.counters["points"] = static_cast<double>(points.size());
}
// Args: the scan (as occupancy_scan), merge_after_voxels (0: every ray walked, as OctoMap).
BENCHMARK(BM_LongRangeInsert)
    ->ArgsProduct({{0, 16, 128}, {0, 2, 8}})
    ->Unit(benchmark::kMillisecond);

void BM_OctoMapInsertPointCloud(benchmark::State& state) {
  const std::vector<Point> points = occupancy_scan(state.range(0));
  if (points.empty()) {
    state.SkipWithError("real data absent: kitti/semantic_000000.bin");
    return;
  }
  octomap::OcTree tree(1.0);
  octomap::Pointcloud cloud;
  for (const Point& p : points) cloud.push_back(p.x_m, p.y_m, p.z_m);
  tree.insertPointCloud(cloud, octomap::point3d(0, 0, 0), kLongRangeMaxM);
  for (auto _ : state) {
    tree.insertPointCloud(cloud, octomap::point3d(0, 0, 0), kLongRangeMaxM);
    benchmark::DoNotOptimize(tree.size());
  }
  state.counters["points"] = static_cast<double>(points.size());
}
BENCHMARK(BM_OctoMapInsertPointCloud)->Arg(0)->Arg(16)->Arg(128)->Unit(benchmark::kMillisecond);

// What the long_range task does per scan: follow the robot, insert, project the columns
// the scan touched (256 x 256 x 32 voxels, rays to 100 m, merging after 2).
void BM_LongRangeUpdate(benchmark::State& state) {
  const std::vector<Point>& points = ring(state.range(0));
  LongRangeLayer layer(LongRangeConfig{});
  double x = 0;
  for (auto _ : state) {
    x += 0.1;
    layer.follow(x, 0.0, 0.0);
    layer.insert(std::span<const Point>(points), 0.0, 0.0, 0.0);
    layer.project();
    benchmark::DoNotOptimize(layer.walls().at_slot(0));
  }
}
BENCHMARK(BM_LongRangeUpdate)->Arg(16)->Arg(128)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
