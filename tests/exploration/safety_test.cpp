// Issue 20, item 3: the safety stop from the depth image (exploration/safety.hpp).
#include "gridnbv/exploration/safety.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "exploration/test_robots.hpp"
#include "gridnbv/core/error.hpp"
#include "gridnbv/exploration/explorer.hpp"

namespace gridnbv {
namespace {

// A base-frame cloud seen by a sensor at the origin of the base (identity mounting).
PointCloud cloud_of(const std::vector<Vec3>& pts) {
  PointCloud c;
  for (const auto& p : pts) c.points.push_back(p.cast<float>());
  return c;
}

std::vector<Vec3> floor_patch(double x0, double x1, double y0, double y1, double z = 0.0) {
  std::vector<Vec3> v;
  for (double x = x0; x < x1; x += 0.03)
    for (double y = y0; y < y1; y += 0.03) v.emplace_back(x, y, z + 0.005 * std::sin(7 * x + y));
  return v;
}

std::vector<Vec3> box_faces(double cx, double cy, double half, double height) {
  std::vector<Vec3> v;
  for (double z = 0.0; z <= height; z += 0.03)
    for (double a = -half; a <= half; a += 0.03) {
      v.emplace_back(cx - half, cy + a, z), v.emplace_back(cx + half, cy + a, z);
      v.emplace_back(cx + a, cy - half, z), v.emplace_back(cx + a, cy + half, z);
    }
  return v;
}

TEST(Safety, ObstacleReturnsAreWhatTheRobotWouldHit) {
  const GridSettings g;
  const SafetySettings s;
  // A floor, a 0.2 m box on it, a ramp rising 8 degrees, a table top at 0.75 m with no floor
  // seen under it, and a lamp above the robot.
  std::vector<Vec3> pts = floor_patch(0, 4, -1, 1);
  for (const auto& p : box_faces(2.0, 0.0, 0.15, 0.2)) pts.push_back(p);
  for (double x = 4; x < 6; x += 0.03)
    for (double y = -1; y < 1; y += 0.03) pts.emplace_back(x, y, (x - 4) * std::tan(0.14));
  for (const auto& p : floor_patch(1, 1.5, 2, 2.5, 0.75)) pts.push_back(p);
  pts.emplace_back(3.0, 0.0, 1.5);
  const std::vector<Vec2> hit = obstacle_returns(cloud_of(pts), Iso3::Identity(), g, s);
  std::size_t box = 0, table = 0, other = 0;
  for (const Vec2& p : hit) {
    if (std::abs(p.x() - 2.0) < 0.2 && std::abs(p.y()) < 0.2)
      ++box;
    else if (p.y() > 1.9)
      ++table;
    else
      ++other;
  }
  EXPECT_GT(box, 50u);
  EXPECT_GT(table, 100u);  // above any ground the grid allows
  EXPECT_EQ(other, 0u);    // neither the floor, the ramp nor the lamp
}

TEST(Safety, TheSweptFootprintIsBlockedWhereItMeetsAnObstacle) {
  SafetySettings s;
  s.margin_m = 0.03;  // reach 0.28 m
  const std::vector<Vec2> path = {{0, 0}, {2, 0}, {2, 2}};
  // Three returns of a box at (2, 1) on the second segment: met 1 m + 1 m - 0.28 m along.
  const std::vector<Vec2> box = {{2.0, 1.0}, {2.05, 1.0}, {1.95, 1.0}};
  const SweptCheck k = check_swept_path(box, path, s);
  ASSERT_TRUE(k.blocked);
  EXPECT_NEAR(k.free_m, 2.72, 0.03);
  EXPECT_EQ(k.returns, 3);
  // Beside the path, out of reach: clear; fewer returns than min_points: clear.
  EXPECT_FALSE(
      check_swept_path(std::vector<Vec2>{{1, 0.3}, {1.2, 0.3}, {1.4, -0.3}}, path, s).blocked);
  EXPECT_FALSE(check_swept_path(std::vector<Vec2>{{1, 0}, {1.5, 0}}, path, s).blocked);
  // What already stands within reach of the start is left out (the robot may leave).
  EXPECT_FALSE(
      check_swept_path(std::vector<Vec2>{{-0.2, 0.1}, {-0.1, 0.2}, {0, 0.25}}, path, s).blocked);
  EXPECT_FALSE(check_swept_path(box, std::vector<Vec2>{{0, 0}}, s).blocked);
  // A robot 0.2 m from a wall (closer than the reach) may drive along it, not towards it.
  std::vector<Vec2> wall;
  for (double x = -1; x < 4; x += 0.05) wall.emplace_back(x, 0.2);
  EXPECT_FALSE(check_swept_path(wall, std::vector<Vec2>{{0, 0}, {3, 0}}, s).blocked);
  EXPECT_FALSE(check_swept_path(wall, std::vector<Vec2>{{0, 0}, {3, -0.5}}, s).blocked);
  const SweptCheck towards = check_swept_path(wall, std::vector<Vec2>{{0, 0}, {2, 0.1}}, s);
  EXPECT_TRUE(towards.blocked);
  EXPECT_LT(towards.free_m, 1.0);
  s.min_points = 0;
  EXPECT_THROW(s.validate(), Error);
}

TEST(Safety, EarlierReturnsAreKeptWhereTheLatestImageIsBlind) {
  const std::vector<Vec2> earlier = {{-1.0, 0.2}, {1.0, 0.0}, {-4.0, 0.0}, {0.2, -2.0}};
  // Heading +x: what lies behind (x < 0) within 3 m stays, what lies ahead is the image's own.
  const auto east = returns_behind(earlier, {0.0, 0.0, 0.0}, 3.0);
  ASSERT_EQ(east.size(), 1u);
  EXPECT_EQ(east[0], Vec2(-1.0, 0.2));
  // Turned around: the points at +x are behind now.
  const auto west = returns_behind(earlier, {0.0, 0.0, std::numbers::pi}, 3.0);
  ASSERT_EQ(west.size(), 2u);
  EXPECT_EQ(west[0], Vec2(1.0, 0.0));
  EXPECT_EQ(west[1], Vec2(0.2, -2.0));
  // Heading +y from (0, -1): only (0.2, -2) is behind.
  const auto north = returns_behind(earlier, {0.0, -1.0, std::numbers::pi / 2}, 3.0);
  ASSERT_EQ(north.size(), 1u);
  EXPECT_EQ(north[0], Vec2(0.2, -2.0));
}

// A corridor 12 m x 2 m x 2.5 m with a dark pillar in its middle that returns only within 1.5 m
// (a black box): the map misses it until the robot is close, the plan runs through it.
class DarkPillarRobot : public test::BoxRoomRobot {
 public:
  DarkPillarRobot() : BoxRoomRobot({1.0, 1.0, 0.0}, {12.0, 2.0, 2.5}, 120, 240) {}
  static constexpr double kPillar[4] = {7.85, 0.85, 8.15, 1.15};  // x0 y0 x1 y1, 1 m high

