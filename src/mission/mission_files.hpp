#pragma once
// The files every mission writes, simulated or replayed (docs/exploration.md, "Outputs").
#include <optional>
#include <string>

#include "gridnbv/config/config.hpp"
#include "gridnbv/exploration/explorer.hpp"
#include "gridnbv/io/cloud_io.hpp"
#include "gridnbv/mission/simulated_mission.hpp"
#include "gridnbv/render/mission_viewer.hpp"
#include "gridnbv/render/step_images.hpp"

namespace gridnbv {

struct MissionFiles {
  bool octomap = false;      // octomap.bt
  bool save_images = false;  // images/NNN.pcd and images/sensor_poses.tum
  NoReturns no_returns = NoReturns::kFlag;
  bool raw_model = false;  // model.ply: every return, not the merged model
};

// model.ply (write_model_ply; `each_merged_slab` sees the merged model), map.yaml + map.pgm,
// grid.gnbv, trajectory.csv, trajectory.tum (and trajectory_truth.tum where the robot knew the
// truth), events.jsonl, and what `f` asks for.
void write_mission_files(const Explorer& ex, const ExplorationResult& x, const Config& c,
                         const std::string& dir, const MissionFiles& f,
                         const MergedSlabFn& each_merged_slab = {});

// The final grid cut into regions (regions.png/.json, aligned with map.pgm) and, where a world is
// given and knows its rooms and doors, compared with them.
MissionRegions segment_final_grid(const NavGrid& g, const World* w, const Config& c,
                                  const std::string& dir);

// What a mission shows of every step, as it asks: steps/NNN.png and explore.gif (`images`), and
// the replay viewer, viewer/ (`viewer`; MissionViewer).
class MissionSteps {
 public:
  // `warn` hears why a viewer that was asked for is not written (a build without it).
  MissionSteps(const std::string& dir, const Config& c, bool images, bool viewer,
               const std::function<void(const std::string&)>& warn);
  void add(const StepView& v, const StepFigures& f);
  // The merged model as model.ply is written (for the viewer's 3D view).
  void add_model(const PointCloud& slab, std::span<const std::uint32_t> first_image,
                 std::span<const float> signed_m);
  void finish_animation() { images_.write_animation(); }
  void finish_viewer(const Explorer& ex, const ExplorationResult& x, const std::string& world_name,
                     const Config& c);

 private:
  bool images_on_;
  DoorSettings doors_;
  StepImages images_;
  std::optional<MissionViewer> viewer_;
};

}  // namespace gridnbv
