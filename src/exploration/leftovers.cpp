#include "gridnbv/exploration/leftovers.hpp"

#include <algorithm>
#include <sstream>

#include "gridnbv/core/format.hpp"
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

}  // namespace

std::vector<Leftover> explain_leftovers(const NavGrid& grid, const std::vector<GridDoor>& doors,
                                        const Pose2& robot, std::span<const Vec2> crossed,
                                        std::span<const Vec2> failed,
                                        const char* why_frontier_left) {
  std::vector<Leftover> out;
  for (const auto& d : doors) {
    std::string reason = near_any(crossed, d.center, 0.4) ? "crossed, the room beyond explored"
                         : near_any(failed, d.center, 0.4)
                             ? "the far side is not drivable (step, obstacle or too narrow)"
                         : !d.open() ? "both sides explored"
                                     : "unreachable from the robot";
    out.push_back({"door at " + fmt_xy(d.center) + (d.has_lintel ? "" : " (no lintel)"), reason});
  }
  const std::vector<Cluster> clusters =
      frontier_clusters(grid, PathField(grid, {robot.x, robot.y}));
  const double cell2 = grid.cell_m() * grid.cell_m();
  for (std::size_t i = 0; i < clusters.size() && i < 20; ++i) {
    const auto& c = clusters[i];
    std::ostringstream o;
    o.precision(3);
    o << "frontier at " << fmt_xy(c.sum / static_cast<double>(c.cells)) << ", " << c.cells * cell2
      << " m2";
    out.push_back({o.str(), c.reachable ? why_frontier_left
                            : c.step    ? "behind a step (not drivable)"
                                        : "unreachable (no drivable path)"});
  }
  if (clusters.size() > 20)
    out.push_back({std::to_string(clusters.size() - 20) + " smaller frontiers", "not listed"});
  return out;
}

}  // namespace gridnbv
