#pragma once
// One picture of a mission step (steps/NNN.png, explore.gif): every step of a mission on one
// canvas size, so they can be compared and animated.
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "gridnbv/core/image.hpp"
#include "gridnbv/grid/doors.hpp"
#include "gridnbv/planning/planner.hpp"

namespace gridnbv {

struct StepImageSettings {
  int width_px = 1280;  // every steps/NNN.png
  int height_px = 800;
  int gif_width_px = 640;  // explore.gif's frames: the same pictures, scaled down
  int gif_delay_cs = 20;   // hundredths of a second a frame (the last lingers longer)
  double margin_m = 1.0;   // around the explored area, the robot, the path and the view
};

// What the header line says about the step.
struct StepFigures {
  int image = 0;  // 1, 2, ...
  std::string mode;
  std::optional<double> floor, walls;  // coverage shares, where the ground truth is known
  double explored_m2 = 0.0;
  double time_s = 0.0;  // mission time
  double path_m = 0.0;
};
std::string step_header(const StepFigures& f);

// The step's picture, settings.width_px x settings.height_px: the header line; the grid's
// attributes cropped to the explored area (plus the margin, the robot, the planned path and
// view) and scaled to fit; the quality layer of the plan's candidates (brightness, Fig. 1b), the
// path travelled so far, the planned path, the view with its rated beams and the robot; a scale
// bar in metres; the legend. Text grows with the canvas.
ImageRgb render_step_frame(const NavGrid& grid, const std::vector<GridDoor>& doors,
                           const ViewPlan* plan, const Pose2& robot,
                           std::span<const Pose2> travelled, const StepFigures& figures,
                           const StepImageSettings& s = {});

// `img` scaled to `width` pixels (the aspect kept), each pixel the mean of those it covers.
ImageRgb downscale(const ImageRgb& img, int width);

}  // namespace gridnbv
