#pragma once
// A scan point as ground segmentation left it: where it is, what it is, and how high above
// the ground beneath it — what the short-range layer hands the mid-range one.
#include "nav/ground_segmentation.hpp"

namespace talus::nav {

struct LabelledPoint {
  float x_m, y_m, z_m;
  float height_m;  // above the ground line beneath it (NaN when there is none)
  GroundLabel label;
};

}  // namespace talus::nav
