#include "gridnbv/world/world_spec.hpp"

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "gridnbv/io/text_file.hpp"
#include "io/yaml_util.hpp"

namespace gridnbv {

namespace {

using yamlu::Reader;

// A heading in degrees: refused beyond ten turns (a unit mix-up), else normalised to (-pi, pi].
double yaw_of(const Reader& r, const YAML::Node& m, const std::string& where) {
  const double deg = r.get_double(m, "yaw_deg", where, 0.0);
  if (std::abs(deg) > 3600)
    r.fail(Reader::join(where, "yaw_deg"),
           "must lie within +-3600 deg, got " + m["yaw_deg"].Scalar());
  return wrap_angle(deg2rad(deg));
}

// A wall given twice (a copy-paste, or a YAML alias) doubles every surface the simulator and the
// evaluation sample; refused.
void refuse_repeated_walls(const Reader& r, const std::vector<WallSpec>& walls) {
  std::map<std::vector<double>, std::size_t> seen;
  for (std::size_t i = 0; i < walls.size(); ++i) {
    std::vector<double> key = {walls[i].closed ? 1.0 : 0.0};
    for (const auto& p : walls[i].points) key.insert(key.end(), {p.x(), p.y()});
    const auto [it, fresh] = seen.emplace(std::move(key), i);
    if (!fresh)
      r.fail(Reader::index("walls", i),
             "the same wall as walls[" + std::to_string(it->second) + "]");
  }
}

WallSpec parse_wall(const Reader& r, const YAML::Node& n, const std::string& where,
                    const WallSpec& defaults) {
  r.check_keys(n, {"points", "closed", "height_m", "thickness_m"}, where);
  WallSpec w = defaults;
  if (!n["points"]) r.fail(where + ".points", "missing");
  w.points = r.to_points(n["points"], where + ".points");
  if (w.points.size() < 2) r.fail(where + ".points", "needs at least 2 points");
  if (n["closed"]) w.closed = r.to_bool(n["closed"], where + ".closed");
  w.height_m = r.get_double(n, "height_m", where, defaults.height_m);
  w.thickness_m = r.get_double(n, "thickness_m", where, defaults.thickness_m);
  if (w.height_m <= 0) r.fail(where + ".height_m", "must be > 0");
  if (w.thickness_m <= 0) r.fail(where + ".thickness_m", "must be > 0");
  for (std::size_t i = 1; i < w.points.size(); ++i)
    if ((w.points[i] - w.points[i - 1]).norm() < 1e-6)
      r.fail(where + ".points",
             "points " + std::to_string(i - 1) + " and " + std::to_string(i) + " coincide");
  return w;
}

std::vector<Vec2> parse_polygon(const Reader& r, const YAML::Node& n, const std::string& where) {
  if (!n["polygon"]) r.fail(where + ".polygon", "missing");
  auto poly = r.to_points(n["polygon"], where + ".polygon");
  if (poly.size() < 3) r.fail(where + ".polygon", "needs at least 3 points");
  Room tmp;
  tmp.polygon = poly;
  if (tmp.area_m2() < 1e-9) r.fail(where + ".polygon", "has zero area");
  return poly;
}

DoorSpec parse_door(const Reader& r, const YAML::Node& n, const std::string& w,
                    const DoorSpec& defaults) {
  r.check_keys(n, {"center", "width_m", "height_m"}, w);
  DoorSpec d = defaults;
  d.center = r.get_vec2(n, "center", w);
  d.width_m = r.get_double(n, "width_m", w, d.width_m);
  d.height_m = r.get_double(n, "height_m", w, d.height_m);
  if (d.width_m <= 0) r.fail(w + ".width_m", "must be > 0");
  if (d.height_m <= 0) r.fail(w + ".height_m", "must be > 0");
  return d;
}

BoxSpec parse_box(const Reader& r, const YAML::Node& n, const std::string& w, std::size_t i) {
  r.check_keys(n, {"name", "min", "max", "yaw_deg"}, w);
  if (!n["min"] || !n["max"]) r.fail(w, "needs min: [x, y, z] and max: [x, y, z]");
  const Vec3 lo = r.to_vec3(n["min"], w + ".min");
  const Vec3 hi = r.to_vec3(n["max"], w + ".max");
  if ((hi - lo).minCoeff() <= 0) r.fail(w, "max must exceed min in x, y and z");
  BoxSpec b;
  b.name = r.get_string(n, "name", w, "box " + std::to_string(i));
  b.center = 0.5 * (lo + hi).head<2>();
  b.size = (hi - lo).head<2>();
  b.z_min_m = lo.z();
  b.z_max_m = hi.z();
  b.yaw = yaw_of(r, n, w);
  return b;
}

FloorRegionSpec parse_floor_region(const Reader& r, const YAML::Node& n, const std::string& w,
                                   std::size_t i) {
  r.check_keys(n, {"name", "polygon", "z_m"}, w);
  FloorRegionSpec f;
  f.name = r.get_string(n, "name", w, "region " + std::to_string(i));
  f.polygon = parse_polygon(r, n, w);
  f.z_m = r.get_double(n, "z_m", w);
  return f;
}

RampSpec parse_ramp(const Reader& r, const YAML::Node& n, const std::string& w, std::size_t i) {
  r.check_keys(n, {"name", "start", "end", "width_m", "z_start_m", "z_end_m"}, w);
  RampSpec p;
  p.name = r.get_string(n, "name", w, "ramp " + std::to_string(i));
  p.start = r.get_vec2(n, "start", w);
  p.end = r.get_vec2(n, "end", w);
  p.width_m = r.get_double(n, "width_m", w);
  p.z_start_m = r.get_double(n, "z_start_m", w);
  p.z_end_m = r.get_double(n, "z_end_m", w);
  if ((p.end - p.start).norm() < 1e-3) r.fail(w, "start and end coincide");
  if (p.width_m <= 0) r.fail(w + ".width_m", "must be > 0");
  if (p.z_start_m * p.z_end_m < 0)
    r.fail(w, "z_start_m and z_end_m must lie on the same side of the main floor (z = 0)");
  return p;
}

Room parse_room(const Reader& r, const YAML::Node& n, const std::string& w, std::size_t i) {
  r.check_keys(n, {"name", "type", "polygon"}, w);
  Room room;
  room.name = r.get_string(n, "name", w, "room " + std::to_string(i));
  const std::string type = r.get_string(n, "type", w, "room");
  const auto parsed = parse_enum<RegionType>(type);
  if (!parsed) r.fail(w + ".type", "must be 'room' or 'floor', got '" + type + "'");
  room.type = *parsed;
  room.polygon = parse_polygon(r, n, w);
  return room;
}

void parse_defaults(const Reader& r, const YAML::Node& d, WallSpec& wall, DoorSpec& door) {
  r.check_keys(d, {"wall_height_m", "wall_thickness_m", "door_height_m", "door_width_m"},
               "defaults");
  wall.height_m = r.get_double(d, "wall_height_m", "defaults", wall.height_m);
  wall.thickness_m = r.get_double(d, "wall_thickness_m", "defaults", wall.thickness_m);
  door.height_m = r.get_double(d, "door_height_m", "defaults", door.height_m);
  door.width_m = r.get_double(d, "door_width_m", "defaults", door.width_m);
}

// Every item of the list `key` (if present) parsed by `parse(node, "key[i]", i)` into `out`.
template <class T, class Parse>
void parse_list(const Reader& r, const YAML::Node& root, const char* key, std::vector<T>& out,
                Parse parse) {
  const YAML::Node n = root[key];
  if (!n) return;
  if (!n.IsSequence()) r.fail(key, "expected a list");
  for (std::size_t i = 0; i < n.size(); ++i) out.push_back(parse(n[i], Reader::index(key, i), i));
}

}  // namespace

WorldSpec parse_world_spec(const std::string& text, const std::string& source) {
  const Reader r{source};
  const YAML::Node root = yamlu::load_string(text, source);
  if (!root.IsMap()) r.fail("", "expected a gridnbv world (a YAML mapping)");
  r.check_keys(root,
               {"gridnbv_world", "name", "ceiling_height_m", "defaults", "walls", "doors", "boxes",
                "floor_regions", "ramps", "rooms", "start"},
               "");
  if (!root["gridnbv_world"]) r.fail("gridnbv_world", "missing (the format version, 1)");
  if (r.to_int(root["gridnbv_world"], "gridnbv_world") != 1)
    r.fail("gridnbv_world", "unsupported version (this build reads version 1)");
  WorldSpec spec;
  spec.source = source;
  spec.name = r.get_string(root, "name", "", "world");
  spec.ceiling_height_m = r.get_double(root, "ceiling_height_m", "", spec.ceiling_height_m);
  if (spec.ceiling_height_m < 0) r.fail("ceiling_height_m", "must be >= 0 (0: no ceiling)");
  WallSpec wall_defaults;
  DoorSpec door_defaults;
  if (const auto d = root["defaults"]) parse_defaults(r, d, wall_defaults, door_defaults);
  using N = const YAML::Node&;
  using W = const std::string&;
  parse_list(r, root, "walls", spec.walls,
             [&](N n, W w, std::size_t) { return parse_wall(r, n, w, wall_defaults); });
  refuse_repeated_walls(r, spec.walls);
  parse_list(r, root, "doors", spec.doors,
             [&](N n, W w, std::size_t) { return parse_door(r, n, w, door_defaults); });
  parse_list(r, root, "boxes", spec.boxes,
             [&](N n, W w, std::size_t i) { return parse_box(r, n, w, i); });
  parse_list(r, root, "floor_regions", spec.floor_regions,
             [&](N n, W w, std::size_t i) { return parse_floor_region(r, n, w, i); });
  parse_list(r, root, "ramps", spec.ramps,
             [&](N n, W w, std::size_t i) { return parse_ramp(r, n, w, i); });
  parse_list(r, root, "rooms", spec.rooms,
             [&](N n, W w, std::size_t i) { return parse_room(r, n, w, i); });
  if (const auto s = root["start"]) {
    r.check_keys(s, {"x", "y", "yaw_deg"}, "start");
    spec.start =
        Pose2{r.get_double(s, "x", "start"), r.get_double(s, "y", "start"), yaw_of(r, s, "start")};
  }
  if (spec.walls.empty() && spec.boxes.empty()) r.fail("walls", "a world needs walls or boxes");
  return spec;
}

WorldSpec load_world_spec_file(const std::string& path) {
  return parse_world_spec(read_text_file(path), path);
}

}  // namespace gridnbv
