#include "gridnbv/world/load.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "gridnbv/core/error.hpp"
#include "gridnbv/core/format.hpp"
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
  // At most a million probes (a 100 m square at 10 cm): a wider world gets a coarser lattice.
  const Vec3 size = w.bounds().size();
  const double cell_m = std::max(0.1, std::sqrt(size.x() * size.y() / 1e6));
  w.floor_area_m2 = estimate_floor_area_m2(w, RayCaster(w.mesh), cell_m);
  w.notes.push_back("floor area estimated by probing the mesh on a " + fmt_g(100 * cell_m, 3) +
                    " cm lattice");
  return w;
}

// A plan's extent is known before its walls are built.
World plan_world(const OccupancyPlan& p, const std::string& spec, const std::string& stem,
                 const WorldLoadSettings& s) {
  const double side = std::max(p.width, p.height) * p.resolution_m;
  if (side > s.limits.max_extent_m)
    throw Error(spec, std::to_string(p.width) + "x" + std::to_string(p.height) + " pixels of " +
                          fmt_g(p.resolution_m) + " m span " + fmt_g(side, 4) +
                          " m, more than limits.max_extent_m (" + fmt_g(s.limits.max_extent_m) +
                          " m)");
  if (std::none_of(p.cells.begin(), p.cells.end(),
                   [](std::uint8_t c) { return c == OccupancyPlan::kFree; }))
    throw Error(spec, "no free pixel: the whole plan is wall or unknown (free_thresh " +
                          fmt_g(s.floorplan.free_thresh) + ", negate " +
                          (s.floorplan.negate ? "true" : "false") + "), so no floor to explore");
  return build_plan_world(p, s.floorplan, stem);
}

World load_unchecked(const std::string& spec, const WorldLoadSettings& s) {
  if (spec.rfind("builtin:", 0) == 0) return build_world(builtin_world_spec(spec.substr(8)));
  std::error_code ec;
  if (!std::filesystem::is_regular_file(spec, ec))
    throw Error(spec, "no such file (a world is a file or builtin:lab / builtin:clinic)");
  const std::string ext = lower_ext(spec);
  const std::string stem = std::filesystem::path(spec).stem().string();
  if (ext == ".yaml" || ext == ".yml") {
    const YAML::Node n = yamlu::load_file(spec);
    if (n.IsMap() && n["gridnbv_world"]) return build_world(load_world_spec_file(spec));
    if (n.IsMap() && n["image"])
      return plan_world(read_ros_map(spec, s.floorplan, s.limits), spec, stem, s);
    throw Error(spec, "neither a gridnbv world (key gridnbv_world) nor a ROS map (key image)");
  }
  if (ext == ".png" || ext == ".pgm" || ext == ".bmp" || ext == ".jpg" || ext == ".jpeg")
    return plan_world(read_plan_image(spec, s.floorplan, s.limits), spec, stem, s);
  if (ext == ".world" || ext == ".sdf") {
    std::ifstream in(spec);
    char c = ' ';
    while (in.get(c) && std::isspace(static_cast<unsigned char>(c))) {
    }
    if (c != '<')
      throw Error(spec,
                  "not an SDF (XML) world; Player/Stage .world files are not read: load "
                  "their bitmap with --meters-per-pixel instead");
    return load_sdf_world(spec, s.mesh, s.limits);
  }
  return load_mesh_world(spec, s.mesh, s.limits);
}

}  // namespace

World load_world(const std::string& spec, const WorldLoadSettings& s) {
  World w = load_unchecked(spec, s);
  check_world_extent(w.mesh, spec, s.limits);
  return with_floor_area(std::move(w));
}

}  // namespace gridnbv
