#pragma once
// The odometry multiplexer (DESIGN.md §5): several pose sources — Talus's own
// wheel-inertial dead reckoning, an external lidar-inertial (LIO) and a visual-inertial
// (VIO) estimator — each judged at every sample, one of them followed. Every source has a
// frame of its own (they start in different places and drift apart), so the output is the
// followed source's pose carried into the output frame by an offset. Taking up a source
// re-anchors that offset where the output stands, so the pose never jumps.
//
// The checks, per source:
//   timed out     no sample for timeout_s (or none yet);
//   degraded      the source says so itself;
//   covariance    its reported position sigma above max_position_sigma_m;
//   speed         the motion from the previous sample faster than the platform moves or
//                 turns: a relocalisation jump;
//   acceleration  the velocity changing faster than the platform can change it;
//   inconsistent  over the last consistency_window_s, its motion disagrees with each of
//                 the other two's while those agree: a drift, or a frozen pose;
//   wheel slip    the wheels' motion over that window longer than another source's by
//                 slip_ratio of it: the wheels turned, the robot did not go (mud, sand).
// Only a source whose latest sample passed its own checks judges another so.
// Motions over the window are compared in each source's own body frame, so their frames'
// offsets do not matter. A flagged source is not followed; once clean it must stay clean
// for recover_s before it is again. Of those that may be, the first in `preference`; when
// none may, the least bad — clean but still waiting, then outvoted or slipping, then noisy
// by its own account, then jumping, then silent — if it is better than the followed one.
//
// A sample of the followed source that fails the speed or acceleration check does not move
// the output; the source is re-anchored on it, so once it is clean again it continues from
// where the output stands, not from where it jumped to.
//
// The output's frame is the frame of the first source followed, the most trusted — the
// lidar-inertial estimator's map, in which the mission's goals are given. Dead reckoning
// through its outage (silent, degraded, uncertain) leaves the output off that frame by
// whatever the others drifted; once it is followed again the output glides back onto it
// at no more than glide_mps and glide_degps, so that the goals stay where they are and the
// pose still never jumps. An outage that was the reference's own fault — it jumped, or
// the others outvoted it, while it said nothing was wrong — moved its frame, not the
// robot: the output then keeps its own and glides back to where the reference stood when
// it went wrong. Preallocated: nothing allocates.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "nav/planar_motion.hpp"

namespace talus::nav {

enum class OdometrySourceId : std::uint8_t { kWheelInertial = 0, kLio, kVio };
inline constexpr std::size_t kOdometrySources = 3;
const char* to_string(OdometrySourceId source) noexcept;  // "wheel_inertial", "lio", "vio"
bool odometry_source_named(std::string_view name, OdometrySourceId& out) noexcept;

// Why a source is not followed: bits of OdometryMux::flags().
namespace odometry_flag {
inline constexpr std::uint16_t kTimedOut = 1u << 0;
inline constexpr std::uint16_t kDegraded = 1u << 1;
inline constexpr std::uint16_t kCovariance = 1u << 2;
inline constexpr std::uint16_t kSpeed = 1u << 3;
inline constexpr std::uint16_t kAcceleration = 1u << 4;
inline constexpr std::uint16_t kInconsistent = 1u << 5;
inline constexpr std::uint16_t kWheelSlip = 1u << 6;
inline constexpr std::size_t kCount = 7;
// "timed_out", "degraded", "covariance", "speed", "acceleration", "inconsistent", "wheel_slip"
const char* name(std::size_t bit) noexcept;
}  // namespace odometry_flag

struct OdometrySample {
  std::int64_t stamp_ns = 0;
  double x_m = 0, y_m = 0, z_m = 0, yaw_rad = 0;
  double roll_rad = 0, pitch_rad = 0;
  double position_variance_m2 = 0;  // as the source reports it; 0: it reports none
  bool degraded = false;            // as the source reports it
};

struct OdometryMuxConfig {
  std::array<OdometrySourceId, kOdometrySources> preference{OdometrySourceId::kLio, OdometrySourceId::kVio,
                                                            OdometrySourceId::kWheelInertial};
  double timeout_s = 0.5;
  double max_position_sigma_m = 0.3;
  double max_speed_mps = 2.0;      // the platform's limits, with a margin for the sources' noise
  double max_yaw_rate_radps = 3.0;
  double max_acceleration_mps2 = 10.0;
  double consistency_window_s = 1.5;
  double consistency_m = 0.15;      // two motions over the window agree within this ...
  double consistency_ratio = 0.1;   // ... plus this share of the longer
  double consistency_yaw_rad = 0.1; // ... and turn alike within this
  double slip_ratio = 0.5;
  double recover_s = 2.0;
  double glide_mps = 0.05, glide_radps = 0.01;
};

class OdometryMux {
 public:
  explicit OdometryMux(const OdometryMuxConfig& config) noexcept : config_(config) {}

