#pragma once
#include <vector>

#include "gridnbv/core/point_cloud.hpp"

namespace gridnbv {

// Beyond the paper: a no-return (kept at max range along its beam, returned = 0) that ends below
// the floor level crossed it where no floor was: that cell was looked at and holds nothing to see
// (outside the building, beyond a window, a shaft). The crossing points (world xy) of the image's
// no-returns with the level 5 cm below floor_z_m, for NavGrid::mark_void; none from a sensor at
// or below that level.
std::vector<Vec2> floor_crossings(const PointCloud& sensor_cloud, const Iso3& T_world_sensor,
                                  double floor_z_m);

}  // namespace gridnbv
