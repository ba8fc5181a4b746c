#pragma once
#include <functional>
#include <span>
#include <vector>

#include "gridnbv/core/image.hpp"
#include "gridnbv/grid/doors.hpp"

namespace gridnbv {

// The legend strip to the right of the grid.
inline constexpr int kGridLegendWidthPx = 190;

// A window of grid cells, corners inclusive (x to the right, y up, as the grid).
struct CellWindow {
  int x0 = 0, y0 = 0, x1 = -1, y1 = -1;
  int width() const { return x1 - x0 + 1; }
  int height() const { return y1 - y0 + 1; }
  bool empty() const { return x1 < x0 || y1 < y0; }
};
// The explored cells' bounding box grown by margin_cells, clamped to the grid; the whole grid
// when nothing is explored.
CellWindow explored_window(const NavGrid& grid, int margin_cells);

// The colour of each attribute (docs/grid.md), as the legend names them; doors in green.
struct GridLegendEntry {
  const char* name;
  Rgb color;
};
std::span<const GridLegendEntry> grid_legend();
Rgb grid_cell_color(const NavGrid& grid, int x, int y);
Rgb grid_door_color();
// The same as indices into grid_legend() (the viewer's cell codes, docs/viewer.md).
int grid_cell_class(const NavGrid& grid, int x, int y);
int grid_door_class();
// The cells a door's opening covers (width x depth around its centre), each once or more.
void for_each_door_cell(const NavGrid& grid, const std::vector<GridDoor>& doors,
                        const std::function<void(int x, int y)>& cell);

// One colour per attribute, with a legend (docs/grid.md); doors in green. Only `window` is drawn
// (default: the whole grid).
ImageRgb render_grid(const NavGrid& grid, const std::vector<GridDoor>& doors, int px_per_cell = 2,
                     const CellWindow* window = nullptr);

}  // namespace gridnbv
