#pragma once
// One revolution of one lidar, as the ingest task hands it to the algorithms: points in the
// robot's base frame at the moment the scan ended, each with its own time.
#include <cstdint>
#include <span>

#include "drivers/velodyne_decoder.hpp"

namespace talus::drivers {

struct ScanPoint {
  float x_m, y_m, z_m;   // base frame, robot pose at the scan's end (de-skewed when a
                         // motion source is given, otherwise as measured)
  float time_s;          // firing time after the scan's first firing
  float distance_m;      // as measured, sensor frame
  float azimuth_rad;     // firing azimuth, sensor frame
  std::uint32_t column;  // firing sequence within the scan: with `laser`, a range-image index
  std::uint8_t intensity;
  std::uint8_t laser;    // index into the model's laser table
  ReturnKind kind;
};

struct Scan {
  std::uint64_t sequence = 0;       // scans of this assembler, from 0
  std::int64_t start_time_ns = 0;   // sensor clock with hour wraps unwound: first firing
  std::int64_t end_time_ns = 0;     // last firing: the instant `points` are expressed at
  std::uint32_t columns = 0;
  bool complete = false;            // started and ended at the cut angle (packets may still
                                    // be missing inside: azimuth_gaps)
  bool deskewed = false;
  std::uint32_t deskew_pose_misses = 0;  // columns de-skewed with a neighbour's pose
  std::uint32_t azimuth_gaps = 0;        // packets missing inside this scan
  std::uint32_t points_dropped = 0;      // echoes beyond the scan's capacity
  std::uint32_t dim_returns = 0;         // echoes under the lidar's minimum intensity, dropped
  std::span<const ScanPoint> points;
};

}  // namespace talus::drivers
