#include "gridnbv/grid/doors.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <deque>

#include "gridnbv/core/error.hpp"
#include "gridnbv/core/raster_openings.hpp"
#include "gridnbv/grid/cell_groups.hpp"

namespace gridnbv {

void DoorSettings::validate() const {
  if (!(robot_width_m > 0 && robot_width_m < door_max_width_m))
    throw Error("doors", "need 0 < robot_width_m < door_max_width_m");
  if (!(max_wall_thickness_m > 0)) throw Error("doors", "max_wall_thickness_m must be > 0");
  if (!(side_explored_share > 0 && side_explored_share <= 1))
    throw Error("doors", "side_explored_share must lie in (0, 1]");
  if (!(side_probe_m > 0)) throw Error("doors", "side_probe_m must be > 0");
}

namespace {

using Cells = CellGroup;

struct Shape {
  Vec2 center, along, normal;
  double length, depth;
};

// Principal axes of a group of cells: its extent along the long axis is the opening's width.
Shape shape_of(const NavGrid& g, const Cells& cells) {
  Vec2 mean = Vec2::Zero();
  for (const auto& c : cells) mean += g.cell_center(c.x(), c.y());
  mean /= static_cast<double>(cells.size());
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (const auto& c : cells) {
    const Vec2 d = g.cell_center(c.x(), c.y()) - mean;
    cov += d * d.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(cov);
  Vec2 along = es.eigenvectors().col(1);
  // Grid-aligned openings are the rule indoors: snap near-axis directions to the axis.
  if (std::abs(along.x()) > 0.97) along = Vec2(along.x() > 0 ? 1 : -1, 0);
  if (std::abs(along.y()) > 0.97) along = Vec2(0, along.y() > 0 ? 1 : -1);
  const Vec2 normal(-along.y(), along.x());
  double a0 = 1e9, a1 = -1e9, n0 = 1e9, n1 = -1e9;
  for (const auto& c : cells) {
    const Vec2 d = g.cell_center(c.x(), c.y()) - mean;
    a0 = std::min(a0, d.dot(along)), a1 = std::max(a1, d.dot(along));
    n0 = std::min(n0, d.dot(normal)), n1 = std::max(n1, d.dot(normal));
  }
  const double cm = g.cell_m();
  return {mean + along * (0.5 * (a0 + a1)) + normal * (0.5 * (n0 + n1)), along, normal,
          a1 - a0 + cm, n1 - n0 + cm};
}

bool wall_at(const NavGrid& g, const Vec2& p) {
  const auto c = g.cell_of(p);
  return c && g.is_wall(c->x(), c->y());
}

// Share of explored cells in the half-disk of radius r beyond the opening on one side.
double explored_share(const NavGrid& g, const Vec2& from, const Vec2& normal, double r) {
  const double cm = g.cell_m();
  int n = 0, seen = 0;
  for (double a = -r; a <= r; a += cm)
    for (double b = cm; b <= r; b += cm) {
      if (a * a + b * b > r * r) continue;
      ++n;
      const auto c = g.cell_of(from + normal * b + Vec2(-normal.y(), normal.x()) * a);
      seen += c && g.is_explored(c->x(), c->y());
    }
  return n ? static_cast<double>(seen) / n : 0.0;
}

// Wall cells just past both ends of the opening, along it: the jambs.
bool has_jambs(const NavGrid& g, const Shape& s) {
  const double cm = g.cell_m();
  for (const double side : {-1.0, 1.0}) {
    bool found = false;
    for (int k = 1; k <= 3 && !found; ++k)
      for (double off : {-0.5 * s.depth + 0.5 * cm, 0.0, 0.5 * s.depth - 0.5 * cm})
        found = found || wall_at(g, s.center + s.along * side * (0.5 * s.length + (k - 0.5) * cm) +
                                        s.normal * off);
    if (!found) return false;
  }
  return true;
}

GridDoor make_door(const NavGrid& g, const Shape& s, bool lintel, int cells,
                   const DoorSettings& ds) {
  GridDoor d;
  d.center = s.center;
  d.normal = s.normal;
  d.width_m = s.length;
  d.depth_m = s.depth;
  d.has_lintel = lintel;
  d.cells = cells;
  for (int k = 0; k < 2; ++k) {
    const Vec2 n = s.normal * (k == 0 ? -1.0 : 1.0);
    d.side_explored[k] = explored_share(g, s.center + n * (0.5 * s.depth), n, ds.side_probe_m) >=
                         ds.side_explored_share;
  }
  return d;
}

// An opening's width lies between the robot's and a door's, and it is no deeper than a wall.
bool door_shaped(const NavGrid& g, const Shape& sh, const DoorSettings& s) {
  return sh.length >= s.robot_width_m && sh.length <= s.door_max_width_m &&
         sh.depth <= s.max_wall_thickness_m + g.cell_m() && has_jambs(g, sh);
}

// Openings with a lintel (Sec. IV): high obstacle and no low one, with floor seen below (a wall
// whose lower part hides behind a cupboard also shows only its top, but no floor), bordering a
// wall. Cells without floor within two cells of such a cell join it: the floor right under a
// lintel is seen only sparsely, and a door must not fall apart into pieces.
void find_lintel_doors(const NavGrid& g, const DoorSettings& s, std::vector<GridDoor>& doors) {
  auto bare_lintel = [&](int x, int y) {
    return g.has_high_obstacle(x, y) && !g.has_low_obstacle(x, y);
  };
  auto floor_lintel = [&](int x, int y) { return bare_lintel(x, y) && g.has(x, y, kHasFloor); };
  auto lintel = [&](int x, int y) {
    if (!bare_lintel(x, y)) return false;
    for (int dy = -2; dy <= 2; ++dy)
      for (int dx = -2; dx <= 2; ++dx)
        if (floor_lintel(x + dx, y + dy)) return true;
    return false;
  };
  for (const Cells& c : cell_groups(g, lintel)) {
    bool borders_wall = false;
    for (const auto& p : c)
      for (int dy = -1; dy <= 1 && !borders_wall; ++dy)
        for (int dx = -1; dx <= 1 && !borders_wall; ++dx)
          borders_wall = g.is_wall(p.x() + dx, p.y() + dy);
    if (!borders_wall) continue;
    const Shape sh = shape_of(g, c);
    if (door_shaped(g, sh, s))
      doors.push_back(make_door(g, sh, true, static_cast<int>(c.size()), s));
  }
}

// Beyond the paper: openings without a lintel (core/raster_openings.hpp: between two wall runs,
// no deeper than a wall, into space wider than themselves on both sides, which meet nearby only
// through them); ground in them and nothing overhead. What is not seen yet counts as space
// beyond a side: a door into an unexplored room. None within 0.5 m of a door found.
void find_gap_doors(const NavGrid& g, const DoorSettings& s, std::vector<GridDoor>& doors) {
  std::vector<OpeningCell> cells(static_cast<std::size_t>(g.width()) * g.height());
  for (int y = 0; y < g.height(); ++y)
    for (int x = 0; x < g.width(); ++x)
      cells[g.index(x, y)] =
          g.is_wall(x, y) ? OpeningCell::kWall
          : g.is_explored(x, y) && g.is_ground(x, y) && !g.has_high_obstacle(x, y)
              ? OpeningCell::kFree
              : OpeningCell::kOther;
  OpeningSettings o;
  o.min_width_m = s.robot_width_m;
  o.max_width_m = s.door_max_width_m;
  o.max_depth_m = s.max_wall_thickness_m;
  o.other_is_open = true;
  for (const RasterOpening& r : find_openings(cells, g.width(), g.height(), g.cell_m(), o)) {
    const Vec2 c = 0.5 * (g.cell_center(r.c0, r.r0) + g.cell_center(r.c1, r.r1));
    bool duplicate = false;
    for (const auto& d : doors) duplicate = duplicate || (d.center - c).norm() < 0.5;
    if (duplicate) continue;
    // An opening along the rows (x) sits in a wall running along x: its normal is y.
    const Vec2 along = r.along_rows ? Vec2::UnitX() : Vec2::UnitY();
    const Shape sh{c, along, Vec2(-along.y(), along.x()), r.width_m, r.depth_m};
    const int n = (r.c1 - r.c0 + 1) * (r.r1 - r.r0 + 1);
    doors.push_back(make_door(g, sh, false, n, s));
  }
}

}  // namespace

std::vector<GridDoor> find_doors(const NavGrid& g, const DoorSettings& s) {
  s.validate();
  std::vector<GridDoor> doors;
  if (g.empty()) return doors;
  find_lintel_doors(g, s, doors);
  if (s.find_openings_without_lintel) find_gap_doors(g, s, doors);
  return doors;
}

}  // namespace gridnbv
