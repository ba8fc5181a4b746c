#include "gridnbv/world/footprint.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "gridnbv/core/error.hpp"
#include "gridnbv/core/format.hpp"
#include "gridnbv/core/raster_components.hpp"
#include "gridnbv/core/raster_distance.hpp"
#include "gridnbv/world/analysis.hpp"
#include "gridnbv/world/ray_caster.hpp"

namespace gridnbv {

namespace {

using Mask = std::vector<std::uint8_t>;

// A raster over the mesh's extent and a margin (free all round, so the outside connects), with
// cells coarsened until it holds at most max_cells.
OccupancyPlan empty_plan(const Bounds3& b, const FootprintSettings& s) {
  const double margin = std::max(1.0, 2 * s.cell_m);
  const double sx = b.size().x() + 2 * margin, sy = b.size().y() + 2 * margin;
  double res = s.cell_m;
  if (sx * sy / (res * res) > static_cast<double>(s.max_cells))
    res = std::sqrt(sx * sy / static_cast<double>(s.max_cells));
  OccupancyPlan p;
  p.resolution_m = res;
  p.width = static_cast<int>(std::ceil(sx / res));
  p.height = static_cast<int>(std::ceil(sy / res));
  p.origin = b.min.head<2>() - Vec2(margin, margin);
  p.cells.assign(static_cast<std::size_t>(p.width) * p.height, OccupancyPlan::kFree);
  return p;
}

// The part of a triangle between two heights (Sutherland-Hodgman against z >= lo and z <= hi).
std::vector<Vec3f> clip_to_slab(const Vec3f& a, const Vec3f& b, const Vec3f& c, float lo,
                                float hi) {
  std::vector<Vec3f> poly = {a, b, c};
  for (const int side : {0, 1}) {
    std::vector<Vec3f> out;
    const auto keep = [&](const Vec3f& p) { return side == 0 ? p.z() >= lo : p.z() <= hi; };
    const float cut = side == 0 ? lo : hi;
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const Vec3f& p = poly[i];
      const Vec3f& q = poly[(i + 1) % poly.size()];
      if (keep(p)) out.push_back(p);
      if (keep(p) != keep(q)) out.push_back(p + (q - p) * ((cut - p.z()) / (q.z() - p.z())));
    }
    poly = std::move(out);
    if (poly.empty()) break;
  }
  return poly;
}

// Marks the cells a convex polygon's projection touches: its edges (walked at half a cell, so a
// vertical wall's segment is not missed) and the cells whose centre it holds.
void mark_polygon(OccupancyPlan& p, const std::vector<Vec3f>& poly) {
  const double res = p.resolution_m;
  const auto mark = [&](double x, double y) {
    const int c = static_cast<int>(std::floor((x - p.origin.x()) / res));
    const int r = p.height - 1 - static_cast<int>(std::floor((y - p.origin.y()) / res));
    if (c >= 0 && r >= 0 && c < p.width && r < p.height)
      p.cells[static_cast<std::size_t>(r) * p.width + c] = OccupancyPlan::kOccupied;
  };
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec2 a = poly[i].head<2>().cast<double>(),
               b = poly[(i + 1) % poly.size()].head<2>().cast<double>();
    const int n = 1 + static_cast<int>(std::ceil((b - a).norm() / (0.5 * res)));
    for (int k = 0; k <= n; ++k) {
      const Vec2 q = a + (b - a) * (static_cast<double>(k) / n);
      mark(q.x(), q.y());
    }
    x0 = std::min(x0, a.x()), y0 = std::min(y0, a.y()), x1 = std::max(x1, a.x()),
    y1 = std::max(y1, a.y());
  }
  if (poly.size() < 3) return;
  // Convex: a centre is inside when it lies on one side of every edge.
  const auto holds = [&](const Vec2& q) {
    int pos = 0, neg = 0;
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const Vec2 a = poly[i].head<2>().cast<double>(),
                 b = poly[(i + 1) % poly.size()].head<2>().cast<double>();
      const double cr = (b - a).x() * (q - a).y() - (b - a).y() * (q - a).x();
      pos += cr > 0, neg += cr < 0;
    }
    return pos == 0 || neg == 0;
  };
  const int c0 = static_cast<int>(std::floor((x0 - p.origin.x()) / res)),
            c1 = static_cast<int>(std::floor((x1 - p.origin.x()) / res));
  const int k0 = static_cast<int>(std::floor((y0 - p.origin.y()) / res)),
            k1 = static_cast<int>(std::floor((y1 - p.origin.y()) / res));
  for (int k = std::max(k0, 0); k <= std::min(k1, p.height - 1); ++k)
    for (int c = std::max(c0, 0); c <= std::min(c1, p.width - 1); ++c) {
      const Vec2 q(p.origin.x() + (c + 0.5) * res, p.origin.y() + (k + 0.5) * res);
      if (holds(q)) mark(q.x(), q.y());
    }
}

