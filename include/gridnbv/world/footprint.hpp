#pragma once
// The building's footprint in a mesh or SDF world: the area its walls enclose, found as for floor
// plans (docs/world-format.md, "Meshes and Gazebo worlds").
#include <cstdint>
#include <optional>
#include <vector>

#include "gridnbv/core/enum_names.hpp"
#include "gridnbv/core/mesh.hpp"
#include "gridnbv/world/floorplan.hpp"
#include "gridnbv/world/world.hpp"

namespace gridnbv {

// Where a ground plane (Fuel's or model://ground_plane, or an SDF <plane> under everything) puts
// floor: under the building's footprint only, or everywhere (the plane as Gazebo has it).
enum class GroundPlane { kFootprint, kEverywhere };
inline std::span<const EnumName<GroundPlane>> names_of(GroundPlane) {
  static constexpr EnumName<GroundPlane> kNames[] = {{GroundPlane::kFootprint, "footprint"},
                                                     {GroundPlane::kEverywhere, "everywhere"}};
  return kNames;
}

struct FootprintSettings {
  double cell_m = 0.05;
  // Surfaces from this high above the floor up to obstacle_high_m bound the building: thresholds
  // and carpets below, lintels and shelves above do not close a doorway.
  double obstacle_low_m = 0.1;
  double obstacle_high_m = 1.8;
  double seal_gaps_below_m = 1.0;     // narrower gaps (a door) do not join inside and outside
  double under_walls_m = 0.3;         // the floor reaches this far under the walls bounding it
  double min_part_m2 = 1.0;           // smaller enclosed parts are no inside
  std::size_t max_cells = 8'000'000;  // a larger extent gets coarser cells
};

struct Footprint {
  OccupancyPlan plan;                // occupied: the mesh has a surface between low and high
  std::vector<std::uint8_t> inside;  // free cells enclosed by walls (as plan_inside)
  std::vector<std::uint8_t> under;   // inside, and the walls next to it: where a floor goes
  double inside_area_m2 = 0.0;
  std::optional<Vec2> start;  // the inside cell of its largest part farthest from any wall
  bool encloses() const { return inside_area_m2 > 0.0; }
};

// The main floor's height: the lowest level within 0.5 m of the mesh's lowest point whose upward
// faces add up to at least 1 m2 and a fifth of the largest level's (2 cm bins; a floor slab's top,
// not its bottom), else the lowest point (walls without floor: not their tops).
double floor_level(const TriangleMesh& mesh);

class RayCaster;
// `caster` over `mesh` tells enclosed cells inside a closed solid (a wall's core) from rooms.
Footprint mesh_footprint(const TriangleMesh& mesh, const RayCaster& caster, double floor_z_m,
                         const FootprintSettings& s = {});

// Share of the footprint's inside with a floor at floor_z_m (+- 0.1 m) under it, probed on a
// 0.2 m lattice (1 when no lattice point falls inside).
double floored_fraction(const Footprint& fp, const TriangleMesh& mesh, const RayCaster& rc,
                        double floor_z_m);

struct MeshFloorSettings {
  GroundPlane ground_plane = GroundPlane::kFootprint;
  // A mesh whose floor covers less than half of what its walls enclose gets a floor there (with
  // a warning); false: such a mesh is refused.
  bool add_missing_floor = true;
  FootprintSettings footprint;
};

// The floor of a loaded mesh or SDF world: a ground plane at ground_plane_z floors the footprint
// (or everything); a mesh without floor gets one (or an Error naming `source`). Sets floor_z_m,
// and where the footprint encloses an area the start, and the inside and floor area when the
// floor was made here.
void settle_mesh_floor(World& world, std::optional<double> ground_plane_z,
                       const MeshFloorSettings& s, const std::string& source);

}  // namespace gridnbv
