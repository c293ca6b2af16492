// Google Benchmark for nav/'s planners on one core (DESIGN.md §7): the local selection —
// every primitive of a library scored with its full footprint sweep on a fused
// short-range costmap — for the Husky's library and for one of over 10,000 primitives; and
// a mid-range replan 50 m long on a 0.25 m grid. The costmaps come from the VLP-16-sized
// ring scan of tools/ring_scan.hpp (rolling ground, 0.6 m boxes every 6 m by 7 m).
//
//   build/release/tools/bench_planning --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <numbers>
#include <span>

#include "nav/cost_to_go.hpp"
#include "nav/local_planner.hpp"
#include "nav/long_range_layer.hpp"
#include "nav/mid_range_layer.hpp"
#include "nav/motion_primitives.hpp"
#include "nav/short_range_layer.hpp"
#include "tools/ring_scan.hpp"

namespace {

using namespace talus::nav;
using talus::tools::RingPoint;

constexpr std::size_t kMidCells = 400;  // 100 m at 0.25 m: 50 m each way
constexpr double kMidResolutionM = 0.25;

// The short range after ten scans, the robot 0.1 m further on at each.
const ShortRangeLayer& short_range() {
  static const ShortRangeLayer* layer = [] {
    ShortRangeConfig config;
    config.segmentation.sensor_height_m = 0.7;
    auto* l = new ShortRangeLayer(config);
    for (int k = 0; k < 10; ++k) l->update(std::span<const RingPoint>(talus::tools::ring(16)), {0.1 * k, 0.0, 0.0, k, 0.0});
    return l;
  }();
  return *layer;
}

// The same ten scans settled into a mid-range grid of 0.25 m cells.
const MidRangeLayer& mid_range() {
  static const MidRangeLayer* layer = [] {
    MidRangeConfig config;
    config.settling.resolution_m = kMidResolutionM;
    config.settling.cells_per_side = kMidCells;
    config.settling.clearance_m = 0.3;
    config.settling.max_roughness_m = 0.1;
    auto* l = new MidRangeLayer(config);
    ShortRangeConfig scan_config;
    scan_config.segmentation.sensor_height_m = 0.7;
    ShortRangeLayer labeller(scan_config);
    labeller.update(std::span<const RingPoint>(talus::tools::ring(16)), {});
    for (int k = 0; k < 10; ++k) l->add_scan(labeller.labelled(), {0.1 * k, 0.0, 0.0, k, 0.0});
    l->update();
    return l;
  }();
  return *layer;
}

// The same scan in the long range's occupancy volume (no walls: the boxes are 0.6 m).
const LongRangeLayer& long_range() {
  static const LongRangeLayer* layer = [] {
    auto* l = new LongRangeLayer(LongRangeConfig{});
    l->follow(0.0, 0.0, 0.0);
    l->insert(std::span<const RingPoint>(talus::tools::ring(16)), 0.0, 0.0, 0.0);
    l->project();
    return l;
  }();
  return *layer;
}

MotionPrimitiveConfig husky(bool over_ten_thousand) {
  MotionPrimitiveConfig c;
  c.max_speed_mps = 1.0;
  c.max_accel_mps2 = 1.0;
  c.max_yaw_rate_radps = std::numbers::pi / 2;
  c.reverse_speed_mps = 0.3;
  if (over_ten_thousand) {
    c.curvatures = 61;     // (4 x 61 + 4 + 61) first motions
    c.continuations = 33;  // x 33 = 10,197 primitives
  }
  return c;
}

// Arg: 0, the Husky's library; 1, one of over 10,000 primitives.
void BM_LocalSelection(benchmark::State& state) {
  const MotionPrimitiveLibrary library(husky(state.range(0) != 0));
  LocalPlanner planner(library, LocalPlannerConfig{});
  CostToGo to_go(CostToGoConfig{}, kMidCells, kMidResolutionM);
  to_go.plan(mid_range().grid(), long_range().walls(), nullptr, 40.0, 3.0, 0.9, 0.0);
  LocalPlan plan;
  for (auto _ : state) {
    plan = planner.select(short_range().fused(), mid_range().grid(), to_go, {0.5, 0.0, 0.0});
    benchmark::DoNotOptimize(plan);
  }
  state.counters["primitives"] = static_cast<double>(library.primitives());
  state.counters["sweep_entries"] = static_cast<double>(library.entries_total());
  state.counters["safe_first"] = plan.safe_first_motions;
}
BENCHMARK(BM_LocalSelection)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// select()'s halves: what it derives from the costmaps once, and the scoring alone.
void BM_LocalPreparation(benchmark::State& state) {
  const MotionPrimitiveLibrary library(husky(false));
  LocalPlanner planner(library, LocalPlannerConfig{});
  for (auto _ : state) {
    planner.prepare(short_range().fused(), mid_range().grid());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_LocalPreparation)->Unit(benchmark::kMicrosecond);

void BM_LocalScoring(benchmark::State& state) {
  const MotionPrimitiveLibrary library(husky(state.range(0) != 0));
  LocalPlanner planner(library, LocalPlannerConfig{});
  CostToGo to_go(CostToGoConfig{}, kMidCells, kMidResolutionM);
  to_go.plan(mid_range().grid(), long_range().walls(), nullptr, 40.0, 3.0, 0.9, 0.0);
  planner.prepare(short_range().fused(), mid_range().grid());
  LocalPlan plan;
  for (auto _ : state) {
    plan = planner.score(short_range().fused(), to_go, {0.5, 0.0, 0.0}, {0.5, 0.0, 0.0});
    benchmark::DoNotOptimize(plan);
  }
  state.counters["primitives"] = static_cast<double>(library.primitives());
  state.counters["safe_first"] = plan.safe_first_motions;
}
BENCHMARK(BM_LocalScoring)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// A 50 m replan: the goal 50 m from the robot, every cell on the way settled.
void BM_MidRangeReplan(benchmark::State& state) {
  CostToGo to_go(CostToGoConfig{}, kMidCells, kMidResolutionM);
  for (auto _ : state) {
    to_go.plan(mid_range().grid(), long_range().walls(), nullptr, 48.9, 10.0, 0.9, 0.0);
    benchmark::DoNotOptimize(to_go.at(0.9, 0.0));
  }
  state.counters["cells_settled"] = static_cast<double>(to_go.cells_settled());
  state.counters["cost_to_go_m"] = to_go.at(0.9, 0.0);
}
BENCHMARK(BM_MidRangeReplan)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
