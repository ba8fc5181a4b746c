#pragma once
#include <string>

#include "gridnbv/eval/coverage.hpp"
#include "gridnbv/eval/eval_settings.hpp"
#include "gridnbv/exploration/exploration_settings.hpp"
#include "gridnbv/segmentation/segment.hpp"
#include "gridnbv/sensor/rosi.hpp"
#include "gridnbv/sim/sim_settings.hpp"
#include "gridnbv/world/load.hpp"

namespace gridnbv {

// The localiser's odometry model (registration.odom_*) set to the simulated robot's odometry
// errors (sim.odom_*), each at least a tenth of a per cent (0.01 deg per metre): the pose graph
// and the registration gate then expect the odometry the robot has. A robot's model is its own.
void follow_odometry(LocalizerSettings& registration, const SimSettings& sim);
inline LocalizerSettings localizer_for(const SimSettings& sim) {
  LocalizerSettings l;
  follow_odometry(l, sim);
  return l;
}

// Every parameter of gridnbv in one tree (docs/config.md). A YAML config file sets any subset;
// unknown keys and impossible values are errors naming the file and the key.
struct Config {
  RosiSettings scanner;
  FloorPlanSettings floorplan;
  MeshLoadSettings mesh;
  GridSettings grid;
  DoorSettings doors;
  RegionTypeSettings regions;
  SegmentSettings segmentation;
  NbvSettings planner;
  ExplorerSettings explorer;
  SafetySettings safety;
  FrontierSettings frontier;
  VolumetricSettings volumetric;
  SimSettings sim;
  EvalSettings evaluation;
  WorldLimits limits;
  LocalizerSettings registration =
      localizer_for(sim);  // odometry model: the sim's, unless a file sets it

  WorldLoadSettings world_load() const { return {floorplan, mesh, limits}; }
  // The coverage reference of a simulated mission: the simulated robot's footprint.
  CoverageSettings coverage() const {
    CoverageSettings s;
    s.robot_radius_m = sim.robot_radius_m;
    s.robot_height_m = grid.robot_height_m;
    return s;
  }
  // What the explorer needs (the sections explorer, grid, doors, regions, planner, frontier,
  // volumetric, registration and segmentation).
  ExplorationSettings exploration() const {
    return {explorer,     grid,         doors, regions, {planner, frontier, volumetric},
            registration, segmentation, safety};
  }
  // Throws Error for an impossible value.
  void validate() const;
};

// Applies the keys of a YAML text on top of `base` (defaults when omitted).
Config parse_config(const std::string& yaml_text, const std::string& source, Config base = {});
Config load_config(const std::string& path, Config base = {});
// The whole tree as YAML with every key's documentation as a comment.
std::string dump_config(const Config& c);

}  // namespace gridnbv
