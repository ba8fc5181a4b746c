#pragma once
#include "gridnbv/core/depth_image.hpp"
#include "gridnbv/sensor/rosi.hpp"

namespace gridnbv {

// A depth image from a sensor-frame cloud of one RoSi rotation, as a real robot or a recording
// delivers it (Sec. I: lines about the heading axis x, beams within each line's plane):
// - a cloud that carries line and beam (gridnbv's own, or a driver that keeps them) is taken
//   beam by beam;
// - any other cloud is binned by the RoSi geometry: each point goes to the line and beam whose
//   direction is nearest; the nearest point wins a shared beam.
// Beams without a point, and points that are NaN, closer than min_range_m or beyond max_range_m,
// become no-returns at max range along the beam's direction. The image always has
// s.lines x s.beams_per_line beams. Throws Error(name, ...) when a line or beam field is out of
// range, or a point is infinite or NaN in only some coordinates.
DepthImage rosi_image_from_cloud(const PointCloud& sensor_points, const RosiSettings& s,
                                 const std::string& name);

}  // namespace gridnbv
