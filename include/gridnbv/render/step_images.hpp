#pragma once
#include <memory>
#include <span>
#include <string>

#include "gridnbv/core/image.hpp"
#include "gridnbv/grid/doors.hpp"
#include "gridnbv/io/gif.hpp"
#include "gridnbv/planning/planner.hpp"
#include "gridnbv/render/step_frame.hpp"

namespace gridnbv {

// The pictures of a mission: DIR/steps/NNN.png after every depth image (render_step_frame, one
// canvas size for the whole mission), and DIR/explore.gif, the same pictures scaled down, one
// frame per image, written as the mission goes (nothing of it is held but the last frame).
class StepImages {
 public:
  explicit StepImages(std::string dir, const StepImageSettings& s = {});
  ~StepImages();
  // The picture of image figures.image; `doors`: the grid's (find_doors); `travelled`: the
  // robot's poses at every image so far.
  void add(const NavGrid& grid, const std::vector<GridDoor>& doors, const ViewPlan* plan,
           const Pose2& robot, std::span<const Pose2> travelled, const StepFigures& figures);
  // Finishes explore.gif (if any frame).
  void write_animation();

 private:
  std::string dir_;
  StepImageSettings s_;
  std::unique_ptr<GifWriter> gif_;
};

}  // namespace gridnbv
