#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "gridnbv/core/image.hpp"

namespace gridnbv {

// PNG through libpng, written atomically.
void write_png(const std::string& path, const ImageRgb& img);
// A 16-bit greyscale PNG (e.g. labels), row 0 at the top, written atomically.
void write_png_gray16(const std::string& path, int width, int height,
                      const std::vector<std::uint16_t>& values);

}  // namespace gridnbv
