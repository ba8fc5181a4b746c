#include "gridnbv/planning/path.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

namespace gridnbv {

PathField::PathField(const NavGrid& g, const Vec2& start) : g_(g) {
  const std::size_t n = static_cast<std::size_t>(g.width()) * g.height();
  dist_.assign(n, std::numeric_limits<float>::infinity());
  parent_.assign(n, -1);
  const auto s = g.cell_of(start);
  if (!s) return;
  start_ = *s;
  start_ok_ = true;
  const float cm = static_cast<float>(g.cell_m());
  const float diag = cm * std::sqrt(2.0f);
  using Item = std::pair<float, std::int32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> q;
  const std::int32_t si = static_cast<std::int32_t>(g.index(s->x(), s->y()));
  dist_[si] = 0.0f;
  q.push({0.0f, si});
  const int w = g.width();
  const bool start_floor = g.is_ground(s->x(), s->y());
  const double start_z = start_floor ? g.min_z(s->x(), s->y()) : 0.0;
  const int dx[8] = {1, -1, 0, 0, 1, 1, -1, -1}, dy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  const float tight_factor = 1.0f + static_cast<float>(g.settings().passage_cost);
  while (!q.empty()) {
    const auto [d, i] = q.top();
    q.pop();
    if (d > dist_[i]) continue;
    ++reached_;
    const int x = i % w, y = i / w;
    // From an undrivable cell (the robot stands too close to something just seen) the search may
    // go on through obstacle-free ground, for at most the inflation radius, until it reaches
    // passable cells: the way out. Step cells on the robot's own level count as ground then (it
    // may stand on a step's edge band, seen as a step only once it got there), never those across
    // the step. Passable cells lead only to passable cells.
    const bool escaping =
        !g.is_passable(x, y) && d < static_cast<float>(g.settings().robot_radius_m);
    auto passable = [&](int cx, int cy) {
      if (g.is_passable(cx, cy)) return true;
      if (!escaping || !g.is_ground(cx, cy) || g.has_low_obstacle(cx, cy)) return false;
      return !g.is_step(cx, cy) ||
             (start_floor && std::abs(g.min_z(cx, cy) - start_z) <= g.settings().step_max_m);
    };
    for (int k = 0; k < 8; ++k) {
      const int nx = x + dx[k], ny = y + dy[k];
      if (!passable(nx, ny)) continue;
      // A diagonal step must not cut the corner of an impassable cell.
      if (k >= 4 && (!passable(x + dx[k], y) || !passable(x, y + dy[k]))) continue;
      const std::int32_t j = static_cast<std::int32_t>(g.index(nx, ny));
      // Closer than robot_radius_m to an obstacle (a narrow door) costs more, a diagonal step past
      // such a cell's corner too (issue 20, item 4).
      const bool clear = g.is_drivable(nx, ny) &&
                         (k < 4 || (g.is_drivable(x + dx[k], y) && g.is_drivable(x, y + dy[k])));
      const float nd = d + (k < 4 ? cm : diag) * (clear ? 1.0f : tight_factor);
      if (nd < dist_[j]) {
        dist_[j] = nd;
        parent_[j] = i;
        q.push({nd, j});
      }
    }
  }
}

bool floor_known(const NavGrid& g, int ix, int iy) {
  return g.is_ground(ix, iy) || g.has_low_obstacle(ix, iy) || g.is_step(ix, iy) ||
         g.is_void(ix, iy);
}

bool footprint_known(const NavGrid& g, int ix, int iy, double radius_m) {
  const int r = static_cast<int>(std::ceil(radius_m / g.cell_m()));
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = -r; dx <= r; ++dx)
      if (dx * dx + dy * dy <= r * r && !floor_known(g, ix + dx, iy + dy)) return false;
  return true;
}

double PathField::distance(int ix, int iy) const {
  if (!g_.contains(ix, iy)) return std::numeric_limits<double>::infinity();
  return dist_[g_.index(ix, iy)];
}

