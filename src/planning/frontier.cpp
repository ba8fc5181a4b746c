#include "gridnbv/planning/frontier.hpp"

#include <algorithm>
#include <cmath>
#include <queue>
#include <sstream>

#include "gridnbv/core/error.hpp"
#include "gridnbv/core/format.hpp"
#include "gridnbv/grid/cell_groups.hpp"

namespace gridnbv {

void FrontierSettings::validate() const {
  auto bad = [](const std::string& m) { throw Error("frontier", m); };
  if (!(potential_scale >= 0) || !(gain_scale >= 0))
    bad("potential_scale and gain_scale must be >= 0");
  if (!(min_frontier_size_m >= 0)) bad("min_frontier_size_m must be >= 0");
  if (!(goal_radius_m >= 0 && goal_radius_m <= 10)) bad("goal_radius_m must lie in [0, 10]");
  if (!(blacklist_radius_m >= 0)) bad("blacklist_radius_m must be >= 0");
}

namespace {

// Unknown floor (floor_known in path.hpp; outside the grid too).
bool unknown(const NavGrid& g, int x, int y) { return !floor_known(g, x, y); }

}  // namespace

bool is_frontier_cell(const NavGrid& g, int x, int y) {
  if (!g.is_ground(x, y)) return false;
  return unknown(g, x + 1, y) || unknown(g, x - 1, y) || unknown(g, x, y + 1) ||
         unknown(g, x, y - 1);
}

namespace {

// A box of cells around a frontier and each one's distance (in cells) to it around low obstacles
// (Dijkstra up to R): a goal must see the frontier, not stand behind a wall from it.
struct ReachBox {
  Eigen::Vector2i lo, hi;
  int bw = 0;
  std::vector<float> dist;
  float& at(int x, int y) { return dist[static_cast<std::size_t>(y - lo.y()) * bw + (x - lo.x())]; }
};

ReachBox distances_to(const NavGrid& g, const Frontier& f, Eigen::Vector2i lo, Eigen::Vector2i hi,
                      int R) {
  ReachBox box{lo, hi, hi.x() - lo.x() + 1, {}};
  box.dist.assign(static_cast<std::size_t>(box.bw) * (hi.y() - lo.y() + 1), 1e9f);
  using Item = std::pair<float, Eigen::Vector2i>;
  auto later = [](const Item& p, const Item& q) { return p.first > q.first; };
  std::priority_queue<Item, std::vector<Item>, decltype(later)> open(later);
  for (const auto& c : f.cells) box.at(c.x(), c.y()) = 0.f, open.push({0.f, c});
  while (!open.empty()) {
    const auto [d, c] = open.top();
    open.pop();
    if (d > box.at(c.x(), c.y())) continue;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int nx = c.x() + dx, ny = c.y() + dy;
        if ((dx == 0 && dy == 0) || nx < lo.x() || ny < lo.y() || nx > hi.x() || ny > hi.y() ||
            !g.contains(nx, ny) || g.has_low_obstacle(nx, ny))
          continue;
        const float nd = d + ((dx != 0 && dy != 0) ? 1.41421356f : 1.f);
        if (nd > static_cast<float>(R) || nd >= box.at(nx, ny)) continue;
        box.at(nx, ny) = nd;
        open.push({nd, {nx, ny}});
      }
  }
  return box;
}

// Goal: the reachable cell nearest to the centroid within goal_radius_m of a frontier cell (the
// frontier itself is often too close to a wall to stand on).
void find_goal(const NavGrid& g, const PathField& field, Frontier& f, int R) {
  Eigen::Vector2i lo = f.cells.front(), hi = lo;
  for (const auto& c : f.cells) lo = lo.cwiseMin(c), hi = hi.cwiseMax(c);
  lo -= Eigen::Vector2i(R, R), hi += Eigen::Vector2i(R, R);
  ReachBox box = distances_to(g, f, lo, hi, R);
  double best = 1e300;
  for (int yy = std::max(0, lo.y()); yy <= std::min(g.height() - 1, hi.y()); ++yy)
    for (int xx = std::max(0, lo.x()); xx <= std::min(g.width() - 1, hi.x()); ++xx) {
      if (box.at(xx, yy) > static_cast<float>(R) || !g.is_drivable(xx, yy) ||
          !field.reachable(xx, yy) || !footprint_known(g, xx, yy, g.settings().robot_radius_m))
        continue;
      const double d = (g.cell_center(xx, yy) - f.centroid).squaredNorm();
      if (d < best)
        best = d, f.goal = g.cell_center(xx, yy), f.path_m = field.distance(xx, yy),
        f.reachable = true;
    }
}

// Face the frontier: its centroid, or, standing on it, its unknown side.
double facing(const NavGrid& g, const Frontier& f) {
  Vec2 dir = f.centroid - f.goal;
  if (dir.norm() < 0.5) {
    dir = Vec2::Zero();
    for (const auto& c : f.cells)
      for (const auto& [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}})
        if (unknown(g, c.x() + dx, c.y() + dy)) dir += Vec2(dx, dy);
  }
  return dir.squaredNorm() > 0 ? std::atan2(dir.y(), dir.x()) : 0.0;
}

}  // namespace

