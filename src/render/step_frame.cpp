#include "gridnbv/render/step_frame.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "gridnbv/core/error.hpp"
#include "gridnbv/render/canvas.hpp"
#include "gridnbv/render/grid_image.hpp"

namespace gridnbv {

namespace {

constexpr Rgb kBackground = {70, 70, 70};
constexpr Rgb kPanel = {245, 245, 245};

// World metres to canvas pixels: the map area [x0, x1) x [y0, y1), y up in the world.
struct View {
  double ppm = 1.0;  // pixels per metre
  Vec2 centre = Vec2::Zero();
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  void px(const Vec2& p, int& x, int& y) const {
    x = static_cast<int>(std::floor(0.5 * (x0 + x1) + (p.x() - centre.x()) * ppm));
    y = static_cast<int>(std::floor(0.5 * (y0 + y1) - (p.y() - centre.y()) * ppm));
  }
  Vec2 world(int x, int y) const {
    return centre + Vec2((x + 0.5 - 0.5 * (x0 + x1)) / ppm, (0.5 * (y0 + y1) - y - 0.5) / ppm);
  }
};

// The explored cells, the robot, the path so far and the plan, with a margin, in metres.
View fit(const NavGrid& g, const ViewPlan* plan, const Pose2& robot,
         std::span<const Pose2> travelled, int x0, int y0, int x1, int y1, double margin_m) {
  Vec2 lo = Vec2::Constant(1e300), hi = Vec2::Constant(-1e300);
  const auto hold = [&](const Vec2& p) { lo = lo.cwiseMin(p), hi = hi.cwiseMax(p); };
  const CellWindow w = explored_window(g, 0);
  hold(g.origin() + Vec2(w.x0, w.y0) * g.cell_m());
  hold(g.origin() + Vec2(w.x1 + 1, w.y1 + 1) * g.cell_m());
  hold({robot.x, robot.y});
  for (const Pose2& p : travelled) hold({p.x, p.y});
  if (plan) {
    for (const Vec2& p : plan->path.waypoints) hold(p);
    if (plan->outcome == ViewPlan::Outcome::kView) hold(plan->position);
  }
  lo -= Vec2::Constant(margin_m), hi += Vec2::Constant(margin_m);
  View v;
  v.x0 = x0, v.y0 = y0, v.x1 = x1, v.y1 = y1;
  v.ppm = std::min((x1 - x0) / (hi.x() - lo.x()), (y1 - y0) / (hi.y() - lo.y()));
  v.centre = 0.5 * (lo + hi);
  return v;
}

void draw_cells(ImageRgb& img, const NavGrid& g, const std::vector<GridDoor>& doors,
                const View& v) {
  std::vector<std::uint8_t> door(static_cast<std::size_t>(g.width()) * g.height(), 0);
  for_each_door_cell(g, doors,
                     [&](int x, int y) { door[static_cast<std::size_t>(y) * g.width() + x] = 1; });
  for (int y = v.y0; y < v.y1; ++y)
    for (int x = v.x0; x < v.x1; ++x) {
      const auto c = g.cell_of(v.world(x, y));
      if (!c) continue;
      img.set(x, y,
              door[static_cast<std::size_t>(c->y()) * g.width() + c->x()]
                  ? grid_door_color()
                  : grid_cell_color(g, c->x(), c->y()));
    }
}

// A world-sized square of the plan's quality layer per rated candidate (Fig. 1b).
void draw_quality(ImageRgb& img, const NavGrid& g, const NbvResult& r, const View& v) {
  float q_max = 0;
  for (const float q : r.lattice_quality) q_max = std::max(q_max, q);
  const double half_m = 0.5 * r.lattice_step_cells * g.cell_m();
  for (std::size_t i = 0; i < r.lattice_cells.size(); ++i) {
    if (r.lattice_quality[i] <= 0) continue;
    const Vec2 c = g.cell_center(r.lattice_cells[i].x(), r.lattice_cells[i].y());
    int xa, ya, xb, yb;
    v.px(c + Vec2(-half_m, half_m), xa, ya);
    v.px(c + Vec2(half_m, -half_m), xb, yb);
    const auto q = static_cast<std::uint8_t>(60 + 195 * r.lattice_quality[i] / q_max);
    fill_rect(img, xa, ya, std::max(xa, xb - 1), std::max(ya, yb - 1), {q, q, q});
  }
}

void thick_line(ImageRgb& img, const View& v, const Vec2& a, const Vec2& b, int t, Rgb c) {
  int x0, y0, x1, y1;
  v.px(a, x0, y0);
  v.px(b, x1, y1);
  for (int o = -(t / 2); o <= (t - 1) / 2; ++o) {
    draw_line(img, x0 + o, y0, x1 + o, y1, c);
    draw_line(img, x0, y0 + o, x1, y1 + o, c);
  }
}

void draw_overlays(ImageRgb& img, const NavGrid& g, const ViewPlan* plan, const Pose2& robot,
                   std::span<const Pose2> travelled, const View& v, int t) {
  if (plan) draw_quality(img, g, plan->rating, v);
  for (std::size_t i = 1; i < travelled.size(); ++i)
    thick_line(img, v, {travelled[i - 1].x, travelled[i - 1].y}, {travelled[i].x, travelled[i].y},
               t, {0, 120, 140});
  if (plan)
    for (std::size_t i = 1; i < plan->path.waypoints.size(); ++i)
      thick_line(img, v, plan->path.waypoints[i - 1], plan->path.waypoints[i], t + 1,
                 {220, 0, 220});
  const int disc = std::max(3 * t, static_cast<int>(std::lround(0.2 * v.ppm)));
  if (plan && plan->outcome == ViewPlan::Outcome::kView) {
    for (const auto& b : plan->beams) {
      if (b.kind == SimulatedBeam::kNone) continue;
      thick_line(img, v, plan->position,
                 plan->position + b.range_m * Vec2(std::cos(b.angle), std::sin(b.angle)), 1,
                 b.kind == SimulatedBeam::kWall ? Rgb{0, 170, 0} : Rgb{255, 140, 0});
    }
    int x, y;
    v.px(plan->position, x, y);
    draw_disc(img, x, y, disc, {230, 0, 0});
    thick_line(img, v, plan->position,
               plan->position + 0.7 * Vec2(std::cos(plan->heading), std::sin(plan->heading)), t + 1,
               {230, 0, 0});
  }
  int x, y;
  v.px({robot.x, robot.y}, x, y);
  draw_disc(img, x, y, disc, {30, 60, 255});
  thick_line(img, v, {robot.x, robot.y},
             Vec2(robot.x, robot.y) + 0.7 * Vec2(std::cos(robot.yaw), std::sin(robot.yaw)), t,
             {30, 60, 255});
}

// The scale bar on a light panel, bottom left of the map.
void draw_scale(ImageRgb& img, const View& v, int s) {
  fill_rect(img, v.x0 + 4 * s, v.y1 - 22 * s, v.x0 + 330 * s, v.y1 - 4 * s, kPanel);
  draw_scale_bar(img, v.x0 + 12 * s, v.y1 - 18 * s, v.ppm, s);
}

void draw_legend(ImageRgb& img, int x0, int y0, int s, double cell_m) {
  fill_rect(img, x0, y0, img.width - 1, img.height - 1, kPanel);
  const int line = 16 * s;
  int y = y0 + 10 * s;
  const auto entry = [&](const char* name, Rgb c) {
    draw_swatch(img, x0 + 10 * s, y, c, name, s);
    y += line;
  };
  for (const auto& l : grid_legend()) entry(l.name, l.color);
  char cells[48];
  std::snprintf(cells, sizeof cells, "grid: %.2f m cells", cell_m);
  draw_text(img, x0 + 10 * s, y + 2 * s, cells, {0, 0, 0}, s);
  y += line + 6 * s;
  const std::pair<const char*, Rgb> extra[] = {{"quality (bright: high)", {200, 200, 200}},
                                               {"robot", {30, 60, 255}},
                                               {"path travelled", {0, 120, 140}},
                                               {"next view", {230, 0, 0}},
                                               {"planned path", {220, 0, 220}},
                                               {"beam to wall", {0, 170, 0}},
                                               {"beam to unknown", {255, 140, 0}}};
  for (const auto& [name, c] : extra) entry(name, c);
}

}  // namespace

std::string step_header(const StepFigures& f) {
  char b[256];
  int n = std::snprintf(b, sizeof b, "image %d   %s", f.image, f.mode.c_str());
  if (f.floor) n += std::snprintf(b + n, sizeof b - n, "   floor %.1f %%", 100 * *f.floor);
  if (f.walls) n += std::snprintf(b + n, sizeof b - n, "   walls %.1f %%", 100 * *f.walls);
  std::snprintf(b + n, sizeof b - n, "   explored %.1f m2   time %.0f s   path %.1f m",
                f.explored_m2, f.time_s, f.path_m);
  return b;
}

ImageRgb render_step_frame(const NavGrid& g, const std::vector<GridDoor>& doors,
                           const ViewPlan* plan, const Pose2& robot,
                           std::span<const Pose2> travelled, const StepFigures& f,
                           const StepImageSettings& st) {
  if (g.empty()) throw Error("grid", "empty grid: nothing to draw");
  if (st.width_px < 320 || st.height_px < 200 || st.width_px > 8192 || st.height_px > 8192)
    throw Error("step images", "the canvas must be 320 x 200 to 8192 x 8192 pixels");
  const int s = std::max(1, st.width_px / 900);  // text and line scale
  const int header = 14 * s + 12, legend = 190 * s;
  ImageRgb img(st.width_px, st.height_px, kBackground);
  const View v =
      fit(g, plan, robot, travelled, 0, header, st.width_px - legend, st.height_px, st.margin_m);
  draw_cells(img, g, doors, v);
  draw_overlays(img, g, plan, robot, travelled, v, s + 1);
  draw_scale(img, v, s);
  draw_legend(img, st.width_px - legend, header, s, g.cell_m());
  fill_rect(img, 0, 0, st.width_px - 1, header - 1, {30, 30, 30});
  draw_text(img, 8, 6, step_header(f), {255, 255, 255}, s + 1);
  return img;
}

ImageRgb downscale(const ImageRgb& img, int width) {
  if (width >= img.width) return img;
  const int w = std::max(1, width), h = std::max(1, img.height * w / img.width);
  ImageRgb out(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const int xa = x * img.width / w, xb = std::max(xa + 1, (x + 1) * img.width / w);
      const int ya = y * img.height / h, yb = std::max(ya + 1, (y + 1) * img.height / h);
      int sum[3] = {0, 0, 0}, n = 0;
      for (int yy = ya; yy < yb; ++yy)
        for (int xx = xa; xx < xb; ++xx, ++n)
          for (int c = 0; c < 3; ++c) sum[c] += img.get(xx, yy)[c];
      out.set(x, y,
              {static_cast<std::uint8_t>(sum[0] / n), static_cast<std::uint8_t>(sum[1] / n),
               static_cast<std::uint8_t>(sum[2] / n)});
    }
  return out;
}

}  // namespace gridnbv
