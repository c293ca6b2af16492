// Velodyne decoder: geometry and timing of hand-built packets, every malformed-packet
// reason, the per-model table (HDL-32E), and the figures of a real VLP-16 capture.
#include "drivers/velodyne_decoder.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "drivers/mapped_file.hpp"
#include "drivers/pcap_reader.hpp"
#include "drivers_test_support.hpp"

namespace talus::drivers {
namespace {

using test::PacketBuilder;

constexpr double kPi = std::numbers::pi;

double rad(double deg) { return deg * kPi / 180.0; }

struct Expected {
  float x, y, z;
};

// The manual's spherical-to-Cartesian conversion, turned into REP-103 (x forward, y left).
Expected expected_point(double distance_m, double elevation_deg, double azimuth_cdeg,
                        double vertical_offset_m) {
  const double a = rad(azimuth_cdeg / 100.0);
  const double e = rad(elevation_deg);
  return {static_cast<float>(distance_m * std::cos(e) * std::cos(a)),
          static_cast<float>(-distance_m * std::cos(e) * std::sin(a)),
          static_cast<float>(distance_m * std::sin(e) + vertical_offset_m)};
}

// Within 4 float ulps; a coordinate that should be zero within a micrometre (cos 90° is
// not exactly zero in floating point).
void expect_coordinate(float actual, float expected) {
  if (std::abs(expected) < 1e-3f) {
    EXPECT_NEAR(actual, expected, 1e-6f);
  } else {
    EXPECT_FLOAT_EQ(actual, expected);
  }
}

void expect_point(const LidarReturn& r, const Expected& e) {
  expect_coordinate(r.x_m, e.x);
  expect_coordinate(r.y_m, e.y);
  expect_coordinate(r.z_m, e.z);
}

TEST(Vlp16Decoder, HandBuiltPacketGivesExactGeometryAndTiming) {
  // Block azimuths 90.00°, 90.40°, ...; block 0 laser 0 at 10 m, laser 1 at 20 m (second
  // firing sequence of the block: data point 17), block 11 laser 15 at 4 m.
  PacketBuilder builder;
  builder.sweep(9000, 40)
      .point(0, 0, 5000, 7)
      .point(0, 17, 10000, 200)
      .point(11, 31, 2000, 1)
      .timestamp(1'234'567);
  VelodyneDecoder decoder(kVlp16);
  DecodedPacket packet;
  ASSERT_EQ(decoder.decode(builder.bytes(), packet), DecodeStatus::kData);
  EXPECT_EQ(packet.timestamp_us, 1'234'567u);
  EXPECT_EQ(packet.product_id, 0x22);
  EXPECT_EQ(packet.return_mode, ReturnMode::kStrongest);
  ASSERT_EQ(packet.sequences, 24u);
  ASSERT_EQ(packet.returns_per_sequence, 16u);

  // Sequence 0, laser 0: fired at the block's azimuth, straight to the right (-y).
  const LidarReturn& a = packet.sequence(0)[0];
  EXPECT_TRUE(a.valid);
  EXPECT_FLOAT_EQ(a.distance_m, 10.0f);
  EXPECT_EQ(a.intensity, 7);
  EXPECT_EQ(a.laser, 0);
  EXPECT_EQ(a.time_offset_ns, 0);
  EXPECT_FLOAT_EQ(a.azimuth_rad, static_cast<float>(kPi / 2));
  expect_point(a, expected_point(10.0, -15.0, 9000.0, 0.0112));
  EXPECT_FLOAT_EQ(a.y_m, static_cast<float>(-10.0 * std::cos(rad(15.0))));

  // Sequence 1, laser 1: 55.296 + 2.304 µs into the 110.592 µs block, azimuth step 40.
  const LidarReturn& b = packet.sequence(1)[1];
  EXPECT_TRUE(b.valid);
  EXPECT_EQ(b.laser, 1);
  EXPECT_EQ(b.time_offset_ns, 55'296 + 2'304);
  const double b_azimuth_cdeg = 9000.0 + 40.0 * (55.296 + 2.304) / 110.592;
  EXPECT_FLOAT_EQ(b.azimuth_rad, static_cast<float>(rad(b_azimuth_cdeg / 100.0)));
  expect_point(b, expected_point(20.0, 1.0, b_azimuth_cdeg, -0.0007));

  // The last return of the packet: block 11 borrows block 10's step.
  const LidarReturn& c = packet.sequence(23)[15];
  EXPECT_TRUE(c.valid);
  EXPECT_EQ(c.laser, 15);
  EXPECT_EQ(c.time_offset_ns, 23 * 55'296 + 15 * 2'304);
  const double c_azimuth_cdeg = 9440.0 + 40.0 * (55.296 + 15 * 2.304) / 110.592;
  expect_point(c, expected_point(4.0, 15.0, c_azimuth_cdeg, -0.0112));

  // Everything else is "no echo".
  const auto valid = std::count_if(packet.returns.begin(), packet.returns.end(),
                                   [](const LidarReturn& r) { return r.valid; });
  EXPECT_EQ(valid, 3);
  EXPECT_EQ(decoder.counters().data_packets, 1u);
  EXPECT_EQ(decoder.counters().malformed(), 0u);
}

TEST(Vlp16Decoder, InterpolatedAzimuthWrapsPastAFullTurn) {
  PacketBuilder builder;
  builder.sweep(35'990, 40);
  VelodyneDecoder decoder(kVlp16);
  DecodedPacket packet;
  ASSERT_EQ(decoder.decode(builder.bytes(), packet), DecodeStatus::kData);
  // Block 0's second sequence sits half a step on: 36010 -> 0.10°.
  EXPECT_FLOAT_EQ(packet.sequence_azimuth_rad[1], static_cast<float>(rad(0.10)));
  EXPECT_FLOAT_EQ(packet.sequence_azimuth_rad[2], static_cast<float>(rad(0.30)));
  for (const LidarReturn& r : packet.returns) {
    EXPECT_GE(r.azimuth_rad, 0.0f);
    EXPECT_LT(r.azimuth_rad, static_cast<float>(2 * kPi));
  }
}

TEST(Vlp16Decoder, DualReturnPairsBlocksAndDropsTheCopyOfASingleEcho) {
  PacketBuilder builder;
  builder.sweep(1000, 40, true).factory(0x39, 0x22);
  // Laser 3 of pair 0: last echo 30 m (block 0), strongest 12 m (block 1).
  builder.point(0, 3, 15000, 10).point(1, 3, 6000, 90);
  // Laser 4 of pair 0: one echo, so both blocks carry it.
  builder.point(0, 4, 5000, 50).point(1, 4, 5000, 50);
  VelodyneDecoder decoder(kVlp16);
  DecodedPacket packet;
  ASSERT_EQ(decoder.decode(builder.bytes(), packet), DecodeStatus::kData);
  EXPECT_EQ(packet.return_mode, ReturnMode::kDual);
  ASSERT_EQ(packet.sequences, 12u);
  ASSERT_EQ(packet.returns_per_sequence, 32u);

  const auto sequence = packet.sequence(0);
  const LidarReturn& last = sequence[3 * 2];
  const LidarReturn& strongest = sequence[3 * 2 + 1];
  EXPECT_EQ(last.kind, ReturnKind::kLast);
  EXPECT_EQ(strongest.kind, ReturnKind::kStrongestOrSecond);
  EXPECT_FLOAT_EQ(last.distance_m, 30.0f);
  EXPECT_FLOAT_EQ(strongest.distance_m, 12.0f);
  EXPECT_TRUE(last.valid && strongest.valid);
  EXPECT_EQ(last.time_offset_ns, strongest.time_offset_ns);
  EXPECT_EQ(last.azimuth_rad, strongest.azimuth_rad);
  EXPECT_TRUE(sequence[4 * 2].valid);
  EXPECT_FALSE(sequence[4 * 2 + 1].valid);

  // The manual's dual-mode timing: pair k, sequence s, laser c at k·110.592 + s·55.296 +
  // c·2.304 µs.
  EXPECT_EQ(packet.sequence(5)[2 * 7].time_offset_ns, 2 * 110'592 + 55'296 + 7 * 2'304);
  EXPECT_EQ(packet.sequence_time_offset_ns[11], 5 * 110'592 + 55'296);
}

TEST(Vlp16Decoder, PositionPacketsAreRecognisedAndIgnored) {
  VelodyneDecoder decoder(kVlp16);
  DecodedPacket packet;
  const test::Bytes position(512);
  EXPECT_EQ(decoder.decode(position, packet), DecodeStatus::kPosition);
  EXPECT_EQ(decoder.counters().position_packets, 1u);
  EXPECT_EQ(decoder.counters().data_packets, 0u);
  EXPECT_EQ(decoder.counters().malformed(), 0u);
}

TEST(Vlp16Decoder, EachMalformationIsCountedUnderItsReasonAndDropped) {
  struct Case {
    const char* what;
    test::Bytes bytes;
    DecodeStatus status;
    std::uint64_t VelodyneCounters::*counter;
  };
  const auto packet = [] { return PacketBuilder().sweep(100, 40); };
  std::vector<Case> cases;
  cases.push_back({"empty", {}, DecodeStatus::kWrongLength, &VelodyneCounters::wrong_length});
  {
    auto b = packet().bytes();
    b.pop_back();
    cases.push_back({"1205 bytes", b, DecodeStatus::kWrongLength, &VelodyneCounters::wrong_length});
    b.resize(1207);
    cases.push_back({"1207 bytes", b, DecodeStatus::kWrongLength, &VelodyneCounters::wrong_length});
  }
  {
    auto p = packet();
    p.at(5 * 100 + 1) = std::byte{0xDD};  // HDL-64E's upper-block flag
    cases.push_back({"flag", p.bytes(), DecodeStatus::kBadBlockFlag, &VelodyneCounters::bad_block_flag});
  }
  cases.push_back({"azimuth 36000", packet().azimuth(7, 36000).bytes(),
                   DecodeStatus::kAzimuthOutOfRange, &VelodyneCounters::azimuth_out_of_range});
  cases.push_back({"azimuth backwards", packet().azimuth(3, 150).bytes(),
                   DecodeStatus::kImplausibleAzimuthStep, &VelodyneCounters::implausible_azimuth_step});
  cases.push_back({"azimuth jump", packet().azimuth(11, 1000).bytes(),
                   DecodeStatus::kImplausibleAzimuthStep, &VelodyneCounters::implausible_azimuth_step});
  cases.push_back({"dual pair disagrees",
                   PacketBuilder().sweep(100, 40, true).factory(0x39, 0x22).azimuth(9, 310).bytes(),
                   DecodeStatus::kImplausibleAzimuthStep, &VelodyneCounters::implausible_azimuth_step});
  cases.push_back({"product", packet().factory(0x37, 0x99).bytes(), DecodeStatus::kUnknownProduct,
                   &VelodyneCounters::unknown_product});
  cases.push_back({"return mode", packet().factory(0x36, 0x22).bytes(),
                   DecodeStatus::kUnknownReturnMode, &VelodyneCounters::unknown_return_mode});
  cases.push_back({"timestamp", packet().timestamp(3'600'000'000u).bytes(),
                   DecodeStatus::kTimestampOutOfRange, &VelodyneCounters::timestamp_out_of_range});

  for (const Case& c : cases) {
    SCOPED_TRACE(c.what);
    VelodyneDecoder decoder(kVlp16);
    DecodedPacket out;
    out.timestamp_us = 42;
    EXPECT_EQ(decoder.decode(c.bytes, out), c.status);
    EXPECT_EQ(decoder.counters().*c.counter, 1u);
    EXPECT_EQ(decoder.counters().malformed(), 1u);
    EXPECT_EQ(decoder.counters().data_packets, 0u);
    EXPECT_EQ(out.timestamp_us, 42u) << "output written for a dropped packet";
  }
}

TEST(Vlp16Decoder, AProductByteOfAnotherModelIsDecodedWithTheConfiguredModelAndCounted) {
  VelodyneDecoder decoder(kVlp16);
  DecodedPacket packet;
  EXPECT_EQ(decoder.decode(PacketBuilder().sweep(0, 40).factory(0x37, 0x21).bytes(), packet),
            DecodeStatus::kData);
  EXPECT_EQ(packet.product_id, 0x21);
  EXPECT_EQ(decoder.counters().product_mismatches, 1u);
  EXPECT_EQ(packet.sequences, 24u);
}

TEST(Hdl32eDecoder, TheSameDecoderReadsTheSecondModelThroughItsTable) {
  PacketBuilder builder;
  builder.sweep(0, 17).factory(0x37, 0x21).point(0, 31, 5000, 1).point(2, 0, 5000, 1);
  VelodyneDecoder decoder(kHdl32e);
  DecodedPacket packet;
  ASSERT_EQ(decoder.decode(builder.bytes(), packet), DecodeStatus::kData);
  EXPECT_EQ(decoder.counters().product_mismatches, 0u);
  ASSERT_EQ(packet.sequences, 12u);
  ASSERT_EQ(packet.returns_per_sequence, 32u);
  // Laser 31 of block 0: +10.67°, 31 × 1.152 µs into the 46.08 µs cycle; the timestamp
  // marks the end of the packet, 542.592 µs after the first firing.
  const LidarReturn& top = packet.sequence(0)[31];
  EXPECT_EQ(top.time_offset_ns, -542'592 + 31 * 1'152);
  const double azimuth_cdeg = 17.0 * 31 * 1.152 / 46.08;
  expect_point(top, expected_point(10.0, 10.67, azimuth_cdeg, 0.0));
  const LidarReturn& bottom = packet.sequence(2)[0];
  EXPECT_EQ(bottom.time_offset_ns, -542'592 + 2 * 46'080);
  expect_point(bottom, expected_point(10.0, -30.67, 34.0, 0.0));

  EXPECT_EQ(decoder.decode(PacketBuilder().sweep(0, 17, true).factory(0x39, 0x21).bytes(), packet),
            DecodeStatus::kUnsupportedReturnMode);
  EXPECT_EQ(decoder.counters().unsupported_return_mode, 1u);
}

TEST(NbeamModel, A128BeamSequenceSpansFourBankedBlocks) {
  const LidarModel model = make_nbeam_model(128, -25.0, 15.0);
  EXPECT_EQ(model.banks, 4u);
  EXPECT_EQ(model.sequences_per_block, 1u);
  EXPECT_EQ(model.sequence_period_ns, 53'300);  // 16 firing groups of 8, 2 maintenance
  EXPECT_EQ(model.packet_period_ns(), 3 * 53'300);
  EXPECT_EQ(model.firing_time_ns[40], 5 * 2'665);
  EXPECT_DOUBLE_EQ(model.elevation_deg[0], -25.0);
  EXPECT_DOUBLE_EQ(model.elevation_deg[127], 15.0);

  // Laser 40 is bank 1 (block 1) point 8; laser 95 of the third sequence is block 10
  // (group 2, bank 2) point 31. Distances in 4 mm units.
  PacketBuilder builder;
  builder.bank_flags(4).sweep_groups(1000, 20, 4).factory(0x37, 0x63).point(1, 8, 2500, 9).point(10, 31, 1000, 3);
  VelodyneDecoder decoder(model);
  DecodedPacket packet;
  ASSERT_EQ(decoder.decode(builder.bytes(), packet), DecodeStatus::kData);
  EXPECT_EQ(packet.blocks_per_group, 4u);
  ASSERT_EQ(packet.sequences, 3u);
  ASSERT_EQ(packet.returns_per_sequence, 128u);
  const LidarReturn& a = packet.sequence(0)[40];
  EXPECT_TRUE(a.valid);
  EXPECT_EQ(a.laser, 40);
  EXPECT_EQ(a.intensity, 9);
  EXPECT_FLOAT_EQ(a.distance_m, 10.0f);
  EXPECT_EQ(a.time_offset_ns, 13'325);
  expect_point(a, expected_point(10.0, model.elevation_deg[40], 1000.0 + 20.0 * 13'325 / 53'300, 0.0));
  // The last group borrows its predecessor's 20-centidegree step.
  const LidarReturn& b = packet.sequence(2)[95];
  EXPECT_EQ(b.laser, 95);
  EXPECT_EQ(b.time_offset_ns, 2 * 53'300 + 11 * 2'665);
  expect_point(b, expected_point(4.0, model.elevation_deg[95], 1040.0 + 20.0 * 29'315 / 53'300, 0.0));
  std::size_t valid = 0;
  for (const LidarReturn& r : packet.returns) valid += r.valid ? 1 : 0;
  EXPECT_EQ(valid, 2u);

  // A block flagged as another bank, banks of one sequence at different azimuths, and
  // dual returns (not modelled for this sensor) are refused.
  PacketBuilder wrong_bank = builder;
  wrong_bank.at(101) = std::byte{0xEE};
  EXPECT_EQ(decoder.decode(wrong_bank.bytes(), packet), DecodeStatus::kBadBlockFlag);
  PacketBuilder split = builder;
  split.azimuth(2, 1001);
  EXPECT_EQ(decoder.decode(split.bytes(), packet), DecodeStatus::kImplausibleAzimuthStep);
  PacketBuilder dual = builder;
  dual.factory(0x39, 0x63);
  EXPECT_EQ(decoder.decode(dual.bytes(), packet), DecodeStatus::kUnsupportedReturnMode);
  // A VLP-16 table reading these packets sees the bank flags as corruption.
  VelodyneDecoder vlp16(kVlp16);
  EXPECT_EQ(vlp16.decode(builder.bytes(), packet), DecodeStatus::kBadBlockFlag);
}

TEST(LidarModel, TablesAreFoundByName) {
  EXPECT_EQ(find_lidar_model("vlp16"), &kVlp16);
  EXPECT_EQ(find_lidar_model("hdl32e"), &kHdl32e);
  EXPECT_EQ(find_lidar_model("vls128"), nullptr);
  EXPECT_EQ(kVlp16.group_period_ns(), 110'592);
  EXPECT_EQ(kHdl32e.group_period_ns(), 46'080);
  EXPECT_EQ(kVlp16.packet_period_ns(), 12 * 110'592);
  EXPECT_EQ(velodyne_product_name(0x22), "VLP-16 / Puck LITE");
  EXPECT_EQ(velodyne_product_name(0x00), "");
}

// Figures of the real capture, cross-checked with an independent standard-library Python
// reading of the same bytes (drivers/README.md gives the script's logic).
TEST(Vlp16RealCapture, DecodesEveryPacketWithTheExpectedFigures) {
  TALUS_REQUIRE_DATA_FILE(path, "lidar/vlp16.pcap");
  MappedFile file;
  std::string error;
  ASSERT_TRUE(file.open(path, error)) << error;
  PcapReader reader;
  ASSERT_TRUE(reader.open(file.bytes()));
  VelodyneDecoder decoder(kVlp16);
  DecodedPacket packet;
  std::uint64_t returns = 0, valid = 0, data_port = 0, position_port = 0;
  float min_m = 1e9f, max_m = 0.0f;
  std::uint64_t azimuth_advance_cdeg = 0;
  std::optional<std::uint16_t> previous_block;
  while (const auto datagram = reader.next()) {
    const std::uint16_t port = datagram->udp.destination_port;
    data_port += port == 2368;
    position_port += port == 8308;
    if (decoder.decode(datagram->udp.payload, packet) != DecodeStatus::kData) continue;
    EXPECT_EQ(port, 2368);
    EXPECT_EQ(packet.return_mode, ReturnMode::kStrongest);
    // Firmware before 3.0.29.0 predates the factory bytes: this VLP-16 says 0x21.
    EXPECT_EQ(packet.product_id, 0x21);
    for (const LidarReturn& r : packet.returns) {
      ++returns;
      if (!r.valid) continue;
      ++valid;
      min_m = std::min(min_m, r.distance_m);
      max_m = std::max(max_m, r.distance_m);
    }
    for (const std::uint16_t azimuth : packet.block_azimuth_cdeg) {
      if (previous_block) azimuth_advance_cdeg += (azimuth + 36000u - *previous_block) % 36000u;
      previous_block = azimuth;
    }
  }
  EXPECT_EQ(reader.stop_reason(), PcapStop::kEndOfFile);
  EXPECT_EQ(data_port, 84u);
  EXPECT_EQ(position_port, 16u);
  const VelodyneCounters& counters = decoder.counters();
  EXPECT_EQ(counters.data_packets, 84u);
  EXPECT_EQ(counters.position_packets, 16u);
  EXPECT_EQ(counters.malformed(), 0u);
  EXPECT_EQ(counters.product_mismatches, 84u);
  EXPECT_EQ(returns, 84u * 12 * 32);
  EXPECT_EQ(valid, 19'579u);
  EXPECT_FLOAT_EQ(min_m, 2.430f);
  EXPECT_FLOAT_EQ(max_m, 109.848f);
  // From block azimuth 250.35° round past 360° to 290.80°: more than one revolution.
  EXPECT_EQ(azimuth_advance_cdeg, 40'045u);
  EXPECT_GE(azimuth_advance_cdeg, 36'000u);
}

}  // namespace
}  // namespace talus::drivers
