#pragma once
#include "gridnbv/core/image.hpp"
#include "gridnbv/grid/doors.hpp"
#include "gridnbv/planning/planner.hpp"
#include "gridnbv/render/grid_image.hpp"

namespace gridnbv {

// The quality layer as in Fig. 1b (brightness = quality, over the grid's attribute colours), with
// the robot (blue), and of `plan` (if any): the path (magenta), the chosen view and heading (red)
// and its simulated beams as rated (green: to a known wall, orange: to the unknown).
// Only `window` is drawn (default: the whole grid).
ImageRgb render_plan(const NavGrid& grid, const std::vector<GridDoor>& doors, const ViewPlan* plan,
                     const Pose2& robot, int px_per_cell = 2, const CellWindow* window = nullptr);

}  // namespace gridnbv
