#include "gridnbv/eval/trajectory_error.hpp"

#include <algorithm>
#include <cmath>

namespace gridnbv {

TrajectoryError trajectory_error(std::span<const Pose2> est, std::span<const Pose2> truth) {
  TrajectoryError t;
  t.poses = std::min(est.size(), truth.size());
  double se = 0, sa = 0;
  for (std::size_t i = 0; i < t.poses; ++i) {
    const double e = std::hypot(est[i].x - truth[i].x, est[i].y - truth[i].y);
    const double a = rad2deg(std::abs(wrap_angle(est[i].yaw - truth[i].yaw)));
    se += e * e, sa += a * a, t.max_error_m = std::max(t.max_error_m, e);
  }
  const double n = static_cast<double>(t.poses);
  t.ate_m = t.poses ? std::sqrt(se / n) : 0.0;
  t.ate_deg = t.poses ? std::sqrt(sa / n) : 0.0;
  return t;
}

}  // namespace gridnbv
