// gridnbv world: load a world, print what is known of it, export its mesh.
#include <iostream>
#include <nlohmann/json.hpp>

#include "common.hpp"
#include "gridnbv/io/mesh_io.hpp"

namespace gridnbv::cli {

namespace {

nlohmann::json world_json(const World& w) {
  const Bounds3 b = w.bounds();
  nlohmann::json j;
  j["name"] = w.name;
  j["bounds"] = {{"min", {b.min.x(), b.min.y(), b.min.z()}},
                 {"max", {b.max.x(), b.max.y(), b.max.z()}}};
  j["triangles"] = w.mesh.num_triangles();
  j["floor_area_m2"] =
      std::isfinite(w.floor_area_m2) ? nlohmann::json(w.floor_area_m2) : nlohmann::json();
  j["rooms"] = nlohmann::json::array();
  for (const auto& r : w.rooms)
    j["rooms"].push_back({{"name", r.name}, {"type", to_string(r.type)}, {"area_m2", r.area_m2()}});
  j["doors"] = nlohmann::json::array();
  for (const auto& d : w.doors)
    j["doors"].push_back({{"center", {d.center.x(), d.center.y()}},
                          {"normal", {d.normal.x(), d.normal.y()}},
                          {"width_m", d.width_m},
                          {"height_m", d.height_m},
                          {"has_lintel", d.has_lintel}});
  if (w.start)
    j["start"] = {{"x", w.start->x}, {"y", w.start->y}, {"yaw_deg", rad2deg(w.start->yaw)}};
  j["notes"] = w.notes;
  j["warnings"] = w.warnings;
  return j;
}

void print_info(const World& w) {
  const Bounds3 b = w.bounds();
  const Vec3 s = b.size();
  std::printf("world       %s\n", w.name.c_str());
  std::printf(
      "bounds      x [%.2f, %.2f]  y [%.2f, %.2f]  z [%.2f, %.2f] m  (%.2f x %.2f x %.2f m)\n",
      b.min.x(), b.max.x(), b.min.y(), b.max.y(), b.min.z(), b.max.z(), s.x(), s.y(), s.z());
  std::printf("triangles   %zu\n", w.mesh.num_triangles());
  std::printf("floor at    z = %.2f m\n", w.floor_z_m);
  if (std::isfinite(w.floor_area_m2))
    std::printf("floor area  %.1f m2\n", w.floor_area_m2);
  else
    std::printf("floor area  unknown (no rooms or plan)\n");
  std::printf("rooms       %zu\n", w.rooms.size());
  for (const auto& r : w.rooms)
    std::printf("  %-12s %-5s %7.1f m2\n", r.name.c_str(), to_string(r.type), r.area_m2());
  std::printf("doors       %zu\n", w.doors.size());
  for (const auto& d : w.doors)
    std::printf("  at (%.2f, %.2f)  width %.2f m  %s\n", d.center.x(), d.center.y(), d.width_m,
                d.has_lintel
                    ? ("lintel at " + std::to_string(d.height_m).substr(0, 4) + " m").c_str()
                    : "no lintel");
  if (w.start)
    std::printf("start       (%.2f, %.2f) yaw %.1f deg\n", w.start->x, w.start->y,
                rad2deg(w.start->yaw));
  for (const auto& n : w.notes) std::printf("note        %s\n", n.c_str());
}

}  // namespace

void register_world(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "world", "load a world; print its bounds, floor area, rooms and doors; export its mesh");
  auto o = std::make_shared<CommonOptions>();
  auto spec = std::make_shared<std::string>("builtin:lab");
  auto out = std::make_shared<std::string>();
  auto info = std::make_shared<bool>(false);
  auto json = std::make_shared<bool>(false);
  cmd->add_option("--world", *spec,
                  "builtin:lab, builtin:clinic, or a world file (docs/world-format.md)")
      ->capture_default_str();
  cmd->add_flag("--info", *info, "print bounds, floor area, rooms and doors");
  cmd->add_flag("--json", *json, "print the information as JSON");
  cmd->add_option("--out", *out, "export the mesh (.ply or .obj)");
  add_world_options(*cmd, *o);
  cmd->callback([=] {
    const Config c = make_config(*o);
    const World w = load_world_for_cli(*spec, c);
    if (*json)
      std::cout << world_json(w).dump(2) << "\n";
    else if (*info || out->empty())
      print_info(w);
    if (!out->empty()) {
      write_mesh(*out, w.mesh);
      if (!*json) std::printf("wrote %s (%zu triangles)\n", out->c_str(), w.mesh.num_triangles());
    }
  });
}

}  // namespace gridnbv::cli
