#pragma once
#include <optional>
#include <string>
#include <vector>

#include "gridnbv/core/depth_image.hpp"

namespace gridnbv {

struct MoveResult {
  bool ok = true;
  bool collision = false;
  std::string reason;       // why not ok
  double distance_m = 0.0;  // driven (true, as far as the robot knows: odometry)
  double duration_s = 0.0;
};

// What the explorer needs of a robot (Sec. IV): take a depth image, follow a path, report
// odometry. A real robot, a log player and the simulator implement it alike.
class Robot {
 public:
  virtual ~Robot() = default;
  // One RoSi depth image along the current heading. Its T_world_sensor is the odometry estimate.
  virtual DepthImage take_depth_image() = 0;
  // Drives the straight segments through `waypoints` (in the robot's estimated frame; the first
  // is where it stands), then turns to final_yaw. Stops at the first collision.
  virtual MoveResult follow(const std::vector<Vec2>& waypoints, double final_yaw) = 0;
  virtual MoveResult turn_to(double yaw) = 0;
  virtual Pose2 odometry() const = 0;
  // A localisation (ground truth in simulation, registration) corrects the odometry frame.
  virtual void set_pose_estimate(const Pose2& p) = 0;
  virtual double clock_s() const = 0;  // mission time so far (travel plus scanning)
  // Only a simulator knows the truth; a real robot returns nothing.
  virtual std::optional<Pose2> ground_truth() const { return std::nullopt; }
  // Sensor mounting, to turn a base pose into T_world_sensor.
  virtual Iso3 T_base_sensor() const = 0;
  // A log player (LogRobot) has no image after its last one: the mission ends there.
  virtual bool exhausted() const { return false; }
};

}  // namespace gridnbv
