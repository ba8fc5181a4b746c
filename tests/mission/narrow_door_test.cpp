// Issue 20, item 4: a doorway the footprint fits through is passable. Two rooms of a ROS map
// joined by a 0.65 m gap, which the 0.35 m inflation (grid.robot_radius_m) closes.
#include <gtest/gtest.h>

#include "gridnbv/mission/simulated_mission.hpp"
#include "test_util.hpp"

namespace gridnbv {
namespace {

// Rooms of 4 x 4 m at x = 0.5 .. 4.5 and 4.7 .. 8.7, y = 0.5 .. 4.5 (5 cm pixels); the wall
// between them has a gap `door_m` wide around y = 2.5.
void write_two_rooms(const test::TempDir& tmp, double door_m) {
  const int w = 184, h = 100;
  std::vector<unsigned char> px(static_cast<std::size_t>(w) * h, 205);
  auto set = [&](double x0, double y0, double x1, double y1, unsigned char v) {
    for (int r = 0; r < h; ++r)
      for (int c = 0; c < w; ++c) {
        const double x = (c + 0.5) * 0.05, y = (h - r - 0.5) * 0.05;
        if (x >= x0 && x <= x1 && y >= y0 && y <= y1) px[static_cast<std::size_t>(r) * w + c] = v;
      }
  };
  set(0.4, 0.4, 8.8, 4.6, 0);
  set(0.5, 0.5, 4.5, 4.5, 254);
  set(4.7, 0.5, 8.7, 4.5, 254);
  set(4.45, 2.5 - door_m / 2, 4.75, 2.5 + door_m / 2, 254);
  std::string pgm = "P5\n" + std::to_string(w) + " " + std::to_string(h) + "\n255\n";
  pgm.append(px.begin(), px.end());
  test::write_text(tmp.file("m.pgm"), pgm);
  test::write_text(tmp.file("m.yaml"), "image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n");
}

MissionReport run(const test::TempDir& tmp, const std::string& name, double passage_radius_m) {
  MissionOptions o;
  o.world = tmp.file("m.yaml");
  o.out_dir = tmp.file(name);
  o.images = false;
  o.viewer = false;
  o.start = Pose2{2.5, 2.5, 0.0};
  Config c;
  c.explorer.pose_source = PoseSource::kGroundTruth;
  c.grid.passage_radius_m = passage_radius_m;
  return run_simulated_mission(o, c);
}

TEST(NarrowDoor, TheFootprintFitsSoTheRobotDrivesThrough) {
  test::TempDir tmp;
  write_two_rooms(tmp, 0.65);
  const MissionReport r = run(tmp, "out", GridSettings{}.passage_radius_m);
  EXPECT_EQ(r.exploration.collisions, 0);
  EXPECT_GE(r.floor_coverage, 0.95) << r.exploration.finish_reason;
  bool east = false;
  for (const Pose2& q : r.exploration.trajectory) east = east || q.x > 5.0;
  EXPECT_TRUE(east) << "the robot never entered the east room";
  // With paths held to the goals' clearance (0.35 m), as before, the east room stays unvisited
  // (seen only through the door).
  const MissionReport shut = run(tmp, "shut", GridSettings{}.robot_radius_m);
  for (const Pose2& q : shut.exploration.trajectory) EXPECT_LT(q.x, 4.5);
  EXPECT_LT(shut.floor_coverage, r.floor_coverage - 0.05);
}

}  // namespace
}  // namespace gridnbv
