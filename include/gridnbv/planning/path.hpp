#pragma once
#include <cmath>
#include <string>
#include <vector>

#include "gridnbv/grid/nav_grid.hpp"

namespace gridnbv {

// Path planning on the grid (Sec. III-B): shortest paths over drivable cells, 8-connected with
// true diagonal costs, from one start to every cell at once (Dijkstra); a path is then cut into
// straight segments by testing direct lines for collisions. Beyond the paper, a path may pass
// closer to obstacles than drivable cells keep, down to grid.passage_radius_m, at a cost
// (grid.passage_cost): narrow doors the footprint fits through (issue 20, item 4).
class PathField {
 public:
  // Searches from the cell holding `start`. The start may be undrivable (the robot stands a
  // little too close to something just seen): the search then leaves it through obstacle-free
  // ground until it reaches drivable cells.
  PathField(const NavGrid& grid, const Vec2& start);

  bool start_in_grid() const { return start_ok_; }
  // Path cost to the cell in metres (its length, a metre closer than drivable cells keep
  // counting 1 + grid.passage_cost), +infinity if unreachable.
  double distance(int ix, int iy) const;
  bool reachable(int ix, int iy) const { return std::isfinite(distance(ix, iy)); }
  // The cell path from the start to (ix, iy), start first; empty if unreachable.
  std::vector<Eigen::Vector2i> cells_to(int ix, int iy) const;
  std::size_t cells_reached() const { return reached_; }

 private:
  const NavGrid& g_;
  Eigen::Vector2i start_ = Eigen::Vector2i::Zero();
  bool start_ok_ = false;
  std::vector<float> dist_;
  std::vector<std::int32_t> parent_;
  std::size_t reached_ = 0;
};

// True if the straight line between the two cells' centres crosses only drivable cells (every
// cell the line touches, corners included); with passable_ok, only passable ones.
bool line_is_free(const NavGrid& grid, const Eigen::Vector2i& a, const Eigen::Vector2i& b,
                  bool passable_ok = false);

// Whether what stands on the cell's floor is known: ground, a low obstacle, a step, or nothing
// (void). A cell holding only points above the robot (a lintel, the ceiling, the top of a box
// whose sides were not seen) is not: a 2D costmap from the same points would not know it either.
bool floor_known(const NavGrid& grid, int ix, int iy);
// True if floor_known holds for every cell within radius_m: a goal there cannot turn out to touch
// an obstacle not yet seen (baseline goals are drawn anywhere on the known floor).
bool footprint_known(const NavGrid& grid, int ix, int iy, double radius_m);

struct PathResult {
  bool reachable = false;
  std::string reason;              // why not, when not reachable
  std::vector<Vec2> waypoints;     // start, segment ends..., goal (cell centres)
  double length_m = 0.0;           // along the grid path (what the robot's planner optimises)
  double segments_length_m = 0.0;  // along the straight segments (what the robot drives)
};

// Cuts a cell path into straight segments: from the current start, the direct line to each next
// path cell is tested; the last collision-free cell ends the segment (Sec. III-B).
std::vector<Eigen::Vector2i> straight_segments(const NavGrid& grid,
                                               const std::vector<Eigen::Vector2i>& path);

// The path from the field's start to `goal`, as straight segments; unreachable goals are
// reported with the reason.
PathResult plan_path(const NavGrid& grid, const PathField& field, const Vec2& goal);

}  // namespace gridnbv