FrontierResult find_frontiers(const NavGrid& g, const PathField& field, const FrontierSettings& s,
                              std::span<const Vec2> blacklist) {
  s.validate();
  FrontierResult out;
  const double cell = g.cell_m();
  const int R = static_cast<int>(std::ceil(s.goal_radius_m / cell));
  for (CellGroup& cells : cell_groups(g, [&](int x, int y) { return is_frontier_cell(g, x, y); })) {
    Frontier f;
    f.cells = std::move(cells);
    f.size_m = static_cast<double>(f.cells.size()) * cell;
    if (f.size_m < s.min_frontier_size_m) continue;
    ++out.candidates;
    for (const auto& c : f.cells) f.centroid += g.cell_center(c.x(), c.y());
    f.centroid /= static_cast<double>(f.cells.size());
    find_goal(g, field, f, R);
    if (f.reachable) {
      ++out.reachable;
      f.cost = s.potential_scale * f.path_m - s.gain_scale * f.size_m;
      f.heading = facing(g, f);
      f.blacklisted = std::any_of(blacklist.begin(), blacklist.end(), [&](const Vec2& b) {
        return (b - f.goal).norm() < s.blacklist_radius_m;
      });
      out.blacklisted += f.blacklisted;
    }
    out.frontiers.push_back(std::move(f));
  }
  std::stable_sort(
      out.frontiers.begin(), out.frontiers.end(), [](const Frontier& a, const Frontier& b) {
        const bool ua = a.reachable && !a.blacklisted, ub = b.reachable && !b.blacklisted;
        if (ua != ub) return ua;
        return ua && a.cost < b.cost;
      });
  return out;
}

FrontierPlanner::FrontierPlanner(const FrontierSettings& s) : s_(s) { s_.validate(); }

ViewPlan FrontierPlanner::decide(const MapModel& map, const ViewRequest& request) {
  const NavGrid& grid = map.grid();
  const PathField field(grid, Vec2(request.robot.x, request.robot.y));
  const FrontierResult fr = find_frontiers(grid, field, s_, blacklist_);
  ViewPlan v;
  const Frontier* f = fr.best();
  if (!f) {
    std::ostringstream o;
    o << "no frontier left (" << fr.candidates << " frontiers: " << fr.candidates - fr.reachable
      << " unreachable, " << fr.blacklisted << " blacklisted)";
    v.note = o.str();
    return v;
  }
  v.path = plan_path(grid, field, f->goal);
  v.position = f->goal;
  v.heading = f->heading;
  v.quality = -f->cost;
  if (!v.path.reachable) {
    v.outcome = ViewPlan::Outcome::kRetry;
    v.note = "frontier goal " + fmt_xy(f->goal) + " blacklisted: " + v.path.reason;
    blacklist_.push_back(f->goal);
    return v;
  }
  v.outcome = ViewPlan::Outcome::kView;
  std::ostringstream o;
  o.precision(3);
  o << "frontier at " << fmt_xy(f->centroid) << ", " << f->size_m << " m: goal " << fmt_xy(f->goal)
    << " heading " << rad2deg(f->heading) << " deg, path " << f->path_m << " m, cost " << f->cost
    << " (" << fr.reachable << " reachable frontiers)";
  v.note = o.str();
  return v;
}

std::string FrontierPlanner::viewed(const ViewPlan& view, bool progress) {
  if (progress) return {};
  blacklist_.push_back(view.position);
  return "frontier goal " + fmt_xy(view.position) + " blacklisted: its image added little";
}

}  // namespace gridnbv
