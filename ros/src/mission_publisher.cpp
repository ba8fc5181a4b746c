#include "gridnbv_ros/mission_publisher.hpp"

#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Path.h>
#include <sensor_msgs/PointCloud2.h>
#include <std_msgs/String.h>
#include <visualization_msgs/MarkerArray.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "gridnbv/grid/regions.hpp"
#include "gridnbv/planning/frontier.hpp"
#include "gridnbv_ros/conversions.hpp"

namespace gridnbv::ros1 {

namespace {

using visualization_msgs::Marker;

Marker marker(const std::string& ns, int id, int type, const std_msgs::Header& h) {
  Marker m;
  m.header = h, m.ns = ns, m.id = id, m.type = type, m.action = Marker::ADD;
  m.pose.orientation.w = 1.0;
  m.scale.x = m.scale.y = m.scale.z = 0.1;
  m.color.a = 1.0;
  return m;
}

void rgb(Marker& m, double r, double g, double b) { m.color.r = r, m.color.g = g, m.color.b = b; }

geometry_msgs::Point point(const Vec2& p, double z) {
  geometry_msgs::Point q;
  q.x = p.x(), q.y = p.y(), q.z = z;
  return q;
}

// The label of each region: the type of the explorer's region record standing in it (Sec. IV:
// room or floor), else "region".
std::string region_label(const RegionMap& rm, const Region& r,
                         const std::vector<RegionRecord>& records) {
  for (const auto& rec : records)
    if (rm.at_point(rec.spot) == r.id)
      return std::string(to_string(rec.type)) + " " + std::to_string(r.id);
  return "region " + std::to_string(r.id);
}

}  // namespace

MissionPublisher::MissionPublisher(ros::NodeHandle& nh, const PublisherSettings& s,
                                   const DoorSettings& doors)
    : s_(s), doors_(doors) {
  map_ = nh.advertise<nav_msgs::OccupancyGrid>("map", 1, true);
  path_ = nh.advertise<nav_msgs::Path>("path", 1, true);
  markers_ = nh.advertise<visualization_msgs::MarkerArray>("markers", 1, true);
  model_ = nh.advertise<sensor_msgs::PointCloud2>("model", 1, true);
  status_ = nh.advertise<std_msgs::String>("status", 10, true);
  const std::pair<GridFlag, const char*> layers[] = {{kExplored, "explored"},
                                                     {kGround, "ground"},
                                                     {kWall, "wall"},
                                                     {kLowObstacle, "low_obstacle"},
                                                     {kHighObstacle, "high_obstacle"},
                                                     {kStep, "step"},
                                                     {kVoid, "void"},
                                                     {kUnseen, "unseen"}};
  for (const auto& [flag, name] : layers)
    layers_.emplace_back(
        flag, nh.advertise<nav_msgs::OccupancyGrid>(std::string("layers/") + name, 1, true));
}

void MissionPublisher::publish_grid(const NavGrid& g, const ros::Time& t) {
  std_msgs::Header h;
  h.frame_id = s_.map_frame, h.stamp = t;
  map_.publish(to_occupancy_msg(g, h));
  for (auto& [flag, pub] : layers_) pub.publish(to_layer_msg(g, flag, h));
}

void MissionPublisher::publish_markers(const StepView& v, const ros::Time& t) {
  std_msgs::Header h;
  h.frame_id = s_.map_frame, h.stamp = t;
  visualization_msgs::MarkerArray a;
  Marker clear;
  clear.action = Marker::DELETEALL;
  a.markers.push_back(clear);
  Marker robot = marker("robot", 0, Marker::ARROW, h);
  robot.pose = to_pose_msg(v.pose, 0.05);
  robot.scale.x = 0.6, robot.scale.y = robot.scale.z = 0.12;
  rgb(robot, 0.1, 0.4, 1.0);
  a.markers.push_back(robot);
  if (v.decision && v.decision->outcome == ViewPlan::Outcome::kView) {
    Marker next = marker("next_view", 0, Marker::ARROW, h);
    next.pose = to_pose_msg(
        Pose2{v.decision->position.x(), v.decision->position.y(), v.decision->heading}, 0.05);
    next.scale.x = 0.8, next.scale.y = next.scale.z = 0.15;
    rgb(next, 1.0, 0.2, 0.8);
    a.markers.push_back(next);
  }
  const NavGrid& g = v.grid();
  const std::vector<GridDoor> doors = find_doors(g, doors_);
  int id = 0;
  for (const auto& d : doors) {
    Marker m = marker("doors", id++, Marker::CUBE, h);
    const Vec2 along(-d.normal.y(), d.normal.x());
    m.pose = to_pose_msg(Pose2{d.center.x(), d.center.y(), std::atan2(along.y(), along.x())}, 1.0);
    m.scale.x = d.width_m, m.scale.y = 0.1, m.scale.z = 2.0;
    rgb(m, 0.1, 0.8, 0.2);
    m.color.a = 0.6;
    a.markers.push_back(m);
  }
  const RegionMap rm = segment_regions(g, doors);
  for (const auto& r : rm.regions) {
    Marker m = marker("regions", r.id, Marker::TEXT_VIEW_FACING, h);
    m.pose.position = point(r.centroid, 1.5);
    m.scale.z = 0.4;
    m.text = region_label(rm, r, v.so_far.regions);
    rgb(m, 1.0, 1.0, 1.0);
    a.markers.push_back(m);
  }
  Marker fr = marker("frontiers", 0, Marker::POINTS, h);
  fr.scale.x = fr.scale.y = static_cast<float>(g.cell_m());
  rgb(fr, 1.0, 0.6, 0.0);
  for (int iy = 0; iy < g.height(); ++iy)
    for (int ix = 0; ix < g.width(); ++ix)
      if (is_frontier_cell(g, ix, iy)) fr.points.push_back(point(g.cell_center(ix, iy), 0.02));
  a.markers.push_back(fr);
  markers_.publish(a);
}

void MissionPublisher::add_points(const PointCloud& world) {
  const double v = s_.model_voxel_m;
  for (std::size_t k = 0; k < world.size(); ++k) {
    if (!world.is_return(k)) continue;
    const Vec3f& p = world.points[k];
    if (v > 0) {
      const auto q = [&](float c) {
        return static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(c / v)) +
                                          (1 << 20)) &
               0x1FFFFF;
      };
      if (!voxels_.insert(q(p.x()) | q(p.y()) << 21 | q(p.z()) << 42).second) continue;
    }
    model_points_.points.push_back(p);
  }
}

