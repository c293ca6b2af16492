// ForkJoin: every item of every batch runs exactly once, on however many threads, and the
// caller sees all their results when run() returns (ThreadSanitizer checks the hand-over);
// a simulated lidar's packets cast on two threads come out byte for byte as cast inline.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "drivers/lidar_model.hpp"
#include "platform/sim/fork_join.hpp"
#include "platform/sim/lidar_sim.hpp"
#include "platform/sim/world/world_loader.hpp"

namespace {

using talus::platform::sim::ForkJoin;

void expect_each_item_once(std::size_t threads) {
  ForkJoin pool(threads);
  EXPECT_EQ(pool.threads(), threads);
  std::vector<std::uint64_t> runs(1000, 0);
  for (std::size_t batch = 0; batch < 200; ++batch) {
    const std::size_t items = batch % 7 == 0 ? 1 : 1 + batch * 5 % runs.size();  // batches of 1 run inline
    auto item = [&](std::size_t i) { runs[i] += i + 1; };
    pool.run(items, item);
  }
  // Item i ran once in every batch longer than i.
  for (std::size_t i = 0; i < runs.size(); ++i) {
    std::uint64_t batches = 0;
    for (std::size_t batch = 0; batch < 200; ++batch) {
      const std::size_t items = batch % 7 == 0 ? 1 : 1 + batch * 5 % runs.size();
      batches += i < items ? 1 : 0;
    }
    ASSERT_EQ(runs[i], batches * (i + 1)) << "item " << i << " on " << threads << " threads";
  }
}

TEST(ForkJoin, RunsEveryItemOnceInline) { expect_each_item_once(1); }
TEST(ForkJoin, RunsEveryItemOnceOnTwoThreads) { expect_each_item_once(2); }
TEST(ForkJoin, RunsEveryItemOnceOnFourThreads) { expect_each_item_once(4); }

TEST(ForkJoin, AnEmptyBatchReturnsAtOnce) {
  ForkJoin pool(2);
  int calls = 0;
  auto item = [&](std::size_t) { ++calls; };
  pool.run(0, item);
  EXPECT_EQ(calls, 0);
}

TEST(ForkJoin, LidarPacketsCastOnTwoThreadsAreTheBytesOfPacketsMadeInline) {
  const auto world = talus::platform::sim::load_world("stairs", 0);
  const auto& start = world->info().start;
  const talus::platform::sim::LidarSimConfig config;  // noise, dropouts: drawn after the casts
  talus::platform::sim::LidarSim inline_lidar(talus::drivers::kVlp16, config, 7), pooled_lidar(talus::drivers::kVlp16, config, 7);
  constexpr std::size_t kPackets = 76;  // a turn at 10 Hz
  std::vector<talus::drivers::RigidTransform> poses;
  for (std::size_t n = 0; n < kPackets; ++n) {
    poses.push_back(talus::drivers::RigidTransform::from_pose(
        {start.x_m + 0.01 * static_cast<double>(n), start.y_m, world->ground_z(start.x_m, start.y_m) + 0.7, 0, 0, start.yaw_rad}));
  }
  const auto first_firing_ns = [&](std::size_t n) { return static_cast<std::int64_t>(n) * inline_lidar.packet_period_ns(); };
  std::vector<talus::platform::sim::PacketCast> casts(kPackets);
  ForkJoin pool(2);
  auto cast = [&](std::size_t n) { pooled_lidar.cast_packet(first_firing_ns(n), poses[n], *world, casts[n]); };
  pool.run(kPackets, cast);
  std::size_t hits = 0;
  for (std::size_t n = 0; n < kPackets; ++n) {
    std::array<std::byte, talus::drivers::kVelodyneDataBytes> made{}, pooled{};
    inline_lidar.make_packet(first_firing_ns(n), poses[n], *world, made);
    pooled_lidar.emit_packet(casts[n], pooled);
    ASSERT_EQ(made, pooled) << "packet " << n;
    for (const double r : casts[n].range_m) hits += r >= 0 ? 1 : 0;
  }
  // The stairs world is open above: the upper beams see sky, the lower ones (two in five
  // of all) the ground, the flights and the walls.
  EXPECT_GT(hits, kPackets * 384 / 3);
}

}  // namespace
