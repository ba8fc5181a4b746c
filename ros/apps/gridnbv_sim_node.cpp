// gridnbv_sim_node: gridnbv's SimulatedRobot served over ROS 1 as a real robot would be
// (docs/ros.md): the RoSi's depth images on ~cloud_topic (asked for by the std_srvs/Trigger
// ~scan_service), TF odom -> base_link -> sensor, a move_base action server that drives the
// simulated robot, and the ground truth for tests (~truth: geometry_msgs/PoseStamped, ~status: JSON
// with the collisions).
#include <actionlib/server/simple_action_server.h>
#include <geometry_msgs/PoseStamped.h>
#include <move_base_msgs/MoveBaseAction.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <std_msgs/String.h>
#include <std_srvs/Trigger.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_broadcaster.h>
#include <tf2_ros/transform_listener.h>

#include <cstdio>
#include <mutex>
#include <nlohmann/json.hpp>

#include "gridnbv/core/error.hpp"
#include "gridnbv/sim/simulated_robot.hpp"
#include "gridnbv/sim/start_poses.hpp"
#include "gridnbv/world/load.hpp"
#include "gridnbv/world/ray_caster.hpp"
#include "gridnbv_ros/conversions.hpp"
#include "gridnbv_ros/params.hpp"

namespace gridnbv::ros1 {
namespace {

using MoveBaseServer = actionlib::SimpleActionServer<move_base_msgs::MoveBaseAction>;

struct Frames {
  std::string map, odom, base, sensor;
};

class SimNode {
 public:
  SimNode(ros::NodeHandle& nh, ros::NodeHandle& pnh, const Config& c, const World& w,
          const RayCaster& rc, const RosiScanner& sc, const Pose2& start)
      : nh_(nh),
        scanner_(sc),
        robot_(w, rc, sc, start, c.sim),
        listener_(tf_),
        f_{param<std::string>(pnh, "map_frame", "map"),
           param<std::string>(pnh, "odom_frame", "odom"),
           param<std::string>(pnh, "base_frame", "base_link"),
           param<std::string>(pnh, "sensor_frame", "sensor")} {
    cloud_ = nh.advertise<sensor_msgs::PointCloud2>(
        param<std::string>(pnh, "cloud_topic", "rosi/points"), 2);
    odom_ = nh.advertise<nav_msgs::Odometry>(param<std::string>(pnh, "odom_topic", "odom"), 10);
    truth_ = pnh.advertise<geometry_msgs::PoseStamped>("truth", 10, true);
    status_ = pnh.advertise<std_msgs::String>("status", 10, true);
    scan_ = nh.advertiseService(param<std::string>(pnh, "scan_service", "rosi/scan"),
                                &SimNode::on_scan, this);
    geometry_msgs::TransformStamped mount;
    mount.header.stamp = ros::Time::now();
    mount.header.frame_id = f_.base, mount.child_frame_id = f_.sensor;
    mount.transform = to_transform_msg(sc.settings().T_base_sensor());
    static_tf_.sendTransform(mount);
    timer_ = nh.createWallTimer(ros::WallDuration(0.05), [this](const ros::WallTimerEvent&) {
      std::lock_guard<std::mutex> lock(m_);
      publish_pose(ros::Time::now());
    });
    // A scanner that runs on its own (a RoSi rotating all the time): an image every period.
    const double period = param(pnh, "scan_period_s", 0.0);
    if (period > 0)
      scan_timer_ =
          nh.createWallTimer(ros::WallDuration(period), [this](const ros::WallTimerEvent&) {
            std::lock_guard<std::mutex> lock(m_);
            publish_image();
          });
    server_ = std::make_unique<MoveBaseServer>(
        nh, param<std::string>(pnh, "move_base_action", "move_base"),
        [this](const move_base_msgs::MoveBaseGoalConstPtr& g) { on_goal(*g); }, false);
    server_->start();
    // A base without move_base: goals as geometry_msgs/PoseStamped, driven without an answer.
    const std::string goal_topic = param<std::string>(pnh, "goal_topic", "");
    if (!goal_topic.empty())
      goal_sub_ = nh.subscribe<geometry_msgs::PoseStamped>(
          goal_topic, 10, [this](const geometry_msgs::PoseStamped::ConstPtr& g) { drive(*g); });
    std::lock_guard<std::mutex> lock(m_);
    publish_pose(ros::Time::now());
    publish_status();
  }

 private:
  // odom -> base_link: the simulated odometry (its frame is the world's at the start).
  void publish_pose(const ros::Time& t) {
    geometry_msgs::TransformStamped tf;
    tf.header.stamp = t;
    tf.header.frame_id = f_.odom, tf.child_frame_id = f_.base;
    tf.transform = to_transform_msg(to_iso3(robot_.odometry()));
    tf_out_.sendTransform(tf);
    nav_msgs::Odometry o;
    o.header = tf.header, o.child_frame_id = f_.base;
    o.pose.pose = to_pose_msg(robot_.odometry());
    odom_.publish(o);
  }

