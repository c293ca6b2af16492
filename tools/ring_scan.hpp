#pragma once
// A synthetic ring scan for the nav/ benchmarks: `beams` lasers (elevations -25..+15°) by
// 1800 azimuths over gently rolling ground 0.7 m below the sensor, with 0.6 m boxes
// standing on it every 6 m by 7 m. Only the downward beams' hits.
#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

namespace talus::tools {

struct RingPoint {
  float x_m, y_m, z_m;
};

inline std::vector<RingPoint> ring_scan(int beams) {
  std::vector<RingPoint> points;
  const auto terrain = [](double x, double y) {
    const bool box = std::fmod(std::abs(x) + 100, 6.0) < 0.6 && std::fmod(std::abs(y) + 100, 7.0) < 0.6;
    return 0.05 * std::sin(0.3 * x) * std::cos(0.2 * y) + (box ? 0.5 : 0.0);
  };
  for (int b = 0; b < beams; ++b) {
    const double e = (-25.0 + 40.0 * b / (beams - 1)) * std::numbers::pi / 180.0;
    if (e >= -0.5 * std::numbers::pi / 180.0) continue;  // upward rays meet nothing here
    for (int a = 0; a < 1800; ++a) {
      const double az = 2 * std::numbers::pi * a / 1800;
      const double dx = std::cos(e) * std::cos(az), dy = std::cos(e) * std::sin(az), dz = std::sin(e);
      for (double t = 0.3; t < 40.0; t += 0.05) {
        if (t * dz <= terrain(t * dx, t * dy) - 0.7) {
          points.push_back({static_cast<float>(t * dx), static_cast<float>(t * dy), static_cast<float>(t * dz)});
          break;
        }
      }
    }
  }
  return points;
}

// The VLP-16-sized and the 128-beam-sized scans, built once.
inline const std::vector<RingPoint>& ring(std::int64_t beams) {
  static const std::vector<RingPoint> vlp16 = ring_scan(16), beams128 = ring_scan(128);
  return beams == 16 ? vlp16 : beams128;
}

}  // namespace talus::tools
