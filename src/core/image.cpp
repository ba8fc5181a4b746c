#include "gridnbv/core/image.hpp"

namespace gridnbv {

ImageRgb::ImageRgb(int w, int h, Rgb fill) : width(w), height(h) {
  data.resize(static_cast<std::size_t>(w) * h * 3);
  for (std::size_t i = 0; i < data.size(); i += 3)
    data[i] = fill[0], data[i + 1] = fill[1], data[i + 2] = fill[2];
}

}  // namespace gridnbv
