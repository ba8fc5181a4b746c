#include "gridnbv/core/raster_components.hpp"

#include <cstddef>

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

}  // namespace gridnbv
