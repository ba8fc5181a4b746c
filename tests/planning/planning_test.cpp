#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "grid_fixtures.hpp"
#include "gridnbv/core/error.hpp"
#include "gridnbv/planning/nbv.hpp"
#include "gridnbv/planning/path.hpp"
#include "gridnbv/sensor/rosi.hpp"
#include "gridnbv/world/load.hpp"

namespace gridnbv {
namespace {

using test::floor_area;
using test::wall;
using test::west_known;

Eigen::Vector2i cell(const NavGrid& g, double x, double y) { return *g.cell_of({x, y}); }

TEST(Planning, PiecewiseLinearWeightAtAndBetweenBreakpoints) {
  NbvSettings s;
  s.distance_weight = {{0.5, 0.0}, {1.0, 1.0}, {3.0, 1.0}, {7.0, 0.2}};
  EXPECT_DOUBLE_EQ(s.weight_at(0.0), 0.0);  // before the first: constant
  EXPECT_DOUBLE_EQ(s.weight_at(0.5), 0.0);
  EXPECT_DOUBLE_EQ(s.weight_at(0.75), 0.5);
  EXPECT_DOUBLE_EQ(s.weight_at(1.0), 1.0);
  EXPECT_DOUBLE_EQ(s.weight_at(2.0), 1.0);
  EXPECT_DOUBLE_EQ(s.weight_at(5.0), 0.6);
  EXPECT_DOUBLE_EQ(s.weight_at(7.0), 0.2);
  EXPECT_DOUBLE_EQ(s.weight_at(20.0), 0.2);  // after the last: constant
  s.distance_weight = {{1.0, 0.0}, {0.5, 1.0}};
  EXPECT_THROW(s.validate(), Error);
  s = {};
  s.headings = 7;  // 360/7 is no multiple of 1.5
  EXPECT_THROW(s.validate(), Error);
}

// A 6 m x 4 m room known in its west part, unknown in its east part (x > 4).
NavGrid half_known_room() { return west_known(4.0); }

TEST(Planning, BestViewFacesTheUnknownFromWhereBothKindsAreSeen) {
  const NavGrid g = half_known_room();
  const NbvDecision d = decide_next_view(g, {1.0, 2.0, 0.0}, RegionType::kRoom);
  ASSERT_TRUE(d.rating.has_view());
  const ViewCandidate& v = d.rating.ranked.front();
  EXPECT_EQ(v.heading_index, 0);  // east, toward the unknown
  EXPECT_NEAR(v.heading, 0.0, 1e-12);
  EXPECT_LT(v.position.x(), 4.0);
  EXPECT_GE(v.unexplored_hits, 10);
  EXPECT_GE(v.wall_hits, 20);
  // Facing west, only known walls are seen: no unexplored hits, quality 0.
  const auto west = simulate_view(g, {2.0, 2.0}, std::numbers::pi);
  int unknown = 0;
  for (const auto& b : west) unknown += b.kind == SimulatedBeam::kUnexplored;
  EXPECT_EQ(unknown, 0);
  ASSERT_TRUE(d.path.reachable) << d.path.reason;
  EXPECT_NEAR((d.path.waypoints.back() - v.position).norm(), 0.0, 1e-9);
}

TEST(Planning, BeamsEndAtWallsAndUnexploredCellsAtTheRightRange) {
  const NavGrid g = half_known_room();
  const auto beams = simulate_view(g, {1.025, 2.025}, 0.0);
  // The centre beam (heading) goes east and ends at the first unexplored cell, x = 4.0.
  const SimulatedBeam& c = beams[beams.size() / 2];
  EXPECT_EQ(c.kind, SimulatedBeam::kUnexplored);
  EXPECT_NEAR(c.range_m, 4.0 - 1.025, 0.026);
  // The first and last beams (-90 and +90 degrees) end at the south and north walls.
  EXPECT_EQ(beams.front().kind, SimulatedBeam::kWall);
  EXPECT_NEAR(beams.front().range_m, 2.025, 0.026);
  EXPECT_EQ(beams.back().kind, SimulatedBeam::kWall);
  EXPECT_NEAR(beams.back().range_m, 4.0 - 2.025, 0.026);
}

// The east part was looked into and returned nothing (it is outside, past an open end): beams
// pass its void cells, neither they nor the unknown beyond them draw a view, and the grid grew
// to hold the marks.
TEST(Planning, VoidCellsDoNotDrawViews) {
  NavGrid g = half_known_room();
  std::vector<Vec2> crossings;
  for (double x = 4.025; x < 6.0; x += 0.05)  // a 2 m band; the unknown beyond it is void too
    for (double y = -4.5; y < 8.5; y += 0.05) crossings.emplace_back(x, y);
  const std::size_t marked = g.mark_void(crossings);
  EXPECT_GT(marked, 1000u);
  EXPECT_EQ(g.mark_void(crossings), 0u);  // marked once
  EXPECT_TRUE(g.is_void(cell(g, 5.0, 2.0).x(), cell(g, 5.0, 2.0).y()));
  EXPECT_FALSE(g.is_void(cell(g, 2.0, 2.0).x(), cell(g, 2.0, 2.0).y()));  // explored stays explored
  EXPECT_TRUE(g.cell_of({5.9, 8.4}).has_value());
  const auto east = simulate_view(g, {2.0, 2.0}, 0.0);
  for (const auto& b : east) EXPECT_NE(b.kind, SimulatedBeam::kUnexplored);
  // A point seen later in a void cell makes it explored, no longer void.
  PointCloud later;
  later.points.emplace_back(5.025f, 2.025f, 0.0f);
  g.insert(later);
  EXPECT_FALSE(g.is_void(cell(g, 5.025, 2.025).x(), cell(g, 5.025, 2.025).y()));
  // Bad marks are ignored, not grown to.
  const int w = g.width();
  const std::vector<Vec2> wild = {Vec2(std::nan(""), 0.0), Vec2(1e9, 0.0)};
  EXPECT_EQ(g.mark_void(wild), 0u);
  EXPECT_EQ(g.width(), w);
}

TEST(Planning, ShortestPathGoesAroundAWallInCollisionFreeSegments) {
  PointCloud c;
  floor_area(c, 0, 0, 6, 6);
  wall(c, 2.95, 0, 3.05, 4);  // a wall from the south edge to y = 4
  NavGrid g;
  g.insert(c);
  const PathField f(g, {1.0, 1.0});
  const PathResult p = plan_path(g, f, {5.0, 1.0});
  ASSERT_TRUE(p.reachable) << p.reason;
  // Around the wall's inflated end (y = 4.3): at least 2 * |(2, 3.3)|, 8-connected a bit more.
  const double lower = 2 * std::hypot(1.95, 3.3);
  EXPECT_GT(p.length_m, lower);
  EXPECT_LT(p.length_m, lower * 1.12);  // 8-connected paths are up to 8 % longer, plus the disc
  EXPECT_GE(p.waypoints.size(), 3u);
  EXPECT_LE(p.waypoints.size(), 10u);  // a few around the rounded end of the inflated wall
  for (std::size_t i = 1; i < p.waypoints.size(); ++i)
    EXPECT_TRUE(line_is_free(g, cell(g, p.waypoints[i - 1].x(), p.waypoints[i - 1].y()),
                             cell(g, p.waypoints[i].x(), p.waypoints[i].y())));
  // No cell of the grid path is forbidden.
  const auto goal = cell(g, 5.0, 1.0);
  for (const auto& q : f.cells_to(goal.x(), goal.y()))
    EXPECT_TRUE(g.is_drivable(q.x(), q.y()) || q == cell(g, 1.0, 1.0));
  // Straight segments are no longer than the grid path.
  EXPECT_LE(p.segments_length_m, p.length_m + 1e-9);
}

TEST(Planning, UnreachableTargetsAreReportedWithTheReason) {
  PointCloud c;
  floor_area(c, 0, 0, 8, 4);
  wall(c, 4.9, 0, 5.1, 4);  // closes the east part off
  wall(c, 0, -0.2, 8, 0);
  wall(c, 0, 4, 8, 4.2);
  NavGrid g;
  g.insert(c);
  const PathField f(g, {1.0, 2.0});
  PathResult p = plan_path(g, f, {7.0, 2.0});
  EXPECT_FALSE(p.reachable);
  EXPECT_NE(p.reason.find("no drivable path"), std::string::npos) << p.reason;
  p = plan_path(g, f, {5.0, 2.0});
  EXPECT_FALSE(p.reachable);
  EXPECT_NE(p.reason.find("not drivable"), std::string::npos) << p.reason;
  p = plan_path(g, f, {30.0, 2.0});
  EXPECT_FALSE(p.reachable);
  EXPECT_FALSE(p.reason.empty());
  // Candidates behind the wall are counted as unreachable, not rated.
  const NbvResult r = rate_views(g, f, RegionType::kRoom);
  EXPECT_GT(r.unreachable, 0u);
  for (const auto& v : r.ranked) EXPECT_LT(v.position.x(), 5.0);
}

TEST(Planning, FloorsWeighTravel) {
  const NavGrid g = half_known_room();
  const PathField f(g, {1.0, 2.0});
  NbvSettings s;
  s.floor_travel_weight_per_m = 0.5;
  const NbvResult room = rate_views(g, f, RegionType::kRoom, s);
  const NbvResult floor = rate_views(g, f, RegionType::kFloor, s);
  ASSERT_TRUE(room.has_view());
  ASSERT_TRUE(floor.has_view());
  for (const auto& v : floor.ranked)
    EXPECT_DOUBLE_EQ(v.quality, v.raw_quality / (1.0 + 0.5 * v.path_length_m));
  EXPECT_LE(floor.ranked.front().path_length_m, room.ranked.front().path_length_m + 1e-9);
}

NavGrid fast_room_scan_grid(const std::string& world, const std::vector<Pose2>& spots) {
  const World w = load_world(world);
  const RayCaster rc(w.mesh);
  const RosiScanner sc;
  NavGrid g;
  std::uint64_t seed = 1;
  for (const auto& p : spots)
    for (int k = 0; k < 4; ++k)
      g.insert(sc.scan(rc, sc.sensor_pose({p.x, p.y, p.yaw + k * std::numbers::pi / 2}), seed++)
                   .world_cloud());
  return g;
}

void expect_same_ranking(const NbvResult& a, const NbvResult& b) {
  ASSERT_EQ(a.ranked.size(), b.ranked.size());
  ASSERT_GT(a.ranked.size(), 5u);
  for (std::size_t i = 0; i < a.ranked.size(); ++i) {
    EXPECT_EQ(a.ranked[i].cell, b.ranked[i].cell) << i;
    EXPECT_EQ(a.ranked[i].heading_index, b.ranked[i].heading_index) << i;
    EXPECT_EQ(a.ranked[i].quality, b.ranked[i].quality) << i;  // fixed-point sums: exactly equal
    EXPECT_EQ(a.ranked[i].wall_hits, b.ranked[i].wall_hits) << i;
  }
  EXPECT_EQ(a.lattice_quality, b.lattice_quality);
  EXPECT_EQ(a.unreachable, b.unreachable);
}

TEST(Planning, FastPathRanksExactlyAsTheReference) {
  const NavGrid lab = fast_room_scan_grid("builtin:lab", {{1.5, 4.0, 0.0}});
  for (const RegionType t : {RegionType::kRoom, RegionType::kFloor}) {
    const PathField f(lab, {1.5, 4.0});
    expect_same_ranking(rate_views(lab, f, t), rate_views_reference(lab, f, t));
  }
  const NavGrid clinic = fast_room_scan_grid("builtin:clinic", {{2.0, 1.2, 0.0}, {5.0, 5.4, 0.0}});
  const PathField f(clinic, {2.0, 1.2});
  NbvSettings s;
  s.headings = 12;
  s.beam_step_deg = 2.5;
  s.fov_deg = 150;
  expect_same_ranking(rate_views(clinic, f, RegionType::kFloor, s),
                      rate_views_reference(clinic, f, RegionType::kFloor, s));
}

TEST(Planning, SameResultOnAnyNumberOfThreads) {
  const NavGrid lab = fast_room_scan_grid("builtin:lab", {{1.5, 4.0, 0.0}});
  const PathField f(lab, {1.5, 4.0});
  NbvSettings one, two;
  one.threads = 1;
  two.threads = 2;
  expect_same_ranking(rate_views(lab, f, RegionType::kRoom, one),
                      rate_views(lab, f, RegionType::kRoom, two));
}

}  // namespace
}  // namespace gridnbv
