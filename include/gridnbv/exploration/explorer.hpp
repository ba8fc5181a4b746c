#pragma once
#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "gridnbv/exploration/exploration_result.hpp"
#include "gridnbv/exploration/exploration_settings.hpp"
#include "gridnbv/exploration/pose_tracker.hpp"
#include "gridnbv/exploration/robot.hpp"
#include "gridnbv/mapping/map_model.hpp"
#include "gridnbv/planning/planner.hpp"

namespace gridnbv {

struct DoorOption;

// The modes of the exploration strategy of Sec. IV (Fig. 5); kPlanner is the single mode of a
// planner that runs its own loop (the baselines, issue 8), named by the planner.
enum class Mode {
  kMakeFirstScan,
  kFastRoomScan,
  kExploreRoom,
  kExploreFloor,
  kFindNewRoom,
  kFinished,
  kPlanner
};
inline std::span<const EnumName<Mode>> names_of(Mode) {
  static constexpr EnumName<Mode> kNames[] = {{Mode::kMakeFirstScan, "MakeFirstScan"},
                                              {Mode::kFastRoomScan, "FastRoomScan"},
                                              {Mode::kExploreRoom, "ExploreRoom"},
                                              {Mode::kExploreFloor, "ExploreFloor"},
                                              {Mode::kFindNewRoom, "FindNewRoom"},
                                              {Mode::kFinished, "Finished"},
                                              {Mode::kPlanner, "Planner"}};
  return kNames;
}
inline const char* to_string(Mode m) { return enum_name(m); }

// After every depth image: the map, the new image (world frame, by the pose estimate), the view
// that led there (may be null), and the result so far.
struct StepView {
  int step;
  Mode mode;
  const char* mode_name;  // to_string(mode), or the planner's name for its own mode
  const MapModel& map;
  const PointCloud& new_points;
  const ViewPlan* decision;
  const ExplorationResult& so_far;
  Pose2 pose;
  const NavGrid& grid() const { return map.grid(); }
};

// The exploring robot's mission: depth images taken, registered and mapped, the next view chosen
// by a planner and driven to, room by room (Sec. IV) or in the planner's own loop, until nothing
// is left to explore. It drives any Robot, a real one or a simulator.
class Explorer {
 public:
  using StepCallback = std::function<void(const StepView&)>;
  // Throws Error for impossible settings, or ground-truth poses on a robot without them.
  Explorer(Robot& robot, const ExplorationSettings& settings);
  ~Explorer();
  // Registration reads images back from this explorer's map: it stays where it was built.
  Explorer(const Explorer&) = delete;
  Explorer& operator=(const Explorer&) = delete;
  // The whole mission (once); `on_scan` is called after every depth image.
  ExplorationResult run(const StepCallback& on_scan = {});
  const MapModel& map() const { return map_; }
  // Once `flag` turns true (a signal handler may set it) the mission ends after the depth image
  // being taken: the result is then not finished, its reason "interrupted".
  void stop_when(const std::atomic<bool>* flag) { stop_ = flag; }
  // Every image's no-returns are kept for an OctoMap of the mission
  // (MapModel::volume_of_images); call before run.
  void keep_no_returns() { map_.keep_no_returns(); }

  const NavGrid& grid() const { return map_.grid(); }

 private:
  const char* label(Mode mode) const;
  void event(Mode mode, EventType type, const std::string& detail);
  void end_by_failed_move();  // ends the mission by the last failed move's reason
  // Images and moves.
  double scan(Mode mode, const ViewPlan* plan = nullptr);
  void log_scan(Mode mode, const DepthImage& img, const Pose2& est, double gain_m2);
  double look_back(Mode mode, double drift_m, const Pose2& est);
  // kBlocked: the safety stop held the robot short of an obstacle and it took a new image (the
  // caller plans again); kFailed: the move failed (failed_move_ says why).
  enum class Drive { kArrived, kBlocked, kFailed };
  Drive drive(const std::vector<Vec2>& waypoints, double heading, Mode mode);
  void keep_safety_returns(const PointCloud& sensor_cloud, const Pose2& est);
  std::optional<Drive> leg_blocked(const std::vector<Vec2>& leg, Mode mode);  // nullopt: clear
  void give_up_blocked(const ViewPlan& view, Mode mode);
  bool go(const std::vector<Vec2>& pts, double yaw, Mode mode);
  bool follow(const std::vector<Vec2>& pts, double yaw, Mode mode);
  // Sec. IV, room by room (explorer_rooms.cpp).
  void run_rooms();
  void fast_room_scan(bool first_taken);
  void type_region(RegionRecord& rec);
  bool type_by_shape(RegionRecord& rec);
  bool fresh_spot(const Eigen::Vector2i& cell) const;
  struct RegionDecision {
    RegionMap regions;
    ViewPlan view;
  };
  RegionDecision decide_in_region();
  bool back_to_unfinished_region(const RegionMap& regions, ViewPlan& d);
  bool find_new_room();
  enum class DoorAttempt { kCrossed, kFailed, kStopped };  // kStopped: a collision ends it
  DoorAttempt through_door(const DoorOption& o);
  // A planner's own loop.
  void run_views();
  void conclude();

  Robot& robot_;
  const std::atomic<bool>* stop_ = nullptr;
  ExplorationSettings s_;
  std::unique_ptr<Planner> planner_;
  PoseTracker pose_;
  MapModel map_;
  ExplorationResult r_;
  StepCallback on_scan_;
  int step_ = 0;
  std::string failed_move_;    // the last move that failed, as a finish reason
  double since_scan_m_ = 0.0;  // driven since the last image
  bool looking_back_ =
      false;           // taking the image turned around (ExplorerSettings::look_back_drift_m)
  int stall_all_ = 0;  // views and ring images in a row, anywhere, adding less than min_gain_m2
  bool on_the_way_ = false;       // the scan being taken cuts a drive (not a view)
  struct Safety {                 // safety.hpp: the latest image's obstacle returns
    std::vector<Vec2> obstacles;  // in the base frame at that image
    // Earlier images' returns behind the latest one (its blind half: RoSi sees ahead of its
    // heading only), in the frame of the pose estimates, within kBehindKeep_m of it.
    std::vector<Vec2> behind;
    static constexpr double kBehindKeep_m = 3.0;
    Pose2 at;  // the pose estimate of that image
    bool valid = false;
    int blocked_in_a_row = 0;  // stops since the robot last arrived where it drove to
    std::string last;          // the last stop, for the events
  } safety_;
  struct Rooms {                            // Sec. IV's state
    RegionType region = RegionType::kRoom;  // the type of the region being explored
    int stall = 0;                          // its views in a row adding little
    std::vector<Vec2> crossed_doors, failed_doors;
    std::vector<Vec2> blocked_views;       // given up after safety stops (no view near them again)
    std::vector<double> no_return_shares;  // of the images since the ring began
  } rooms_;
};

}  // namespace gridnbv
