// Turns a WorldSpec into ground-truth triangles and semantics (docs/world-format.md).
#include <algorithm>
#include <cmath>
#include <functional>

#include "gridnbv/core/error.hpp"
#include "gridnbv/world/world_spec.hpp"

namespace gridnbv {

namespace {

struct Segment {
  Vec2 a, b;
  const WallSpec* wall;
};

std::vector<Segment> segments_of(const std::vector<WallSpec>& walls) {
  std::vector<Segment> segs;
  for (const auto& w : walls) {
    for (std::size_t i = 0; i + 1 < w.points.size(); ++i)
      segs.push_back({w.points[i], w.points[i + 1], &w});
    if (w.closed && w.points.size() > 2) segs.push_back({w.points.back(), w.points.front(), &w});
  }
  return segs;
}

// An oriented box standing on the segment's centre line between s0 and s1 (meters along it).
void add_wall_piece(TriangleMesh& mesh, const Segment& s, double s0, double s1, double z0,
                    double z1) {
  const Vec2 d = (s.b - s.a).normalized();
  const Vec2 c = s.a + d * (0.5 * (s0 + s1));
  Iso3 T = Iso3::Identity();
  T.translation() = Vec3(c.x(), c.y(), 0.5 * (z0 + z1));
  T.linear() = Eigen::AngleAxisd(std::atan2(d.y(), d.x()), Vec3::UnitZ()).toRotationMatrix();
  mesh.add_box(T, Vec3(0.5 * (s1 - s0), 0.5 * s.wall->thickness_m, 0.5 * (z1 - z0)));
}

// A floor polygon whose height may vary linearly (ramps).
struct Level {
  std::vector<Vec2> polygon;
  std::function<double(const Vec2&)> z;
  bool contains(const Vec2& p) const {
    Room r;
    r.polygon = polygon;
    return r.contains(p);
  }
};

double signed_area(const std::vector<Vec2>& poly) {
  double a = 0.0;
  for (std::size_t i = 0, n = poly.size(); i < n; ++i)
    a += poly[i].x() * poly[(i + 1) % n].y() - poly[(i + 1) % n].x() * poly[i].y();
  return 0.5 * a;
}

// Step risers: each level's edges get a vertical face between the main floor and the level,
// facing the side it can be seen from (outward for a raised level, inward for a pit).
void add_risers(TriangleMesh& mesh, double z_main, const std::vector<Level>& levels) {
  for (const auto& l : levels) {
    const bool ccw = signed_area(l.polygon) > 0;
    for (std::size_t i = 0; i < l.polygon.size(); ++i) {
      Vec2 p = l.polygon[i], q = l.polygon[(i + 1) % l.polygon.size()];
      if (!ccw) std::swap(p, q);
      const double zp = l.z(p), zq = l.z(q);
      if (std::abs(zp - z_main) < 1e-6 && std::abs(zq - z_main) < 1e-6) continue;
      const auto f = [](const Vec2& xy, double z) {
        return Vec3f(static_cast<float>(xy.x()), static_cast<float>(xy.y()), static_cast<float>(z));
      };
      if (zp + zq > 2 * z_main)
        mesh.add_quad(f(p, z_main), f(q, z_main), f(q, zq), f(p, zp));
      else
        mesh.add_quad(f(p, zp), f(p, z_main), f(q, z_main), f(q, zq));
    }
  }
}

// Floor triangles by vertical-slab decomposition: between consecutive vertex x-coordinates, the
// polygon edges crossing a slab cut it into trapezoids, each lying in exactly one level (or the
// main floor), so non-overlapping polygons of any shape are tiled exactly.
void add_floor(TriangleMesh& mesh, const Vec2& lo, const Vec2& hi, double z_main,
               const std::vector<Level>& levels) {
  std::vector<std::pair<Vec2, Vec2>> edges;
  std::vector<double> xs = {lo.x(), hi.x()};
  const std::vector<Vec2> outer = {lo, {hi.x(), lo.y()}, hi, {lo.x(), hi.y()}};
  auto add_poly = [&](const std::vector<Vec2>& poly) {
    for (std::size_t i = 0; i < poly.size(); ++i) {
      edges.emplace_back(poly[i], poly[(i + 1) % poly.size()]);
      xs.push_back(poly[i].x());
    }
  };
  add_poly(outer);
  for (const auto& l : levels) add_poly(l.polygon);
  std::sort(xs.begin(), xs.end());
  xs.erase(std::unique(xs.begin(), xs.end(), [](double a, double b) { return b - a < 1e-9; }),
           xs.end());

  for (std::size_t k = 0; k + 1 < xs.size(); ++k) {
    const double x0 = xs[k], x1 = xs[k + 1], xm = 0.5 * (x0 + x1);
    if (x0 < lo.x() - 1e-9 || x1 > hi.x() + 1e-9) continue;
    struct Cut {
      double y0, y1, ym;
    };
    std::vector<Cut> cuts;
    for (const auto& edge : edges) {
      const auto& p = edge.first;  // named, not a structured binding: clang 14 cannot capture one
      const auto& q = edge.second;
      const double ex0 = std::min(p.x(), q.x()), ex1 = std::max(p.x(), q.x());
      if (ex1 - ex0 < 1e-12 || ex0 > x0 + 1e-9 || ex1 < x1 - 1e-9) continue;
      auto y_at = [&](double x) { return p.y() + (q.y() - p.y()) * (x - p.x()) / (q.x() - p.x()); };
      cuts.push_back({y_at(x0), y_at(x1), y_at(xm)});
    }
    std::sort(cuts.begin(), cuts.end(), [](const Cut& a, const Cut& b) { return a.ym < b.ym; });
    for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
      const Cut& a = cuts[i];
      const Cut& b = cuts[i + 1];
      if (b.ym - a.ym < 1e-9) continue;
      const Vec2 mid(xm, 0.5 * (a.ym + b.ym));
      if (mid.y() < lo.y() || mid.y() > hi.y()) continue;
      std::function<double(const Vec2&)> z = [z_main](const Vec2&) { return z_main; };
      for (const auto& l : levels)
        if (l.contains(mid)) z = l.z;
      auto v = [&](double x, double y) {
        return Vec3f(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z({x, y})));
      };
      // Counter-clockwise seen from above: the floor's normal points up.
      if (b.y0 - a.y0 > 1e-9) mesh.add_triangle(v(x0, a.y0), v(x1, a.y1), v(x0, b.y0));
      if (b.y1 - a.y1 > 1e-9) mesh.add_triangle(v(x1, a.y1), v(x1, b.y1), v(x0, b.y0));
    }
  }

