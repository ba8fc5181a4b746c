#pragma once
#include <cstdint>
#include <vector>

#include "gridnbv/core/random.hpp"
#include "gridnbv/mapping/volumetric_map.hpp"
#include "gridnbv/planning/path.hpp"
#include "gridnbv/planning/planner.hpp"

namespace gridnbv {

// Baseline (issue 8): receding-horizon next-best-view in the style of nbvplanner (Bircher et al.,
// ICRA 2016). Candidate views are sampled over the reachable floor of the 2D grid; a candidate's
// gain is the number of unknown voxels of the map's OctoMap its scanner would see
// (VolumetricMap::gain), discounted by exp(-lambda * path length). The best one is scanned from.
struct VolumetricSettings {
  VolumetricMapSettings map;
  int candidates = 30;  // views sampled per batch
  int max_candidates =
      150;  // batches are drawn until one view has min_gain_voxels or this many are rated
  double lambda_per_m = 0.25;    // gain * exp(-lambda * path length)
  double min_gain_voxels = 100;  // a view seeing fewer unknown voxels is not worth it: done
  std::uint64_t seed = 1;        // candidate sampling
  int threads = 0;               // candidates rated in parallel; 0: all hardware threads
  void validate() const;         // throws Error("volumetric", ...)
};

struct VolumetricCandidate {
  Eigen::Vector2i cell = Eigen::Vector2i::Zero();
  Vec2 position = Vec2::Zero();
  double heading = 0.0;      // towards the most unknown voxels (the RoSi is densest ahead)
  double gain_voxels = 0.0;  // unknown voxels in view
  double path_m = 0.0;
  double score = 0.0;  // gain * exp(-lambda * path)
};

struct VolumetricDecision {
  std::vector<VolumetricCandidate> rated;  // best first
  std::size_t sampled = 0;
  PathResult path;  // to the best; reachable false (with the reason) if none is worth it
  const VolumetricCandidate* best() const {
    return path.reachable && !rated.empty() ? &rated.front() : nullptr;
  }
};

// Samples candidates over the drivable cells reachable from the robot and rates them.
VolumetricDecision decide_volumetric_view(const VolumetricMap& map, const NavGrid& grid,
                                          const Pose2& robot, Rng& rng,
                                          const VolumetricSettings& s);

// The baseline's loop: the best sampled view is driven to and looked from; done when no sampled
// view sees min_gain_voxels unknown voxels.
class VolumetricPlanner : public Planner {
 public:
  explicit VolumetricPlanner(const VolumetricSettings& s);
  ViewPlan decide(const MapModel& map, const ViewRequest& request) override;
  bool needs_volume() const override { return true; }
  const char* mode_name() const override { return "Volumetric"; }
  const char* why_frontier_left() const override {
    return "reachable, but no sampled view saw min_gain_voxels unknown voxels";
  }

 private:
  VolumetricSettings s_;
  Rng rng_;
};

}  // namespace gridnbv
