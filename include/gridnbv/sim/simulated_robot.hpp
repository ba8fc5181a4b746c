#pragma once
#include "gridnbv/core/random.hpp"
#include "gridnbv/exploration/robot.hpp"
#include "gridnbv/sensor/rosi.hpp"
#include "gridnbv/sim/sim_settings.hpp"
#include "gridnbv/world/world.hpp"

namespace gridnbv {

// A robot in a World: the RoSi scanner ray-cast against the ground truth, motion at a set speed
// and turn rate, odometry with errors, and a collision check of the footprint along every move.
class SimulatedRobot : public Robot {
 public:
  SimulatedRobot(const World& world, const RayCaster& caster, const RosiScanner& scanner,
                 const Pose2& start, const SimSettings& s = {});

  DepthImage take_depth_image() override;
  MoveResult follow(const std::vector<Vec2>& waypoints, double final_yaw) override;
  MoveResult turn_to(double yaw) override;
  Pose2 odometry() const override { return odom_; }
  void set_pose_estimate(const Pose2& p) override { odom_ = p; }
  double clock_s() const override { return clock_; }
  std::optional<Pose2> ground_truth() const override { return truth_; }
  Iso3 T_base_sensor() const override { return scanner_.settings().T_base_sensor(); }

  // Would the footprint at p collide with the ground truth (or stand over a step)?
  bool collides(const Vec2& p, std::string* why = nullptr) const;
  // What the robot would touch standing at p: nothing, an obstacle within its radius, or no floor
  // (outside the world, a step or a hole).
  enum class Contact { kNone, kObstacle, kNoFloor };
  Contact contact(const Vec2& p) const;
  // Whether p lies inside a closed solid wider than the robot (a thick wall, a plan's solid
  // unknown), where nothing is within its radius (world/analysis.hpp inside_solid). For a start
  // only: a roof modelled as one upward face would read as a solid.
  bool in_solid(const Vec2& p) const;

 private:
  MoveResult drive_to(const Vec2& goal);

  const World& world_;
  const RayCaster& caster_;
  const RosiScanner& scanner_;
  SimSettings s_;
  Pose2 truth_, odom_;
  double clock_ = 0.0;
  std::uint64_t scans_ = 0;
  Rng rng_;
};

}  // namespace gridnbv
