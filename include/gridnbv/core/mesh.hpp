#pragma once
#include <vector>

#include "gridnbv/core/types.hpp"

namespace gridnbv {

// A triangle soup with outward-facing counter-clockwise winding (the normal points out of solids
// and up from floors), so signed distances can take their sign from it (Sec. V-A).
struct TriangleMesh {
  std::vector<Vec3f> vertices;
  std::vector<Eigen::Vector3i> triangles;

  std::size_t num_triangles() const { return triangles.size(); }
  bool empty() const { return triangles.empty(); }
  Bounds3 bounds() const;
  double surface_area() const;

  void add_triangle(const Vec3f& a, const Vec3f& b, const Vec3f& c);
  // A quad a-b-c-d (counter-clockwise seen from the side its normal points to).
  void add_quad(const Vec3f& a, const Vec3f& b, const Vec3f& c, const Vec3f& d);
  // A box [-half, half] mapped by T_world_box; all six faces point outward.
  void add_box(const Iso3& T_world_box, const Vec3& half_extent);
  // An axis-aligned box.
  void add_aabb(const Vec3& min, const Vec3& max);
  // A closed cylinder along the local z axis, centred at the origin of T_world_cyl.
  void add_cylinder(const Iso3& T_world_cyl, double radius, double length, int segments = 24);
  // `T` may scale (mesh unit scale); a mirroring transform keeps the winding outward.
  void append(const TriangleMesh& other, const Eigen::Affine3d& T = Eigen::Affine3d::Identity());
};

}  // namespace gridnbv
