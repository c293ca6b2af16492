#include "platform/sim/robot_sim.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace talus::platform::sim {

namespace {
constexpr double kStuckWindowS = 5.0;
constexpr double kStuckMinCommandedM = 0.5;
constexpr double kStuckProgressFraction = 0.1;
// Contacts whose ground gives way by more than the step height in one step dangle.
constexpr double kStepMarginM = 0.02;

double approach(double value, double target, double max_change) {
  return value + std::clamp(target - value, -max_change, max_change);
}
}  // namespace

const char* to_string(FailureKind kind) noexcept {
  switch (kind) {
    case FailureKind::kTipOver: return "tip_over";
    case FailureKind::kCollision: return "collision";
    case FailureKind::kFall: return "fall";
    case FailureKind::kStuck: return "stuck";
  }
  return "?";
}

RobotSim::RobotSim(const World& world, const RobotConfig& robot, Pose2 start)
    : world_(world), robot_(robot), kinematics_(robot_) {
  const Settled s = settle(start.x_m, start.y_m, start.yaw_rad);
  pose_ = s.pose;
  watch_x_m_ = pose_.x_m;
  watch_y_m_ = pose_.y_m;
  failures_.reserve(1);
}

std::array<std::array<double, 2>, RobotSim::kContacts> RobotSim::contacts_body() const {
  // Wheels sit inside the body outline; tracks and feet reach its ends.
  const double reach = robot_.kind == PlatformKind::kSkidSteer || robot_.kind == PlatformKind::kAckermann ? 0.8 : 1.0;
  const double x = 0.5 * robot_.length_m * reach;
  const double y = 0.5 * robot_.track_width_m;
  return {{{x, y}, {x, -y}, {0.0, y}, {0.0, -y}, {-x, y}, {-x, -y}}};
}

std::array<double, 3> RobotSim::contact_ground(double x_m, double y_m, double c, double s,
                                               const std::array<double, 2>& body) const {
  const auto at = [&](double u) {
    const double dx = c * u - s * body[1], dy = s * u + c * body[1];
    return std::array<double, 3>{dx, dy, static_cast<double>(world_.ground_z(x_m + dx, y_m + dy))};
  };
  if (robot_.kind != PlatformKind::kTracked) return at(body[0]);
  // The third of the track around the contact: [x/3, x] at the front, [-x/3, x/3] in the
  // middle, [-x, -x/3] at the rear (x the track's half length).
  const double half = 0.5 * robot_.length_m, third = half / 3.0;
  const double from = body[0] > 0 ? third : body[0] < 0 ? -half : -third;
  const double to = body[0] > 0 ? half : body[0] < 0 ? -third : third;
  // Sampled at the world's resolution, both ends included.
  const auto samples = static_cast<int>(std::ceil((to - from) / world_.info().resolution_m));
  std::array<double, 3> highest = at(from);
  for (int i = 1; i <= samples; ++i) {
    const auto here = at(from + (to - from) * i / samples);
    if (here[2] > highest[2]) highest = here;
  }
  return highest;
}

RobotSim::Settled RobotSim::settle(double x_m, double y_m, double yaw_rad,
                                   std::array<bool, kContacts> supported) const {
  const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
  // Least squares z = a + b dx + c dy over the contacts (dx, dy world offsets).
  double sx = 0, sy = 0, sz = 0, sxx = 0, syy = 0, sxy = 0, sxz = 0, syz = 0;
  const auto contacts = contacts_body();
  std::array<std::array<double, 3>, kContacts> at{};
  double n = 0;
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    if (!supported[i]) continue;  // a wheel over an edge carries nothing
    n += 1;
    at[i] = contact_ground(x_m, y_m, c, s, contacts[i]);
    const auto [dx, dy, z] = at[i];
    sx += dx, sy += dy, sz += z, sxx += dx * dx, syy += dy * dy, sxy += dx * dy, sxz += dx * z, syz += dy * z;
  }
  if (n == 0) n = 1;
  // Centred normal equations over the supported contacts.
  const double mx = sx / n, my = sy / n, mz = sz / n;
  const double cxx = sxx / n - mx * mx, cyy = syy / n - my * my, cxy = sxy / n - mx * my;
  const double cxz = sxz / n - mx * mz, cyz = syz / n - my * mz;
  const double det = cxx * cyy - cxy * cxy;
  const double gx = det > 1e-12 ? (cxz * cyy - cyz * cxy) / det : 0.0;
  const double gy = det > 1e-12 ? (cyz * cxx - cxz * cxy) / det : 0.0;
  Settled out;
  out.pose.x_m = x_m;
  out.pose.y_m = y_m;
  out.pose.z_m = mz - gx * mx - gy * my;
  // A rigid chassis rests on its highest contacts: lift the fitted plane until no contact
  // is above it (on a kerb edge the least-squares plane would sag into the kerb).
  double lift = 0;
  for (std::size_t i = 0; i < at.size(); ++i) {
    if (supported[i]) lift = std::max(lift, at[i][2] - (out.pose.z_m + gx * at[i][0] + gy * at[i][1]));
  }
  out.pose.z_m += lift;
  out.pose.yaw_rad = yaw_rad;
  const double slope_forward = gx * c + gy * s;
  const double slope_left = -gx * s + gy * c;
  out.pose.pitch_rad = -std::atan(slope_forward);  // nose up is negative pitch (ROS)
  out.pose.roll_rad = std::atan(slope_left);       // left side up is positive roll
  out.tilt_rad = std::atan(std::hypot(gx, gy));
  return out;
}

