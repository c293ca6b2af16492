#include "drivers/velodyne_decoder.hpp"

#include <cmath>
#include <numbers>

#include "drivers/byte_order.hpp"

namespace talus::drivers {
namespace {

constexpr std::size_t kBlockBytes = 100;
constexpr std::size_t kTimestampOffset = 1200;
constexpr std::size_t kReturnModeOffset = 1204;
constexpr std::size_t kProductOffset = 1205;
constexpr std::uint32_t kFullTurnCdeg = 36000;
constexpr double kRadPerCdeg = std::numbers::pi / 18000.0;

std::uint32_t azimuth_step_cdeg(std::uint16_t from, std::uint16_t to) noexcept {
  return (static_cast<std::uint32_t>(to) + kFullTurnCdeg - from) % kFullTurnCdeg;
}

double wrap_cdeg(double azimuth_cdeg) noexcept {
  const double wrapped = std::fmod(azimuth_cdeg, double{kFullTurnCdeg});
  return wrapped < 0.0 ? wrapped + kFullTurnCdeg : wrapped;
}

}  // namespace

const char* to_string(DecodeStatus status) noexcept {
  switch (status) {
    case DecodeStatus::kData: return "data";
    case DecodeStatus::kPosition: return "position";
    case DecodeStatus::kWrongLength: return "wrong_length";
    case DecodeStatus::kBadBlockFlag: return "bad_block_flag";
    case DecodeStatus::kAzimuthOutOfRange: return "azimuth_out_of_range";
    case DecodeStatus::kImplausibleAzimuthStep: return "implausible_azimuth_step";
    case DecodeStatus::kUnknownProduct: return "unknown_product";
    case DecodeStatus::kUnknownReturnMode: return "unknown_return_mode";
    case DecodeStatus::kUnsupportedReturnMode: return "unsupported_return_mode";
    case DecodeStatus::kTimestampOutOfRange: return "timestamp_out_of_range";
  }
  return "?";
}

const char* to_string(ReturnMode mode) noexcept {
  switch (mode) {
    case ReturnMode::kStrongest: return "strongest";
    case ReturnMode::kLast: return "last";
    case ReturnMode::kDual: return "dual";
  }
  return "?";
}

VelodyneDecoder::VelodyneDecoder(const LidarModel& model) noexcept
    : model_(model),
      // Twice the fastest rotation the model is specified for: encoder jitter stays well
      // inside, a corrupted azimuth almost never does.
      max_group_step_cdeg_(static_cast<std::uint32_t>(
          2.0 * model.max_rotation_hz * kFullTurnCdeg *
          static_cast<double>(model.group_period_ns()) * 1e-9)) {
  for (std::size_t laser = 0; laser < model.lasers; ++laser) {
    const double elevation_rad = model.elevation_deg[laser] * std::numbers::pi / 180.0;
    cos_elevation_[laser] = std::cos(elevation_rad);
    sin_elevation_[laser] = std::sin(elevation_rad);
  }
}

DecodeStatus VelodyneDecoder::count(DecodeStatus status) noexcept {
  switch (status) {
    case DecodeStatus::kData: ++counters_.data_packets; break;
    case DecodeStatus::kPosition: ++counters_.position_packets; break;
    case DecodeStatus::kWrongLength: ++counters_.wrong_length; break;
    case DecodeStatus::kBadBlockFlag: ++counters_.bad_block_flag; break;
    case DecodeStatus::kAzimuthOutOfRange: ++counters_.azimuth_out_of_range; break;
    case DecodeStatus::kImplausibleAzimuthStep: ++counters_.implausible_azimuth_step; break;
    case DecodeStatus::kUnknownProduct: ++counters_.unknown_product; break;
    case DecodeStatus::kUnknownReturnMode: ++counters_.unknown_return_mode; break;
    case DecodeStatus::kUnsupportedReturnMode: ++counters_.unsupported_return_mode; break;
    case DecodeStatus::kTimestampOutOfRange: ++counters_.timestamp_out_of_range; break;
  }
  return status;
}

DecodeStatus VelodyneDecoder::check(const std::byte* packet) noexcept {
  const auto mode = static_cast<std::uint8_t>(packet[kReturnModeOffset]);
  if (mode != static_cast<std::uint8_t>(ReturnMode::kStrongest) &&
      mode != static_cast<std::uint8_t>(ReturnMode::kLast) &&
      mode != static_cast<std::uint8_t>(ReturnMode::kDual)) {
    return DecodeStatus::kUnknownReturnMode;
  }
  const bool dual = mode == static_cast<std::uint8_t>(ReturnMode::kDual);
  if (dual && !model_.dual_return_timing_known) return DecodeStatus::kUnsupportedReturnMode;
  if (velodyne_product_name(static_cast<std::uint8_t>(packet[kProductOffset])).empty()) {
    return DecodeStatus::kUnknownProduct;
  }
  if (load_le32(packet + kTimestampOffset) >= kMicrosecondsPerHour) {
    return DecodeStatus::kTimestampOutOfRange;
  }
  std::array<std::uint16_t, kVelodyneBlocks> azimuth{};
  for (std::size_t block = 0; block < kVelodyneBlocks; ++block) {
    const std::byte* b = packet + block * kBlockBytes;
    const auto bank_flag = static_cast<std::byte>(0xEE - 0x11 * (block % model_.banks));
    if (b[0] != std::byte{0xFF} || b[1] != bank_flag) return DecodeStatus::kBadBlockFlag;
    azimuth[block] = load_le16(b + 2);
    if (azimuth[block] >= kFullTurnCdeg) return DecodeStatus::kAzimuthOutOfRange;
  }
  const std::size_t stride = (dual ? 2 : 1) * model_.banks;
  for (std::size_t group = 0; group < kVelodyneBlocks; group += stride) {
    for (std::size_t block = group + 1; block < group + stride; ++block) {
      if (azimuth[block] != azimuth[group]) return DecodeStatus::kImplausibleAzimuthStep;
    }
    if (group + stride < kVelodyneBlocks &&
        azimuth_step_cdeg(azimuth[group], azimuth[group + stride]) > max_group_step_cdeg_) {
      return DecodeStatus::kImplausibleAzimuthStep;
    }
  }
  return DecodeStatus::kData;
}

DecodeStatus VelodyneDecoder::decode(std::span<const std::byte> payload,
                                     DecodedPacket& out) noexcept {
  if (payload.size() == kVelodynePositionBytes) return count(DecodeStatus::kPosition);
  if (payload.size() != kVelodyneDataBytes) return count(DecodeStatus::kWrongLength);
  const std::byte* packet = payload.data();
  const DecodeStatus status = check(packet);
  if (status != DecodeStatus::kData) return count(status);

  out.timestamp_us = load_le32(packet + kTimestampOffset);
  out.product_id = static_cast<std::uint8_t>(packet[kProductOffset]);
  out.return_mode = static_cast<ReturnMode>(packet[kReturnModeOffset]);
  if (out.product_id != model_.product_id) ++counters_.product_mismatches;
  for (std::size_t block = 0; block < kVelodyneBlocks; ++block) {
    out.block_azimuth_cdeg[block] = load_le16(packet + block * kBlockBytes + 2);
  }

  // In dual mode a pair of blocks (of bank groups) carries two echoes of the same
  // firings: the blocks sharing one azimuth are one group in time.
  const bool dual = out.return_mode == ReturnMode::kDual;
  const std::size_t echoes = dual ? 2 : 1;
  const std::size_t banks = model_.banks;
  const std::size_t per_group = echoes * banks;
  const std::size_t groups = kVelodyneBlocks / per_group;
  const std::size_t lasers = model_.lasers;
  const std::size_t per_block = model_.sequences_per_block;
  const std::int64_t group_period_ns = model_.group_period_ns();
  const double group_ns = static_cast<double>(group_period_ns);
  const ReturnKind first_kind =
      out.return_mode == ReturnMode::kStrongest ? ReturnKind::kStrongest : ReturnKind::kLast;
  out.blocks_per_group = per_group;
  out.sequences = groups * per_block;
  out.returns_per_sequence = lasers * echoes;

  std::size_t next = 0;
  for (std::size_t group = 0; group < groups; ++group) {
    const std::uint16_t azimuth = out.block_azimuth_cdeg[group * per_group];
    // The manual's interpolation assumes constant rotation across the group; the last
    // group borrows its predecessor's step, having no successor in the packet.
    const std::size_t step_from = group + 1 < groups ? group : group - 1;
    const double step_cdeg =
        azimuth_step_cdeg(out.block_azimuth_cdeg[step_from * per_group],
                          out.block_azimuth_cdeg[(step_from + 1) * per_group]);
    for (std::size_t in_block = 0; in_block < per_block; ++in_block) {
      const std::size_t sequence = group * per_block + in_block;
      const std::int64_t since_group_ns =
          static_cast<std::int64_t>(in_block) * model_.sequence_period_ns;
      const std::int64_t sequence_offset_ns = model_.first_firing_after_timestamp_ns +
                                              static_cast<std::int64_t>(group) * group_period_ns +
                                              since_group_ns;
      out.sequence_time_offset_ns[sequence] = static_cast<std::int32_t>(sequence_offset_ns);
      out.sequence_azimuth_rad[sequence] = static_cast<float>(
          wrap_cdeg(azimuth + step_cdeg * static_cast<double>(since_group_ns) / group_ns) *
          kRadPerCdeg);
      for (std::size_t laser = 0; laser < lasers; ++laser) {
        const std::int64_t firing_ns = since_group_ns + model_.firing_time_ns[laser];
        const double azimuth_rad =
            wrap_cdeg(azimuth + step_cdeg * static_cast<double>(firing_ns) / group_ns +
                      model_.azimuth_offset_deg[laser] * 100.0) *
            kRadPerCdeg;
        const double cos_azimuth = std::cos(azimuth_rad);
        const double sin_azimuth = std::sin(azimuth_rad);
        // Data point `slot` of the group's blocks, counted across its banks.
        const std::size_t slot = in_block * lasers + laser;
        const std::size_t bank = slot / kVelodynePointsPerBlock;
        const std::size_t point = slot % kVelodynePointsPerBlock;
        for (std::size_t echo = 0; echo < echoes; ++echo) {
          const std::size_t block = group * per_group + echo * banks + bank;
          const std::byte* data = packet + block * kBlockBytes + 4 + point * 3;
          const std::uint16_t raw_distance = load_le16(data);
          const double distance_m = raw_distance * model_.distance_unit_m;
          const double horizontal_m = distance_m * cos_elevation_[laser];
          LidarReturn& r = out.returns[next++];
          r.x_m = static_cast<float>(horizontal_m * cos_azimuth);
          r.y_m = static_cast<float>(-horizontal_m * sin_azimuth);
          r.z_m = static_cast<float>(distance_m * sin_elevation_[laser] +
                                     model_.vertical_offset_m[laser]);
          r.distance_m = static_cast<float>(distance_m);
          r.azimuth_rad = static_cast<float>(azimuth_rad);
          r.time_offset_ns = static_cast<std::int32_t>(sequence_offset_ns +
                                                       model_.firing_time_ns[laser]);
          r.intensity = static_cast<std::uint8_t>(data[2]);
          r.laser = static_cast<std::uint8_t>(laser);
          r.kind = echo == 0 ? first_kind : ReturnKind::kStrongestOrSecond;
          // The manual: with a single echo both blocks of the pair carry the same data.
          const std::byte* pair = data - banks * kBlockBytes;
          const bool copy_of_pair =
              echo == 1 && raw_distance == load_le16(pair) && data[2] == pair[2];
          r.valid = raw_distance != 0 && !copy_of_pair;
        }
      }
    }
  }
  return count(DecodeStatus::kData);
}

}  // namespace talus::drivers
