#pragma once
// The path the robot came by, for backing out along it (the backtrack recovery): a
// preallocated ring of past poses a fixed spacing apart, the oldest overwritten once it is
// full. A backtrack that gets back takes the poses it retraced off the newest end, so a second backtrack goes on from where
// the first one stopped.
#include <cmath>
#include <cstddef>
#include <vector>

#include "nav/planar_motion.hpp"

namespace talus::nav {

class PoseTrail {
 public:
  PoseTrail(std::size_t capacity, double spacing_m) : poses_(capacity), spacing_m_(spacing_m) {}

  // Keeps `pose` once it lies spacing_m from the newest kept.
  void record(const Pose2D& pose) noexcept {
    if (size_ > 0 && std::hypot(pose.x_m - newest().x_m, pose.y_m - newest().y_m) < spacing_m_) return;
    newest_ = (newest_ + 1) % poses_.size();
    poses_[newest_] = pose;
    if (size_ < poses_.size()) ++size_;
  }

  std::size_t size() const noexcept { return size_; }
  // age 0: the newest; age < size().
  const Pose2D& at(std::size_t age) const noexcept { return poses_[(newest_ + poses_.size() - age) % poses_.size()]; }
  const Pose2D& newest() const noexcept { return at(0); }

  // The age of the pose `distance_m` back along the trail from (x_m, y_m), or of the
  // oldest if the trail is shorter. The trail must not be empty.
  std::size_t age_back_along(double x_m, double y_m, double distance_m) const noexcept {
    double walked = 0;
    for (std::size_t age = 0; age + 1 < size_; ++age) {
      walked += std::hypot(at(age).x_m - x_m, at(age).y_m - y_m);
      if (walked >= distance_m) return age;
      x_m = at(age).x_m;
      y_m = at(age).y_m;
    }
    return size_ - 1;
  }

  // Forgets the `count` newest poses: the stretch a backtrack has retraced. The oldest
  // stays, so that there is always one to back out to.
  void forget_newest(std::size_t count) noexcept {
    for (; count > 0 && size_ > 1; --count, --size_) newest_ = (newest_ + poses_.size() - 1) % poses_.size();
  }

 private:
  std::vector<Pose2D> poses_;
  double spacing_m_;
  std::size_t newest_ = 0, size_ = 0;
};

}  // namespace talus::nav
