// gridnbv_node: the explorer on a ROS 1 robot (docs/ros.md). Depth images in (PointCloud2 + TF),
// next views out (move_base goals and PoseStamped), the mission's map, layers, path, markers,
// model and status published as it runs; ~start, ~pause and ~stop services (std_srvs/Trigger).
#include <ros/ros.h>
#include <std_srvs/Trigger.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <filesystem>

#include "gridnbv/core/error.hpp"
#include "gridnbv/grid/ros_map.hpp"
#include "gridnbv/io/cloud_io.hpp"
#include "gridnbv/io/poses_file.hpp"
#include "gridnbv/mission/model_file.hpp"
#include "gridnbv_ros/conversions.hpp"
#include "gridnbv_ros/mission_publisher.hpp"
#include "gridnbv_ros/params.hpp"
#include "gridnbv_ros/ros_robot.hpp"

namespace gridnbv::ros1 {
namespace {

std::atomic<bool> g_signal{false};
void on_signal(int) { g_signal = true; }

RosRobotSettings robot_params(const ros::NodeHandle& p) {
  RosRobotSettings s;
  s.cloud_topic = param(p, "cloud_topic", s.cloud_topic);
  s.scan_service = param(p, "scan_service", s.scan_service);
  s.map_frame = param(p, "map_frame", s.map_frame);
  s.odom_frame = param(p, "odom_frame", s.odom_frame);
  s.base_frame = param(p, "base_frame", s.base_frame);
  s.sensor_frame = param(p, "sensor_frame", s.sensor_frame);
  s.odom_topic = param(p, "odom_topic", s.odom_topic);
  s.move_base_action = param(p, "move_base_action", s.move_base_action);
  s.goal_topic = param(p, "goal_topic", s.goal_topic);
  s.scan_timeout_s = param(p, "scan_timeout_s", s.scan_timeout_s);
  s.move_timeout_s = param(p, "move_timeout_s", s.move_timeout_s);
  s.tf_timeout_s = param(p, "tf_timeout_s", s.tf_timeout_s);
  s.goal_tolerance_m = param(p, "goal_tolerance_m", s.goal_tolerance_m);
  s.goal_yaw_tolerance_deg = param(p, "goal_yaw_tolerance_deg", s.goal_yaw_tolerance_deg);
  return s;
}

// The mission's files in ~out: map.yaml + map.pgm, trajectory.tum (every image's final pose) and
// model.ply (every returned point by its image's final pose).
void write_outputs(const std::string& dir, const Explorer& ex, const ExplorationResult& r,
                   const Config& c, bool raw_model) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw Error(dir, "cannot create folder: " + ec.message());
  write_ros_map(ex.map().grid(), dir + "/map.yaml");
  std::vector<Iso3> poses;
  for (const Pose2& p : r.final_poses.empty() ? r.trajectory : r.final_poses)
    poses.push_back(to_iso3(p));
  write_poses_tum(dir + "/trajectory.tum", r.trajectory_t, poses,
                  "gridnbv_node: the robot base (map frame) at every depth image, final poses");
  write_model_ply(dir + "/model.ply", ex.map().world_model(), c.evaluation.merge_resolution_m,
                  raw_model);
}

class Node {
 public:
  Node(ros::NodeHandle& nh, ros::NodeHandle& pnh)
      : c_(config_param(pnh)),
        robot_settings_(robot_params(pnh)),
        pub_(pnh, {robot_settings_.map_frame, param(pnh, "model_voxel_m", 0.05)}, c_.doors) {
    autostart_ = param(pnh, "autostart", true);
    out_ = param<std::string>(pnh, "out", "");
    raw_model_ = param(pnh, "raw_model", false);
    start_srv_ = pnh.advertiseService("start", &Node::on_start, this);
    pause_srv_ = pnh.advertiseService("pause", &Node::on_pause, this);
    stop_srv_ = pnh.advertiseService("stop", &Node::on_stop, this);
    robot_ = std::make_unique<RosRobot>(nh, robot_settings_, c_.scanner);
    tf_timer_ = nh.createWallTimer(ros::WallDuration(0.05), [this](const ros::WallTimerEvent&) {
      robot_->broadcast_map_odom();
    });
    watch_ = nh.createWallTimer(ros::WallDuration(0.1), [this](const ros::WallTimerEvent&) {
      if (g_signal && !stop_) request_stop();
    });
  }

