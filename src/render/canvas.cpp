#include "gridnbv/render/canvas.hpp"

#include <stb_easy_font.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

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

ImageRgb with_caption(const ImageRgb& img, const std::vector<std::string>& lines, int ts) {
  const int line_h = 12 * ts + 6, band = 8 + line_h * static_cast<int>(lines.size());
  int w = img.width;
  for (const auto& l : lines)
    w = std::max(w, 16 + stb_easy_font_width(const_cast<char*>(l.c_str())) * ts);
  ImageRgb out(w, img.height + band, {255, 255, 255});
  for (std::size_t i = 0; i < lines.size(); ++i)
    draw_text(out, 8, 6 + static_cast<int>(i) * line_h, lines[i], {0, 0, 0}, ts);
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) out.set(x, band + y, img.get(x, y));
  return out;
}

int draw_swatch(ImageRgb& img, int x, int y, Rgb c, const std::string& name, int ts) {
  const int box = 10 * ts;
  fill_rect(img, x, y, x + box - 1, y + box - 1, {90, 90, 90});
  fill_rect(img, x + 1, y + 1, x + box - 2, y + box - 2, c);
  draw_text(img, x + box + 4 * ts, y + ts, name, {0, 0, 0}, ts);
  return x + box + 4 * ts + stb_easy_font_width(const_cast<char*>(name.c_str())) * ts + 14 * ts;
}

void draw_scale_bar(ImageRgb& img, int x, int y, double ppm, int ts) {
  double len = 0.1;
  for (int k = 0; k < 15 && len * ppm < 100.0; ++k) len *= (k % 3 == 1) ? 2.5 : 2.0;
  const int px = static_cast<int>(std::lround(len * ppm));
  fill_rect(img, x, y + 4 * ts, x + px, y + 6 * ts, {0, 0, 0});
  fill_rect(img, x, y, x + ts, y + 6 * ts, {0, 0, 0});
  fill_rect(img, x + px - ts, y, x + px, y + 6 * ts, {0, 0, 0});
  char label[32];
  std::snprintf(label, sizeof label, len < 1 ? "%.1f m" : "%.0f m", len);
  draw_text(img, x + px + 6 * ts, y, label, {0, 0, 0}, ts);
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
