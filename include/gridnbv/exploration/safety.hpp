#pragma once
// Beyond the paper, which built RoSi so that one sensor serves model building and collision
// avoidance at once (Sec. I: the highest resolution in the heading direction): before every drive
// leg, the leg's swept footprint is checked against the latest depth image in the robot's own
// frame, so that neither a pose error nor an obstacle the map does not hold becomes a collision.
#include <limits>
#include <span>
#include <vector>

#include "gridnbv/core/point_cloud.hpp"
#include "gridnbv/grid/nav_grid.hpp"

namespace gridnbv {

struct SafetySettings {
  bool enabled = true;
  double footprint_radius_m = 0.25;  // the robot's own (grid.robot_radius_m adds a drift margin)
  double margin_m = 0.0;  // kept free beyond the footprint (grid.robot_radius_m is the planner's)
  int min_points = 3;     // returns in the swept footprint that block it (not noise)
  double stop_short_m = 0.3;  // a blocked leg is driven up to this short of the obstacle
  double cell_m = 0.1;        // cells of the height-difference test
  int max_stops = 3;          // stops in a row on the way to one view: the view is given up
  static constexpr double kNoiseTolerance_m = 0.02;  // of a return's position (RoSi: ~1 cm)
  void validate() const;                             // throws Error("safety", ...)
};

// The returns of a depth image the robot would hit, in its base frame (x ahead, the floor at
// z = 0) as xy: below grid.robot_height_m, and either higher than any ground the grid allows
// (ground_max_height_m + floor_tolerance_m) or more than floor_tolerance_m above the lowest
// return in their cell (a box on the floor, a wall's foot; a ramp rises less within a cell).
std::vector<Vec2> obstacle_returns(const PointCloud& sensor_cloud, const Iso3& T_base_sensor,
                                   const GridSettings& g, const SafetySettings& s);

struct SweptCheck {
  bool blocked = false;
  double free_m = std::numeric_limits<double>::infinity();  // along the path to the first block
  Vec2 at = Vec2::Zero();                                   // the blocking return
  int returns = 0;                                          // returns in the swept footprint
};
// The footprint (radius + margin) swept along `path` (same frame as `obstacles`) against the
// obstacle returns. A robot that already stands closer than that to a return may pass at the
// distance it keeps now (less kNoiseTolerance_m), never closer: leaving must stay possible.
SweptCheck check_swept_path(std::span<const Vec2> obstacles, std::span<const Vec2> path,
                            const SafetySettings& s);

// Of earlier images' returns (xy in the frame of the pose estimates), those in the blind half of
// an image taken at `at`: behind it (RoSi sees ahead of its heading only), within keep_m. A leg
// that turns away from the latest image's heading is checked against them too.
std::vector<Vec2> returns_behind(std::span<const Vec2> earlier, const Pose2& at, double keep_m);

}  // namespace gridnbv
