// Google Benchmark for nav/'s traversability stages on one core: ground segmentation of the
// real KITTI scan (HDL-64E, 122,626 points) and of VLP-16- and 128-beam-sized ring scans;
// settling every cell of the 200 x 200 short-range grid (0.1 m) at 8 headings.
//
//   build/release/tools/bench_nav --benchmark_min_time=1s
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "drivers/kitti_bin.hpp"
#include "nav/ground_segmentation.hpp"
#include "nav/settling.hpp"

namespace {

using namespace talus::nav;

struct Point {
  float x_m, y_m, z_m;
};

// A ring scan of `beams` lasers (elevations -25..+15°) by 1800 azimuths over gently rolling
// ground 0.7 m below the sensor, with a few boxes standing on it.
std::vector<Point> ring_scan(int beams) {
  std::vector<Point> points;
  const auto terrain = [](double x, double y) {
    const bool box = std::fmod(std::abs(x) + 100, 6.0) < 0.6 && std::fmod(std::abs(y) + 100, 7.0) < 0.6;
    return 0.05 * std::sin(0.3 * x) * std::cos(0.2 * y) + (box ? 0.5 : 0.0);
  };
  for (int b = 0; b < beams; ++b) {
    const double e = (-25.0 + 40.0 * b / (beams - 1)) * std::numbers::pi / 180.0;
    if (e >= -0.5 * std::numbers::pi / 180.0) continue;  // upward rays meet nothing here
    for (int a = 0; a < 1800; ++a) {
      const double az = 2 * std::numbers::pi * a / 1800;
      const double dx = std::cos(e) * std::cos(az), dy = std::cos(e) * std::sin(az), dz = std::sin(e);
      for (double t = 0.3; t < 40.0; t += 0.05) {
        if (t * dz <= terrain(t * dx, t * dy) - 0.7) {
          points.push_back({static_cast<float>(t * dx), static_cast<float>(t * dy), static_cast<float>(t * dz)});
          break;
        }
      }
    }
  }
  return points;
}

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
  static const std::vector<Point> vlp16 = ring_scan(16), beams128 = ring_scan(128);
  segment(state, state.range(0) == 16 ? vlp16 : beams128, 0.7);
}
BENCHMARK(BM_GroundSegmentationRing)->Arg(16)->Arg(128)->Unit(benchmark::kMillisecond);

// Filling the tables from a segmented scan and settling all 40,000 cells x 8 headings.
void BM_SettleShortRange(benchmark::State& state) {
  static const std::vector<Point> vlp16 = ring_scan(16), beams128 = ring_scan(128);
  const std::vector<Point>& points = state.range(0) == 16 ? vlp16 : beams128;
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

}  // namespace

BENCHMARK_MAIN();
