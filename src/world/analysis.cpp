#include "gridnbv/world/analysis.hpp"

#include <cmath>
#include <numbers>

namespace gridnbv {

bool inside_solid(const TriangleMesh& m, const RayCaster& rc, const Vec3f& p) {
  int tri = -1;
  rc.cast_one(p, Vec3f(0, 0, 1), 1e4f, &tri);
  if (tri < 0) return false;
  const auto& f = m.triangles[tri];
  const Vec3f n = (m.vertices[f[1]] - m.vertices[f[0]]).cross(m.vertices[f[2]] - m.vertices[f[0]]);
  return n.z() > 0;
}

double estimate_floor_area_m2(const World& w, const RayCaster& rc, double cell_m, double probe_h) {
  const Bounds3 b = w.bounds();
  if (b.empty() || !(cell_m > 0)) return 0.0;
  const int nx = static_cast<int>(std::ceil(b.size().x() / cell_m));
  const int ny = static_cast<int>(std::ceil(b.size().y() / cell_m));
  // Doors and windows let a few rays out of a room; open ground lets most of them out.
  const float reach = static_cast<float>(b.size().norm() + 1.0);
  Vec3f ring[8];
  for (int k = 0; k < 8; ++k)
    ring[k] = Vec3f(std::cos(k * std::numbers::pi / 4), std::sin(k * std::numbers::pi / 4), 0);
  long count = 0;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const Vec3f o(static_cast<float>(b.min.x() + (i + 0.5) * cell_m),
                    static_cast<float>(b.min.y() + (j + 0.5) * cell_m),
                    static_cast<float>(w.floor_z_m + probe_h));
      int tri = -1;
      const float t = rc.cast_one(o, Vec3f(0, 0, -1), static_cast<float>(probe_h + 0.1), &tri);
      if (!(std::abs(t - probe_h) < 0.05) || tri < 0) continue;
      const auto& f = w.mesh.triangles[tri];
      const Vec3f n = (w.mesh.vertices[f[1]] - w.mesh.vertices[f[0]])
                          .cross(w.mesh.vertices[f[2]] - w.mesh.vertices[f[0]]);
      if (n.z() <= 0) continue;  // the bottom of a solid: the probe is inside it
      int hits = 0;
      for (const auto& d : ring) hits += std::isfinite(rc.cast_one(o, d, reach));
      count += hits >= 6;
    }
  return static_cast<double>(count) * cell_m * cell_m;
}

}  // namespace gridnbv
