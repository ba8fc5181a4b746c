#pragma once
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "gridnbv/core/compact_cloud.hpp"
#include "gridnbv/core/depth_image.hpp"
#include "gridnbv/grid/nav_grid.hpp"
#include "gridnbv/mapping/volumetric_map.hpp"

namespace gridnbv {

// Every image's pose after a pose-graph update (the new image's last), and whether earlier ones
// moved enough to build the map again from all images (after a loop closure, Sec. I).
struct PoseUpdate {
  std::vector<Pose2> poses;
  bool rebuild = false;
};

struct MapUpdate {
  std::size_t cells_newly_explored = 0;
  bool rebuilt = false;
};

// The map model: depth images with their poses, and all that is derived from them, in one owner.
// - the attributed grid (Sec. II), the no-returns' floor crossings (void cells) and the unseen
//   marks of views that missed what they aimed at;
// - where a planner needs one, a volumetric map of the same images;
// - every image's returns in its sensor frame, so that the whole map is built again when a loop
//   closure moves the poses, and the model is output in the world frame by the final poses.
class MapModel {
 public:
  // Base poses stand on the floor (grid.floor_z_m); `T_base_sensor` is the scanner's mounting.
  MapModel(const GridSettings& grid, const Iso3& T_base_sensor,
           std::optional<VolumetricMapSettings> volume = std::nullopt);

  // A depth image (its points in the sensor frame, every beam, no-returns at max range) taken from
  // base pose `pose`. With `update`, the poses of all images are replaced (the map is rebuilt
  // from them if it says so); the new image's cells are counted against the map before it.
  MapUpdate add(const PointCloud& sensor_cloud, const Pose2& pose,
                std::optional<PoseUpdate> update = std::nullopt);
  // Unexplored cells (world xy) a view aimed at and did not see: hidden in 3D, no view aims at
  // them again. Kept through rebuilds.
  void mark_unseen(std::span<const Vec2> cells);

  const NavGrid& grid() const { return grid_; }
  const VolumetricMap* volume() const { return volume_ ? &*volume_ : nullptr; }
  const std::vector<Pose2>& poses() const { return poses_; }
  std::size_t images() const { return poses_.size(); }
  const Iso3& T_base_sensor() const { return T_base_sensor_; }
  // The last image's returns in the world frame (as inserted).
  const PointCloud& last_points() const { return last_world_; }
  // Every image's returns in the world frame, by the current poses.
  std::vector<PointCloud> world_clouds() const;
  // The same, one image at a time (no copy of the whole model), valid while the map lives.
  CloudVisitor world_model() const;
  // Image i's returns in its sensor frame, with line, beam and range and the image's size where
  // it had them (for registration references, ScanLocalizer::set_image_source).
  DepthImage sensor_image(std::size_t i) const;
  // Image i's sensor pose in the world by the current estimate.
  Iso3 sensor_pose(std::size_t i) const { return T_world_sensor(poses_.at(i)); }
  // Image i's no-returns in its sensor frame, with its fields (empty unless kept).
  const PointCloud& no_returns(std::size_t i) const;
  int rebuilds() const { return rebuilds_; }
  // Keep every image's no-returns from now on (a volumetric map keeps them anyway), for
  // volume_of_images.
  void keep_no_returns() { keep_misses_ = true; }
  // An OctoMap of every image at the current poses: free along each ray, occupied at returns,
  // no-returns clearing to max range (only for images whose no-returns were kept).
  VolumetricMap volume_of_images(const VolumetricMapSettings& s) const;
  // Changes with every image and mark: a plan made at one revision is stale at another.
  std::uint64_t revision() const { return revision_; }

 private:
  Iso3 T_world_sensor(const Pose2& pose) const;
  void rebuild();

  NavGrid grid_;
  Iso3 T_base_sensor_;
  std::optional<VolumetricMap> volume_;
  std::vector<Pose2> poses_;  // per image, the current estimate
  void cover_view(const PointCloud& cloud, const Eigen::Isometry3f& T_world_sensor);
  std::vector<CompactCloud> sensor_returns_;  // per image: its returns, sensor frame
  std::vector<PointCloud> sensor_misses_;     // per image: its no-returns (for the volume)
  std::vector<std::vector<Eigen::Vector2f>> crossings_base_;  // per image: floor crossings
  std::vector<Vec2> unseen_;
  PointCloud last_world_;
  int rebuilds_ = 0;
  bool keep_misses_ = false;
  std::uint64_t revision_ = 0;
};

}  // namespace gridnbv
