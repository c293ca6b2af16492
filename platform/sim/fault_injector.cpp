#include "platform/sim/fault_injector.hpp"

#include <algorithm>
#include <cmath>

namespace talus::platform::sim {

namespace {
bool has_area(FaultKind kind) noexcept { return kind == FaultKind::kDust || kind == FaultKind::kMud; }
// Whether it changes what the lidars see or the robot stands on.
bool changes_geometry(FaultKind kind) noexcept { return has_area(kind) || kind == FaultKind::kObstacle; }
double seconds(std::int64_t ns) noexcept { return static_cast<double>(ns) * 1e-9; }
}  // namespace

FaultInjector::FaultInjector(std::vector<Fault> faults, std::size_t lidars, bool can_drives)
    : faults_(std::move(faults)),
      started_(faults_.size()),
      ended_(faults_.size()),
      slot_(faults_.size()),
      left_x_(faults_.size()),
      left_y_(faults_.size()),
      lidar_silent_(lidars) {
  std::size_t next_area = 0, next_wall = 0;
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    if (has_area(faults_[i].kind)) slot_[i] = next_area++;
    if (faults_[i].kind == FaultKind::kObstacle) slot_[i] = next_wall++;
    const FaultKind k = faults_[i].kind;
    const bool on_drives = k == FaultKind::kHeartbeatLost || k == FaultKind::kDriveFault || k == FaultKind::kBusOff ||
                           k == FaultKind::kCanDrop;
    not_applicable_ += (on_drives && !can_drives) || (k == FaultKind::kLidarSilent && faults_[i].lidar >= lidars);
  }
}

std::size_t FaultInjector::areas(const std::vector<Fault>& faults) noexcept {
  return static_cast<std::size_t>(std::count_if(faults.begin(), faults.end(), [](const Fault& f) { return has_area(f.kind); }));
}

std::size_t FaultInjector::walls(const std::vector<Fault>& faults) noexcept {
  return static_cast<std::size_t>(
      std::count_if(faults.begin(), faults.end(), [](const Fault& f) { return f.kind == FaultKind::kObstacle; }));
}

bool FaultInjector::changes_world(std::int64_t time_ns) const noexcept {
  const double t = seconds(time_ns);
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    if (changes_geometry(faults_[i].kind) && faults_[i].active_at(t) != (started_[i] && !ended_[i])) return true;
  }
  return false;
}

void FaultInjector::step(std::int64_t time_ns, double dt_s, const TruePose& robot, FaultedWorld& world) noexcept {
  const double t = seconds(time_ns);
  std::fill(lidar_silent_.begin(), lidar_silent_.end(), false);
  for (EstimatorFault& e : estimators_) e.silent = false;
  bus_off_ = false;
  can_loss_ = 0;
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    const Fault& f = faults_[i];
    const bool active = f.active_at(t);
    const bool begins = active && !started_[i];
    if (begins) {
      started_[i] = true;
      left_x_[i] = -std::sin(robot.yaw_rad);
      left_y_[i] = std::cos(robot.yaw_rad);
    }
    if (started_[i] && !active && !ended_[i]) {
      ended_[i] = true;
      if (has_area(f.kind)) world.deactivate(slot_[i]);
    }
    if (!active) continue;
    EstimatorFault& estimator = estimators_[static_cast<std::size_t>(f.source)];
    switch (f.kind) {
      case FaultKind::kLidarSilent:
        if (f.lidar < lidar_silent_.size()) lidar_silent_[f.lidar] = true;
        break;
      case FaultKind::kLidarsSilent: std::fill(lidar_silent_.begin(), lidar_silent_.end(), true); break;
      case FaultKind::kDust:
      case FaultKind::kMud:
        if (begins) {
          Surface surface;
          surface.dust_density = f.density;
          surface.slip = f.slip;
          surface.sink_mps = f.sink_mps;
          world.activate(slot_[i], robot.x_m, robot.y_m, f.radius_m, surface);
        }
        break;
      case FaultKind::kOdometryJump:
        if (begins) {
          estimator.x_m += f.m * left_x_[i];
          estimator.y_m += f.m * left_y_[i];
        }
        break;
      case FaultKind::kOdometryDrift:
        estimator.x_m += f.mps * dt_s * left_x_[i];
        estimator.y_m += f.mps * dt_s * left_y_[i];
        break;
      case FaultKind::kOdometryStop: estimator.silent = true; break;
      case FaultKind::kBusOff: bus_off_ = true; break;
      case FaultKind::kCanDrop: can_loss_ = std::max(can_loss_, f.fraction); break;
      case FaultKind::kHeartbeatLost:
      case FaultKind::kDriveFault: break;  // the emulators': drive_faults()
      case FaultKind::kTaskOverrun: break;  // the executive's: OverrunInjector
      case FaultKind::kObstacle:
        if (begins) {
          const double c = std::cos(robot.yaw_rad), s = std::sin(robot.yaw_rad);
          world.stand(slot_[i], robot.x_m + f.ahead_m * c, robot.y_m + f.ahead_m * s, robot.yaw_rad, f.thickness_m,
                      f.width_m, f.height_m);
        }
        break;
    }
  }
}

std::vector<drivers::cia402::DriveFault> FaultInjector::drive_faults() const {
  using drivers::cia402::DriveFaultAction;
  std::vector<drivers::cia402::DriveFault> out;
  const auto at_ns = [](double s) { return static_cast<std::int64_t>(std::llround(s * 1e9)); };
  for (const Fault& f : faults_) {
    if (f.kind == FaultKind::kHeartbeatLost) {
      out.push_back({at_ns(f.at_s), f.node, DriveFaultAction::kHeartbeatSilent, 0});
      out.push_back({at_ns(f.at_s + f.for_s), f.node, DriveFaultAction::kHeartbeatBack, 0});
    } else if (f.kind == FaultKind::kDriveFault) {
      out.push_back({at_ns(f.at_s), f.node, DriveFaultAction::kFault, f.code});
    }
  }
  std::stable_sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.at_ns < b.at_ns; });
  return out;
}

}  // namespace talus::platform::sim