  // Returns the process's exit status: 0 finished, 2 not finished, 3 stopped.
  int run() {
    MissionStatus st;
    pub_.status(st);
    while (!autostart_ && !started_ && !stop_ && ros::ok()) ros::WallDuration(0.1).sleep();
    if (stop_ || !ros::ok()) return 3;
    st.state = "running";
    pub_.status(st);
    Explorer ex(*robot_, c_.exploration());
    ex.stop_when(&stop_);
    const ExplorationResult r = ex.run([&](const StepView& v) {
      pub_.step(v, robot_->clock_s());
      last_mode_ = v.mode_name;
    });
    pub_.finish(ex.map(), r);
    st.state = r.interrupted ? "stopped" : r.finished ? "finished" : "ended";
    st.mode = last_mode_, st.scans = r.scans, st.finished = r.finished;
    st.reason = r.finish_reason, st.path_m = r.path_length_m, st.mission_time_s = r.mission_time_s;
    st.explored_m2 = ex.map().grid().explored_m2();
    if (!out_.empty()) write_outputs(out_, ex, r, c_, raw_model_);
    pub_.status(st);
    ROS_INFO("gridnbv: %s (%s): %d images, %.1f m, %.0f m2 explored", st.state.c_str(),
             st.reason.c_str(), st.scans, st.path_m, st.explored_m2);
    return r.interrupted ? 3 : r.finished ? 0 : 2;
  }

  void failed(const std::string& why) {
    MissionStatus st;
    st.state = "failed", st.reason = why, st.mode = last_mode_;
    pub_.status(st);
  }

 private:
  void request_stop() {
    stop_ = true;
    robot_->stop();
  }
  bool on_start(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
    started_ = true;
    robot_->set_paused(false);
    res.success = true;
    res.message = "running";
    return true;
  }
  bool on_pause(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
    robot_->set_paused(true);
    res.success = true;
    res.message = "pausing at the robot's next command";
    return true;
  }
  bool on_stop(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
    request_stop();
    res.success = true;
    res.message = "stopping after the current depth image";
    return true;
  }

  Config c_;
  RosRobotSettings robot_settings_;
  MissionPublisher pub_;
  std::unique_ptr<RosRobot> robot_;
  ros::ServiceServer start_srv_, pause_srv_, stop_srv_;
  ros::WallTimer tf_timer_, watch_;
  std::atomic<bool> stop_{false}, started_{false};
  bool autostart_ = true, raw_model_ = false;
  std::string out_, last_mode_;
};

int run(int argc, char** argv) {
  ros::init(argc, argv, "gridnbv", ros::init_options::NoSigintHandler);
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  ros::NodeHandle nh, pnh("~");
  ros::AsyncSpinner spinner(3);
  spinner.start();
  const bool exit_when_done = param(pnh, "exit_when_done", false);
  std::unique_ptr<Node> node;
  int status = 1;
  try {
    node = std::make_unique<Node>(nh, pnh);
    status = node->run();
  } catch (const std::exception& e) {
    ROS_ERROR("gridnbv: %s", e.what());  // one line on stderr, and in /rosout
    if (node) node->failed(e.what());
    status = 1;
  }
  // The latched topics stay up for RViz and the caller until Ctrl-C, unless ~exit_when_done; an
  // error ends the node at once (roslaunch's required="true" sees it).
  while (!exit_when_done && status != 1 && !g_signal && ros::ok()) ros::WallDuration(0.1).sleep();
  ros::shutdown();
  return status;
}

}  // namespace
}  // namespace gridnbv::ros1

int main(int argc, char** argv) {
  try {
    return gridnbv::ros1::run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gridnbv_node: %s\n", e.what());
    return 1;
  }
}
