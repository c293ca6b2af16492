#include "nav/odometry_mux.hpp"

#include <algorithm>
#include <cmath>

namespace talus::nav {

namespace {
Pose2D planar(const OdometrySample& s) noexcept { return {s.x_m, s.y_m, s.yaw_rad}; }
// How bad a source's flags are, for choosing among sources none of which may be followed:
// clean but not yet for recover_s; outvoted or slipping; noisy by its own account; jumping;
// silent.
int shortcoming(std::uint16_t flags) noexcept {
  if ((flags & odometry_flag::kTimedOut) != 0) return 4;
  if ((flags & (odometry_flag::kSpeed | odometry_flag::kAcceleration)) != 0) return 3;
  if ((flags & (odometry_flag::kDegraded | odometry_flag::kCovariance)) != 0) return 2;
  return flags != 0 ? 1 : 0;
}
double seconds(std::int64_t ns) noexcept { return static_cast<double>(ns) * 1e-9; }
std::int64_t nanoseconds(double s) noexcept { return static_cast<std::int64_t>(std::llround(s * 1e9)); }
}  // namespace

const char* to_string(OdometrySourceId source) noexcept {
  switch (source) {
    case OdometrySourceId::kWheelInertial: return "wheel_inertial";
    case OdometrySourceId::kLio: return "lio";
    case OdometrySourceId::kVio: return "vio";
  }
  return "?";
}

bool odometry_source_named(std::string_view name, OdometrySourceId& out) noexcept {
  for (std::size_t i = 0; i < kOdometrySources; ++i) {
    if (name == to_string(static_cast<OdometrySourceId>(i))) {
      out = static_cast<OdometrySourceId>(i);
      return true;
    }
  }
  return false;
}

const char* odometry_flag::name(std::size_t bit) noexcept {
  static constexpr const char* kNames[kCount] = {"timed_out", "degraded", "covariance", "speed",
                                                 "acceleration", "inconsistent", "wheel_slip"};
  return bit < kCount ? kNames[bit] : "?";
}

bool OdometryMux::Source::at(std::int64_t stamp_ns, std::int64_t max_gap_ns, OdometrySample& out) const noexcept {
  const OdometrySample* after = nullptr;
  for (std::size_t age = 0; age < count; ++age) {
    const OdometrySample& s = history[(next + kHistory - 1 - age) % kHistory];
    if (s.stamp_ns <= stamp_ns) {
      if (after == nullptr) {
        if (s.stamp_ns != stamp_ns) return false;  // newer than the newest
        out = s;
        return true;
      }
      if (after->stamp_ns - s.stamp_ns > max_gap_ns) return false;
      const double f = static_cast<double>(stamp_ns - s.stamp_ns) / static_cast<double>(after->stamp_ns - s.stamp_ns);
      out = s;
      out.stamp_ns = stamp_ns;
      out.x_m += f * (after->x_m - s.x_m);
      out.y_m += f * (after->y_m - s.y_m);
      out.z_m += f * (after->z_m - s.z_m);
      out.yaw_rad = wrap_angle(s.yaw_rad + f * wrap_angle(after->yaw_rad - s.yaw_rad));
      out.roll_rad += f * (after->roll_rad - s.roll_rad);
      out.pitch_rad += f * (after->pitch_rad - s.pitch_rad);
      return true;
    }
    after = &s;
  }
  return false;  // older than the oldest kept
}

bool OdometryMux::observe(OdometrySourceId id, const OdometrySample& sample) noexcept {
  Source& source = sources_[index(id)];
  std::uint16_t flags = 0;
  if (source.count > 0) {
    const OdometrySample& last = source.latest();
    if (sample.stamp_ns <= last.stamp_ns) {
      ++dropped_;
      return false;
    }
    const double dt_s = seconds(sample.stamp_ns - last.stamp_ns);
    const double vx = (sample.x_m - last.x_m) / dt_s, vy = (sample.y_m - last.y_m) / dt_s;
    const double turn_rate = std::abs(wrap_angle(sample.yaw_rad - last.yaw_rad)) / dt_s;
    if (std::hypot(vx, vy) > config_.max_speed_mps || turn_rate > config_.max_yaw_rate_radps) {
      flags |= odometry_flag::kSpeed;
      source.has_velocity = false;  // a jump's velocity says nothing of the next sample's acceleration
    } else {
      if (source.has_velocity &&
          std::hypot(vx - source.vx_mps, vy - source.vy_mps) / dt_s > config_.max_acceleration_mps2) {
        flags |= odometry_flag::kAcceleration;
      }
      source.vx_mps = vx;
      source.vy_mps = vy;
      source.has_velocity = true;
    }
  }
  if (sample.degraded) flags |= odometry_flag::kDegraded;
  const double max_variance = config_.max_position_sigma_m * config_.max_position_sigma_m;
  if (sample.position_variance_m2 > max_variance) flags |= odometry_flag::kCovariance;

  source.history[source.next] = sample;
  source.next = (source.next + 1) % kHistory;
  source.count = std::min(source.count + 1, kHistory);
  source.sample_flags = flags;
  // What the window judges stays until the next judgement; a fresh sample is not timed out.
  const std::uint16_t kept = source.flags & (odometry_flag::kInconsistent | odometry_flag::kWheelSlip);
  const std::uint16_t now_flags = static_cast<std::uint16_t>(kept | flags);
  if (source.flags != 0 && now_flags == 0) source.clean_since_ns = sample.stamp_ns;
  source.flags = now_flags;

  if (!following_ || followed_ != id) return false;
  if ((flags & (odometry_flag::kSpeed | odometry_flag::kAcceleration)) != 0) {
    anchor(sample);  // the output holds; the source goes on from here
    // The reference jumped while saying all was well: its frame moved, not the robot.
    if (id == reference_ && (flags & (odometry_flag::kDegraded | odometry_flag::kCovariance)) == 0) rehome();
    return false;
  }
  follow(sample);
  return true;
}

bool OdometryMux::motion(const Source& source, std::int64_t from_ns, std::int64_t to_ns, Motion& out) const noexcept {
  OdometrySample a, b;
  const std::int64_t gap_ns = nanoseconds(config_.timeout_s);
  if ((source.flags & odometry_flag::kTimedOut) != 0 || !source.at(from_ns, gap_ns, a) || !source.at(to_ns, gap_ns, b)) {
    return false;
  }
  const Pose2D m = relative(planar(a), planar(b));
  out = {m.x_m, m.y_m, wrap_angle(m.yaw_rad)};
  return true;
}

bool OdometryMux::agree(const Motion& a, const Motion& b) const noexcept {
  const double longest = std::max(std::hypot(a.forward_m, a.left_m), std::hypot(b.forward_m, b.left_m));
  return std::hypot(a.forward_m - b.forward_m, a.left_m - b.left_m) <= config_.consistency_m + config_.consistency_ratio * longest &&
         std::abs(wrap_angle(a.turn_rad - b.turn_rad)) <= config_.consistency_yaw_rad;
}

void OdometryMux::judge_consistency(std::int64_t now_ns) noexcept {
  // One window for all: up to the oldest of the delivering sources' newest samples.
  std::int64_t end_ns = now_ns;
  for (const Source& s : sources_) {
    if ((s.flags & odometry_flag::kTimedOut) == 0 && s.count > 0) end_ns = std::min(end_ns, s.latest().stamp_ns);
  }
  const std::int64_t start_ns = end_ns - nanoseconds(config_.consistency_window_s);
  std::array<Motion, kOdometrySources> motions{};
  std::array<bool, kOdometrySources> valid{};
  for (std::size_t i = 0; i < kOdometrySources; ++i) valid[i] = motion(sources_[i], start_ns, end_ns, motions[i]);

  // A source that says it is degraded, or whose latest sample jumped, has no vote.
  std::array<bool, kOdometrySources> votes{};
  for (std::size_t i = 0; i < kOdometrySources; ++i) votes[i] = valid[i] && sources_[i].sample_flags == 0;
  std::array<std::uint16_t, kOdometrySources> judged{};
  for (std::size_t i = 0; i < kOdometrySources; ++i) {
    if (!valid[i]) continue;
    // i is the odd one out if it disagrees with each of the other two while they agree.
    const std::size_t j = (i + 1) % kOdometrySources, k = (i + 2) % kOdometrySources;
    if (votes[j] && votes[k] && !agree(motions[i], motions[j]) && !agree(motions[i], motions[k]) &&
        agree(motions[j], motions[k])) {
      judged[i] |= odometry_flag::kInconsistent;
    }
  }
  const std::size_t wheel = index(OdometrySourceId::kWheelInertial);
  if (valid[wheel]) {
    const double wheel_m = std::hypot(motions[wheel].forward_m, motions[wheel].left_m);
    for (std::size_t j = 0; j < kOdometrySources; ++j) {
      if (j == wheel || !votes[j] || (judged[j] & odometry_flag::kInconsistent) != 0) continue;
      const double robot_m = std::hypot(motions[j].forward_m, motions[j].left_m);
      if (wheel_m > (1 + config_.slip_ratio) * robot_m + config_.consistency_m) {
        judged[wheel] = odometry_flag::kWheelSlip;  // the wheels' own name for it
        break;
      }
    }
  }
  constexpr std::uint16_t kWindowFlags = odometry_flag::kInconsistent | odometry_flag::kWheelSlip;
  for (std::size_t i = 0; i < kOdometrySources; ++i) {
    Source& s = sources_[i];
    const auto flags = static_cast<std::uint16_t>((s.flags & ~kWindowFlags) | judged[i]);
    if (s.flags != 0 && flags == 0) s.clean_since_ns = now_ns;
    s.flags = flags;
  }
}

bool OdometryMux::may_follow(const Source& source, std::int64_t now_ns) const noexcept {
  const bool followed = following_ && &source == &sources_[index(followed_)];
  return source.flags == 0 && (followed || now_ns - source.clean_since_ns >= nanoseconds(config_.recover_s));
}

void OdometryMux::anchor(const OdometrySample& at) noexcept {
  offset_ = compose(planar(output_), relative(planar(at), {}));
  offset_z_m_ = output_.z_m - at.z_m;
}

void OdometryMux::follow(const OdometrySample& sample) noexcept {
  Pose2D p = compose(offset_, planar(sample));
  double z_m = sample.z_m + offset_z_m_;
  if (followed_ == reference_) {
    // Back onto where the reference is right, a bounded step at a time.
    const Pose2D home = compose(home_, planar(sample));
    const double dt_s = seconds(sample.stamp_ns - output_.stamp_ns);
    const double step_m = config_.glide_mps * dt_s, step_rad = config_.glide_radps * dt_s;
    const double dx = home.x_m - p.x_m, dy = home.y_m - p.y_m, off_m = std::hypot(dx, dy);
    const double f = off_m > step_m ? step_m / off_m : 1.0;
    p = {p.x_m + f * dx, p.y_m + f * dy, p.yaw_rad + std::clamp(wrap_angle(home.yaw_rad - p.yaw_rad), -step_rad, step_rad)};
    z_m += std::clamp(sample.z_m + home_z_m_ - z_m, -step_m, step_m);
    offset_ = compose(p, relative(planar(sample), {}));
    offset_z_m_ = z_m - sample.z_m;
  }
  output_ = sample;
  output_.x_m = p.x_m;
  output_.y_m = p.y_m;
  output_.yaw_rad = wrap_angle(p.yaw_rad);
  output_.z_m = z_m;
}

bool OdometryMux::update(std::int64_t now_ns) noexcept {
  for (Source& s : sources_) {
    const bool silent = s.count == 0 || now_ns - s.latest().stamp_ns > nanoseconds(config_.timeout_s);
    if (silent) s.flags |= odometry_flag::kTimedOut;
  }
  judge_consistency(now_ns);
  // While the reference is not followed: did it mislead (jump, outvoted), or was it out —
  // silent, or noisy by its own account (dust makes it jump too, but says so)?
  constexpr std::uint16_t kMisleading = odometry_flag::kSpeed | odometry_flag::kAcceleration | odometry_flag::kInconsistent;
  constexpr std::uint16_t kOut = odometry_flag::kTimedOut | odometry_flag::kDegraded | odometry_flag::kCovariance;
  if (following_ && followed_ != reference_) {
    const std::uint16_t flags = sources_[index(reference_)].flags;
    reference_misled_ = reference_misled_ || (flags & kMisleading) != 0;
    reference_out_ = reference_out_ || (flags & kOut) != 0;
  }

  if (!following_) {
    // The output frame is the first clean source's, in preference order; one that has
    // not spoken yet is waited for up to timeout_s from the first update.
    if (first_update_ns_ < 0) first_update_ns_ = now_ns;
    const bool waited = now_ns - first_update_ns_ >= nanoseconds(config_.timeout_s);
    for (const OdometrySourceId id : config_.preference) {
      const Source& s = sources_[index(id)];
      if (s.count == 0 && !waited) return false;
      if (s.count == 0 || s.flags != 0) continue;
      following_ = true;
      followed_ = reference_ = id;
      output_ = s.latest();
      return true;
    }
    return false;
  }
  const OdometrySourceId* best = nullptr;
  for (const OdometrySourceId& id : config_.preference) {
    if (may_follow(sources_[index(id)], now_ns)) {
      best = &id;
      break;
    }
  }
  if (best == nullptr) {
    // None may be followed: the least bad, if it is better than the followed one.
    int rank = shortcoming(sources_[index(followed_)].flags);
    for (const OdometrySourceId& id : config_.preference) {
      if (shortcoming(sources_[index(id)].flags) < rank) {
        best = &id;
        rank = shortcoming(sources_[index(id)].flags);
      }
    }
  }
  if (best == nullptr || *best == followed_) return false;

  const Source& next = sources_[index(*best)];
  followed_ = *best;
  ++switches_;
  OdometrySample there;
  const bool holds = next.latest().stamp_ns <= output_.stamp_ns;  // its newest is no newer than the output
  const bool found = !holds && next.at(output_.stamp_ns, nanoseconds(config_.timeout_s), there);
  anchor(found ? there : next.latest());
  if (followed_ == reference_ && reference_misled_ && !reference_out_) rehome();
  if (followed_ == reference_) reference_misled_ = reference_out_ = false;
  if (found) {
    follow(next.latest());
  } else if (!holds) {
    output_.stamp_ns = next.latest().stamp_ns;  // the output is older than its history: carried over as it stands
  }
  return true;
}

}  // namespace talus::nav
