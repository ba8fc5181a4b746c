#pragma once
#include <cmath>
#include <span>
#include <string>
#include <vector>

#include "gridnbv/core/depth_image.hpp"
#include "gridnbv/core/enum_names.hpp"
#include "gridnbv/core/region_type.hpp"
#include "gridnbv/grid/doors.hpp"

namespace gridnbv {

// Room vs floor (Sec. IV): a high share of no-return beams in the FastRoomScan images means a
// corridor longer than the scanner's range (a "floor").

// How the explorer types the region it enters: by the paper's no-return share of the
// FastRoomScan ring, or, beyond the paper, by the shape of the region the segmentation cuts from
// the grid after the ring (corridor, hall or room: docs/segmentation.md). The no-return share
// depends on the scanner's range: a room longer than it reads as a floor.
enum class RegionTypeRule { kShape, kNoReturns };

inline std::span<const EnumName<RegionTypeRule>> names_of(RegionTypeRule) {
  static constexpr EnumName<RegionTypeRule> kNames[] = {{RegionTypeRule::kShape, "shape"},
                                                        {RegionTypeRule::kNoReturns, "no_returns"}};
  return kNames;
}
inline const char* to_string(RegionTypeRule r) { return enum_name(r); }

struct RegionTypeSettings {
  RegionTypeRule rule = RegionTypeRule::kShape;
  double floor_no_return_share = 0.01;  // rule no_returns: above this share of no-returns, a floor
};

struct RegionTypeResult {
  RegionType type = RegionType::kRoom;
  double no_return_share = 0.0;
  std::size_t beams = 0;
};

RegionTypeResult classify_region_type(std::span<const DepthImage> images,
                                      const RegionTypeSettings& s = {});

// Beyond the paper: the explored grid cut into regions bounded by walls and doors, so the explorer
// knows which region it is in. Cells: explored, not walls, not inside a door's opening;
// 4-connected.
struct Region {
  int id = 0;
  std::size_t cells = 0;
  double area_m2 = 0.0;
  Vec2 centroid = Vec2::Zero();
  std::vector<int> doors;  // indices into the doors given
};

struct RegionMap {
  int width = 0, height = 0;
  Vec2 origin = Vec2::Zero();  // the grid's, when it was segmented
  double cell_m = 0.05;
  std::vector<int> label;  // per grid cell: region id, or -1
  std::vector<Region> regions;
  int at(int ix, int iy) const { return label[static_cast<std::size_t>(iy) * width + ix]; }
  // The region at world point p (-1 outside the segmented grid), also after the grid has grown.
  int at_point(const Vec2& p) const {
    const int ix = static_cast<int>(std::floor((p.x() - origin.x()) / cell_m));
    const int iy = static_cast<int>(std::floor((p.y() - origin.y()) / cell_m));
    return ix >= 0 && iy >= 0 && ix < width && iy < height ? at(ix, iy) : -1;
  }
};

// Regions smaller than min_area_m2 are left unlabelled (specks behind furniture).
RegionMap segment_regions(const NavGrid& grid, const std::vector<GridDoor>& doors,
                          double min_area_m2 = 0.5);

// The region of cell (ix, iy), or else of the nearest labelled cell within max_cells (a robot
// that stopped at the edge of a doorway stands on the door's barrier, unlabelled, but belongs to
// the side it is on); -1 if none. Ties go to the lowest y, then x.
int region_near(const RegionMap& m, int ix, int iy, int max_cells);

}  // namespace gridnbv
