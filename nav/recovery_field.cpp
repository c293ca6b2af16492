#include "nav/recovery_field.hpp"

#include <cmath>

namespace talus::nav {

RecoveryField::RecoveryField(const RecoveryGoal& goal) noexcept
    : goal_(goal), cos_(std::cos(goal.bearing_rad)), sin_(std::sin(goal.bearing_rad)) {}

double RecoveryField::at(double x_m, double y_m) const noexcept {
  const double dx = x_m - goal_.x_m, dy = y_m - goal_.y_m;
  switch (goal_.kind) {
    case FieldKind::kToward: return std::hypot(dx, dy);
    case FieldKind::kAlong: return -(cos_ * dx + sin_ * dy);
    case FieldKind::kAlongWall: {
      // The wall runs along the bearing through its point; its normal points away from it,
      // to the side the robot is on.
      const double along = cos_ * dx + sin_ * dy, across = -sin_ * dx + cos_ * dy;
      return -along + std::abs(std::abs(across) - goal_.wall_distance_m);
    }
  }
  return 0;
}

}  // namespace talus::nav
