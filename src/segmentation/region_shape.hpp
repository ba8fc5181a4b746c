#pragma once
// Internal: what segment_free_space does after the flood.
#include <vector>

#include "gridnbv/segmentation/segment.hpp"

namespace gridnbv {

// Where two basins met and were kept apart.
struct DoorContact {
  Vec2 cell = Vec2::Zero();  // (col, row)
  float clearance = 0.0f;    // cells, at the contact: half the gap plus half a cell
  int a = 0, b = 0;          // the basins', or after numbering the regions' labels
};

// Merges regions below the minimum area, numbers them 1..N, groups the contacts into doors and
// gives every region its statistics and type.
Segmentation finish_segmentation(const FreeSpaceMap& m, std::vector<int> label, int count,
                                 const std::vector<DoorContact>& contacts,
                                 const SegmentSettings& s);

// The region's width (largest inscribed circle's diameter, m) and elongation (area / width²),
// with holes in it (furniture standing free, also with an unseen shadow) filled; the circle,
// centred in the region and within its bounding box, may reach into unknown cells (m.unknown).
struct RegionShape {
  double width_m = 0.0, elongation = 0.0, filled_area_m2 = 0.0;
};
RegionShape region_shape(const FreeSpaceMap& m, const std::vector<int>& label,
                         const SegmentRegion& r);

}  // namespace gridnbv
