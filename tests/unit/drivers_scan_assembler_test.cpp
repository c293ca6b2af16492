// Scan assembly: cuts at the wrap and at a configured angle, per-point times, de-skew under
// a known yaw rate, extrinsics, hour wraps, health (gaps, rate, timeouts), the ring, and a
// real capture.
#include "drivers/scan_assembler.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "drivers/mapped_file.hpp"
#include "drivers/pcap_reader.hpp"
#include "drivers_test_support.hpp"

namespace talus::drivers {
namespace {

using test::PacketBuilder;

constexpr double kPi = std::numbers::pi;
constexpr std::int64_t kPacketNs = 12 * 110'592;  // VLP-16, single return

// A VLP-16 spinning at 40 hundredths of a degree per block (10.05 Hz): packet k's blocks
// start at first + 480 k, its timestamp is first_us + k × 1327.104 µs rounded down.
struct Stream {
  std::uint32_t first_cdeg = 35'000;
  std::uint32_t first_us = 1'000'000;
  std::uint16_t raw_distance = 2500;  // 5 m

  test::Bytes packet(std::uint64_t k) const {
    PacketBuilder b;
    b.sweep(static_cast<std::uint32_t>((first_cdeg + 480 * k) % 36000), 40)
        .all_points(raw_distance, 100)
        .timestamp(static_cast<std::uint32_t>((first_us + k * kPacketNs / 1000) % 3'600'000'000u));
    return b.bytes();
  }
  std::int64_t now_ns(std::uint64_t k) const { return static_cast<std::int64_t>(k) * kPacketNs; }
};

// Collects every scan as it is published.
struct Collected {
  std::vector<Scan> headers;
  std::vector<std::vector<ScanPoint>> points;
};

void drain(ScanAssembler& assembler, Collected& out) {
  while (const Scan* scan = assembler.take_scan()) {
    out.headers.push_back(*scan);
    out.points.emplace_back(scan->points.begin(), scan->points.end());
  }
}

Collected run(ScanAssembler& assembler, const Stream& stream, std::uint64_t packets) {
  Collected out;
  for (std::uint64_t k = 0; k < packets; ++k) {
    assembler.add_packet(stream.packet(k), stream.now_ns(k));
    drain(assembler, out);
  }
  return out;
}

TEST(ScanAssembler, CutsExactlyAtTheWrap) {
  ScanAssembler assembler(kVlp16, {});
  // 20 hundredths per sequence: the wrap comes after 50 sequences, then every 1800.
  const Collected scans = run(assembler, Stream{}, 400);
  ASSERT_EQ(scans.headers.size(), 6u);
  EXPECT_FALSE(scans.headers[0].complete);
  EXPECT_EQ(scans.headers[0].columns, 50u);
  EXPECT_EQ(scans.points[0].size(), 50u * 16);
  for (std::size_t i = 1; i < scans.headers.size(); ++i) {
    SCOPED_TRACE(i);
    const Scan& scan = scans.headers[i];
    const auto& points = scans.points[i];
    EXPECT_EQ(scan.sequence, i);
    EXPECT_TRUE(scan.complete);
    EXPECT_EQ(scan.columns, 1800u);
    ASSERT_EQ(points.size(), 1800u * 16);
    // Starts with the firing at 0.00°, ends with the last firing before it.
    EXPECT_EQ(points.front().azimuth_rad, 0.0f);
    EXPECT_EQ(points.front().column, 0u);
    EXPECT_EQ(points.front().time_s, 0.0f);
    EXPECT_EQ(points.back().column, 1799u);
    EXPECT_EQ(points.back().laser, 15);
    EXPECT_NEAR(points.back().azimuth_rad, (35'980 + 40 * (15 * 2.304 / 110.592)) * kPi / 18'000,
                1e-6);
    // One revolution of 1800 sequences of 55.296 µs (timestamps are whole microseconds).
    const double last_firing_s = (1799 * 55.296 + 15 * 2.304) * 1e-6;
    EXPECT_NEAR(points.back().time_s, last_firing_s, 1e-6);
    EXPECT_NEAR(static_cast<double>(scan.end_time_ns - scan.start_time_ns) * 1e-9, last_firing_s, 1e-6);
    EXPECT_NEAR(static_cast<double>(scan.start_time_ns - scans.headers[i - 1].start_time_ns) * 1e-9,
                i == 1 ? 50 * 55.296e-6 : 1800 * 55.296e-6, 1e-6);
    EXPECT_FALSE(scan.deskewed);
    EXPECT_EQ(scan.azimuth_gaps, 0u);
  }
  const LidarHealth health = assembler.health();
  EXPECT_EQ(health.scans, 6u);
  EXPECT_EQ(health.liveness.packets, 400u);
  EXPECT_EQ(health.liveness.azimuth_gaps, 0u);
  EXPECT_EQ(health.decoder.data_packets, 400u);
}

TEST(ScanAssembler, CutsAtAConfiguredAngle) {
  ScanAssemblerConfig config;
  config.cut_azimuth_rad = kPi / 2;
  ScanAssembler assembler(kVlp16, config);
  const Collected scans = run(assembler, Stream{}, 400);
  ASSERT_GE(scans.headers.size(), 3u);
  // 35000 + 20 k reaches 9000 (mod 36000) at sequence 500.
  EXPECT_EQ(scans.headers[0].columns, 500u);
  for (std::size_t i = 1; i < scans.headers.size(); ++i) {
    EXPECT_EQ(scans.headers[i].columns, 1800u);
    EXPECT_FLOAT_EQ(scans.points[i].front().azimuth_rad, static_cast<float>(kPi / 2));
  }
}

// The sensor yaws at a constant rate about its own z axis.
class ConstantYaw final : public SensorMotion {
 public:
  explicit ConstantYaw(double rate_rad_per_s) : rate_(rate_rad_per_s) {}
  bool sensor_pose_at(std::int64_t sensor_time_ns, Pose3& pose) override {
    pose = {};
    pose.yaw_rad = rate_ * static_cast<double>(sensor_time_ns) * 1e-9;
    return true;
  }

 private:
  double rate_;
};

TEST(ScanAssembler, DeskewUnderAConstantYawRateTurnsEachPointByTheRateTimesItsAge) {
  constexpr double kRate = 0.5;  // rad/s
  ConstantYaw motion(kRate);
  ScanAssembler still(kVlp16, {});
  ScanAssembler moving(kVlp16, {}, &motion);
  const Stream stream;
  const Collected raw = run(still, stream, 200);
  const Collected deskewed = run(moving, stream, 200);
  ASSERT_EQ(raw.headers.size(), 3u);
  ASSERT_EQ(deskewed.headers.size(), 3u);
  const Scan& scan = deskewed.headers[1];
  EXPECT_TRUE(scan.deskewed);
  EXPECT_EQ(scan.deskew_pose_misses, 0u);
  const auto& a = raw.points[1];
  const auto& b = deskewed.points[1];
  ASSERT_EQ(a.size(), b.size());
  const double end_s = static_cast<double>(scan.end_time_ns - scan.start_time_ns) * 1e-9;
  double column_s = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (i == 0 || a[i].column != a[i - 1].column) column_s = a[i].time_s;
    const double turned = std::remainder(std::atan2(b[i].y_m, b[i].x_m) - std::atan2(a[i].y_m, a[i].x_m),
                                         2 * kPi);
    // A point seen at time t is where the sensor at the end sees it, turned back by the yaw
    // since t. The pose is taken per firing sequence, at its first laser.
    ASSERT_NEAR(turned, -kRate * (end_s - column_s), 2e-6) << "point " << i;
    ASSERT_NEAR(turned, -kRate * (end_s - a[i].time_s), kRate * 35e-6 + 2e-6) << "point " << i;
    ASSERT_NEAR(std::hypot(b[i].x_m, b[i].y_m), std::hypot(a[i].x_m, a[i].y_m), 1e-5);
    ASSERT_FLOAT_EQ(b[i].z_m, a[i].z_m);
  }
  // The first column is a whole revolution (99.5 ms) old: turned back by ~0.05 rad.
  EXPECT_NEAR(std::atan2(b[0].y_m, b[0].x_m) - std::atan2(a[0].y_m, a[0].x_m), -kRate * end_s, 2e-6);
}

TEST(ScanAssembler, ExtrinsicsMapSensorPointsIntoTheBaseFrame) {
  ScanAssemblerConfig config;
  config.base_from_sensor = {.x_m = 1.0, .y_m = 0.0, .z_m = 0.5, .roll_rad = 0, .pitch_rad = 0,
                             .yaw_rad = kPi / 2};
  ScanAssembler sensor_frame(kVlp16, {});
  ScanAssembler base_frame(kVlp16, config);
  const Collected a = run(sensor_frame, Stream{}, 100);
  const Collected b = run(base_frame, Stream{}, 100);
  ASSERT_EQ(a.points.size(), 2u);
  ASSERT_EQ(b.points.size(), 2u);
  for (std::size_t i = 0; i < a.points[1].size(); ++i) {
    const ScanPoint& p = a.points[1][i];
    const ScanPoint& q = b.points[1][i];
    ASSERT_NEAR(q.x_m, 1.0f - p.y_m, 2e-6f);
    ASSERT_NEAR(q.y_m, p.x_m, 2e-6f);
    ASSERT_NEAR(q.z_m, p.z_m + 0.5f, 2e-6f);
    ASSERT_EQ(q.distance_m, p.distance_m);
    ASSERT_EQ(q.azimuth_rad, p.azimuth_rad);
  }
}

TEST(ScanAssembler, TimeRunsOnAcrossTheTopOfTheHour) {
  Stream stream;
  stream.first_us = 3'599'950'000;  // 50 ms before the hour
  ScanAssembler assembler(kVlp16, {});
  const Collected scans = run(assembler, stream, 200);
  ASSERT_EQ(scans.headers.size(), 3u);
  const Scan& across = scans.headers[1];
  EXPECT_TRUE(across.complete);
  EXPECT_NEAR(static_cast<double>(across.end_time_ns - across.start_time_ns) * 1e-9,
              (1799 * 55.296 + 15 * 2.304) * 1e-6, 1e-6);
  EXPECT_GT(across.end_time_ns, std::int64_t{3'600'000'000} * 1000);
  EXPECT_EQ(assembler.health().time_backwards, 0u);

  // A repeated packet is older than the newest firing: counted and dropped.
  assembler.add_packet(stream.packet(199), stream.now_ns(200));
  EXPECT_EQ(assembler.health().time_backwards, 1u);
  EXPECT_EQ(assembler.health().liveness.packets, 200u);
}

TEST(ScanAssembler, HealthCountsGapsRateAndTimeouts) {
  const Stream stream;
  ScanAssembler assembler(kVlp16, {});
  Collected scans;
  assembler.update(0);
  std::uint64_t k = 0;
  for (; k < 1600; ++k) {
    // Scans cut at sequences 50, 1850, 3650, 5450, 7250, ... Lost: packets 200-202
    // (sequences 4800-4871, inside scan 3) and 300-302 (7200-7271, across the cut of scan 5).
    if ((k >= 200 && k < 203) || (k >= 300 && k < 303)) continue;
    assembler.add_packet(stream.packet(k), stream.now_ns(k));
    assembler.update(stream.now_ns(k));
    drain(assembler, scans);
  }
  LidarHealth health = assembler.health();
  EXPECT_EQ(health.liveness.packets, 1594u);
  EXPECT_EQ(health.liveness.azimuth_gaps, 2u);
  ASSERT_GE(scans.headers.size(), 7u);
  EXPECT_EQ(scans.headers[3].azimuth_gaps, 1u);
  EXPECT_EQ(scans.headers[3].columns, 1800u - 3 * 24);
  EXPECT_EQ(scans.headers[4].azimuth_gaps, 1u);
  EXPECT_EQ(scans.headers[4].columns, 7200u - 5450);
  EXPECT_EQ(scans.headers[5].azimuth_gaps, 1u);
  EXPECT_EQ(scans.headers[5].columns, 9050u - 7272);
  for (std::size_t i = 0; i < scans.headers.size(); ++i) {
    if (i < 3 || i > 5) {
      EXPECT_EQ(scans.headers[i].azimuth_gaps, 0u) << "scan " << i;
    }
  }
  // The window closes on the first event at or after 1 s: 753.5 packets per second.
  EXPECT_NEAR(health.liveness.packet_rate_hz, 1e9 / kPacketNs, 1.0);
  EXPECT_FALSE(health.liveness.timed_out);
  EXPECT_EQ(health.liveness.timeouts, 0u);

  const std::int64_t last_ns = stream.now_ns(k - 1);
  const std::size_t before = scans.headers.size();
  assembler.update(last_ns + 199'000'000);
  EXPECT_FALSE(assembler.health().liveness.timed_out);
  assembler.update(last_ns + 200'000'000);
  health = assembler.health();
  EXPECT_TRUE(health.liveness.timed_out);
  EXPECT_EQ(health.liveness.timeouts, 1u);
  // The partial scan is published, marked incomplete.
  drain(assembler, scans);
  ASSERT_EQ(scans.headers.size(), before + 1);
  EXPECT_FALSE(scans.headers.back().complete);
  assembler.update(last_ns + 900'000'000);
  EXPECT_EQ(assembler.health().liveness.timeouts, 1u);

  assembler.add_packet(stream.packet(k), last_ns + 901'000'000);
  EXPECT_FALSE(assembler.health().liveness.timed_out);
}

TEST(ScanAssembler, ASensorThatNeverSpeaksTimesOut) {
  ScanAssembler assembler(kVlp16, {});
  assembler.update(5'000'000'000);
  assembler.update(5'100'000'000);
  EXPECT_FALSE(assembler.health().liveness.timed_out);
  assembler.update(5'200'000'000);
  EXPECT_TRUE(assembler.health().liveness.timed_out);
  EXPECT_EQ(assembler.take_scan(), nullptr);
}

TEST(ScanAssembler, ASlowConsumerLosesTheOldestScansCounted) {
  ScanAssemblerConfig config;
  config.ring_scans = 3;
  config.max_points_per_scan = 10'000;
  ScanAssembler assembler(kVlp16, config);
  const Stream stream;
  for (std::uint64_t k = 0; k < 400; ++k) assembler.add_packet(stream.packet(k), stream.now_ns(k));
  const LidarHealth health = assembler.health();
  EXPECT_EQ(health.scans, 6u);
  // Three slots: one filling, two ready; scans 0 to 3 were reused.
  EXPECT_EQ(health.scans_overwritten, 4u);
  const Scan* scan = assembler.take_scan();
  ASSERT_NE(scan, nullptr);
  EXPECT_EQ(scan->sequence, 4u);
  EXPECT_EQ(scan->points.size(), 10'000u);
  EXPECT_EQ(scan->points_dropped, 1800u * 16 - 10'000);
  EXPECT_EQ(assembler.take_scan()->sequence, 5u);
  EXPECT_EQ(assembler.take_scan(), nullptr);
  // Scan 0 has 50 × 16 points, scans 1-5 lose 18800 each, the open scan 6 has 550 × 16.
  EXPECT_EQ(health.points_dropped, 5u * 18'800);
}

TEST(ScanAssembler, DropsAndCountsEchoesDimmerThanTheMinimum) {
  ScanAssemblerConfig config;
  config.min_intensity = 5;
  ScanAssembler assembler(kVlp16, config);
  // Every packet: 384 returns at intensity 100 but for three dust-like echoes (4, 3, 0),
  // and one at exactly the minimum, which is kept.
  const auto packet = [](std::uint64_t k) {
    PacketBuilder b;
    b.sweep(static_cast<std::uint32_t>((35'000 + 480 * k) % 36000), 40)
        .all_points(2500, 100)
        .point(0, 0, 2500, 4)
        .point(3, 7, 2500, 3)
        .point(11, 31, 2500, 0)
        .point(5, 2, 2500, 5)
        .timestamp(static_cast<std::uint32_t>(1'000'000 + k * kPacketNs / 1000));
    return b.bytes();
  };
  Collected out;
  for (std::uint64_t k = 0; k < 200; ++k) {
    assembler.add_packet(packet(k), static_cast<std::int64_t>(k) * kPacketNs);
    drain(assembler, out);
  }
  ASSERT_EQ(out.headers.size(), 3u);
  // Scan 1 is a whole revolution: each block of 75 packets.
  const Scan& scan = out.headers[1];
  EXPECT_EQ(scan.dim_returns, 75u * 3);
  EXPECT_EQ(out.points[1].size(), 75u * (384 - 3));
  for (const ScanPoint& p : out.points[1]) EXPECT_GE(p.intensity, 5);
  EXPECT_EQ(assembler.health().dim_returns, 200u * 3);
  EXPECT_EQ(assembler.health().decoder.malformed(), 0u);
}

// Knows the pose only for a while.
class PartialMotion final : public SensorMotion {
 public:
  PartialMotion(std::int64_t from_ns, std::int64_t to_ns) : from_ns_(from_ns), to_ns_(to_ns) {}
  bool sensor_pose_at(std::int64_t sensor_time_ns, Pose3& pose) override {
    pose = {};
    return sensor_time_ns >= from_ns_ && sensor_time_ns <= to_ns_;
  }

 private:
  std::int64_t from_ns_, to_ns_;
};

TEST(ScanAssembler, MissingPosesAreCountedNotHidden) {
  const Stream stream;
  PartialMotion never(1, 0);
  ScanAssembler blind(kVlp16, {}, &never);
  const Collected a = run(blind, stream, 100);
  ASSERT_EQ(a.headers.size(), 2u);
  EXPECT_FALSE(a.headers[1].deskewed);
  EXPECT_EQ(blind.health().deskew_unavailable, 2u);

  // Known from the middle of scan 1 on: its end pose exists, its early columns do not.
  const std::int64_t scan1_start_ns = a.headers[1].start_time_ns;
  PartialMotion late(scan1_start_ns + 50'000'000, std::int64_t{1} << 62);
  ScanAssembler partial(kVlp16, {}, &late);
  const Collected b = run(partial, stream, 100);
  ASSERT_EQ(b.headers.size(), 2u);
  EXPECT_TRUE(b.headers[1].deskewed);
  EXPECT_GT(b.headers[1].deskew_pose_misses, 800u);
  EXPECT_LT(b.headers[1].deskew_pose_misses, 1000u);
  EXPECT_EQ(partial.health().deskew_pose_misses,
            b.headers[0].deskew_pose_misses + b.headers[1].deskew_pose_misses);
}

TEST(ScanAssemblerRealCapture, AssemblesTheCaptureIntoTwoPartialScans) {
  TALUS_REQUIRE_DATA_FILE(path, "lidar/vlp16.pcap");
  MappedFile file;
  std::string error;
  ASSERT_TRUE(file.open(path, error)) << error;
  PcapReader reader;
  ASSERT_TRUE(reader.open(file.bytes()));
  ScanAssembler assembler(kVlp16, {});
  Collected scans;
  std::int64_t last_ns = 0;
  while (const auto d = reader.next()) {
    last_ns = d->timestamp_ns;
    assembler.add_packet(d->udp.payload, last_ns);
    drain(assembler, scans);
  }
  assembler.update(last_ns + 1'000'000'000);
  drain(assembler, scans);
  // The capture starts at 250.35° and wraps once (packet 23): two partial revolutions.
  ASSERT_EQ(scans.headers.size(), 2u);
  EXPECT_FALSE(scans.headers[0].complete);
  EXPECT_FALSE(scans.headers[1].complete);
  EXPECT_EQ(scans.headers[0].columns, 23u * 24);
  EXPECT_EQ(scans.headers[1].columns, 61u * 24);
  EXPECT_EQ(scans.points[0].size() + scans.points[1].size(), 19'579u);
  const LidarHealth health = assembler.health();
  EXPECT_EQ(health.liveness.packets, 84u);
  EXPECT_EQ(health.liveness.azimuth_gaps, 0u);
  EXPECT_EQ(health.decoder.position_packets, 16u);
  EXPECT_EQ(health.decoder.malformed(), 0u);
  EXPECT_EQ(health.time_backwards, 0u);
  EXPECT_EQ(health.liveness.timeouts, 1u);
}

}  // namespace
}  // namespace talus::drivers