// A floor's top face within tol_m of floor_z_m right under xy (probed from half a metre above).
bool floor_at(const TriangleMesh& m, const RayCaster& rc, const Vec2& xy, double floor_z_m,
              float tol_m) {
  int tri = -1;
  const float t = rc.cast_one(Vec3f(static_cast<float>(xy.x()), static_cast<float>(xy.y()),
                                    static_cast<float>(floor_z_m + 0.5)),
                              Vec3f(0, 0, -1), 0.6f, &tri);
  if (tri < 0 || std::abs(t - 0.5f) > tol_m) return false;
  const auto& f = m.triangles[tri];
  return (m.vertices[f[1]] - m.vertices[f[0]]).cross(m.vertices[f[2]] - m.vertices[f[0]]).z() > 0;
}

// Area of the upward faces within 0.1 m of height z.
double level_area_m2(const TriangleMesh& m, double z) {
  double a = 0.0;
  for (const auto& f : m.triangles) {
    const Vec3f &p = m.vertices[f[0]], &q = m.vertices[f[1]], &r = m.vertices[f[2]];
    const Vec3f n = (q - p).cross(r - p);
    if (n.z() > 0.9f * n.norm() && std::abs((p.z() + q.z() + r.z()) / 3.0 - z) <= 0.1)
      a += 0.5 * n.norm();
  }
  return a;
}

// Enclosed free cells inside a closed solid (between a wall's two faces, in a cupboard) are no
// inside: a few cells of each enclosed part decide, by the surface straight above them. Nor are
// parts smaller than min_m2 (the corners of an outside the closing in plan_inside leaves).
void drop_solid_parts(Footprint& fp, const TriangleMesh& mesh, const RayCaster& rc, double z,
                      double min_m2) {
  const OccupancyPlan& p = fp.plan;
  const auto part = label_components(fp.inside, p.width, p.height, false);
  const int n = *std::max_element(part.begin(), part.end());
  std::vector<std::vector<std::size_t>> cells(n + 1);
  for (std::size_t i = 0; i < part.size(); ++i)
    if (part[i]) cells[part[i]].push_back(i);
  std::vector<std::uint8_t> solid(n + 1, 0);
  const double cell_m2 = p.resolution_m * p.resolution_m;
  for (int k = 1; k <= n; ++k) {
    if (static_cast<double>(cells[k].size()) * cell_m2 < min_m2) {
      solid[k] = 1;
      continue;
    }
    int votes = 0, cast = 0;
    for (int j = 0; j < 5; ++j) {
      const std::size_t i = cells[k][cells[k].size() * j / 5];
      const Vec2 q =
          p.cell_center(static_cast<double>(i % p.width), static_cast<double>(i / p.width));
      ++cast;
      votes += inside_solid(
          mesh, rc,
          Vec3f(static_cast<float>(q.x()), static_cast<float>(q.y()), static_cast<float>(z)));
    }
    solid[k] = 2 * votes > cast;
  }
  for (std::size_t i = 0; i < part.size(); ++i)
    if (solid[part[i]]) fp.inside[i] = 0;
}

}  // namespace

