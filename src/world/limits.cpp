#include "gridnbv/world/limits.hpp"

#include <cmath>

#include "gridnbv/core/error.hpp"
#include "gridnbv/core/format.hpp"

namespace gridnbv {

namespace {
constexpr double kMaxCoordinateM = 1e4;
}

void WorldLimits::validate() const {
  if (!(max_extent_m > 0) || max_extent_m > 2 * kMaxCoordinateM)
    throw Error("config", "limits.max_extent_m: must lie in (0, 20000] m");
  if (max_image_pixels == 0) throw Error("config", "limits.max_image_pixels: must be > 0");
  if (max_sdf_models == 0) throw Error("config", "limits.max_sdf_models: must be > 0");
  if (max_mesh_triangles == 0) throw Error("config", "limits.max_mesh_triangles: must be > 0");
  if (max_mesh_triangles > 1'000'000'000)
    throw Error("config", "limits.max_mesh_triangles: at most 10^9");
  if (mesh_reader_memory_mb == 0 || mesh_reader_memory_mb > (1ull << 30))
    throw Error("config", "limits.mesh_reader_memory_mb: must lie in [1, 2^30]");
  if (!(mesh_reader_timeout_s > 0) || !(mesh_reader_timeout_s <= 86400))
    throw Error("config", "limits.mesh_reader_timeout_s: must lie in (0, 86400] s");
}

void check_world_extent(const TriangleMesh& mesh, const std::string& source, const WorldLimits& l) {
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
    if (!mesh.vertices[i].allFinite())
      throw Error(source, "vertex " + std::to_string(i) + " is not finite (a size or pose of " +
                              "1e39 or more?)");
  const Bounds3 b = mesh.bounds();
  if (b.empty()) return;
  if (b.min.head<2>().cwiseAbs().maxCoeff() > kMaxCoordinateM ||
      b.max.head<2>().cwiseAbs().maxCoeff() > kMaxCoordinateM ||
      std::max(std::abs(b.min.z()), std::abs(b.max.z())) > kMaxCoordinateM)
    throw Error(source, "the world reaches beyond +-10 km of its origin (x " + fmt_g(b.min.x(), 4) +
                            " to " + fmt_g(b.max.x(), 4) + " m, y " + fmt_g(b.min.y(), 4) + " to " +
                            fmt_g(b.max.y(), 4) + " m)");
  const Vec3 size = b.size();
  if (std::max(size.x(), size.y()) > l.max_extent_m)
    throw Error(source, "the world spans " + fmt_g(size.x(), 4) + " x " + fmt_g(size.y(), 4) +
                            " m, more than limits.max_extent_m (" + fmt_g(l.max_extent_m, 4) +
                            " m)");
}

}  // namespace gridnbv