bool RobotSim::body_collides(const Settled& st, std::array<char, 96>& detail) const {
  const double res = world_.info().resolution_m;
  const double c = std::cos(st.pose.yaw_rad), s = std::sin(st.pose.yaw_rad);
  const double slope_forward = -std::tan(st.pose.pitch_rad), slope_left = std::tan(st.pose.roll_rad);
  const double belly_m = robot_.ground_clearance_m - sink_m_;
  for (double u = -0.5 * robot_.length_m; u <= 0.5 * robot_.length_m + 1e-9; u += res) {
    for (double v = -0.5 * robot_.width_m; v <= 0.5 * robot_.width_m + 1e-9; v += res) {
      const double x = st.pose.x_m + c * u - s * v, y = st.pose.y_m + s * u + c * v;
      const double plane_z = st.pose.z_m + slope_forward * u + slope_left * v;
      const double solid = static_cast<double>(world_.ground_z(x, y)) - plane_z;
      if (solid > belly_m + kStepMarginM) {
        std::snprintf(detail.data(), detail.size(), "solid %.2f m above the ground plane under the body", solid);
        return true;
      }
      const double roof = static_cast<double>(world_.ceiling_z(x, y)) - plane_z;
      if (roof < robot_.ground_clearance_m + robot_.height_m) {
        std::snprintf(detail.data(), detail.size(), "ceiling %.2f m above the ground cuts into the body", roof);
        return true;
      }
    }
  }
  return false;
}

void RobotSim::fail(FailureKind kind, const char* detail) {
  Failure f{kind, time_s_, pose_.x_m, pose_.y_m, {}};
  std::snprintf(f.detail.data(), f.detail.size(), "%s", detail);
  failures_.push_back(f);
  speed_mps_ = lateral_mps_ = yaw_rate_radps_ = 0;
  wheel_speed_mps_ = wheel_yaw_rate_radps_ = 0;
}

