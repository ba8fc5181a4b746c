// Issue 20, item 4: what the planner cannot reach says why, in metres.
#include "gridnbv/exploration/leftovers.hpp"

#include <gtest/gtest.h>

#include "planning/grid_fixtures.hpp"

namespace gridnbv {
namespace {

// Two rooms 3 m deep side by side, joined by an opening `gap_m` wide in the wall at x = 3; the
// east room's floor is known to x = 5 (a frontier there), its walls run on to x = 6.
NavGrid two_rooms(double gap_m, const GridSettings& s) {
  PointCloud c;
  test::floor_area(c, 0, 0, 3, 3);
  test::floor_area(c, 3.2, 0, 5, 3);
  test::floor_area(c, 3.0, 1.2, 3.2, 1.2 + gap_m);
  test::wall(c, -0.2, -0.2, 6, 0);
  test::wall(c, -0.2, 3, 6, 3.2);
  test::wall(c, -0.2, 0, 0, 3);
  test::wall(c, 3.0, 0, 3.2, 1.2);
  test::wall(c, 3.0, 1.2 + gap_m, 3.2, 3);
  NavGrid g(s);
  g.insert(c);
  return g;
}

std::string frontier_reason(double gap_m, const GridSettings& s = {}) {
  const NavGrid g = two_rooms(gap_m, s);
  const auto left = explain_leftovers(g, {}, {1.5, 1.5, 0.0}, {}, {}, "no view rates", 0.25);
  std::string all;
  for (const auto& l : left) {
    if (l.what.rfind("frontier at (4.9", 0) == 0) return l.reason;
    all += l.what + ": " + l.reason + "; ";
  }
  return "no frontier at x = 5 listed: " + all;
}

TEST(Leftovers, AnUnreachableFrontierSaysHowNarrowTheWayIsAndWhere) {
  // 1 m: drivable all through; 0.6 m: a path passes at 0.30 m (more than grid.passage_radius_m,
  // issue 20 item 4): the frontier is the planner's to explain in both.
  EXPECT_EQ(frontier_reason(1.0), "no view rates");
  EXPECT_EQ(frontier_reason(0.6), "no view rates");
  // 0.5 m: the 0.25 m footprint fits between the cells' centres, a path's clearance does not.
  const std::string mid = frontier_reason(0.5);
  EXPECT_NE(mid.find("unreachable for the planner: the footprint (0.25 m) fits"), std::string::npos)
      << mid;
  EXPECT_NE(mid.find("0.25 m at (3."), std::string::npos) << mid;  // how and where: the opening
  EXPECT_NE(mid.find("grid.passage_radius_m = 0.28"), std::string::npos) << mid;
  // 0.4 m: too narrow for the robot itself.
  const std::string narrow = frontier_reason(0.4);
  EXPECT_NE(narrow.find("unreachable: too narrow for the robot"), std::string::npos) << narrow;
}

}  // namespace
}  // namespace gridnbv
