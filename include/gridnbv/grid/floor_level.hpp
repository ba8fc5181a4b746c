#pragma once
#include <optional>
#include <vector>

#include "gridnbv/core/point_cloud.hpp"

namespace gridnbv {

// Where recorded clouds put the floor (a sensor-frame cloud given without the sensor's height
// puts it at minus that height): the lowest 10 cm layer holding at least `min_share_of_peak` of
// the fullest layer's returns (a table top can hold more than a floor seen at grazing angles),
// and in it and the layer above, the fullest 1 cm layer. The grid (Sec. II) reads heights against
// grid.floor_z_m, so a floor elsewhere makes the ground read as obstacles and steps.
struct FloorLevelSettings {
  double layer_m = 0.1;
  double fine_m = 0.01;
  double min_share_of_peak = 0.2;
  std::size_t min_points = 1000;  // fewer returns: no estimate
};
std::optional<double> estimate_floor_z(const std::vector<PointCloud>& world_clouds,
                                       const FloorLevelSettings& s = {});

}  // namespace gridnbv
