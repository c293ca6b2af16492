// The simulated lidar emits packets the real decoder reads back onto the geometry that
// produced them.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>

#include "../support/analytic_world.hpp"
#include "drivers/velodyne_decoder.hpp"
#include "platform/sim/lidar_sim.hpp"

namespace {

using talus::drivers::kVlp16;

// Decodes `packets` packets of `model` cast 1 m above flat ground without noise or
// dropouts, checking each valid return with `check`; returns how many were valid.
template <class Check>
std::size_t cast_over_flat_ground(const talus::drivers::LidarModel& model, int packets, Check check) {
  talus::testing::AnalyticWorld flat([](double, double) { return 0.0f; });
  talus::platform::sim::LidarSimConfig config;
  config.range_noise_m = 0.0;
  config.dropout = 0.0;
  talus::platform::sim::LidarSim lidar(model, config, 1);
  const auto pose = talus::drivers::RigidTransform::from_pose({0, 0, 1.0, 0, 0, 0});
  std::array<std::byte, talus::drivers::kVelodyneDataBytes> packet{};
  talus::drivers::VelodyneDecoder decoder(model);
  talus::drivers::DecodedPacket decoded;
  std::size_t valid = 0;
  for (int n = 0; n < packets; ++n) {
    lidar.make_packet(n * lidar.packet_period_ns(), pose, flat, packet);
    EXPECT_EQ(packet[1], std::byte{0xEE});
    EXPECT_EQ(packet[1205], std::byte{model.product_id});
    if (decoder.decode(packet, decoded) != talus::drivers::DecodeStatus::kData) {
      ADD_FAILURE() << "packet " << n << " not decoded";
      continue;
    }
    for (const auto& r : decoded.returns) {
      if (!r.valid) continue;
      ++valid;
      check(r);
    }
  }
  EXPECT_EQ(decoder.counters().malformed(), 0u);
  return valid;
}

TEST(LidarSim, DecodedReturnsLieOnTheGroundTheyWereCastAt) {
  const std::size_t valid = cast_over_flat_ground(kVlp16, 10, [](const talus::drivers::LidarReturn& r) {
    // Only the 8 downward lasers reach the ground; each hit is on z = 0 (1 cm marching,
    // 2 mm quantisation).
    EXPECT_LT(kVlp16.elevation_deg[r.laser], 0.0);
    EXPECT_NEAR(1.0 + r.z_m, 0.0, 0.015);
    // Each laser's origin sits its vertical offset above the sensor's centre.
    const double height_m = 1.0 + kVlp16.vertical_offset_m[r.laser];
    const double expected_range = height_m / std::sin(-kVlp16.elevation_deg[r.laser] * std::numbers::pi / 180.0);
    EXPECT_NEAR(r.distance_m, expected_range, 0.012);
  });
  EXPECT_EQ(valid, 10u * 24u * 8u);
}

TEST(LidarSim, SpinsAtTheConfiguredRate) {
  talus::testing::AnalyticWorld flat([](double, double) { return 0.0f; });
  talus::platform::sim::LidarSim lidar(kVlp16, {}, 1);
  // 12 blocks x 110.592 us per packet: 753.5 packets a second.
  EXPECT_EQ(lidar.packet_period_ns(), 1'327'104);
  std::array<std::byte, talus::drivers::kVelodyneDataBytes> packet{};
  talus::drivers::VelodyneDecoder decoder(kVlp16);
  talus::drivers::DecodedPacket decoded;
  lidar.make_packet(0, talus::drivers::RigidTransform::from_pose({0, 0, 1, 0, 0, 0}), flat, packet);
  ASSERT_EQ(decoder.decode(packet, decoded), talus::drivers::DecodeStatus::kData);
  // 10 Hz: 0.398 degrees per block.
  EXPECT_EQ(decoded.block_azimuth_cdeg[0], 0);
  EXPECT_NEAR(decoded.block_azimuth_cdeg[11], 11 * 39.81, 1.0);
}

TEST(LidarSim, A128BeamLidarEmitsBankedPacketsTheDecoderReadsBack) {
  const auto model = talus::drivers::make_nbeam_model(128, -25.0, 15.0);
  const std::size_t valid = cast_over_flat_ground(
      model, 10, [](const talus::drivers::LidarReturn& r) { EXPECT_NEAR(1.0 + r.z_m, 0.0, 0.015); });
  // Lasers 0-77 (-25° to -0.74°) reach the ground within the 100 m range; laser 78
  // (-0.43°) would meet it 135 m out. Three sequences a packet.
  EXPECT_EQ(valid, 10u * 3u * 78u);
}

}  // namespace
