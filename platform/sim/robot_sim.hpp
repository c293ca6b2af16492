#pragma once
// The simulated robot: body velocity commands in, a true pose settled on the terrain out,
// and ground-truth critical failures — tip-over, collision, fall, stuck — each reported
// once with its kind, time and place, after which the robot is disabled (as it would be
// in the field: nobody is there to right it).
//
// Motion is kinematic with acceleration limits and the platform's constraints (no sideways
// motion but for the legged kind; a minimum turning radius for the Ackermann kind). Mud
// makes wheels and tracks slip and a slow robot sink in. Settling: the contact points
// (wheels, track ends, feet) are placed on the ground and a least-squares plane through
// them gives height, roll and pitch.
#include <array>
#include <string>
#include <vector>

#include "platform/kinematics/body_twist.hpp"
#include "platform/kinematics/drive_kinematics.hpp"
#include "platform/robot/robot_config.hpp"
#include "platform/sim/world.hpp"

namespace talus::platform::sim {

using BodyCommand = BodyTwist;

struct TruePose {
  double x_m = 0, y_m = 0, z_m = 0;
  double roll_rad = 0, pitch_rad = 0, yaw_rad = 0;
};

enum class FailureKind { kTipOver, kCollision, kFall, kStuck };
const char* to_string(FailureKind kind) noexcept;

struct Failure {
  FailureKind kind;
  double time_s;
  double x_m, y_m;
  std::array<char, 96> detail;  // fixed storage: failures happen while the executive runs
};

class RobotSim {
 public:
  RobotSim(const World& world, const RobotConfig& robot, Pose2 start);

  // Advances by dt_s under `command` (clamped to the platform's limits).
  void step(double dt_s, const BodyCommand& command);

  const TruePose& pose() const noexcept { return pose_; }
  // Body-frame velocities actually achieved (after slip).
  double speed_mps() const noexcept { return speed_mps_; }
  double lateral_mps() const noexcept { return lateral_mps_; }
  double yaw_rate_radps() const noexcept { return yaw_rate_radps_; }
  // What the wheels or tracks turned at (before slip): what wheel odometry measures.
  double wheel_speed_mps() const noexcept { return wheel_speed_mps_; }
  double wheel_yaw_rate_radps() const noexcept { return wheel_yaw_rate_radps_; }
  double time_s() const noexcept { return time_s_; }
  double distance_m() const noexcept { return distance_m_; }
  double max_speed_reached_mps() const noexcept { return max_speed_mps_; }
  double max_tilt_reached_rad() const noexcept { return max_tilt_rad_; }
  bool disabled() const noexcept { return !failures_.empty(); }
  const std::vector<Failure>& failures() const noexcept { return failures_; }

 private:
  static constexpr std::size_t kContacts = 6;
  struct Settled {
    TruePose pose;
    double tilt_rad;
  };
  // Contact points in the body frame: wheel/track/foot positions.
  std::array<std::array<double, 2>, kContacts> contacts_body() const;
  // Where contact `body` (of contacts_body()) meets the ground with the robot at (x, y)
  // heading (cos, sin): world offset and height. A wheel or foot meets it at its point;
  // a track is rigid and rests on the highest ground along its third of the track, so
  // it bridges steps and rides on stair nosings.
  std::array<double, 3> contact_ground(double x_m, double y_m, double c, double s,
                                       const std::array<double, 2>& body) const;
  // The plane through the contacts that touch ground (`supported`; all by default).
  Settled settle(double x_m, double y_m, double yaw_rad, std::array<bool, kContacts> supported = all_supported()) const;
  static constexpr std::array<bool, kContacts> all_supported() { return {true, true, true, true, true, true}; }
  // Highest solid above the settled body's belly (rocks, walls) under the footprint, and
  // whether a ceiling cuts into the body.
  bool body_collides(const Settled& s, std::array<char, 96>& detail) const;
  void fail(FailureKind kind, const char* detail);

  const World& world_;
  RobotConfig robot_;
  DriveKinematics kinematics_;  // its limits are the platform's
  TruePose pose_;
  double speed_mps_ = 0, lateral_mps_ = 0, yaw_rate_radps_ = 0;
  double wheel_speed_mps_ = 0, wheel_yaw_rate_radps_ = 0;
  double time_s_ = 0, distance_m_ = 0, max_speed_mps_ = 0, max_tilt_rad_ = 0;
  double sink_m_ = 0;
  // Progress watch for stuck detection.
  double watch_start_s_ = 0, watch_x_m_ = 0, watch_y_m_ = 0, commanded_s_ = 0;
  std::vector<Failure> failures_;  // reserved: at most one, the robot is then disabled
};

}  // namespace talus::platform::sim
