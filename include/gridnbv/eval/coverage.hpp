#pragma once
#include <unordered_map>
#include <vector>

#include "gridnbv/grid/nav_grid.hpp"
#include "gridnbv/world/ray_caster.hpp"
#include "gridnbv/world/world.hpp"

namespace gridnbv {

// Ground-truth references for coverage (simulation only):
// - the reachable floor: 5 cm cells whose floor lies at the main floor's level with nothing in the
//   column up to robot height, inside the building (floor plans: their inside mask), that the
//   robot's footprint can reach from the start (the floor eroded by the radius, flooded from the
//   start, grown back by the radius across floor only, never through a wall);
// - wall and furniture surface: vertical faces sampled every 5 cm, kept where they are exposed
//   (no other surface within 10 cm in front) and face a reachable floor cell 0.3 m in front.
struct CoverageSettings {
  double cell_m = 0.05;
  double robot_radius_m = 0.25;
  double robot_height_m = 1.0;
  double floor_tolerance_m = 0.05;
  double sample_m = 0.05;  // wall surface sampling
  double match_m = 0.05;   // a sample is covered by a model point this close
};

class CoverageReference {
 public:
  CoverageReference(const World& world, const RayCaster& caster, const Pose2& start,
                    const CoverageSettings& s = {});

  double reachable_floor_m2() const {
    return static_cast<double>(reachable_cells_) * s_.cell_m * s_.cell_m;
  }
  std::size_t wall_samples() const { return samples_.size(); }
  // Share of the reachable floor the grid has explored.
  double floor_coverage(const NavGrid& grid) const;
  // Marks the wall samples within match_m of these points (world frame); returns the share covered
  // so far.
  double add_model_points(const PointCloud& world_points);
  double wall_coverage() const {
    return samples_.empty()
               ? 0.0
               : static_cast<double>(covered_count_) / static_cast<double>(samples_.size());
  }
  bool reachable(const Vec2& p) const;
  // The reference raster: cell_m cells from the world's lower corner, x right and y up.
  int width() const { return w_; }
  int height() const { return h_; }
  bool reachable_cell(int x, int y) const {
    return reach_[static_cast<std::size_t>(y) * w_ + x] != 0;
  }
  Vec2 cell_center(int x, int y) const {
    return origin_ + Vec2((x + 0.5) * s_.cell_m, (y + 0.5) * s_.cell_m);
  }

 private:
  void find_floor(const World& world, const RayCaster& rc, std::vector<std::uint8_t>& floor,
                  std::vector<std::uint8_t>& not_floor) const;
  void find_reach(const Pose2& start, const std::vector<std::uint8_t>& floor,
                  const std::vector<std::uint8_t>& not_floor);
  void sample_walls(const World& world, const RayCaster& rc);
  CoverageSettings s_;
  Vec2 origin_ = Vec2::Zero();
  int w_ = 0, h_ = 0;
  std::vector<std::uint8_t> reach_;  // per 5 cm cell
  std::size_t reachable_cells_ = 0;
  std::vector<Vec3f> samples_;
  std::vector<std::uint8_t> covered_;
  std::size_t covered_count_ = 0;
  // Per match voxel: its samples' first index (high 32 bits) and count (low 32 bits).
  std::unordered_map<std::uint64_t, std::uint64_t> sample_voxels_;
};

}  // namespace gridnbv
