#pragma once
#include <string>
#include <vector>

#include "gridnbv/grid/doors.hpp"
#include "gridnbv/io/image.hpp"

namespace gridnbv {

// One colour per attribute, with a legend (docs/grid.md); doors in green.
ImageRgb render_grid(const NavGrid& grid, const std::vector<GridDoor>& doors, int px_per_cell = 2);
// A ROS map_server map: DIR/NAME.pgm + DIR/NAME.yaml. Occupied: low obstacles, walls, steps;
// free: drivable ground; unknown: the rest (unexplored, or explored without a floor seen).
void write_ros_map(const NavGrid& grid, const std::string& yaml_path);

}  // namespace gridnbv
