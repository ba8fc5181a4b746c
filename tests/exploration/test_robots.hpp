#pragma once
// Robots for the explorer's tests: one that is neither the simulator nor built from a Config (an
// empty 5 m x 4 m room seen by an analytic RoSi scanner, Sec. I's geometry), and a recorder of
// any robot's log for LogRobot.
#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <numbers>
#include <optional>

#include "gridnbv/exploration/log_robot.hpp"
#include "gridnbv/registration/pose_graph.hpp"

namespace gridnbv::test {

class BoxRoomRobot : public Robot {
 public:
  // `room`: the box's size (x, y, z) from the origin; `lines` x `beams` per depth image.
  explicit BoxRoomRobot(const Pose2& start, const Vec3& room = {5.0, 4.0, 2.5}, int lines = 180,
                        int beams = 360)
      : pose_(start), room_(room), lines_(lines), beams_(beams) {}

  DepthImage take_depth_image() override {
    const int kLines = lines_, kBeams = beams_;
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
          if (w[k] > 1e-12) t = std::min(t, (room_[k] - o[k]) / w[k]);
          if (w[k] < -1e-12) t = std::min(t, -o[k] / w[k]);
        }
        t = std::min(t, obstacle_hit(o, w));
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
  // Driven in 1 cm steps; a step onto a spot the footprint cannot stand on (touches) ends it.
  MoveResult follow(const std::vector<Vec2>& waypoints, double final_yaw) override {
    MoveResult m;
    for (std::size_t i = 1; i < waypoints.size(); ++i) {
      const Vec2 a = waypoints[i - 1], d = waypoints[i] - a;
      const int n = std::max(1, static_cast<int>(d.norm() / 0.01));
      for (int k = 1; k <= n; ++k) {
        const Vec2 p = a + d * (static_cast<double>(k) / n);
        if (touches(p)) {
          m.ok = false, m.collision = true, m.reason = "touched an obstacle";
          return m;
        }
        m.distance_m += d.norm() / n;
        pose_.x = p.x(), pose_.y = p.y();
      }
    }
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

 protected:
  // Beyond the room's faces: the range along w from o to an obstacle (1e9: none), and whether
  // the footprint at p touches one.
  virtual double obstacle_hit(const Vec3& o, const Vec3& w) const {
    (void)o, (void)w;
    return 1e9;
  }
  virtual bool touches(const Vec2& p) const {
    (void)p;
    return false;
  }

 private:
  Pose2 pose_;
  Vec3 room_;
  int lines_, beams_;
  double clock_ = 0.0;
};

// Records what a robot's log holds: every image in its sensor frame with the odometry of the
// robot's own motion (the increments it drove, not the corrections the explorer sets).
class Recorder : public Robot {
 public:
  explicit Recorder(Robot& inner) : inner_(inner), raw_(inner.odometry()) {}
  DepthImage take_depth_image() override {
    DepthImage img = inner_.take_depth_image();
    LoggedImage l{img, raw_};
    l.image.T_world_sensor = to_iso3(raw_) * inner_.T_base_sensor();
    log.push_back(std::move(l));
    return img;
  }
  MoveResult follow(const std::vector<Vec2>& w, double yaw) override {
    const Pose2 before = inner_.odometry();
    const MoveResult m = inner_.follow(w, yaw);
    raw_ = compose(raw_, relative_pose(before, inner_.odometry()));
    return m;
  }
  MoveResult turn_to(double yaw) override {
    const Pose2 before = inner_.odometry();
    const MoveResult m = inner_.turn_to(yaw);
    raw_ = compose(raw_, relative_pose(before, inner_.odometry()));
    return m;
  }
  Pose2 odometry() const override { return inner_.odometry(); }
  void set_pose_estimate(const Pose2& p) override { inner_.set_pose_estimate(p); }
  double clock_s() const override { return inner_.clock_s(); }
  Iso3 T_base_sensor() const override { return inner_.T_base_sensor(); }

  std::vector<LoggedImage> log;

 private:
  Robot& inner_;
  Pose2 raw_;
};

// A log as a source for LogRobot, from its first `n` images.
inline std::function<std::optional<LoggedImage>()> play(const std::vector<LoggedImage>& log,
                                                        std::size_t n) {
  auto i = std::make_shared<std::size_t>(0);
  return [&log, n, i]() -> std::optional<LoggedImage> {
    if (*i >= std::min(n, log.size())) return std::nullopt;
    return log[(*i)++];
  };
}

}  // namespace gridnbv::test
