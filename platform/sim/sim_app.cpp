#include "platform/sim/sim_app.hpp"

#include <array>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "platform/config/navigation_config.hpp"
#include "platform/config/planning_config.hpp"
#include "platform/config/odometry_config.hpp"
#include "platform/config/recovery_config.hpp"
#include "platform/sim/costmap_render.hpp"
#include "platform/sim/fault_script.hpp"
#include "platform/sim/overrun_injector.hpp"
#include "platform/config/schedule_config.hpp"
#include "platform/task_wiring.hpp"
#include "platform/sim/world/hazard_export.hpp"
#include "platform/sim/world/hazard_map.hpp"
#include "platform/sim/world/map_render.hpp"
#include "platform/sim/world/scripted_route.hpp"
#include "platform/sim/world/world_loader.hpp"
#include "platform/sim/world/world_parser.hpp"
#include "rt/let_depth.hpp"

namespace talus::platform::sim {

namespace {
// Route points along the scripted drive: dense enough for a 1 m lookahead.
constexpr double kRouteStepS = 0.25;

// A rolling grid of the odometry frame drawn as a costmap centred on the window, +x up,
// beside the ground truth. `headings(cell)` gives a cell's verdict at every heading.
template <class Grid, class Headings>
void write_grid_png(const std::string& path, const std::string& title, const Grid& grid, Headings headings,
                    const HazardMap& hazards) {
  const std::size_t side = grid.sides()[0];
  nav::Costmap costmap;
  costmap.cells.resize(side * side * nav::kHeadings);
  for (std::size_t cy = 0; cy < side; ++cy) {
    for (std::size_t cx = 0; cx < side; ++cx) {
      const auto cell = headings(grid.get({grid.origin()[0] + static_cast<std::int64_t>(cx),
                                           grid.origin()[1] + static_cast<std::int64_t>(cy)}));
      const auto at = static_cast<std::ptrdiff_t>((cy * side + cx) * nav::kHeadings);
      std::copy(cell.begin(), cell.end(), costmap.cells.begin() + at);
    }
  }
  const double half = 0.5 * grid.resolution_m() * static_cast<double>(side);
  TruePose centre;
  centre.x_m = static_cast<double>(grid.origin()[0]) * grid.resolution_m() + half;
  centre.y_m = static_cast<double>(grid.origin()[1]) * grid.resolution_m() + half;
  write_costmap_png(path, title, costmap, side, grid.resolution_m(), &hazards, &centre);
}

std::string json_string(const char* text) {
  std::string out = "\"";
  for (const char* c = text; *c != '\0'; ++c) {
    if (*c == '"' || *c == '\\') out += '\\';
    out += *c;
  }
  return out + "\"";
}
}  // namespace

const std::vector<std::string>& SimApp::task_names() {
  static const std::vector<std::string> names = {"odometry_ingest", "lidar_ingest",      "short_range",
                                                 "mid_range_scans", "long_range",        "local_planner",
                                                 "mid_range",       "mid_range_planner", "drive",
                                                 "can_control",     rt::HealthTask::kName, HealthMonitorTask::kName};
  return names;
}

SimApp::SimApp(const RunHeader& header, rt::Journal& journal, LiveMode mode)
    : realtime_(mode == LiveMode::kRealtime) {
  const RunDocument& table = header.document("schedule");
  const RunDocument& config = header.document("config");
  const RunDocument& world = header.document("world");
  const RunDocument& robot = header.document("robot");
  const RunDocument& urdf = header.document("urdf");
  const RunDocument& navigation = header.document("navigation");
  const RunDocument& drive_document = header.document("drive");
  // As written; a log gives its documents back each ended by a line break.
  const std::string drive = drive_document.text.substr(0, drive_document.text.find_last_not_of('\n') + 1);
  if (drive != "planned" && drive != "scripted") {
    throw ConfigException({{drive_document.file, 0}, "drive", "'" + drive + "': scripted or planned"});
  }
  scripted_ = drive == "scripted";
  schedule_ = load_validated_schedule(table.text, table.file, task_names());
  require_chain(schedule_, table.file, "odometry_ingest", "lidar_ingest");
  require_chain(schedule_, table.file, "lidar_ingest", "short_range");
  require_chain(schedule_, table.file, "short_range", "mid_range_scans");
  require_one_thread(schedule_, table.file, "mid_range_scans", "mid_range");
  require_chain(schedule_, table.file, "lidar_ingest", "long_range");
  require_one_thread(schedule_, table.file, "short_range", "local_planner");
  require_one_thread(schedule_, table.file, "mid_range", "mid_range_planner");
  require_one_thread(schedule_, table.file, "mid_range_planner", "local_planner");
  // The health monitor judges each plan on its costmap, and clears the layers it reads
  // and the planners' memories of them.
  require_chain(schedule_, table.file, "local_planner", HealthMonitorTask::kName);
  for (const char* cleared : {"short_range", "mid_range_scans", "mid_range", "long_range", "mid_range_planner"}) {
    require_one_thread(schedule_, table.file, cleared, HealthMonitorTask::kName);
  }
  if (schedule_.tasks[*schedule_.find_task("drive")].group != schedule_.tasks[*schedule_.find_task("can_control")].group) {
    throw ConfigException({{table.file, 0}, "tasks.can_control",
                           "commands the drives as drive does: both must be in one rate group, which the simulator "
                           "runs ahead of once it has run"});
  }
  config_ = parse_sim_config(config.text, config.file);
  robot_ = parse_robot_config(robot.text, robot.file, urdf.text, urdf.file);
  const std::uint64_t seed = header.seed != 0 ? header.seed : config_.seed;
  std::vector<Fault> faults;  // live only: a replay takes what they did from the log
  if (mode == LiveMode::kReplay) {
    world_info_ = parse_world_spec(world.text, world.file, header.seed).info;
  } else {
    world_ = load_world_text(world.text, world.file, header.seed);
    world_info_ = world_->info();
    const RunDocument& document = header.document("faults");
    std::vector<std::string> tasks;
    for (const rt::Schedule::Task& t : schedule_.tasks) tasks.push_back(t.name);
    faults = parse_fault_script(document.text, document.file, robot_, tasks);
    platform_ = std::make_unique<SimPlatform>(*world_, robot_, config_, seed, faults);
  }
  const bool live = platform_ != nullptr;

  // Tasks, in the order their streams are declared (a log's stream table follows it).
  odometry_ = std::make_unique<OdometryIngestTask>(journal, parse_odometry_config(navigation.text, navigation.file, robot_),
                                                   live ? &platform_->odometry() : nullptr);
  const std::int64_t lidar_period_ns = schedule_.tasks[*schedule_.find_task("lidar_ingest")].period_ns;
  std::vector<rt::LiveSource*> lidar_sources;
  for (std::size_t unit = 0; live && unit < robot_.lidars.size(); ++unit) lidar_sources.push_back(&platform_->lidar(unit));
  lidar_ = std::make_unique<LidarIngestTask>(journal, robot_, lidar_period_ns, *odometry_, lidar_sources);
  short_range_ = std::make_unique<ShortRangeTask>(
      journal, parse_short_range_config(navigation.text, navigation.file, robot_), *lidar_, *odometry_);
  mid_range_ = std::make_unique<MidRangeTask>(journal, parse_mid_range_config(navigation.text, navigation.file, robot_),
                                              *short_range_);
  long_range_ = std::make_unique<LongRangeTask>(journal, parse_long_range_config(navigation.text, navigation.file),
                                                robot_, *lidar_, *odometry_);
  const PlanningConfig planning = parse_planning_config(navigation.text, navigation.file, robot_);
  primitives_ = std::make_unique<nav::MotionPrimitiveLibrary>(planning.primitives);
  std::vector<nav::Pose2D> waypoints;
  for (const Pose2& goal : world_info_.goals) waypoints.push_back({goal.x_m, goal.y_m, goal.yaw_rad});
  route_ = std::make_unique<nav::WaypointRoute>(std::move(waypoints), planning.waypoint_tolerance_m);
  mid_range_planner_ = std::make_unique<MidRangePlannerTask>(planning.mid_range, *short_range_, *mid_range_, *long_range_,
                                                           *route_);
  local_planner_ = std::make_unique<LocalPlannerTask>(journal, *primitives_, planning.local, *short_range_,
                                                      *mid_range_, *mid_range_planner_, *route_);
  if (scripted_) {
    std::vector<nav::RoutePoint> route;
    for (const PathPoint& p : scripted_route(world_info_, kRouteStepS)) route.push_back({p.x_m, p.y_m, p.speed_mps});
    drive_ = std::make_unique<DriveTask>(journal, std::move(route), odometry_->output(),
                                         live ? &platform_->drive() : nullptr);
  } else {
    drive_ = std::make_unique<TrackingTask>(journal, *primitives_, planning.tracking, local_planner_->output(),
                                            odometry_->output(), live ? &platform_->drive() : nullptr);
  }
  const std::int64_t can_period_ns = schedule_.tasks[*schedule_.find_task("can_control")].period_ns;
  can_control_ = std::make_unique<CanControlTask>(journal, robot_, can_period_ns, drive_->output(),
                                                  live ? platform_->can_received() : nullptr,
                                                  live ? platform_->can_transmit() : nullptr);
  if (robot_.can) odometry_->use_drive_feedback(can_control_->output());
  mid_range_planner_->watch_slip(odometry_->health(), odometry_->output());
  local_planner_->measure_twist(odometry_->output());
  health_ = std::make_unique<rt::HealthTask>(journal, schedule_, config_.health, nullptr);
  health_monitor_ = std::make_unique<HealthMonitorTask>(journal, parse_recovery_config(navigation.text, navigation.file, robot_),
                                                        *short_range_, *mid_range_, *long_range_, *mid_range_planner_,
                                                        *local_planner_,
                                                        health_->report(), odometry_->output(), odometry_->health(),
                                                        !scripted_);
  if (robot_.can) health_monitor_->use_drive_state(can_control_->output());

  // Channels: writer -> readers. odometry_ingest also hands its pose history to
  // lidar_ingest down the sensing group's chain.
  odometry_->output().let().reserve(
      rt::let_depth(schedule_, "odometry_ingest", {"drive", "mid_range_planner", "local_planner", HealthMonitorTask::kName}));
  odometry_->health().let().reserve(
      rt::let_depth(schedule_, "odometry_ingest", {"mid_range_planner", HealthMonitorTask::kName}));
  drive_->output().let().reserve(rt::let_depth(schedule_, "drive", {"can_control"}));
  can_control_->output().let().reserve(rt::let_depth(schedule_, "can_control", {"odometry_ingest", HealthMonitorTask::kName}));
  local_planner_->output().let().reserve(rt::let_depth(schedule_, "local_planner", {"drive"}));
  health_->report().let().reserve(rt::let_depth(schedule_, rt::HealthTask::kName, {HealthMonitorTask::kName}));

  std::map<std::string, rt::Task*> by_name = {{"odometry_ingest", odometry_.get()},
                                              {"lidar_ingest", lidar_.get()},
                                              {"short_range", short_range_.get()},
                                              {"local_planner", local_planner_.get()},
                                              {"mid_range_scans", &mid_range_->scans()},
                                              {"mid_range", mid_range_.get()},
                                              {"long_range", long_range_.get()},
                                              {"mid_range_planner", mid_range_planner_.get()},
                                              {"drive", drive_.get()},
                                              {"can_control", can_control_.get()},
                                              {rt::HealthTask::kName, health_.get()},
                                              {HealthMonitorTask::kName, health_monitor_.get()}};
  // A task the fault script makes overrun runs behind its injector.
  for (auto& [name, task] : by_name) {
    std::vector<Fault> overruns;
    for (const Fault& f : faults) {
      if (f.kind == FaultKind::kTaskOverrun && f.task == name) overruns.push_back(f);
    }
    if (overruns.empty()) continue;
    overruns_.push_back(std::make_unique<OverrunInjector>(*task, std::move(overruns)));
    task = overruns_.back().get();
  }
  executive_ = std::make_unique<rt::Executive>(schedule_, tasks_in_schedule_order(schedule_, by_name));
  health_->attach(*executive_);
  can_control_->attach(*executive_, *schedule_.find_task("can_control"));
}

SimApp::~SimApp() { stop_devices(); }

// Only the drive task commands the platform, so once its group has run at a tick the
// platform may advance to the next one while the sensing tasks run. Not when the mission
// is over: finished() already knows, since only the platform's progress at this tick and
// the drive task decide it, and the run then stops after this tick.
void SimApp::attach_virtual_devices(rt::Executive::VirtualRun& run) {
  if (!platform_ || realtime_) return;
  run.advance_devices = [this](std::int64_t time_ns) { platform_->catch_up_to(time_ns); };
  run.devices_commanded = [this](std::int64_t next_time_ns) {
    if (!finished()) platform_->advance_ahead_to(next_time_ns);
  };
  run.commanding_group = schedule_.tasks[*schedule_.find_task("drive")].group;
}

void SimApp::start_devices() {
  if (!platform_) return;
  if (realtime_) {
    platform_->start_thread();
  } else if (config_.run_ahead) {
    platform_->start_ahead_thread();
  }
}

void SimApp::stop_devices() {
  if (platform_) platform_->stop_thread();
}

// A mission runs until the world's time limit unless it ends sooner (finished()).
rt::Tick SimApp::configured_ticks() const {
  return static_cast<rt::Tick>(
      std::llround(world_info_.time_limit_s * 1e9 / static_cast<double>(schedule_.base_period_ns)));
}

// Over when every goal is reached, the robot is disabled, or the route is driven to its
// end and the robot has come to rest there.
bool SimApp::finished() const {
  if (!platform_) return false;
  const SimPlatform::Progress& now = platform_->progress();
  return now.disabled || now.goals_reached == world_info_.goals.size() ||
         (drive_->done() && std::abs(now.speed_mps) < 0.01);
}

std::string SimApp::summary_fields() const {
  std::string text = "\"world\": " + json_string(world_info_.name.c_str()) + ",\n  \"platform\": " +
                     json_string(robot_.name.c_str()) + ",\n  \"platform_kind\": " +
                     json_string(to_string(robot_.kind));
  if (!platform_) return text;
  const RobotSim& robot = platform_->robot();
  const double km = robot.distance_m() / 1000.0;
  const std::size_t failures = robot.failures().size();
  const std::uint32_t recoveries = health_monitor_->decision().recoveries;
  std::uint64_t lidar_scans = 0, lidar_malformed = 0, lidar_dim = 0;
  for (std::size_t unit = 0; unit < lidar_->lidars(); ++unit) {
    lidar_scans += lidar_->health(unit).scans;
    lidar_malformed += lidar_->health(unit).decoder.malformed();
    lidar_dim += lidar_->health(unit).dim_returns;
  }
  char buffer[1024];
  std::snprintf(buffer, sizeof buffer,
                ",\n  \"goal_reached\": %s,\n  \"goals_reached\": %zu,\n  \"goals\": %zu,\n  \"distance_m\": %.3f,"
                "\n  \"avg_speed_mps\": %.3f,\n  \"max_speed_mps\": %.3f,\n  \"max_tilt_deg\": %.2f,\n  \"recoveries\": %" PRIu32 ","
                "\n  \"recoveries_per_km\": %.3f,\n  \"critical_failures\": %zu,\n  \"critical_failures_per_km\": %.3f,"
                "\n  \"lidar_scans\": %" PRIu64 ",\n  \"lidar_malformed_packets\": %" PRIu64
                ",\n  \"odometry_malformed_datagrams\": %" PRIu64 ",\n  \"device_queue_drops\": %" PRIu64
                ",\n  \"lidar_dust_returns\": %" PRIu64 ",\n  \"lidar_dim_returns_dropped\": %" PRIu64,
                platform_->goals_reached() == world_info_.goals.size() ? "true" : "false", platform_->goals_reached(),
                world_info_.goals.size(), robot.distance_m(),
                platform_->moving_time_s() > 0 ? robot.distance_m() / platform_->moving_time_s() : 0.0,
                robot.max_speed_reached_mps(), robot.max_tilt_reached_rad() * 180.0 / std::numbers::pi, recoveries,
                km > 0 ? recoveries / km : 0.0, failures,
                km > 0 ? static_cast<double>(failures) / km : 0.0, lidar_scans, lidar_malformed, odometry_->malformed(), platform_->dropped_packets(),
                platform_->dust_returns(), lidar_dim);
  text += buffer;
  if (const auto* master = can_control_->master()) {
    const CanControlCounters& can = can_control_->counters();
    const drivers::CanBusCounters bus = platform_->can_counters();
    std::uint64_t malformed = 0;  // by the drives' links: wrong-length PDOs, heartbeats, EMCYs
    for (std::size_t i = 0; i < master->drive_count(); ++i) malformed += master->drive(i).malformed_frames();
    std::snprintf(buffer, sizeof buffer,
                  ",\n  \"can_drives\": %zu,\n  \"can_enabled_after_s\": %.3f,\n  \"can_events\": %" PRIu64
                  ",\n  \"can_events_lost\": %" PRIu64 ",\n  \"can_safety_stops\": %" PRIu64
                  ",\n  \"can_drive_faults\": %" PRIu64 ",\n  \"can_heartbeats_lost\": %" PRIu64
                  ",\n  \"can_drives_failed\": %" PRIu64 ",\n  \"can_deadline_misses\": %" PRIu64
                  ",\n  \"can_frames_sent\": %" PRIu64 ",\n  \"can_frames_received\": %" PRIu64
                  ",\n  \"can_frames_foreign\": %" PRIu64 ",\n  \"can_frames_malformed\": %" PRIu64
                  ",\n  \"can_frames_lost\": %" PRIu64
                  ",\n  \"can_master_heartbeats_missed\": %" PRIu64,
                  master->drive_count(), can.enabled_after_s, can.events, master->events_lost(), can.safety_stops,
                  can.faults, can.heartbeats_lost, can.failed, can.deadline_misses, bus.received, bus.sent,
                  master->counters().foreign_frames, malformed, platform_->can_frames_lost(),
                  platform_->drive_consumer_timeouts());
    text += buffer;
  }
  const PlanState& plans = local_planner_->state();
  std::snprintf(buffer, sizeof buffer,
                ",\n  \"drive\": \"%s\",\n  \"plans\": %" PRIu64 ",\n  \"plans_nothing_safe\": %" PRIu64
                ",\n  \"plans_no_route\": %" PRIu64 ",\n  \"primitives\": %zu",
                scripted_ ? "scripted" : "planned", plans.plans, plans.nothing_safe, plans.no_route,
                primitives_->primitives());
  text += buffer;
  // The odometry sources: how long each was followed and flagged, and for what.
  const auto& sources = odometry_->record();
  const auto per_source = [&](const char* key, const auto& value) {
    text += std::string(",\n  \"") + key + "\": {";
    for (std::size_t i = 0; i < nav::kOdometrySources; ++i) {
      text += std::string(i > 0 ? ", " : "") + "\"" + nav::to_string(static_cast<nav::OdometrySourceId>(i)) +
              "\": " + value(sources[i]);
    }
    text += "}";
  };
  const auto seconds = [](double s) {
    char number[32];
    std::snprintf(number, sizeof number, "%.2f", s);
    return std::string(number);
  };
  text += ",\n  \"faults_injected\": " + std::to_string(platform_->faults().count()) +
          ",\n  \"faults_not_applicable\": " + std::to_string(platform_->faults().not_applicable());
  text += ",\n  \"odometry_switches\": " + std::to_string(odometry_->switches()) +
          ",\n  \"slip_marks\": " + std::to_string(mid_range_planner_->slip_marks());
  per_source("odometry_followed_s", [&](const OdometryIngestTask::SourceRecord& r) { return seconds(r.followed_s); });
  per_source("odometry_flagged_s", [&](const OdometryIngestTask::SourceRecord& r) { return seconds(r.flagged_s); });
  per_source("odometry_flags_seen", [](const OdometryIngestTask::SourceRecord& r) {
    std::string names = "[";
    for (std::size_t bit = 0; bit < nav::odometry_flag::kCount; ++bit) {
      if ((r.flags_seen & (1u << bit)) == 0) continue;
      names += std::string(names.size() > 1 ? ", " : "") + "\"" + nav::odometry_flag::name(bit) + "\"";
    }
    return names + "]";
  });
  // The health monitor: what troubled it, what it tried, how that went, and a safe stop.
  const nav::HealthDecision& health = health_monitor_->decision();
  text += ",\n  \"troubles\": {";
  for (std::size_t t = 1; t <= nav::kTroubles; ++t) {
    text += std::string(t > 1 ? ", " : "") + "\"" + nav::to_string(static_cast<nav::Trouble>(t)) +
            "\": " + std::to_string(health.troubles[t - 1]);
  }
  text += "},\n  \"recoveries_started\": {";
  for (std::size_t b = 1; b <= nav::kRecoveries; ++b) {
    text += std::string(b > 1 ? ", " : "") + "\"" + nav::to_string(static_cast<nav::Recovery>(b)) +
            "\": " + std::to_string(health.started[b - 1]);
  }
  std::snprintf(buffer, sizeof buffer,
                "},\n  \"recoveries_succeeded\": %" PRIu32 ",\n  \"recoveries_failed\": %" PRIu32
                ",\n  \"blind_episodes\": %" PRIu32 ",\n  \"drives_down_episodes\": %" PRIu32
                ",\n  \"odometry_lost_episodes\": %" PRIu32
                ",\n  \"safe_stop\": %s,\n  \"safe_stop_reason\": %s,\n  \"safe_stop_time_s\": %.2f",
                health.succeeded, health.failed, health.blind, health.drives_down, health.odometry_lost,
                health.mode == nav::NavMode::kSafeStop ? "true" : "false",
                json_string(nav::to_string(health.stop)).c_str(),
                health.mode == nav::NavMode::kSafeStop ? static_cast<double>(health.since_ns) * 1e-9 : 0.0);
  text += buffer;
  text += ",\n  \"failures\": [";
  for (std::size_t i = 0; i < failures; ++i) {
    const Failure& f = robot.failures()[i];
    std::snprintf(buffer, sizeof buffer, "%s\n    {\"kind\": \"%s\", \"time_s\": %.2f, \"x_m\": %.2f, \"y_m\": %.2f, \"detail\": %s}",
                  i == 0 ? "" : ",", to_string(f.kind), f.time_s, f.x_m, f.y_m, json_string(f.detail.data()).c_str());
    text += buffer;
  }
  return text + (failures ? "\n  ]" : "]");
}

std::string SimApp::report() const {
  if (!platform_) return {};
  const RobotSim& robot = platform_->robot();
  const double km = robot.distance_m() / 1000.0;
  char line[512];
  std::snprintf(line, sizeof line,
                "%-8s %-10s distance %8.1f m  avg %5.2f m/s (max %5.2f)  recoveries/km %5.1f  critical failures/km "
                "%5.1f  goals %zu/%zu\n",
                robot_.name.c_str(), world_info_.name.c_str(), robot.distance_m(),
                platform_->moving_time_s() > 0 ? robot.distance_m() / platform_->moving_time_s() : 0.0,
                robot.max_speed_reached_mps(), km > 0 ? health_monitor_->decision().recoveries / km : 0.0,
                km > 0 ? static_cast<double>(robot.failures().size()) / km : 0.0,
                platform_->goals_reached(), world_info_.goals.size());
  std::string text = line;
  for (const Failure& f : robot.failures()) {
    std::snprintf(line, sizeof line, "  critical failure: %s at t=%.1f s, (%.2f, %.2f): %s\n", to_string(f.kind),
                  f.time_s, f.x_m, f.y_m, f.detail.data());
    text += line;
  }
  if (odometry_->switches() > 0) {
    std::snprintf(line, sizeof line, "  odometry: %" PRIu32 " switches; followed", odometry_->switches());
    text += line;
    for (std::size_t i = 0; i < nav::kOdometrySources; ++i) {
      std::snprintf(line, sizeof line, "%s %s %.1f s", i > 0 ? "," : "",
                    nav::to_string(static_cast<nav::OdometrySourceId>(i)), odometry_->record()[i].followed_s);
      text += line;
    }
    text += "\n";
  }
  const nav::HealthDecision& health = health_monitor_->decision();
  if (health.recoveries > 0) {
    std::snprintf(line, sizeof line, "  recoveries: %" PRIu32 " (%" PRIu32 " worked, %" PRIu32 " failed)\n",
                  health.recoveries, health.succeeded, health.failed);
    text += line;
  }
  if (health.mode == nav::NavMode::kSafeStop) {
    std::snprintf(line, sizeof line, "  safe stop at t=%.1f s: %s\n", static_cast<double>(health.since_ns) * 1e-9,
                  nav::to_string(health.stop));
    text += line;
  }
  return text;
}

void SimApp::write_artifacts(const std::string& out_dir) const {
  if (!platform_) return;
  std::vector<FailureMark> marks;
  for (const Failure& f : platform_->robot().failures()) marks.push_back({f.x_m, f.y_m, to_string(f.kind)});
  // Ground truth for this platform, drawn under the path and exported for evaluation: the
  // world as the run's faults left it (a wall one stood up is there).
  const PlatformEnvelope envelope{robot_.length_m, robot_.width_m, robot_.ground_clearance_m, robot_.max_step_m,
                                  robot_.max_tilt_rad};
  HazardOptions options;
  options.body_height_m = robot_.ground_clearance_m + robot_.height_m;
  const World& world = platform_->world();
  const HazardMap hazards = compute_hazard_map(world, envelope, options);
  write_hazard_pgm(out_dir + "/hazards.pgm", hazards);
  render_map_png(out_dir + "/map.png", world, &hazards, platform_->path(), marks);
  // The three layers as the run left them, beside the ground truth.
  const nav::ShortRangeLayer& layer = short_range_->layer();
  TruePose truth;
  if (layer.size() > 0 && platform_->true_pose_at(layer.fused().pose.stamp_ns, truth)) {
    write_costmap_png(out_dir + "/short_range.png", short_range_title(layer.fused()), layer.fused(),
                      layer.cells_per_side(), layer.config().settling.resolution_m, &hazards, &truth);
  }
  const nav::MidRangeLayer& mid = mid_range_->layer();
  if (mid.updates() > 0) {
    write_grid_png(out_dir + "/mid_range.png", "MID RANGE  " + std::to_string(mid.updates()) + " UPDATES", mid.grid(),
                   [](const nav::MidRangeLayer::Headings& cell) { return cell; }, hazards);
  }
  const nav::LongRangeLayer& far = long_range_->layer();
  if (far.scans() > 0) {
    write_grid_png(out_dir + "/long_range.png", "LONG RANGE WALLS  " + std::to_string(far.scans()) + " SCANS",
                   far.walls(), [](const nav::CellCost& cell) {
                     std::array<nav::CellCost, nav::kHeadings> all;  // a wall stands at every heading
                     all.fill(cell);
                     return all;
                   },
                   hazards);
  }
}

}  // namespace talus::platform::sim
