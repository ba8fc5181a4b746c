#pragma once
#include <functional>
#include <string>
#include <vector>

#include "gridnbv/config/config.hpp"
#include "gridnbv/exploration/explorer_settings.hpp"
#include "gridnbv/exploration/robot.hpp"
#include "gridnbv/planning/volumetric.hpp"
#include "gridnbv/registration/localizer.hpp"

namespace gridnbv {

// The exploration strategy of Sec. IV (Fig. 5) as a state machine; kFrontier and kVolumetric are
// the baseline planners' single mode (issue 8).
enum class Mode {
  kMakeFirstScan,
  kFastRoomScan,
  kExploreRoom,
  kExploreFloor,
  kFindNewRoom,
  kFinished,
  kFrontier,
  kVolumetric
};
const char* to_string(Mode m);

struct MissionEvent {
  int step = 0;
  double time_s = 0.0;
  std::string mode;
  std::string type;    // scan, move, decision, region, door, collision, finish, ...
  std::string detail;  // human-readable
};

struct RegionRecord {
  RegionType type = RegionType::kRoom;
  Vec2 spot = Vec2::Zero();
  double no_return_share = 0.0;
  int scans = 0;
  double area_m2 = 0.0;  // at the end: the explored region (walls and doors bound it) holding spot
};

struct ModeSpan {
  std::string mode;
  int scans = 0;
};

// What the mission leaves behind for every remaining frontier or door, so "done" is explained.
struct Leftover {
  std::string what;    // "door at (x, y)" or "frontier at (x, y), A m2"
  std::string reason;  // explored, unreachable, behind a step, no worthwhile view, ...
};

struct MissionResult {
  bool finished = false;
  std::string finish_reason;
  std::vector<ModeSpan> modes;
  int scans = 0;
  double path_length_m = 0.0;
  double mission_time_s = 0.0;
  double compute_s = 0.0;
  int collisions = 0;
  int doors_found = 0;
  std::vector<RegionRecord> regions;
  std::vector<Leftover> leftovers;
  std::vector<MissionEvent> events;
  std::vector<Pose2> trajectory;  // the estimate at every scan, when it was taken
  std::vector<double> trajectory_t;
  std::vector<Pose2> final_poses;  // every scan's pose at the end (after the last graph update)
  std::vector<Pose2> truth;        // every scan's true pose (simulation only; else empty)
  LocalizerStats localization;     // registration statistics (pose_source registration)
  int map_rebuilds = 0;
  int decisions = 0;  // next-view decisions taken (each a rating of the candidates)
  double planning_s =
      0.0;  // compute spent deciding (rating, frontier search, door search), not driving or mapping
};

// After every depth image: the grid, the new image (world frame, by the pose estimate), the
// decision that led there (may be null), and the result so far.
struct StepView {
  int step;
  Mode mode;
  const NavGrid& grid;
  const PointCloud& new_points;
  const NbvDecision* decision;
  const MissionResult& so_far;
  Pose2 pose;
};

class Explorer {
 public:
  // Settings from config.explorer (and grid, doors, regions, planner).
  Explorer(Robot& robot, const Config& config);
  MissionResult run(const std::function<void(const StepView&)>& on_scan = {});
  const NavGrid& grid() const { return grid_; }
  // Every depth image's returns in the world frame, by the final poses.
  std::vector<PointCloud> clouds() const;

 private:
  Pose2 estimate() const;
  double scan(Mode mode, const NbvDecision* d, const std::function<void(const StepView&)>& cb);
  void event(Mode mode, const std::string& type, const std::string& detail);
  bool drive(const std::vector<Vec2>& waypoints, double heading, Mode mode,
             const std::function<void(const StepView&)>& cb);
  void fast_room_scan(bool first_taken, const std::function<void(const StepView&)>& cb);
  bool find_new_room(const std::function<void(const StepView&)>& cb);
  void explain_leftovers();
  void rebuild_grid();
  void run_strand(const std::function<void(const StepView&)>& cb);
  void run_frontier(const std::function<void(const StepView&)>& cb);
  void run_volumetric(const std::function<void(const StepView&)>& cb);

  Robot& robot_;
  Config c_;
  ExplorerSettings s_;
  NavGrid grid_;
  std::vector<PointCloud> sensor_clouds_;          // returns, sensor frame
  std::vector<std::vector<Vec2>> crossings_base_;  // no-return floor crossings, base frame
  std::vector<Pose2> poses_;                       // per image, the current estimate
  std::vector<Vec2> unseen_marks_;                 // re-applied when the grid is rebuilt
  PointCloud last_world_;
  std::unique_ptr<ScanLocalizer> localizer_;
  std::unique_ptr<VolumetricMap> volume_;  // planner volumetric only
  std::vector<PointCloud> sensor_misses_;  // its no-returns, sensor frame (for rebuilds)
  MissionResult r_;
  int step_ = 0;
  double since_scan_m_ = 0.0;
  bool looking_back_ =
      false;  // taking the image turned around (ExplorerSettings::look_back_drift_m)
  int stall_all_ =
      0;  // depth images in a row, of any kind and anywhere, adding less than min_gain_m2
  RegionType region_ = RegionType::kRoom;
  std::vector<Vec2> crossed_doors_;
  std::vector<Vec2> failed_doors_;
  std::vector<double> last_no_return_;  // no-return shares of the images of the current ring
};

}  // namespace gridnbv