 protected:
  double obstacle_hit(const Vec3& o, const Vec3& w) const override {  // slab test, from outside
    double t0 = 0, t1 = 1e9;
    const double lo[3] = {kPillar[0], kPillar[1], 0.0}, hi[3] = {kPillar[2], kPillar[3], 1.0};
    for (int k = 0; k < 3; ++k) {
      if (std::abs(w[k]) < 1e-12) {
        if (o[k] < lo[k] || o[k] > hi[k]) return 1e9;
        continue;
      }
      double a = (lo[k] - o[k]) / w[k], b = (hi[k] - o[k]) / w[k];
      if (a > b) std::swap(a, b);
      t0 = std::max(t0, a), t1 = std::min(t1, b);
    }
    return t0 <= t1 && t0 < 1.5 ? t0 : 1e9;
  }
  bool touches(const Vec2& p) const override {
    const double dx = std::max({kPillar[0] - p.x(), 0.0, p.x() - kPillar[2]});
    const double dy = std::max({kPillar[1] - p.y(), 0.0, p.y() - kPillar[3]});
    return std::hypot(dx, dy) < 0.25;  // the footprint
  }
};

ExplorationResult explore_corridor(bool safety) {
  ExplorationSettings s;
  s.explorer.pose_source = PoseSource::kOdometry;
  s.explorer.intermediate_scan_m = 0.5;  // images on the way: one sees the pillar up close
  s.explorer.max_steps = 60;
  s.safety.enabled = safety;
  DarkPillarRobot robot;
  Explorer ex(robot, s);
  return ex.run();
}

TEST(Safety, AnObstacleTheMapMissesStopsTheRobotInsteadOfACollision) {
  const ExplorationResult without = explore_corridor(false);
  ASSERT_GE(without.collisions, 1)
      << "the scene no longer provokes the collision it is for: " << without.finish_reason;
  const ExplorationResult with = explore_corridor(true);
  EXPECT_EQ(with.collisions, 0) << with.finish_reason;
  EXPECT_GE(with.safety_stops, 1);
  bool told = false;
  for (const auto& e : with.events) told = told || e.type == EventType::kSafety;
  EXPECT_TRUE(told);
}

}  // namespace
}  // namespace gridnbv
