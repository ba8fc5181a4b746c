#pragma once
#include <vector>

#include "gridnbv/grid/nav_grid.hpp"

namespace gridnbv {

// Doors on the grid (Sec. IV): cells with hasHighObstacle and without hasLowObstacle (a lintel)
// bordering isWall cells, grouped into an opening whose width lies between the robot's width and
// door_max_width_m. Beyond the paper: openings without a lintel (a narrow gap between walls).
struct DoorSettings {
  double robot_width_m = 0.6;         // narrower openings are no doors for this robot
  double door_max_width_m = 1.4;      // wider openings are passages
  double max_wall_thickness_m = 0.4;  // an opening is at most this deep
  double side_probe_m = 1.5;          // a side of a door is the half-disk of this radius beyond it
  double side_explored_share = 0.8;   // ... and explored when this share of its cells is
  bool find_openings_without_lintel = true;

  void validate() const;
};

struct GridDoor {
  Vec2 center = Vec2::Zero();
  Vec2 normal = Vec2::UnitX();  // unit, perpendicular to the opening
  double width_m = 0.0;
  double depth_m = 0.0;
  bool has_lintel = true;
  bool side_explored[2] = {false, false};  // the sides at -normal and at +normal
  int cells = 0;
  bool open() const { return !(side_explored[0] && side_explored[1]); }
};

std::vector<GridDoor> find_doors(const NavGrid& grid, const DoorSettings& s = {});

}  // namespace gridnbv
