#include "gridnbv/io/image.hpp"

#include <png.h>
#include <stb_easy_font.h>

#include <algorithm>
#include <cmath>
#include <csetjmp>
#include <cstdio>

#include "gridnbv/core/error.hpp"
#include "gridnbv/io/atomic_file.hpp"

namespace gridnbv {

ImageRgb::ImageRgb(int w, int h, Rgb fill) : width(w), height(h) {
  data.resize(static_cast<std::size_t>(w) * h * 3);
  for (std::size_t i = 0; i < data.size(); i += 3)
    data[i] = fill[0], data[i + 1] = fill[1], data[i + 2] = fill[2];
}

void ImageRgb::disc(int cx, int cy, int r, Rgb c) {
  for (int y = -r; y <= r; ++y)
    for (int x = -r; x <= r; ++x)
      if (x * x + y * y <= r * r) set(cx + x, cy + y, c);
}

void ImageRgb::line(int x0, int y0, int x1, int y1, Rgb c) {
  const int dx = std::abs(x1 - x0), dy = -std::abs(y1 - y0);
  const int sx = x0 < x1 ? 1 : -1, sy = y0 < y1 ? 1 : -1;
  int err = dx + dy;
  for (int guard = 0; guard < 1 << 20; ++guard) {
    set(x0, y0, c);
    if (x0 == x1 && y0 == y1) break;
    const int e2 = 2 * err;
    if (e2 >= dy) err += dy, x0 += sx;
    if (e2 <= dx) err += dx, y0 += sy;
  }
}

void ImageRgb::rect(int x0, int y0, int x1, int y1, Rgb c) {
  for (int y = std::max(0, y0); y <= std::min(height - 1, y1); ++y)
    for (int x = std::max(0, x0); x <= std::min(width - 1, x1); ++x) set(x, y, c);
}

void ImageRgb::text(int x, int y, const std::string& s, Rgb c, int scale) {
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
    rect(x + static_cast<int>(a.x * scale), y + static_cast<int>(a.y * scale),
         x + static_cast<int>(b.x * scale) - 1, y + static_cast<int>(b.y * scale) - 1, c);
  }
}

void write_png(const std::string& path, const ImageRgb& img) {
  if (img.width <= 0 || img.height <= 0) throw Error(path, "empty image");
  write_path_atomic(path, [&](const std::string& tmp) {
    FILE* f = std::fopen(tmp.c_str(), "wb");
    if (!f) throw Error(path, "cannot open for writing");
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (!png || !info || setjmp(png_jmpbuf(png))) {
      png_destroy_write_struct(&png, &info);
      std::fclose(f);
      throw Error(path, "libpng failed to write");
    }
    png_init_io(png, f);
    png_set_IHDR(png, info, img.width, img.height, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    for (int y = 0; y < img.height; ++y)
      png_write_row(png,
                    const_cast<png_bytep>(&img.data[static_cast<std::size_t>(y) * img.width * 3]));
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
    if (std::fclose(f) != 0) throw Error(path, "write failed");
  });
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

TopView::TopView(const Bounds3& b, double res, double margin) : m_per_px(res) {
  if (b.empty() || !(res > 0)) throw Error("top view", "empty bounds or bad resolution");
  min = b.min.head<2>() - Vec2::Constant(margin);
  const Vec2 size = b.size().head<2>() + Vec2::Constant(2 * margin);
  const int w = static_cast<int>(std::ceil(size.x() / res)),
            h = static_cast<int>(std::ceil(size.y() / res));
  if (static_cast<long long>(w) * h > 64'000'000LL)
    throw Error("top view", "image would be too large");
  img = ImageRgb(std::max(1, w), std::max(1, h));
}

bool TopView::to_px(const Vec2& p, int& x, int& y) const {
  x = static_cast<int>(std::floor((p.x() - min.x()) / m_per_px));
  y = img.height - 1 - static_cast<int>(std::floor((p.y() - min.y()) / m_per_px));
  return x >= 0 && y >= 0 && x < img.width && y < img.height;
}

void TopView::draw_cloud(const PointCloud& c, double z_min, double z_max, double z_cut) {
  std::vector<float> top(static_cast<std::size_t>(img.width) * img.height, -1e30f);
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (!c.is_return(i) || c.points[i].z() > z_cut) continue;
    int x, y;
    if (!to_px(c.points[i].head<2>().cast<double>(), x, y)) continue;
    float& t = top[static_cast<std::size_t>(y) * img.width + x];
    if (c.points[i].z() <= t) continue;
    t = c.points[i].z();
    img.set(x, y, ramp_color((t - z_min) / std::max(1e-6, z_max - z_min)));
  }
}

void TopView::draw_world(const World& w) {
  const Rgb grey = {150, 150, 150};
  for (const auto& r : w.rooms)
    for (std::size_t i = 0; i < r.polygon.size(); ++i) {
      int x0, y0, x1, y1;
      to_px(r.polygon[i], x0, y0);
      to_px(r.polygon[(i + 1) % r.polygon.size()], x1, y1);
      img.line(x0, y0, x1, y1, grey);
    }
  for (const auto& d : w.doors) {
    const Vec2 t(-d.normal.y(), d.normal.x());
    int x0, y0, x1, y1;
    to_px(d.center - t * (d.width_m / 2), x0, y0);
    to_px(d.center + t * (d.width_m / 2), x1, y1);
    img.line(x0, y0, x1, y1, {0, 160, 0});
  }
}

void TopView::draw_pose(const Pose2& p, Rgb c) {
  int x, y, hx, hy;
  to_px({p.x, p.y}, x, y);
  to_px({p.x + 0.5 * std::cos(p.yaw), p.y + 0.5 * std::sin(p.yaw)}, hx, hy);
  const int r = std::max(2, static_cast<int>(0.15 / m_per_px));
  img.disc(x, y, r, c);
  img.line(x, y, hx, hy, c);
}

}  // namespace gridnbv