void RobotSim::step(double dt_s, const BodyCommand& command) {
  time_s_ += dt_s;
  if (disabled()) return;

  // The platform's own constraints on what it can be asked to do.
  const BodyTwist limited = kinematics_.limit(command);
  double v_cmd = limited.speed_mps;
  const double lat_cmd = limited.lateral_mps, w_cmd = limited.yaw_rate_radps;
  wheel_speed_mps_ = approach(wheel_speed_mps_, v_cmd, robot_.max_accel_mps2 * dt_s);
  lateral_mps_ = approach(lateral_mps_, lat_cmd, robot_.max_accel_mps2 * dt_s);
  wheel_yaw_rate_radps_ = approach(wheel_yaw_rate_radps_, w_cmd, robot_.max_yaw_accel_radps2() * dt_s);

  // Mud: slip, and a slow robot sinking in until it cannot drive out.
  const Surface& surface = world_.surface(pose_.x_m, pose_.y_m);
  if (surface.sink_mps > 0 && std::abs(wheel_speed_mps_) < 0.2) {
    sink_m_ = std::min(robot_.ground_clearance_m, sink_m_ + surface.sink_mps * dt_s);
  } else if (surface.sink_mps <= 0) {
    sink_m_ = 0;
  }
  double slip = std::min(1.0, surface.slip + (robot_.ground_clearance_m > 0 ? sink_m_ / robot_.ground_clearance_m : 0.0));
  if (robot_.kind == PlatformKind::kLegged) slip *= 0.5;  // feet are placed, not dragged
  speed_mps_ = wheel_speed_mps_ * (1.0 - slip);
  yaw_rate_radps_ = wheel_yaw_rate_radps_ * (1.0 - slip);
  v_cmd = std::abs(wheel_speed_mps_) + std::abs(lateral_mps_);

  // Proposed motion (midpoint heading).
  const double yaw_mid = pose_.yaw_rad + 0.5 * yaw_rate_radps_ * dt_s;
  const double dx = (speed_mps_ * std::cos(yaw_mid) - lateral_mps_ * std::sin(yaw_mid)) * dt_s;
  const double dy = (speed_mps_ * std::sin(yaw_mid) + lateral_mps_ * std::cos(yaw_mid)) * dt_s;
  const double yaw = std::remainder(pose_.yaw_rad + yaw_rate_radps_ * dt_s, 2.0 * std::numbers::pi);

  // Contacts meeting a rise higher than a step above where they are — on their ground, or
  // hanging at the chassis' plane over a hole the other contacts bridge: blocked by a
  // wall, a rock, a stair too high.
  const auto contacts = contacts_body();
  const double c0 = std::cos(pose_.yaw_rad), s0 = std::sin(pose_.yaw_rad);
  const double c1 = std::cos(yaw), s1 = std::sin(yaw);
  bool dangling_front = true, dangling_rear = true, dangling_left = true, dangling_right = true;
  std::array<bool, kContacts> supported_contacts{};
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    const auto& p = contacts[i];
    const double before = contact_ground(pose_.x_m, pose_.y_m, c0, s0, p)[2];
    const double after = contact_ground(pose_.x_m + dx, pose_.y_m + dy, c1, s1, p)[2];
    const double plane_z = pose_.z_m + sink_m_ - std::tan(pose_.pitch_rad) * p[0] + std::tan(pose_.roll_rad) * p[1];
    const double rise = after - std::max(before, plane_z);
    if (rise > robot_.max_step_m + kStepMarginM) {
      char text[96];
      std::snprintf(text, sizeof text, "a %.2f m rise against a %.2f m step limit", rise, robot_.max_step_m);
      fail(FailureKind::kCollision, text);
      return;
    }
    // A contact whose ground lies more than a step below the plane the robot stands on
    // (over a cliff edge or a hole) no longer carries it.
    const bool supported = plane_z - after <= robot_.max_step_m + kStepMarginM;
    supported_contacts[i] = supported;
    if (supported && p[0] > 0) dangling_front = false;
    if (supported && p[0] < 0) dangling_rear = false;
    if (supported && p[1] > 0) dangling_left = false;
    if (supported && p[1] < 0) dangling_right = false;
  }
  const double moved = std::hypot(dx, dy);
  pose_.x_m += dx;
  pose_.y_m += dy;
  distance_m_ += moved;
  max_speed_mps_ = std::max(max_speed_mps_, moved / dt_s);
  if (dangling_front || dangling_rear || dangling_left || dangling_right) {
    fail(FailureKind::kFall, dangling_front ? "the front lost the ground" : dangling_rear ? "the rear lost the ground"
                                                                                        : "a side lost the ground");
    return;
  }
  const Settled settled = settle(pose_.x_m, pose_.y_m, yaw, supported_contacts);
  std::array<char, 96> detail{};
  if (body_collides(settled, detail)) {
    pose_ = settled.pose;
    fail(FailureKind::kCollision, detail.data());
    return;
  }
  pose_ = settled.pose;
  pose_.z_m -= sink_m_;
  max_tilt_rad_ = std::max(max_tilt_rad_, settled.tilt_rad);
  if (settled.tilt_rad > robot_.max_tilt_rad) {
    char text[96];
    std::snprintf(text, sizeof text, "tilt %.1f deg over the %.1f deg limit", settled.tilt_rad * 180.0 / std::numbers::pi,
                  robot_.max_tilt_rad * 180.0 / std::numbers::pi);
    fail(FailureKind::kTipOver, text);
    return;
  }

  // Stuck: a robot told to move that makes almost no progress for a whole window.
  commanded_s_ += v_cmd * dt_s;
  if (time_s_ - watch_start_s_ >= kStuckWindowS) {
    const double progress = std::hypot(pose_.x_m - watch_x_m_, pose_.y_m - watch_y_m_);
    if (commanded_s_ > kStuckMinCommandedM && progress < kStuckProgressFraction * commanded_s_) {
      char text[96];
      std::snprintf(text, sizeof text, "%.2f m of progress for %.1f m commanded in %.0f s", progress, commanded_s_,
                    kStuckWindowS);
      fail(FailureKind::kStuck, text);
      return;
    }
    watch_start_s_ = time_s_;
    watch_x_m_ = pose_.x_m;
    watch_y_m_ = pose_.y_m;
    commanded_s_ = 0;
  }
}

}  // namespace talus::platform::sim
