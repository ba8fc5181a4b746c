#include "gridnbv/world/builtin.hpp"

#include "gridnbv/core/error.hpp"

namespace gridnbv {

namespace {

// A hospital-like floor: a 50 m x 2.4 m corridor (a "floor" in the paper's words) with five 10 m x
// 6 m patient rooms on each side, beds and cupboards in them, and a stairwell pit at the east end.
WorldSpec clinic_spec() {
  WorldSpec s;
  s.name = "clinic";
  s.ceiling_height_m = 3.0;
  const double h = 3.0, t = 0.2, len = 50.0, cw = 2.4, depth = 6.0;
  auto wall = [&](std::vector<Vec2> pts, bool closed = false) {
    s.walls.push_back({std::move(pts), closed, h, t});
  };
  wall({{0, -depth}, {len, -depth}, {len, cw + depth}, {0, cw + depth}}, true);
  wall({{0, 0}, {len, 0}});
  wall({{0, cw}, {len, cw}});
  for (int i = 1; i < 5; ++i) {
    wall({{10.0 * i, -depth}, {10.0 * i, 0}});
    wall({{10.0 * i, cw}, {10.0 * i, cw + depth}});
  }
  s.rooms.push_back({"corridor", RegionType::kFloor, {{0, 0}, {len, 0}, {len, cw}, {0, cw}}});
  for (int i = 0; i < 5; ++i) {
    const double x0 = 10.0 * i, x1 = x0 + 10.0;
    const double door_x = x0 + (i % 2 == 0 ? 2.0 : 8.0);
    s.doors.push_back({{door_x, cw}, 1.1, 2.1});
    s.doors.push_back({{door_x, 0.0}, 1.1, 2.1});
    const std::string n = std::to_string(i + 1);
    s.rooms.push_back({"north " + n,
                       RegionType::kRoom,
                       {{x0, cw}, {x1, cw}, {x1, cw + depth}, {x0, cw + depth}}});
    s.rooms.push_back(
        {"south " + n, RegionType::kRoom, {{x0, -depth}, {x1, -depth}, {x1, 0}, {x0, 0}}});
    // Two beds against the outer wall, a cupboard beside the door, and a wall cabinet above the
    // robot's height (an overhang).
    for (double bx : {x0 + 3.0, x0 + 6.5}) {
      s.boxes.push_back({"bed", {bx, cw + depth - 1.15}, {0.95, 2.0}, 0.0, 0.6, 0.0});
      s.boxes.push_back({"bed", {bx, -depth + 1.15}, {0.95, 2.0}, 0.0, 0.6, 0.0});
    }
    const double cx = door_x + (i % 2 == 0 ? 1.2 : -1.2);
    s.boxes.push_back({"cupboard", {cx, cw + 0.45}, {0.8, 0.5}, 0.0, 1.9, 0.0});
    s.boxes.push_back({"cupboard", {cx, -0.45}, {0.8, 0.5}, 0.0, 1.9, 0.0});
    s.boxes.push_back({"wall cabinet", {x1 - 0.35, cw + 3.0}, {0.4, 1.6}, 1.6, 2.2, 0.0});
  }
  s.boxes.push_back({"bench", {25.0, cw - 0.35}, {2.0, 0.45}, 0.0, 0.45, 0.0});
  s.floor_regions.push_back({"stairwell", {{47.0, 0}, {len, 0}, {len, cw}, {47.0, cw}}, -0.6});
  s.start = Pose2{2.0, 1.2, 0.0};
  return s;
}

}  // namespace

std::vector<std::string> builtin_world_names() { return {"lab", "clinic"}; }

WorldSpec builtin_world_spec(const std::string& name) {
  if (name == "lab") return parse_world_spec(builtin_lab_yaml(), "builtin:lab");
  if (name == "clinic") return clinic_spec();
  throw Error("builtin:" + name, "unknown built-in world (known: builtin:lab, builtin:clinic)");
}

}  // namespace gridnbv
