#pragma once
// What a world loader accepts before it allocates (docs/limits.md); config section `limits`.
#include <cstdint>
#include <string>

#include "gridnbv/core/mesh.hpp"

namespace gridnbv {

struct WorldLimits {
  // Side of the world's bounding box in x or y (a 1 km world holds every building we know; its
  // rasters at 5 cm are 4e8 cells). Coordinates also stay within +-10 km of the origin (float
  // points keep millimetres there).
  double max_extent_m = 1000.0;
  // Pixels of a floor-plan bitmap or map image (5000 x 5000: 250 m at 5 cm); the image's pixel
  // data is checked to be complete before it is decoded.
  std::uint64_t max_image_pixels = 25'000'000;
  // Models an SDF world may hold, with every <include> expanded.
  std::uint64_t max_sdf_models = 10'000;
  // Triangles an SDF world's meshes add up to (a building's model has 10^5 to 10^6).
  std::uint64_t max_mesh_triangles = 20'000'000;
  // Assimp reads each mesh file in a child process (core/isolated_call.hpp), killed beyond this
  // resident memory or time: a crash or a runaway allocation in the reader becomes an Error.
  std::uint64_t mesh_reader_memory_mb = 8192;
  double mesh_reader_timeout_s = 600.0;

  void validate() const;  // throws Error("config", "limits....")
};

// Error naming `source` if a vertex is not finite, or the bounds, lie beyond +-10 km, or span more
// than max_extent_m.
void check_world_extent(const TriangleMesh& mesh, const std::string& source, const WorldLimits& l);

// Map and plan resolutions gridnbv accepts, in metres a pixel.
inline constexpr double kMinResolutionM = 0.001, kMaxResolutionM = 10.0;

}  // namespace gridnbv
