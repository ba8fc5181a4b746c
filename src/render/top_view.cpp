#include "gridnbv/render/top_view.hpp"

#include <algorithm>
#include <cmath>

#include "gridnbv/core/error.hpp"
#include "gridnbv/render/canvas.hpp"

namespace gridnbv {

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
      draw_line(img, x0, y0, x1, y1, grey);
    }
  for (const auto& d : w.doors) {
    const Vec2 t(-d.normal.y(), d.normal.x());
    int x0, y0, x1, y1;
    to_px(d.center - t * (d.width_m / 2), x0, y0);
    to_px(d.center + t * (d.width_m / 2), x1, y1);
    draw_line(img, x0, y0, x1, y1, {0, 160, 0});
  }
}

void TopView::draw_pose(const Pose2& p, Rgb c) {
  int x, y, hx, hy;
  to_px({p.x, p.y}, x, y);
  to_px({p.x + 0.5 * std::cos(p.yaw), p.y + 0.5 * std::sin(p.yaw)}, hx, hy);
  const int r = std::max(2, static_cast<int>(0.15 / m_per_px));
  draw_disc(img, x, y, r, c);
  draw_line(img, x, y, hx, hy, c);
}

}  // namespace gridnbv
