#pragma once
#include <span>
#include <vector>

#include "gridnbv/exploration/exploration_result.hpp"
#include "gridnbv/grid/doors.hpp"

namespace gridnbv {

// Why every door and every frontier of at least 1 m (20 cells) the mission leaves behind was left,
// seen from the robot at `robot`: a door crossed, failed, explored on both sides or unreachable; a
// frontier reachable (then `why_frontier_left`, the planner's reason), behind a step or cut off.
// What the planner cannot reach says why in metres: no way over known ground, a way narrower than
// `footprint_m` (the robot's radius and margin), or one the footprint fits through but the
// paths' clearance (grid.passage_radius_m) does not, and where it is narrowest.
// The 20 largest frontiers are listed, the rest counted.
std::vector<Leftover> explain_leftovers(const NavGrid& grid, const std::vector<GridDoor>& doors,
                                        const Pose2& robot, std::span<const Vec2> crossed_doors,
                                        std::span<const Vec2> failed_doors,
                                        const char* why_frontier_left, double footprint_m);

}  // namespace gridnbv
