#pragma once
// The files every mission writes, simulated or replayed (docs/exploration.md, "Outputs").
#include <string>

#include "gridnbv/config/config.hpp"
#include "gridnbv/exploration/explorer.hpp"
#include "gridnbv/io/cloud_io.hpp"
#include "gridnbv/mission/simulated_mission.hpp"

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
                         const std::function<void(const PointCloud&)>& each_merged_slab = {});

// The final grid cut into regions (regions.png/.json, aligned with map.pgm) and, where a world is
// given and knows its rooms and doors, compared with them.
MissionRegions segment_final_grid(const NavGrid& g, const World* w, const Config& c,
                                  const std::string& dir);

}  // namespace gridnbv
