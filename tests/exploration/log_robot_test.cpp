// LogRobot: a recorded mission replayed through the explorer (explore --replay's robot).
#include "gridnbv/exploration/log_robot.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "exploration/test_robots.hpp"
#include "gridnbv/core/error.hpp"
#include "gridnbv/exploration/explorer.hpp"

namespace gridnbv {
namespace {

using test::play;
using test::Recorder;

struct Recorded {
  ExplorationResult result;
  std::vector<LoggedImage> log;
  Iso3 mount;
};

Recorded record_box_room_mission() {
  test::BoxRoomRobot box({1.5, 1.5, 0.0});
  Recorder rec(box);
  Explorer ex(rec, ExplorationSettings{});
  Recorded r{ex.run(), std::move(rec.log), box.T_base_sensor()};
  return r;
}

TEST(LogRobot, AReplayOfARecordedMissionRetakesItsCourse) {
  const Recorded m = record_box_room_mission();
  ASSERT_TRUE(m.result.finished) << m.result.finish_reason;
  ASSERT_EQ(m.log.size(), static_cast<std::size_t>(m.result.scans));
  LogRobot robot(play(m.log, m.log.size()), m.mount, "box room log");
  Explorer ex(robot, ExplorationSettings{});
  const ExplorationResult r = ex.run();
  // The explorer sees what it saw then, so it decides and finishes as it did.
  EXPECT_TRUE(r.finished) << r.finish_reason;
  EXPECT_FALSE(r.recording_ended);
  EXPECT_EQ(r.finish_reason, m.result.finish_reason);
  ASSERT_EQ(r.scans, m.result.scans);
  for (std::size_t i = 0; i < r.trajectory.size(); ++i) {
    EXPECT_NEAR(r.trajectory[i].x, m.result.trajectory[i].x, 1e-3) << i;
    EXPECT_NEAR(r.trajectory[i].y, m.result.trajectory[i].y, 1e-3) << i;
    EXPECT_NEAR(wrap_angle(r.trajectory[i].yaw - m.result.trajectory[i].yaw), 0.0, 1e-3) << i;
  }
  // Straight from image to image: about the path driven (the drives were straight here).
  EXPECT_NEAR(r.path_length_m, m.result.path_length_m, 0.05 * m.result.path_length_m);
  EXPECT_NEAR(r.mission_time_s, m.log.back().image.stamp_s - m.log.front().image.stamp_s, 1e-9);
  EXPECT_TRUE(robot.exhausted());
}

TEST(LogRobot, ARecordingThatEndsFirstEndsTheMissionWithItsReason) {
  const Recorded m = record_box_room_mission();
  ASSERT_GT(m.log.size(), 3u);
  LogRobot robot(play(m.log, 3), m.mount, "box room log");
  Explorer ex(robot, ExplorationSettings{});
  const ExplorationResult r = ex.run();
  EXPECT_FALSE(r.finished);
  EXPECT_FALSE(r.interrupted);
  EXPECT_TRUE(r.recording_ended);
  EXPECT_EQ(r.scans, 3);
  EXPECT_NE(r.finish_reason.find("the recording ended (3 depth images)"), std::string::npos)
      << r.finish_reason;
}

LoggedImage at(double x, double y, double yaw, double t) {
  LoggedImage l;
  l.odometry = {x, y, yaw};
  l.image.stamp_s = t;
  l.image.T_world_sensor = to_iso3(l.odometry);
  return l;
}

TEST(LogRobot, MovesGoWhereTheRecordingWentAndNowhereElse) {
  const std::vector<LoggedImage> log = {at(0, 0, 0, 100), at(2, 0, 0.5, 110), at(2, 3, 1, 130)};
  LogRobot robot(play(log, 3), Iso3::Identity(), "log");
  EXPECT_EQ(robot.take_depth_image().stamp_s, 0.0);  // the clock starts at the first image
  robot.set_pose_estimate({10, 0, 0});               // the map frame is shifted by 10 m
  const MoveResult m = robot.follow({{10, 0}, {-5, 7}}, 2.0);  // asked for elsewhere
  EXPECT_TRUE(m.ok);
  EXPECT_NEAR(m.distance_m, 2.0, 1e-12);
  EXPECT_NEAR(m.duration_s, 10.0, 1e-12);
  EXPECT_NEAR(robot.odometry().x, 12.0, 1e-12);
  EXPECT_NEAR(robot.odometry().yaw, 0.5, 1e-12);
  EXPECT_EQ(robot.turn_to(3.0).distance_m, 0.0);  // already where the next image was taken
  const DepthImage second = robot.take_depth_image();
  EXPECT_NEAR(second.T_world_sensor.translation().x(), 12.0, 1e-12);
  EXPECT_NEAR(second.stamp_s, 10.0, 1e-12);
  EXPECT_FALSE(robot.exhausted());
  // An image without a move is the recording's next one all the same.
  const DepthImage third = robot.take_depth_image();
  EXPECT_NEAR(third.T_world_sensor.translation().y(), 3.0, 1e-12);
  EXPECT_NEAR(robot.clock_s(), 30.0, 1e-12);
  EXPECT_TRUE(robot.exhausted());
  EXPECT_EQ(robot.follow({{12, 3}, {0, 0}}, 0).distance_m, 0.0);
  EXPECT_EQ(robot.images_taken(), 3);
  EXPECT_THROW(robot.take_depth_image(), Error);
}

TEST(LogRobot, BrokenRecordingsAreRefusedByName) {
  const auto message = [](std::vector<LoggedImage> log) {
    try {
      LogRobot robot(play(log, log.size()), Iso3::Identity(), "the log");
      while (!robot.exhausted()) robot.take_depth_image();
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message({}), "the log: holds no depth image to replay");
  EXPECT_NE(
      message({at(0, 0, 0, 5), at(1, 0, 0, 4)}).find("depth image 2: its stamp runs backwards"),
      std::string::npos);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(message({at(0, 0, 0, 5), at(nan, 0, 0, 6)}).find("its odometry is not finite"),
            std::string::npos);
  EXPECT_NE(message({at(0, 0, 0, nan)}).find("its stamp is not finite"), std::string::npos);
}

}  // namespace
}  // namespace gridnbv
