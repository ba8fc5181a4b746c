#include "gridnbv/exploration/door_choice.hpp"

#include <algorithm>
#include <cmath>

namespace gridnbv {

std::optional<Vec2> snap_drivable(const NavGrid& g, const Vec2& p, double r) {
  const auto c = g.cell_of(p);
  if (!c) return std::nullopt;
  const int rr = static_cast<int>(std::ceil(r / g.cell_m()));
  double best = 1e18;
  std::optional<Vec2> out;
  for (int dy = -rr; dy <= rr; ++dy)
    for (int dx = -rr; dx <= rr; ++dx) {
      if (!g.is_drivable(c->x() + dx, c->y() + dy)) continue;
      const double d = dx * dx + dy * dy;
      if (d < best && d <= rr * rr) best = d, out = g.cell_center(c->x() + dx, c->y() + dy);
    }
  return out;
}

bool near_any(std::span<const Vec2> list, const Vec2& p, double r) {
  return std::any_of(list.begin(), list.end(), [&](const Vec2& q) { return (q - p).norm() < r; });
}

namespace {

// The region label found first beyond the door on one side (-1: none yet).
int label_beyond(const NavGrid& g, const RegionMap& regions, const GridDoor& d, double side,
                 double clearance_m) {
  for (double off = 0.5 * d.depth_m + 2 * g.cell_m(); off <= clearance_m + 0.5; off += g.cell_m()) {
    const auto c = g.cell_of(d.center + d.normal * side * off);
    if (c && regions.at(c->x(), c->y()) >= 0) return regions.at(c->x(), c->y());
  }
  return -1;
}

bool visited(const NavGrid& g, const RegionMap& regions, std::span<const Pose2> spots, int label) {
  if (label < 0) return false;
  for (const auto& p : spots) {
    const auto c = g.cell_of({p.x, p.y});
    if (c && regions.at(c->x(), c->y()) == label) return true;
  }
  return false;
}

}  // namespace

std::vector<DoorOption> door_options(const NavGrid& g, const std::vector<GridDoor>& doors,
                                     const RegionMap& regions, const PathField& field,
                                     std::span<const Pose2> spots, std::span<const Vec2> skip,
                                     double clearance_m) {
  std::vector<DoorOption> options;
  for (const auto& d : doors) {
    if (near_any(skip, d.center, 0.4)) continue;
    const bool va = visited(g, regions, spots, label_beyond(g, regions, d, -1.0, clearance_m));
    const bool vb = visited(g, regions, spots, label_beyond(g, regions, d, 1.0, clearance_m));
    if (va == vb) continue;
    const double side = va ? -1.0 : 1.0;  // the visited side: approach from there
    const auto snapped = snap_drivable(g, d.center + d.normal * side * clearance_m, 0.4);
    if (!snapped) continue;
    const auto cell = g.cell_of(*snapped);
    const double cost = field.distance(cell->x(), cell->y());
    if (!std::isfinite(cost)) continue;
    const Vec2 n = -d.normal * side;
    options.push_back(
        {*snapped, d.center + n * clearance_m, std::atan2(n.y(), n.x()), cost, d.center});
  }
  std::sort(options.begin(), options.end(),
            [](const DoorOption& a, const DoorOption& b) { return a.cost < b.cost; });
  return options;
}

}  // namespace gridnbv
