#pragma once
// The body velocity every layer above the drives speaks: forward and sideways speed in
// the base frame and the yaw rate (REP-103: x forward, y left, z up).
namespace talus::platform {

struct BodyTwist {
  double speed_mps = 0;
  double lateral_mps = 0;  // only a legged robot can be asked for it
  double yaw_rate_radps = 0;
};

}  // namespace talus::platform
