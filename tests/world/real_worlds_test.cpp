// Issue 26: every plan and model in ../shared/data starts the robot inside the building, in the
// open, and its inside floor lies within 5 % of the area counted independently (the room
// segmentation benchmark's ground-truth rooms; the walls' enclosure once every opening up to
// 6 m is closed; SOURCES.md).
#include <gtest/gtest.h>

#include <cctype>
#include <string>

#include "gridnbv/sim/start_poses.hpp"
#include "gridnbv/world/load.hpp"
#include "gridnbv/world/ray_caster.hpp"
#include "test_util.hpp"
#include "world_checks.hpp"

namespace gridnbv {
namespace {

struct RealWorld {
  const char* path;             // under the data folder
  double meters_per_pixel = 0;  // plain bitmaps
  double inside_m2 = 0;         // counted independently; 0: not known
};

// inside_m2: ipa maps: the white pixels of *_gt_segmentation.png (each room's floor, doorways
// drawn as walls); building 31: its walls' enclosure once openings up to 6 m are closed
// (plan_inside(plan, 1, 6)); Stata basement: SOURCES.md's free area.
const RealWorld kWorlds[] = {
    {"floorplans/mit-racecar/building_31.yaml", 0, 683.2},
    {"floorplans/mit-racecar/stata_basement.yaml", 0, 785.0},
    {"floorplans/stage-hospital/hospital_section.png", 0.0455},
    {"floorplans/stage-hospital/hospital.png", 0.0455},
    {"floorplans/stage-labs/autolab.png", 0.027},
    {"floorplans/stage-labs/uoa_robotics_lab.png", 0.0118},
    {"floorplans/ipa-room-segmentation/NLB.png", 0.05, 1230.9},
    {"floorplans/ipa-room-segmentation/office_a.png", 0.05, 1522.1},
    {"floorplans/ipa-room-segmentation/lab_ipa.png", 0.05, 302.9},
    {"floorplans/ipa-room-segmentation/Freiburg52_scan.png", 0.05, 354.0},
    {"models3d/aws-small-house/maps/turtlebot3_waffle_pi/map.yaml"},
    {"models3d/turtlebot3-house/worlds/turtlebot3_house.world"},
    {"models3d/aws-small-house/worlds/small_house.world"},
};

class RealWorlds : public ::testing::TestWithParam<RealWorld> {};

TEST_P(RealWorlds, StartInsideInTheOpenAndTheInsidesArea) {
  const RealWorld& c = GetParam();
  GRIDNBV_REQUIRE_DATA(path, c.path);
  WorldLoadSettings s;
  s.floorplan.meters_per_pixel = c.meters_per_pixel;
  const World w = load_world(path, s);
  const RayCaster rc(w.mesh);
  const auto start = interior_start(w, rc);
  ASSERT_TRUE(start) << c.path;
  EXPECT_TRUE(w.inside.contains({start->x, start->y})) << c.path;
  test::expect_open_start(w, rc, *start, 0.8, 1e-3);
  if (c.inside_m2 > 0) EXPECT_NEAR(w.floor_area_m2, c.inside_m2, 0.05 * c.inside_m2) << c.path;
}

INSTANTIATE_TEST_SUITE_P(Data, RealWorlds, ::testing::ValuesIn(kWorlds), [](const auto& info) {
  std::string n = info.param.path;
  n = n.substr(n.find_last_of('/') + 1);
  for (char& ch : n)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return n;
});

}  // namespace
}  // namespace gridnbv
