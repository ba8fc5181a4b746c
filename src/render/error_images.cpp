#include "gridnbv/render/error_images.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "gridnbv/render/canvas.hpp"
#include "gridnbv/render/top_view.hpp"

namespace gridnbv {

ImageRgb render_error_histogram(const std::vector<float>& d, const ErrorStats& st,
                                const EvalSettings& s) {
  const int bins = s.histogram_bins, bw = std::max(3, 640 / bins);
  const int left = 60, top = 64, plot_h = 300, w = left + bins * bw + 40, h = top + plot_h + 60;
  ImageRgb img(w, h, {255, 255, 255});
  std::vector<std::size_t> count(bins, 0);
  const double range = s.histogram_range_m;
  for (float v : d) {
    const int b = static_cast<int>(std::floor((v + range) / (2 * range) * bins));
    ++count[std::clamp(b, 0, bins - 1)];
  }
  const std::size_t peak = std::max<std::size_t>(1, *std::max_element(count.begin(), count.end()));
  const int base = top + plot_h;
  for (int b = 0; b < bins; ++b) {
    const int bh = static_cast<int>(std::lround(static_cast<double>(count[b]) / peak * plot_h));
    const double centre = -range + (b + 0.5) * 2 * range / bins;
    const bool end = b == 0 || b == bins - 1;  // the end bins also hold everything beyond
    const Rgb c = end ? Rgb{120, 120, 120}
                      : (std::abs(centre) <= s.within_m ? Rgb{40, 120, 200} : Rgb{220, 120, 40});
    if (bh > 0) fill_rect(img, left + b * bw, base - bh, left + (b + 1) * bw - 2, base - 1, c);
  }
  draw_line(img, left, base, left + bins * bw, base, {0, 0, 0});
  draw_line(img, left, top, left, base, {0, 0, 0});
  // Ticks every quarter of the range, labelled in centimetres.
  for (int k = -4; k <= 4; ++k) {
    const int x = left + static_cast<int>(std::lround((k / 4.0 + 1) / 2 * bins * bw));
    draw_line(img, x, base, x, base + 5, {0, 0, 0});
    char t[16];
    std::snprintf(t, sizeof(t), "%g", 100 * range * k / 4);
    draw_text(img, x - 8, base + 10, t, {0, 0, 0}, 2);
  }
  draw_text(img, left + bins * bw / 2 - 120, base + 35, "signed distance to the surface [cm]",
            {0, 0, 0}, 2);
  char title[200];
  std::snprintf(title, sizeof(title), "N %zu   mu %.2f cm   sigma %.2f cm", st.points,
                100 * st.mean_m, 100 * st.std_m);
  draw_text(img, left, 8, title, {0, 0, 0}, 2);
  std::snprintf(title, sizeof(title), "p95 |d| %.2f cm   within %g cm: %.1f%%", 100 * st.p95_m,
                100 * s.within_m, 100 * st.within_share);
  draw_text(img, left, 32, title, {0, 0, 0}, 2);
  return img;
}

struct ErrorTopView::View {
  TopView tv;
  std::vector<float> worst;  // per pixel: the largest |distance| drawn there
};

ErrorTopView::ErrorTopView(const Bounds3& bounds, const World& world, const EvalSettings& s)
    : v_(new View{TopView(bounds, s.top_view_m_per_px, 0.5), {}}), s_(s) {
  v_->tv.draw_world(world);
  v_->worst.assign(static_cast<std::size_t>(v_->tv.img.width) * v_->tv.img.height, -1.0f);
}

ErrorTopView::~ErrorTopView() = default;

void ErrorTopView::add(const std::vector<Vec3f>& points, const std::vector<float>& d) {
  TopView& tv = v_->tv;
  for (std::size_t i = 0; i < points.size(); ++i) {
    int x, y;
    if (!tv.to_px(points[i].head<2>().cast<double>(), x, y)) continue;
    float& w = v_->worst[static_cast<std::size_t>(y) * tv.img.width + x];
    if (std::abs(d[i]) <= w) continue;
    w = std::abs(d[i]);
    // Diverging: blue behind the surface, white on it, red in front.
    const double t = std::clamp(d[i] / s_.error_clip_m, -1.0, 1.0);
    const auto fade = static_cast<std::uint8_t>(255 * (1 - std::abs(t)));
    tv.img.set(x, y, t >= 0 ? Rgb{255, fade, fade} : Rgb{fade, fade, 255});
  }
}

ImageRgb ErrorTopView::image(const ErrorStats* st) const {
  const ImageRgb& img = v_->tv.img;
  // Legend: the colour scale from -clip to +clip, in centimetres.
  ImageRgb out(std::max(img.width, 520), img.height + 44, {255, 255, 255});
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) out.set(x, y, img.get(x, y));
  const int lw = 240, y0 = img.height + 6;
  for (int x = 0; x < lw; ++x) {
    const double t = 2.0 * x / (lw - 1) - 1.0;
    const auto fade = static_cast<std::uint8_t>(255 * (1 - std::abs(t)));
    fill_rect(out, 10 + x, y0, 10 + x, y0 + 12,
              t >= 0 ? Rgb{255, fade, fade} : Rgb{fade, fade, 255});
  }
  char t[96];
  std::snprintf(t, sizeof(t), "-%g cm", 100 * s_.error_clip_m);
  draw_text(out, 10, y0 + 18, t, {0, 0, 0}, 1);
  draw_text(out, 10 + lw / 2 - 4, y0 + 18, "0", {0, 0, 0}, 1);
  std::snprintf(t, sizeof(t), "+%g cm", 100 * s_.error_clip_m);
  draw_text(out, 10 + lw - 30, y0 + 18, t, {0, 0, 0}, 1);
  draw_text(out, 20 + lw, y0 + 2, "blue: behind the surface, red: in front", {0, 0, 0}, 1);
  draw_scale_bar(out, 20 + lw, y0 + 18, 1.0 / s_.top_view_m_per_px, 1);
  std::vector<std::string> lines = {
      "model error: signed distance of the model to the true surface"};
  if (st) {
    char l[200];
    std::snprintf(l, sizeof l, "%zu points   mean %.2f cm   std %.2f cm   p95 |d| %.2f cm",
                  st->points, 100 * st->mean_m, 100 * st->std_m, 100 * st->p95_m);
    lines.push_back(l);
    std::snprintf(l, sizeof l,
                  "within %g cm: %.1f %%   max |d| %.1f cm (each pixel: its worst point)",
                  100 * s_.within_m, 100 * st->within_share, 100 * st->max_abs_m);
    lines.push_back(l);
  }
  return with_caption(out, lines, 2);
}

ImageRgb render_error_top_view(const PointCloud& model, const std::vector<float>& d,
                               const World& world, const EvalSettings& s, const ErrorStats* st) {
  Bounds3 b = world.bounds();
  for (const auto& p : model.points) b.extend(p.cast<double>());
  ErrorTopView view(b, world, s);
  view.add(model.points, d);
  return view.image(st);
}

}  // namespace gridnbv
