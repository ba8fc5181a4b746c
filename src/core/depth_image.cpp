#include "gridnbv/core/depth_image.hpp"

namespace gridnbv {

PointCloud DepthImage::world_cloud() const {
  PointCloud c = cloud;
  c.transform(T_world_sensor);
  return c;
}

double DepthImage::no_return_share() const {
  if (cloud.empty()) return 0.0;
  return 1.0 - static_cast<double>(cloud.count_returns()) / static_cast<double>(cloud.size());
}

}  // namespace gridnbv
