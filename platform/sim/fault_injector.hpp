#pragma once
// Applies a fault script (platform/sim/fault_script.hpp) to the simulated platform as
// simulated time passes: switches the faulted world's areas, says which lidars are silent,
// how far each external estimator is off and whether it is silent, whether the drives'
// bus is held bus-off and how many of its frames are lost; the drives' own faults go to a
// drivers::cia402::DriveFaultScript.
// Sized at construction: a step allocates nothing.
#include <array>
#include <vector>

#include "drivers/drive_fault_script.hpp"
#include "platform/sim/fault_script.hpp"
#include "platform/sim/faulted_world.hpp"
#include "platform/sim/odometry_sim.hpp"
#include "platform/sim/robot_sim.hpp"

namespace talus::platform::sim {

class FaultInjector {
 public:
  // `can_drives`: whether the robot has any (the drive faults act on nothing otherwise).
  FaultInjector(std::vector<Fault> faults, std::size_t lidars, bool can_drives);
  // The areas of the world the script's dust and mud need.
  static std::size_t areas(const std::vector<Fault>& faults) noexcept;
  // The walls its obstacles stand up.
  static std::size_t walls(const std::vector<Fault>& faults) noexcept;

  // Whether the step to `time_ns` switches an area of the world (the lidars' casts pending
  // must be made first, in the world as it was).
  bool changes_world(std::int64_t time_ns) const noexcept;
  // The faults as they stand at `time_ns`, the robot at `robot` (dt_s since the last step).
  void step(std::int64_t time_ns, double dt_s, const TruePose& robot, FaultedWorld& world) noexcept;

  bool lidar_silent(std::size_t unit) const noexcept { return lidar_silent_[unit]; }
  const EstimatorFault& estimator(FaultedEstimator source) const noexcept {
    return estimators_[static_cast<std::size_t>(source)];
  }
  bool bus_off() const noexcept { return bus_off_; }
  // The probability a frame on the drives' bus is lost (platform/sim/lossy_can_bus.hpp).
  double can_loss() const noexcept { return can_loss_; }
  // The drives' faults in the emulators' terms; empty without any.
  std::vector<drivers::cia402::DriveFault> drive_faults() const;
  std::size_t count() const noexcept { return faults_.size(); }
  // The faults of the script with nothing to act on: drive faults on a robot without CAN drives.
  std::size_t not_applicable() const noexcept { return not_applicable_; }

 private:
  std::vector<Fault> faults_;
  std::vector<bool> started_, ended_;
  std::vector<std::size_t> slot_;  // per fault: its area (dust, mud) or wall (obstacle) of the world
  std::vector<double> left_x_, left_y_;  // per fault: the robot's left when it began (jump, drift)
  std::vector<bool> lidar_silent_;
  std::array<EstimatorFault, 2> estimators_{};
  bool bus_off_ = false;
  double can_loss_ = 0;
  std::size_t not_applicable_ = 0;
};

}  // namespace talus::platform::sim
