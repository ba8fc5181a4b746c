// The explorer drives any Robot: here one that is neither the simulator nor built from a Config
// (exploration/test_robots.hpp).
#include <gtest/gtest.h>

#include <atomic>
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

// A base that refuses its second drive (a move_base abort without a collision); with `stop`, the
// refusal comes from a stop request that arrived during the drive.
class RefusingRobot : public BoxRoomRobot {
 public:
  RefusingRobot(std::atomic<bool>* stop) : BoxRoomRobot({1.5, 1.5, 0.0}), stop_(stop) {}
  MoveResult follow(const std::vector<Vec2>& w, double yaw) override {
    if (++drives_ < 2) return BoxRoomRobot::follow(w, yaw);
    if (stop_) *stop_ = true;
    return {false, false, stop_ ? "stopped" : "move_base: aborted, no path", 0.0, 0.0};
  }

 private:
  std::atomic<bool>* stop_;
  int drives_ = 0;
};

TEST(Explorer, AMoveTheBaseRefusesEndsTheMissionWithItsReason) {
  RefusingRobot robot(nullptr);
  Explorer ex(robot, ExplorationSettings{});
  const ExplorationResult r = ex.run();
  EXPECT_FALSE(r.finished);
  EXPECT_FALSE(r.interrupted);
  EXPECT_EQ(r.collisions, 0);
  EXPECT_EQ(r.finish_reason, "the robot could not move: move_base: aborted, no path");
  bool logged = false;
  for (const MissionEvent& e : r.events) logged |= e.type == EventType::kMove;
  EXPECT_TRUE(logged);
}

TEST(Explorer, AStopDuringAMoveEndsTheMissionAsInterrupted) {
  std::atomic<bool> stop{false};
  RefusingRobot robot(&stop);
  Explorer ex(robot, ExplorationSettings{});
  ex.stop_when(&stop);
  const ExplorationResult r = ex.run();
  EXPECT_TRUE(r.interrupted);
  EXPECT_EQ(r.finish_reason, "interrupted");
  EXPECT_EQ(r.collisions, 0);
}

}  // namespace
}  // namespace gridnbv
