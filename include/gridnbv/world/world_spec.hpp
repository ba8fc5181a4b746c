#pragma once
#include <optional>
#include <string>
#include <vector>

#include "gridnbv/world/world.hpp"

namespace gridnbv {

// The native world description (docs/world-format.md). Heights are above the main floor (z = 0).
struct WallSpec {
  std::vector<Vec2> points;  // centre line, at least two points
  bool closed = false;       // joins the last point to the first
  double height_m = 2.6;
  double thickness_m = 0.15;
};

// An opening cut into the wall whose centre line passes through `center`; the lintel fills the
// opening from `height_m` up to the wall's height (height_m >= wall height: no lintel).
struct DoorSpec {
  Vec2 center = Vec2::Zero();
  double width_m = 0.9;
  double height_m = 2.0;
};

// Furniture: a box from z_min_m to z_max_m, rotated by yaw about its vertical centre axis. A box
// whose z_min_m lies above the robot's height is an overhang the robot passes under.
struct BoxSpec {
  std::string name;
  Vec2 center = Vec2::Zero();
  Vec2 size = Vec2::Ones();
  double z_min_m = 0.0;
  double z_max_m = 1.0;
  double yaw = 0.0;
};

// Part of the floor at another level: a step or a stairwell (a negative obstacle when below 0).
struct FloorRegionSpec {
  std::string name;
  std::vector<Vec2> polygon;
  double z_m = 0.0;
};

// A rectangular ramp along start -> end, rising linearly from z_start_m to z_end_m.
struct RampSpec {
  std::string name;
  Vec2 start = Vec2::Zero();
  Vec2 end = Vec2::UnitX();
  double width_m = 1.0;
  double z_start_m = 0.0;
  double z_end_m = 0.1;
};

struct WorldSpec {
  std::string name = "world";
  std::string source;             // the file (or builtin:NAME) it came from, named in errors
  double ceiling_height_m = 2.6;  // 0: no ceiling
  std::vector<WallSpec> walls;
  std::vector<DoorSpec> doors;
  std::vector<BoxSpec> boxes;
  std::vector<FloorRegionSpec> floor_regions;
  std::vector<RampSpec> ramps;
  std::vector<Room> rooms;
  std::optional<Pose2> start;
};

// Parses the native YAML format; `source` names the input in errors. Unknown keys are errors.
WorldSpec parse_world_spec(const std::string& yaml_text, const std::string& source);
WorldSpec load_world_spec_file(const std::string& path);
// Builds the triangle mesh (walls with door cuts and lintels, boxes, a floor with its regions and
// step risers, the ceiling) and the semantics. Throws Error(spec.name, ...) for a door on no wall.
World build_world(const WorldSpec& spec);

}  // namespace gridnbv
