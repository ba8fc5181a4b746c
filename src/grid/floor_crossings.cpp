#include "gridnbv/grid/floor_crossings.hpp"

namespace gridnbv {

std::vector<Vec2> floor_crossings(const PointCloud& cloud, const Iso3& T_world_sensor,
                                  double floor_z_m) {
  const Eigen::Isometry3f T = T_world_sensor.cast<float>();
  const Vec3f origin = T.translation();
  const float floor_z = static_cast<float>(floor_z_m) - 0.05f;
  std::vector<Vec2> out;
  if (!(origin.z() > floor_z)) return out;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (cloud.is_return(i)) continue;
    const Vec3f p = T * cloud.points[i];
    if (!(p.z() < floor_z)) continue;
    const float t = (floor_z - origin.z()) / (p.z() - origin.z());
    out.push_back((origin + t * (p - origin)).head<2>().cast<double>());
  }
  return out;
}

}  // namespace gridnbv
