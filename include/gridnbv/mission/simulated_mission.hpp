#pragma once
#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "gridnbv/config/config.hpp"
#include "gridnbv/eval/model_error.hpp"
#include "gridnbv/eval/trajectory_error.hpp"
#include "gridnbv/exploration/explorer.hpp"
#include "gridnbv/io/cloud_io.hpp"
#include "gridnbv/mission/mission_folder.hpp"
#include "gridnbv/segmentation/segment.hpp"

namespace gridnbv {

// The main job (`gridnbv explore`, docs/exploration.md): a simulated robot explores a world, and
// the mission is judged against the world's ground truth.
struct MissionOptions {
  std::string world = "builtin:lab";  // a world spec (docs/world-format.md)
  std::optional<Pose2> start;         // default: the world's, or the enclosed spot farthest from
                                      // any surface (interior_start)
  std::string out_dir = "out/explore";
  bool images = true;  // steps/*.png and explore.gif
  // octomap.bt: an OctoMap of every image by its final pose, at volumetric.map.resolution_m.
  bool octomap = false;
  // images/NNN.pcd: every depth image in the world frame by its final pose, VIEWPOINT the
  // sensor's pose, no-returns as `no_returns` says; images/sensor_poses.tum beside them.
  bool save_images = false;
  NoReturns no_returns = NoReturns::kFlag;
  // model.ply: every return (a big file); by default the merged model at
  // evaluation.merge_resolution_m, the set the evaluation judges.
  bool raw_model = false;
  // viewer/: the mission replayed in the browser, step by step (docs/viewer.md).
  bool viewer = true;
  // Called with each of the world loader's warnings (World::warnings) before the mission starts.
  std::function<void(const std::string&)> warn;
  // out_dir must be empty (kNew) or is cleared (kForce); mission_folder.hpp.
  FolderUse folder = FolderUse::kNew;
  // Once it turns true (a signal handler may set it), the mission ends after the current depth
  // image and writes everything: summary.json says interrupted.
  const std::atomic<bool>* stop = nullptr;
  int checkpoint_every = 10;  // images between two writes of checkpoint.json (0: only at the end)
};

// The coverage after a depth image (simulation only: the world's reachable floor and walls).
struct CoveragePoint {
  int scan = 0;
  double time_s = 0.0, path_m = 0.0;
  double floor = 0.0, walls = 0.0;  // shares
};

// The final grid's regions (docs/segmentation.md), and how they compare with the world's rooms
// and doors where it has them.
struct MissionRegions {
  struct Entry {
    int id = 0;
    RegionType type = RegionType::kRoom;
    double area_m2 = 0.0;
    Vec2 centroid_m = Vec2::Zero();
  };
  std::vector<Entry> regions;
  std::size_t doors = 0;
  std::optional<SegmentationScore> rooms;  // against the world's room polygons
  std::optional<DoorScore> door_score;     // against the world's doors, within 0.3 m
};

struct MissionReport {
  std::string world;       // the spec, as given
  int resumed_at = 0;      // images replayed from a checkpoint (resume_simulated_mission)
  std::string world_name;  // the world's own
  std::vector<std::string> world_warnings;
  PlannerKind planner = PlannerKind::kStrand;
  PoseSource pose_source = PoseSource::kRegistration;
  std::uint64_t seed = 1;
  Pose2 start;
  ExplorationResult exploration;
  std::vector<CoveragePoint> coverage_curve;
  double floor_coverage = 0.0, wall_coverage = 0.0;
  double reachable_floor_m2 = 0.0;
  std::size_t wall_samples = 0;
  std::optional<ModelErrorResult> model_error;  // none for an empty model; distances dropped
  EvalSettings evaluation;                      // what the model error was measured with
  TrajectoryError trajectory;                   // final poses against the truth
  std::size_t doors_found = 0;                  // on the final grid
  MissionRegions map_regions;                   // regions.png/.json
  std::string config_yaml;                      // every setting (dump_config), for summary.json
};

// Runs a mission end to end with the settings of `config` (sim.seed the noise's seed) and writes
// its outputs to options.out_dir: summary.json, model.ply, map.yaml/.pgm, grid.gnbv,
// regions.png/.json/_color.png (aligned with map.pgm),
// trajectory.csv, events.jsonl, coverage.png, model_error.png and, with images, steps/*.png and
// explore.gif. `progress` is called after every depth image. Throws Error for a world it cannot
// load, a start inside an obstacle or an output folder it cannot write.
MissionReport run_simulated_mission(
    const MissionOptions& options, const Config& config,
    const std::function<void(const StepView&, const CoveragePoint&)>& progress = {});

// Continues the mission whose checkpoint.json is in `dir` (written every checkpoint_every images
// and when a mission is interrupted). The mission is deterministic in its inputs, settings and
// seed, so it is run again from the checkpoint's world, start and settings; the images up to the
// checkpoint are replayed (each checked against the pose the checkpoint recorded: a different
// build or changed input is an error, not a different mission) without `progress` calls, and the
// mission then goes on. It ends as the uninterrupted mission would have. Throws Error naming the
// checkpoint when there is none, it is malformed, or the mission had finished.
MissionReport resume_simulated_mission(
    const std::string& dir, const std::atomic<bool>* stop = nullptr,
    const std::function<void(const StepView&, const CoveragePoint&)>& progress = {});

}  // namespace gridnbv
