#include "gridnbv/exploration/region_typing.hpp"

#include <cmath>

#include "gridnbv/grid/ros_map.hpp"

namespace gridnbv {

FreeSpaceMap grid_free_space(const NavGrid& g, bool flip_rows) {
  FreeSpaceMap m;
  m.width = g.width(), m.height = g.height(), m.cell_m = g.cell_m();
  m.free.assign(static_cast<std::size_t>(m.width) * m.height, 0);
  m.unknown.assign(m.free.size(), 0);
  for (int y = 0; y < m.height; ++y) {
    const std::size_t row = static_cast<std::size_t>(flip_rows ? m.height - 1 - y : y);
    for (int x = 0; x < m.width; ++x) {
      const MapCellClass k = map_cell_class(g.cell(x, y));
      m.free[row * m.width + x] = k == MapCellClass::kFree;
      m.unknown[row * m.width + x] = k == MapCellClass::kUnknown;
    }
  }
  return m;
}

namespace {

// The label at (col, row), or the nearest non-zero one within r cells; 0 if none.
int nearest_label(const Segmentation& seg, int col, int row, int r) {
  int best = 0;
  long best_d2 = static_cast<long>(r) * r + 1;
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = -r; dx <= r; ++dx) {
      const int c = col + dx, w = row + dy;
      const long d2 = static_cast<long>(dx) * dx + static_cast<long>(dy) * dy;
      if (c < 0 || w < 0 || c >= seg.width || w >= seg.height || d2 >= best_d2) continue;
      if (const int l = seg.at(c, w)) best = l, best_d2 = d2;
    }
  return best;
}

}  // namespace

std::optional<SegmentRegion> region_at(const NavGrid& g, const Vec2& p, const SegmentSettings& s,
                                       double search_m) {
  const auto cell = g.cell_of(p);
  if (!cell) return std::nullopt;
  SegmentSettings local = s;
  local.largest_component_only = false;  // the robot's area, whichever is largest
  const Segmentation seg = segment_free_space(grid_free_space(g), local);
  const int r = static_cast<int>(std::ceil(search_m / g.cell_m()));
  const int label = nearest_label(seg, cell->x(), cell->y(), r);
  if (label == 0) return std::nullopt;
  return seg.regions[static_cast<std::size_t>(label) - 1];
}

}  // namespace gridnbv
