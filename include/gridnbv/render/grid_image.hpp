#pragma once
#include <vector>

#include "gridnbv/core/image.hpp"
#include "gridnbv/grid/doors.hpp"

namespace gridnbv {

// The legend strip to the right of the grid.
inline constexpr int kGridLegendWidthPx = 190;

// One colour per attribute, with a legend (docs/grid.md); doors in green.
ImageRgb render_grid(const NavGrid& grid, const std::vector<GridDoor>& doors, int px_per_cell = 2);

}  // namespace gridnbv