  add_risers(mesh, z_main, levels);
}

// The floor regions and ramps as levels; `z_low` receives the lowest floor.
std::vector<Level> levels_of(const WorldSpec& spec, double& z_low) {
  std::vector<Level> levels;
  z_low = 0.0;
  for (const auto& f : spec.floor_regions) {
    const double z = f.z_m;
    levels.push_back({f.polygon, [z](const Vec2&) { return z; }});
    z_low = std::min(z_low, z);
  }
  for (const auto& r : spec.ramps) {
    const Vec2 d = (r.end - r.start).normalized();
    const Vec2 n(-d.y(), d.x());
    const double len = (r.end - r.start).norm();
    const double hw = 0.5 * r.width_m;
    const Vec2 s = r.start, z0 = {r.z_start_m, r.z_end_m};
    levels.push_back(
        {{s - n * hw, r.end - n * hw, r.end + n * hw, s + n * hw}, [s, d, len, z0](const Vec2& p) {
           const double t = std::clamp((p - s).dot(d) / len, 0.0, 1.0);
           return z0.x() + t * (z0.y() - z0.x());
         }});
    z_low = std::min({z_low, r.z_start_m, r.z_end_m});
  }
  return levels;
}

struct Opening {
  double s0, s1, lintel_m;
  bool operator<(const Opening& o) const { return s0 < o.s0; }
};

std::string name_of(const WorldSpec& spec) { return spec.source.empty() ? spec.name : spec.source; }

// The wall segment a door lies on (within half the wall's thickness) and where along it.
std::pair<std::size_t, double> segment_of(const WorldSpec& spec, const std::vector<Segment>& segs,
                                          std::size_t di) {
  const DoorSpec& d = spec.doors[di];
  std::size_t best = segs.size();
  double best_dist = 1e9, best_s = 0;
  for (std::size_t i = 0; i < segs.size(); ++i) {
    const Vec2 ab = segs[i].b - segs[i].a;
    const double len = ab.norm();
    const double s = (d.center - segs[i].a).dot(ab) / len;
    if (s < 0 || s > len) continue;
    const double dist = (segs[i].a + ab * (s / len) - d.center).norm();
    if (dist <= 0.5 * segs[i].wall->thickness_m + 0.01 && dist < best_dist) {
      best = i;
      best_dist = dist;
      best_s = s;
    }
  }
  if (best == segs.size())
    throw Error(name_of(spec), "doors[" + std::to_string(di) + "] at (" +
                                   std::to_string(d.center.x()) + ", " +
                                   std::to_string(d.center.y()) + ") lies on no wall");
  return {best, best_s};
}

