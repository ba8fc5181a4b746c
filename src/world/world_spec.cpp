#include "gridnbv/world/world_spec.hpp"

#include <fstream>
#include <sstream>

#include "io/yaml_util.hpp"

namespace gridnbv {

namespace {

using yamlu::Reader;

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
  if (const auto d = root["defaults"]) {
    r.check_keys(d, {"wall_height_m", "wall_thickness_m", "door_height_m", "door_width_m"},
                 "defaults");
    wall_defaults.height_m = r.get_double(d, "wall_height_m", "defaults", wall_defaults.height_m);
    wall_defaults.thickness_m =
        r.get_double(d, "wall_thickness_m", "defaults", wall_defaults.thickness_m);
    door_defaults.height_m = r.get_double(d, "door_height_m", "defaults", door_defaults.height_m);
    door_defaults.width_m = r.get_double(d, "door_width_m", "defaults", door_defaults.width_m);
  }

  auto seq = [&](const char* key) {
    const YAML::Node n = root[key];
    if (n && !n.IsSequence()) r.fail(key, "expected a list");
    return n;
  };
  if (const auto ws = seq("walls"))
    for (std::size_t i = 0; i < ws.size(); ++i)
      spec.walls.push_back(parse_wall(r, ws[i], Reader::index("walls", i), wall_defaults));

  if (const auto ds = seq("doors"))
    for (std::size_t i = 0; i < ds.size(); ++i) {
      const std::string w = Reader::index("doors", i);
      r.check_keys(ds[i], {"center", "width_m", "height_m"}, w);
      DoorSpec d = door_defaults;
      d.center = r.get_vec2(ds[i], "center", w);
      d.width_m = r.get_double(ds[i], "width_m", w, d.width_m);
      d.height_m = r.get_double(ds[i], "height_m", w, d.height_m);
      if (d.width_m <= 0) r.fail(w + ".width_m", "must be > 0");
      if (d.height_m <= 0) r.fail(w + ".height_m", "must be > 0");
      spec.doors.push_back(d);
    }

  if (const auto bs = seq("boxes"))
    for (std::size_t i = 0; i < bs.size(); ++i) {
      const std::string w = Reader::index("boxes", i);
      r.check_keys(bs[i], {"name", "min", "max", "yaw_deg"}, w);
      if (!bs[i]["min"] || !bs[i]["max"]) r.fail(w, "needs min: [x, y, z] and max: [x, y, z]");
      const Vec3 lo = r.to_vec3(bs[i]["min"], w + ".min");
      const Vec3 hi = r.to_vec3(bs[i]["max"], w + ".max");
      if ((hi - lo).minCoeff() <= 0) r.fail(w, "max must exceed min in x, y and z");
      BoxSpec b;
      b.name = r.get_string(bs[i], "name", w, "box " + std::to_string(i));
      b.center = 0.5 * (lo + hi).head<2>();
      b.size = (hi - lo).head<2>();
      b.z_min_m = lo.z();
      b.z_max_m = hi.z();
      b.yaw = deg2rad(r.get_double(bs[i], "yaw_deg", w, 0.0));
      spec.boxes.push_back(b);
    }

  if (const auto fs = seq("floor_regions"))
    for (std::size_t i = 0; i < fs.size(); ++i) {
      const std::string w = Reader::index("floor_regions", i);
      r.check_keys(fs[i], {"name", "polygon", "z_m"}, w);
      FloorRegionSpec f;
      f.name = r.get_string(fs[i], "name", w, "region " + std::to_string(i));
      f.polygon = parse_polygon(r, fs[i], w);
      f.z_m = r.get_double(fs[i], "z_m", w);
      spec.floor_regions.push_back(f);
    }

  if (const auto rs = seq("ramps"))
    for (std::size_t i = 0; i < rs.size(); ++i) {
      const std::string w = Reader::index("ramps", i);
      r.check_keys(rs[i], {"name", "start", "end", "width_m", "z_start_m", "z_end_m"}, w);
      RampSpec p;
      p.name = r.get_string(rs[i], "name", w, "ramp " + std::to_string(i));
      p.start = r.get_vec2(rs[i], "start", w);
      p.end = r.get_vec2(rs[i], "end", w);
      p.width_m = r.get_double(rs[i], "width_m", w);
      p.z_start_m = r.get_double(rs[i], "z_start_m", w);
      p.z_end_m = r.get_double(rs[i], "z_end_m", w);
      if ((p.end - p.start).norm() < 1e-3) r.fail(w, "start and end coincide");
      if (p.width_m <= 0) r.fail(w + ".width_m", "must be > 0");
      if (p.z_start_m * p.z_end_m < 0)
        r.fail(w, "z_start_m and z_end_m must lie on the same side of the main floor (z = 0)");
      spec.ramps.push_back(p);
    }

  if (const auto rooms = seq("rooms"))
    for (std::size_t i = 0; i < rooms.size(); ++i) {
      const std::string w = Reader::index("rooms", i);
      r.check_keys(rooms[i], {"name", "type", "polygon"}, w);
      Room room;
      room.name = r.get_string(rooms[i], "name", w, "room " + std::to_string(i));
      const std::string type = r.get_string(rooms[i], "type", w, "room");
      const auto parsed = parse_enum<RegionType>(type);
      if (!parsed) r.fail(w + ".type", "must be 'room' or 'floor', got '" + type + "'");
      room.type = *parsed;
      room.polygon = parse_polygon(r, rooms[i], w);
      spec.rooms.push_back(room);
    }

  if (const auto s = root["start"]) {
    r.check_keys(s, {"x", "y", "yaw_deg"}, "start");
    spec.start = Pose2{r.get_double(s, "x", "start"), r.get_double(s, "y", "start"),
                       deg2rad(r.get_double(s, "yaw_deg", "start", 0.0))};
  }
  if (spec.walls.empty() && spec.boxes.empty()) r.fail("walls", "a world needs walls or boxes");
  return spec;
}

WorldSpec load_world_spec_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error(path, "cannot open");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_world_spec(ss.str(), path);
}

}  // namespace gridnbv
