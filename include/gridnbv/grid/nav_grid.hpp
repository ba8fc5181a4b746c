#pragma once
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "gridnbv/core/point_cloud.hpp"

namespace gridnbv {

// The attributed 2D navigation grid (Sec. II). Heights are relative to a cell's own ground where
// it has one (its lowest point, if that lies no higher than ground_max_height_m above the floor:
// ramps and steps), else to the floor: so a ramp's surface is ground, and a wall whose foot is
// hidden is still a wall.
struct GridSettings {
  double cell_m = 0.05;
  double floor_z_m = 0.0;            // level of the floor the robot drives on
  double floor_tolerance_m = 0.08;   // points up to this above the ground are the ground itself
  double robot_height_m = 1.0;       // points below it are low obstacles (the robot would hit them)
  double ceiling_cutoff_m = 2.4;     // points between robot height and this are high obstacles
                                     // (lintels, overhangs); above it: the ceiling (no obstacle)
  double robot_radius_m = 0.35;      // low obstacles are inflated by it (isNearObstacle): the
                                     // footprint (0.25 m) plus a margin for odometry drift
  double passage_radius_m = 0.28;    // paths (not goals) may pass closer, keeping more than this
                                     // (cell centre to cell centre): the footprint (0.25 m) and
                                     // no contact wherever an obstacle lies in its cell
  double passage_cost = 2.0;         // a metre driven closer than robot_radius_m costs this much
                                     // more: paths keep off walls when they can
  double step_max_m = 0.05;          // ground cells differing more from a neighbour: a step
  double slope_max_deg = 10.0;       // ramps steeper than this are not drivable
  double slope_baseline_m = 0.25;    // the slope is measured over this distance (noise)
  double ground_max_height_m = 0.3;  // highest ground level above the floor (ramps, steps up)
  double grow_margin_m = 2.0;        // the grid grows by at least this beyond new points
  std::uint64_t max_cells =
      200'000'000;  // refuse to grow beyond (3.6 GB): a wild point is an error

  void validate() const;  // throws Error("grid", ...)
};

// 14 bytes a cell, plus 2 each for the near-obstacle counts within robot_radius_m and within
// passage_radius_m, kept in planes of their own (so the inflation stamps contiguous rows): 18
// bytes a cell in all. Heights in millimetres; bins: one bit per 5 cm of height from the floor
// - 0.4 m to the floor + 2.8 m, set if a point fell into it (so the bands can be re-read against
// a ground that changes as more points arrive).
struct __attribute__((packed)) GridCell {
  std::int16_t z_min_mm = INT16_MAX;
  std::int16_t z_max_mm = INT16_MIN;
  std::uint16_t flags = 0;
  std::uint64_t bins = 0;
};
static_assert(sizeof(GridCell) == 14);

enum GridFlag : std::uint16_t {
  kExplored = 1 << 0,      // direct: the cell holds a scan point
  kLowObstacle = 1 << 1,   // direct: a point the robot would hit
  kHighObstacle = 1 << 2,  // direct: a point above the robot, below the ceiling cut-off
  kWall = 1 << 3,          // indirect: low and high obstacle
  kGround = 1 << 4,        // indirect: a ground-level point and no low obstacle
  kStep = 1 << 5,          // indirect: ground differing from a neighbour by a step, or too steep
  kHasFloor = 1 << 6,      // the lowest point is at ground level
  kInterior = 1 << 7,      // floor (or an obstacle) seen in all 8 neighbours: no hole next to it
  kVoid = 1 << 8,          // unexplored, but looked at: a ray crossed the floor level here and
                           // returned nothing (outside the building, beyond a window, a shaft)
  kStepEdge = 1 << 9,      // a step against an 8-neighbour (its edge; kStep also covers slopes)
  kUnseen = 1 << 10,       // unexplored, though a view was taken to see it: hidden in 3D
  kTouched = 1 << 14,      // scratch during insertion
  kRecheck = 1 << 15,      // scratch during insertion
};

struct InsertStats {
  std::size_t points = 0;                // returned points inserted
  std::size_t cells_touched = 0;         // cells that received points
  std::size_t cells_newly_explored = 0;  // of those, the ones unexplored before
  std::size_t cells_rechecked = 0;       // cells whose step/slope/interior flags were recomputed
  bool grew = false;
};

class NavGrid {
 public:
  explicit NavGrid(const GridSettings& s = {});
  const GridSettings& settings() const { return s_; }

  // Inserts points in the world frame (no-returns are skipped). Only the cells the points fall in
  // and their neighbours are re-evaluated (Sec. II, incremental).
  InsertStats insert(const PointCloud& world_points);
  // Marks where rays without a return crossed the floor level (world xy): nothing is there to
  // see, so no view should be chosen to look at it again. Explored cells stay as they are; the
  // grid grows to hold the marks. Returns the cells newly marked. (Beyond the paper.)
  std::size_t mark_void(std::span<const Vec2> floor_crossings);
  // Marks unexplored cells a view was chosen to see and did not (hidden in 3D: behind clutter,
  // under furniture): the next views' beams pass them, so no view aims at them again.
  std::size_t mark_unseen(std::span<const Vec2> cells);
  void clear();
  // Every cell back to unseen, the extent kept (a rebuild after a loop closure: clear() and
  // cover() would grow it by the margin each time).
  void clear_cells();
  // Grows the grid now to cover [lo, hi] (plus the margin), e.g. a building's known extent, so
  // later insertions there allocate nothing.
  void cover(const Vec2& lo, const Vec2& hi) { grow_to(lo, hi); }

