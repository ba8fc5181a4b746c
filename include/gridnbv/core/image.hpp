#pragma once
#include <array>
#include <cstdint>
#include <vector>

namespace gridnbv {

using Rgb = std::array<std::uint8_t, 3>;

// An 8-bit RGB raster, row 0 at the top. Drawing on it: render/canvas.hpp; files: io/png.hpp.
struct ImageRgb {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> data;  // width * height * 3

  ImageRgb() = default;
  ImageRgb(int w, int h, Rgb fill = {255, 255, 255});
  // Pixels outside the raster are ignored.
  void set(int x, int y, Rgb c) {
    if (x < 0 || y < 0 || x >= width || y >= height) return;
    std::uint8_t* p = &data[(static_cast<std::size_t>(y) * width + x) * 3];
    p[0] = c[0], p[1] = c[1], p[2] = c[2];
  }
  Rgb get(int x, int y) const {
    const std::uint8_t* p = &data[(static_cast<std::size_t>(y) * width + x) * 3];
    return {p[0], p[1], p[2]};
  }
};

}  // namespace gridnbv
