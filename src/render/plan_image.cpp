#include "gridnbv/render/plan_image.hpp"

#include <algorithm>
#include <cmath>

#include "gridnbv/render/canvas.hpp"
#include "gridnbv/render/grid_image.hpp"

namespace gridnbv {

namespace {

// Pixel of a world point in the grid image (k pixels a cell, row 0 at the top).
struct GridPixels {
  const NavGrid& g;
  int k;
  CellWindow win;
  void operator()(const Vec2& p, int& x, int& y) const {
    x = static_cast<int>(std::floor(((p.x() - g.origin().x()) / g.cell_m() - win.x0) * k));
    y = static_cast<int>(std::floor((win.y1 + 1 - (p.y() - g.origin().y()) / g.cell_m()) * k));
  }
};

void draw_quality(ImageRgb& img, const GridPixels& px, const NbvResult& r) {
  float q_max = 0;
  for (const float q : r.lattice_quality) q_max = std::max(q_max, q);
  const int half = r.lattice_step_cells * px.k / 2;
  for (std::size_t i = 0; i < r.lattice_cells.size(); ++i) {
    if (r.lattice_quality[i] <= 0) continue;
    int x, y;
    px(px.g.cell_center(r.lattice_cells[i].x(), r.lattice_cells[i].y()), x, y);
    const auto v = static_cast<std::uint8_t>(60 + 195 * r.lattice_quality[i] / q_max);
    fill_rect(img, x - half, y - half, x + half - 1, y + half - 1, {v, v, v});
  }
}

void draw_path(ImageRgb& img, const GridPixels& px, const PathResult& path) {
  int x0, y0, x1, y1;
  for (std::size_t i = 1; i < path.waypoints.size(); ++i) {
    px(path.waypoints[i - 1], x0, y0);
    px(path.waypoints[i], x1, y1);
    for (int o = -1; o <= 1; ++o) draw_line(img, x0 + o, y0, x1 + o, y1, {220, 0, 220});
  }
}

void draw_view(ImageRgb& img, const GridPixels& px, const ViewPlan& v) {
  int x0, y0, x1, y1;
  px(v.position, x0, y0);
  for (const auto& b : v.beams) {
    if (b.kind == SimulatedBeam::kNone) continue;
    px(v.position + b.range_m * Vec2(std::cos(b.angle), std::sin(b.angle)), x1, y1);
    draw_line(img, x0, y0, x1, y1,
              b.kind == SimulatedBeam::kWall ? Rgb{0, 170, 0} : Rgb{255, 140, 0});
  }
  px(v.position + 0.6 * Vec2(std::cos(v.heading), std::sin(v.heading)), x1, y1);
  draw_disc(img, x0, y0, 2 * px.k + 2, {230, 0, 0});
  for (int o = -1; o <= 1; ++o) draw_line(img, x0 + o, y0, x1 + o, y1, {230, 0, 0});
}

}  // namespace

ImageRgb render_plan(const NavGrid& g, const std::vector<GridDoor>& doors, const ViewPlan* plan,
                     const Pose2& robot, int k, const CellWindow* window) {
  const CellWindow win = window ? *window : CellWindow{0, 0, g.width() - 1, g.height() - 1};
  ImageRgb img = render_grid(g, doors, k, &win);
  const GridPixels px{g, k, win};
  if (plan) {
    draw_quality(img, px, plan->rating);
    draw_path(img, px, plan->path);
  }
  int x0, y0;
  px({robot.x, robot.y}, x0, y0);
  draw_disc(img, x0, y0, 2 * k + 2, {30, 60, 255});
  if (plan && plan->outcome == ViewPlan::Outcome::kView) draw_view(img, px, *plan);
  const int lx = win.width() * k + 10;
  int ly = 10 + 16 * 10 + 10;
  const std::pair<const char*, Rgb> extra[] = {{"quality (bright: high)", {200, 200, 200}},
                                               {"robot", {30, 60, 255}},
                                               {"next view", {230, 0, 0}},
                                               {"path", {220, 0, 220}},
                                               {"beam to wall", {0, 170, 0}},
                                               {"beam to unknown", {255, 140, 0}}};
  for (const auto& [name, c] : extra) {
    fill_rect(img, lx, ly, lx + 11, ly + 11, c);
    draw_text(img, lx + 18, ly + 2, name, {0, 0, 0});
    ly += 16;
  }
  return img;
}

}  // namespace gridnbv
