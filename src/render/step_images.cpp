#include "gridnbv/render/step_images.hpp"

#include <cstdio>
#include <filesystem>

#include "gridnbv/io/png.hpp"

namespace gridnbv {

StepImages::StepImages(std::string dir, const StepImageSettings& s) : dir_(std::move(dir)), s_(s) {}

StepImages::~StepImages() = default;

void StepImages::add(const NavGrid& grid, const std::vector<GridDoor>& doors, const ViewPlan* plan,
                     const Pose2& robot, std::span<const Pose2> travelled,
                     const StepFigures& figures) {
  if (grid.empty()) return;  // an image without a return (a recording's): nothing to draw yet
  char name[32];
  std::snprintf(name, sizeof(name), "steps/%03d.png", figures.image);
  const ImageRgb img = render_step_frame(grid, doors, plan, robot, travelled, figures, s_);
  write_png((std::filesystem::path(dir_) / name).string(), img);
  const ImageRgb small = downscale(img, s_.gif_width_px);
  if (!gif_)
    gif_ = std::make_unique<GifWriter>((std::filesystem::path(dir_) / "explore.gif").string(),
                                       small.width, small.height, s_.gif_delay_cs);
  gif_->add(small);
}

void StepImages::write_animation() {
  if (!gif_) return;
  gif_->finish();
  gif_.reset();
}

}  // namespace gridnbv
