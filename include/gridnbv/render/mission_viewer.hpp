#pragma once
// DIR/viewer/: a mission replayed in the browser, step by step, in 2D and 3D (docs/viewer.md).
// index.html opens from the file system: the data are classic scripts (data/*.js), three.js is
// bundled into gridnbv-viewer.js.
#include <cstdint>
#include <cstdio>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "gridnbv/core/point_cloud.hpp"
#include "gridnbv/core/region_type.hpp"
#include "gridnbv/core/types.hpp"
#include "gridnbv/grid/doors.hpp"
#include "gridnbv/grid/nav_grid.hpp"
#include "gridnbv/planning/planner.hpp"
#include "gridnbv/render/step_frame.hpp"

namespace gridnbv {

struct ViewerSettings {
  // The 3D model: the merged model (one point per evaluation.merge_resolution_m cube), thinned
  // evenly (by a hash of the cube, so the same cubes every time) to at most this many points.
  std::size_t max_points = 2'000'000;
  int margin_cells = 4;  // around the explored cells of each step's grid picture
};

// A region the explorer has typed (Sec. IV: room or floor), by a spot inside it.
struct TypedSpot {
  Vec2 spot = Vec2::Zero();
  RegionType type = RegionType::kRoom;
};

// What the title and the 3D view say about the mission as a whole.
struct ViewerMission {
  std::string world_name, planner, finish_reason;
  int images = 0;
  double robot_radius_m = 0.25;
  Iso3 T_base_sensor = Iso3::Identity();
  double merge_resolution_m = 0.02;
};

// The viewer's asset files (index.html, gridnbv-viewer.js), built into the library.
std::span<const char> viewer_index_html();
std::span<const char> viewer_script();

class MissionViewer {
 public:
  // Writes into `dir`/viewer; nothing appears there until finish() (a mission that dies leaves
  // no half viewer). Throws Error(dir, ...) if the folder cannot be made.
  explicit MissionViewer(std::string dir, const ViewerSettings& s = {});
  ~MissionViewer();
  MissionViewer(const MissionViewer&) = delete;
  MissionViewer& operator=(const MissionViewer&) = delete;

  // The step after image figures.image: the grid (its attributes, regions and `doors`, the
  // grid's find_doors), the plan (candidates' quality, beams, path, view), the robot, the
  // header's figures.
  void add_step(const NavGrid& grid, const std::vector<GridDoor>& doors, const ViewPlan* plan,
                const Pose2& robot, const StepFigures& figures, std::span<const TypedSpot> typed);
  // The merged model a slab at a time (merge_model_slabs): per point the first image (0, 1, ...)
  // that saw its cube and, where the ground truth is known, its signed distance (else empty).
  void add_model(const PointCloud& slab, std::span<const std::uint32_t> first_image,
                 std::span<const float> signed_m);
  // index.html, gridnbv-viewer.js and data/{mission,steps,points}.js, each whole or not at all.
  void finish(const ViewerMission& m);

 private:
  struct Impl;
  std::unique_ptr<Impl> p_;
};

}  // namespace gridnbv
