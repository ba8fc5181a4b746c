#pragma once
#include <optional>
#include <span>
#include <vector>

#include "gridnbv/grid/doors.hpp"
#include "gridnbv/grid/regions.hpp"
#include "gridnbv/planning/path.hpp"

namespace gridnbv {

// A way into a new room (FindNewRoom, Sec. IV).
struct DoorOption {
  Vec2 approach = Vec2::Zero();  // a drivable cell before the door, on the visited side
  Vec2 cross = Vec2::Zero();     // the point beyond it
  double facing = 0.0;           // the heading through the door
  double cost = 0.0;             // path length from the robot to `approach`
  Vec2 center = Vec2::Zero();    // the door's
};

// A door leads to a new room when the region on one side holds a spot the robot scanned from
// (`visited`) and the region on the other side holds none (or is still unknown): rooms are entered
// once. Doors within 0.4 m of `skip` (crossed or failed before) are left out; `clearance_m` is how
// far from the door's centre it is approached and left. Cheapest first.
std::vector<DoorOption> door_options(const NavGrid& grid, const std::vector<GridDoor>& doors,
                                     const RegionMap& regions, const PathField& field,
                                     std::span<const Pose2> visited, std::span<const Vec2> skip,
                                     double clearance_m);

// The drivable cell nearest to p within r (spiral by rings), if any.
std::optional<Vec2> snap_drivable(const NavGrid& grid, const Vec2& p, double r);

// Whether a point of `list` lies within r of p.
bool near_any(std::span<const Vec2> list, const Vec2& p, double r);

}  // namespace gridnbv
