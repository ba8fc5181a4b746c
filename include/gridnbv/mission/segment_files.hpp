#pragma once
// `gridnbv segment` and the mission's regions: maps in, segmentation files out
// (docs/segmentation.md).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "gridnbv/grid/nav_grid.hpp"
#include "gridnbv/segmentation/segment.hpp"
#include "gridnbv/world/floorplan.hpp"
#include "gridnbv/world/world.hpp"

namespace gridnbv {

// How a raster's cell (col, row), row 0 at the top, maps to metres: as ROS map_server
// (OccupancyPlan::cell_center).
struct RasterFrame {
  double cell_m = 0.05;
  Vec2 origin = Vec2::Zero();
  double yaw = 0.0;
  int height = 0;
  Vec2 to_metres(double col, double row) const;
};

// A map to segment: its free space, and what the other cells are (for the picture).
struct SegmentSource {
  std::string path;
  FreeSpaceMap map;
  RasterFrame frame;
  std::vector<std::uint8_t> occupied;  // per cell: 1 = obstacle, 0 = free or unknown
};

// With inside_only, free cells outside the plan's inside (if it has one) are not free.
SegmentSource segment_source_from_plan(const OccupancyPlan& plan, const std::string& path,
                                       bool inside_only = false, double seal_gaps_below_m = 1.0);
// Free: drivable ground, as map.pgm; rows flipped so that the raster is aligned with map.pgm.
SegmentSource segment_source_from_grid(const NavGrid& grid, const std::string& path);

struct SegmentInputOptions {
  double meters_per_pixel = 0.0;  // plain images: required
  // Plain images: darkness below this is free. The default takes only white (> 250 of 255) as
  // free, as the room segmentation benchmark does: grey furniture and unknown are not free.
  double free_thresh = 5.0 / 255.0;
  // Plans and map_server maps: when the map encloses free space (its inside, as the world loader
  // finds it: not connected to the border through gaps of at least seal_gaps_below_m), only that
  // is segmented; the free space around a building is not part of it.
  bool inside_only = true;
  double seal_gaps_below_m = 1.0;
};
// A ROS map_server YAML, a plan image (PNG, PGM, ...) or a mission's grid.gnbv; throws Error
// naming the file.
SegmentSource load_segment_source(const std::string& path, const SegmentInputOptions& o);

// Ground-truth rooms on the source's raster, per cell 1..N or 0: from the benchmark's image
// (white, > 250, 8-connected components; same size as the map) or from a world's room polygons.
std::vector<int> ground_truth_from_image(const std::string& path, const SegmentSource& src);
std::vector<int> ground_truth_from_rooms(const std::vector<Room>& rooms, const SegmentSource& src);

// segments.json: regions (id, type, area_m2, centroid_m, bbox_m, width_m, elongation,
// neighbours) and doors (center_m, width_m, regions), in the source's metres.
nlohmann::json segmentation_json(const Segmentation& seg, const RasterFrame& frame);
// DIR/NAME.png (16-bit labels), DIR/NAME.json and DIR/NAME_color.png; `extra` is merged into the
// JSON (e.g. an evaluation).
void write_segmentation(const std::string& dir, const std::string& name, const Segmentation& seg,
                        const SegmentSource& src, const nlohmann::json& extra = {});

}  // namespace gridnbv
