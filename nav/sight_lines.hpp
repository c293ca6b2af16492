#pragma once
// Where the lidars looked (DESIGN.md §3): for each cell of the short range, whether level
// ground there lay in a lidar's view at the latest scan, or below every lidar's lowest
// beam because the body is tilted.
//
// Ground the short range has not seen is judged by why. In view, with nothing nearer
// standing above the line to it, and no return: a drop, a hole. Below the beams it was not
// looked at: climbing a ramp, the lidar tilts up with the body, and the landing beyond the
// crest stays below its lowest beam until the body tips over the top (the mine's 12°
// crest: Spot's lowest beam, 15° down on the body, is 3° down on the level there and meets
// the landing 11 m on). That is no evidence of a drop, and a planner that takes it for one
// never crosses a crest.
//
// Level ground at a cell continues the last ground seen nearer along its sector, at that
// height (none: the ground under the robot). A cell is
//   - in view of a lidar when the line from it to level ground at the cell lies within its
//     beams at the attitude now, no less steep than grazing_rad, and no return nearer
//     along the line (the scan's horizon, per sector of azimuth and bin of range about the
//     lidar) stands above it;
//   - below the beams when, for no lidar in view, the line to it lies below a lidar's lowest
//     beam now but within its beams with the body level, and nothing nearer stands above it.
//     Closer, it is the blind radius every robot has, which says nothing new;
//   - neither: behind something nearer, in the blind radius, beyond the beams' reach, at or
//     above the lidar's height.
// Sized at construction: look() allocates nothing.
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <span>
#include <vector>

#include "nav/labelled_point.hpp"

namespace talus::nav {

// A lidar as the base carries it.
struct MountedLidar {
  double x_m = 0, y_m = 0, z_m = 0.5;  // in the base frame, z above the ground below the base
  double roll_rad = 0, pitch_rad = 0, yaw_rad = 0;
  double lowest_rad = -15 * std::numbers::pi / 180;  // its beams' elevations over its own horizontal
  double highest_rad = 15 * std::numbers::pi / 180;   // (a VLP-16's)
};

struct SightConfig {
  std::vector<MountedLidar> lidars;
  std::size_t cells_per_side = 200;  // the short range's grid, centred on the base
  double resolution_m = 0.1;
  std::size_t sectors = 720;         // of azimuth about each lidar (at most 65,536)
  double bin_m = 0.1;                // of range: what the horizon resolves
  // A line this close to the beams' edge is neither in view nor below them, and one this
  // close above a return is not behind it.
  double tolerance_rad = 0.01;
  // In view needs a line at least this steep: at grazing angles the last ground seen is a
  // ring short of a crest's top, and the ground past it hidden by the part between.
  double grazing_rad = 5 * std::numbers::pi / 180;
};

enum class Sight : std::uint8_t { kNeither = 0, kInView = 1, kBelowBeams = 2 };

class SightLines {
 public:
  explicit SightLines(const SightConfig& config);

  // The latest scan, in the gravity-aligned robot frame, taken with the base at this
  // roll and pitch.
  void look(std::span<const LabelledPoint> points, double roll_rad, double pitch_rad) noexcept;
  // After look(): the cell's sight (row by row from -x, -y, as the costmaps).
  Sight at(std::size_t cell) const noexcept;
  bool any_lidar() const noexcept { return !lidars_.empty(); }

 private:
  struct Lidar {
    MountedLidar mount;
    std::vector<float> lowest_level, highest_level;  // per sector: the beams' tan(elevation), body level
    std::vector<float> lowest, highest;              // ... at the attitude now
    std::vector<float> horizon;   // [sector * bins + bin]: the highest tan(elevation) of a return nearer than the bin
    std::vector<float> ground_z;  // [sector * bins + bin]: the height of the farthest ground nearer than the bin
    std::vector<std::uint16_t> cell_sector;          // per cell, about the mount
    std::vector<float> cell_range_m;
    double x_m = 0, y_m = 0, z_m = 0;  // the lidar now, in the robot frame
  };
  std::size_t sector_of(double dx, double dy) const noexcept;
  void beam_edges(const MountedLidar& mount, double roll_rad, double pitch_rad, std::vector<float>& lowest,
                  std::vector<float>& highest) const noexcept;

  SightConfig config_;
  std::size_t bins_ = 0;
  std::vector<Lidar> lidars_;
};

}  // namespace talus::nav
