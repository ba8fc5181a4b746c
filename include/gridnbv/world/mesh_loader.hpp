#pragma once
#include <string>
#include <vector>

#include "gridnbv/core/enum_names.hpp"
#include "gridnbv/world/footprint.hpp"
#include "gridnbv/world/limits.hpp"
#include "gridnbv/world/world.hpp"

namespace gridnbv {

// The up axis of a mesh file: z (as in ROS and Gazebo) or y (common in OBJ; turned z-up).
enum class UpAxis { kZ, kY };
inline std::span<const EnumName<UpAxis>> names_of(UpAxis) {
  static constexpr EnumName<UpAxis> kNames[] = {{UpAxis::kZ, "z"}, {UpAxis::kY, "y"}};
  return kNames;
}

struct MeshLoadSettings {
  double unit_scale = 1.0;  // multiplies every coordinate (e.g. 0.001 for a model in mm)
  UpAxis up_axis = UpAxis::kZ;
  // Extra folders to resolve model:// URIs in SDF worlds; GAZEBO_MODEL_PATH, GZ_SIM_RESOURCE_PATH
  // and the world file's ../models, models and own folder are searched after these.
  std::vector<std::string> model_paths;
  // SDF worlds: models (and meshes) that cannot be found are skipped with a warning instead of
  // refusing the world. Lights (model://sun) are always skipped.
  bool skip_missing_models = false;
  MeshFloorSettings floor;  // ground planes and meshes without floor (world/footprint.hpp)
};

// Any format Assimp reads (OBJ, PLY, STL, DAE, ...); throws Error naming the file. Collada units
// are applied; Collada's up-axis tag is not (Gazebo ignores it too), `up_axis` decides. Assimp
// reads in a child process within limits.mesh_reader_memory_mb and mesh_reader_timeout_s.
TriangleMesh load_mesh_file(const std::string& path, const MeshLoadSettings& s,
                            const WorldLimits& limits = {});
// A mesh file as a world; without floor under its walls it gets one (settle_mesh_floor).
World load_mesh_world(const std::string& path, const MeshLoadSettings& s,
                      const WorldLimits& limits = {});
// A Gazebo SDF world or model built of boxes, cylinders, spheres, planes and meshes (their
// collision geometry). Models from the network (fuel URIs) are skipped with a note; a ground
// plane (Fuel's, model://ground_plane, a <plane> under everything) floors the building's
// footprint (settle_mesh_floor). Models that cannot be found are listed together in one Error.
World load_sdf_world(const std::string& path, const MeshLoadSettings& s,
                     const WorldLimits& limits = {});

}  // namespace gridnbv
