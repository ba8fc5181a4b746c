#pragma once
#include "gridnbv/core/image.hpp"
#include "gridnbv/grid/doors.hpp"
#include "gridnbv/planning/planner.hpp"

namespace gridnbv {

// The quality layer as in Fig. 1b (brightness = quality, over the grid's attribute colours), with
// the robot (blue), and of `plan` (if any): the path (magenta), the chosen view and heading (red)
// and its simulated beams as rated (green: to a known wall, orange: to the unknown).
ImageRgb render_plan(const NavGrid& grid, const std::vector<GridDoor>& doors, const ViewPlan* plan,
                     const Pose2& robot, int px_per_cell = 2);

}  // namespace gridnbv
