#include "gridnbv/world/ray_caster.hpp"

#include <embree3/rtcore.h>

#include <limits>

#include "gridnbv/core/error.hpp"
#include "world/embree_scene.hpp"

namespace gridnbv {

struct RayCaster::Impl {
  explicit Impl(const TriangleMesh& mesh) : embree(mesh, RTC_BUILD_QUALITY_HIGH) {}
  EmbreeScene embree;
};

RayCaster::RayCaster(const TriangleMesh& mesh) {
  if (mesh.empty()) throw Error("ray caster", "the mesh has no triangles");
  impl_ = std::make_unique<Impl>(mesh);
}

RayCaster::~RayCaster() = default;

void RayCaster::cast(const Vec3f& o, const Vec3f* dirs, std::size_t n, float max_range,
                     float* out) const {
  constexpr float inf = std::numeric_limits<float>::infinity();
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  alignas(64) RTCRayHit16 rh;
  alignas(64) int valid[16];
  for (std::size_t base = 0; base < n; base += 16) {
    const std::size_t m = std::min<std::size_t>(16, n - base);
    for (std::size_t k = 0; k < 16; ++k) {
      const bool on = k < m;
      valid[k] = on ? -1 : 0;
      const Vec3f& d = dirs[base + (on ? k : 0)];
      rh.ray.org_x[k] = o.x();
      rh.ray.org_y[k] = o.y();
      rh.ray.org_z[k] = o.z();
      rh.ray.dir_x[k] = d.x();
      rh.ray.dir_y[k] = d.y();
      rh.ray.dir_z[k] = d.z();
      rh.ray.tnear[k] = 0.0f;
      rh.ray.tfar[k] = max_range;
      rh.ray.mask[k] = 0xFFFFFFFFu;
      rh.ray.flags[k] = 0;
      rh.ray.time[k] = 0.0f;
      rh.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
    }
    rtcIntersect16(valid, impl_->embree.scene, &ctx, &rh);
    for (std::size_t k = 0; k < m; ++k)
      out[base + k] = rh.hit.geomID[k] == RTC_INVALID_GEOMETRY_ID ? inf : rh.ray.tfar[k];
  }
}

float RayCaster::cast_one(const Vec3f& o, const Vec3f& d, float max_range, int* triangle) const {
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  RTCRayHit rh{};
  rh.ray.org_x = o.x();
  rh.ray.org_y = o.y();
  rh.ray.org_z = o.z();
  rh.ray.dir_x = d.x();
  rh.ray.dir_y = d.y();
  rh.ray.dir_z = d.z();
  rh.ray.tnear = 0.0f;
  rh.ray.tfar = max_range;
  rh.ray.mask = 0xFFFFFFFFu;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(impl_->embree.scene, &ctx, &rh);
  const bool hit = rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
  if (triangle) *triangle = hit ? static_cast<int>(rh.hit.primID) : -1;
  return hit ? rh.ray.tfar : std::numeric_limits<float>::infinity();
}

}  // namespace gridnbv
