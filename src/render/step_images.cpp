#include "gridnbv/render/step_images.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "gridnbv/io/gif.hpp"
#include "gridnbv/io/png.hpp"
#include "gridnbv/render/grid_image.hpp"
#include "gridnbv/render/plan_image.hpp"

namespace gridnbv {

StepImages::StepImages(std::string dir, const DoorSettings& doors)
    : dir_(std::move(dir)), doors_(doors) {}

void StepImages::add(int scan, const NavGrid& grid, const ViewPlan* plan, const Pose2& robot) {
  char name[32];
  std::snprintf(name, sizeof(name), "steps/%03d.png", scan);
  const auto doors = find_doors(grid, doors_);
  // Cropped to what has been explored: the grid also holds the unknown around each view.
  const CellWindow win = plan_window(grid, plan, robot);
  write_png((std::filesystem::path(dir_) / name).string(),
            render_plan(grid, doors, plan, robot, 2, &win));
  frames_.push_back({render_plan(grid, doors, plan, robot, 1, &win),
                     grid.origin() + Vec2(win.x0, win.y0) * grid.cell_m()});
  cell_m_ = grid.cell_m();
  if (frames_.size() > 60) {
    std::vector<Frame> kept;
    for (std::size_t i = 0; i < frames_.size(); i += 2) kept.push_back(std::move(frames_[i]));
    frames_ = std::move(kept);
  }
}

namespace {

// The grid part of a frame, without the legend strip (its column differs with the grid's width).
ImageRgb without_legend(const ImageRgb& img) {
  const int w = img.width - kGridLegendWidthPx;
  ImageRgb g(w, img.height);
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < w; ++x) g.set(x, y, img.get(x, y));
  return g;
}

}  // namespace

void StepImages::write_animation() {
  if (frames_.empty()) return;
  // Frames of a growing grid, placed on one canvas by their world origins.
  for (auto& f : frames_) f.img = without_legend(f.img);
  const double px_m = cell_m_;
  Vec2 lo = frames_.front().origin, hi = lo;
  for (const auto& f : frames_) {
    lo = lo.cwiseMin(f.origin);
    hi = hi.cwiseMax(f.origin + Vec2(f.img.width, f.img.height) * px_m);
  }
  const int w = static_cast<int>(std::ceil((hi.x() - lo.x()) / px_m)),
            h = static_cast<int>(std::ceil((hi.y() - lo.y()) / px_m));
  std::vector<ImageRgb> aligned;
  for (const auto& f : frames_) {
    ImageRgb c(w, h, {70, 70, 70});
    const int ox = static_cast<int>(std::lround((f.origin.x() - lo.x()) / px_m));
    const int oy = h - static_cast<int>(std::lround((f.origin.y() - lo.y()) / px_m)) - f.img.height;
    for (int y = 0; y < f.img.height; ++y)
      for (int x = 0; x < f.img.width; ++x) c.set(ox + x, oy + y, f.img.get(x, y));
    aligned.push_back(std::move(c));
  }
  frames_.clear();
  frames_.shrink_to_fit();
  write_gif((std::filesystem::path(dir_) / "explore.gif").string(), aligned, 60);
}

}  // namespace gridnbv
