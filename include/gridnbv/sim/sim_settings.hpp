#pragma once
#include <cstdint>

namespace gridnbv {

struct SimSettings {
  double speed_m_s = 0.5;         // driving speed (the paper's platform: at most 1.5 m/s)
  double turn_rate_deg_s = 45.0;  // turning in place
  double robot_radius_m = 0.25;   // footprint for the collision check against the ground truth
  double robot_height_m = 1.0;
  double step_tolerance_m = 0.05;  // the floor under the robot may change by this much
  // Odometry error: distance scale error (share of the distance), heading drift per metre and
  // heading scale error per radian turned; Gaussian per move, seeded.
  double odom_distance_sigma = 0.005;
  double odom_yaw_drift_deg_per_m = 0.2;
  double odom_yaw_sigma_per_rad = 0.005;
  std::uint64_t seed = 1;

  void validate() const;  // throws Error("sim", ...)
};

}  // namespace gridnbv
