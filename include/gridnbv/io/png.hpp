#pragma once
#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "gridnbv/core/image.hpp"

namespace gridnbv {

// PNG through libpng, written atomically.
void write_png(const std::string& path, const ImageRgb& img);
// A 16-bit greyscale PNG (e.g. labels), row 0 at the top, written atomically.
void write_png_gray16(const std::string& path, int width, int height,
                      const std::vector<std::uint16_t>& values);

// An indexed-colour PNG in memory, row 0 at the top: `palette` holds RGBA colours (alpha through
// tRNS), `indices` one byte a pixel; packed to 1, 2, 4 or 8 bits as the palette needs.
std::vector<std::uint8_t> encode_png_indexed(int width, int height,
                                             std::span<const std::array<std::uint8_t, 4>> palette,
                                             const std::vector<std::uint8_t>& indices);

}  // namespace gridnbv
