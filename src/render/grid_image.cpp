#include "gridnbv/render/grid_image.hpp"

#include <sstream>

#include "gridnbv/core/error.hpp"
#include "gridnbv/render/canvas.hpp"

namespace gridnbv {

namespace {
struct Legend {
  const char* name;
  Rgb color;
};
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

Rgb color_of(const NavGrid& g, int x, int y) {
  const GridCell& c = g.cell(x, y);
  if (!(c.flags & kExplored)) return kLegend[0].color;
  if (c.flags & kWall) return kLegend[6].color;
  if (c.flags & kStep) return kLegend[7].color;
  if (c.flags & kLowObstacle) return kLegend[4].color;
  if (c.flags & kHighObstacle) return kLegend[5].color;
  if (!(c.flags & kGround)) return kLegend[1].color;
  if (g.near_count(x, y) > 0) return kLegend[3].color;
  return kLegend[2].color;
}
}  // namespace

ImageRgb render_grid(const NavGrid& g, const std::vector<GridDoor>& doors, int k) {
  if (g.empty()) throw Error("grid", "empty grid: nothing to draw");
  ImageRgb img(g.width() * k + kGridLegendWidthPx, std::max(g.height() * k, 20 + 16 * 10),
               {255, 255, 255});
  for (int y = 0; y < g.height(); ++y)
    for (int x = 0; x < g.width(); ++x)
      fill_rect(img, x * k, (g.height() - 1 - y) * k, x * k + k - 1, (g.height() - y) * k - 1,
                color_of(g, x, y));
  for (const auto& d : doors) {
    const Vec2 along(-d.normal.y(), d.normal.x());
    for (double a = -0.5 * d.width_m; a <= 0.5 * d.width_m; a += g.cell_m() * 0.5)
      for (double n = -0.5 * d.depth_m; n <= 0.5 * d.depth_m; n += g.cell_m() * 0.5)
        if (const auto c = g.cell_of(d.center + along * a + d.normal * n))
          fill_rect(img, c->x() * k, (g.height() - 1 - c->y()) * k, c->x() * k + k - 1,
                    (g.height() - c->y()) * k - 1, kLegend[8].color);
  }
  const int lx = g.width() * k + 10;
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
