#include "mission_files.hpp"

#include <filesystem>

#include "gridnbv/core/error.hpp"
#include "gridnbv/grid/ros_map.hpp"
#include "gridnbv/io/poses_file.hpp"
#include "gridnbv/mission/model_file.hpp"
#include "gridnbv/mission/report_json.hpp"
#include "gridnbv/mission/segment_files.hpp"

namespace gridnbv {

namespace {

namespace fs = std::filesystem;

// images/: each depth image in the world frame by its final pose (returns and, kept for this,
// no-returns), and the sensor poses as TUM.
void write_image_clouds(const MapModel& map, const std::string& dir, NoReturns mode,
                        std::span<const double> t_s) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw Error(dir, "cannot create folder: " + ec.message());
  std::vector<Iso3> poses;
  for (std::size_t i = 0; i < map.images(); ++i) {
    PointCloud c = map.sensor_image(i).cloud;
    c.returned.assign(c.size(), 1);
    c.append(map.no_returns(i));
    const Iso3 T = map.sensor_pose(i);
    c.transform(T);
    char name[32];
    std::snprintf(name, sizeof name, "%03zu.pcd", i + 1);
    write_cloud((fs::path(dir) / name).string(), c, CloudWriteOptions{std::nullopt, mode, T});
    poses.push_back(T);
  }
  write_poses_tum((fs::path(dir) / "sensor_poses.tum").string(), t_s, poses,
                  "gridnbv: the sensor in map, the final estimate");
}

}  // namespace

void write_mission_files(const Explorer& ex, const ExplorationResult& x, const Config& c,
                         const std::string& dir, const MissionFiles& f,
                         const MergedSlabFn& each_merged_slab) {
  auto file = [&](const char* name) { return (fs::path(dir) / name).string(); };
  // World frame, by the final poses; one image at a time.
  write_model_ply(file("model.ply"), ex.map().world_model(), c.evaluation.merge_resolution_m,
                  f.raw_model, each_merged_slab);
  write_ros_map(ex.grid(), file("map.yaml"));
  ex.grid().save(file("grid.gnbv"));  // for gridnbv plan
  write_trajectory_csv(file("trajectory.csv"), x);
  write_trajectory_tum(file("trajectory.tum"), x.trajectory_t, x.final_poses);
  if (!x.truth.empty()) write_trajectory_tum(file("trajectory_truth.tum"), x.trajectory_t, x.truth);
  write_events_jsonl(file("events.jsonl"), x);
  if (f.octomap) ex.map().volume_of_images(c.volumetric.map).write_bt(file("octomap.bt"));
  if (f.save_images) write_image_clouds(ex.map(), file("images"), f.no_returns, x.trajectory_t);
}

MissionRegions segment_final_grid(const NavGrid& g, const World* w, const Config& c,
                                  const std::string& dir) {
  MissionRegions out;
  if (g.empty()) return out;
  const SegmentSource src = segment_source_from_grid(g, (fs::path(dir) / "grid.gnbv").string());
  const Segmentation seg = segment_free_space(src.map, c.segmentation);
  nlohmann::json extra = nlohmann::json::object();
  if (w && !w->rooms.empty()) {
    out.rooms = score_segmentation(seg.label, ground_truth_from_rooms(w->rooms, src));
    extra["rooms_score"] = {{"recall", out.rooms->recall}, {"precision", out.rooms->precision}};
  }
  std::vector<Vec2> found, truth;
  for (const auto& d : seg.doors)
    found.push_back(src.frame.to_metres(d.center_px.x(), d.center_px.y()));
  if (w)
    for (const auto& d : w->doors) truth.push_back(d.center);
  if (!truth.empty()) {
    out.door_score = score_doors(found, truth);
    extra["doors_score"] = {{"precision", out.door_score->precision},
                            {"recall", out.door_score->recall}};
  }
  write_segmentation(dir, "regions", seg, src, extra);
  for (const auto& r : seg.regions)
    out.regions.push_back(
        {r.id, r.type, r.area_m2, src.frame.to_metres(r.centroid_px.x(), r.centroid_px.y())});
  out.doors = seg.doors.size();
  return out;
}

MissionSteps::MissionSteps(const std::string& dir, const Config& c, bool images, bool viewer,
                           const std::function<void(const std::string&)>& warn)
    : images_on_(images), doors_(c.doors), images_(dir) {
  if (!viewer) return;
  if (viewer_script().empty()) {
    if (warn)
      warn("this gridnbv was built without the replay viewer (GRIDNBV_VIEWER=OFF): no viewer/");
    return;
  }
  viewer_.emplace(dir);
}

void MissionSteps::add(const StepView& v, const StepFigures& f) {
  if ((!images_on_ && !viewer_) || v.grid().empty()) return;
  const std::vector<GridDoor> doors = find_doors(v.grid(), doors_);  // once for both
  if (images_on_) images_.add(v.grid(), doors, v.decision, v.pose, v.so_far.trajectory, f);
  if (!viewer_) return;
  std::vector<TypedSpot> typed;
  for (const auto& r : v.so_far.regions) typed.push_back({r.spot, r.type});
  viewer_->add_step(v.grid(), doors, v.decision, v.pose, f, typed);
}

void MissionSteps::add_model(const PointCloud& slab, std::span<const std::uint32_t> first_image,
                             std::span<const float> signed_m) {
  if (viewer_) viewer_->add_model(slab, first_image, signed_m);
}

void MissionSteps::finish_viewer(const Explorer& ex, const ExplorationResult& x,
                                 const std::string& world_name, const Config& c) {
  if (!viewer_) return;
  viewer_->finish({world_name, enum_name(c.explorer.planner), x.finish_reason, x.scans,
                   c.safety.footprint_radius_m, ex.map().T_base_sensor(),
                   c.evaluation.merge_resolution_m});
  viewer_.reset();
}

}  // namespace gridnbv
