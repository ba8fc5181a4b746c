#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "gridnbv/core/mesh.hpp"
#include "gridnbv/core/region_type.hpp"
#include "gridnbv/core/types.hpp"

namespace gridnbv {

// A named floor polygon of the ground truth (counter-clockwise or clockwise, not self-crossing).
struct Room {
  std::string name;
  RegionType type = RegionType::kRoom;  // a room or a floor (a corridor, Sec. IV)
  std::vector<Vec2> polygon;
  double area_m2() const;
  bool contains(const Vec2& p) const;
};

// A door opening of the ground truth: centre on the wall's centre line, the wall's normal, the
// clear width, and the height of the lintel above the floor (== wall height: no lintel).
struct Door {
  Vec2 center = Vec2::Zero();
  Vec2 normal = Vec2::UnitX();
  double width_m = 0.0;
  double height_m = 0.0;
  bool has_lintel = true;
};

// Where a floor plan's building is (its inside, docs/world-format.md): cell (col, row) of a
// raster with origin, rotation and resolution, as OccupancyPlan; empty for other worlds.
struct InsideMask {
  int width = 0, height = 0;
  double resolution_m = 0.05, origin_yaw = 0.0;
  Vec2 origin = Vec2::Zero();
  std::vector<std::uint8_t> inside;  // row 0 at the top, as the image
  bool empty() const { return inside.empty(); }
  // True where the mask says inside (or there is no mask).
  bool contains(const Vec2& p) const;
};

// The ground truth a simulated mission runs in: the surface as triangles plus what is known of its
// meaning. Worlds come from loaders (load_world), never from the algorithms.
struct World {
  std::string name;
  TriangleMesh mesh;
  std::vector<Room> rooms;
  std::vector<Door> doors;
  std::optional<Pose2> start;
  double floor_z_m = 0.0;  // level of the main floor
  // Floor area inside the building; from the rooms where known, else estimated by the loader
  // (floor plans: free cells not connected to the border). NaN if unknown.
  double floor_area_m2 = std::numeric_limits<double>::quiet_NaN();
  InsideMask inside;                  // floor plans: the building's inside
  std::vector<std::string> notes;     // what a loader skipped or assumed, for the CLI to show
  std::vector<std::string> warnings;  // what a loader made up and a user should know about

  Bounds3 bounds() const { return mesh.bounds(); }
  // The room whose polygon holds p, or nullptr.
  const Room* room_at(const Vec2& p) const;
};

}  // namespace gridnbv
