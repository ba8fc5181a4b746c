#pragma once
#include <memory>
#include <vector>

#include "gridnbv/core/mesh.hpp"
#include "gridnbv/core/point_cloud.hpp"

namespace gridnbv {

// Signed Euclidean distance from points to the nearest triangle of a mesh (Sec. V-A): positive on
// the side a triangle's outward normal points to (in front of a wall, above a floor), negative
// behind it. The nearest triangle is found with Embree point queries (a BVH closest-point search).
// Where several triangles are equally near (a point beyond an edge or a corner), the sign comes
// from the one whose normal is best aligned with the offset. Thread-safe once built.
class SurfaceDistance {
 public:
  explicit SurfaceDistance(const TriangleMesh& mesh);
  ~SurfaceDistance();
  SurfaceDistance(const SurfaceDistance&) = delete;
  SurfaceDistance& operator=(const SurfaceDistance&) = delete;

  // The signed distance of p; `triangle` (if given) receives the nearest triangle's index.
  double signed_distance(const Vec3f& p, int* triangle = nullptr) const;
  // One signed distance per point, over `threads` threads (0: all).
  std::vector<float> signed_distances(const std::vector<Vec3f>& points, int threads = 0) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gridnbv
