#pragma once
// Rigid-body poses for de-skew and extrinsics: a rotation matrix and a translation, built
// from x y z roll pitch yaw (REP-103: R = Rz(yaw) Ry(pitch) Rx(roll), fixed axes). Small
// and self-contained because drivers/ may depend on rt/ only.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

namespace talus::drivers {

struct Pose3 {
  double x_m = 0.0, y_m = 0.0, z_m = 0.0;
  double roll_rad = 0.0, pitch_rad = 0.0, yaw_rad = 0.0;
};

struct Vector3 {
  double x = 0.0, y = 0.0, z = 0.0;
};

// Maps coordinates in the child frame to the parent frame: p_parent = R p_child + t.
class RigidTransform {
 public:
  RigidTransform() = default;

  static RigidTransform from_pose(const Pose3& pose) noexcept {
    const double cr = std::cos(pose.roll_rad), sr = std::sin(pose.roll_rad);
    const double cp = std::cos(pose.pitch_rad), sp = std::sin(pose.pitch_rad);
    const double cy = std::cos(pose.yaw_rad), sy = std::sin(pose.yaw_rad);
    RigidTransform t;
    t.r_ = {{{cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr},
             {sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr},
             {-sp, cp * sr, cp * cr}}};
    t.t_ = {pose.x_m, pose.y_m, pose.z_m};
    return t;
  }

  // The pose this transform places the child at (roll, pitch, yaw as from_pose takes them;
  // pitch in [-pi/2, pi/2]).
  Pose3 to_pose() const noexcept {
    return {t_[0], t_[1], t_[2], std::atan2(r_[2][1], r_[2][2]),
            std::asin(std::clamp(-r_[2][0], -1.0, 1.0)), std::atan2(r_[1][0], r_[0][0])};
  }

  Vector3 apply(const Vector3& p) const noexcept {
    return {r_[0][0] * p.x + r_[0][1] * p.y + r_[0][2] * p.z + t_[0],
            r_[1][0] * p.x + r_[1][1] * p.y + r_[1][2] * p.z + t_[1],
            r_[2][0] * p.x + r_[2][1] * p.y + r_[2][2] * p.z + t_[2]};
  }

  // Directions: the rotation alone.
  Vector3 rotate(const Vector3& d) const noexcept {
    return {r_[0][0] * d.x + r_[0][1] * d.y + r_[0][2] * d.z, r_[1][0] * d.x + r_[1][1] * d.y + r_[1][2] * d.z,
            r_[2][0] * d.x + r_[2][1] * d.y + r_[2][2] * d.z};
  }

  // (a * b) applies b first, then a.
  friend RigidTransform operator*(const RigidTransform& a, const RigidTransform& b) noexcept {
    RigidTransform c;
    for (std::size_t i = 0; i < 3; ++i) {
      for (std::size_t j = 0; j < 3; ++j) {
        c.r_[i][j] = a.r_[i][0] * b.r_[0][j] + a.r_[i][1] * b.r_[1][j] + a.r_[i][2] * b.r_[2][j];
      }
      c.t_[i] = a.r_[i][0] * b.t_[0] + a.r_[i][1] * b.t_[1] + a.r_[i][2] * b.t_[2] + a.t_[i];
    }
    return c;
  }

  RigidTransform inverse() const noexcept {
    RigidTransform inv;
    for (std::size_t i = 0; i < 3; ++i) {
      for (std::size_t j = 0; j < 3; ++j) inv.r_[i][j] = r_[j][i];
    }
    for (std::size_t i = 0; i < 3; ++i) {
      inv.t_[i] = -(inv.r_[i][0] * t_[0] + inv.r_[i][1] * t_[1] + inv.r_[i][2] * t_[2]);
    }
    return inv;
  }

 private:
  std::array<std::array<double, 3>, 3> r_{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  std::array<double, 3> t_{0, 0, 0};
};

}  // namespace talus::drivers
