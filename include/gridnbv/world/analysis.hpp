#pragma once
#include "gridnbv/world/ray_caster.hpp"
#include "gridnbv/world/world.hpp"

namespace gridnbv {

// Floor area of a world without room polygons (a mesh or SDF world), by probing a lattice of
// `cell_m` cells at `probe_height_m` above floor_z_m: a cell counts if the floor lies right below
// the probe, seen from above (not from inside a solid), and at least 6 of 8 horizontal rays
// meet a surface (the probe is enclosed, i.e. inside the building).
// Whether p lies inside a closed solid: the first surface straight above is then a top face seen
// from below. A downward ray alone cannot tell: from inside a wall it meets the wall's bottom face
// and the floor at the same distance. (A roof modelled as one upward face reads as a solid.)
bool inside_solid(const TriangleMesh& mesh, const RayCaster& caster, const Vec3f& p);
inline bool inside_solid(const World& world, const RayCaster& caster, const Vec3f& p) {
  return inside_solid(world.mesh, caster, p);
}

double estimate_floor_area_m2(const World& world, const RayCaster& caster, double cell_m = 0.1,
                              double probe_height_m = 0.5);

}  // namespace gridnbv