  // A sample of `source` in its own frame. Samples no newer than the source's last are
  // dropped and counted. True when it moved the output.
  bool observe(OdometrySourceId source, const OdometrySample& sample) noexcept;
  // Judges timeouts and consistency at `now_ns` and chooses the source to follow; true
  // when it took up another (the output then stands where it stood, on the new source's
  // latest stamp).
  bool update(std::int64_t now_ns) noexcept;

  bool has_pose() const noexcept { return following_; }
  // In the output frame: the frame of the first source followed — the first clean one in
  // preference order, each waited for up to timeout_s.
  const OdometrySample& pose() const noexcept { return output_; }
  OdometrySourceId followed() const noexcept { return followed_; }
  std::uint16_t flags(OdometrySourceId source) const noexcept { return sources_[index(source)].flags; }
  std::uint32_t switches() const noexcept { return switches_; }
  std::uint64_t dropped() const noexcept { return dropped_; }
  const OdometryMuxConfig& config() const noexcept { return config_; }

 private:
  static constexpr std::size_t kHistory = 256;  // 2.5 s at 100 Hz: the consistency window's samples
  static std::size_t index(OdometrySourceId source) noexcept { return static_cast<std::size_t>(source); }

  struct Source {
    std::array<OdometrySample, kHistory> history{};
    std::size_t count = 0, next = 0;
    double vx_mps = 0, vy_mps = 0;  // between the last two samples
    bool has_velocity = false;
    std::uint16_t sample_flags = 0;  // what the latest sample itself showed
    std::uint16_t flags = odometry_flag::kTimedOut;
    std::int64_t clean_since_ns = 0;
    const OdometrySample& latest() const noexcept { return history[(next + kHistory - 1) % kHistory]; }
    // Interpolated at `stamp_ns`, within the history and between samples no more than
    // `max_gap_ns` apart (across a silence the motion is unknown); false otherwise.
    bool at(std::int64_t stamp_ns, std::int64_t max_gap_ns, OdometrySample& out) const noexcept;
  };
  struct Motion {
    double forward_m, left_m, turn_rad;
  };

  bool motion(const Source& source, std::int64_t from_ns, std::int64_t to_ns, Motion& out) const noexcept;
  bool agree(const Motion& a, const Motion& b) const noexcept;
  void judge_consistency(std::int64_t now_ns) noexcept;
  bool may_follow(const Source& source, std::int64_t now_ns) const noexcept;
  // The output, as it stands, becomes `source`'s pose `at` (in its frame).
  void anchor(const OdometrySample& at) noexcept;
  // The reference's frame moved: where it is right is now where the output is.
  void rehome() noexcept {
    home_ = offset_;
    home_z_m_ = offset_z_m_;
  }
  void follow(const OdometrySample& sample) noexcept;

  OdometryMuxConfig config_;
  std::array<Source, kOdometrySources> sources_{};
  OdometrySourceId followed_ = OdometrySourceId::kLio;
  OdometrySourceId reference_ = OdometrySourceId::kLio;  // whose frame the output's is
  bool following_ = false;
  std::int64_t first_update_ns_ = -1;
  Pose2D offset_, home_;  // the followed source into the output; the reference's where it is right
  double offset_z_m_ = 0, home_z_m_ = 0;
  // Since the reference was last followed: it jumped or was outvoted; it was silent or
  // said it was degraded.
  bool reference_misled_ = false, reference_out_ = false;
  OdometrySample output_;
  std::uint32_t switches_ = 0;
  std::uint64_t dropped_ = 0;
};

}  // namespace talus::nav