double floor_level(const TriangleMesh& m) {
  const Bounds3 b = m.bounds();
  if (b.empty()) return 0.0;
  constexpr double kBin = 0.02;
  std::map<long, std::pair<double, double>> area;  // upward area, and area x z, per 2 cm
  for (const auto& f : m.triangles) {
    const Vec3f &p = m.vertices[f[0]], &q = m.vertices[f[1]], &r = m.vertices[f[2]];
    const Vec3f n = (q - p).cross(r - p);
    if (!(n.z() > 0.9f * n.norm())) continue;
    const double z = (p.z() + q.z() + r.z()) / 3.0, a = 0.5 * n.norm();
    auto& bin = area[std::lround(z / kBin)];
    bin.first += a, bin.second += a * z;
  }
  double most = 0.0;
  for (const auto& [k, a] : area) most = std::max(most, a.first);
  for (const auto& [k, a] : area)
    if (a.first >= std::max(1.0, 0.2 * most) && a.second / a.first <= b.min.z() + 0.5)
      return a.second / a.first;
  return b.min.z();
}

Footprint mesh_footprint(const TriangleMesh& mesh, const RayCaster& rc, double floor_z_m,
                         const FootprintSettings& s) {
  Footprint fp;
  const Bounds3 b = mesh.bounds();
  if (b.empty() || !b.min.allFinite() || !b.max.allFinite() || !(s.cell_m > 0)) return fp;
  fp.plan = empty_plan(b, s);
  const float lo = static_cast<float>(floor_z_m + s.obstacle_low_m),
              hi = static_cast<float>(floor_z_m + s.obstacle_high_m);
  for (const auto& t : mesh.triangles) {
    const Vec3f &a = mesh.vertices[t[0]], &bb = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
    if (std::max({a.z(), bb.z(), c.z()}) < lo || std::min({a.z(), bb.z(), c.z()}) > hi) continue;
    const auto poly = clip_to_slab(a, bb, c, lo, hi);
    if (!poly.empty()) mark_polygon(fp.plan, poly);
  }
  const OccupancyPlan& p = fp.plan;
  fp.inside = plan_inside(p, s.seal_gaps_below_m);
  drop_solid_parts(fp, mesh, rc, floor_z_m + 0.5 * (s.obstacle_low_m + s.obstacle_high_m),
                   s.min_part_m2);
  const auto n = std::count(fp.inside.begin(), fp.inside.end(), 1);
  fp.inside_area_m2 = static_cast<double>(n) * p.resolution_m * p.resolution_m;
  if (n == 0) return fp;
  Mask walls(p.cells.size());
  for (std::size_t i = 0; i < walls.size(); ++i) walls[i] = p.cells[i] == OccupancyPlan::kOccupied;
  const auto from_inside = chamfer_distance(fp.inside, p.width, p.height);
  const int reach = static_cast<int>(std::round(3.0 * s.under_walls_m / p.resolution_m));
  fp.under.resize(walls.size());
  for (std::size_t i = 0; i < walls.size(); ++i)
    fp.under[i] = fp.inside[i] || (walls[i] && from_inside[i] <= reach);
  if (const auto cell =
          plan_start_cell(fp.inside, chamfer_distance(walls, p.width, p.height), p.width, p.height))
    fp.start =
        p.cell_center(static_cast<double>(*cell % p.width), static_cast<double>(*cell / p.width));
  return fp;
}

double floored_fraction(const Footprint& fp, const TriangleMesh& mesh, const RayCaster& rc,
                        double floor_z_m) {
  const OccupancyPlan& p = fp.plan;
  const int step = std::max(1, static_cast<int>(std::round(0.2 / p.resolution_m)));
  std::size_t probed = 0, floored = 0;
  for (int r = 0; r < p.height; r += step)
    for (int c = 0; c < p.width; c += step) {
      if (!fp.inside[static_cast<std::size_t>(r) * p.width + c]) continue;
      const Vec2 q = p.cell_center(c, r);
      ++probed;
      floored += floor_at(mesh, rc, q, floor_z_m, 0.1f);
    }
  // Nothing probed (an inside too thin for the lattice): nothing to judge, the mesh stays as it is.
  return probed ? static_cast<double>(floored) / static_cast<double>(probed) : 1.0;
}

