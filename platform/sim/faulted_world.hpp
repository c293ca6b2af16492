#pragma once
// The world as a fault script leaves it (platform/sim/fault_script.hpp): the simulator's
// world with areas whose ground a fault has changed — a dust burst, a patch of mud — laid
// over it, and walls a fault stood up. Inside an active area its surface replaces the
// world's, except where the world is solid (walls stay walls); a wall is solid from a
// metre below the ground at its centre to its top, within the world's extent (no wall
// stands over the drop beyond its edge), for the ray caster, the physics and the ground
// truth alike. Areas and walls are set up at start-up and switched on between physics
// steps, never during a ray cast.
#include <algorithm>
#include <vector>

#include "platform/sim/standing_wall.hpp"
#include "platform/sim/world.hpp"

namespace talus::platform::sim {

class FaultedWorld final : public World {
 public:
  // `areas`: how many areas the run's faults may switch on.
  // `walls`: how many walls they may stand up.
  FaultedWorld(const World& world, std::size_t areas, std::size_t walls)
      : world_(world), areas_(areas), walls_(walls) {
    wall_surface_.solid = true;
  }

  void activate(std::size_t area, double x_m, double y_m, double radius_m, const Surface& surface) noexcept {
    areas_[area] = {x_m, y_m, radius_m * radius_m, surface, true};
  }
  void deactivate(std::size_t area) noexcept { areas_[area].active = false; }
  // Wall `wall` stands centred at (x_m, y_m), `thickness_m` along yaw_rad and `width_m`
  // across it, `height_m` above the ground at its centre.
  void stand(std::size_t wall, double x_m, double y_m, double yaw_rad, double thickness_m, double width_m,
             double height_m) noexcept {
    const double ground_z = world_.ground_z(x_m, y_m);
    walls_[wall] = StandingWall(x_m, y_m, yaw_rad, thickness_m, width_m, ground_z - 1.0, ground_z + height_m);
  }

  const WorldInfo& info() const noexcept override { return world_.info(); }
  float ground_z(double x_m, double y_m) const noexcept override {
    float z = world_.ground_z(x_m, y_m);
    for (const StandingWall& w : walls_) {
      if (w.standing() && w.covers(x_m, y_m) && inside(x_m, y_m)) z = std::max(z, static_cast<float>(w.top_z()));
    }
    return z;
  }
  float ceiling_z(double x_m, double y_m) const noexcept override { return world_.ceiling_z(x_m, y_m); }
  const Surface& surface(double x_m, double y_m) const noexcept override {
    const Surface& ground = world_.surface(x_m, y_m);
    if (ground.solid) return ground;
    for (const StandingWall& w : walls_) {
      if (w.standing() && w.covers(x_m, y_m) && inside(x_m, y_m)) return wall_surface_;
    }
    for (auto a = areas_.rbegin(); a != areas_.rend(); ++a) {  // the latest fault on top
      const double dx = x_m - a->x_m, dy = y_m - a->y_m;
      if (a->active && dx * dx + dy * dy <= a->radius2_m2) return a->surface;
    }
    return ground;
  }
  RayHit cast(const double origin[3], const double direction[3], double max_range_m) const noexcept override {
    RayHit hit = world_.cast(origin, direction, max_range_m);
    for (const StandingWall& w : walls_) {
      if (!w.standing()) continue;
      const double t = w.entry(origin, direction);
      if (t > 0 && t <= (hit.hit ? hit.range_m : max_range_m) &&
          inside(origin[0] + t * direction[0], origin[1] + t * direction[1])) {
        hit = {true, t};
      }
    }
    return hit;
  }

 private:
  struct Area {
    double x_m = 0, y_m = 0, radius2_m2 = 0;
    Surface surface;
    bool active = false;
  };
  bool inside(double x_m, double y_m) const noexcept {
    const WorldInfo& i = world_.info();
    const double x = (x_m - i.origin_x_m) / i.resolution_m, y = (y_m - i.origin_y_m) / i.resolution_m;
    return x >= 0 && y >= 0 && x < i.cells_x && y < i.cells_y;
  }
  const World& world_;
  std::vector<Area> areas_;
  std::vector<StandingWall> walls_;
  Surface wall_surface_;
};

}  // namespace talus::platform::sim
