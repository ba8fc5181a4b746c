#pragma once
// A log player: the Robot of a recorded mission (a rosbag of a real robot, gridnbv's own
// recordings). The explorer runs on the recording's depth images and odometry as it would on the
// robot; the recording, not the explorer, decides where the robot goes.
#include <functional>
#include <optional>
#include <string>

#include "gridnbv/exploration/robot.hpp"

namespace gridnbv {

// One recorded depth image: `image` in its sensor frame with T_world_sensor the sensor's pose in
// the odometry frame and stamp_s the recording's clock; `odometry` the base's pose in that frame.
struct LoggedImage {
  DepthImage image;
  Pose2 odometry;
};

// Moves follow the recording: the first move after an image takes the robot to the next image's
// recorded pose, wherever it was asked to go (MoveResult::distance_m the straight distance
// between the two); further moves before that image is taken change nothing. An image taken
// without a move is the recording's next one all the same. After the last image exhausted() is
// true and moves go nowhere; the explorer finishes as it would, or ends when it asks for one
// more image (ExplorationResult::recording_ended).
class LogRobot : public Robot {
 public:
  // `next` yields the recording's images in order and nothing after the last. Throws Error(source)
  // when it yields none at all, or an image whose stamps run backwards.
  LogRobot(std::function<std::optional<LoggedImage>()> next, const Iso3& T_base_sensor,
           std::string source);

  DepthImage take_depth_image() override;  // throws Error(source) once exhausted
  MoveResult follow(const std::vector<Vec2>& waypoints, double final_yaw) override;
  MoveResult turn_to(double yaw) override;
  Pose2 odometry() const override;  // the recorded odometry, corrected by set_pose_estimate
  void set_pose_estimate(const Pose2& p) override;
  double clock_s() const override { return clock_s_; }  // since the first image's stamp
  Iso3 T_base_sensor() const override { return T_base_sensor_; }
  bool exhausted() const override { return !next_; }

  int images_taken() const { return taken_; }

 private:
  MoveResult move();
  void fetch();

  std::function<std::optional<LoggedImage>()> source_fn_;
  Iso3 T_base_sensor_;
  std::string source_;
  std::optional<LoggedImage> next_;  // the recording's next image, read ahead
  Pose2 here_;                       // the recorded odometry where the robot stands
  Pose2 map_odom_;                   // set_pose_estimate's correction of the odometry frame
  bool moved_ = false;               // a move since the last image took the robot to next_
  double t0_s_ = 0.0, clock_s_ = 0.0, last_stamp_s_ = 0.0;
  int taken_ = 0;
};

}  // namespace gridnbv
