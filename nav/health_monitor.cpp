#include "nav/health_monitor.hpp"

#include <cmath>
#include <numbers>

#include "nav/clearance_scan.hpp"

namespace talus::nav {

namespace {

constexpr double kNsPerS = 1e9;

double seconds(std::int64_t ns) { return static_cast<double>(ns) / kNsPerS; }

// How many bearings the max-clearance recovery looks along: 5° apart.
constexpr std::size_t kClearanceBearings = 72;

}  // namespace

const char* to_string(NavMode mode) noexcept {
  switch (mode) {
    case NavMode::kNominal: return "nominal";
    case NavMode::kRecovering: return "recovering";
    case NavMode::kSafeStop: return "safe stop";
  }
  return "?";
}

const char* to_string(StopReason reason) noexcept {
  switch (reason) {
    case StopReason::kNone: return "none";
    case StopReason::kLadderSpent: return "every recovery tried";
    case StopReason::kTaskHealth: return "task health";
    case StopReason::kBlind: return "blind";
    case StopReason::kDrivesDown: return "drives down";
    case StopReason::kNoOdometry: return "no odometry";
  }
  return "?";
}

HealthMonitor::HealthMonitor(const HealthMonitorConfig& config)
    : config_(config), ladder_(config.ladders), trail_(config.trail_poses, config.trail_spacing_m) {}

const HealthDecision& HealthMonitor::step(const HealthInput& in) noexcept {
  if (last_time_ns_ > 0) {
    commanded_m_ += std::hypot(in.commanded.speed_mps, in.commanded.lateral_mps) * seconds(in.time_ns - last_time_ns_);
    const double step_m = std::hypot(in.pose.x_m - last_pose_.x_m, in.pose.y_m - last_pose_.y_m);
    travelled_m_ += step_m;
    driven_m_ += step_m;
  }
  last_time_ns_ = in.time_ns;
  last_pose_ = in.pose;
  if (decision_.mode == NavMode::kSafeStop) return decision_;
  if (in.tasks_at_safe_stop) {
    stop(StopReason::kTaskHealth, in.time_ns);
    return decision_;
  }
  if (in.route_done) return decision_;
  if (blind_since_ns_ >= 0 || drives_down_since_ns_ >= 0 || odometry_lost_since_ns_ >= 0) {
    // An input is missing: its own watch answers that, not a recovery behaviour.
    restart_watch();
    return decision_;
  }

  if (decision_.mode == NavMode::kNominal) {
    trail_.record(in.pose);
    if (std::hypot(in.pose.x_m - trouble_at_.x_m, in.pose.y_m - trouble_at_.y_m) >= config_.reset_after_m) ladder_.reset();
    const Trouble now = trouble(in);
    if (now != Trouble::kNone) {
      ++decision_.troubles[static_cast<std::size_t>(now) - 1];
      trouble_at_ = in.pose;
      start(now, in);
    }
    return decision_;
  }
  const int verdict = judge(in);
  if (verdict != 0) end(verdict > 0, in);
  return decision_;
}

void HealthMonitor::stop(StopReason reason, std::int64_t time_ns) noexcept {
  decision_.mode = NavMode::kSafeStop;
  decision_.stop = reason;
  decision_.behaviour = Recovery::kNone;
  decision_.hold = true;
  decision_.since_ns = time_ns;
}

const HealthDecision& HealthMonitor::watch(const InputHealth& in) noexcept {
  if (decision_.mode == NavMode::kSafeStop) return decision_;
  // An episode begins once the input has been missing for longer than it may be.
  const auto missing_for = [&](std::int64_t& since, bool missing, std::int64_t from_ns, double limit_s,
                               std::uint32_t& episodes) {
    if (!missing) {
      since = -1;
      return false;
    }
    if (since < 0) {
      since = from_ns;
      ++episodes;
    }
    return seconds(in.time_ns - since) >= limit_s;
  };
  // Blind: a costmap comes every scan (0.1 s); older than twice that, none came.
  constexpr std::int64_t kScanGapNs = 200'000'000;
  const bool blind = in.costmap_stamp_ns >= 0 && in.time_ns - in.costmap_stamp_ns > kScanGapNs;
  if (missing_for(blind_since_ns_, blind, in.costmap_stamp_ns, config_.blind_s, decision_.blind)) {
    stop(StopReason::kBlind, in.time_ns);
  }
  drives_seen_ = drives_seen_ || in.drives_enabled;
  if (missing_for(drives_down_since_ns_, drives_seen_ && !in.drives_enabled, in.time_ns, config_.drives_down_s,
                  decision_.drives_down)) {
    stop(StopReason::kDrivesDown, in.time_ns);
  }
  odometry_seen_ = odometry_seen_ || in.odometry_clean;
  if (missing_for(odometry_lost_since_ns_, odometry_seen_ && !in.odometry_clean, in.time_ns, config_.odometry_lost_s,
                  decision_.odometry_lost)) {
    stop(StopReason::kNoOdometry, in.time_ns);
  }
  return decision_;
}

Trouble HealthMonitor::trouble(const HealthInput& in) noexcept {
  const auto held_for = [&](std::int64_t& since, bool now, double limit_s) {
    if (!now) {
      since = -1;
      return false;
    }
    if (since < 0) since = in.time_ns;
    return seconds(in.time_ns - since) >= limit_s;
  };
  if (in.tilt_rad > config_.max_tilt_rad - config_.tip_margin_rad) return Trouble::kTipOver;
  if (held_for(unsafe_since_ns_, in.plan == LocalPlanStatus::kNothingSafe, config_.nothing_safe_s)) {
    return Trouble::kNothingSafe;
  }
  if (held_for(no_route_since_ns_, in.plan == LocalPlanStatus::kNoRoute, config_.no_route_s)) return Trouble::kNoRoute;

  const auto away_from = [&](const Pose2D& p) { return std::hypot(in.pose.x_m - p.x_m, in.pose.y_m - p.y_m); };
  if (const auto* oldest = progress_.add(in.time_ns, commanded_m_, in.pose, config_.progress_window_s)) {
    const double commanded = commanded_m_ - oldest->distance_m;
    if (commanded >= config_.min_commanded_m && away_from(oldest->pose) < config_.progress_fraction * commanded) {
      return Trouble::kNoProgress;
    }
  }
  if (const auto* oldest = headway_.add(in.time_ns, driven_m_, in.pose, config_.headway_window_s)) {
    const double driven = driven_m_ - oldest->distance_m;
    const double away = away_from(oldest->pose);
    if ((driven >= config_.headway_min_m && away < config_.headway_fraction * driven) || away < config_.headway_least_m) {
      return Trouble::kNoProgress;
    }
  }
  return Trouble::kNone;
}

void HealthMonitor::start(Trouble trouble, const HealthInput& in) noexcept {
  const Recovery next = ladder_.next(trouble);
  decision_.trouble = trouble;
  decision_.since_ns = in.time_ns;
  restart_watch();
  if (next == Recovery::kNone) {
    stop(StopReason::kLadderSpent, in.time_ns);
    return;
  }
  decision_.mode = NavMode::kRecovering;
  decision_.behaviour = next;
  ++decision_.recoveries;
  ++decision_.started[static_cast<std::size_t>(next) - 1];
  started_at_ = in.pose;
  travelled_m_ = 0;
  bool ready = true;
  switch (next) {
    case Recovery::kClearMaps:
      ++decision_.clear_generation;
      decision_.hold = true;
      break;
    case Recovery::kBacktrack:
      ready = trail_.size() > 0;
      if (ready) {
        backtrack_age_ = trail_.age_back_along(in.pose.x_m, in.pose.y_m, config_.backtrack_m);
        const Pose2D& target = trail_.at(backtrack_age_);
        decision_.goal = {FieldKind::kToward, {}, target.x_m, target.y_m, 0, 0};
      }
      break;
    case Recovery::kMaxClearance: {
      ready = in.costmap != nullptr;
      if (ready) {
        const ClearBearing clear = clearest_bearing(*in.costmap, in.cells_per_side, in.resolution_m, kClearanceBearings,
                                                    config_.clearance_sector_rad, config_.underneath_m);
        decision_.goal = {FieldKind::kAlong, {}, in.pose.x_m, in.pose.y_m, in.pose.yaw_rad + clear.bearing_rad, 0};
      }
      break;
    }
    case Recovery::kWallFollow: {
      ready = in.costmap != nullptr;
      if (ready) {
        const NearestObstacle left = nearest_obstacle(*in.costmap, in.cells_per_side, in.resolution_m, true, config_.underneath_m);
        const NearestObstacle right = nearest_obstacle(*in.costmap, in.cells_per_side, in.resolution_m, false, config_.underneath_m);
        ready = left.found || right.found;
        wall_on_left_ = left.found && (!right.found || left.distance_m <= right.distance_m);
        ready = ready && wall_goal(in, wall_on_left_);
      }
      break;
    }
    case Recovery::kNone: break;
  }
  if (!ready) end(false, in);
}

int HealthMonitor::judge(const HealthInput& in) noexcept {
  const double elapsed_s = seconds(in.time_ns - decision_.since_ns);
  const Recovery running = decision_.behaviour;
  const double limit_s = config_.time_limit_s[static_cast<std::size_t>(running) - 1];
  // Clearing the maps leaves nothing seen for a while: only its verdict counts then.
  if (running == Recovery::kClearMaps) {
    // Held while the first fresh scans come in; then planned toward the goal as usual.
    decision_.hold = elapsed_s < config_.clear_rebuild_s;
    if (decision_.hold) return elapsed_s >= limit_s ? -1 : 0;
    if (in.plan == LocalPlanStatus::kMoving) return 1;
  }
  if (in.plan == LocalPlanStatus::kNothingSafe) {
    if (unsafe_since_ns_ < 0) unsafe_since_ns_ = in.time_ns;
    if (seconds(in.time_ns - unsafe_since_ns_) >= config_.nothing_safe_s) return -1;
  } else {
    unsafe_since_ns_ = -1;
  }
  switch (running) {
    case Recovery::kBacktrack:
      if (std::hypot(in.pose.x_m - decision_.goal.x_m, in.pose.y_m - decision_.goal.y_m) <= config_.arrive_m) return 1;
      break;
    case Recovery::kMaxClearance: {
      const double along = std::cos(decision_.goal.bearing_rad) * (in.pose.x_m - started_at_.x_m) +
                           std::sin(decision_.goal.bearing_rad) * (in.pose.y_m - started_at_.y_m);
      if (along >= config_.clearance_drive_m) return 1;
      break;
    }
    case Recovery::kWallFollow:
      if (travelled_m_ >= config_.wall_follow_m) return 1;
      // The wall as the latest costmap shows it; where it shows none, the last one seen.
      if (in.costmap != nullptr) wall_goal(in, wall_on_left_);
      break;
    case Recovery::kClearMaps:
    case Recovery::kNone: break;
  }
  return elapsed_s >= limit_s ? -1 : 0;
}

void HealthMonitor::end(bool worked, const HealthInput& in) noexcept {
  if (worked) {
    ++decision_.succeeded;
    if (decision_.behaviour == Recovery::kBacktrack) trail_.forget_newest(backtrack_age_);
    decision_.mode = NavMode::kNominal;
    decision_.behaviour = Recovery::kNone;
    decision_.trouble = Trouble::kNone;
    decision_.hold = false;
    decision_.since_ns = in.time_ns;
    restart_watch();
    return;
  }
  ++decision_.failed;
  decision_.hold = false;
  start(decision_.trouble, in);
}

void HealthMonitor::restart_watch() noexcept {
  progress_.clear();
  headway_.clear();
  unsafe_since_ns_ = no_route_since_ns_ = -1;
}

bool HealthMonitor::wall_goal(const HealthInput& in, bool left) noexcept {
  const NearestObstacle wall = nearest_obstacle(*in.costmap, in.cells_per_side, in.resolution_m, left, config_.underneath_m);
  if (!wall.found) return false;
  const CostmapPose& at = in.costmap->pose;
  const double c = std::cos(at.yaw_rad), s = std::sin(at.yaw_rad);
  const double wx = at.x_m + c * wall.x_m - s * wall.y_m, wy = at.y_m + s * wall.x_m + c * wall.y_m;
  // Along the wall: the way to it turned a quarter away from it, so the robot goes on
  // with the wall on the same side.
  const double toward = std::atan2(wy - at.y_m, wx - at.x_m);
  const double along = toward + (left ? -0.5 : 0.5) * std::numbers::pi;
  decision_.goal = {FieldKind::kAlongWall, {}, wx, wy, along, config_.wall_distance_m};
  return true;
}

}  // namespace talus::nav
