#pragma once
// What differs between Velodyne models that share the 1206-byte data packet: the laser
// table (elevation, azimuth offset, vertical offset), the firing timing, the distance
// unit and how a firing sequence maps onto the packet's 12 blocks of 32 data points. One
// decoder reads every model through this table, so a new model is a new entry, not a new
// decoder. Values come from each model's user manual (cited per entry).
//
// Blocks that share one azimuth form a group. Up to 32 lasers, a block holds
// 32 / lasers whole firing sequences (VLP-16: 2, HDL-32E: 1). Above 32, one sequence
// spans `banks` = lasers / 32 consecutive blocks whose flags name the bank of 32 lasers
// they carry — 0xFFEE, 0xFFDD, 0xFFCC, 0xFFBB, as the HDL-64E and VLS-128 number them.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace talus::drivers {

inline constexpr std::size_t kMaxLasers = 128;
inline constexpr std::size_t kVelodyneBlocks = 12;
inline constexpr std::size_t kVelodynePointsPerBlock = 32;

struct LidarModel {
  std::string_view name;
  std::uint8_t product_id;          // factory byte 2 this model reports
  std::size_t lasers;               // lasers fired in one firing sequence
  std::size_t sequences_per_block;  // 32 / lasers up to 32 lasers, else 1
  std::size_t banks;                // blocks one firing sequence spans: lasers / 32, or 1
  double distance_unit_m;
  std::int64_t sequence_period_ns;  // one firing sequence including recharge
  // Time of the packet's first firing minus the packet timestamp: the VLP-16 stamps the
  // first firing, the HDL-32E the end of packet assembly.
  std::int64_t first_firing_after_timestamp_ns;
  double max_rotation_hz;           // bounds a plausible azimuth step between blocks
  bool dual_return_timing_known;    // the manual documents dual-return timing
  std::array<double, kMaxLasers> elevation_deg;
  std::array<double, kMaxLasers> azimuth_offset_deg;  // added to the firing's azimuth
  std::array<double, kMaxLasers> vertical_offset_m;   // laser origin above sensor origin
  std::array<std::int64_t, kMaxLasers> firing_time_ns;  // from its sequence's start

  // Time from one group of blocks (one azimuth) to the next.
  std::int64_t group_period_ns() const noexcept {
    return sequence_period_ns * static_cast<std::int64_t>(sequences_per_block);
  }
  // Groups in a single-return packet, and the time the packet covers.
  std::size_t groups_per_packet() const noexcept { return kVelodyneBlocks / banks; }
  std::int64_t packet_period_ns() const noexcept {
    return group_period_ns() * static_cast<std::int64_t>(groups_per_packet());
  }
};

// VLP-16 User Manual 63-9243 Rev. D: laser table with vertical corrections (p. 54), product
// id (table 9-2), 2 mm distance unit (data point definition), firing timing 2.304 µs per
// laser and 55.296 µs per sequence, timestamp at the first firing (p. 62), 5-20 Hz rotation.
inline constexpr LidarModel kVlp16{
    .name = "vlp16",
    .product_id = 0x22,
    .lasers = 16,
    .sequences_per_block = 2,
    .banks = 1,
    .distance_unit_m = 0.002,
    .sequence_period_ns = 55'296,
    .first_firing_after_timestamp_ns = 0,
    .max_rotation_hz = 20.0,
    .dual_return_timing_known = true,
    .elevation_deg = {-15, 1, -13, 3, -11, 5, -9, 7, -7, 9, -5, 11, -3, 13, -1, 15},
    .azimuth_offset_deg = {},
    .vertical_offset_m = {0.0112, -0.0007, 0.0097, -0.0022, 0.0081, -0.0037, 0.0066, -0.0051,
                          0.0051, -0.0066, 0.0037, -0.0081, 0.0022, -0.0097, 0.0007, -0.0112},
    .firing_time_ns = {0, 2304, 4608, 6912, 9216, 11520, 13824, 16128, 18432, 20736, 23040,
                       25344, 27648, 29952, 32256, 34560},
};

// HDL-32E User's Manual: laser table ("Laser Firing Sequence", in packet order),
// one laser every 1.152 µs and 46.08 µs per firing cycle, first firing 542.592 µs before
// the timestamp (Appendix E), 2 mm distance unit (Appendix B), 5-20 Hz rotation. That
// manual predates dual returns, so dual-return packets of this model are refused.
inline constexpr LidarModel kHdl32e{
    .name = "hdl32e",
    .product_id = 0x21,
    .lasers = 32,
    .sequences_per_block = 1,
    .banks = 1,
    .distance_unit_m = 0.002,
    .sequence_period_ns = 46'080,
    .first_firing_after_timestamp_ns = -542'592,
    .max_rotation_hz = 20.0,
    .dual_return_timing_known = false,
    .elevation_deg = {-30.67, -9.33, -29.33, -8.00, -28.00, -6.66, -26.66, -5.33,
                      -25.33, -4.00, -24.00, -2.67, -22.67, -1.33, -21.33, 0.00,
                      -20.00, 1.33,  -18.67, 2.67,  -17.33, 4.00,  -16.00, 5.33,
                      -14.67, 6.67,  -13.33, 8.00,  -12.00, 9.33,  -10.67, 10.67},
    .azimuth_offset_deg = {},
    .vertical_offset_m = {},
    .firing_time_ns = {0,     1152,  2304,  3456,  4608,  5760,  6912,  8064,
                       9216,  10368, 11520, 12672, 13824, 14976, 16128, 17280,
                       18432, 19584, 20736, 21888, 23040, 24192, 25344, 26496,
                       27648, 28800, 29952, 31104, 32256, 33408, 34560, 35712},
};

// The model named `name` ("vlp16", "hdl32e"), or nullptr.
const LidarModel* find_lidar_model(std::string_view name) noexcept;

// A configurable spinning lidar for simulation: `beams` lasers spaced evenly in elevation
// from `lowest_deg` to `highest_deg`, packed as the Velodyne family of that size packs
// them (16: VLP-16 layout, 32: HDL-32E, 64 to 128: banks as the VLS-128), reporting that
// family's product byte. Timing follows the VLS-128 manual's scheme for every size:
// lasers fire eight at a time, a firing group every 2.665 µs, and each sequence ends
// with two 5.33 µs maintenance periods. The distance unit is 4 mm above 32 lasers (as
// the VLS-128), 2 mm below. Dual returns are not modelled. No real sensor has this
// evenly spaced table: it is a test instrument, not a calibration.
inline constexpr std::string_view kNbeamModelName = "nbeam";
bool is_valid_nbeam_count(std::size_t beams) noexcept;  // 16, 32, 64, 96 or 128
LidarModel make_nbeam_model(std::size_t beams, double lowest_deg, double highest_deg) noexcept;

// The product a factory byte names in the VLP-16 manual's table 9-2, or "" when it names
// none. Product ids are shared between models (VLP-16 and Puck LITE), so this is a label
// for reports, not a way to choose the decoding table.
std::string_view velodyne_product_name(std::uint8_t product_id) noexcept;

}  // namespace talus::drivers
