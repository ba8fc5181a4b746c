#include "gridnbv/config/config.hpp"

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>

#include "gridnbv/core/error.hpp"
#include "gridnbv/io/text_file.hpp"
#include "io/yaml_util.hpp"

namespace gridnbv {

namespace {

// Every settings struct lists its fields once, here; loading and dumping both walk these lists.
template <class V>
void fields(RosiSettings& s, V& v) {
  v("lines", s.lines, "scan lines per depth image: rotation steps over 180 deg (Sec. I)");
  v("beams_per_line", s.beams_per_line, "beams per scan line over the 2D field of view");
  v("fov_deg", s.fov_deg, "field of view of the 2D scanner");
  v("max_range_m", s.max_range_m, "maximum range; beyond it a beam is a no-return");
  v("min_range_m", s.min_range_m, "returns closer than this are dropped");
  v("range_noise_sigma_m", s.range_noise_sigma_m, "standard deviation of Gaussian range noise");
  v("scan_duration_s", s.scan_duration_s, "time to take one depth image");
  v("mount_x_m", s.mount_x_m, "sensor position on the robot base, forward");
  v("mount_y_m", s.mount_y_m, "sensor position on the robot base, left");
  v("mount_z_m", s.mount_z_m, "sensor height above the floor");
  v("mount_roll_deg", s.mount_roll_deg, "sensor roll on the base");
  v("mount_pitch_deg", s.mount_pitch_deg, "sensor pitch on the base");
  v("mount_yaw_deg", s.mount_yaw_deg, "sensor yaw on the base");
}

template <class V>
void fields(FloorPlanSettings& s, V& v) {
  v("meters_per_pixel", s.meters_per_pixel,
    "scale of plain bitmaps (required for them; ROS maps carry their own)");
  v("wall_height_m", s.wall_height_m, "height walls are extruded to");
  v("ceiling_height_m", s.ceiling_height_m, "ceiling over the plan; 0 for none");
  v("door_height_m", s.door_height_m, "lintel height over door-wide gaps");
  v("door_min_width_m", s.door_min_width_m, "narrower gaps are no doors");
  v("door_max_width_m", s.door_max_width_m, "wider gaps are open passages, no doors");
  v("max_wall_thickness_m", s.max_wall_thickness_m, "a door gap is at most this deep");
  v("door_side_margin_m", s.door_side_margin_m,
    "the space on each side of a door is at least this much wider than the door");
  v("door_separation_radius_m", s.door_separation_radius_m,
    "a door's two sides meet within this radius only through it (0: no such test)");
  v("seal_gaps_below_m", s.seal_gaps_below_m,
    "narrower wall gaps do not join inside and outside (SLAM maps)");
  v("entrances_below_m", s.entrances_below_m,
    "the largest part the walls enclose once narrower openings are closed (a wide entrance, a "
    "corridor cut off at the plan's edge) is inside too; 0: none");
  v("unknown", s.unknown,
    "unknown cells, and free cells cut off from the main free area: solid (extruded like walls), "
    "void (no floor: nothing returns, nothing drives) or free (open floor)");
  v("occupied_thresh", s.occupied_thresh, "bitmaps: darkness above which a pixel is a wall");
  v("free_thresh", s.free_thresh, "bitmaps: darkness below which a pixel is free");
  v("negate", s.negate, "bitmaps: white is occupied");
}

template <class V>
void fields(WorldLimits& s, V& v) {
  v("max_extent_m", s.max_extent_m, "worlds spanning more in x or y are refused (docs/limits.md)");
  v("max_image_pixels", s.max_image_pixels,
    "floor-plan and map images with more pixels are refused");
  v("max_sdf_models", s.max_sdf_models,
    "SDF worlds with more models (includes expanded) are refused");
  v("max_mesh_triangles", s.max_mesh_triangles,
    "mesh files and SDF worlds whose meshes add up to more are refused");
  v("mesh_reader_memory_mb", s.mesh_reader_memory_mb,
    "memory of the child process that reads a mesh file (Assimp); beyond it the file is refused");
  v("mesh_reader_timeout_s", s.mesh_reader_timeout_s,
    "time the child process that reads a mesh file may take; beyond it the file is refused");
}

template <class V>
void fields(MeshLoadSettings& s, V& v) {
  v("unit_scale", s.unit_scale, "multiplies mesh coordinates (0.001 for millimetres)");
  v("up_axis", s.up_axis, "up axis of mesh files: z or y");
  v("model_paths", s.model_paths, "folders searched for model:// URIs of SDF worlds");
  v("skip_missing_models", s.skip_missing_models,
    "SDF worlds: skip models and meshes that cannot be found (with a warning) instead of refusing");
  v("ground_plane", s.floor.ground_plane,
    "a ground plane floors the building's footprint (the area its walls enclose) or everywhere");
  v("add_missing_floor", s.floor.add_missing_floor,
    "a mesh with floor under less than half of what its walls enclose gets a floor there (false: "
    "refused)");
}

template <class V>
void fields(GridSettings& s, V& v) {
  v("cell_m", s.cell_m, "cell size of the navigation grid (Sec. II)");
  v("floor_z_m", s.floor_z_m, "height of the floor the robot drives on");
  v("floor_tolerance_m", s.floor_tolerance_m, "points up to this above a cell's ground are ground");
  v("robot_height_m", s.robot_height_m, "points below it are low obstacles (hasLowObstacle)");
  v("ceiling_cutoff_m", s.ceiling_cutoff_m,
    "points from robot height to this are high obstacles; above: ceiling (max 2.8)");
  v("robot_radius_m", s.robot_radius_m, "low obstacles are inflated by it (isNearObstacle)");
  v("passage_radius_m", s.passage_radius_m,
    "paths (not goals) may pass closer to obstacles, keeping more than this between cell centres "
    "(narrow doors)");
  v("passage_cost", s.passage_cost, "a metre closer than robot_radius_m costs this much more");
  v("step_max_m", s.step_max_m, "neighbouring ground differing more is a step (negative obstacle)");
  v("slope_max_deg", s.slope_max_deg, "steeper ground is not drivable");
  v("slope_baseline_m", s.slope_baseline_m, "distance the slope is measured over");
  v("ground_max_height_m", s.ground_max_height_m,
    "highest ground level above the floor (ramps, steps up)");
  v("grow_margin_m", s.grow_margin_m, "the grid grows at least this far beyond new points");
  v("max_cells", s.max_cells, "the grid never grows beyond this many cells (18 bytes each)");
}

template <class V>
void fields(DoorSettings& s, V& v) {
  v("robot_width_m", s.robot_width_m, "narrower openings are no doors for the robot (Sec. IV)");
  v("door_max_width_m", s.door_max_width_m, "wider openings are passages, not doors");
  v("max_wall_thickness_m", s.max_wall_thickness_m, "an opening is at most this deep");
  v("side_probe_m", s.side_probe_m, "a door's side is the half-disk of this radius beyond it");
  v("side_explored_share", s.side_explored_share, "a side is explored when this share of it is");
  v("find_openings_without_lintel", s.find_openings_without_lintel,
    "also report gaps between walls without a lintel");
}

template <class V>
void fields(RegionTypeSettings& s, V& v) {
  v("rule", s.rule,
    "how the explorer types a region after its FastRoomScan: shape (the segmentation's corridor, "
    "hall or room) or no_returns (the ring's no-return share, Sec. IV)");
  v("floor_no_return_share", s.floor_no_return_share,
    "rule no_returns: the ring's no-return share above which a region is a floor (Sec. IV)");
}

template <class V>
void fields(SegmentSettings& s, V& v) {
  v("door_max_width_m", s.door_max_width_m, "a narrowing at most this wide (m) may be a door");
  v("door_max_width_share", s.door_max_width_share,
    "... if its half-width is at most this share of the smaller area's inscribed radius");
  v("passage_max_width_m", s.passage_max_width_m, "a wider narrowing up to this (m) ...");
  v("passage_max_width_share", s.passage_max_width_share,
    "... parts two areas if its half-width is at most this share of the larger one's radius");
  v("door_min_width_m", s.door_min_width_m, "narrower gaps separate regions but are no doors");
  v("clutter_max_area_m2", s.clutter_max_area_m2,
    "free-standing obstacles up to this area (m2) do not cut regions");
  v("min_region_area_m2", s.min_region_area_m2, "smaller regions join their neighbour");
  v("largest_component_only", s.largest_component_only,
    "label only the largest connected free area");
  v("corridor_max_width_m", s.corridor_max_width_m, "a corridor's widest part (m)");
  v("corridor_min_elongation", s.corridor_min_elongation, "a corridor's area / width^2");
  v("hall_min_area_m2", s.hall_min_area_m2, "a hall: not a corridor, at least this large ...");
  v("hall_min_neighbours", s.hall_min_neighbours, "... with doors to at least this many regions");
}

template <class V>
void fields(NbvSettings& s, V& v) {
  v("candidate_step_m", s.candidate_step_m, "lattice of candidate view positions (Sec. III-A)");
  v("headings", s.headings, "K headings rated per candidate, 360/K apart");
  v("fov_deg", s.fov_deg, "field of view of the simulated horizontal scan");
  v("beam_step_deg", s.beam_step_deg,
    "angular step of the simulated beams; 360/K must be a multiple");
  v("max_range_m", s.max_range_m, "range of the simulated beams");
  v("distance_weight", s.distance_weight,
    "Fig. 2: [distance_m, weight] breakpoints, linear between");
  v("wall_weight", s.wall_weight,
    "weight of beams ending at known walls (overlap for registration)");
  v("unexplored_weight", s.unexplored_weight,
    "weight of beams ending at unexplored cells (new area)");
  v("min_wall_hits", s.min_wall_hits, "fewer wall hits: the view is rated 0");
  v("min_unexplored_hits", s.min_unexplored_hits, "fewer unexplored hits: the view is rated 0");
  v("obstacles_stop_beams", s.obstacles_stop_beams,
    "low obstacles reaching the scan plane stop beams (as known surfaces)");
  v("scan_height_m", s.scan_height_m, "height of the simulated scan plane above the floor");
  v("floor_travel_weight_per_m", s.floor_travel_weight_per_m,
    "on a floor: quality / (1 + this * path length)");
  v("room_travel_weight_per_m", s.room_travel_weight_per_m,
    "the same in a room (0: as in the paper)");
  v("max_ranked", s.max_ranked, "views kept in the ranked list");
  v("threads", s.threads, "threads for the rating; 0: all (clamped to the machine)");
}

template <class V>
void fields(ExplorerSettings& s, V& v) {
  v("planner", s.planner,
    "strand (the paper's), frontier (explore_lite baseline) or volumetric (nbvplanner baseline); "
    "--planner sets it");
  v("fast_room_scan_images", s.fast_room_scan_images,
    "FastRoomScan: n depth images 360/n apart (Sec. IV)");
  v("intermediate_scan_m", s.intermediate_scan_m,
    "a longer drive is cut by a scan on the way (relocalisation)");
  v("max_steps", s.max_steps, "every mission ends after at most this many decisions");
  v("stall_views", s.stall_views, "views in a row adding less than min_gain_m2 end a region");
  v("finish_stall_views", s.finish_stall_views,
    "views in a row (not scans on the way) adding little, anywhere: with no new room left, done");
  v("min_gain_m2", s.min_gain_m2, "newly explored area a view must add to count as progress");
  v("min_quality", s.min_quality, "views rated lower are not worth the drive");
  v("pose_source", s.pose_source,
    "poses of the depth images: registration (ICP + pose graph), odometry, or ground_truth "
    "(simulation)");
  v("registration_scan_m", s.registration_scan_m,
    "with registration, a longer drive is cut by a scan (odometry drifts in between)");
  v("look_back_drift_m", s.look_back_drift_m,
    "with registration, an image whose position rests on odometry by more than this (drift sigma) "
    "is followed by one turned around on the spot; 0: never");
  v("door_clearance_m", s.door_clearance_m,
    "a door is approached and left this far from its centre");
  v("min_view_spacing_m", s.min_view_spacing_m,
    "strand: no next view closer than this to an earlier one");
}

template <class V>
void fields(SafetySettings& s, V& v) {
  v("enabled", s.enabled,
    "before every drive leg, check its swept footprint against the latest depth image in the "
    "robot's own frame; blocked: stop short, take an image, plan again");
  v("footprint_radius_m", s.footprint_radius_m,
    "the robot's own footprint (grid.robot_radius_m adds a margin for drift)");
  v("margin_m", s.margin_m, "kept free beyond the footprint");
  v("min_points", s.min_points, "returns in the swept footprint that block it (fewer: noise)");
  v("stop_short_m", s.stop_short_m, "a blocked leg is driven up to this short of the obstacle");
  v("max_stops", s.max_stops,
    "stops in a row on the way to one view: the view is given up (no view near it again)");
  v("cell_m", s.cell_m,
    "cells of the obstacle test: a return more than grid.floor_tolerance_m above the lowest in "
    "its cell, or above any ground the grid allows, and below grid.robot_height_m");
}

template <class V>
void fields(FrontierSettings& s, V& v) {
  v("potential_scale", s.potential_scale, "cost per metre of path to the frontier (explore_lite)");
  v("gain_scale", s.gain_scale, "cost bonus per metre of frontier size (explore_lite)");
  v("min_frontier_size_m", s.min_frontier_size_m, "smaller frontiers are ignored");
  v("goal_radius_m", s.goal_radius_m,
    "the goal: the reachable cell nearest to the frontier's centroid within this of one of its "
    "cells");
  v("blacklist_radius_m", s.blacklist_radius_m,
    "frontiers whose goal lies this close to a failed goal are skipped");
}

template <class V>
void fields(VolumetricSettings& s, V& v) {
  v("resolution_m", s.map.resolution_m, "OctoMap voxel size");
  v("max_range_m", s.map.max_range_m,
    "insertion and gain range; no-returns clear free space up to it");
  v("ray_step_deg", s.map.ray_step_deg, "angular spacing of the gain rays over the sphere");
  v("candidates", s.candidates, "views sampled over the reachable floor per batch");
  v("max_candidates", s.max_candidates,
    "batches are drawn until a view sees min_gain_voxels, up to this many views");
  v("lambda_per_m", s.lambda_per_m, "gain * exp(-lambda * path length) (nbvplanner)");
  v("min_gain_voxels", s.min_gain_voxels, "no view seeing this many unknown voxels: done");
  v("min_z_m", s.map.min_z_m, "the explored volume's lower bound above the floor");
  v("max_z_m", s.map.max_z_m, "the explored volume's upper bound above the floor");
  v("seed", s.seed, "seed of the candidate sampling");
  v("threads", s.threads, "threads rating candidates; 0: all (clamped to the machine)");
}

template <class V>
void fields(SimSettings& s, V& v) {
  v("speed_m_s", s.speed_m_s, "driving speed (at most 1.5 m/s, the paper's platform)");
  v("turn_rate_deg_s", s.turn_rate_deg_s, "turning in place");
  v("robot_radius_m", s.robot_radius_m,
    "footprint for the collision check against the ground truth");
  v("robot_height_m", s.robot_height_m, "height of the footprint");
  v("step_tolerance_m", s.step_tolerance_m, "the floor under the robot may change by this much");
  v("odom_distance_sigma", s.odom_distance_sigma,
    "odometry: distance scale error (share), per move");
  v("odom_yaw_drift_deg_per_m", s.odom_yaw_drift_deg_per_m,
    "odometry: heading drift per metre driven");
  v("odom_yaw_sigma_per_rad", s.odom_yaw_sigma_per_rad,
    "odometry: turn scale error (share), per turn");
  v("seed", s.seed, "seed of the simulated noise (scanner and odometry); --seed sets it");
}

template <class V>
void fields(EvalSettings& s, V& v) {
  v("merge_resolution_m", s.merge_resolution_m,
    "the merged model keeps one point per cube of this size (Sec. V-A)");
  v("within_m", s.within_m,
    "reported: the share of model points at most this far from the surface");
  v("histogram_range_m", s.histogram_range_m, "the error histogram spans [-range, range]");
  v("histogram_bins", s.histogram_bins, "bins of the error histogram");
  v("error_clip_m", s.error_clip_m, "colours of the error top view saturate at this distance");
  v("top_view_m_per_px", s.top_view_m_per_px, "scale of the error top view");
  v("threads", s.threads, "threads for the distance queries; 0: all (clamped to the machine)");
}

template <class V>
void fields(LocalizerSettings& s, V& v) {
  auto& i = s.icp;
  v("method", i.method,
    "ICP variant: point_to_plane (default) or point_to_point (the paper's SVD)");
  v("association", i.association,
    "correspondences after the silhouette iterations: refine_projective (default: the k-d tree "
    "until an update at min_correspondence_m is small, then the target image's line/beam grid), "
    "nearest (k-d tree throughout) or projective (the grid throughout, O(1), fastest)");
  v("target_resolution_m", i.target_resolution_m,
    "a reference image is thinned to this constant resolution (Sec. I)");
  v("source_resolution_m", i.source_resolution_m,
    "the registered image's sample is thinned to this");
  v("silhouette_jump_m", i.silhouette_jump_m,
    "a range jump beyond this (+5% of the range) makes the nearer point a silhouette");
  v("silhouette_iterations", i.silhouette_iterations,
    "the first iterations register the silhouettes only (Sec. I)");
  v("coarse_sample_stride", i.coarse_sample_stride,
    "every n-th sample point until an update at min_correspondence_m is small, then all");
  v("max_iterations", i.max_iterations, "ICP iterations at most");
  v("max_correspondence_m", i.max_correspondence_m,
    "outlier threshold of the first iteration; it shrinks each iteration");
  v("min_correspondence_m", i.min_correspondence_m, "... down to this");
  v("shrink", i.shrink, "the threshold's factor per iteration");
  v("normal_radius_m", i.normal_radius_m, "neighbours a normal is fitted to (point_to_plane)");
  v("normal_planarity", i.normal_planarity,
    "a window has a normal when its smallest covariance eigenvalue is at most this share of the "
    "middle one (stricter: fewer tilted normals across corners)");
  v("converged_translation_m", i.converged_translation_m,
    "an update below this and converged_rotation_deg: converged");
  v("converged_rotation_deg", i.converged_rotation_deg, "see converged_translation_m");
  v("min_inliers", i.min_inliers, "fewer matched points: the registration is refused");
  v("min_overlap", i.min_overlap, "a smaller matched share of the sample: refused (no overlap)");
  v("max_rms_m", i.max_rms_m, "a larger residual: refused");
  v("max_correction_m", i.max_correction_m, "further from the odometry guess: refused (diverged)");
  v("max_correction_deg", i.max_correction_deg, "see max_correction_m");
  v("weak_constraint", i.weak_constraint,
    "a translation direction with less than this share of the strongest's information (a corridor) "
    "keeps the odometry guess");
  v("back_face_margin", i.back_face_margin,
    "a match onto a plane whose back faces the source's sensor by more than asin(this) is refused "
    "(the other face of a thin wall)");
  v("back_face_below_m", i.back_face_below_m,
    "... once the correspondence threshold is down to this");
  v("max_references", s.max_references,
    "earlier images each new image is registered against, by overlap (Sec. IV)");
  v("min_reference_overlap", s.min_reference_overlap,
    "share of the new image's footprint an earlier image must share");
  v("footprint_cell_m", s.footprint_cell_m, "cell size the footprints' overlap is counted on");
  v("cached_images", s.cached_images,
    "0: every image keeps its registration features; n: only the n least recently used do in a "
    "mission, the others are rebuilt from the map's stored returns when needed as references");
  v("max_image_reach_m", s.max_image_reach_m,
    "images further apart than twice this are not compared");
  v("yaw_retry_deg", s.yaw_retry_deg,
    "when every registration of an image failed: retry from guesses turned by multiples of this, "
    "within the odometry gate (two registrations must agree on the result); 0: never");
  v("odom_sigma_share", s.odom_sigma_share,
    "odometry model (edges and the registration gate): translation sigma per metre driven; unless "
    "set, sim.odom_distance_sigma");
  v("odom_yaw_sigma_deg_per_m", s.odom_yaw_sigma_deg_per_m,
    "odometry model: heading sigma per metre driven; unless set, sim.odom_yaw_drift_deg_per_m");
  v("odom_yaw_sigma_share", s.odom_yaw_sigma_share,
    "odometry model: heading sigma per radian turned; unless set, sim.odom_yaw_sigma_per_rad");
  v("min_sigma_m", s.min_sigma_m, "registration edges are never more certain than this");
  v("min_sigma_deg", s.min_sigma_deg, "see min_sigma_m");
  v("rebuild_change_m", s.rebuild_change_m,
    "a graph update moving an earlier image more rebuilds the map");
  v("graph_max_iterations", s.graph.max_iterations, "Ceres iterations of a pose graph update");
  v("graph_huber_loss", s.graph.huber_loss, "robust loss on whitened edge residuals; 0: none");
}

template <class V>
void sections(Config& c, V& v) {
  v.section("scanner", "RoSi scanner (Sec. I)", [&](auto& f) { fields(c.scanner, f); });
  v.section("floorplan", "floor plans and ROS maps extruded to 3D worlds",
            [&](auto& f) { fields(c.floorplan, f); });
  v.section("mesh", "triangle meshes and SDF worlds", [&](auto& f) { fields(c.mesh, f); });
  v.section("grid", "attributed 2D navigation grid (Sec. II)", [&](auto& f) { fields(c.grid, f); });
  v.section("doors", "door detection on the grid (Sec. IV)", [&](auto& f) { fields(c.doors, f); });
  v.section("regions", "the type of the region the explorer is in (Sec. IV)",
            [&](auto& f) { fields(c.regions, f); });
  v.section("segmentation",
            "rooms, corridors, halls and doors of a map (gridnbv segment, a mission's regions, "
            "regions.rule shape)",
            [&](auto& f) { fields(c.segmentation, f); });
  v.section("planner", "next-best-view rating and path planning (Sec. III)",
            [&](auto& f) { fields(c.planner, f); });
  v.section("explorer", "the exploration strategy (Sec. IV)",
            [&](auto& f) { fields(c.explorer, f); });
  v.section("safety",
            "the safety stop from the depth image (beyond the paper; Sec. I's one sensor)",
            [&](auto& f) { fields(c.safety, f); });
  v.section("frontier", "baseline planner: frontier exploration as in explore_lite",
            [&](auto& f) { fields(c.frontier, f); });
  v.section("volumetric", "baseline planner: volumetric next best view as in nbvplanner",
            [&](auto& f) { fields(c.volumetric, f); });
  v.section("sim", "the simulated robot", [&](auto& f) { fields(c.sim, f); });
  v.section("registration", "ICP and the pose graph: explorer.pose_source registration (Sec. I)",
            [&](auto& f) { fields(c.registration, f); });
  v.section("evaluation", "the model against ground truth (Sec. V-A)",
            [&](auto& f) { fields(c.evaluation, f); });
  v.section("limits", "what inputs may hold before they are refused (docs/limits.md)",
            [&](auto& f) { fields(c.limits, f); });
}

struct Loader {
  yamlu::Reader r;
  YAML::Node root;

