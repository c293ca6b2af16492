#pragma once
// The world as a fault script leaves it (platform/sim/fault_script.hpp): the simulator's
// world with areas whose ground a fault has changed — a dust burst, a patch of mud — laid
// over it. Inside an active area its surface replaces the world's, except where the world
// is solid (walls stay walls); the geometry is the world's. Areas are set up at start-up
// and switched on and off between physics steps, never during a ray cast.
#include <vector>

#include "platform/sim/world.hpp"

namespace talus::platform::sim {

class FaultedWorld final : public World {
 public:
  // `areas`: how many areas the run's faults may switch on.
  FaultedWorld(const World& world, std::size_t areas) : world_(world), areas_(areas) {}

  void activate(std::size_t area, double x_m, double y_m, double radius_m, const Surface& surface) noexcept {
    areas_[area] = {x_m, y_m, radius_m * radius_m, surface, true};
  }
  void deactivate(std::size_t area) noexcept { areas_[area].active = false; }

  const WorldInfo& info() const noexcept override { return world_.info(); }
  float ground_z(double x_m, double y_m) const noexcept override { return world_.ground_z(x_m, y_m); }
  float ceiling_z(double x_m, double y_m) const noexcept override { return world_.ceiling_z(x_m, y_m); }
  const Surface& surface(double x_m, double y_m) const noexcept override {
    const Surface& ground = world_.surface(x_m, y_m);
    if (ground.solid) return ground;
    for (auto a = areas_.rbegin(); a != areas_.rend(); ++a) {  // the latest fault on top
      const double dx = x_m - a->x_m, dy = y_m - a->y_m;
      if (a->active && dx * dx + dy * dy <= a->radius2_m2) return a->surface;
    }
    return ground;
  }
  RayHit cast(const double origin[3], const double direction[3], double max_range_m) const noexcept override {
    return world_.cast(origin, direction, max_range_m);
  }

 private:
  struct Area {
    double x_m = 0, y_m = 0, radius2_m2 = 0;
    Surface surface;
    bool active = false;
  };
  const World& world_;
  std::vector<Area> areas_;
};

}  // namespace talus::platform::sim
