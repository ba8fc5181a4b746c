#include "gridnbv/render/coverage_image.hpp"

#include <algorithm>
#include <cstdio>

#include "gridnbv/render/canvas.hpp"

namespace gridnbv {

ImageRgb render_coverage(const CoverageReference& ref, const NavGrid& g, double wall_share) {
  // Cells at an integer scale, about 1,000 pixels wide for a small world.
  const int k = std::clamp(1000 / std::max(1, ref.width()), 1, 8);
  ImageRgb map(ref.width() * k, ref.height() * k, {90, 90, 90});
  std::size_t reach = 0, seen = 0;
  for (int y = 0; y < ref.height(); ++y)
    for (int x = 0; x < ref.width(); ++x) {
      if (!ref.reachable_cell(x, y)) continue;
      const auto c = g.cell_of(ref.cell_center(x, y));
      const bool explored = c && g.is_explored(c->x(), c->y());
      ++reach, seen += explored;
      const int py = (ref.height() - 1 - y) * k;
      fill_rect(map, x * k, py, x * k + k - 1, py + k - 1,
                explored ? Rgb{120, 200, 120} : Rgb{230, 40, 40});
    }
  const double cell_m =
      ref.height() > 1 ? (ref.cell_center(0, 1) - ref.cell_center(0, 0)).y() : 0.05;
  char l1[160], l2[160];
  std::snprintf(l1, sizeof l1, "floor explored %.1f %% of %.1f m2 reachable   walls seen %.1f %%",
                reach ? 100.0 * seen / reach : 0.0, ref.reachable_floor_m2(), 100 * wall_share);
  std::snprintf(l2, sizeof l2, "not explored: %.1f m2", (reach - seen) * cell_m * cell_m);
  ImageRgb img = with_caption(map, {l1, l2, ""}, 2);
  const int band = img.height - map.height, y = band - 20;
  int x = draw_swatch(img, 8, y, {120, 200, 120}, "reachable, explored");
  x = draw_swatch(img, x, y, {230, 40, 40}, "reachable, not explored");
  x = draw_swatch(img, x, y, {90, 90, 90}, "not reachable");
  draw_scale_bar(img, x + 10, y, k / cell_m, 1);
  return img;
}

}  // namespace gridnbv