  template <class Fn>
  void section(const char* name, const char*, Fn&& fn) {
    const YAML::Node n = root[name];
    if (!n) return;
    if (!n.IsMap()) r.fail(name, "expected a mapping");
    FieldLoader fl{r, n, name, {}};
    fn(fl);
    for (const auto& kv : n) {
      const std::string key = kv.first.as<std::string>();
      if (!fl.known.count(key)) r.fail(std::string(name) + "." + key, "unknown key");
    }
  }

  struct FieldLoader {
    const yamlu::Reader& r;
    YAML::Node n;
    std::string where;
    std::set<std::string> known;
    void operator()(const char* key, int& v, const char*) {
      known.insert(key);
      if (n[key]) v = r.to_int(n[key], where + "." + key);
    }
    void operator()(const char* key, double& v, const char*) {
      known.insert(key);
      if (n[key]) v = r.to_double(n[key], where + "." + key);
    }
    void operator()(const char* key, std::uint64_t& v, const char*) {
      known.insert(key);
      if (!n[key]) return;
      const int64_t x = r.to_int64(n[key], where + "." + key);
      if (x < 0) r.fail(where + "." + key, "must be >= 0");
      v = static_cast<std::uint64_t>(x);
    }
    void operator()(const char* key, bool& v, const char*) {
      known.insert(key);
      if (n[key]) v = r.to_bool(n[key], where + "." + key);
    }
    void operator()(const char* key, std::vector<std::array<double, 2>>& v, const char*) {
      known.insert(key);
      if (!n[key]) return;
      const std::string w = where + "." + key;
      if (!n[key].IsSequence()) r.fail(w, "expected a list of [x, y] pairs");
      v.clear();
      for (std::size_t i = 0; i < n[key].size(); ++i) {
        const Vec2 p = r.to_vec2(n[key][i], w + "[" + std::to_string(i) + "]");
        v.push_back({p.x(), p.y()});
      }
    }
    void operator()(const char* key, std::string& v, const char*) {
      known.insert(key);
      if (n[key]) v = r.to_string(n[key], where + "." + key);
    }
    template <class E>
    requires std::is_enum_v<E>
    void operator()(const char* key, E& v, const char*) {
      known.insert(key);
      if (!n[key]) return;
      const std::string s = r.to_string(n[key], where + "." + key);
      const auto parsed = parse_enum<E>(s);
      if (!parsed) r.fail(where + "." + key, "must be " + enum_choices<E>() + ", got '" + s + "'");
      v = *parsed;
    }
    void operator()(const char* key, std::vector<std::string>& v, const char*) {
      known.insert(key);
      if (!n[key]) return;
      if (!n[key].IsSequence()) r.fail(where + "." + key, "expected a list of strings");
      v.clear();
      for (std::size_t i = 0; i < n[key].size(); ++i)
        v.push_back(r.to_string(n[key][i], where + "." + key + "[" + std::to_string(i) + "]"));
    }
  };
};

struct Dumper {
  YAML::Emitter out;
  template <class Fn>
  void section(const char* name, const char* doc, Fn&& fn) {
    out << YAML::Key << name << YAML::Comment(doc) << YAML::Value << YAML::BeginMap;
    FieldDumper fd{out};
    fn(fd);
    out << YAML::EndMap;
  }
  struct FieldDumper {
    YAML::Emitter& out;
    template <class T>
    void operator()(const char* key, T& v, const char* doc) {
      out << YAML::Key << key << YAML::Value;
      if constexpr (std::is_same_v<T, std::vector<std::string>>) {
        out << YAML::Flow << YAML::BeginSeq;
        for (const auto& s : v) out << s;
        out << YAML::EndSeq;
      } else if constexpr (std::is_same_v<T, std::vector<std::array<double, 2>>>) {
        out << YAML::Flow << YAML::BeginSeq;
        for (const auto& p : v) out << YAML::Flow << YAML::BeginSeq << p[0] << p[1] << YAML::EndSeq;
        out << YAML::EndSeq;
      } else if constexpr (std::is_enum_v<T>) {
        out << enum_name(v);
      } else {
        out << v;
      }
      out << YAML::Comment(doc);
    }
  };
};

struct SectionNames {
  std::set<std::string>& k;
  template <class Fn>
  void section(const char* name, const char*, Fn&&) {
    k.insert(name);
  }
};

}  // namespace

void Config::validate() const {
  scanner.validate();
  limits.validate();
  auto bad = [](const std::string& key, const std::string& what) {
    throw Error("config", key + ": " + what);
  };
  const auto& f = floorplan;
  if (f.meters_per_pixel < 0) bad("floorplan.meters_per_pixel", "must be >= 0");
  if (!(f.wall_height_m > 0)) bad("floorplan.wall_height_m", "must be > 0");
  if (f.ceiling_height_m < 0) bad("floorplan.ceiling_height_m", "must be >= 0");
  if (!(f.door_height_m > 0 && f.door_height_m <= f.wall_height_m))
    bad("floorplan.door_height_m", "must lie in (0, wall_height_m]");
  if (!(f.door_min_width_m > 0 && f.door_min_width_m < f.door_max_width_m))
    bad("floorplan.door_min_width_m", "must be > 0 and below door_max_width_m");
  if (!(f.max_wall_thickness_m > 0)) bad("floorplan.max_wall_thickness_m", "must be > 0");
  if (!(f.door_side_margin_m >= 0 && f.door_side_margin_m < 10))
    bad("floorplan.door_side_margin_m", "must lie in [0, 10)");
  if (!(f.door_separation_radius_m >= 0 && f.door_separation_radius_m < 50))
    bad("floorplan.door_separation_radius_m", "must lie in [0, 50)");
  if (!(f.seal_gaps_below_m >= 0 && f.seal_gaps_below_m < 10))
    bad("floorplan.seal_gaps_below_m", "must lie in [0, 10)");
  if (!(f.entrances_below_m >= 0 && f.entrances_below_m < 20))
    bad("floorplan.entrances_below_m", "must lie in [0, 20)");
  if (!(f.free_thresh >= 0 && f.free_thresh < f.occupied_thresh && f.occupied_thresh <= 1))
    bad("floorplan.free_thresh", "need 0 <= free_thresh < occupied_thresh <= 1");
  if (!(mesh.unit_scale > 0)) bad("mesh.unit_scale", "must be > 0");
  exploration().validate();
  segmentation.validate();
  sim.validate();
  evaluation.validate();
}

void follow_odometry(LocalizerSettings& l, const SimSettings& s) {
  l.odom_sigma_share = std::max(s.odom_distance_sigma, 1e-3);
  l.odom_yaw_sigma_deg_per_m = std::max(s.odom_yaw_drift_deg_per_m, 1e-2);
  l.odom_yaw_sigma_share = std::max(s.odom_yaw_sigma_per_rad, 1e-3);
}

Config parse_config(const std::string& text, const std::string& source, Config base) {
  Loader l{yamlu::Reader{source}, yamlu::load_string(text, source)};
  if (l.root.IsNull()) return base;
  if (!l.root.IsMap()) l.r.fail("", "expected a mapping of sections");
  std::set<std::string> known;
  SectionNames names{known};
  sections(base, names);
  for (const auto& kv : l.root) {
    const std::string key = kv.first.as<std::string>();
    if (!known.count(key)) l.r.fail(key, "unknown section (see gridnbv config --dump)");
  }
  sections(base, l);
  {
    // The odometry model follows the simulated robot's errors where the file leaves it out (a
    // file that sets the sim's odometry to 5 % gets a 5 % model).
    const LocalizerSettings followed = localizer_for(base.sim);
    const YAML::Node reg = l.root["registration"];
    auto given = [&](const char* k) { return reg && reg.IsMap() && reg[k]; };
    if (!given("odom_sigma_share")) base.registration.odom_sigma_share = followed.odom_sigma_share;
    if (!given("odom_yaw_sigma_deg_per_m"))
      base.registration.odom_yaw_sigma_deg_per_m = followed.odom_yaw_sigma_deg_per_m;
    if (!given("odom_yaw_sigma_share"))
      base.registration.odom_yaw_sigma_share = followed.odom_yaw_sigma_share;
  }
  try {
    base.validate();
  } catch (const Error& e) {
    throw Error(source, e.what());
  }
  return base;
}

Config load_config(const std::string& path, Config base) {
  return parse_config(read_text_file(path), path, std::move(base));
}

std::string dump_config(const Config& c) {
  Config copy = c;
  Dumper d;
  d.out.SetDoublePrecision(15);  // 0.2, not 0.20000000000000001
  d.out << YAML::BeginMap;
  sections(copy, d);
  d.out << YAML::EndMap;
  return std::string("# gridnbv configuration: every key with its default (docs/config.md)\n") +
         d.out.c_str() + "\n";
}

}  // namespace gridnbv
