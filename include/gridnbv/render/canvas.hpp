#pragma once
// Drawing on an ImageRgb (pixels outside it are clipped).
#include <string>
#include <vector>

#include "gridnbv/core/image.hpp"

namespace gridnbv {

void draw_disc(ImageRgb& img, int cx, int cy, int r, Rgb c);
void draw_line(ImageRgb& img, int x0, int y0, int x1, int y1, Rgb c);
void fill_rect(ImageRgb& img, int x0, int y0, int x1, int y1, Rgb c);  // inclusive
// Text in a small built-in font (stb_easy_font), `scale` pixels per font unit; top-left at x, y.
void draw_text(ImageRgb& img, int x, int y, const std::string& s, Rgb c, int scale = 1);

// `img` below a white band of text lines (scale `text_scale`), widened to fit the longest line.
ImageRgb with_caption(const ImageRgb& img, const std::vector<std::string>& lines,
                      int text_scale = 2);
// A swatch and its name at x, y; returns the x after it.
int draw_swatch(ImageRgb& img, int x, int y, Rgb c, const std::string& name, int text_scale = 1);
// A scale bar of 1, 2 or 5 times a power of ten metres, about 100 to 250 pixels long, with its
// length written beside it; top-left at x, y.
void draw_scale_bar(ImageRgb& img, int x, int y, double px_per_m, int text_scale = 1);

// Blue-to-red colour ramp for t in [0, 1].
Rgb ramp_color(double t);

}  // namespace gridnbv
