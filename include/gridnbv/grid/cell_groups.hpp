#pragma once
#include <cstdint>
#include <deque>
#include <vector>

#include "gridnbv/grid/nav_grid.hpp"

namespace gridnbv {

using CellGroup = std::vector<Eigen::Vector2i>;

// 8-connected groups of the cells for which `pick(x, y)` holds, in row-major order of their
// first cell (door openings, frontiers).
template <class Pick>
std::vector<CellGroup> cell_groups(const NavGrid& g, Pick pick) {
  std::vector<std::uint8_t> seen(static_cast<std::size_t>(g.width()) * g.height(), 0);
  std::vector<CellGroup> out;
  for (int y = 0; y < g.height(); ++y)
    for (int x = 0; x < g.width(); ++x) {
      if (seen[g.index(x, y)] || !pick(x, y)) continue;
      CellGroup c;
      std::deque<Eigen::Vector2i> q{{x, y}};
      seen[g.index(x, y)] = 1;
      while (!q.empty()) {
        const Eigen::Vector2i p = q.front();
        q.pop_front();
        c.push_back(p);
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const int nx = p.x() + dx, ny = p.y() + dy;
            if (!g.contains(nx, ny) || seen[g.index(nx, ny)] || !pick(nx, ny)) continue;
            seen[g.index(nx, ny)] = 1;
            q.push_back({nx, ny});
          }
      }
      out.push_back(std::move(c));
    }
  return out;
}

}  // namespace gridnbv
