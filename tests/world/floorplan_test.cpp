#include "gridnbv/world/floorplan.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <numbers>
#include <sstream>

#include "gridnbv/core/error.hpp"
#include "gridnbv/io/png.hpp"
#include "gridnbv/segmentation/segment.hpp"
#include "gridnbv/world/load.hpp"
#include "gridnbv/world/ray_caster.hpp"
#include "test_util.hpp"
#include "world_checks.hpp"

namespace gridnbv {
namespace {

// A 100 x 60 px plan at 5 cm/px: an outer wall 2 px thick, an inner wall at column 50 with a door
// gap of 18 px (0.9 m) at rows 25..42, and a 1-px diagonal wall in the right room.
ImageRgb make_plan() {
  ImageRgb img(100, 60);
  auto wall = [&](int c0, int r0, int c1, int r1) {
    for (int r = r0; r <= r1; ++r)
      for (int c = c0; c <= c1; ++c) img.set(c, r, {0, 0, 0});
  };
  wall(0, 0, 99, 1);
  wall(0, 58, 99, 59);
  wall(0, 0, 1, 59);
  wall(98, 0, 99, 59);
  wall(49, 0, 50, 24);
  wall(49, 43, 50, 59);
  for (int k = 0; k < 30; ++k) img.set(60 + k, 10 + k, {0, 0, 0});  // diagonal, corner-touching
  return img;
}

TEST(FloorPlan, WallsLieWithinOneCellOfTheBitmap) {
  test::TempDir tmp;
  write_png(tmp.file("plan.png"), make_plan());
  FloorPlanSettings s;
  s.meters_per_pixel = 0.05;
  const World w = load_world(tmp.file("plan.png"), {s, {}, {}});
  const RayCaster rc(w.mesh);
  // Image row r spans y in [(59 - r) * 0.05, (60 - r) * 0.05]; column c spans x in [c, c+1] * 0.05.
  // From (1.0, 1.5) at 1 m height: the left wall's inner face is x = 0.10, the inner wall's x
  // = 2.45.
  const Vec3f o(1.0f, 0.5f, 1.0f);
  EXPECT_NEAR(o.x() - rc.cast_one(o, Vec3f(-1, 0, 0), 20), 0.10, 0.05);
  EXPECT_NEAR(o.x() + rc.cast_one(o, Vec3f(1, 0, 0), 20), 2.45, 0.05);
  EXPECT_NEAR(o.y() + rc.cast_one(o, Vec3f(0, 1, 0), 20), 2.90, 0.05);
  EXPECT_NEAR(o.y() - rc.cast_one(o, Vec3f(0, -1, 0), 20), 0.10, 0.05);
  // Walls are as high as set; the ceiling closes the top.
  EXPECT_NEAR(1.0 + rc.cast_one(o, Vec3f(0, 0, 1), 20), s.ceiling_height_m, 1e-4);
  EXPECT_NEAR(1.0 - rc.cast_one(o, Vec3f(0, 0, -1), 20), 0.0, 1e-4);
}

TEST(FloorPlan, DoorWideGapsGetALintelAndBecomeDoors) {
  test::TempDir tmp;
  write_png(tmp.file("plan.png"), make_plan());
  FloorPlanSettings s;
  s.meters_per_pixel = 0.05;
  const World w = load_world(tmp.file("plan.png"), {s, {}, {}});
  ASSERT_EQ(w.doors.size(), 1u);
  const Door& d = w.doors[0];
  // Rows 25..42 -> y in [0.85, 1.75]; columns 49..50 -> x in [2.45, 2.55].
  EXPECT_NEAR(d.center.x(), 2.50, 0.05);
  EXPECT_NEAR(d.center.y(), 1.30, 0.05);
  EXPECT_NEAR(d.width_m, 0.90, 0.051);
  EXPECT_NEAR(std::abs(d.normal.x()), 1.0, 1e-9);
  EXPECT_TRUE(d.has_lintel);
  const RayCaster rc(w.mesh);
  // Below the lintel the ray crosses into the right room; above it, it hits the lintel.
  EXPECT_GT(rc.cast_one(Vec3f(1.0f, 1.3f, 1.0f), Vec3f(1, 0, 0), 20), 3.0f);
  EXPECT_NEAR(rc.cast_one(Vec3f(1.0f, 1.3f, 2.3f), Vec3f(1, 0, 0), 20), 1.45, 0.05);
}

TEST(FloorPlan, OnePixelDiagonalWallsDoNotLeak) {
  test::TempDir tmp;
  write_png(tmp.file("plan.png"), make_plan());
  FloorPlanSettings s;
  s.meters_per_pixel = 0.05;
  const World w = load_world(tmp.file("plan.png"), {s, {}, {}});
  const RayCaster rc(w.mesh);
  // The diagonal runs from pixel (60, 10) to (89, 39): in metres from (3.0, 2.45) down to
  // (4.45, 1.0). From below-left of it, rays aimed across it at many angles must all stop on it.
  const Vec3f o(3.2f, 1.2f, 1.0f);
  int leaks = 0;
  for (int i = 0; i <= 2000; ++i) {
    const double a = deg2rad(10.0 + 70.0 * i / 2000.0);  // up-right, across the diagonal
    const Vec3f d(std::cos(a), std::sin(a), 0);
    const float t = rc.cast_one(o, d, 20);
    const Vec3f hit = o + d * t;
    // Beyond the line x - 3.0 = -(y - 2.45) (+ one pixel): a leak.
    if ((hit.x() - 3.0f) + (hit.y() - 2.45f) > 0.15f) ++leaks;
  }
  EXPECT_EQ(leaks, 0);
}

TEST(FloorPlan, InsideStartAndAreaByRule) {
  test::TempDir tmp;
  write_png(tmp.file("plan.png"), make_plan());
  FloorPlanSettings s;
  s.meters_per_pixel = 0.05;
  const World w = load_world(tmp.file("plan.png"), {s, {}, {}});
  // Inside: all free cells (the plan is closed). 96 x 56 interior minus the inner wall and
  // diagonal.
  EXPECT_GT(w.floor_area_m2, 12.0);
  EXPECT_LT(w.floor_area_m2, 96 * 56 * 0.0025);
  ASSERT_TRUE(w.start);
  EXPECT_GT(w.start->x, 0.1);
  EXPECT_LT(w.start->x, 4.9);
  // Deterministic.
  const World w2 = load_world(tmp.file("plan.png"), {s, {}, {}});
  EXPECT_EQ(w.start->x, w2.start->x);
  EXPECT_EQ(w.start->y, w2.start->y);
}

// Issue 26: a building on free background whose corridor runs out through a 1.5 m entrance, and
// whose wing's outer wall has a 1.2 m gap: the outside floods in through both at
// seal_gaps_below_m, yet both are inside (they join the building). A closed box drawn beside the
// building with 1.2 m gaps stays outside, and entrances_below_m 0 gives the old inside.
TEST(FloorPlan, WideEntrancesKeepTheBuildingsInside) {
  // 0.05 m/px, 300 x 200 px on white: the building x 40..200, y 40..160 (8 m x 6 m); a corridor
  // 1.5 m wide (30 px) from its bottom wall to the plan's edge; a wing x 200..260 with a gap.
  ImageRgb img(300, 200);
  auto wall = [&](int c0, int r0, int c1, int r1) {
    for (int r = r0; r <= r1; ++r)
      for (int c = c0; c <= c1; ++c) img.set(c, r, {0, 0, 0});
  };
  wall(40, 40, 200, 41), wall(40, 159, 200, 160), wall(40, 40, 41, 160), wall(199, 40, 200, 160);
  wall(100, 160, 101, 199), wall(132, 160, 133, 199);  // the corridor's walls
  for (int c = 102; c < 132; ++c)
    img.set(c, 159, {255, 255, 255}), img.set(c, 160, {255, 255, 255});
  wall(200, 60, 260, 61), wall(200, 139, 260, 140), wall(259, 60, 260, 100);
  wall(259, 125, 260, 140);  // the wing's outer wall, a 1.2 m gap at rows 101..124
  for (int r = 80; r < 100; ++r) img.set(199, r, {255, 255, 255}), img.set(200, r, {255, 255, 255});
  // The box, its right side open at rows 8..29 (1.1 m).
  wall(5, 5, 30, 6), wall(5, 30, 30, 31), wall(5, 5, 6, 31), wall(29, 5, 30, 7);
  test::TempDir tmp;
  write_png(tmp.file("b.png"), img);
  FloorPlanSettings s;
  s.meters_per_pixel = 0.05;
  const double building = 156 * 116 * 0.0025, corridor = 30 * 39 * 0.0025, wing = 57 * 77 * 0.0025;
  const World w = load_world(tmp.file("b.png"), {s, {}, {}});
  EXPECT_NEAR(w.floor_area_m2, building + corridor + wing, 0.05 * (building + corridor + wing));
  // Row r lies at y = (199 - r) * 0.05.
  EXPECT_TRUE(w.inside.contains({5.8, 1.6}));   // in the corridor, 1.6 m from the plan's edge
  EXPECT_TRUE(w.inside.contains({11.5, 5.0}));  // in the wing
  const RayCaster rc(w.mesh);
  // The corridor ends before the plan's edge: no robot drives out.
  EXPECT_LT(rc.cast_one(Vec3f(5.8f, 2.5f, 0.5f), Vec3f(0, -1, 0), 10.0f), 2.5f);
  EXPECT_NE(w.notes[0].find("free space around the building made solid"), std::string::npos)
      << w.notes[0];
  EXPECT_TRUE(w.warnings.empty());
  // A 5 m opening in the building's north wall lets the background in: the inside left is a
  // small part of the free space, and the space around it stays free, with a warning.
  ImageRgb open = img;
  for (int c = 60; c < 160; ++c) open.set(c, 40, {255, 255, 255}), open.set(c, 41, {255, 255, 255});
  write_png(tmp.file("open.png"), open);
  const World wide = load_world(tmp.file("open.png"), {s, {}, {}});
  ASSERT_EQ(wide.warnings.size(), 1u);
  EXPECT_NE(wide.warnings[0].find("under a quarter of the plan's free space"), std::string::npos)
      << wide.warnings[0];
  // Out of the wing's gap: the solid background 1.5 m on, or open floor to the plan's edge.
  const Vec3f in_wing(11.5f, 4.35f, 0.5f);
  EXPECT_LT(rc.cast_one(in_wing, Vec3f(1, 0, 0), 10.0f), 2.5f);
  EXPECT_GT(RayCaster(wide.mesh).cast_one(in_wing, Vec3f(1, 0, 0), 10.0f), 3.4f);
  s.entrances_below_m = 0;
  const World old = load_world(tmp.file("b.png"), {s, {}, {}});
  EXPECT_LT(old.floor_area_m2, building);  // the outside flooded in
}

TEST(FloorPlan, RosMapUsesOriginResolutionAndNegate) {
  test::TempDir tmp;
  // A 40 x 20 P5 PGM: a closed box, free inside (254), walls 0.
  std::string pgm = "P5\n40 20\n255\n";
  for (int r = 0; r < 20; ++r)
    for (int c = 0; c < 40; ++c)
      pgm.push_back(static_cast<char>(r == 0 || r == 19 || c == 0 || c == 39 ? 0 : 254));
  test::write_text(tmp.file("m.pgm"), pgm);
  test::write_text(tmp.file("m.yaml"),
                   "image: m.pgm\nresolution: 0.1\norigin: [-2.0, -1.0, 0.0]\nnegate: 0\n"
                   "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
  const World w = load_world(tmp.file("m.yaml"));
  const Bounds3 b = w.bounds();
  EXPECT_NEAR(b.min.x(), -2.0, 1e-5);
  EXPECT_NEAR(b.min.y(), -1.0, 1e-5);
  EXPECT_NEAR(b.max.x(), 2.0, 1e-5);
  EXPECT_NEAR(b.max.y(), 1.0, 1e-5);
  EXPECT_NEAR(w.floor_area_m2, 38 * 18 * 0.01, 1e-6);
  const RayCaster rc(w.mesh);
  EXPECT_NEAR(rc.cast_one(Vec3f(0, 0, 1), Vec3f(1, 0, 0), 20), 1.9, 1e-4);
  // negate: the same image means the opposite.
  test::write_text(tmp.file("n.yaml"),
                   "image: m.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: 1\n");
  const World n = load_world(tmp.file("n.yaml"));
  EXPECT_TRUE(std::isnan(n.floor_area_m2) || n.floor_area_m2 < 1.0);
}

TEST(FloorPlan, UnknownCellsSolidVoidOrFree) {
  test::TempDir tmp;
  test::write_slam_like_map(tmp);
  auto load = [&](UnknownCells u) {
    WorldLoadSettings s;
    s.floorplan.unknown = u;
    return load_world(tmp.file("m.yaml"), s);
  };
  const World solid = load(UnknownCells::kSolid), hollow = load(UnknownCells::kVoid),
              free = load(UnknownCells::kFree);
  EXPECT_EQ(FloorPlanSettings{}.unknown, UnknownCells::kSolid);
  // The inside: the building, its gap and its streak (32 + 0.08 + 0.45 m2), not the cut-off
  // blob (3.4 m2).
  for (const World* w : {&solid, &hollow}) {
    EXPECT_NEAR(w->floor_area_m2, 32.0 + 0.8 * 0.1 + 1.5 * 0.3, 0.05);
    ASSERT_TRUE(w->start);
    EXPECT_GT(w->start->x, 2.0);
    EXPECT_LT(w->start->x, 10.0);
    EXPECT_GT(w->start->y, 2.0);
    EXPECT_LT(w->start->y, 6.0);
  }
  EXPECT_GT(free.floor_area_m2, solid.floor_area_m2 + 3.0);  // free: the blob is floor too
  // Straight down over the unknown (x 5, y 1: south of the building) and over the blob.
  const Vec3f down(0, 0, -1);
  for (const Vec2& xy : {Vec2(5.0, 1.0), Vec2(12.8, 4.0)}) {
    const Vec3f o(static_cast<float>(xy.x()), static_cast<float>(xy.y()), 2.0f);
    EXPECT_NEAR(RayCaster(free.mesh).cast_one(o, down, 10), 2.0, 1e-4);  // the floor
    EXPECT_FALSE(RayCaster(hollow.mesh).cast_one(o, down, 10) < 10);     // nothing
    // Solid: the top of the block is at wall height, above the ray's origin; from inside it,
    // a ray up meets its top from below.
    EXPECT_LT(RayCaster(solid.mesh).cast_one(o, Vec3f(0, 0, 1), 10), 1.0);
  }
  // From the inside out along the streak: the solid unknown stops the ray at its end.
  const Vec3f o(9.5f, 4.05f, 1.0f), east(1, 0, 0);
  EXPECT_NEAR(RayCaster(solid.mesh).cast_one(o, east, 50), 11.6 - 9.5, 0.05);
}

TEST(FloorPlan, BadInputsGiveClearErrors) {
  test::TempDir tmp;
  write_png(tmp.file("plan.png"), make_plan());
  EXPECT_THROW(load_world(tmp.file("plan.png")), Error);  // no scale given
  try {
    load_world(tmp.file("plan.png"));
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("meters_per_pixel"), std::string::npos);
  }
  test::write_text(tmp.file("junk.png"), "not an image");
  FloorPlanSettings s;
  s.meters_per_pixel = 0.05;
  EXPECT_THROW(load_world(tmp.file("junk.png"), {s, {}, {}}), Error);
  test::write_text(tmp.file("m.yaml"), "image: missing.pgm\nresolution: 0.1\norigin: [0, 0, 0]\n");
  EXPECT_THROW(load_world(tmp.file("m.yaml")), Error);
  test::write_text(tmp.file("r.yaml"), "image: m.pgm\nresolution: -1\n");
  EXPECT_THROW(load_world(tmp.file("r.yaml")), Error);
  EXPECT_THROW(load_world(tmp.file("nothing.png"), {s, {}, {}}), Error);
}

// The plan's own start stands on its floor in the open (tests/world_checks.hpp).
void expect_open_start(const World& w, double clear_m) {
  ASSERT_TRUE(w.start);
  test::expect_open_start(w, RayCaster(w.mesh), *w.start, clear_m, 1e-3);
}

TEST(FloorPlanRealData, HospitalSection) {
  GRIDNBV_REQUIRE_DATA(path, "floorplans/stage-hospital/hospital_section.png");
  FloorPlanSettings s;
  s.meters_per_pixel = 0.0455;  // the scale bar's, see SOURCES.md
  const World w = load_world(path, {s, {}, {}});
  const Vec3 size = w.bounds().size();
  EXPECT_NEAR(size.x(), 1086 * 0.0455, 0.1);
  EXPECT_NEAR(size.y(), 443 * 0.0455, 0.1);
  EXPECT_GT(w.doors.size(), 5u);
  EXPECT_GT(w.floor_area_m2, 200.0);
  expect_open_start(w, 1.0);
}

TEST(FloorPlanRealData, MitBuilding31RosMap) {
  GRIDNBV_REQUIRE_DATA(path, "floorplans/mit-racecar/building_31.yaml");
  const World w = load_world(path);
  const Bounds3 b = w.bounds();
  EXPECT_NEAR(b.min.x(), -26.0, 1e-4);
  EXPECT_NEAR(b.min.y(), -11.0, 1e-4);
  EXPECT_NEAR(b.size().x(), 693 * 0.05, 1e-3);
  EXPECT_GT(w.doors.size(), 5u);
}

// A SLAM map: unknown all around, the corridors run off the map's border, laser streaks fan out
// into the unknown. The inside is the corridor loop (about 780 m2, not the 38 m2 of pockets the
// border test left), and the start is on it, not in a streak's fan.
TEST(FloorPlanRealData, StataBasementRotatedOrigin) {
  GRIDNBV_REQUIRE_DATA(path, "floorplans/mit-racecar/stata_basement.yaml");
  const World w = load_world(path);
  EXPECT_GT(w.mesh.num_triangles(), 1000u);
  EXPECT_GT(w.floor_area_m2, 700.0);
  EXPECT_LT(w.floor_area_m2, 900.0);
  expect_open_start(w, 0.8);
}
TEST(FloorPlanRealData, AwsHouseSlamMap) {
  GRIDNBV_REQUIRE_DATA(path, "models3d/aws-small-house/maps/turtlebot3_waffle_pi/map.yaml");
  const World w = load_world(path);
  EXPECT_GT(w.mesh.num_triangles(), 100u);
  EXPECT_GT(w.floor_area_m2, 100.0);
  expect_open_start(w, 0.8);
}

TEST(FloorPlanRealData, StageLabsAndBuilding31StartInTheOpen) {
  GRIDNBV_REQUIRE_DATA(autolab, "floorplans/stage-labs/autolab.png");
  GRIDNBV_REQUIRE_DATA(uoa, "floorplans/stage-labs/uoa_robotics_lab.png");
  GRIDNBV_REQUIRE_DATA(b31, "floorplans/mit-racecar/building_31.yaml");
  FloorPlanSettings s;
  s.meters_per_pixel = 0.027;  // autolab.world: 20 m over 689 to 809 px
  expect_open_start(load_world(autolab, {s, {}, {}}), 0.8);
  s.meters_per_pixel = 0.0118;  // uoa_robotics_lab.world: 6.27 m x 15.7 m
  expect_open_start(load_world(uoa, {s, {}, {}}), 0.8);
  expect_open_start(load_world(b31), 0.8);
}

// Doors marked by hand from the images (tests/fixtures/doors/*.txt, "x y" a line, # comments).
std::vector<Vec2> read_door_fixture(const std::string& name) {
  std::ifstream in(std::string(GRIDNBV_SOURCE_DIR) + "/tests/fixtures/doors/" + name);
  std::vector<Vec2> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    double x = 0, y = 0;
    if (ls >> x >> y) out.emplace_back(x, y);
  }
  return out;
}

// Issue 26: one door per opening, and furniture gaps, corridor narrowings and ragged walls are no
// doors: at least 90 % of the doors found are doors marked by hand.
void expect_door_precision(const World& w, const std::string& fixture) {
  const auto truth = read_door_fixture(fixture);
  ASSERT_GT(truth.size(), 10u) << fixture;
  std::vector<Vec2> found;
  for (const Door& d : w.doors) found.push_back(d.center);
  const DoorScore s = score_doors(found, truth, 0.5);
  std::cout << fixture << ": " << s.found << " doors found, " << s.matched << " of " << s.truth
            << " marked; precision " << s.precision << ", recall " << s.recall << "\n";
  EXPECT_GE(s.precision, 0.9) << fixture;
}

TEST(FloorPlanRealData, DoorsOfTheHospitalAreDoors) {
  GRIDNBV_REQUIRE_DATA(path, "floorplans/stage-hospital/hospital.png");
  FloorPlanSettings s;
  s.meters_per_pixel = 0.0455;
  expect_door_precision(load_world(path, {s, {}, {}}), "hospital.txt");
}

TEST(FloorPlanRealData, DoorsOfBuilding31AreDoors) {
  GRIDNBV_REQUIRE_DATA(path, "floorplans/mit-racecar/building_31.yaml");
  expect_door_precision(load_world(path), "building_31.txt");
}

}  // namespace
}  // namespace gridnbv
