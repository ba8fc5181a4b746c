#pragma once
#include "gridnbv/planning/planner.hpp"

namespace gridnbv {

// The paper's planner (Sec. III): the reachable candidates rated by their simulated horizontal
// scans (nbv.hpp), the best one's path cut into straight segments. The explorer runs the room by
// room strategy of Sec. IV around it.
ViewPlan plan_strand_view(const NavGrid& grid, const ViewRequest& request, const NbvSettings& s);

class StrandPlanner : public Planner {
 public:
  explicit StrandPlanner(const NbvSettings& s);
  ViewPlan decide(const MapModel& map, const ViewRequest& request) override;
  std::vector<Vec2> aimed_cells(const MapModel& map, const ViewPlan& view) const override;
  bool explores_by_region() const override { return true; }
  const char* mode_name() const override { return "Strand"; }
  const char* why_frontier_left() const override {
    return "reachable, but no view from there rates above min_quality";
  }

 private:
  NbvSettings s_;
};

}  // namespace gridnbv
