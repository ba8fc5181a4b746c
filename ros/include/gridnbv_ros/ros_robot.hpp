#pragma once
// A real robot over ROS 1 as gridnbv's Robot (exploration/robot.hpp): depth images from a
// PointCloud2 topic, odometry from TF (or nav_msgs/Odometry), moves as move_base goals (and as
// PoseStamped on a topic). REP-105 frames: map -> odom (gridnbv's localisation, broadcast by the
// node) -> base_link (the robot's odometry) -> sensor (the RoSi's mounting).
#include <actionlib/client/simple_action_client.h>
#include <move_base_msgs/MoveBaseAction.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <sensor_msgs/PointCloud2.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_broadcaster.h>
#include <tf2_ros/transform_listener.h>

#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "gridnbv/exploration/robot.hpp"
#include "gridnbv/sensor/rosi.hpp"

namespace gridnbv::ros1 {

// ROS parameters of gridnbv_node (docs/ros.md), private (~name); the scanner's geometry and
// everything else come from the gridnbv config (~config).
struct RosRobotSettings {
  std::string cloud_topic = "rosi/points";  // sensor_msgs/PointCloud2, one RoSi rotation each
  std::string scan_service = "rosi/scan";   // std_srvs/Trigger asked before each image; "": the
                                            // next cloud stamped after the robot stopped
  std::string map_frame = "map";
  std::string odom_frame = "odom";
  std::string base_frame = "base_link";
  std::string sensor_frame = "sensor";
  std::string odom_topic;                      // nav_msgs/Odometry instead of TF odom -> base
  std::string move_base_action = "move_base";  // "": goals only on goal_topic
  std::string goal_topic = "gridnbv/goal";     // geometry_msgs/PoseStamped of every goal
  double scan_timeout_s = 60.0;
  double move_timeout_s = 300.0;  // per segment
  double tf_timeout_s = 5.0;
  double goal_tolerance_m = 0.15;        // without move_base: reached when this close
  double goal_yaw_tolerance_deg = 10.0;  // ... and turned to within this

  void validate() const;  // throws Error("ros", ...) naming the parameter
};

class RosRobot : public Robot {
 public:
  // Subscribes and connects (waits up to tf_timeout_s for the move_base server). Callbacks need
  // a spinner running (ros::AsyncSpinner): the explorer blocks in this robot's calls.
  RosRobot(ros::NodeHandle& nh, const RosRobotSettings& s, const RosiSettings& scanner);

  DepthImage take_depth_image() override;
  MoveResult follow(const std::vector<Vec2>& waypoints, double final_yaw) override;
  MoveResult turn_to(double yaw) override;
  Pose2 odometry() const override;
  void set_pose_estimate(const Pose2& p) override;
  double clock_s() const override { return (ros::WallTime::now() - start_).toSec(); }
  Iso3 T_base_sensor() const override;

  // map -> odom as gridnbv estimates it (REP-105: the localisation's), broadcast on TF here at
  // every correction; call it periodically too (the node does, at 20 Hz).
  Pose2 map_from_odom() const;
  void broadcast_map_odom();
  // Pausing holds the robot at its next command (the move under way ends first); stopping
  // cancels the goal under way and ends every wait (the explorer then stops after one image).
  void set_paused(bool paused);
  bool paused() const { return paused_; }
  void stop();

 private:
  void on_cloud(const sensor_msgs::PointCloud2::ConstPtr& m);
  void on_odom(const nav_msgs::Odometry::ConstPtr& m);
  Iso3 lookup(const std::string& target, const std::string& source, const ros::Time& t) const;
  Pose2 odom_pose() const;  // base in odom, latest
  void wait_for_fresh_odometry() const;
  void wait_while_paused();
  MoveResult go_to(const Pose2& goal);
  MoveResult go_by_action(const Pose2& goal);
  MoveResult go_by_topic(const Pose2& goal);

  RosRobotSettings s_;
  RosiSettings scanner_;
  ros::WallTime start_;
  tf2_ros::Buffer tf_;
  tf2_ros::TransformListener listener_;
  tf2_ros::TransformBroadcaster tf_out_;
  ros::Subscriber cloud_sub_, odom_sub_;
  ros::Publisher goal_pub_;
  ros::ServiceClient scan_client_;
  std::unique_ptr<actionlib::SimpleActionClient<move_base_msgs::MoveBaseAction>> move_base_;

  mutable std::mutex m_;
  std::condition_variable cv_;
  sensor_msgs::PointCloud2::ConstPtr cloud_;
  nav_msgs::Odometry::ConstPtr odom_;
  Pose2 map_odom_{0.0, 0.0, 0.0};
  std::atomic<bool> paused_{false}, stopped_{false};
  mutable std::optional<Iso3> base_sensor_;
};

}  // namespace gridnbv::ros1
