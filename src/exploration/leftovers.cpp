#include "gridnbv/exploration/leftovers.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <queue>
#include <sstream>

#include "gridnbv/core/format.hpp"
#include "gridnbv/core/raster_distance.hpp"
#include "gridnbv/exploration/door_choice.hpp"
#include "gridnbv/grid/cell_groups.hpp"
#include "gridnbv/planning/frontier.hpp"

namespace gridnbv {

namespace {

struct Cluster {
  std::size_t cells = 0;
  Vec2 sum = Vec2::Zero();
  bool reachable = false, step = false;
};

// Frontiers (is_frontier_cell: explored ground next to unknown floor) of 20 cells or more,
// largest first.
std::vector<Cluster> frontier_clusters(const NavGrid& grid, const PathField& field) {
  // (The grid's border row stays out: its neighbours are off the grid.)
  auto frontier = [&](int x, int y) {
    return x >= 1 && y >= 1 && x + 1 < grid.width() && y + 1 < grid.height() &&
           is_frontier_cell(grid, x, y);
  };
  std::vector<Cluster> clusters;
  for (const CellGroup& g : cell_groups(grid, frontier)) {
    if (g.size() < 20) continue;
    Cluster c;
    c.cells = g.size();
    for (const auto& p : g) {
      c.sum += grid.cell_center(p.x(), p.y());
      for (int dy = -2; dy <= 2; ++dy)
        for (int dx = -2; dx <= 2; ++dx) {
          c.reachable = c.reachable || field.reachable(p.x() + dx, p.y() + dy);
          c.step = c.step || grid.is_step(p.x() + dx, p.y() + dy);
        }
    }
    clusters.push_back(c);
  }
  std::sort(clusters.begin(), clusters.end(),
            [](const Cluster& a, const Cluster& b) { return a.cells > b.cells; });
  return clusters;
}

// Issue 20, item 4: why the planner cannot reach a place, in metres. Per cell of known ground,
// the widest way from the robot (a maximin search over 8-neighbours): the largest clearance
// (cell centre to the nearest low obstacle or step cell's centre, the measure the grid's
// inflation uses) that some way keeps all along, and where that way is narrowest.
class WidestWays {
 public:
  WidestWays(const NavGrid& g, const Vec2& robot) : g_(g) {
    const int w = g.width(), h = g.height();
    const std::size_t n = static_cast<std::size_t>(w) * h;
    std::vector<std::uint8_t> seed(n, 0);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) seed[g.index(x, y)] = g.has_low_obstacle(x, y) || g.is_step(x, y);
    const std::vector<float> d2 = euclidean_distance_sq(seed, w, h);
    clear_.resize(n);
    for (std::size_t i = 0; i < n; ++i) clear_[i] = std::sqrt(d2[i]) * g.cell_m();
    widest_.assign(n, -1.0f);
    narrowest_.assign(n, -1);
    const auto start = g.cell_of(robot);
    if (!start) return;
    const auto ground = [&](int x, int y) {
      return g.contains(x, y) && (g.cell(x, y).flags & (kGround | kStep)) == kGround;
    };
    using Item = std::pair<float, std::int32_t>;  // the way's width so far, the cell
    std::priority_queue<Item> open;
    const auto s0 = static_cast<std::int32_t>(g.index(start->x(), start->y()));
    widest_[s0] = std::numeric_limits<float>::infinity(), narrowest_[s0] = s0;
    open.push({widest_[s0], s0});
    while (!open.empty()) {
      const auto [width, i] = open.top();
      open.pop();
      if (width < widest_[i]) continue;
      const int x = i % w, y = i / w;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          if ((dx == 0 && dy == 0) || !ground(x + dx, y + dy)) continue;
          const auto j = static_cast<std::int32_t>(g.index(x + dx, y + dy));
          const float wj = std::min(width, clear_[j]);
          if (wj <= widest_[j]) continue;
          widest_[j] = wj, narrowest_[j] = clear_[j] < width ? j : narrowest_[i];
          open.push({wj, j});
        }
    }
  }
  // The widest way to the cells within 2 cells of p: its width (-1: none) and narrowest spot.
  std::pair<double, Vec2> to(const Vec2& p) const {
    std::pair<double, Vec2> best{-1.0, p};
    const auto c = g_.cell_of(p);
    if (!c) return best;
    for (int dy = -2; dy <= 2; ++dy)
      for (int dx = -2; dx <= 2; ++dx) {
        if (!g_.contains(c->x() + dx, c->y() + dy)) continue;
        const std::size_t i = g_.index(c->x() + dx, c->y() + dy);
        if (widest_[i] > best.first) {
          const int k = narrowest_[i];
          best = {std::isfinite(widest_[i]) ? widest_[i] : 1e9,
                  g_.cell_center(k % g_.width(), k / g_.width())};
        }
      }
    return best;
  }