std::vector<Eigen::Vector2i> PathField::cells_to(int ix, int iy) const {
  std::vector<Eigen::Vector2i> out;
  if (!reachable(ix, iy)) return out;
  for (std::int32_t i = static_cast<std::int32_t>(g_.index(ix, iy)); i >= 0; i = parent_[i])
    out.emplace_back(i % g_.width(), i / g_.width());
  std::reverse(out.begin(), out.end());
  return out;
}

bool line_is_free(const NavGrid& g, const Eigen::Vector2i& a, const Eigen::Vector2i& b,
                  bool passable_ok) {
  const auto free = [&](int x, int y) {
    return passable_ok ? g.is_passable(x, y) : g.is_drivable(x, y);
  };
  // Supercover traversal of the segment between the cell centres (Amanatides & Woo).
  int x = a.x(), y = a.y();
  const int sx = b.x() > a.x() ? 1 : -1, sy = b.y() > a.y() ? 1 : -1;
  const double ddx = std::abs(b.x() - a.x()), ddy = std::abs(b.y() - a.y());
  double tx = ddx > 0 ? 0.5 / ddx : std::numeric_limits<double>::infinity();
  double ty = ddy > 0 ? 0.5 / ddy : std::numeric_limits<double>::infinity();
  const double stx = ddx > 0 ? 1.0 / ddx : 0, sty = ddy > 0 ? 1.0 / ddy : 0;
  if (!free(x, y)) return false;
  while (x != b.x() || y != b.y()) {
    if (std::abs(tx - ty) < 1e-12) {  // through a corner: both side cells count
      if (!free(x + sx, y) || !free(x, y + sy)) return false;
      x += sx, y += sy, tx += stx, ty += sty;
    } else if (tx < ty) {
      x += sx, tx += stx;
    } else {
      y += sy, ty += sty;
    }
    if (!free(x, y)) return false;
  }
  return true;
}

std::vector<Eigen::Vector2i> straight_segments(const NavGrid& g,
                                               const std::vector<Eigen::Vector2i>& path) {
  std::vector<Eigen::Vector2i> out;
  if (path.empty()) return out;
  out.push_back(path.front());
  std::size_t from = 0;
  while (from + 1 < path.size()) {
    std::size_t last = from + 1;  // the next path cell is always reachable along the path
    // A line may cross cells closer to an obstacle than drivable ones only where the path
    // itself does (a narrow door), never to cut a corner it kept clear of.
    bool tight = !g.is_drivable(path[from].x(), path[from].y()) ||
                 !g.is_drivable(path[from + 1].x(), path[from + 1].y());
    for (std::size_t k = from + 2; k < path.size(); ++k) {
      tight = tight || !g.is_drivable(path[k].x(), path[k].y());
      if (!line_is_free(g, path[from], path[k], tight)) break;
      last = k;
    }
    out.push_back(path[last]);
    from = last;
  }
  return out;
}

PathResult plan_path(const NavGrid& g, const PathField& field, const Vec2& goal) {
  PathResult r;
  if (!field.start_in_grid()) {
    r.reason = "the start lies outside the grid";
    return r;
  }
  const auto c = g.cell_of(goal);
  if (!c) {
    r.reason = "the goal lies outside the grid";
    return r;
  }
  if (!g.is_drivable(c->x(), c->y())) {
    r.reason = g.is_explored(c->x(), c->y())
                   ? "the goal cell is not drivable (obstacle, step or too close to one)"
                   : "the goal cell is unexplored";
    return r;
  }
  if (!field.reachable(c->x(), c->y())) {
    r.reason = "no drivable path from the start to the goal";
    return r;
  }
  const auto cells = field.cells_to(c->x(), c->y());
  r.reachable = true;
  for (std::size_t i = 1; i < cells.size(); ++i)
    r.length_m += (cells[i] - cells[i - 1]).cast<double>().norm() * g.cell_m();
  for (const auto& p : straight_segments(g, cells))
    r.waypoints.push_back(g.cell_center(p.x(), p.y()));
  for (std::size_t i = 1; i < r.waypoints.size(); ++i)
    r.segments_length_m += (r.waypoints[i] - r.waypoints[i - 1]).norm();
  return r;
}

}  // namespace gridnbv
