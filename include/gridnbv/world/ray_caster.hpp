#pragma once
#include <cstddef>
#include <memory>

#include "gridnbv/core/mesh.hpp"
#include "gridnbv/core/types.hpp"

namespace gridnbv {

// Ray casting against a triangle mesh with Intel Embree 3. Thread-safe for concurrent casts once
// built; building takes a copy of the mesh.
class RayCaster {
 public:
  explicit RayCaster(const TriangleMesh& mesh);
  ~RayCaster();
  RayCaster(const RayCaster&) = delete;
  RayCaster& operator=(const RayCaster&) = delete;

  // Distance along each unit direction from `origin` to the first surface, or +infinity when
  // nothing lies within max_range_m. Rays go in packets of 16 (neighbouring directions should be
  // neighbours in `dirs` for coherence, as a depth image's beams are).
  void cast(const Vec3f& origin, const Vec3f* dirs, std::size_t n, float max_range_m,
            float* range_out) const;
  // One ray; also reports the triangle hit (-1 for none).
  float cast_one(const Vec3f& origin, const Vec3f& dir, float max_range_m,
                 int* triangle = nullptr) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gridnbv
