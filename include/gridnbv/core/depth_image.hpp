#pragma once
#include "gridnbv/core/point_cloud.hpp"

namespace gridnbv {

// One RoSi depth image (Sec. I): `lines` 2D scan lines of `beams` beams each, organised so that
// point index = line * beams + beam. Points are in the sensor frame (x: heading, the rotation
// axis); every beam is present, no-returns at max range with returned = 0.
struct DepthImage {
  int lines = 0;
  int beams = 0;
  PointCloud cloud;                        // sensor frame, with line, beam, range_m and returned
  Iso3 T_world_sensor = Iso3::Identity();  // pose the image was taken from (as estimated)
  double stamp_s = 0.0;                    // start of the acquisition
  double duration_s = 0.0;
  double max_range_m = 0.0;

  std::size_t index(int line, int beam) const {
    return static_cast<std::size_t>(line) * beams + beam;
  }
  // The points in the world frame (by T_world_sensor), all fields kept.
  PointCloud world_cloud() const;
  // The share of beams without a reflection (room vs floor, Sec. IV).
  double no_return_share() const;
};

}  // namespace gridnbv