 private:
  const NavGrid& g_;
  std::vector<float> clear_, widest_;
  std::vector<std::int32_t> narrowest_;
};

// Why the planner's path field does not reach p: no way over known ground, a way too narrow for
// the footprint, or one the footprint fits through but the planner's clearance does not.
std::string why_unreachable(const WidestWays& ways, const Vec2& p, const NavGrid& g,
                            double footprint_m, const char* otherwise) {
  const auto [width, at] = ways.to(p);
  const double need = g.settings().passage_radius_m;
  std::ostringstream o;
  o.precision(2);
  o << std::fixed;
  if (width < 0) return "unreachable: no way over known ground (a step, or floor not seen)";
  if (width < footprint_m)
    o << "unreachable: too narrow for the robot: the widest way leaves " << width
      << " m from its centre to an obstacle at " << fmt_xy(at) << ", the footprint needs "
      << footprint_m << " m";
  else if (width <= need)
    o << "unreachable for the planner: the footprint (" << footprint_m
      << " m) fits, but the widest way narrows to " << width << " m at " << fmt_xy(at)
      << " and a path needs more than grid.passage_radius_m = " << need << " m";
  else
    return otherwise;
  return o.str();
}

}  // namespace

std::vector<Leftover> explain_leftovers(const NavGrid& grid, const std::vector<GridDoor>& doors,
                                        const Pose2& robot, std::span<const Vec2> crossed,
                                        std::span<const Vec2> failed, const char* why_frontier_left,
                                        double footprint_m) {
  std::vector<Leftover> out;
  const PathField field(grid, {robot.x, robot.y});
  std::optional<WidestWays> ways;  // only when something is unreachable (a search of the grid)
  const auto why = [&](const Vec2& p, const char* otherwise) {
    if (!ways) ways.emplace(grid, Vec2(robot.x, robot.y));
    return why_unreachable(*ways, p, grid, footprint_m, otherwise);
  };
  const auto reached = [&](const Vec2& p) {
    const auto c = grid.cell_of(p);
    if (!c) return false;
    for (int dy = -2; dy <= 2; ++dy)
      for (int dx = -2; dx <= 2; ++dx)
        if (field.reachable(c->x() + dx, c->y() + dy)) return true;
    return false;
  };
  for (const auto& d : doors) {
    std::string reason = near_any(crossed, d.center, 0.4) ? "crossed, the room beyond explored"
                         : near_any(failed, d.center, 0.4)
                             ? "the far side is not drivable (step, obstacle or too narrow)"
                         : !d.open()         ? "both sides explored"
                         : reached(d.center) ? "open, reachable, not entered"
                                             : why(d.center, "unreachable from the robot");
    out.push_back({"door at " + fmt_xy(d.center) + (d.has_lintel ? "" : " (no lintel)"), reason});
  }
  const std::vector<Cluster> clusters = frontier_clusters(grid, field);
  const double cell2 = grid.cell_m() * grid.cell_m();
  for (std::size_t i = 0; i < clusters.size() && i < 20; ++i) {
    const auto& c = clusters[i];
    std::ostringstream o;
    o.precision(3);
    o << "frontier at " << fmt_xy(c.sum / static_cast<double>(c.cells)) << ", " << c.cells * cell2
      << " m2";
    const Vec2 centre = c.sum / static_cast<double>(c.cells);
    out.push_back({o.str(), c.reachable ? std::string(why_frontier_left)
                            : c.step    ? std::string("behind a step (not drivable)")
                                        : why(centre, "unreachable (no drivable path)")});
  }
  if (clusters.size() > 20)
    out.push_back({std::to_string(clusters.size() - 20) + " smaller frontiers", "not listed"});
  return out;
}

}  // namespace gridnbv
