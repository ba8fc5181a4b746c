#include "gridnbv/render/canvas.hpp"

#include <stb_easy_font.h>

#include <algorithm>
#include <cmath>

namespace gridnbv {

void draw_disc(ImageRgb& img, int cx, int cy, int r, Rgb c) {
  for (int y = -r; y <= r; ++y)
    for (int x = -r; x <= r; ++x)
      if (x * x + y * y <= r * r) img.set(cx + x, cy + y, c);
}

void draw_line(ImageRgb& img, int x0, int y0, int x1, int y1, Rgb c) {
  const int dx = std::abs(x1 - x0), dy = -std::abs(y1 - y0);
  const int sx = x0 < x1 ? 1 : -1, sy = y0 < y1 ? 1 : -1;
  int err = dx + dy;
  for (int guard = 0; guard < 1 << 20; ++guard) {
    img.set(x0, y0, c);
    if (x0 == x1 && y0 == y1) break;
    const int e2 = 2 * err;
    if (e2 >= dy) err += dy, x0 += sx;
    if (e2 <= dx) err += dx, y0 += sy;
  }
}

void fill_rect(ImageRgb& img, int x0, int y0, int x1, int y1, Rgb c) {
  for (int y = std::max(0, y0); y <= std::min(img.height - 1, y1); ++y)
    for (int x = std::max(0, x0); x <= std::min(img.width - 1, x1); ++x) img.set(x, y, c);
}

void draw_text(ImageRgb& img, int x, int y, const std::string& s, Rgb c, int scale) {
  std::vector<char> buf(s.size() * 300 + 64);
  std::string copy = s;
  unsigned char col[4] = {c[0], c[1], c[2], 255};
  const int quads =
      stb_easy_font_print(0, 0, copy.data(), col, buf.data(), static_cast<int>(buf.size()));
  struct V {
    float x, y, z;
    unsigned char c[4];
  };
  const V* v = reinterpret_cast<const V*>(buf.data());
  for (int q = 0; q < quads; ++q) {
    const V& a = v[4 * q];
    const V& b = v[4 * q + 2];
    fill_rect(img, x + static_cast<int>(a.x * scale), y + static_cast<int>(a.y * scale),
              x + static_cast<int>(b.x * scale) - 1, y + static_cast<int>(b.y * scale) - 1, c);
  }
}

Rgb ramp_color(double t) {
  t = std::clamp(t, 0.0, 1.0);
  // Blue -> cyan -> green -> yellow -> red.
  const double r = std::clamp(1.5 - std::abs(4 * t - 3), 0.0, 1.0);
  const double g = std::clamp(1.5 - std::abs(4 * t - 2), 0.0, 1.0);
  const double b = std::clamp(1.5 - std::abs(4 * t - 1), 0.0, 1.0);
  return {static_cast<std::uint8_t>(255 * r), static_cast<std::uint8_t>(255 * g),
          static_cast<std::uint8_t>(255 * b)};
}

}  // namespace gridnbv
