#include "gridnbv/render/coverage_image.hpp"

namespace gridnbv {

ImageRgb render_coverage(const CoverageReference& ref, const NavGrid& g) {
  ImageRgb img(ref.width(), ref.height(), {90, 90, 90});
  for (int y = 0; y < ref.height(); ++y)
    for (int x = 0; x < ref.width(); ++x) {
      if (!ref.reachable_cell(x, y)) continue;
      const auto c = g.cell_of(ref.cell_center(x, y));
      const bool seen = c && g.is_explored(c->x(), c->y());
      img.set(x, ref.height() - 1 - y, seen ? Rgb{120, 200, 120} : Rgb{230, 40, 40});
    }
  return img;
}

}  // namespace gridnbv
