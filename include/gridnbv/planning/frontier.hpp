#pragma once
#include <span>
#include <vector>

#include "gridnbv/planning/path.hpp"
#include "gridnbv/planning/planner.hpp"

namespace gridnbv {

// Baseline (issue 8): frontier-based exploration as in explore_lite (Yamauchi 1997; Horner's
// explore_lite for ROS). Frontier cells are explored free cells (isGround) with a 4-neighbour of
// unknown floor; they are grouped 8-connected. A frontier's cost is
//   potential_scale * path distance to its goal - gain_scale * its size (cells * cell size),
// the cheapest one is driven to, and goals that fail are blacklisted.
struct FrontierSettings {
  double potential_scale = 3.0;       // explore_lite's default
  double gain_scale = 1.0;            // explore_lite's default
  double min_frontier_size_m = 0.75;  // smaller frontiers are ignored (explore_lite's default)
  double goal_radius_m = 1.5;         // the goal is the reachable drivable cell nearest to the
                               // frontier's centroid within this distance of one of its cells
                               // (explored cells beside the unknown are rarely drivable: the
                               // robot looks at the frontier from a little way back)
  double blacklist_radius_m =
      0.5;                // a frontier whose goal lies this close to a failed goal is skipped
  void validate() const;  // throws Error("frontier", ...)
};

struct Frontier {
  std::vector<Eigen::Vector2i> cells;
  Vec2 centroid = Vec2::Zero();
  double size_m = 0.0;       // cells * cell size, as explore_lite measures it
  bool reachable = false;    // a reachable goal cell exists
  Vec2 goal = Vec2::Zero();  // where the robot stops to look at it
  double heading = 0.0;      // towards the frontier (its centroid, or its unknown side when close)
  double path_m = 0.0;       // path distance from the robot to the goal
  double cost = 0.0;
  bool blacklisted = false;
};

struct FrontierResult {
  // Reachable, not blacklisted frontiers, cheapest first; then the others (cost order undefined).
  std::vector<Frontier> frontiers;
  std::size_t candidates = 0;  // frontiers of at least min_frontier_size_m
  std::size_t reachable = 0;
  std::size_t blacklisted = 0;
  // The cheapest usable frontier, or nullptr.
  const Frontier* best() const {
    return !frontiers.empty() && frontiers.front().reachable && !frontiers.front().blacklisted
               ? &frontiers.front()
               : nullptr;
  }
};

// True for an explored free cell (isGround) next (4-connected) to one whose floor is unknown:
// unexplored and not void (a ray crossed the floor there and returned nothing), or explored with
// points above the robot only (a lintel, the ceiling), as a 2D costmap would see it.
bool is_frontier_cell(const NavGrid& grid, int ix, int iy);

// Every frontier of the grid, rated from the field's start.
FrontierResult find_frontiers(const NavGrid& grid, const PathField& field,
                              const FrontierSettings& s = {}, std::span<const Vec2> blacklist = {});

// explore_lite's loop: the cheapest frontier is driven to and looked at with one depth image; a
// goal that cannot be reached, or whose image made no progress, is blacklisted. Done when no
// frontier is left.
class FrontierPlanner : public Planner {
 public:
  explicit FrontierPlanner(const FrontierSettings& s);
  ViewPlan decide(const MapModel& map, const ViewRequest& request) override;
  std::string viewed(const ViewPlan& view, bool progress) override;
  const char* mode_name() const override { return "Frontier"; }
  const char* why_frontier_left() const override {
    return "reachable, but blacklisted (its images added little) or below min_frontier_size_m";
  }

 private:
  FrontierSettings s_;
  std::vector<Vec2> blacklist_;
};

}  // namespace gridnbv
