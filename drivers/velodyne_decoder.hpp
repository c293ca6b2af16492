#pragma once
// Decodes Velodyne data packets (UDP payload, 1206 bytes: 12 blocks of flag, azimuth
// and 32 data points, then a timestamp and two factory bytes; lidar_model.hpp says how a
// model's firing sequences fill the blocks) into returns with their
// firing time, interpolated azimuth and Cartesian position in the sensor frame. Position
// packets (512 bytes, UDP 8308) are recognised and ignored. Anything else is counted under
// the first reason it fails and dropped.
//
// Sensor frame: REP-103 (x forward, y left, z up), origin at the sensor's optical centre.
// The manual's frame has y forward and x right with the azimuth clockwise from y; here the
// azimuth is the same clockwise angle, measured from x.
//
// Allocation-free: the decoder and its output are sized at construction.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "drivers/lidar_model.hpp"

namespace talus::drivers {

inline constexpr std::size_t kVelodyneDataBytes = 1206;
inline constexpr std::size_t kVelodynePositionBytes = 512;
inline constexpr std::size_t kVelodyneReturnsPerPacket = kVelodyneBlocks * kVelodynePointsPerBlock;
inline constexpr std::uint32_t kMicrosecondsPerHour = 3'600'000'000u;

enum class ReturnMode : std::uint8_t { kStrongest = 0x37, kLast = 0x38, kDual = 0x39 };

enum class ReturnKind : std::uint8_t {
  kStrongest,          // strongest-return mode
  kLast,               // last-return mode, or the first block of a dual-return pair
  kStrongestOrSecond,  // second block of a dual pair: the strongest echo, or the second
                       // strongest when the strongest was also the last
};

enum class DecodeStatus : std::uint8_t {
  kData,
  kPosition,
  kWrongLength,
  kBadBlockFlag,            // not 0xFFEE, or not the flag of the bank the block carries
  kAzimuthOutOfRange,       // a block azimuth >= 36000 (hundredths of a degree)
  kImplausibleAzimuthStep,  // blocks go backwards, faster than the model can spin, or a
                            // dual-return pair or the banks of a sequence disagree
  kUnknownProduct,          // factory byte 2 names no Velodyne product
  kUnknownReturnMode,       // factory byte 1 is not 0x37, 0x38 or 0x39
  kUnsupportedReturnMode,   // dual returns from a model whose dual timing is undocumented
  kTimestampOutOfRange,     // microseconds past the hour >= 3.6e9
};

const char* to_string(DecodeStatus status) noexcept;
const char* to_string(ReturnMode mode) noexcept;

struct VelodyneCounters {
  std::uint64_t data_packets = 0;
  std::uint64_t position_packets = 0;
  // Data packets whose product byte names another known product. They are decoded with
  // the configured model: product ids are shared between models and firmware before
  // 3.0.29.0 predates the factory bytes, so the configured model is the authority.
  std::uint64_t product_mismatches = 0;
  std::uint64_t wrong_length = 0;
  std::uint64_t bad_block_flag = 0;
  std::uint64_t azimuth_out_of_range = 0;
  std::uint64_t implausible_azimuth_step = 0;
  std::uint64_t unknown_product = 0;
  std::uint64_t unknown_return_mode = 0;
  std::uint64_t unsupported_return_mode = 0;
  std::uint64_t timestamp_out_of_range = 0;

  std::uint64_t malformed() const noexcept {
    return wrong_length + bad_block_flag + azimuth_out_of_range + implausible_azimuth_step +
           unknown_product + unknown_return_mode + unsupported_return_mode +
           timestamp_out_of_range;
  }
};

struct LidarReturn {
  float x_m, y_m, z_m;
  float distance_m;      // 0: no echo
  float azimuth_rad;     // this laser's firing azimuth, [0, 2π)
  std::int32_t time_offset_ns;  // firing time minus the packet timestamp
  std::uint8_t intensity;       // calibrated reflectivity
  std::uint8_t laser;           // index into the model's laser table
  ReturnKind kind;
  bool valid;  // an echo, and in dual mode not the copy of its pair's only echo
};

struct DecodedPacket {
  std::uint32_t timestamp_us = 0;  // microseconds past the hour
  std::uint8_t product_id = 0;
  ReturnMode return_mode = ReturnMode::kStrongest;
  std::array<std::uint16_t, kVelodyneBlocks> block_azimuth_cdeg{};
  // Consecutive blocks sharing one azimuth: 2 for a dual-return pair, the bank count for a
  // model above 32 lasers, else 1.
  std::size_t blocks_per_group = 1;
  // Firing sequences in time order; each holds returns_per_sequence consecutive returns
  // (laser-major; in dual mode the last echo, then the strongest, for each laser).
  std::size_t sequences = 0;
  std::size_t returns_per_sequence = 0;
  std::array<float, 2 * kVelodyneBlocks> sequence_azimuth_rad{};
  std::array<std::int32_t, 2 * kVelodyneBlocks> sequence_time_offset_ns{};
  std::array<LidarReturn, kVelodyneReturnsPerPacket> returns{};

  std::span<const LidarReturn> sequence(std::size_t index) const noexcept {
    return std::span<const LidarReturn>(returns).subspan(index * returns_per_sequence,
                                                         returns_per_sequence);
  }
};

class VelodyneDecoder {
 public:
  explicit VelodyneDecoder(const LidarModel& model) noexcept;

  // `out` is written only when the status is kData.
  DecodeStatus decode(std::span<const std::byte> payload, DecodedPacket& out) noexcept;

  const LidarModel& model() const noexcept { return model_; }
  const VelodyneCounters& counters() const noexcept { return counters_; }

 private:
  DecodeStatus check(const std::byte* packet) noexcept;
  DecodeStatus count(DecodeStatus status) noexcept;

  const LidarModel& model_;
  std::uint32_t max_group_step_cdeg_;
  std::array<double, kMaxLasers> cos_elevation_{};
  std::array<double, kMaxLasers> sin_elevation_{};
  VelodyneCounters counters_;
};

}  // namespace talus::drivers
