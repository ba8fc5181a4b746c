#pragma once
// The type of the region the robot is in, by its shape (RegionTypeRule::kShape): the grid's
// explored free space segmented as a map is (docs/segmentation.md), and the robot's region read.
#include <optional>

#include "gridnbv/grid/nav_grid.hpp"
#include "gridnbv/segmentation/segment.hpp"

namespace gridnbv {

// Which cells are free: drivable ground (map.pgm's free cells), or every explored cell that is no
// obstacle (ground, or only ceiling or high obstacles seen there). After one ring the far floor
// is seen sparsely (a beam meets it at a grazing angle) and the ceiling above it densely.
enum class FreeCells { kGround, kExplored };

// The grid's free space as the segmentation reads it: walls, low obstacles and steps are never
// free, the unexplored is unknown. Row r is grid row r, or with flip_rows grid row
// height - 1 - r (map.pgm's order, y up).
FreeSpaceMap grid_free_space(const NavGrid& g, bool flip_rows = false,
                             FreeCells free = FreeCells::kGround);

// The region of the grid's segmentation (FreeCells::kExplored) holding p, or the nearest one
// within search_m (a robot on a door's threshold); nullopt when there is none. Only p's connected
// free area is segmented (the rest of the map may be cut off from it by unexplored space). Throws
// Error("segment", ...) as segment_free_space does.
std::optional<SegmentRegion> region_at(const NavGrid& g, const Vec2& p, const SegmentSettings& s,
                                       double search_m = 0.5);

}  // namespace gridnbv
