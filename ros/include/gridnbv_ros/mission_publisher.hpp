#pragma once
// What gridnbv_node publishes of a mission (docs/ros.md): the grid as a map and as attribute
// layers, the path, markers (next view, doors, regions with their labels, frontiers), the
// registered model, and a status line.
#include <ros/ros.h>

#include <string>
#include <unordered_set>
#include <vector>

#include "gridnbv/exploration/explorer.hpp"
#include "gridnbv/grid/doors.hpp"

namespace gridnbv::ros1 {

struct PublisherSettings {
  std::string map_frame = "map";
  double model_voxel_m = 0.05;  // the model topic holds one point per voxel (0: every point)
};

// The mission's state for the status topic (std_msgs/String, JSON: docs/ros.md).
struct MissionStatus {
  std::string state = "waiting";  // waiting, running, paused, finished, stopped, failed
  std::string mode;               // Sec. IV's mode, or the planner's
  int scans = 0;
  double explored_m2 = 0.0, path_m = 0.0, mission_time_s = 0.0;
  bool finished = false;
  std::string reason;  // why it ended, or the error
};

class MissionPublisher {
 public:
  MissionPublisher(ros::NodeHandle& nh, const PublisherSettings& s, const DoorSettings& doors);
  // After every depth image (the explorer's step callback).
  void step(const StepView& v, double mission_time_s);
  // The end: the path and the model by every image's final pose.
  void finish(const MapModel& map, const ExplorationResult& r);
  void status(const MissionStatus& st);

 private:
  void publish_grid(const NavGrid& g, const ros::Time& t);
  void publish_markers(const StepView& v, const ros::Time& t);
  void add_points(const PointCloud& world);
  void publish_model(const ros::Time& t);
  void publish_path(const std::vector<Pose2>& poses, const ros::Time& t);

  PublisherSettings s_;
  DoorSettings doors_;
  ros::Publisher map_, path_, markers_, model_, status_;
  std::vector<std::pair<GridFlag, ros::Publisher>> layers_;
  std::unordered_set<std::uint64_t> voxels_;
  PointCloud model_points_;
};

}  // namespace gridnbv::ros1
