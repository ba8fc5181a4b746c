#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "gridnbv/core/enum_names.hpp"
#include "gridnbv/core/raster_openings.hpp"
#include "gridnbv/world/limits.hpp"
#include "gridnbv/world/world.hpp"

namespace gridnbv {

// What a plan's unknown cells become (map_server's 205, a bitmap's grey), and with them free cells
// cut off from the main free area (laser streaks beyond a wall, specks, the outside of a closed
// building): solid (extruded like walls: the simulated robot stays in the building that was
// mapped), void (no floor and no ceiling: no ray returns from there and no robot drives there), or
// free (open floor, as the map was drawn).
enum class UnknownCells { kSolid, kVoid, kFree };

inline std::span<const EnumName<UnknownCells>> names_of(UnknownCells) {
  static constexpr EnumName<UnknownCells> kNames[] = {{UnknownCells::kSolid, "solid"},
                                                      {UnknownCells::kVoid, "void"},
                                                      {UnknownCells::kFree, "free"}};
  return kNames;
}
inline const char* to_string(UnknownCells u) { return enum_name(u); }

// How a 2D plan becomes a 3D world (docs/world-format.md, "Floor plans").
struct FloorPlanSettings {
  double meters_per_pixel = 0.0;  // plain bitmaps: required (> 0); ROS maps take theirs from YAML
  double wall_height_m = 2.6;
  double ceiling_height_m = 2.6;      // 0: no ceiling
  double door_height_m = 2.0;         // lintel height put over door-wide gaps
  double door_min_width_m = 0.6;      // a gap narrower than this is no door (and gets no lintel)
  double door_max_width_m = 1.4;      // a gap wider than this is an open passage, not a door
  double max_wall_thickness_m = 0.5;  // a door gap is at most this deep
  // A door's sides are each this much wider than it (ragged walls of a narrow corridor make no
  // door) and meet within door_separation_radius_m of it only through it (a gap beside a
  // cupboard is no door). core/raster_openings.hpp.
  double door_side_margin_m = 0.3;
  double door_separation_radius_m = 2.0;
  // Inside vs outside: gaps in walls narrower than this (broken walls in SLAM maps) do not
  // connect the building's inside to the free space around it. 0: every gap connects.
  double seal_gaps_below_m = 1.0;
  // The building: the largest part the walls enclose once openings narrower than this are closed
  // (a wide entrance, a corridor cut off at the plan's edge) is inside too. 0 (or at most
  // seal_gaps_below_m): no such part.
  double entrances_below_m = 3.0;
  UnknownCells unknown = UnknownCells::kSolid;
  // Plain bitmaps: darkness p = (255 - gray) / 255 (inverted when negate); p > occupied: wall,
  // p < free: free, else unknown. The defaults are map_server's.
  double occupied_thresh = 0.65;
  double free_thresh = 0.196;
  bool negate = false;

  OpeningSettings door_openings() const;
};

// A classified plan: row 0 is the image's top row; cell (col, row) has its centre at
// origin + R(yaw) * ((col + 0.5) * res, (height - row - 0.5) * res), as in ROS map_server.
struct OccupancyPlan {
  enum Cell : std::uint8_t { kFree = 0, kOccupied = 1, kUnknown = 2 };
  int width = 0;
  int height = 0;
  double resolution_m = 0.05;
  Vec2 origin = Vec2::Zero();
  double origin_yaw = 0.0;
  std::vector<std::uint8_t> cells;

  std::uint8_t at(int col, int row) const {
    return cells[static_cast<std::size_t>(row) * width + col];
  }
  Vec2 cell_center(double col, double row) const;
};

// Reads an image (PNG, PGM, BMP, ...) and classifies it; throws Error naming the file.
OccupancyPlan read_plan_image(const std::string& path, const FloorPlanSettings& s,
                              const WorldLimits& limits = {});
// Reads a ROS map_server YAML (image, resolution, origin, negate, occupied_thresh, free_thresh,
// mode) and its image.
OccupancyPlan read_ros_map(const std::string& yaml_path, FloorPlanSettings s,
                           const WorldLimits& limits = {});
// Extrudes occupied cells to walls (diagonal pixel gaps closed first so rays cannot leak), puts a
// lintel over door-wide gaps and reports them as doors, adds floor and ceiling. Free cells not
// connected to the plan's border (through gaps of at least seal_gaps_below_m) are the building's
// inside: they give floor_area_m2 and the start (the inside cell farthest from any wall; ties:
// lowest row, then column).
// The building's inside as build_plan_world finds it: per cell 1 for free cells not connected to
// the plan's border through gaps of at least seal_gaps_below_m, and the largest part enclosed
// once openings narrower than entrances_below_m are closed.
std::vector<std::uint8_t> plan_inside(const OccupancyPlan& plan, double seal_gaps_below_m,
                                      double entrances_below_m = 0.0);
// The cell of the largest 4-connected part of `inside` farthest from any wall (wall_dist: a
// distance raster, core/raster_distance.hpp; ties: raster order), or none if nothing is inside.
std::optional<std::size_t> plan_start_cell(const std::vector<std::uint8_t>& inside,
                                           const std::vector<int>& wall_dist, int width,
                                           int height);
// Upward quads at height z over the set cells of `mask` (one per cell of `plan`).
void add_plan_floor(TriangleMesh& mesh, const OccupancyPlan& plan,
                    const std::vector<std::uint8_t>& mask, double z);
World build_plan_world(const OccupancyPlan& plan, const FloorPlanSettings& s,
                       const std::string& name);

}  // namespace gridnbv
