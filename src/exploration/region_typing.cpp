#include "gridnbv/exploration/region_typing.hpp"

#include <cmath>

#include "gridnbv/grid/ros_map.hpp"

namespace gridnbv {

FreeSpaceMap grid_free_space(const NavGrid& g, bool flip_rows, FreeCells free) {
  FreeSpaceMap m;
  m.width = g.width(), m.height = g.height(), m.cell_m = g.cell_m();
  m.free.assign(static_cast<std::size_t>(m.width) * m.height, 0);
  m.unknown.assign(m.free.size(), 0);
  for (int y = 0; y < m.height; ++y) {
    const std::size_t row = static_cast<std::size_t>(flip_rows ? m.height - 1 - y : y);
    for (int x = 0; x < m.width; ++x) {
      const GridCell& c = g.cell(x, y);
      const MapCellClass k = map_cell_class(c);
      const std::size_t i = row * m.width + x;
      if (free == FreeCells::kGround) {
        m.free[i] = k == MapCellClass::kFree;
        m.unknown[i] = k == MapCellClass::kUnknown;
      } else {
        m.free[i] = (c.flags & kExplored) && k != MapCellClass::kOccupied;
        m.unknown[i] = !(c.flags & kExplored);
      }
    }
  }
  return m;
}

namespace {

// The label at (col, row), or the nearest non-zero one within r cells; 0 if none.
template <class Label>
int nearest_label(const std::vector<Label>& label, int width, int height, int col, int row, int r) {
  int best = 0;
  long best_d2 = static_cast<long>(r) * r + 1;
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = -r; dx <= r; ++dx) {
      const int c = col + dx, w = row + dy;
      const long d2 = static_cast<long>(dx) * dx + static_cast<long>(dy) * dy;
      if (c < 0 || w < 0 || c >= width || w >= height || d2 >= best_d2) continue;
      if (const int l = label[static_cast<std::size_t>(w) * width + c]) best = l, best_d2 = d2;
    }
  return best;
}

}  // namespace

std::optional<SegmentRegion> region_at(const NavGrid& g, const Vec2& p, const SegmentSettings& s,
                                       double search_m) {
  const auto cell = g.cell_of(p);
  if (!cell) return std::nullopt;
  // Only p's free area: the rest of the grid (specks, areas cut off by the unexplored) is left
  // out, so the number of regions stays that of one area.
  FreeSpaceMap m = grid_free_space(g, false, FreeCells::kExplored);
  const int r = static_cast<int>(std::ceil(search_m / g.cell_m()));
  const std::vector<int> comp = label_components(m.free, m.width, m.height, false);
  const int mine = nearest_label(comp, m.width, m.height, cell->x(), cell->y(), r);
  if (mine == 0) return std::nullopt;
  for (std::size_t i = 0; i < m.free.size(); ++i) m.free[i] = comp[i] == mine;
  SegmentSettings one_area = s;
  one_area.largest_component_only = false;  // it is the only one: no second labelling
  const Segmentation seg = segment_free_space(m, one_area);
  const int label = nearest_label(seg.label, seg.width, seg.height, cell->x(), cell->y(), r);
  if (label == 0) return std::nullopt;
  return seg.regions[static_cast<std::size_t>(label) - 1];
}

}  // namespace gridnbv
