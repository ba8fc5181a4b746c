#pragma once
// `gridnbv explore --replay`: the explorer run on a recorded mission (docs/ros.md, "Replay").
#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "gridnbv/config/config.hpp"
#include "gridnbv/exploration/explorer.hpp"
#include "gridnbv/exploration/log_robot.hpp"
#include "gridnbv/io/cloud_io.hpp"
#include "gridnbv/mission/mission_folder.hpp"
#include "gridnbv/mission/simulated_mission.hpp"

namespace gridnbv {

struct ReplayOptions {
  std::string source;        // what is replayed (a bag), as summary.json names it
  std::size_t recorded = 0;  // depth images the recording holds (0: not known)
  std::string out_dir = "out/replay";
  bool images = true;        // steps/*.png and explore.gif
  bool octomap = false;      // octomap.bt
  bool save_images = false;  // images/NNN.pcd
  NoReturns no_returns = NoReturns::kFlag;
  bool raw_model = false;  // as MissionOptions::raw_model
  bool viewer = true;      // as MissionOptions::viewer
  FolderUse folder = FolderUse::kNew;
  const std::atomic<bool>* stop = nullptr;  // as MissionOptions::stop
};

// Where the explorer wanted to go and where the recording went: for every image the explorer had
// decided a view for, the view against the pose (as estimated) the recorded image was taken from.
struct ViewOffset {
  int scan = 0;
  Pose2 view;      // the explorer's chosen view
  Pose2 recorded;  // the estimate of the image the recording took next
  double distance_m = 0.0, heading_deg = 0.0;
};

// The offsets in figures: how many, their median and largest distance, the share within 0.5 m.
struct ViewOffsetStats {
  std::size_t views = 0;
  double median_m = 0.0, max_m = 0.0, within_0_5_m = 0.0;
};
ViewOffsetStats view_offset_stats(const std::vector<ViewOffset>& offsets);

struct ReplayReport {
  std::string source;
  std::size_t recorded = 0;
  PlannerKind planner = PlannerKind::kStrand;
  PoseSource pose_source = PoseSource::kRegistration;
  ExplorationResult exploration;
  std::vector<ViewOffset> view_offsets;
  double explored_m2 = 0.0;  // of the final grid
  std::size_t doors_found = 0;
  MissionRegions map_regions;
  std::string config_yaml;
};

// Runs the explorer with `config` on `robot`'s recording to its end (or until the explorer
// finishes first, or `stop`) and writes what a simulated mission writes that needs no ground
// truth: summary.json (its replay section: images replayed and left, the view offsets),
// model.ply, map.yaml/.pgm, grid.gnbv, regions.*, trajectory.csv/.tum, events.jsonl, steps/ and
// explore.gif (images), octomap.bt, images/. `progress` is called after every depth image.
// Throws Error for a pose source the recording cannot give (ground_truth) or a folder it cannot
// write.
ReplayReport run_replay_mission(LogRobot& robot, const ReplayOptions& options, const Config& config,
                                const std::function<void(const StepView&)>& progress = {});

}  // namespace gridnbv
