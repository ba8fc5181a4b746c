#pragma once
#include <memory>
#include <string>
#include <vector>

#include "gridnbv/core/point_cloud.hpp"

namespace gridnbv {

// An OctoMap of the depth images (beyond the paper: the volumetric baseline's map, after
// nbvplanner, Bircher et al., ICRA 2016), and the unknown voxels a sensor would see from a point.
struct VolumetricMapSettings {
  double resolution_m = 0.1;  // OctoMap voxel size
  double max_range_m =
      8.0;  // insertion and gain range (the scanner's); no-returns clear free space to it
  double ray_step_deg = 4.0;  // angular spacing of the gain rays (uniform over the sphere)
  double min_z_m = -0.3;      // the explored volume's bounds above the floor (nbvplanner's
  double max_z_m = 2.8;       // bounding box, vertically; rays leaving it stop)
  void validate() const;      // throws Error("volumetric", ...)
};

class VolumetricMap {
 public:
  VolumetricMap(const VolumetricMapSettings& s, double floor_z_m, double sensor_height_m);
  ~VolumetricMap();
  VolumetricMap(VolumetricMap&&) noexcept;
  VolumetricMap& operator=(VolumetricMap&&) noexcept;

  // One depth image in its sensor frame (no-returns, kept at max range, clear free space only).
  void insert(const PointCloud& sensor_cloud, const Iso3& T_world_sensor);
  void clear();
  // Unknown voxels seen from a sensor at `origin` (world), and the heading with the most of them:
  // rays over the whole sphere (the RoSi's field of view) up to max range, stopped by occupied
  // voxels.
  double gain(const Vec3& origin, double* best_heading = nullptr) const;
  // The height of the sensor above the world's origin, where views are rated from.
  double sensor_z_m() const { return floor_z_ + sensor_h_; }

  // The map as an OctoMap binary tree (.bt: octovis, octomap_server, OctoMap's tools), at
  // maximum likelihood and pruned; written atomically.
  void write_bt(const std::string& path);
  enum class Cell { kUnknown, kFree, kOccupied };
  Cell cell_at(const Vec3& p) const;
  std::size_t leaf_count() const;
  std::size_t memory_bytes() const;
  double resolution_m() const { return s_.resolution_m; }

 private:
  VolumetricMapSettings s_;
  double floor_z_ = 0.0, sensor_h_ = 0.8;
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::vector<Vec3> rays_;  // unit directions of the gain rays
};

}  // namespace gridnbv
