#pragma once
#include <cstdint>
#include <memory>
#include <vector>

#include "gridnbv/core/point_cloud.hpp"
#include "gridnbv/core/random.hpp"
#include "gridnbv/planning/path.hpp"

namespace gridnbv {

// Baseline (issue 8): receding-horizon next-best-view in the style of nbvplanner (Bircher et al.,
// ICRA 2016). The depth images go into an OctoMap; candidate views are sampled over the reachable
// floor of the 2D grid; a candidate's gain is the number of unknown voxels its scanner would see
// (rays over the whole sphere, the RoSi's field of view, up to max range, stopped by occupied
// voxels), discounted by exp(-lambda * path length). The best one is scanned from.
struct VolumetricSettings {
  double resolution_m = 0.1;  // OctoMap voxel size
  double max_range_m =
      8.0;  // insertion and gain range (the scanner's); no-returns clear free space to it
  double ray_step_deg = 4.0;  // angular spacing of the gain rays (uniform over the sphere)
  int candidates = 30;        // views sampled per batch
  int max_candidates =
      150;  // batches are drawn until one view has min_gain_voxels or this many are rated
  double lambda_per_m = 0.25;    // gain * exp(-lambda * path length)
  double min_gain_voxels = 100;  // a view seeing fewer unknown voxels is not worth it: done
  double min_z_m = -0.3;         // the explored volume's bounds above the floor (nbvplanner's
  double max_z_m = 2.8;          // bounding box, vertically; rays leaving it stop)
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

class VolumetricMap {
 public:
  VolumetricMap(const VolumetricSettings& s, double floor_z_m, double sensor_height_m);
  ~VolumetricMap();
  VolumetricMap(VolumetricMap&&) noexcept;
  VolumetricMap& operator=(VolumetricMap&&) noexcept;

  // One depth image in its sensor frame (no-returns, kept at max range, clear free space only).
  void insert(const PointCloud& sensor_cloud, const Iso3& T_world_sensor);
  void clear();
  // Unknown voxels seen from a sensor at `origin` (world), and the heading with the most of them.
  double gain(const Vec3& origin, double* best_heading = nullptr) const;
  // Samples candidates over the drivable cells reachable from the robot and rates them.
  VolumetricDecision decide(const NavGrid& grid, const Pose2& robot, Rng& rng) const;

  std::size_t leaf_count() const;
  std::size_t memory_bytes() const;
  double resolution_m() const { return s_.resolution_m; }

 private:
  VolumetricSettings s_;
  double floor_z_ = 0.0, sensor_h_ = 0.8;
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::vector<Vec3> rays_;  // unit directions of the gain rays
};

}  // namespace gridnbv
