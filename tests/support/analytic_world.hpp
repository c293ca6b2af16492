#pragma once
// A World from a height function, for tests: terrain known in closed form, an optional
// mud region (x beyond a threshold), and exact ray casting against a flat ground (z = 0
// where the height function is zero; otherwise marching in 1 cm steps).
#include <cmath>
#include <functional>
#include <limits>

#include "platform/sim/world.hpp"

namespace talus::testing {

class AnalyticWorld final : public platform::sim::World {
 public:
  AnalyticWorld(std::function<float(double, double)> ground, platform::sim::Surface mud = {},
                double mud_from_x_m = 1e9)
      : ground_(std::move(ground)), mud_(mud), mud_from_x_m_(mud_from_x_m) {
    info_.resolution_m = 0.05;
    info_.origin_x_m = info_.origin_y_m = -500;  // a kilometre square about the origin
    info_.cells_x = info_.cells_y = 20'000;
  }
  const platform::sim::WorldInfo& info() const noexcept override { return info_; }
  float ground_z(double x, double y) const noexcept override { return ground_(x, y); }
  float ceiling_z(double, double) const noexcept override { return std::numeric_limits<float>::infinity(); }
  const platform::sim::Surface& surface(double x, double) const noexcept override {
    return x >= mud_from_x_m_ ? mud_ : grip_;
  }
  platform::sim::RayHit cast(const double o[3], const double d[3], double max_range_m) const noexcept override {
    for (double t = 0.01; t <= max_range_m; t += 0.01) {
      if (o[2] + t * d[2] <= ground_(o[0] + t * d[0], o[1] + t * d[1])) return {true, t};
    }
    return {};
  }

 private:
  platform::sim::WorldInfo info_;
  std::function<float(double, double)> ground_;
  platform::sim::Surface mud_, grip_;
  double mud_from_x_m_;
};

}  // namespace talus::testing