// Every door cut into its wall segment (the openings per segment), and the doors' semantics.
std::vector<std::vector<Opening>> cut_doors(const WorldSpec& spec, const std::vector<Segment>& segs,
                                            World& world) {
  std::vector<std::vector<Opening>> cuts(segs.size());
  for (std::size_t di = 0; di < spec.doors.size(); ++di) {
    const DoorSpec& d = spec.doors[di];
    const auto [best, best_s] = segment_of(spec, segs, di);
    const Segment& s = segs[best];
    const double len = (s.b - s.a).norm();
    if (best_s - 0.5 * d.width_m < 0 || best_s + 0.5 * d.width_m > len)
      throw Error(name_of(spec),
                  "doors[" + std::to_string(di) + "] is wider than its wall segment");
    cuts[best].push_back({best_s - 0.5 * d.width_m, best_s + 0.5 * d.width_m, d.height_m});
    const Vec2 dir = (s.b - s.a).normalized();
    Door door;
    door.center = s.a + dir * best_s;
    door.normal = Vec2(-dir.y(), dir.x());
    door.width_m = d.width_m;
    door.has_lintel = d.height_m < s.wall->height_m;
    door.height_m = door.has_lintel ? d.height_m : s.wall->height_m;
    world.doors.push_back(door);
  }
  return cuts;
}

// Walls with their openings cut out and lintels above them; solid pieces reach t/2 past the
// segment's ends so that corners close.
void add_walls(TriangleMesh& mesh, const std::vector<Segment>& segs,
               const std::vector<std::vector<Opening>>& cuts, double z_low) {
  for (std::size_t i = 0; i < segs.size(); ++i) {
    const Segment& s = segs[i];
    const double len = (s.b - s.a).norm();
    const double h = s.wall->height_m, t = s.wall->thickness_m;
    auto c = cuts[i];
    std::sort(c.begin(), c.end());
    double at = -0.5 * t;
    for (const auto& o : c) {
      if (o.s0 > at + 1e-6) add_wall_piece(mesh, s, at, o.s0, z_low, h);
      if (o.lintel_m < h) add_wall_piece(mesh, s, o.s0, o.s1, o.lintel_m, h);
      at = std::max(at, o.s1);
    }
    if (len + 0.5 * t > at + 1e-6) add_wall_piece(mesh, s, at, len + 0.5 * t, z_low, h);
  }
}

void add_boxes(TriangleMesh& mesh, const std::vector<BoxSpec>& boxes) {
  for (const auto& b : boxes) {
    Iso3 T = Iso3::Identity();
    T.translation() = Vec3(b.center.x(), b.center.y(), 0.5 * (b.z_min_m + b.z_max_m));
    T.linear() = Eigen::AngleAxisd(b.yaw, Vec3::UnitZ()).toRotationMatrix();
    mesh.add_box(T, Vec3(0.5 * b.size.x(), 0.5 * b.size.y(), 0.5 * (b.z_max_m - b.z_min_m)));
  }
}

// Clockwise seen from above: the ceiling faces down into the rooms.
void add_ceiling(TriangleMesh& mesh, const Vec2& lo, const Vec2& hi, double z) {
  const float zc = static_cast<float>(z);
  const auto f = [zc](double x, double y) {
    return Vec3f(static_cast<float>(x), static_cast<float>(y), zc);
  };
  mesh.add_quad(f(lo.x(), lo.y()), f(lo.x(), hi.y()), f(hi.x(), hi.y()), f(hi.x(), lo.y()));
}

}  // namespace

World build_world(const WorldSpec& spec) {
  World world;
  world.name = spec.name;
  world.rooms = spec.rooms;
  world.start = spec.start;
  double z_low = 0.0;
  const std::vector<Level> levels = levels_of(spec, z_low);
  const auto segs = segments_of(spec.walls);
  add_walls(world.mesh, segs, cut_doors(spec, segs, world), z_low);
  add_boxes(world.mesh, spec.boxes);
  // Floor and ceiling over everything built so far.
  const Bounds3 bb = world.mesh.bounds();
  if (bb.empty()) throw Error(name_of(spec), "the world has no geometry");
  const Vec2 lo = bb.min.head<2>(), hi = bb.max.head<2>();
  add_floor(world.mesh, lo, hi, 0.0, levels);
  if (spec.ceiling_height_m > 0) add_ceiling(world.mesh, lo, hi, spec.ceiling_height_m);
  if (!world.rooms.empty()) {
    world.floor_area_m2 = 0.0;
    for (const auto& r : world.rooms) world.floor_area_m2 += r.area_m2();
  }
  return world;
}

}  // namespace gridnbv
