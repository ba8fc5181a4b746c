#pragma once
// Rooms, corridors, halls and doors read off a map of free space (Sec. IV's rooms and floors;
// docs/segmentation.md). Works on any raster: a map_server map, a plan image, a mission's grid.
#include <cstdint>
#include <vector>

#include "gridnbv/core/raster_components.hpp"
#include "gridnbv/core/region_type.hpp"
#include "gridnbv/core/types.hpp"

namespace gridnbv {

// Free space on a raster: row-major, width x height cells of cell_m; free[i] = 1 for free space.
// Everything else (walls, furniture, unknown) is an obstacle. Pixel coordinates (col, row) are
// the raster's own; callers map them to metres.
struct FreeSpaceMap {
  int width = 0, height = 0;
  double cell_m = 0.05;
  std::vector<std::uint8_t> free;
  // Optional, as free: 1 = not seen (neither free nor an obstacle). A region's width is then
  // measured between obstacles only, not to the edge of what has been seen (a room half seen,
  // shadowed by its furniture, is not a narrow corridor). Empty: everything not free bounds it.
  std::vector<std::uint8_t> unknown;
};

struct SegmentSettings {
  // A narrowing is a door when it is at most this wide (the free gap, m) ...
  double door_max_width_m = 1.5;
  // ... and its half-width is at most this share of the inscribed radius of the narrower of the
  // two areas it joins (a real door is much narrower than the rooms on both sides; a corridor's
  // narrowing or a gap between furniture is not).
  double door_max_width_share = 0.6;
  // A wider narrowing, up to passage_max_width_m, still parts two areas when its half-width is
  // at most passage_max_width_share of the larger one's inscribed radius (a corridor opening
  // into a hall).
  double passage_max_width_m = 2.5;
  double passage_max_width_share = 0.45;
  // Obstacles standing free, no larger than this (m²), do not cut regions (legs, columns).
  double clutter_max_area_m2 = 0.25;
  // Narrower gaps (a slit between two wall ends, a chair's legs) are not doors but walls.
  double door_min_width_m = 0.4;
  // A region smaller than this joins the neighbour it shares the longest border with.
  double min_region_area_m2 = 1.5;
  // Label only the largest connected free area (the building; specks and the outside get 0).
  bool largest_component_only = true;
  // Region types (the rules in docs/segmentation.md).
  double corridor_max_width_m = 3.0;     // the widest part (inscribed circle) of a corridor
  double corridor_min_elongation = 3.0;  // area / width² of a corridor
  // A hall: not a corridor, at least this large, with doors to at least hall_min_neighbours
  // regions (a room, however large, is mostly a dead end).
  double hall_min_area_m2 = 40.0;
  int hall_min_neighbours = 3;

  void validate() const;  // throws Error("segment", ...) naming the bad setting
};

struct SegmentRegion {
  int id = 0;  // 1..N, the label in Segmentation::label
  RegionType type = RegionType::kRoom;
  std::size_t cells = 0;
  double area_m2 = 0.0;
  Vec2 centroid_px = Vec2::Zero();                         // (col, row) of the mean cell centre
  int min_col = 0, min_row = 0, max_col = 0, max_row = 0;  // bounding box, inclusive
  double width_m = 0.0;     // diameter of the largest inscribed circle (holes filled; the unknown
                            // is no bound, FreeSpaceMap::unknown)
  double elongation = 0.0;  // area / width²
  std::vector<int> neighbours;  // ids of the regions it has a door to
};

struct SegmentDoor {
  Vec2 center_px = Vec2::Zero();   // (col, row)
  double width_m = 0.0;            // the free gap
  int region_a = 0, region_b = 0;  // ids, region_a < region_b
};

struct Segmentation {
  int width = 0, height = 0;
  double cell_m = 0.05;
  std::vector<std::uint16_t> label;    // per cell: 0 = not free space (or not labelled), else id
  std::vector<SegmentRegion> regions;  // regions[k].id == k + 1
  std::vector<SegmentDoor> doors;
  std::uint16_t at(int col, int row) const {
    return label[static_cast<std::size_t>(row) * width + col];
  }
};

// The cell sizes segment_free_space accepts (m): a plan at 0.1 mm a pixel or 10 m a pixel is a
// wrong scale, not a map.
inline constexpr double kMinCellM = 1e-3, kMaxCellM = 10.0;

// Watershed of the free space's distance transform, cut only at narrowings that are doors
// (SegmentSettings), then small regions merged and every region typed.
Segmentation segment_free_space(const FreeSpaceMap& map, const SegmentSettings& s = {});

// The room segmentation benchmark's per-room figures (Bormann et al., ICRA 2016): recall = mean
// over ground-truth rooms of the share covered by the segment overlapping it most; precision =
// mean over segments of the share covered by the room overlapping it most. Rooms and segments of
// at most min_cells cells are left out (the benchmark's 100 pixels).
struct SegmentationScore {
  double recall = 0.0, precision = 0.0;
  int rooms = 0, segments = 0;
};
SegmentationScore score_segmentation(const std::vector<std::uint16_t>& segments,
                                     const std::vector<int>& truth, std::size_t min_cells = 100);

// Doors found against known doors (metres): a found door matches an unmatched known one within
// tolerance_m of its centre, nearest pairs first.
struct DoorScore {
  double precision = 0.0, recall = 0.0;
  int found = 0, truth = 0, matched = 0;
};
DoorScore score_doors(const std::vector<Vec2>& found, const std::vector<Vec2>& truth,
                      double tolerance_m = 0.3);

// Ground-truth rooms of the benchmark are the 8-connected components of its free cells (it draws
// black lines across doorways): label_components (core/raster_components.hpp).

}  // namespace gridnbv
