#include "gridnbv/planning/strand.hpp"

#include <cmath>
#include <sstream>

#include "gridnbv/core/format.hpp"

namespace gridnbv {

ViewPlan plan_strand_view(const NavGrid& grid, const ViewRequest& request, const NbvSettings& s) {
  NbvSettings settings = s;
  if (request.relax_overlap) settings.min_wall_hits = 0;
  NbvDecision d = decide_next_view(grid, request.robot, request.region, settings, request.allow);
  ViewPlan v;
  v.path = std::move(d.path);
  if (d.rating.has_view()) {
    const ViewCandidate& best = d.rating.ranked.front();
    v.position = best.position;
    v.heading = best.heading;
    v.quality = best.quality;
  }
  if (v.path.reachable) {
    v.outcome = ViewPlan::Outcome::kView;
    v.beams = simulate_view(grid, v.position, v.heading, s);
    std::ostringstream o;
    o.precision(3);
    o << "next view " << fmt_xy(v.position) << " heading " << rad2deg(v.heading) << " deg, quality "
      << v.quality << ", path " << v.path.length_m << " m";
    v.note = o.str();
  } else {
    v.note = v.path.reason;
  }
  v.rating = std::move(d.rating);
  return v;
}

StrandPlanner::StrandPlanner(const NbvSettings& s) : s_(s) { s_.validate(); }

ViewPlan StrandPlanner::decide(const MapModel& map, const ViewRequest& request) {
  ViewPlan v = plan_strand_view(map.grid(), request, s_);
  v.map_revision = map.revision();
  return v;
}

std::vector<Vec2> StrandPlanner::aimed_cells(const MapModel& map, const ViewPlan& v) const {
  const NavGrid& g = map.grid();
  const std::vector<SimulatedBeam> beams =
      map.revision() == v.map_revision ? v.beams : simulate_view(g, v.position, v.heading, s_);
  std::vector<Vec2> aimed;
  for (const auto& b : beams)
    if (b.kind == SimulatedBeam::kUnexplored)
      aimed.push_back(v.position +
                      (b.range_m + 0.5 * g.cell_m()) * Vec2(std::cos(b.angle), std::sin(b.angle)));
  return aimed;
}

}  // namespace gridnbv