  int width() const { return width_; }
  int height() const { return height_; }
  Vec2 origin() const { return origin_; }  // world position of cell (0, 0)'s lower-left corner
  double cell_m() const { return s_.cell_m; }
  bool empty() const { return cells_.empty(); }
  std::size_t count_explored() const;
  double explored_m2() const { return static_cast<double>(count_explored()) * cell_m() * cell_m(); }
  bool contains(int ix, int iy) const { return ix >= 0 && iy >= 0 && ix < width_ && iy < height_; }
  std::size_t index(int ix, int iy) const { return static_cast<std::size_t>(iy) * width_ + ix; }
  // The cell holding p, if inside the grid.
  std::optional<Eigen::Vector2i> cell_of(const Vec2& p) const;
  Vec2 cell_center(int ix, int iy) const {
    return origin_ + Vec2((ix + 0.5) * s_.cell_m, (iy + 0.5) * s_.cell_m);
  }
  const GridCell& cell(int ix, int iy) const { return cells_[index(ix, iy)]; }
  const std::vector<GridCell>& cells() const { return cells_; }
  // Low-obstacle and step cells within robot_radius_m of the cell.
  std::uint16_t near_count(int ix, int iy) const { return near_[index(ix, iy)]; }
  // Low-obstacle and step cells within passage_radius_m of the cell.
  std::uint16_t tight_count(int ix, int iy) const { return tight_[index(ix, iy)]; }

  bool has(int ix, int iy, GridFlag f) const {
    return contains(ix, iy) && (cell(ix, iy).flags & f);
  }
  bool is_explored(int ix, int iy) const { return has(ix, iy, kExplored); }
  bool has_low_obstacle(int ix, int iy) const { return has(ix, iy, kLowObstacle); }
  bool has_high_obstacle(int ix, int iy) const { return has(ix, iy, kHighObstacle); }
  bool is_wall(int ix, int iy) const { return has(ix, iy, kWall); }
  bool is_ground(int ix, int iy) const { return has(ix, iy, kGround); }
  bool is_step(int ix, int iy) const { return has(ix, iy, kStep); }
  bool is_void(int ix, int iy) const { return has(ix, iy, kVoid) && !is_explored(ix, iy); }
  bool is_unseen(int ix, int iy) const { return has(ix, iy, kUnseen) && !is_explored(ix, iy); }
  // No obstacle in the cell, but a low obstacle within the robot's radius (Sec. II).
  bool is_near_obstacle(int ix, int iy) const {
    return contains(ix, iy) && near_[index(ix, iy)] > 0 && !(cell(ix, iy).flags & kLowObstacle);
  }
  // Where the robot's centre may go: ground, no step or steep slope, no low obstacle or step
  // within the robot's radius, no neighbour whose floor is unseen (a hole it could fall into).
  bool is_drivable(int ix, int iy) const {
    if (!contains(ix, iy)) return false;
    const GridCell& c = cell(ix, iy);
    return (c.flags & (kGround | kStep | kInterior)) == (kGround | kInterior) &&
           near_[index(ix, iy)] == 0;
  }
  // Where a path may pass on its way (issue 20, item 4): drivable, or ground like it that is near
  // an obstacle but keeps more than passage_radius_m from it (a narrow door the footprint fits
  // through).
  bool is_passable(int ix, int iy) const {
    if (!contains(ix, iy)) return false;
    const GridCell& c = cell(ix, iy);
    return (c.flags & (kGround | kStep | kInterior)) == (kGround | kInterior) &&
           tight_[index(ix, iy)] == 0;
  }
  double min_z(int ix, int iy) const { return cell(ix, iy).z_min_mm * 1e-3; }
  double max_z(int ix, int iy) const { return cell(ix, iy).z_max_mm * 1e-3; }

  std::size_t memory_bytes() const {
    return cells_.capacity() * sizeof(GridCell) +
           (near_.capacity() + tight_.capacity()) * sizeof(std::uint16_t);
  }
  std::size_t count(GridFlag f) const;

  // The layers in a file `gridnbv plan` reads back (docs/grid.md). Written atomically.
  void save(const std::string& path) const;
  static NavGrid load(const std::string& path);

 private:
  void grow_to(const Vec2& lo, const Vec2& hi);
  std::size_t bin_points(const PointCloud& pc, InsertStats& st);
  void reclassify(std::size_t touched, InsertStats& st);
  std::size_t mark_unexplored(std::span<const Vec2> pts, GridFlag flag);
  void classify(GridCell& c) const;
  void recheck(std::size_t i);
  void stamp_near(int ix, int iy, int delta);
  void restamp_tight();

  GridSettings s_;
  int width_ = 0, height_ = 0;
  Vec2 origin_ = Vec2::Zero();
  std::vector<GridCell> cells_;
  std::vector<std::uint16_t> near_, tight_;
  // Row offset and half-width of the inflation disks (robot_radius_m, passage_radius_m).
  std::vector<std::pair<int, int>> disk_, tight_disk_;
  int slope_cells_ = 5;
  struct Bands {  // the height bands in bin units, precomputed for classify()
    float floor, ground_max, inv_bin, low, high, top;
  } band_{};
  int step_mm_ = 50, slope_rise_mm_ = 44;
  struct Before {  // a touched cell as it was before the insertion
    std::uint32_t idx;
    std::int16_t z_min_mm;
    std::uint16_t flags;
  };
  std::vector<Before> before_;  // scratch, kept to save allocations
};

}  // namespace gridnbv