  void publish_status() {
    geometry_msgs::PoseStamped p;
    p.header.stamp = ros::Time::now(), p.header.frame_id = "world";
    p.pose = to_pose_msg(*robot_.ground_truth());
    truth_.publish(p);
    const Pose2 t = *robot_.ground_truth();
    std_msgs::String s;
    s.data = nlohmann::json{{"images", images_},
                            {"collisions", collisions_},
                            {"distance_m", distance_m_},
                            {"clock_s", robot_.clock_s()},
                            {"truth", {t.x, t.y, t.yaw}}}
                 .dump();
    status_.publish(s);
  }

  bool on_scan(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
    std::lock_guard<std::mutex> lock(m_);
    publish_image();
    res.success = true;
    res.message = "depth image " + std::to_string(images_);
    return true;
  }

  void publish_image() {
    const DepthImage img = robot_.take_depth_image();
    std_msgs::Header h;
    h.stamp = ros::Time::now(), h.frame_id = f_.sensor;
    publish_pose(h.stamp);
    cloud_.publish(to_cloud_msg(img.cloud, h, img.lines));
    ++images_;
    publish_status();
  }

  void on_goal(const move_base_msgs::MoveBaseGoal& g) {
    const MoveResult r = drive(g.target_pose);
    if (r.ok)
      server_->setSucceeded();
    else
      server_->setAborted({}, (r.collision ? "collision: " : "") + r.reason);
  }

  // The goal in the odometry frame (through gridnbv's map -> odom), driven at once.
  MoveResult drive(const geometry_msgs::PoseStamped& target) {
    Iso3 T_odom_goal;
    try {
      const std::string& frame = target.header.frame_id;
      const Iso3 T_odom_frame =
          frame.empty() || frame == f_.odom
              ? Iso3::Identity()
              : to_iso3(tf_.lookupTransform(f_.odom, frame, ros::Time(0), ros::Duration(2.0))
                            .transform);
      T_odom_goal = T_odom_frame * to_iso3(target.pose);
    } catch (const std::exception& e) {
      return {false, false, std::string("no transform to the goal's frame: ") + e.what(), 0.0, 0.0};
    }
    std::lock_guard<std::mutex> lock(m_);
    const Pose2 goal = pose2_of(T_odom_goal);
    const Pose2 at = robot_.odometry();
    const MoveResult r = robot_.follow({Vec2(at.x, at.y), Vec2(goal.x, goal.y)}, goal.yaw);
    distance_m_ += r.distance_m;
    collisions_ += r.collision ? 1 : 0;
    publish_pose(ros::Time::now());
    publish_status();
    return r;
  }

  ros::NodeHandle& nh_;
  const RosiScanner& scanner_;
  SimulatedRobot robot_;
  std::mutex m_;
  tf2_ros::Buffer tf_;
  tf2_ros::TransformListener listener_;
  tf2_ros::TransformBroadcaster tf_out_;
  tf2_ros::StaticTransformBroadcaster static_tf_;
  Frames f_;
  ros::Publisher cloud_, odom_, truth_, status_;
  ros::Subscriber goal_sub_;
  ros::ServiceServer scan_;
  ros::WallTimer timer_, scan_timer_;
  std::unique_ptr<MoveBaseServer> server_;
  int images_ = 0, collisions_ = 0;
  double distance_m_ = 0.0;
};

int run(int argc, char** argv) {
  ros::init(argc, argv, "gridnbv_sim");
  ros::NodeHandle nh, pnh("~");
  const Config c = config_param(pnh);
  const std::string world = param<std::string>(pnh, "world", "builtin:lab");
  Config cs = c;
  cs.sim.seed = static_cast<std::uint64_t>(param<int>(pnh, "seed", 1));
  const World w = load_world(world, c.world_load());
  const RayCaster rc(w.mesh);
  const auto start = interior_start(w, rc);
  if (!start) throw Error(world, "the world has no start pose and no enclosed floor to start on");
  const RosiScanner scanner(c.scanner);
  SimNode node(nh, pnh, cs, w, rc, scanner, *start);
  ROS_INFO("gridnbv_sim: %s, start (%.2f, %.2f, %.0f deg)", w.name.c_str(), start->x, start->y,
           start->yaw * 180.0 / 3.141592653589793);
  ros::AsyncSpinner spinner(2);
  spinner.start();
  ros::waitForShutdown();
  return 0;
}

}  // namespace
}  // namespace gridnbv::ros1

int main(int argc, char** argv) {
  try {
    return gridnbv::ros1::run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gridnbv_sim_node: %s\n", e.what());
    return 1;
  }
}
