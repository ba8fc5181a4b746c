#include "gridnbv/render/grid_image.hpp"

#include <algorithm>
#include <sstream>

#include "gridnbv/core/error.hpp"
#include "gridnbv/render/canvas.hpp"

namespace gridnbv {

namespace {
using Legend = GridLegendEntry;
const Legend kLegend[] = {
    {"unexplored", {70, 70, 70}},
    {"explored, no floor seen", {170, 170, 190}},
    {"ground", {255, 255, 255}},
    {"near obstacle", {255, 220, 160}},
    {"low obstacle", {150, 90, 40}},
    {"high obstacle only", {70, 110, 230}},
    {"wall", {0, 0, 0}},
    {"step / steep", {230, 30, 30}},
    {"door", {0, 190, 0}},
};

}  // namespace

std::span<const GridLegendEntry> grid_legend() { return kLegend; }
int grid_door_class() { return 8; }
Rgb grid_door_color() { return kLegend[grid_door_class()].color; }

int grid_cell_class(const NavGrid& g, int x, int y) {
  const GridCell& c = g.cell(x, y);
  if (!(c.flags & kExplored)) return 0;
  if (c.flags & kWall) return 6;
  if (c.flags & kStep) return 7;
  if (c.flags & kLowObstacle) return 4;
  if (c.flags & kHighObstacle) return 5;
  if (!(c.flags & kGround)) return 1;
  if (g.near_count(x, y) > 0) return 3;
  return 2;
}

Rgb grid_cell_color(const NavGrid& g, int x, int y) {
  return kLegend[grid_cell_class(g, x, y)].color;
}

void for_each_door_cell(const NavGrid& g, const std::vector<GridDoor>& doors,
                        const std::function<void(int x, int y)>& cell) {
  for (const auto& d : doors) {
    const Vec2 along(-d.normal.y(), d.normal.x());
    for (double a = -0.5 * d.width_m; a <= 0.5 * d.width_m; a += g.cell_m() * 0.5)
      for (double n = -0.5 * d.depth_m; n <= 0.5 * d.depth_m; n += g.cell_m() * 0.5)
        if (const auto c = g.cell_of(d.center + along * a + d.normal * n)) cell(c->x(), c->y());
  }
}

CellWindow explored_window(const NavGrid& g, int margin) {
  CellWindow w{g.width(), g.height(), -1, -1};
  for (int y = 0; y < g.height(); ++y)
    for (int x = 0; x < g.width(); ++x)
      if (g.is_explored(x, y))
        w.x0 = std::min(w.x0, x), w.y0 = std::min(w.y0, y), w.x1 = std::max(w.x1, x),
        w.y1 = std::max(w.y1, y);
  if (w.empty()) return {0, 0, g.width() - 1, g.height() - 1};
  return {std::max(0, w.x0 - margin), std::max(0, w.y0 - margin),
          std::min(g.width() - 1, w.x1 + margin), std::min(g.height() - 1, w.y1 + margin)};
}

ImageRgb render_grid(const NavGrid& g, const std::vector<GridDoor>& doors, int k,
                     const CellWindow* window) {
  if (g.empty()) throw Error("grid", "empty grid: nothing to draw");
  const CellWindow win = window ? *window : CellWindow{0, 0, g.width() - 1, g.height() - 1};
  if (win.empty() || win.x0 < 0 || win.y0 < 0 || win.x1 >= g.width() || win.y1 >= g.height())
    throw Error("grid", "the window to draw lies outside the grid");
  ImageRgb img(win.width() * k + kGridLegendWidthPx, std::max(win.height() * k, 20 + 16 * 10),
               {255, 255, 255});
  // Cell (x, y) of the window at pixel column (x - x0) k, row (y1 - y) k.
  const auto cell_rect = [&](int x, int y, Rgb c) {
    const int px = (x - win.x0) * k, py = (win.y1 - y) * k;
    fill_rect(img, px, py, px + k - 1, py + k - 1, c);
  };
  for (int y = win.y0; y <= win.y1; ++y)
    for (int x = win.x0; x <= win.x1; ++x) cell_rect(x, y, grid_cell_color(g, x, y));
  for_each_door_cell(g, doors, [&](int x, int y) {
    if (x >= win.x0 && x <= win.x1 && y >= win.y0 && y <= win.y1)
      cell_rect(x, y, grid_door_color());
  });
  const int lx = win.width() * k + 10;
  int ly = 10;
  for (const auto& l : kLegend) {
    fill_rect(img, lx, ly, lx + 11, ly + 11, {120, 120, 120});
    fill_rect(img, lx + 1, ly + 1, lx + 10, ly + 10, l.color);
    draw_text(img, lx + 18, ly + 2, l.name, {0, 0, 0});
    ly += 16;
  }
  std::ostringstream scale;
  scale << g.cell_m() << " m per cell";
  draw_text(img, lx, ly + 6, scale.str(), {0, 0, 0});
  return img;
}

}  // namespace gridnbv
