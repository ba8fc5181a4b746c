// The exploration strategy of Sec. IV (Fig. 5): a ring of images where the robot enters a region
// (FastRoomScan), the region explored with the planner's views (ExploreRoom, ExploreFloor), then
// the next room through a door (FindNewRoom), until no open door is left (Finished).
#include <algorithm>
#include <cmath>
#include <numbers>

#include "gridnbv/core/error.hpp"
#include "gridnbv/core/format.hpp"
#include "gridnbv/exploration/door_choice.hpp"
#include "gridnbv/exploration/explorer.hpp"
#include "gridnbv/exploration/region_typing.hpp"
#include "gridnbv/grid/regions.hpp"
#include "stopwatch.hpp"

namespace gridnbv {

void Explorer::run_rooms() {
  const ExplorerSettings& e = s_.explorer;
  fast_room_scan(true);
  rooms_.stall = 0;
  while (step_ < e.max_steps) {
    ++step_;
    const Mode mode = rooms_.region != RegionType::kRoom ? Mode::kExploreFloor : Mode::kExploreRoom;
    auto [regions, d] = decide_in_region();
    const bool good =
        d.path.reachable && d.quality >= e.min_quality && rooms_.stall < e.stall_views;
    if (!good) {
      event(mode, EventType::kDecision,
            !d.path.reachable               ? "region done: " + d.path.reason
            : rooms_.stall >= e.stall_views ? "region done: the last views added little"
                                            : "region done: the best view rates below min_quality");
      rooms_.stall = 0;
      if (find_new_room()) continue;
      if (r_.collisions > 0) return end_by_failed_move();
      if (stall_all_ >= e.finish_stall_views) {
        r_.finished = true;
        r_.finish_reason = "no open door left and the last " + std::to_string(stall_all_) +
                           " depth images added little";
        return;
      }
      if (!back_to_unfinished_region(regions, d)) {
        r_.finished = true;
        r_.finish_reason = "no open door left and no worthwhile view in any region";
        return;
      }
      event(mode, EventType::kDecision, "back to an unfinished region");
    }
    event(mode, EventType::kDecision, d.note);
    if (const Drive dr = drive(d.path.waypoints, d.heading, mode); dr != Drive::kArrived) {
      if (dr == Drive::kFailed) return end_by_failed_move();
      give_up_blocked(d, mode);
      continue;  // blocked: plan again on the map with the new image
    }
    // The unexplored cells this view aims at (its beams' ends) and did not see are hidden in 3D:
    // no view aims at them again (without this, views creep by a lattice step towards the same
    // hidden cells). mark_unseen leaves explored cells alone.
    const std::vector<Vec2> aimed = planner_->aimed_cells(map_, d);
    const double gain = scan(mode, &d);
    map_.mark_unseen(aimed);
    rooms_.stall = gain < e.min_gain_m2 ? rooms_.stall + 1 : 0;
  }
  r_.finish_reason = "step limit reached (" + std::to_string(e.max_steps) + " steps)";
}

// No view twice from the same spot: a view whose unknown cells stay unknown (hidden in 3D) would
// otherwise be taken again and again.
bool Explorer::fresh_spot(const Eigen::Vector2i& c) const {
  const Vec2 p = grid().cell_center(c.x(), c.y());
  const double spacing = s_.explorer.min_view_spacing_m;
  return std::none_of(r_.trajectory.begin(), r_.trajectory.end(),
                      [&](const Pose2& q) { return (Vec2(q.x, q.y) - p).norm() < spacing; }) &&
         std::none_of(rooms_.blocked_views.begin(), rooms_.blocked_views.end(),
                      [&](const Vec2& q) { return (q - p).norm() < spacing; });
}

// The map's regions, bounded by walls and doors, and the next view in the one the robot is in
// (Sec. IV: room by room).
Explorer::RegionDecision Explorer::decide_in_region() {
  const Pose2 est = pose_.estimate();
  ++r_.decisions;
  const Stopwatch sw(r_.planning_s);
  RegionDecision out{segment_regions(grid(), find_doors(grid(), s_.doors)), {}};
  const RegionMap& regions = out.regions;
  int here = -1;
  // Stopped at the edge of a doorway, the robot stands on the door's barrier: its region is
  // then the side it is on (without a region, the views of every region would be open to it,
  // and a room would be explored as a part of the corridor, its door never taken as one).
  if (const auto cell = grid().cell_of({est.x, est.y}))
    here = region_near(regions, cell->x(), cell->y(),
                       static_cast<int>(std::ceil(0.5 / grid().cell_m())));
  const auto in_region = [&](const Eigen::Vector2i& c) {
    return fresh_spot(c) && (here < 0 || regions.at(c.x(), c.y()) == here);
  };
  out.view = planner_->decide(map_, {est, rooms_.region, in_region});
  return out;
}

// No new room: back to an unfinished region, if a view anywhere is still worth it; in a hall
// wider than the scanner's range no view sees enough walls, so, beyond the paper, the overlap is
// then left to the floor and the minimum of wall hits dropped. That region's type is the one its
// FastRoomScan found (looked up in the step's segmentation, `regions`).
bool Explorer::back_to_unfinished_region(const RegionMap& regions, ViewPlan& d) {
  const CandidateFilter fresh = [this](const Eigen::Vector2i& c) { return fresh_spot(c); };
  const double min_quality = s_.explorer.min_quality;
  {
    const Stopwatch sw(r_.planning_s);
    const Pose2 est = pose_.estimate();  // the door attempts may have moved the robot
    d = planner_->decide(map_, {est, rooms_.region, fresh});
    if (!(d.path.reachable && d.quality >= min_quality))
      d = planner_->decide(map_, {est, rooms_.region, fresh, true});
  }
  if (!(d.path.reachable && d.quality >= min_quality)) return false;
  if (const int label = regions.at_point(d.position); label >= 0)
    for (const auto& rec : r_.regions)
      if (regions.at_point(rec.spot) == label) rooms_.region = rec.type;
  return true;
}

void Explorer::fast_room_scan(bool first_taken) {
  const int n = s_.explorer.fast_room_scan_images;
  const Pose2 start = pose_.estimate();
  if (!first_taken) rooms_.no_return_shares.clear();
  r_.regions.push_back({.spot = {start.x, start.y}, .scans = first_taken ? 1 : 0});
  for (int k = first_taken ? 1 : 0; k < n; ++k) {
    if (k > 0) {
      robot_.turn_to(wrap_angle(start.yaw + 2 * std::numbers::pi * k / n));
      pose_.sync();
    }
    scan(Mode::kFastRoomScan);
  }
  type_region(r_.regions.back());
}

// The ring's no-return share (Sec. IV), recorded under either rule; then the region's type by
// regions.rule (the paper's share where no segmented region holds the robot).
void Explorer::type_region(RegionRecord& rec) {
  const auto& shares = rooms_.no_return_shares;
  const std::size_t m = std::min<std::size_t>(
      shares.size(), static_cast<std::size_t>(s_.explorer.fast_room_scan_images));
  double share = 0.0;
  for (std::size_t i = shares.size() - m; i < shares.size(); ++i) share += shares[i];
  share /= std::max<std::size_t>(1, m);
  rooms_.no_return_shares.clear();
  rec.no_return_share = share;
  const std::string shares_text = fmt_g(share * 100, 3) + " % no-returns";
  const bool by_shape = s_.regions.rule == RegionTypeRule::kShape;
  if (by_shape && type_by_shape(rec)) {
    rooms_.region = rec.type;
    event(Mode::kFastRoomScan, EventType::kRegion,
          std::string("a ") + to_string(rec.type) + " by its shape: " + fmt_g(rec.width_m, 3) +
              " m wide, " + fmt_g(rec.typed_area_m2, 3) + " m2 seen, " +
              std::to_string(rec.neighbours) + (rec.neighbours == 1 ? " door (" : " doors (") +
              shares_text + ")");
    return;
  }
  rooms_.region = share > s_.regions.floor_no_return_share ? RegionType::kFloor : RegionType::kRoom;
  rec.type = rooms_.region;
  event(Mode::kFastRoomScan, EventType::kRegion,
        std::string("a ") + to_string(rooms_.region) + ": " + shares_text +
            (by_shape ? " (no segmented region here)" : ""));
}

// Rule shape: the type of the segmented region the robot stands in (docs/segmentation.md).
bool Explorer::type_by_shape(RegionRecord& rec) {
  const Stopwatch sw(r_.planning_s);
  const Pose2 est = pose_.estimate();
  std::optional<SegmentRegion> region;
  try {
    region = region_at(grid(), {est.x, est.y}, s_.segmentation);
  } catch (const Error& e) {  // the paper's rule decides instead
    event(Mode::kFastRoomScan, EventType::kRegion, std::string("no type by shape: ") + e.what());
  }
  if (!region) return false;
  rec.type = region->type;
  rec.typed_area_m2 = region->area_m2;
  rec.width_m = region->width_m;
  rec.elongation = region->elongation;
  rec.neighbours = static_cast<int>(region->neighbours.size());
  return true;
}

bool Explorer::find_new_room() {
  std::vector<DoorOption> options;
  {
    const Stopwatch sw(r_.planning_s);
    const auto doors = find_doors(grid(), s_.doors);
    r_.doors_found = std::max<int>(r_.doors_found, static_cast<int>(doors.size()));
    const Pose2 est = pose_.estimate();
    std::vector<Vec2> skip = rooms_.crossed_doors;
    skip.insert(skip.end(), rooms_.failed_doors.begin(), rooms_.failed_doors.end());
    options = door_options(grid(), doors, segment_regions(grid(), doors),
                           PathField(grid(), {est.x, est.y}), r_.trajectory, skip,
                           s_.explorer.door_clearance_m);
  }
  for (const DoorOption& o : options) {
    ++step_;
    event(Mode::kFindNewRoom, EventType::kDoor, "approaching the open door at " + fmt_xy(o.center));
    const DoorAttempt a = through_door(o);
    if (a != DoorAttempt::kFailed) return a == DoorAttempt::kCrossed;
  }
  return false;
}

// Drives to the door, looks through it and crosses it, then takes a ring on the other side. A door
// the robot cannot reach or cross is failed (not tried again).
Explorer::DoorAttempt Explorer::through_door(const DoorOption& o) {
  const Mode mode = Mode::kFindNewRoom;
  // From where the robot is now (an earlier attempt may have moved it).
  const Pose2 now = pose_.estimate();
  const PathResult to_door = plan_path(grid(), PathField(grid(), {now.x, now.y}), o.approach);
  if (!to_door.reachable || drive(to_door.waypoints, o.facing, mode) != Drive::kArrived) {
    if (r_.collisions > 0) return DoorAttempt::kStopped;
    rooms_.failed_doors.push_back(o.center);
    return DoorAttempt::kFailed;
  }
  scan(mode);  // look through the door
  const Pose2 at = pose_.estimate();
  const auto beyond = snap_drivable(grid(), o.cross, 0.4);
  const PathResult cross =
      beyond ? plan_path(grid(), PathField(grid(), {at.x, at.y}), *beyond) : PathResult{};
  if (!cross.reachable) {
    event(mode, EventType::kDoor,
          "cannot cross the door at " + fmt_xy(o.center) + ": the far side is not drivable");
    rooms_.failed_doors.push_back(o.center);
    return DoorAttempt::kFailed;
  }
  if (const Drive dr = drive(cross.waypoints, o.facing, mode); dr != Drive::kArrived) {
    if (dr == Drive::kFailed) return DoorAttempt::kStopped;
    event(mode, EventType::kDoor, "cannot cross the door at " + fmt_xy(o.center) + ": blocked");
    rooms_.failed_doors.push_back(o.center);
    return DoorAttempt::kFailed;
  }
  rooms_.crossed_doors.push_back(o.center);
  event(mode, EventType::kDoor, "crossed the door at " + fmt_xy(o.center));
  fast_room_scan(false);
  return DoorAttempt::kCrossed;
}

}  // namespace gridnbv
