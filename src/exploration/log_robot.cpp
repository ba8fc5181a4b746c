#include "gridnbv/exploration/log_robot.hpp"

#include <cmath>

#include "gridnbv/core/error.hpp"
#include "gridnbv/registration/pose_graph.hpp"

namespace gridnbv {

LogRobot::LogRobot(std::function<std::optional<LoggedImage>()> next, const Iso3& T_base_sensor,
                   std::string source)
    : source_fn_(std::move(next)), T_base_sensor_(T_base_sensor), source_(std::move(source)) {
  fetch();
  if (!next_) throw Error(source_, "holds no depth image to replay");
  here_ = next_->odometry;
  t0_s_ = last_stamp_s_ = next_->image.stamp_s;
}

// The next image, read ahead so that the explorer can end after the last one.
void LogRobot::fetch() {
  next_ = source_fn_();
  if (!next_) return;
  const std::string at = "depth image " + std::to_string(taken_ + 1);
  const Pose2& o = next_->odometry;
  if (!std::isfinite(o.x) || !std::isfinite(o.y) || !std::isfinite(o.yaw))
    throw Error(source_, at + ": its odometry is not finite");
  const double t = next_->image.stamp_s;
  if (!std::isfinite(t)) throw Error(source_, at + ": its stamp is not finite");
  if (taken_ > 0 && t < last_stamp_s_)
    throw Error(source_, at + ": its stamp runs backwards (" + std::to_string(t) + " s after " +
                             std::to_string(last_stamp_s_) + " s)");
  last_stamp_s_ = t;
}

// Wherever it was asked to go, the robot went where the recording's next image was taken.
MoveResult LogRobot::move() {
  MoveResult m;
  if (moved_ || !next_) return m;
  const Pose2& to = next_->odometry;
  m.distance_m = std::hypot(to.x - here_.x, to.y - here_.y);
  const double t = next_->image.stamp_s - t0_s_;
  m.duration_s = std::max(0.0, t - clock_s_);
  clock_s_ = std::max(clock_s_, t);
  here_ = to;
  moved_ = true;
  return m;
}

DepthImage LogRobot::take_depth_image() {
  if (!next_) throw Error(source_, "no depth image left to replay");
  move();  // an image without a move before it is the recording's next one all the same
  DepthImage img = std::move(next_->image);
  img.T_world_sensor = to_iso3(map_odom_) * img.T_world_sensor;
  img.stamp_s = clock_s_;
  ++taken_;
  moved_ = false;
  fetch();
  return img;
}

MoveResult LogRobot::follow(const std::vector<Vec2>&, double) { return move(); }

MoveResult LogRobot::turn_to(double) { return move(); }

Pose2 LogRobot::odometry() const { return compose(map_odom_, here_); }

void LogRobot::set_pose_estimate(const Pose2& p) {
  map_odom_ = compose(p, relative_pose(here_, Pose2{}));
}

}  // namespace gridnbv
