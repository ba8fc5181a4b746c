#pragma once
#include "gridnbv/core/image.hpp"
#include "gridnbv/eval/coverage.hpp"

namespace gridnbv {

// The reachable floor seen from above, one pixel per reference cell, x right and y up: explored
// in green, missed in red, the rest of the world grey (where an exploration fell short).
ImageRgb render_coverage(const CoverageReference& ref, const NavGrid& grid);

}  // namespace gridnbv
