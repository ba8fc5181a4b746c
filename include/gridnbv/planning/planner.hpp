#pragma once
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "gridnbv/core/enum_names.hpp"
#include "gridnbv/mapping/map_model.hpp"
#include "gridnbv/planning/nbv.hpp"

namespace gridnbv {

// The next-best-view planners: the paper's (Sec. III-IV) and the baselines (issue 8). A planner is
// one file implementing Planner, an enumerator here and a row in the registry (planners.cpp).
enum class PlannerKind { kStrand, kFrontier, kVolumetric };
std::span<const EnumName<PlannerKind>> names_of(PlannerKind);  // from the registry
inline const char* to_string(PlannerKind p) { return enum_name(p); }

// What the explorer asks for.
struct ViewRequest {
  Pose2 robot;
  RegionType region = RegionType::kRoom;  // the type of the region the robot is in
  CandidateFilter allow;                  // where a view may stand; empty: anywhere
  bool relax_overlap = false;  // no minimum of known walls in view (a hall wider than the range)
};

// A planner's answer: a view (a pose to take the next depth image from, and the path there), a
// goal it dropped (it learnt why and may be asked again), or nothing left to see.
struct ViewPlan {
  enum class Outcome { kView, kRetry, kDone };
  Outcome outcome = Outcome::kDone;
  Vec2 position = Vec2::Zero();
  double heading = 0.0;
  double quality = 0.0;  // the planner's rating of the view (strand: the quality of Sec. III-A)
  PathResult path;       // to the view (straight segments, Sec. III-B); its reason when none
  std::string note;      // the decision in one line, or why there is nothing left
  // Strand: the view's simulated beams and every candidate's rating (the quality layer), on the
  // map of revision `map_revision`.
  std::vector<SimulatedBeam> beams;
  NbvResult rating;
  std::uint64_t map_revision = 0;
};

class Planner {
 public:
  virtual ~Planner() = default;
  virtual ViewPlan decide(const MapModel& map, const ViewRequest& request) = 0;
  // The view's depth image was taken; `progress`: it explored at least the explorer's minimum
  // gain. Returns a note for the mission log, or "".
  virtual std::string viewed(const ViewPlan& view, bool progress) {
    (void)view, (void)progress;
    return {};
  }
  // The unexplored cells (world xy) the view aims at, on the map as it is now (images on the way
  // may have changed it since the plan); empty for planners that trace no beams.
  virtual std::vector<Vec2> aimed_cells(const MapModel& map, const ViewPlan& view) const {
    (void)map, (void)view;
    return {};
  }
  // true: the explorer runs Sec. IV's strategy (rings, regions, doors) around this planner's
  // views; false: the planner's own loop (decide, drive, look) in mode mode_name().
  virtual bool explores_by_region() const { return false; }
  virtual const char* mode_name() const = 0;
  // The planner reads MapModel::volume().
  virtual bool needs_volume() const { return false; }
  // Why a reachable frontier left at the end was not explored (the mission's leftovers).
  virtual const char* why_frontier_left() const = 0;
};

}  // namespace gridnbv