void MissionPublisher::publish_model(const ros::Time& t) {
  std_msgs::Header h;
  h.frame_id = s_.map_frame, h.stamp = t;
  model_.publish(to_cloud_msg(model_points_, h));
}

void MissionPublisher::publish_path(const std::vector<Pose2>& poses, const ros::Time& t) {
  nav_msgs::Path p;
  p.header.frame_id = s_.map_frame, p.header.stamp = t;
  for (const auto& q : poses) {
    geometry_msgs::PoseStamped s;
    s.header = p.header;
    s.pose = to_pose_msg(q);
    p.poses.push_back(s);
  }
  path_.publish(p);
}

void MissionPublisher::step(const StepView& v, double mission_time_s) {
  const ros::Time t = ros::Time::now();
  publish_grid(v.grid(), t);
  publish_markers(v, t);
  add_points(v.new_points);
  publish_model(t);
  publish_path(v.so_far.trajectory, t);
  MissionStatus st;
  st.state = "running", st.mode = v.mode_name, st.scans = v.so_far.scans;
  st.explored_m2 = v.grid().explored_m2();
  st.path_m = v.so_far.path_length_m, st.mission_time_s = mission_time_s;
  status(st);
}

void MissionPublisher::finish(const MapModel& map, const ExplorationResult& r) {
  const ros::Time t = ros::Time::now();
  publish_grid(map.grid(), t);
  publish_path(r.final_poses.empty() ? r.trajectory : r.final_poses, t);
  voxels_.clear();
  model_points_ = PointCloud{};
  map.world_model()([&](const PointCloud& c) { add_points(c); });
  publish_model(t);
}

void MissionPublisher::status(const MissionStatus& st) {
  nlohmann::json j = {{"state", st.state},       {"mode", st.mode},
                      {"scans", st.scans},       {"explored_m2", st.explored_m2},
                      {"path_m", st.path_m},     {"mission_time_s", st.mission_time_s},
                      {"finished", st.finished}, {"reason", st.reason}};
  std_msgs::String m;
  m.data = j.dump();
  status_.publish(m);
}

}  // namespace gridnbv::ros1
