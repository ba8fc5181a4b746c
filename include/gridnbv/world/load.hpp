#pragma once
#include <string>

#include "gridnbv/world/floorplan.hpp"
#include "gridnbv/world/limits.hpp"
#include "gridnbv/world/mesh_loader.hpp"
#include "gridnbv/world/world.hpp"

namespace gridnbv {

struct WorldLoadSettings {
  FloorPlanSettings floorplan;
  MeshLoadSettings mesh;
  WorldLimits limits;
};

// Loads a world from a spec (docs/world-format.md):
//   builtin:lab, builtin:clinic            built-in worlds
//   *.yaml / *.yml                         a gridnbv world (key gridnbv_world) or a ROS map_server
//   map
//   *.png, *.pgm, *.bmp, *.jpg             a floor plan bitmap (floorplan.meters_per_pixel needed)
//   *.obj, *.ply, *.stl, *.dae, *.off ...  a triangle mesh (Assimp)
//   *.world, *.sdf                         a Gazebo SDF world or model
// Throws Error naming the input for anything it cannot read, and for worlds beyond s.limits.
World load_world(const std::string& spec, const WorldLoadSettings& s = {});

}  // namespace gridnbv
