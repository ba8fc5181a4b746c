#pragma once
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace gridnbv {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Vec3f = Eigen::Vector3f;
using Iso3 = Eigen::Isometry3d;

constexpr double deg2rad(double deg) { return deg * std::numbers::pi / 180.0; }
constexpr double rad2deg(double rad) { return rad * 180.0 / std::numbers::pi; }

// Wraps an angle to (-pi, pi].
inline double wrap_angle(double a) {
  a = std::remainder(a, 2.0 * std::numbers::pi);
  return a <= -std::numbers::pi ? a + 2.0 * std::numbers::pi : a;
}

// A planar robot pose on the floor: position in meters, heading in radians.
struct Pose2 {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;
};

// T_world_base of a robot standing at `p` on a floor at height z.
inline Iso3 to_iso3(const Pose2& p, double z = 0.0) {
  Iso3 T = Iso3::Identity();
  T.translation() = Vec3(p.x, p.y, z);
  T.linear() = Eigen::AngleAxisd(p.yaw, Vec3::UnitZ()).toRotationMatrix();
  return T;
}

// Roll-pitch-yaw (radians, applied as Rz(yaw) * Ry(pitch) * Rx(roll), as in SDF and ROS).
inline Iso3 iso3_from_xyzrpy(double x, double y, double z, double roll, double pitch, double yaw) {
  Iso3 T = Iso3::Identity();
  T.translation() = Vec3(x, y, z);
  T.linear() = (Eigen::AngleAxisd(yaw, Vec3::UnitZ()) * Eigen::AngleAxisd(pitch, Vec3::UnitY()) *
                Eigen::AngleAxisd(roll, Vec3::UnitX()))
                   .toRotationMatrix();
  return T;
}

// The inverse of iso3_from_xyzrpy's rotation: (roll, pitch, yaw) in radians, pitch in
// [-pi/2, pi/2] (the tf / ROS convention).
inline Vec3 rpy_of(const Eigen::Matrix3d& R) {
  const double pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  if (std::abs(R(2, 0)) > 1.0 - 1e-12)  // gimbal lock: yaw and roll share one axis
    return Vec3(0.0, pitch, std::atan2(-R(0, 1), R(1, 1)));
  return Vec3(std::atan2(R(2, 1), R(2, 2)), pitch, std::atan2(R(1, 0), R(0, 0)));
}

// Axis-aligned bounds; empty until extended.
struct Bounds3 {
  Vec3 min = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 max = Vec3::Constant(-std::numeric_limits<double>::infinity());
  bool empty() const { return !(min.x() <= max.x()); }
  void extend(const Vec3& p) {
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
  }
  Vec3 size() const { return empty() ? Vec3::Zero() : Vec3(max - min); }
};

}  // namespace gridnbv
