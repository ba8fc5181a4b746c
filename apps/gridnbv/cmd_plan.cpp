// gridnbv plan: the next best view (Sec. III) on a grid written by `gridnbv grid`, as JSON.
#include <iostream>
#include <nlohmann/json.hpp>

#include "common.hpp"
#include "gridnbv/core/error.hpp"
#include "gridnbv/io/png.hpp"
#include "gridnbv/render/plan_image.hpp"

namespace gridnbv::cli {

void register_plan(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "plan", "rate view poses on a grid and print the ranked views and the path as JSON");
  auto dir = std::make_shared<std::string>();
  auto pose = std::make_shared<std::string>();
  auto type = std::make_shared<std::string>("room");
  auto png = std::make_shared<std::string>();
  auto config = std::make_shared<std::string>();
  auto top = std::make_shared<std::size_t>(10);
  cmd->add_option("--grid", *dir, "folder written by gridnbv grid (its grid.gnbv)")->required();
  cmd->add_option("--pose", *pose, "robot pose x,y,yaw_deg")->required();
  cmd->add_option("--region-type", *type,
                  "room, corridor (the paper's floor) or hall (both also weigh travel, Sec. III-A)")
      ->capture_default_str();
  cmd->add_option("--top", *top, "views to print")->capture_default_str();
  cmd->add_option("--png", *png, "also draw the quality layer, the view, its beams and the path");
  cmd->add_option("--config", *config, "YAML config file");
  cmd->callback([=] {
    const auto parsed = parse_enum<RegionType>(*type);
    if (!parsed)
      throw Error("--region-type",
                  "must be " + enum_choices<RegionType>() + ", got '" + *type + "'");
    const Config c = config->empty() ? Config{} : load_config(*config);
    const Pose2 robot = parse_pose(*pose, "--pose");
    const NavGrid g = NavGrid::load(*dir + "/grid.gnbv");
    const RegionType region = *parsed;
    ViewRequest request;
    request.robot = robot, request.region = region;
    const ViewPlan d = plan_strand_view(g, request, c.planner);
    nlohmann::json j;
    j["robot"] = {{"x", robot.x}, {"y", robot.y}, {"yaw_deg", rad2deg(robot.yaw)}};
    j["region_type"] = *type;
    j["candidates"] = d.rating.candidates;
    j["reachable_candidates"] = d.rating.reachable;
    j["unreachable_candidates"] = d.rating.unreachable;
    j["views"] = nlohmann::json::array();
    for (std::size_t i = 0; i < std::min(*top, d.rating.ranked.size()); ++i) {
      const auto& v = d.rating.ranked[i];
      j["views"].push_back({{"x", v.position.x()},
                            {"y", v.position.y()},
                            {"heading_deg", rad2deg(v.heading)},
                            {"quality", v.quality},
                            {"path_length_m", v.path_length_m},
                            {"wall_hits", v.wall_hits},
                            {"unexplored_hits", v.unexplored_hits}});
    }
    j["path"] = {{"reachable", d.path.reachable},
                 {"length_m", d.path.length_m},
                 {"segments_length_m", d.path.segments_length_m},
                 {"waypoints", nlohmann::json::array()}};
    for (const auto& w : d.path.waypoints) j["path"]["waypoints"].push_back({w.x(), w.y()});
    if (!d.path.reachable) j["path"]["reason"] = d.path.reason;
    if (!png->empty()) write_png(*png, render_plan(g, find_doors(g, c.doors), &d, robot));
    std::cout << j.dump(2) << "\n";
  });
}

}  // namespace gridnbv::cli