namespace {

// The footprint as the world's inside (walls included, as for plans), its floor area and start.
void take_inside(World& w, const Footprint& fp) {
  const OccupancyPlan& p = fp.plan;
  w.inside = {p.width, p.height, p.resolution_m, 0.0, p.origin, fp.under};
  w.floor_area_m2 = fp.inside_area_m2;
}

void take_start(World& w, const Footprint& fp, const RayCaster& rc) {
  if (w.start || !fp.start) return;
  const Vec2 s = *fp.start;
  if (!floor_at(w.mesh, rc, s, w.floor_z_m, 0.05f)) return;  // no floor there: a mission picks one
  w.start = Pose2{s.x(), s.y(), 0.0};
  w.notes.push_back(
      "start chosen by rule: the cell of the largest area the walls enclose farthest from any "
      "wall");
}

void add_everywhere(World& w, double z) {
  const Bounds3 b = w.mesh.bounds();
  const Vec3 lo = b.min - Vec3(1, 1, 0), hi = b.max + Vec3(1, 1, 0);
  const float zf = static_cast<float>(z);
  w.mesh.add_quad(Vec3f(lo.x(), lo.y(), zf), Vec3f(hi.x(), lo.y(), zf), Vec3f(hi.x(), hi.y(), zf),
                  Vec3f(lo.x(), hi.y(), zf));
}

void settle_ground_plane(World& w, double z, const Footprint& fp, const MeshFloorSettings& s) {
  if (s.ground_plane == GroundPlane::kEverywhere) {
    add_everywhere(w, z);
    w.notes.push_back("ground plane: floor under the whole world (mesh.ground_plane: everywhere)");
    return;
  }
  if (!fp.encloses()) {
    add_everywhere(w, z);
    w.warnings.push_back(
        "the walls enclose no area (an opening wider than " +
        fmt_g(s.footprint.seal_gaps_below_m, 3) +
        " m to the outside?): the ground plane floors the whole world, outside included");
    return;
  }
  add_plan_floor(w.mesh, fp.plan, fp.under, z);
  take_inside(w, fp);
  w.notes.push_back("ground plane: floor only under the building's footprint, " +
                    fmt_g(fp.inside_area_m2, 4) +
                    " m2 enclosed by its walls (mesh.ground_plane: everywhere for all of it)");
}

}  // namespace

void settle_mesh_floor(World& w, std::optional<double> ground_plane_z, const MeshFloorSettings& s,
                       const std::string& source) {
  if (w.mesh.empty()) return;
  w.floor_z_m = ground_plane_z ? *ground_plane_z : floor_level(w.mesh);
  const RayCaster rc(w.mesh);
  const Footprint fp = mesh_footprint(w.mesh, rc, w.floor_z_m, s.footprint);
  if (ground_plane_z) {
    settle_ground_plane(w, *ground_plane_z, fp, s);
    take_start(w, fp, RayCaster(w.mesh));
    return;
  }
  if (!fp.encloses()) {
    if (level_area_m2(w.mesh, w.floor_z_m) >= 1.0) return;  // open ground: its own floor
    const std::string what = "the mesh has no floor and its walls enclose no area";
    if (!s.add_missing_floor)
      throw Error(source, what + ": add a floor, or set mesh.add_missing_floor: true");
    add_everywhere(w, w.floor_z_m);
    w.warnings.push_back(what + ": a floor was added under all of it at z = " +
                         fmt_g(w.floor_z_m, 3) + " m (mesh.add_missing_floor: false refuses)");
    return;
  }
  const double frac = floored_fraction(fp, w.mesh, rc, w.floor_z_m);
  if (frac >= 0.5) {
    w.floor_area_m2 = frac * fp.inside_area_m2;
    w.notes.push_back("floor area: the floor its walls enclose, clear of furniture (" +
                      fmt_g(fp.inside_area_m2, 4) + " m2 enclosed, " + fmt_g(100.0 * frac, 3) +
                      " % of it floored)");
    take_start(w, fp, rc);
    return;
  }
  const std::string what = "the mesh has floor under " + fmt_g(100.0 * frac, 3) + " % of the " +
                           fmt_g(fp.inside_area_m2, 4) + " m2 its walls enclose";
  if (!s.add_missing_floor)
    throw Error(source, what + ": add a floor, or set mesh.add_missing_floor: true");
  add_plan_floor(w.mesh, fp.plan, fp.under, w.floor_z_m);
  take_inside(w, fp);
  w.warnings.push_back(what + ": a floor was added there at z = " + fmt_g(w.floor_z_m, 3) +
                       " m (mesh.add_missing_floor: false refuses such a mesh)");
  take_start(w, fp, RayCaster(w.mesh));
}

}  // namespace gridnbv
