#include "platform/sim/odometry_sim.hpp"

#include <cmath>
#include <numbers>

namespace talus::platform::sim {

namespace {
constexpr double kGravityMps2 = 9.80665;
constexpr std::uint64_t kOdometryStream = 102;  // the odometry's own stream of the run's seed
constexpr std::uint64_t kVioStream = 103;

DatagramBytes encoded(const drivers::OdometryDatagram& d) {
  DatagramBytes bytes;
  drivers::encode(d, bytes);
  return bytes;
}
}  // namespace

OdometrySim::OdometrySim(const OdometryNoise& noise, std::uint64_t seed, bool wheels)
    : noise_(noise), random_(seed, kOdometryStream), wheels_(wheels), vio_random_(seed, kVioStream) {}

void OdometrySim::integrate_wheels(double dt_s, const RobotSim& robot) {
  if (!started_) {
    // Odometry starts at the true start pose: its frame is the world's, drift comes later.
    wheel_x_m_ = robot.pose().x_m;
    wheel_y_m_ = robot.pose().y_m;
    wheel_yaw_rad_ = robot.pose().yaw_rad;
    started_ = true;
  }
  wheel_speed_mps_ = robot.wheel_speed_mps() * (1.0 + noise_.wheel_scale_error);
  wheel_yaw_rate_radps_ = robot.wheel_yaw_rate_radps() + noise_.wheel_yaw_rate_bias_radps;
  const double yaw_mid = wheel_yaw_rad_ + 0.5 * wheel_yaw_rate_radps_ * dt_s;
  wheel_x_m_ += wheel_speed_mps_ * std::cos(yaw_mid) * dt_s;
  wheel_y_m_ += wheel_speed_mps_ * std::sin(yaw_mid) * dt_s;
  wheel_yaw_rad_ += wheel_yaw_rate_radps_ * dt_s;
  wheel_distance_m_ += std::abs(wheel_speed_mps_) * dt_s;
}

DatagramBytes OdometrySim::wheel(std::int64_t time_ns) {
  drivers::OdometryDatagram d;
  d.source = drivers::OdometrySource::kWheel;
  d.stamp_ns = static_cast<std::uint64_t>(time_ns);
  d.x_m = wheel_x_m_;
  d.y_m = wheel_y_m_;
  d.yaw_rad = std::remainder(wheel_yaw_rad_, 2.0 * std::numbers::pi);
  d.vx_mps = wheel_speed_mps_;
  d.wz_radps = wheel_yaw_rate_radps_;
  // Drift grows with distance: about the scale error per metre travelled.
  const double sigma = 0.01 + std::abs(noise_.wheel_scale_error) * wheel_distance_m_;
  d.position_variance_m2 = sigma * sigma;
  d.yaw_variance_rad2 = 1e-4 + 1e-5 * wheel_distance_m_;
  d.sequence = wheel_seq_++;
  return encoded(d);
}

DatagramBytes OdometrySim::imu(std::int64_t time_ns, const RobotSim& robot) {
  const TruePose& p = robot.pose();
  drivers::OdometryDatagram d;
  d.source = drivers::OdometrySource::kImu;
  d.pose_valid = false;
  d.stamp_ns = static_cast<std::uint64_t>(time_ns);
  d.roll_rad = p.roll_rad + noise_.attitude_noise_rad * random_.normal();
  d.pitch_rad = p.pitch_rad + noise_.attitude_noise_rad * random_.normal();
  // Specific force at rest on a tilted body (REP-103 axes): gravity seen from the body.
  d.x_m = kGravityMps2 * std::sin(p.pitch_rad);
  d.y_m = -kGravityMps2 * std::sin(p.roll_rad) * std::cos(p.pitch_rad);
  d.z_m = kGravityMps2 * std::cos(p.roll_rad) * std::cos(p.pitch_rad);
  d.wz_radps = robot.yaw_rate_radps() + noise_.gyro_noise_radps * random_.normal();
  d.sequence = imu_seq_++;
  return encoded(d);
}

bool OdometrySim::lio(std::int64_t time_ns, const RobotSim& robot, const World& world, DatagramBytes& out) {
  const TruePose& p = robot.pose();
  if (noise_.lio_jump_every_s > 0 && noise_.lio_jump_m > 0) {
    if (next_jump_ns_ == 0) next_jump_ns_ = static_cast<std::int64_t>(noise_.lio_jump_every_s * 1e9);
    if (time_ns >= next_jump_ns_) {
      const double heading = 2.0 * std::numbers::pi * random_.unit();
      lio_offset_x_m_ += noise_.lio_jump_m * std::cos(heading);
      lio_offset_y_m_ += noise_.lio_jump_m * std::sin(heading);
      next_jump_ns_ += static_cast<std::int64_t>(noise_.lio_jump_every_s * 1e9);
    }
  }
  // The error wanders as a first-order Gauss-Markov process, advanced every period whether
  // or not the pose is delivered: consecutive poses err alike, as a real estimator's do,
  // so a scan de-skewed through them stays whole.
  const double keep =
      noise_.lio_noise_time_s > 0 ? std::exp(-1.0 / (noise_.lio_rate_hz * noise_.lio_noise_time_s)) : 0.0;
  const double fresh = std::sqrt(1.0 - keep * keep);
  for (double& e : lio_error_) e = keep * e + fresh * random_.normal();
  const bool dusty = world.surface(p.x_m, p.y_m).dust_density > 0;
  if (dusty && random_.unit() < noise_.lio_dust_dropout) return false;
  if (lio_fault_.silent) return false;
  if (noise_.lio_dropout > 0 && random_.unit() < noise_.lio_dropout) return false;
  const double sigma = dusty ? noise_.lio_dust_noise_m : noise_.lio_noise_m;
  drivers::OdometryDatagram d;
  d.source = drivers::OdometrySource::kLio;
  d.degraded = dusty;
  d.stamp_ns = static_cast<std::uint64_t>(time_ns);
  d.x_m = p.x_m + lio_offset_x_m_ + lio_fault_.x_m + sigma * lio_error_[0];
  d.y_m = p.y_m + lio_offset_y_m_ + lio_fault_.y_m + sigma * lio_error_[1];
  d.z_m = p.z_m + sigma * lio_error_[2];
  d.roll_rad = p.roll_rad;
  d.pitch_rad = p.pitch_rad;
  d.yaw_rad = p.yaw_rad + 0.1 * sigma * lio_error_[3];
  d.vx_mps = robot.speed_mps();
  d.vy_mps = robot.lateral_mps();
  d.wz_radps = robot.yaw_rate_radps();
  d.position_variance_m2 = sigma * sigma;
  d.yaw_variance_rad2 = 0.01 * sigma * sigma;
  d.sequence = lio_seq_++;
  out = encoded(d);
  return true;
}

void OdometrySim::integrate_vio(double dt_s, const RobotSim& robot) {
  const TruePose& p = robot.pose();
  const nav::Pose2D now{p.x_m, p.y_m, p.yaw_rad};
  if (!vio_started_) {
    vio_started_ = true;
    vio_pose_ = vio_origin_ = vio_last_true_ = now;
    vio_origin_z_m_ = p.z_m;
    return;
  }
  const double keep = std::exp(-dt_s / noise_.vio_drift_time_s), fresh = std::sqrt(1.0 - keep * keep);
  vio_scale_ = keep * vio_scale_ + fresh * vio_random_.normal();
  vio_bias_ = keep * vio_bias_ + fresh * vio_random_.normal();
  // The true step in the body frame, scaled, turned by the true turn plus the bias.
  nav::Pose2D step = nav::relative(vio_last_true_, now);
  const double scale = 1.0 + noise_.vio_scale_error * vio_scale_;
  step = {scale * step.x_m, scale * step.y_m,
          std::remainder(step.yaw_rad, 2.0 * std::numbers::pi) + noise_.vio_yaw_rate_bias_radps * vio_bias_ * dt_s};
  vio_pose_ = nav::compose(vio_pose_, step);
  vio_last_true_ = now;
}

bool OdometrySim::vio(std::int64_t time_ns, const RobotSim& robot, const World& world, DatagramBytes& out) {
  const TruePose& p = robot.pose();
  const bool dusty = world.surface(p.x_m, p.y_m).dust_density > 0;
  if (dusty && vio_random_.unit() < noise_.vio_dust_dropout) return false;
  if (vio_fault_.silent) return false;
  // In its frame, which is where the robot stood when it started.
  const nav::Pose2D own =
      nav::relative(vio_origin_, {vio_pose_.x_m + vio_fault_.x_m, vio_pose_.y_m + vio_fault_.y_m, vio_pose_.yaw_rad});
  drivers::OdometryDatagram d;
  d.source = drivers::OdometrySource::kVio;
  d.degraded = dusty;
  d.stamp_ns = static_cast<std::uint64_t>(time_ns);
  d.x_m = own.x_m;
  d.y_m = own.y_m;
  d.z_m = p.z_m - vio_origin_z_m_;
  d.roll_rad = p.roll_rad;
  d.pitch_rad = p.pitch_rad;
  d.yaw_rad = std::remainder(own.yaw_rad, 2.0 * std::numbers::pi);
  d.vx_mps = robot.speed_mps();
  d.vy_mps = robot.lateral_mps();
  d.wz_radps = robot.yaw_rate_radps();
  // Its local accuracy: an estimator in a frame of its own reports no absolute uncertainty.
  const double sigma = dusty ? 0.5 : 0.02;
  d.position_variance_m2 = sigma * sigma;
  d.yaw_variance_rad2 = 1e-4;
  d.sequence = vio_seq_++;
  out = encoded(d);
  return true;
}

}  // namespace talus::platform::sim
