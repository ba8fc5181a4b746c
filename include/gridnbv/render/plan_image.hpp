#pragma once
#include "gridnbv/core/image.hpp"
#include "gridnbv/grid/doors.hpp"
#include "gridnbv/planning/nbv.hpp"

namespace gridnbv {

// The quality layer as in Fig. 1b (brightness = quality, over the grid's attribute colours), with
// the robot (blue), the path (magenta), the chosen view and heading (red) and its simulated beams
// (green: to a known wall, orange: to the unknown).
ImageRgb render_plan(const NavGrid& grid, const std::vector<GridDoor>& doors, const NbvDecision& d,
                     const Pose2& robot, const NbvSettings& s, int px_per_cell = 2);

}  // namespace gridnbv
