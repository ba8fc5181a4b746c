#pragma once
#include <string>

#include "gridnbv/grid/nav_grid.hpp"

namespace gridnbv {

// A ROS map_server map: DIR/NAME.pgm + DIR/NAME.yaml. Occupied: low obstacles, walls, steps;
// free: drivable ground; unknown: the rest (unexplored, or explored without a floor seen).
void write_ros_map(const NavGrid& grid, const std::string& yaml_path);

}  // namespace gridnbv
