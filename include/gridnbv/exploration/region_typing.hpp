#pragma once
// The type of the region the robot is in, by its shape (RegionTypeRule::kShape): the grid's
// explored free space segmented as a map is (docs/segmentation.md), and the robot's region read.
#include <optional>

#include "gridnbv/grid/nav_grid.hpp"
#include "gridnbv/segmentation/segment.hpp"

namespace gridnbv {

// The grid's free space as the segmentation reads it: drivable ground (map.pgm's free cells) is
// free, walls, obstacles, steps and the unexplored are not. Row r is grid row r, or with
// flip_rows grid row height - 1 - r (map.pgm's order, y up).
FreeSpaceMap grid_free_space(const NavGrid& g, bool flip_rows = false);

// The region of the grid's segmentation holding p, or the nearest one within search_m (a robot
// on a door's threshold); nullopt when there is none. Only p's connected free area is segmented
// as a whole: the rest of the map may be cut off by unexplored space.
std::optional<SegmentRegion> region_at(const NavGrid& g, const Vec2& p, const SegmentSettings& s,
                                       double search_m = 0.5);

}  // namespace gridnbv
