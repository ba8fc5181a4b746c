#pragma once
// Builds the navigation grid from clouds and writes its products (used by `grid` and `demo`).
#include <string>
#include <vector>

#include "gridnbv/config/config.hpp"
#include "gridnbv/grid/nav_grid.hpp"

namespace gridnbv::cli {

struct GridProducts {
  NavGrid grid;
  std::vector<GridDoor> doors;
};

// Writes DIR/grid.gnbv (layers), grid.png, map.pgm + map.yaml and grid.json (doors, regions and,
// when the clouds carry no-returns, the room/floor decision); prints a summary line.
GridProducts write_grid_products(const std::vector<PointCloud>& world_clouds, const Config& c,
                                 const std::string& dir);

}  // namespace gridnbv::cli
