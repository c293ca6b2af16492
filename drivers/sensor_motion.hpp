#pragma once
// Where the de-skew gets the sensor's motion from: odometry, an external LIO, a simulator.
// The caller implements it; the assembler asks for the sensor's pose in any fixed frame at
// instants of the sensor clock (packet timestamps with hour wraps unwound), so the
// implementation owns the mapping from that clock to its own.
#include <cstdint>

#include "drivers/rigid_transform.hpp"

namespace talus::drivers {

class SensorMotion {
 public:
  virtual ~SensorMotion() = default;
  // False when the pose at that instant is not known.
  virtual bool sensor_pose_at(std::int64_t sensor_time_ns, Pose3& pose) = 0;
};

// A sensor rigidly mounted on a body whose motion `body` knows (the same clock): one
// body motion, an odometry estimate of the base, serves every sensor on the robot.
class MountedSensorMotion final : public SensorMotion {
 public:
  MountedSensorMotion(SensorMotion& body, const RigidTransform& body_from_sensor) noexcept
      : body_(body), body_from_sensor_(body_from_sensor) {}
  bool sensor_pose_at(std::int64_t sensor_time_ns, Pose3& pose) override {
    Pose3 body_pose;
    if (!body_.sensor_pose_at(sensor_time_ns, body_pose)) return false;
    pose = (RigidTransform::from_pose(body_pose) * body_from_sensor_).to_pose();
    return true;
  }

 private:
  SensorMotion& body_;
  RigidTransform body_from_sensor_;
};

}  // namespace talus::drivers
