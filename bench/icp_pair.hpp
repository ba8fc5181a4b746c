#pragma once
// A pair of simulated builtin:lab depth images a known motion apart, for ICP benchmarks and tests.
#include <utility>

#include "gridnbv/sensor/rosi.hpp"
#include "gridnbv/world/load.hpp"

namespace gridnbv::bench {

struct IcpPair {
  PointCloud source, target;  // each in its own sensor frame
  Iso3 T_target_source;       // the truth
};

// The target at the lab's start, the source `dist_m` ahead and turned by `yaw_deg`.
inline IcpPair make_lab_pair(double dist_m, double yaw_deg, std::uint64_t seed = 1) {
  const World w = load_world("builtin:lab");
  const RayCaster rc(w.mesh);
  const RosiScanner sc;
  const Pose2 a = *w.start;
  const Pose2 b{a.x + dist_m * std::cos(a.yaw), a.y + dist_m * std::sin(a.yaw),
                a.yaw + deg2rad(yaw_deg)};
  const Iso3 Ta = sc.sensor_pose(a), Tb = sc.sensor_pose(b);
  return {sc.scan(rc, Tb, seed).cloud, sc.scan(rc, Ta, seed + 1).cloud, Ta.inverse() * Tb};
}

// Translation (m) and rotation (deg) between an estimate and the truth.
inline std::pair<double, double> pose_error(const Iso3& est, const Iso3& truth) {
  const Iso3 e = truth.inverse() * est;
  return {e.translation().norm(), rad2deg(Eigen::AngleAxisd(e.linear()).angle())};
}

}  // namespace gridnbv::bench
