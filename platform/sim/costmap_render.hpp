#pragma once
// A picture of a costmap, the robot at its centre heading up the page (for the grids of
// the odometry frame, +x up the page), each
// cell coloured by its worst heading's verdict and reason: purple negative (a hole or a
// drop), red step (something inside the body), orange slope, yellow roughness, green to
// white traversable by cost, grey unknown (pale purple when it may be a hole). Beside it,
// when given, the ground truth the same way round.
#include <string>

#include "nav/short_range_layer.hpp"
#include "platform/sim/robot_sim.hpp"
#include "platform/sim/world/hazard_map.hpp"
#include "platform/sim/world/rgb_image.hpp"

namespace talus::platform::sim {

// `truth` and `pose` (the robot's true pose at the scan) together, or neither. Throws
// std::runtime_error naming the path when it cannot be written.
// `title` goes above the costmap, in capitals (the picture's font has no lower case).
void write_costmap_png(const std::string& path, const std::string& title, const nav::Costmap& costmap,
                       std::size_t cells_per_side,
                       double resolution_m, const HazardMap* truth = nullptr, const TruePose* pose = nullptr);

// A ground-truth hazard's colour in these pictures (white for traversable).
Rgb truth_colour(Hazard h) noexcept;

// "SHORT RANGE  SCAN n": the title of a short-range costmap's picture.
std::string short_range_title(const nav::Costmap& costmap);

}  // namespace talus::platform::sim
