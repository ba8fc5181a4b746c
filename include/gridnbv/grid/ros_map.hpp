#pragma once
#include <string>

#include "gridnbv/grid/nav_grid.hpp"

namespace gridnbv {

// How a cell shows in a map: occupied (low obstacles, walls, steps), free (ground), unknown (the
// rest: unexplored, or explored without a floor seen).
enum class MapCellClass { kFree, kOccupied, kUnknown };
inline MapCellClass map_cell_class(const GridCell& c) {
  if (c.flags & (kLowObstacle | kWall | kStep)) return MapCellClass::kOccupied;
  return (c.flags & kGround) ? MapCellClass::kFree : MapCellClass::kUnknown;
}

// A ROS map_server map: DIR/NAME.pgm + DIR/NAME.yaml. Occupied: low obstacles, walls, steps;
// free: drivable ground; unknown: the rest (unexplored, or explored without a floor seen).
void write_ros_map(const NavGrid& grid, const std::string& yaml_path);

}  // namespace gridnbv
