// The baseline planners of issue 8 on hand-built grids: frontiers and volumetric gains.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "grid_fixtures.hpp"
#include "gridnbv/core/error.hpp"
#include "gridnbv/planning/frontier.hpp"
#include "gridnbv/planning/volumetric.hpp"

namespace gridnbv {
namespace {

using test::floor_area;
using test::wall;
using test::west_known;

// A corridor 2 m wide, known from x = 0 to 4 (walls on three sides), unknown beyond x = 4.
NavGrid open_ended_corridor() { return west_known(2.0); }

TEST(Frontier, OneFrontierAtTheOpenEndWithExploreLiteCost) {
  const NavGrid g = open_ended_corridor();
  const PathField field(g, {1.0, 1.0});
  const FrontierResult r = find_frontiers(g, field);
  ASSERT_EQ(r.candidates, 1u);
  const Frontier* f = r.best();
  ASSERT_NE(f, nullptr);
  // The last column of floor (x in [3.95, 4)) over the corridor's width: 40 cells of 5 cm.
  EXPECT_EQ(f->cells.size(), 40u);
  for (const auto& c : f->cells) EXPECT_NEAR(g.cell_center(c.x(), c.y()).x(), 3.975, 1e-9);
  EXPECT_NEAR(f->size_m, 2.0, 1e-9);
  EXPECT_NEAR(f->centroid.x(), 3.975, 1e-9);
  EXPECT_NEAR(f->centroid.y(), 1.0, 1e-9);
  // The goal stands back from the unknown on drivable floor, facing it (east).
  EXPECT_TRUE(g.is_drivable(g.cell_of(f->goal)->x(), g.cell_of(f->goal)->y()));
  EXPECT_LT(f->goal.x(), 3.975);
  EXPECT_LE((f->goal - f->centroid).norm(), 1.5 + 1e-9);
  EXPECT_NEAR(f->heading, 0.0, 0.2);
  const auto gc = g.cell_of(f->goal);
  EXPECT_NEAR(f->path_m, field.distance(gc->x(), gc->y()), 1e-9);
  EXPECT_NEAR(f->cost, 3.0 * f->path_m - 1.0 * f->size_m, 1e-9);  // explore_lite's defaults
}

TEST(Frontier, BlacklistedGoalsAndVoidCellsAreNoFrontier) {
  NavGrid g = open_ended_corridor();
  const PathField field(g, {1.0, 1.0});
  const Vec2 goal = find_frontiers(g, field).best()->goal;
  const std::vector<Vec2> blacklist = {goal + Vec2(0.1, 0.0)};
  const FrontierResult r = find_frontiers(g, field, {}, blacklist);
  EXPECT_EQ(r.best(), nullptr);
  EXPECT_EQ(r.blacklisted, 1u);
  // Rays that crossed the floor beyond the end and met nothing: nothing left to see there.
  std::vector<Vec2> crossings;
  for (double x = 4.025; x < 6.0; x += 0.05)
    for (double y = -0.3; y < 2.3; y += 0.05) crossings.emplace_back(x, y);
  g.mark_void(crossings);
  EXPECT_EQ(find_frontiers(g, PathField(g, {1.0, 1.0})).candidates, 0u);
}

TEST(Frontier, TheCheaperOfTwoFrontiersWins) {
  // The corridor open at both ends; the robot near the west end: the west frontier is cheaper.
  PointCloud c;
  floor_area(c, 0, 0, 8, 2);
  wall(c, -1, -0.2, 9, 0);
  wall(c, -1, 2, 9, 2.2);
  NavGrid g;
  g.insert(c);
  const FrontierResult r = find_frontiers(g, PathField(g, {1.5, 1.0}));
  ASSERT_EQ(r.reachable, 2u);
  EXPECT_LT(r.frontiers[0].centroid.x(), 1.0);
  EXPECT_GT(r.frontiers[1].centroid.x(), 7.0);
  EXPECT_LT(r.frontiers[0].cost, r.frontiers[1].cost);
  FrontierSettings s;
  s.potential_scale = -1;
  EXPECT_THROW(find_frontiers(g, PathField(g, {1.5, 1.0}), s), Error);
}

TEST(Volumetric, GainCountsUnknownVoxelsAndStopsAtSurfaces) {
  VolumetricMapSettings s;
  s.resolution_m = 0.1;
  s.max_range_m = 2.0;
  s.min_z_m = -0.3;
  s.max_z_m = 2.8;
  VolumetricMap map(s, 0.0, 0.8);
  // An empty map: every voxel of the sphere of 2 m within the height band is unknown (the
  // band cuts the sphere at -1.1 m and +2.0 m around the sensor at 0.8 m).
  const double empty = map.gain(Vec3(0, 0, 0.8));
  const double sphere = 4.0 / 3.0 * std::numbers::pi * 8.0 / 1e-3;  // 33,510 voxels
  EXPECT_GT(empty, 0.6 * sphere);
  EXPECT_LT(empty, 1.05 * sphere);
  // A closed 2 m box around the sensor (its floor at -0.2 m, inside the band), scanned from its
  // centre: nothing unknown left in view.
  PointCloud box;
  for (double a = -1.0; a <= 1.0; a += 0.02)
    for (double b = -1.0; b <= 1.0; b += 0.02)
      for (const Vec3& p : {Vec3(a, b, -1.0), Vec3(a, b, 1.0), Vec3(a, -1.0, b), Vec3(a, 1.0, b),
                            Vec3(-1.0, a, b), Vec3(1.0, a, b)})
        box.points.emplace_back(p.cast<float>());
  Iso3 T = Iso3::Identity();
  T.translation() = Vec3(0, 0, 0.8);
  map.insert(box, T);
  EXPECT_LT(map.gain(Vec3(0, 0, 0.8)), 0.02 * empty);
  // Outside the box, looking away from it, the world is still unknown.
  double heading = 0;
  EXPECT_GT(map.gain(Vec3(4, 0, 0.8), &heading), 0.3 * empty);
  EXPECT_GT(map.leaf_count(), 0u);
}

TEST(Volumetric, HeadingFacesTheUnknownSide) {
  VolumetricMapSettings s;
  s.max_range_m = 3.0;
  VolumetricMap map(s, 0.0, 0.8);
  // Known free space and a wall to the west (x < 0); the east is unknown.
  PointCloud west;
  for (double y = -3; y <= 3; y += 0.05)
    for (double z = -0.7; z <= 1.9; z += 0.05)
      west.points.emplace_back(-2.0f, static_cast<float>(y), static_cast<float>(z));
  Iso3 T = Iso3::Identity();
  T.translation() = Vec3(0, 0, 0.8);
  map.insert(west, T);
  double heading = 99;
  map.gain(Vec3(0, 0, 0.8), &heading);
  EXPECT_LT(std::abs(heading), std::numbers::pi / 4);  // east
}

TEST(Volumetric, DecisionPicksTheBestReachableViewOrSaysWhyNot) {
  const NavGrid g = open_ended_corridor();
  VolumetricSettings s;
  s.candidates = 20;
  s.max_candidates = 40;
  VolumetricMap map(s.map, 0.0, 0.8);
  Rng rng(7);
  const VolumetricDecision d = decide_volumetric_view(map, g, {1.0, 1.0, 0.0}, rng, s);
  ASSERT_NE(d.best(), nullptr) << d.path.reason;
  EXPECT_EQ(d.sampled, 20u);  // the first batch already has a worthwhile view
  for (std::size_t i = 1; i < d.rated.size(); ++i)
    EXPECT_GE(d.rated[i - 1].score, d.rated[i].score);
  const auto& b = *d.best();
  EXPECT_NEAR(b.score, b.gain_voxels * std::exp(-s.lambda_per_m * b.path_m), 1e-6 * b.score);
  EXPECT_NEAR((d.path.waypoints.back() - b.position).norm(), 0.0, 1e-9);
  // Nothing unknown worth a view (an absurd minimum gain): no view, with the reason.
  s.min_gain_voxels = 1e9;
  VolumetricMap none(s.map, 0.0, 0.8);
  const VolumetricDecision n = decide_volumetric_view(none, g, {1.0, 1.0, 0.0}, rng, s);
  EXPECT_EQ(n.best(), nullptr);
  EXPECT_EQ(n.sampled, 40u);
  EXPECT_NE(n.path.reason.find("unknown voxels"), std::string::npos);
  s.map.resolution_m = 0.0;
  EXPECT_THROW(VolumetricMap(s.map, 0.0, 0.8), Error);
}

}  // namespace
}  // namespace gridnbv
