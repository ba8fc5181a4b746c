// The explorer drives any Robot: here one that is neither the simulator nor built from a Config,
// in an empty 5 m x 4 m room seen by an analytic RoSi scanner (Sec. I's geometry).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "gridnbv/core/error.hpp"
#include "gridnbv/exploration/explorer.hpp"

namespace gridnbv {
namespace {

class BoxRoomRobot : public Robot {
 public:
  explicit BoxRoomRobot(const Pose2& start) : pose_(start) {}

  DepthImage take_depth_image() override {
    constexpr int kLines = 180, kBeams = 360;
    constexpr float kMax = 8.0f;
    DepthImage img;
    img.lines = kLines, img.beams = kBeams, img.max_range_m = kMax;
    img.stamp_s = clock_;
    const Iso3 T = to_iso3(pose_) * T_base_sensor();
    const Vec3 o = T.translation();
    for (int l = 0; l < kLines; ++l)
      for (int b = 0; b < kBeams; ++b) {
        const double phi = std::numbers::pi * l / kLines;
        const double alpha = -0.5 * std::numbers::pi + std::numbers::pi * b / kBeams;
        const Vec3 d(std::cos(alpha), std::sin(alpha) * std::cos(phi),
                     std::sin(alpha) * std::sin(phi));
        const Vec3 w = T.linear() * d;
        double t = 1e9;  // to the first face of the room, from inside
        for (int k = 0; k < 3; ++k) {
          if (w[k] > 1e-12) t = std::min(t, (kRoom[k] - o[k]) / w[k]);
          if (w[k] < -1e-12) t = std::min(t, -o[k] / w[k]);
        }
        const bool ret = t <= kMax;
        const float r = ret ? static_cast<float>(t) : kMax;
        img.cloud.points.push_back(d.cast<float>() * r);
        img.cloud.line.push_back(static_cast<std::uint16_t>(l));
        img.cloud.beam.push_back(static_cast<std::uint16_t>(b));
        img.cloud.range_m.push_back(r);
        img.cloud.returned.push_back(ret ? 1 : 0);
      }
    img.T_world_sensor = T;
    clock_ += 5.0;
    return img;
  }
  MoveResult follow(const std::vector<Vec2>& waypoints, double final_yaw) override {
    MoveResult m;
    for (std::size_t i = 1; i < waypoints.size(); ++i)
      m.distance_m += (waypoints[i] - waypoints[i - 1]).norm();
    if (!waypoints.empty()) pose_.x = waypoints.back().x(), pose_.y = waypoints.back().y();
    pose_.yaw = final_yaw;
    m.duration_s = m.distance_m / 0.5;
    clock_ += m.duration_s;
    return m;
  }
  MoveResult turn_to(double yaw) override {
    pose_.yaw = yaw;
    return {};
  }
  Pose2 odometry() const override { return pose_; }
  void set_pose_estimate(const Pose2& p) override { pose_ = p; }
  double clock_s() const override { return clock_; }
  Iso3 T_base_sensor() const override { return iso3_from_xyzrpy(0, 0, 0.8, 0, 0, 0); }

  static constexpr double kRoom[3] = {5.0, 4.0, 2.5};

 private:
  Pose2 pose_;
  double clock_ = 0.0;
};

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
