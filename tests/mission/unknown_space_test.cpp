// A mission in a SLAM map with unknown space around the building and a streak through a wall gap
// (issue 26): with the default floorplan.unknown (solid) the robot stays in the building.
#include <gtest/gtest.h>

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

}  // namespace
}  // namespace gridnbv
