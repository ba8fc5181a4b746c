#include "gridnbv/world/load.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "gridnbv/core/error.hpp"
#include "gridnbv/world/analysis.hpp"
#include "gridnbv/world/builtin.hpp"
#include "gridnbv/world/ray_caster.hpp"
#include "gridnbv/world/world_spec.hpp"
#include "io/yaml_util.hpp"

namespace gridnbv {

namespace {
std::string lower_ext(const std::string& path) {
  std::string e = std::filesystem::path(path).extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return std::tolower(c); });
  return e;
}
World with_floor_area(World w) {
  if (std::isfinite(w.floor_area_m2)) return w;  // the footprint's (world/footprint.hpp)
  w.floor_area_m2 = estimate_floor_area_m2(w, RayCaster(w.mesh));
  w.notes.push_back("floor area estimated by probing the mesh on a 10 cm lattice");
  return w;
}

}  // namespace

World load_world(const std::string& spec, const WorldLoadSettings& s) {
  if (spec.rfind("builtin:", 0) == 0) return build_world(builtin_world_spec(spec.substr(8)));
  std::error_code ec;
  if (!std::filesystem::is_regular_file(spec, ec))
    throw Error(spec, "no such file (a world is a file or builtin:lab / builtin:clinic)");
  const std::string ext = lower_ext(spec);
  const std::string stem = std::filesystem::path(spec).stem().string();
  if (ext == ".yaml" || ext == ".yml") {
    const YAML::Node n = yamlu::load_file(spec);
    if (n.IsMap() && n["gridnbv_world"]) return build_world(load_world_spec_file(spec));
    if (n.IsMap() && n["image"]) {
      World w = build_plan_world(read_ros_map(spec, s.floorplan), s.floorplan, stem);
      return w;
    }
    throw Error(spec, "neither a gridnbv world (key gridnbv_world) nor a ROS map (key image)");
  }
  if (ext == ".png" || ext == ".pgm" || ext == ".bmp" || ext == ".jpg" || ext == ".jpeg")
    return build_plan_world(read_plan_image(spec, s.floorplan), s.floorplan, stem);
  if (ext == ".world" || ext == ".sdf") {
    std::ifstream in(spec);
    char c = ' ';
    while (in.get(c) && std::isspace(static_cast<unsigned char>(c))) {
    }
    if (c != '<')
      throw Error(spec,
                  "not an SDF (XML) world; Player/Stage .world files are not read: load "
                  "their bitmap with --meters-per-pixel instead");
    return with_floor_area(load_sdf_world(spec, s.mesh));
  }
  return with_floor_area(load_mesh_world(spec, s.mesh));
}

}  // namespace gridnbv
