// The explorer drives any Robot: here one that is neither the simulator nor built from a Config
// (exploration/test_robots.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "exploration/test_robots.hpp"
#include "gridnbv/core/error.hpp"
#include "gridnbv/exploration/explorer.hpp"

namespace gridnbv {
namespace {

using test::BoxRoomRobot;

TEST(Explorer, ExploresWithAFakeRobotAndNoConfig) {
  for (const PoseSource source : {PoseSource::kRegistration, PoseSource::kOdometry}) {
    ExplorationSettings s;
    s.explorer.pose_source = source;
    BoxRoomRobot robot({1.5, 1.5, 0.0});
    Explorer ex(robot, s);
    const ExplorationResult r = ex.run();
    EXPECT_TRUE(r.finished) << to_string(source) << ": " << r.finish_reason;
    EXPECT_EQ(r.collisions, 0);
    EXPECT_GE(r.scans, s.explorer.fast_room_scan_images);
    EXPECT_TRUE(r.truth.empty());  // a real robot's mission: no ground truth
    ASSERT_FALSE(r.regions.empty());
    EXPECT_EQ(r.regions.front().type, RegionType::kRoom);
    // Nearly all of the 20 m2 floor is explored, nothing outside the room.
    const double cell2 = ex.grid().cell_m() * ex.grid().cell_m();
    std::size_t inside = 0, outside = 0;
    for (int y = 0; y < ex.grid().height(); ++y)
      for (int x = 0; x < ex.grid().width(); ++x) {
        if (!ex.grid().is_explored(x, y)) continue;
        const Vec2 p = ex.grid().cell_center(x, y);
        const bool in = p.x() > -0.1 && p.y() > -0.1 && p.x() < 5.1 && p.y() < 4.1;
        (in ? inside : outside)++;
      }
    EXPECT_GT(static_cast<double>(inside) * cell2, 18.0) << to_string(source);
    EXPECT_EQ(outside, 0u) << to_string(source);
    EXPECT_EQ(ex.map().images(), static_cast<std::size_t>(r.scans));
  }
}

TEST(Explorer, GroundTruthPosesNeedARobotThatHasThem) {
  ExplorationSettings s;
  s.explorer.pose_source = PoseSource::kGroundTruth;
  BoxRoomRobot robot({1.5, 1.5, 0.0});
  EXPECT_THROW(Explorer(robot, s), Error);
}

}  // namespace
}  // namespace gridnbv
