#pragma once
// The navigation executable against the simulated platform: the wiring — which tasks
// exist, which channel connects what, which simulated device feeds which port — in one
// place. Under replay the same tasks are built without the simulator: every input then
// comes from the log.
#include <memory>
#include <string>

#include "platform/application.hpp"
#include "platform/control/can_control_task.hpp"
#include "platform/robot/robot_config.hpp"
#include "platform/sim/long_range_task.hpp"
#include "platform/sim/mid_range_task.hpp"
#include "platform/sim/navigation_tasks.hpp"
#include "platform/sim/planning_tasks.hpp"
#include "platform/sim/short_range_task.hpp"
#include "platform/sim/sim_config.hpp"
#include "platform/sim/sim_platform.hpp"
#include "platform/sim/world.hpp"
#include "platform/sim/health_monitor_task.hpp"
#include "rt/health_task.hpp"

namespace talus::platform::sim {

class SimApp final : public Application {
 public:
  static const std::vector<std::string>& task_names();

  // `header` carries the documents "schedule", "config" (sim.yaml), "world", "robot", "urdf", "navigation" and the
  // field seed (in the world document's effective seed).
  SimApp(const RunHeader& header, rt::Journal& journal, LiveMode mode);
  ~SimApp() override;

  rt::Executive& executive() override { return *executive_; }
  void attach_virtual_devices(rt::Executive::VirtualRun& run) override;
  void start_devices() override;
  void stop_devices() override;
  rt::Tick configured_ticks() const override;
  bool finished() const override;
  std::string summary_fields() const override;
  std::string report() const override;
  void write_artifacts(const std::string& out_dir) const override;

  // For evaluation tools, between ticks. The platform is null under replay.
  const SimPlatform* platform() const noexcept { return platform_.get(); }
  const ShortRangeTask& short_range() const noexcept { return *short_range_; }

 private:
  rt::Schedule schedule_;
  SimConfig config_;
  RobotConfig robot_;
  WorldInfo world_info_;
  std::unique_ptr<World> world_;           // null under replay
  std::unique_ptr<SimPlatform> platform_;  // null under replay
  std::unique_ptr<OdometryIngestTask> odometry_;
  std::unique_ptr<LidarIngestTask> lidar_;
  std::unique_ptr<ShortRangeTask> short_range_;
  std::unique_ptr<MidRangeTask> mid_range_;
  std::unique_ptr<LongRangeTask> long_range_;
  std::unique_ptr<nav::MotionPrimitiveLibrary> primitives_;
  std::unique_ptr<nav::WaypointRoute> route_;
  std::unique_ptr<MidRangePlannerTask> mid_range_planner_;
  std::unique_ptr<LocalPlannerTask> local_planner_;
  std::unique_ptr<DriveCommandTask> drive_;  // tracking the plan, or the scripted drive
  bool scripted_ = false;
  std::unique_ptr<CanControlTask> can_control_;
  std::unique_ptr<rt::HealthTask> health_;
  std::unique_ptr<HealthMonitorTask> health_monitor_;
  std::vector<std::unique_ptr<rt::Task>> overruns_;  // a fault script's task_overrun injectors
  std::unique_ptr<rt::Executive> executive_;
  bool realtime_ = false;
};

}  // namespace talus::platform::sim
