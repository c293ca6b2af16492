#include "platform/sim/lidar_sim.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>

namespace talus::platform::sim {

namespace {
constexpr double kFullTurnCdeg = 36000.0;
constexpr std::size_t kBlockBytes = 100;
constexpr std::uint8_t kReflectivity = 40;
constexpr std::uint8_t kDustReflectivity = 3;
constexpr std::uint64_t kLidarStreams = 1000;  // lidar N draws from stream 1000 + N of the run's seed

void put16(std::byte* p, std::uint16_t v) {
  p[0] = static_cast<std::byte>(v & 0xFF);
  p[1] = static_cast<std::byte>(v >> 8);
}
}  // namespace

LidarSim::LidarSim(const drivers::LidarModel& model, LidarSimConfig config, std::uint64_t seed, std::uint64_t unit)
    : model_(model),
      config_(config),
      random_(seed, kLidarStreams + unit),
      packet_period_ns_(model.packet_period_ns()),
      step_cdeg_per_group_(kFullTurnCdeg * config.rotation_hz * static_cast<double>(model.group_period_ns()) * 1e-9) {
  for (std::size_t l = 0; l < model.lasers; ++l) {
    const double e = model.elevation_deg[l] * std::numbers::pi / 180.0;
    cos_elevation_[l] = std::cos(e);
    sin_elevation_[l] = std::sin(e);
  }
  cos_cdeg_ = std::make_unique<float[]>(36000);
  sin_cdeg_ = std::make_unique<float[]>(36000);
  for (std::size_t i = 0; i < 36000; ++i) {
    cos_cdeg_[i] = static_cast<float>(std::cos(static_cast<double>(i) * std::numbers::pi / 18000.0));
    sin_cdeg_[i] = static_cast<float>(std::sin(static_cast<double>(i) * std::numbers::pi / 18000.0));
  }
  normal_ = std::make_unique<float[]>(kNormalTable);
  for (std::size_t i = 0; i < kNormalTable; ++i) normal_[i] = static_cast<float>(random_.normal());
}

void LidarSim::make_packet(std::int64_t first_firing_ns, const drivers::RigidTransform& world_from_sensor,
                           const World& world,
                           std::span<std::byte, drivers::kVelodyneDataBytes> out) noexcept {
  PacketCast cast;
  cast_packet(first_firing_ns, world_from_sensor, world, cast);
  emit_packet(cast, out);
}

void LidarSim::cast_packet(std::int64_t first_firing_ns, const drivers::RigidTransform& world_from_sensor,
                           const World& world, PacketCast& cast) const noexcept {
  cast.first_firing_ns = first_firing_ns;
  const double start_cdeg = std::fmod(kFullTurnCdeg * config_.rotation_hz * static_cast<double>(first_firing_ns) * 1e-9,
                                      kFullTurnCdeg);
  const double group_ns = static_cast<double>(model_.group_period_ns());
  const drivers::Vector3 sensor = world_from_sensor.apply({0, 0, 0});
  cast.dust_density = world.surface(sensor.x, sensor.y).dust_density;
  const std::size_t groups = model_.groups_per_packet();
  // The decoder interpolates from the integer group azimuths, each group with the step to
  // its successor and the last with its predecessor's, so cast from exactly those.
  for (std::size_t group = 0; group < groups; ++group) {
    cast.group_cdeg[group] =
        std::lround(std::fmod(start_cdeg + step_cdeg_per_group_ * static_cast<double>(group), kFullTurnCdeg)) % 36000;
  }
  const std::size_t firings_per_group = model_.sequences_per_block * model_.lasers;
  for (std::size_t group = 0; group < groups; ++group) {
    const auto azimuth_cdeg = static_cast<double>(cast.group_cdeg[group]);
    const std::size_t from = group + 1 < groups ? group : group - 1;
    const double step_cdeg =
        std::fmod(static_cast<double>(cast.group_cdeg[from + 1] - cast.group_cdeg[from]) + kFullTurnCdeg, kFullTurnCdeg);
    for (std::size_t seq = 0; seq < model_.sequences_per_block; ++seq) {
      for (std::size_t laser = 0; laser < model_.lasers; ++laser) {
        const double firing_ns = static_cast<double>(static_cast<std::int64_t>(seq) * model_.sequence_period_ns +
                                                     model_.firing_time_ns[laser]);
        const double a_cdeg = azimuth_cdeg + step_cdeg * firing_ns / group_ns + model_.azimuth_offset_deg[laser] * 100.0;
        const auto a = static_cast<std::size_t>(std::lround(a_cdeg + kFullTurnCdeg)) % 36000;
        // Sensor frame (REP-103, azimuth clockwise from x), laser origin above the centre.
        const drivers::Vector3 o = world_from_sensor.apply({0.0, 0.0, model_.vertical_offset_m[laser]});
        const drivers::Vector3 d = world_from_sensor.rotate(
            {cos_elevation_[laser] * cos_cdeg_[a], -cos_elevation_[laser] * sin_cdeg_[a], sin_elevation_[laser]});
        const double origin[3] = {o.x, o.y, o.z};
        const double direction[3] = {d.x, d.y, d.z};
        const RayHit hit = world.cast(origin, direction, config_.max_range_m);
        // A group's firings fill its banks' blocks one after the other, so a firing's
        // place in the packet is its place in this walk.
        cast.range_m[group * firings_per_group + seq * model_.lasers + laser] = hit.hit ? hit.range_m : -1.0;
      }
    }
  }
}

void LidarSim::emit_packet(const PacketCast& cast, std::span<std::byte, drivers::kVelodyneDataBytes> out) noexcept {
  const std::size_t banks = model_.banks;
  const std::size_t groups = model_.groups_per_packet();
  for (std::size_t block = 0; block < drivers::kVelodyneBlocks; ++block) {
    std::byte* b = out.data() + block * kBlockBytes;
    b[0] = std::byte{0xFF};
    b[1] = static_cast<std::byte>(0xEE - 0x11 * (block % banks));  // the bank's flag
    put16(b + 2, static_cast<std::uint16_t>(cast.group_cdeg[block / banks]));
  }
  const std::size_t firings = groups * model_.sequences_per_block * model_.lasers;
  for (std::size_t firing = 0; firing < firings; ++firing) {
    const double true_range_m = cast.range_m[firing];
    const bool hit = true_range_m >= 0.0;
    double range = hit ? true_range_m + config_.range_noise_m * normal_[random_.next() & (kNormalTable - 1)] : 0.0;
    std::uint8_t reflectivity = kReflectivity;
    if (hit && config_.dropout > 0 && random_.unit() < config_.dropout) range = 0.0;
    if (cast.dust_density > 0) {
      const double reach = hit ? std::min(range, config_.dust_max_range_m) : config_.dust_max_range_m;
      if (random_.unit() < 1.0 - std::exp(-cast.dust_density * reach)) {
        range = 0.5 + random_.unit() * std::max(0.0, reach - 0.5);
        reflectivity = kDustReflectivity;
        ++dust_returns_;
      }
    }
    const double raw = range > 0 ? std::round(range / model_.distance_unit_m) : 0.0;
    std::byte* point = out.data() + (firing / drivers::kVelodynePointsPerBlock) * kBlockBytes + 4 +
                       (firing % drivers::kVelodynePointsPerBlock) * 3;
    put16(point, static_cast<std::uint16_t>(std::clamp(raw, 0.0, 65535.0)));
    point[2] = static_cast<std::byte>(range > 0 ? reflectivity : 0);
  }
  const auto stamp_us = static_cast<std::uint32_t>((cast.first_firing_ns / 1000) % 3'600'000'000LL);
  std::byte* tail = out.data() + drivers::kVelodyneBlocks * kBlockBytes;
  std::memcpy(tail, &stamp_us, 4);
  tail[4] = static_cast<std::byte>(drivers::ReturnMode::kStrongest);
  tail[5] = static_cast<std::byte>(model_.product_id);
}

}  // namespace talus::platform::sim
