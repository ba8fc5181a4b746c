#pragma once
// Hand-built grids for the planning tests: points laid out one per 5 cm cell.
#include "gridnbv/core/point_cloud.hpp"
#include "gridnbv/grid/nav_grid.hpp"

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

// A space `width_m` wide (y from 0), walled on the west and along both sides to x = 6, whose floor
// is known for x < 4 only: a room's or a corridor's unexplored east end.
inline NavGrid west_known(double width_m) {
  PointCloud c;
  floor_area(c, 0, 0, 4, width_m);
  wall(c, -0.2, -0.2, 6, 0);
  wall(c, -0.2, width_m, 6, width_m + 0.2);
  wall(c, -0.2, 0, 0, width_m);
  NavGrid g;
  g.insert(c);
  return g;
}

}  // namespace gridnbv::test
