#pragma once
#include <string>
#include <vector>

#include "gridnbv/core/image.hpp"
#include "gridnbv/grid/doors.hpp"
#include "gridnbv/planning/planner.hpp"

namespace gridnbv {

// The pictures of a mission: DIR/steps/NNN.png after every depth image (the grid, the robot and
// the view that led there, render_plan), and DIR/explore.gif, their animation at one pixel per cell
// (at most about 60 frames: beyond, every second one goes, so the animation stays even).
class StepImages {
 public:
  StepImages(std::string dir, const DoorSettings& doors);
  // Image `scan` (1, 2, ...) of the mission: its step picture, and a frame.
  void add(int scan, const NavGrid& grid, const ViewPlan* plan, const Pose2& robot);
  // Writes the animation (if any frame) and frees the frames.
  void write_animation();

 private:
  struct Frame {
    ImageRgb img;
    Vec2 origin;  // the grid's, at one pixel per cell
  };
  std::string dir_;
  DoorSettings doors_;
  double cell_m_ = 0.05;
  std::vector<Frame> frames_;
};

}  // namespace gridnbv
