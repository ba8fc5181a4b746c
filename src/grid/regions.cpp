#include "gridnbv/grid/regions.hpp"

#include <algorithm>
#include <cmath>
#include <deque>

namespace gridnbv {

RegionTypeResult classify_region_type(std::span<const DepthImage> images,
                                      const RegionTypeSettings& s) {
  RegionTypeResult r;
  std::size_t missing = 0;
  for (const auto& img : images) {
    r.beams += img.cloud.size();
    missing += img.cloud.size() - img.cloud.count_returns();
  }
  r.no_return_share = r.beams ? static_cast<double>(missing) / static_cast<double>(r.beams) : 0.0;
  r.type = r.no_return_share > s.floor_no_return_share ? RegionType::kFloor : RegionType::kRoom;
  return r;
}

RegionMap segment_regions(const NavGrid& g, const std::vector<GridDoor>& doors,
                          double min_area_m2) {
  RegionMap m;
  m.width = g.width();
  m.height = g.height();
  m.origin = g.origin();
  m.cell_m = g.cell_m();
  m.label.assign(static_cast<std::size_t>(m.width) * m.height, -1);
  if (g.empty()) return m;
  // Door openings are barriers: a rectangle of the door's width and depth (+ a cell each side).
  std::vector<std::uint8_t> barrier(m.label.size(), 0);
  const double cm = g.cell_m();
  for (const auto& d : doors) {
    const Vec2 along(-d.normal.y(), d.normal.x());
    for (double a = -0.5 * d.width_m; a <= 0.5 * d.width_m; a += 0.5 * cm)
      for (double n = -0.5 * d.depth_m - cm; n <= 0.5 * d.depth_m + cm; n += 0.5 * cm)
        if (const auto c = g.cell_of(d.center + along * a + d.normal * n))
          barrier[g.index(c->x(), c->y())] = 1;
  }
  auto open = [&](int x, int y) {
    return g.is_explored(x, y) && !g.is_wall(x, y) && !barrier[g.index(x, y)];
  };
  const std::size_t min_cells = static_cast<std::size_t>(std::ceil(min_area_m2 / (cm * cm)));
  std::vector<std::size_t> members;
  int next_id = 0;
  for (int y = 0; y < m.height; ++y)
    for (int x = 0; x < m.width; ++x) {
      if (m.label[g.index(x, y)] != -1 || !open(x, y)) continue;
      members.clear();
      std::deque<std::size_t> q{g.index(x, y)};
      m.label[g.index(x, y)] = -2;  // visiting
      while (!q.empty()) {
        const std::size_t i = q.front();
        q.pop_front();
        members.push_back(i);
        const int cx = static_cast<int>(i % m.width), cy = static_cast<int>(i / m.width);
        const int dx[4] = {1, -1, 0, 0}, dy[4] = {0, 0, 1, -1};
        for (int k = 0; k < 4; ++k) {
          const int nx = cx + dx[k], ny = cy + dy[k];
          if (!g.contains(nx, ny) || m.label[g.index(nx, ny)] != -1 || !open(nx, ny)) continue;
          m.label[g.index(nx, ny)] = -2;
          q.push_back(g.index(nx, ny));
        }
      }
      const bool keep = members.size() >= min_cells;
      Region r;
      r.id = next_id;
      for (const std::size_t i : members) {
        m.label[i] = keep ? next_id : -3;
        r.centroid += g.cell_center(static_cast<int>(i % m.width), static_cast<int>(i / m.width));
      }
      if (!keep) continue;
      r.cells = members.size();
      r.area_m2 = static_cast<double>(r.cells) * cm * cm;
      r.centroid /= static_cast<double>(r.cells);
      m.regions.push_back(r);
      ++next_id;
    }
  for (auto& l : m.label)
    if (l == -3) l = -1;
  // A door belongs to the regions found just beside it.
  for (std::size_t di = 0; di < doors.size(); ++di)
    for (const double side : {-1.0, 1.0}) {
      const auto& d = doors[di];
      for (double off = 0.5 * d.depth_m + 2 * cm; off < 0.5 * d.depth_m + 0.5; off += cm) {
        const auto c = g.cell_of(d.center + d.normal * side * off);
        if (!c) break;
        const int id = m.at(c->x(), c->y());
        if (id < 0) continue;
        auto& ds = m.regions[id].doors;
        if (std::find(ds.begin(), ds.end(), static_cast<int>(di)) == ds.end())
          ds.push_back(static_cast<int>(di));
        break;
      }
    }
  return m;
}

int region_near(const RegionMap& m, int ix, int iy, int max_cells) {
  auto inside = [&](int x, int y) { return x >= 0 && y >= 0 && x < m.width && y < m.height; };
  if (inside(ix, iy) && m.at(ix, iy) >= 0) return m.at(ix, iy);
  int best = -1, best_d2 = max_cells * max_cells + 1;
  for (int y = iy - max_cells; y <= iy + max_cells; ++y)
    for (int x = ix - max_cells; x <= ix + max_cells; ++x) {
      const int d2 = (x - ix) * (x - ix) + (y - iy) * (y - iy);
      if (d2 < best_d2 && inside(x, y) && m.at(x, y) >= 0) best = m.at(x, y), best_d2 = d2;
    }
  return best;
}

}  // namespace gridnbv
