// Google Benchmark for the simulated world: one lidar scan of World::cast rays (a VLP-16
// pattern, 16 x 1800, and a 128-beam one, 128 x 1800; 100 m range; the sensor 0.7 m
// above the ground at the world's start pose) in the mine (tunnel, ceilings) and in the
// open `rough` world; one revolution of simulated lidar packets (ray casts, noise and
// packet bytes: VLP-16 and a 128-beam banked sensor); building the mine from its file;
// its ground-truth hazard map.
//
//   build/release/tools/bench_raycast --benchmark_min_time=1s
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <map>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "drivers/lidar_model.hpp"
#include "drivers/rigid_transform.hpp"
#include "platform/sim/lidar_sim.hpp"
#include "platform/sim/world/grid_world.hpp"
#include "platform/sim/world/hazard_map.hpp"
#include "platform/sim/world/world_loader.hpp"

namespace {

using namespace talus::platform::sim;

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr int kAzimuths = 1800;
constexpr double kRangeM = 100.0;
constexpr double kSensorHeightM = 0.7;

const World& world(const std::string& name) {
  static std::map<std::string, std::unique_ptr<World>> worlds;
  auto& w = worlds[name];
  if (!w) w = load_world(name, 0);
  return *w;
}

// Unit ray directions, beam by beam.
std::vector<std::array<double, 3>> scan_pattern(int beams, double lowest_deg, double highest_deg) {
  std::vector<std::array<double, 3>> directions;
  for (int b = 0; b < beams; ++b) {
    const double elevation = (lowest_deg + (highest_deg - lowest_deg) * b / (beams - 1)) * kDeg;
    for (int a = 0; a < kAzimuths; ++a) {
      const double azimuth = 2 * std::numbers::pi * a / kAzimuths;
      directions.push_back({std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth), std::sin(elevation)});
    }
  }
  return directions;
}

void scan(benchmark::State& state, const std::string& name, int beams, double lowest_deg, double highest_deg) {
  const World& w = world(name);
  const Pose2& start = w.info().start;
  const double origin[3] = {start.x_m, start.y_m, w.ground_z(start.x_m, start.y_m) + kSensorHeightM};
  const auto directions = scan_pattern(beams, lowest_deg, highest_deg);
  std::size_t hits = 0;
  double range_sum_m = 0;
  for (auto _ : state) {
    for (const auto& d : directions) {
      const RayHit h = w.cast(origin, d.data(), kRangeM);
      hits += h.hit;
      range_sum_m += h.range_m;
    }
    benchmark::DoNotOptimize(range_sum_m);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(directions.size()));
  state.counters["hit_fraction"] = static_cast<double>(hits) / static_cast<double>(state.iterations() * directions.size());
  state.counters["mean_range_m"] = range_sum_m / static_cast<double>(hits);
}

void BM_Vlp16Scan(benchmark::State& state, const std::string& name) { scan(state, name, 16, -15.0, 15.0); }
void BM_128BeamScan(benchmark::State& state, const std::string& name) { scan(state, name, 128, -22.5, 22.5); }

BENCHMARK_CAPTURE(BM_Vlp16Scan, mine, std::string("mine"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Vlp16Scan, open_rough, std::string("rough"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_128BeamScan, mine, std::string("mine"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_128BeamScan, open_rough, std::string("rough"))->Unit(benchmark::kMillisecond);

// One turn at 10 Hz of LidarSim::make_packet, the sensor 0.7 m above the mine's start.
void BM_LidarSimRevolution(benchmark::State& state, talus::drivers::LidarModel model) {
  const World& w = world("mine");
  const Pose2& start = w.info().start;
  LidarSim lidar(model, {}, 1);
  const auto pose = talus::drivers::RigidTransform::from_pose(
      {start.x_m, start.y_m, w.ground_z(start.x_m, start.y_m) + kSensorHeightM, 0, 0, start.yaw_rad});
  const std::int64_t packets = 100'000'000 / lidar.packet_period_ns() + 1;
  std::array<std::byte, talus::drivers::kVelodyneDataBytes> packet{};
  std::int64_t t_ns = 0;
  for (auto _ : state) {
    for (std::int64_t n = 0; n < packets; ++n, t_ns += lidar.packet_period_ns()) lidar.make_packet(t_ns, pose, w, packet);
    benchmark::DoNotOptimize(packet.data());
  }
  state.counters["packets"] = static_cast<double>(packets);
}
BENCHMARK_CAPTURE(BM_LidarSimRevolution, vlp16, talus::drivers::kVlp16)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LidarSimRevolution, nbeam128, talus::drivers::make_nbeam_model(128, -25.0, 15.0))
    ->Unit(benchmark::kMillisecond);

void BM_BuildMine(benchmark::State& state) {
  std::size_t bytes = 0;
  for (auto _ : state) {
    const auto w = load_world("mine", 0);
    bytes = dynamic_cast<const GridWorld&>(*w).memory_bytes();
  }
  state.counters["memory_MB"] = static_cast<double>(bytes) / (1 << 20);
}
BENCHMARK(BM_BuildMine)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_HazardMapMine(benchmark::State& state) {
  const World& w = world("mine");
  const PlatformEnvelope husky{0.99, 0.67, 0.13, 0.10, 25 * kDeg};
  HazardOptions options;
  options.resolution_m = static_cast<double>(state.range(0)) / 100.0;
  for (auto _ : state) benchmark::DoNotOptimize(compute_hazard_map(w, husky, options).cells.data());
}
BENCHMARK(BM_HazardMapMine)->Arg(10)->Arg(20)->Unit(benchmark::kMillisecond)->Iterations(2);

}  // namespace

BENCHMARK_MAIN();
