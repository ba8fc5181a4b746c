#include "gridnbv/core/raster_components.hpp"

#include <algorithm>
#include <cstddef>
#include <utility>

namespace gridnbv {

std::vector<int> label_components(const std::vector<std::uint8_t>& set, int width, int height,
                                  bool eight_connected) {
  constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
  constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  std::vector<int> label(set.size(), 0);
  std::vector<std::size_t> stack;
  int next = 0;
  for (std::size_t seed = 0; seed < set.size(); ++seed) {
    if (!set[seed] || label[seed]) continue;
    label[seed] = ++next;
    stack.assign(1, seed);
    while (!stack.empty()) {
      const std::size_t i = stack.back();
      stack.pop_back();
      const int x = static_cast<int>(i % width), y = static_cast<int>(i / width);
      for (int k = 0; k < (eight_connected ? 8 : 4); ++k) {
        const int nx = x + kDx[k], ny = y + kDy[k];
        if (nx < 0 || ny < 0 || nx >= width || ny >= height) continue;
        const std::size_t j = static_cast<std::size_t>(ny) * width + nx;
        if (set[j] && !label[j]) label[j] = next, stack.push_back(j);
      }
    }
  }
  return label;
}

std::vector<CellRect> rectangles_of(const std::vector<std::uint8_t>& m, int w, int h) {
  std::vector<CellRect> out;
  std::vector<CellRect> open;
  for (int r = 0; r <= h; ++r) {
    std::vector<std::pair<int, int>> runs;
    if (r < h)
      for (int c = 0; c < w;) {
        if (!m[static_cast<std::size_t>(r) * w + c]) {
          ++c;
          continue;
        }
        const int c0 = c;
        while (c < w && m[static_cast<std::size_t>(r) * w + c]) ++c;
        runs.emplace_back(c0, c - 1);
      }
    std::vector<CellRect> next;
    for (const auto& o : open) {
      auto it = std::find(runs.begin(), runs.end(), std::make_pair(o.c0, o.c1));
      if (it != runs.end()) {
        next.push_back({o.c0, o.r0, o.c1, r});
        runs.erase(it);
      } else {
        out.push_back(o);
      }
    }
    for (const auto& [c0, c1] : runs) next.push_back({c0, r, c1, r});
    open = std::move(next);
  }
  return out;
}

}  // namespace gridnbv
