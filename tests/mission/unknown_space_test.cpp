// A mission in a SLAM map with unknown space around the building and a streak through a wall gap
// (issue 26): with the default floorplan.unknown (solid) the robot stays in the building.
#include <gtest/gtest.h>

#include <filesystem>

#include "gridnbv/core/error.hpp"
#include "gridnbv/mission/simulated_mission.hpp"
#include "test_util.hpp"

namespace gridnbv {
namespace {

TEST(UnknownSpace, TheRobotStaysInTheMappedBuilding) {
  test::TempDir tmp;
  test::write_slam_like_map(tmp);
  MissionOptions o;
  o.world = tmp.file("m.yaml");
  o.out_dir = tmp.file("out");
  o.images = false;
  Config c;
  c.explorer.pose_source = PoseSource::kGroundTruth;
  const MissionReport r = run_simulated_mission(o, c);
  EXPECT_TRUE(r.exploration.finished) << r.exploration.finish_reason;
  EXPECT_EQ(r.exploration.collisions, 0);
  EXPECT_GE(r.floor_coverage, 0.9);
  // The building's inner walls are at x = 2 .. 10 m, y = 2 .. 6 m.
  for (const Pose2& q : r.exploration.trajectory) {
    EXPECT_GT(q.x, 2.0);
    EXPECT_LT(q.x, 10.0);
    EXPECT_GT(q.y, 2.0);
    EXPECT_LT(q.y, 6.0);
  }
  // The reference floor is the building's: 32 m2 and the cells of its gap, its streak and its
  // walls' edges, not the blob's 3.4 m2 or the outside.
  EXPECT_LT(r.reachable_floor_m2, 34.0);
  EXPECT_GT(r.reachable_floor_m2, 20.0);
}

// A start given south of the building, in the unknown: refused with the reason for each choice.
TEST(UnknownSpace, AStartOutsideTheBuildingIsRefused) {
  test::TempDir tmp;
  test::write_slam_like_map(tmp);
  const std::pair<UnknownCells, const char*> cases[] = {
      {UnknownCells::kSolid, "inside an obstacle"},
      {UnknownCells::kVoid, "no floor under it"},
      {UnknownCells::kFree, "outside the building"}};
  for (const auto& [unknown, reason] : cases) {
    MissionOptions o;
    o.world = tmp.file("m.yaml");
    o.out_dir = tmp.file(std::string("out_") + to_string(unknown));
    o.images = false;
    o.start = Pose2{5.0, 1.0, 0.0};
    Config c;
    c.floorplan.unknown = unknown;
    try {
      run_simulated_mission(o, c);
      ADD_FAILURE() << to_string(unknown) << ": the start was accepted";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(reason), std::string::npos) << e.what();
    }
    EXPECT_FALSE(std::filesystem::exists(o.out_dir)) << "nothing is written for a refused start";
  }
}

}  // namespace
}  // namespace gridnbv
