#pragma once
// Drawing on an ImageRgb (pixels outside it are clipped).
#include <string>

#include "gridnbv/core/image.hpp"

namespace gridnbv {

void draw_disc(ImageRgb& img, int cx, int cy, int r, Rgb c);
void draw_line(ImageRgb& img, int x0, int y0, int x1, int y1, Rgb c);
void fill_rect(ImageRgb& img, int x0, int y0, int x1, int y1, Rgb c);  // inclusive
// Text in a small built-in font (stb_easy_font), `scale` pixels per font unit; top-left at x, y.
void draw_text(ImageRgb& img, int x, int y, const std::string& s, Rgb c, int scale = 1);

// Blue-to-red colour ramp for t in [0, 1].
Rgb ramp_color(double t);

}  // namespace gridnbv
