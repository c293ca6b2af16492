#pragma once
// What the local planner drives toward: a field of metres still to go over the odometry
// frame, which the primitives are scored on bringing down (local_planner.hpp). The
// mid-range cost to go is the nominal one (cost_to_go.hpp); each recovery behaviour has
// its own (recovery_field.hpp), so a recovery's motions are the same primitives, swept
// over the same latest costmap as every nominal one.
namespace talus::nav {

class ProgressField {
 public:
  // Metres still to go from (x_m, y_m); +infinity where no way leads.
  virtual double at(double x_m, double y_m) const noexcept = 0;
  // Whether backing up costs the planner's reverse_weight: not when backing out is the point.
  virtual bool penalises_reversing() const noexcept { return true; }

 protected:
  ProgressField() = default;
  ProgressField(const ProgressField&) = default;
  ProgressField& operator=(const ProgressField&) = default;
  ~ProgressField() = default;
};

}  // namespace talus::nav
