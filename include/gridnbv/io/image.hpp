#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "gridnbv/core/point_cloud.hpp"
#include "gridnbv/world/world.hpp"

namespace gridnbv {

using Rgb = std::array<std::uint8_t, 3>;

// An 8-bit RGB raster, row 0 at the top.
struct ImageRgb {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> data;  // width * height * 3

  ImageRgb() = default;
  ImageRgb(int w, int h, Rgb fill = {255, 255, 255});
  void set(int x, int y, Rgb c) {
    if (x < 0 || y < 0 || x >= width || y >= height) return;
    std::uint8_t* p = &data[(static_cast<std::size_t>(y) * width + x) * 3];
    p[0] = c[0], p[1] = c[1], p[2] = c[2];
  }
  Rgb get(int x, int y) const {
    const std::uint8_t* p = &data[(static_cast<std::size_t>(y) * width + x) * 3];
    return {p[0], p[1], p[2]};
  }
  void disc(int cx, int cy, int r, Rgb c);
  void line(int x0, int y0, int x1, int y1, Rgb c);
  void rect(int x0, int y0, int x1, int y1, Rgb c);  // filled, inclusive
  // Text in a small built-in font (stb_easy_font), `scale` pixels per font unit; top-left at x, y.
  void text(int x, int y, const std::string& s, Rgb c, int scale = 1);
};

// PNG through libpng, written atomically.
void write_png(const std::string& path, const ImageRgb& img);

// A top view: x to the right, y up, `m_per_px` per pixel over `bounds` (xy).
struct TopView {
  Vec2 min = Vec2::Zero();
  double m_per_px = 0.05;
  ImageRgb img;

  TopView(const Bounds3& bounds, double m_per_px, double margin_m = 0.5);
  bool to_px(const Vec2& p, int& x, int& y) const;
  // Returned points coloured by height (blue low, red high), highest on top; points above z_cut
  // (the ceiling) are left out so the rooms stay visible.
  void draw_cloud(const PointCloud& world_cloud, double z_min, double z_max, double z_cut);
  // Ground-truth room outlines and doors in grey.
  void draw_world(const World& world);
  void draw_pose(const Pose2& p, Rgb c);
};

// Blue-to-red colour ramp for t in [0, 1].
Rgb ramp_color(double t);

}  // namespace gridnbv
