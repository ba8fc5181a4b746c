#pragma once
// Hand-built grids for the planning tests: points laid out one per 5 cm cell.
#include "gridnbv/core/point_cloud.hpp"

namespace gridnbv::test {

// Floor points over [x0, x1) x [y0, y1).
inline void floor_area(PointCloud& c, double x0, double y0, double x1, double y1) {
  for (double x = x0 + 0.025; x < x1; x += 0.05)
    for (double y = y0 + 0.025; y < y1; y += 0.05) c.points.emplace_back(x, y, 0.0);
}
// A wall (floor to 2 m) over a rectangle of cells.
inline void wall(PointCloud& c, double x0, double y0, double x1, double y1) {
  for (double x = x0 + 0.025; x < x1; x += 0.05)
    for (double y = y0 + 0.025; y < y1; y += 0.05)
      for (double z : {0.0, 0.5, 1.5, 2.0}) c.points.emplace_back(x, y, z);
}

}  // namespace gridnbv::test
