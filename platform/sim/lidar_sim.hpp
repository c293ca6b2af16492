#pragma once
// A spinning Velodyne-type lidar ray-cast against the world and emitted as real data
// packet bytes, which then go through the same decoder and ingest path as hardware. Every
// firing is cast at exactly the azimuth the decoder will interpolate for it, from the
// model's own laser table, so decoded points land on the geometry that produced them.
// Range noise, dropouts and dust (spurious near returns) come from the seeded generator.
#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>

#include "drivers/lidar_model.hpp"
#include "drivers/rigid_transform.hpp"
#include "drivers/velodyne_decoder.hpp"
#include "platform/sim/world/seeded_random.hpp"
#include "platform/sim/world.hpp"

namespace talus::platform::sim {

struct LidarSimConfig {
  double rotation_hz = 10.0;
  double max_range_m = 100.0;
  double range_noise_m = 0.01;   // standard deviation
  double dropout = 0.0;          // probability that a return is lost
  double dust_max_range_m = 8.0; // spurious dust returns appear within this range
};

// The geometric half of one data packet: every firing's true range from the sensor's pose.
// Casting is pure, so a batch of packets can be cast on several threads; the noise is
// drawn afterwards, packet by packet in order, and the bytes come out the same.
struct PacketCast {
  std::int64_t first_firing_ns = 0;
  std::array<long, drivers::kVelodyneBlocks> group_cdeg{};  // each firing group's azimuth
  double dust_density = 0;                                   // where the sensor is
  std::array<double, drivers::kVelodyneReturnsPerPacket> range_m{};  // in packet order, < 0: no hit
};

class LidarSim {
 public:
  // `unit` numbers the robot's lidars: each draws its noise from a stream of its own.
  LidarSim(const drivers::LidarModel& model, LidarSimConfig config, std::uint64_t seed, std::uint64_t unit = 0);

  std::int64_t packet_period_ns() const noexcept { return packet_period_ns_; }
  // Fills one data packet whose first firing is at `first_firing_ns` (sensor clock from
  // 0 at simulation start): cast_packet, then emit_packet. Allocation-free.
  // `world_from_sensor` is the sensor's pose for the whole packet (about 1 ms).
  void make_packet(std::int64_t first_firing_ns, const drivers::RigidTransform& world_from_sensor, const World& world,
                   std::span<std::byte, drivers::kVelodyneDataBytes> out) noexcept;
  // The two halves. cast_packet may run on any thread, concurrently with other casts;
  // emit_packet draws from this lidar's noise stream and must see its packets in order.
  void cast_packet(std::int64_t first_firing_ns, const drivers::RigidTransform& world_from_sensor, const World& world,
                   PacketCast& cast) const noexcept;
  void emit_packet(const PacketCast& cast, std::span<std::byte, drivers::kVelodyneDataBytes> out) noexcept;

  std::uint64_t dust_returns() const noexcept { return dust_returns_; }

 private:
  const drivers::LidarModel model_;
  LidarSimConfig config_;
  SeededRandom random_;
  std::int64_t packet_period_ns_;
  double step_cdeg_per_group_;
  std::array<double, drivers::kMaxLasers> cos_elevation_{}, sin_elevation_{};
  // cos and sin of every hundredth of a degree: firing azimuths are looked up, not computed
  // (an azimuth off by at most 0.005 degrees: 1 cm at 100 m).
  std::unique_ptr<float[]> cos_cdeg_, sin_cdeg_;
  // Standard normal deviates drawn once at start-up from the seeded generator; noise
  // picks them at random, which costs a table load instead of a log and a cosine.
  static constexpr std::size_t kNormalTable = 1u << 16;
  std::unique_ptr<float[]> normal_;
  std::uint64_t dust_returns_ = 0;
};

}  // namespace talus::platform::sim
