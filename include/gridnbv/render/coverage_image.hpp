#pragma once
#include "gridnbv/core/image.hpp"
#include "gridnbv/eval/coverage.hpp"

namespace gridnbv {

// The reachable floor seen from above, x right and y up, at a whole number of pixels per
// reference cell: explored in green, missed in red, the rest of the world grey (where an
// exploration fell short); above it the floor and wall coverage (`wall_share`), the missed area,
// a legend and a scale bar.
ImageRgb render_coverage(const CoverageReference& ref, const NavGrid& grid, double wall_share);

}  // namespace gridnbv
