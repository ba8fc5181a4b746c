#include "gridnbv/mission/replay_mission.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "gridnbv/core/error.hpp"
#include "gridnbv/io/atomic_file.hpp"
#include "gridnbv/mission/report_json.hpp"
#include "gridnbv/render/step_images.hpp"
#include "mission_files.hpp"

namespace gridnbv {

namespace fs = std::filesystem;

namespace {

std::optional<ViewOffset> offset_of(const StepView& v) {
  const ViewPlan* d = v.decision;
  if (!d || d->outcome != ViewPlan::Outcome::kView) return std::nullopt;
  ViewOffset o;
  o.scan = v.so_far.scans;
  o.view = {d->position.x(), d->position.y(), d->heading};
  o.recorded = v.pose;
  o.distance_m = std::hypot(o.view.x - o.recorded.x, o.view.y - o.recorded.y);
  o.heading_deg = std::abs(rad2deg(wrap_angle(o.view.yaw - o.recorded.yaw)));
  return o;
}

}  // namespace

ViewOffsetStats view_offset_stats(const std::vector<ViewOffset>& v) {
  ViewOffsetStats s;
  s.views = v.size();
  if (v.empty()) return s;
  std::vector<double> d;
  for (const auto& o : v) d.push_back(o.distance_m);
  std::sort(d.begin(), d.end());
  s.median_m = d[d.size() / 2], s.max_m = d.back();
  s.within_0_5_m =
      static_cast<double>(std::count_if(d.begin(), d.end(), [](double x) { return x <= 0.5; })) /
      static_cast<double>(d.size());
  return s;
}

ReplayReport run_replay_mission(LogRobot& robot, const ReplayOptions& o, const Config& c,
                                const std::function<void(const StepView&)>& progress) {
  if (c.explorer.pose_source == PoseSource::kGroundTruth)
    throw Error(o.source,
                "a recording has no ground truth: set explorer.pose_source to registration or "
                "odometry");
  ReplayReport r;
  r.source = o.source, r.recorded = o.recorded;
  r.planner = c.explorer.planner, r.pose_source = c.explorer.pose_source;
  r.config_yaml = dump_config(c);
  const MissionFolder folder(o.out_dir, o.folder);
  std::error_code ec;
  if (o.images) fs::create_directories(fs::path(o.out_dir) / "steps", ec);
  if (ec) throw Error(o.out_dir, "cannot create folder: " + ec.message());
  MissionSteps steps(o.out_dir, c, o.images, o.viewer, {});
  LiveLog log(folder);
  Explorer ex(robot, c.exploration());
  ex.stop_when(o.stop);
  if (o.octomap || o.save_images) ex.keep_no_returns();
  r.exploration = ex.run([&](const StepView& v) {
    if (const auto off = offset_of(v)) r.view_offsets.push_back(*off);
    if (progress) progress(v);
    steps.add(v, {v.so_far.scans, v.mode_name, std::nullopt, std::nullopt, v.grid().explored_m2(),
                  robot.clock_s(), v.so_far.path_length_m});
    log.append(v.so_far);
  });
  steps.finish_animation();
  if (ex.grid().empty())
    throw Error(o.source, "none of its " + std::to_string(r.exploration.scans) +
                              " depth images has a return: nothing was mapped (are the clouds "
                              "the scanner's, in its frame?)");
  write_mission_files(ex, r.exploration, c, o.out_dir,
                      {o.octomap, o.save_images, o.no_returns, o.raw_model},
                      [&](const PointCloud& slab, std::span<const std::uint32_t> first) {
                        steps.add_model(slab, first, {});
                      });
  steps.finish_viewer(ex, r.exploration, o.source, c);
  const NavGrid& g = ex.grid();
  r.explored_m2 = g.explored_m2();
  r.doors_found = find_doors(g, c.doors).size();
  r.map_regions = segment_final_grid(g, nullptr, c, o.out_dir);
  const nlohmann::json s = replay_summary_json(r);
  write_file_atomic((fs::path(o.out_dir) / "summary.json").string(),
                    [&](std::ostream& f) { f << s.dump(2) << '\n'; });
  return r;
}

}  // namespace gridnbv
