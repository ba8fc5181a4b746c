#include "gridnbv_ros/ros_robot.hpp"

#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <std_srvs/Trigger.h>
#include <tf2/exceptions.h>

#include <cmath>
#include <numbers>

#include "gridnbv/core/error.hpp"
#include "gridnbv/sensor/rosi_image.hpp"
#include "gridnbv_ros/conversions.hpp"

namespace gridnbv::ros1 {

namespace {

// Not registration's compose/relative_pose, though the same math: with their rounding the lab
// mission through ROS took another course and touched a wall (paths have no margin for it, issue
// 20), and the mission tests pin the course.
Pose2 compose(const Pose2& a, const Pose2& b) {
  const double c = std::cos(a.yaw), s = std::sin(a.yaw);
  return {a.x + c * b.x - s * b.y, a.y + s * b.x + c * b.y, wrap_angle(a.yaw + b.yaw)};
}

Pose2 inverse(const Pose2& p) {
  const double c = std::cos(p.yaw), s = std::sin(p.yaw);
  return {-c * p.x - s * p.y, s * p.x - c * p.y, wrap_angle(-p.yaw)};
}

void positive(double v, const char* key) {
  if (!(v > 0) || !std::isfinite(v))
    throw Error("ros",
                std::string("~") + key + " must be a positive number, got " + std::to_string(v));
}

}  // namespace

void RosRobotSettings::validate() const {
  if (cloud_topic.empty()) throw Error("ros", "~cloud_topic must name the depth images' topic");
  for (const auto* f : {&map_frame, &odom_frame, &base_frame, &sensor_frame})
    if (f->empty()) throw Error("ros", "the frames (~map_frame, ~odom_frame, ...) must be named");
  if (move_base_action.empty() && goal_topic.empty())
    throw Error("ros", "~move_base_action and ~goal_topic are both empty: no way to send a goal");
  positive(scan_timeout_s, "scan_timeout_s");
  positive(move_timeout_s, "move_timeout_s");
  positive(tf_timeout_s, "tf_timeout_s");
  positive(goal_tolerance_m, "goal_tolerance_m");
  positive(goal_yaw_tolerance_deg, "goal_yaw_tolerance_deg");
}

RosRobot::RosRobot(ros::NodeHandle& nh, const RosRobotSettings& s, const RosiSettings& scanner)
    : s_(s),
      scanner_(scanner),
      start_(ros::WallTime::now()),
      tf_(ros::Duration(600.0)),
      listener_(tf_) {
  s_.validate();
  scanner_.validate();
  cloud_sub_ = nh.subscribe(s_.cloud_topic, 2, &RosRobot::on_cloud, this);
  if (!s_.odom_topic.empty()) odom_sub_ = nh.subscribe(s_.odom_topic, 10, &RosRobot::on_odom, this);
  if (!s_.goal_topic.empty())
    goal_pub_ = nh.advertise<geometry_msgs::PoseStamped>(s_.goal_topic, 10, true);
  if (!s_.scan_service.empty()) scan_client_ = nh.serviceClient<std_srvs::Trigger>(s_.scan_service);
  if (!s_.move_base_action.empty()) {
    move_base_ = std::make_unique<actionlib::SimpleActionClient<move_base_msgs::MoveBaseAction>>(
        nh, s_.move_base_action, false);
    if (!move_base_->waitForServer(ros::Duration(s_.tf_timeout_s)))
      throw Error(s_.move_base_action,
                  "no move_base action server (set ~move_base_action to \"\" to send goals on ~" +
                      std::string("goal_topic only)"));
  }
  broadcast_map_odom();  // before the first image: its cloud's stamp must find a map -> odom
}

void RosRobot::on_cloud(const sensor_msgs::PointCloud2::ConstPtr& m) {
  {
    std::lock_guard<std::mutex> lock(m_);
    cloud_ = m;
  }
  cv_.notify_all();
}

void RosRobot::on_odom(const nav_msgs::Odometry::ConstPtr& m) {
  std::lock_guard<std::mutex> lock(m_);
  odom_ = m;
}

Iso3 RosRobot::lookup(const std::string& target, const std::string& source,
                      const ros::Time& t) const {
  try {
    return to_iso3(
        tf_.lookupTransform(target, source, t, ros::Duration(s_.tf_timeout_s)).transform);
  } catch (const tf2::TransformException& e) {
    throw Error("tf " + target + " -> " + source, e.what());
  }
}

Pose2 RosRobot::odom_pose() const {
  if (!s_.odom_topic.empty()) {
    std::unique_lock<std::mutex> lock(m_);
    if (!odom_) throw Error(s_.odom_topic, "no odometry received yet");
    return pose2_of(to_iso3(odom_->pose.pose));
  }
  return pose2_of(lookup(s_.odom_frame, s_.base_frame, ros::Time(0)));
}

void RosRobot::wait_for_fresh_odometry() const {
  // A transform stamped after this call: a move that just ended is in it (TF comes on its own
  // connection, and may trail move_base's result).
  if (s_.odom_topic.empty()) {
    lookup(s_.odom_frame, s_.base_frame, ros::Time::now());
    return;
  }
  const ros::Time now = ros::Time::now();
  const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(s_.tf_timeout_s);
  while (ros::ok() && ros::WallTime::now() < until) {
    {
      std::lock_guard<std::mutex> lock(m_);
      if (odom_ && odom_->header.stamp >= now) return;
    }
    ros::WallDuration(0.01).sleep();
  }
  throw Error(s_.odom_topic, "no odometry within ~tf_timeout_s");
}

Pose2 RosRobot::odometry() const {
  std::unique_lock<std::mutex> lock(m_);
  const Pose2 map_odom = map_odom_;
  lock.unlock();
  return compose(map_odom, odom_pose());
}

Pose2 RosRobot::map_from_odom() const {
  std::lock_guard<std::mutex> lock(m_);
  return map_odom_;
}

void RosRobot::set_pose_estimate(const Pose2& p) {
  const Pose2 odom = odom_pose();
  {
    std::lock_guard<std::mutex> lock(m_);
    map_odom_ = compose(p, inverse(odom));
  }
  broadcast_map_odom();
}

void RosRobot::broadcast_map_odom() {
  geometry_msgs::TransformStamped t;
  t.header.stamp = ros::Time::now();
  t.header.frame_id = s_.map_frame;
  t.child_frame_id = s_.odom_frame;
  t.transform = to_transform_msg(to_iso3(map_from_odom()));
  tf_out_.sendTransform(t);
}

Iso3 RosRobot::T_base_sensor() const {
  if (!base_sensor_) base_sensor_ = lookup(s_.base_frame, s_.sensor_frame, ros::Time(0));
  return *base_sensor_;
}

void RosRobot::set_paused(bool p) {
  paused_ = p;
  cv_.notify_all();
}

void RosRobot::stop() {
  stopped_ = true;
  paused_ = false;
  if (move_base_) move_base_->cancelAllGoals();
  cv_.notify_all();
}

void RosRobot::wait_while_paused() {
  std::unique_lock<std::mutex> lock(m_);
  while (paused_ && !stopped_ && ros::ok()) cv_.wait_for(lock, std::chrono::milliseconds(100));
}

DepthImage RosRobot::take_depth_image() {
  wait_while_paused();
  const ros::Time asked = ros::Time::now();
  if (scan_client_) {
    std_srvs::Trigger t;
    if (!scan_client_.waitForExistence(ros::Duration(s_.scan_timeout_s)) || !scan_client_.call(t))
      throw Error(s_.scan_service, "the scan service did not answer");
    if (!t.response.success) throw Error(s_.scan_service, "scan refused: " + t.response.message);
  }
  sensor_msgs::PointCloud2::ConstPtr cloud;
  {
    std::unique_lock<std::mutex> lock(m_);
    const bool got = cv_.wait_for(lock, std::chrono::duration<double>(s_.scan_timeout_s), [&] {
      return !ros::ok() || (cloud_ && cloud_->header.stamp >= asked);
    });
    if (!got || !ros::ok())
      throw Error(s_.cloud_topic, "no depth image within " + std::to_string(s_.scan_timeout_s) +
                                      " s (~scan_timeout_s)");
    cloud = cloud_;
  }
  // The map's sensor mounting (T_base_sensor) is ~sensor_frame's: the clouds must be in it.
  const std::string& frame = s_.sensor_frame;
  if (!cloud->header.frame_id.empty() && cloud->header.frame_id != frame)
    throw Error(s_.cloud_topic, "the cloud is in frame '" + cloud->header.frame_id +
                                    "', ~sensor_frame is '" + frame + "': set ~sensor_frame");
  Iso3 T_odom_sensor;
  if (s_.odom_topic.empty())
    T_odom_sensor = lookup(s_.odom_frame, frame, cloud->header.stamp);
  else
    T_odom_sensor = to_iso3(odom_pose()) * lookup(s_.base_frame, frame, ros::Time(0));
  DepthImage img =
      rosi_image_from_cloud(from_cloud_msg(*cloud, s_.cloud_topic), scanner_, s_.cloud_topic);
  img.T_world_sensor = to_iso3(map_from_odom()) * T_odom_sensor;
  img.stamp_s = clock_s();
  return img;
}

MoveResult RosRobot::follow(const std::vector<Vec2>& waypoints, double final_yaw) {
  MoveResult total;
  const double t0 = clock_s();
  for (std::size_t i = 1; i < waypoints.size(); ++i) {
    const Vec2 d = (i + 1 < waypoints.size() ? waypoints[i + 1] : waypoints[i]) - waypoints[i - 1];
    const double yaw = i + 1 < waypoints.size() ? std::atan2(d.y(), d.x()) : final_yaw;
    const MoveResult r = go_to({waypoints[i].x(), waypoints[i].y(), yaw});
    total.distance_m += r.distance_m;
    if (!r.ok) {
      total.ok = false, total.collision = r.collision, total.reason = r.reason;
      break;
    }
  }
  if (waypoints.size() <= 1) return turn_to(final_yaw);
  total.duration_s = clock_s() - t0;
  return total;
}

MoveResult RosRobot::turn_to(double yaw) {
  const Pose2 p = odometry();
  return go_to({p.x, p.y, yaw});
}

MoveResult RosRobot::go_to(const Pose2& goal) {
  wait_while_paused();
  if (stopped_) return {false, false, "stopped", 0.0, 0.0};
  if (goal_pub_) {
    geometry_msgs::PoseStamped g;
    g.header.frame_id = s_.map_frame, g.header.stamp = ros::Time::now();
    g.pose = to_pose_msg(goal);
    goal_pub_.publish(g);
  }
  const Pose2 before = odometry();
  const double t0 = clock_s();
  MoveResult r = move_base_ ? go_by_action(goal) : go_by_topic(goal);
  wait_for_fresh_odometry();
  const Pose2 after = odometry();
  r.distance_m = std::hypot(after.x - before.x, after.y - before.y);
  r.duration_s = clock_s() - t0;
  return r;
}

// The goal goes in the odometry frame, by gridnbv's map -> odom as it is now: the base needs no
// TF lookup of a correction that may still be on its way.
MoveResult RosRobot::go_by_action(const Pose2& goal) {
  move_base_msgs::MoveBaseGoal g;
  g.target_pose.header.frame_id = s_.odom_frame;
  g.target_pose.header.stamp = ros::Time::now();
  g.target_pose.pose = to_pose_msg(compose(inverse(map_from_odom()), goal));
  move_base_->sendGoal(g);
  if (!move_base_->waitForResult(ros::Duration(s_.move_timeout_s))) {
    move_base_->cancelGoal();
    return {false, false, "move_base did not finish within ~move_timeout_s", 0.0, 0.0};
  }
  const actionlib::SimpleClientGoalState st = move_base_->getState();
  if (st == actionlib::SimpleClientGoalState::SUCCEEDED) return {};
  const std::string text = st.getText().empty() ? st.toString() : st.getText();
  // A simulator (and some bases) say "collision" in the result text.
  return {false, text.find("collision") != std::string::npos, "move_base: " + text, 0.0, 0.0};
}

MoveResult RosRobot::go_by_topic(const Pose2& goal) {
  const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(s_.move_timeout_s);
  const double yaw_tol = s_.goal_yaw_tolerance_deg * std::numbers::pi / 180.0;
  while (ros::ok() && !stopped_ && ros::WallTime::now() < until) {
    const Pose2 p = odometry();
    if (std::hypot(p.x - goal.x, p.y - goal.y) <= s_.goal_tolerance_m &&
        std::abs(wrap_angle(p.yaw - goal.yaw)) <= yaw_tol)
      return {};
    ros::WallDuration(0.05).sleep();
  }
  return {false, false, stopped_ ? "stopped" : "the goal was not reached within ~move_timeout_s",
          0.0, 0.0};
}

}  // namespace gridnbv::ros1
