#pragma once
#include <cstdint>
#include <vector>

#include "gridnbv/core/image.hpp"
#include "gridnbv/segmentation/segment.hpp"

namespace gridnbv {

// Regions in colours by type (rooms warm, corridors blue, halls green; the shade differs from
// region to region), obstacles black, other cells grey, each door a red disc as wide as the door,
// each region's id at its centroid. Same size as the raster.
ImageRgb render_segmentation(const Segmentation& seg, const std::vector<std::uint8_t>& occupied);

}  // namespace gridnbv
