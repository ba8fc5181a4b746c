#include "gridnbv/mission/report_json.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "gridnbv/io/atomic_file.hpp"
#include "gridnbv/io/poses_file.hpp"
#include "gridnbv/version.hpp"

namespace gridnbv {

nlohmann::json error_stats_json(const ErrorStats& s) {
  return {{"points", s.points},       {"mean_m", s.mean_m},
          {"std_m", s.std_m},         {"rms_m", s.rms_m},
          {"median_m", s.median_m},   {"p95_m", s.p95_m},
          {"max_abs_m", s.max_abs_m}, {"within_share", s.within_share}};
}

nlohmann::json model_error_json(const ModelErrorResult& r, const EvalSettings& s) {
  nlohmann::json j = error_stats_json(r.all);
  j["within_m"] = s.within_m;
  j["merge_resolution_m"] = s.merge_resolution_m;
  j["regions"] = nlohmann::json::array();
  for (const auto& g : r.regions) {
    nlohmann::json e = error_stats_json(g.stats);
    e["name"] = g.name;
    e["type"] = g.type ? to_string(*g.type) : "";
    j["regions"].push_back(e);
  }
  return j;
}

namespace {

// `truth`: the final poses against the ground truth, where there is one.
nlohmann::json localization_json(PoseSource source, const ExplorationResult& x,
                                 const TrajectoryError* truth) {
  nlohmann::json loc;
  loc["pose_source"] = to_string(source);
  // Absolute trajectory error: every depth image's final pose against the truth (RMS).
  if (truth) {
    loc["ate_m"] = truth->ate_m;
    loc["ate_deg"] = truth->ate_deg;
    loc["max_error_m"] = truth->max_error_m;
  }
  const LocalizerStats& st = x.localization;
  if (source == PoseSource::kRegistration)
    loc["registration"] = {{"images", st.images},
                           {"accepted", st.accepted},
                           {"failed", st.failed},
                           {"no_reference", st.no_reference},
                           {"loop_edges", st.loop_edges},
                           {"optimizations", st.optimizations},
                           {"mean_rms_m", st.accepted ? st.rms_sum_m / st.accepted : 0.0},
                           {"icp_s", st.icp_s},
                           {"graph_s", st.graph_s},
                           {"map_rebuilds", x.map_rebuilds}};
  return loc;
}

nlohmann::json exploration_json(const ExplorationResult& x) {
  nlohmann::json s;
  s["finished"] = x.finished;
  s["interrupted"] = x.interrupted;
  s["recording_ended"] = x.recording_ended;
  s["finish_reason"] = x.finish_reason;
  s["modes"] = nlohmann::json::array();
  for (const auto& m : x.modes) s["modes"].push_back({{"mode", m.mode}, {"scans", m.scans}});
  s["scans"] = x.scans;
  s["path_length_m"] = x.path_length_m;
  s["mission_time_s"] = x.mission_time_s;
  s["compute_s"] = x.compute_s;
  s["planning"] = {{"decisions", x.decisions},
                   {"compute_s", x.planning_s},
                   {"per_decision_ms", x.decisions ? 1e3 * x.planning_s / x.decisions : 0.0}};
  s["regions"] = nlohmann::json::array();
  for (const auto& g : x.regions)
    s["regions"].push_back({{"type", to_string(g.type)},
                            {"spot", {g.spot.x(), g.spot.y()}},
                            {"no_return_share", g.no_return_share},
                            {"typed_area_m2", g.typed_area_m2},
                            {"width_m", g.width_m},
                            {"elongation", g.elongation},
                            {"neighbours", g.neighbours},
                            {"scans", g.scans},
                            {"area_m2", g.area_m2}});
  s["collisions"] = x.collisions;
  s["safety_stops"] = x.safety_stops;
  s["leftovers"] = nlohmann::json::array();
  for (const auto& l : x.leftovers)
    s["leftovers"].push_back({{"what", l.what}, {"reason", l.reason}});
  return s;
}

// The final grid's regions (regions.json has them whole).
nlohmann::json map_regions_json(const MissionRegions& m) {
  nlohmann::json j;
  j["regions"] = nlohmann::json::array();
  for (const auto& r : m.regions)
    j["regions"].push_back({{"id", r.id},
                            {"type", to_string(r.type)},
                            {"area_m2", r.area_m2},
                            {"centroid_m", {r.centroid_m.x(), r.centroid_m.y()}}});
  j["doors"] = m.doors;
  if (m.rooms) j["rooms_score"] = {{"recall", m.rooms->recall}, {"precision", m.rooms->precision}};
  if (m.door_score)
    j["doors_score"] = {{"precision", m.door_score->precision},
                        {"recall", m.door_score->recall},
                        {"found", m.door_score->found},
                        {"truth", m.door_score->truth}};
  return j;
}

}  // namespace

nlohmann::json milestones_json(std::span<const CoveragePoint> curve, double mission_time_s) {
  nlohmann::json j = nlohmann::json::object();
  nlohmann::json t99 = nullptr;
  for (const int share : {90, 95, 99}) {
    const auto p = std::find_if(curve.begin(), curve.end(), [&](const CoveragePoint& c) {
      return c.floor >= share / 100.0 - 1e-12;
    });
    const std::string key = "floor_" + std::to_string(share);
    j[key] = p == curve.end()
                 ? nlohmann::json(nullptr)
                 : nlohmann::json{{"scan", p->scan}, {"time_s", p->time_s}, {"path_m", p->path_m}};
    if (share == 99 && p != curve.end()) t99 = p->time_s;
  }
  j["after_floor_99_s"] =
      t99.is_null() ? nlohmann::json(nullptr) : nlohmann::json(mission_time_s - t99.get<double>());
  return j;
}

nlohmann::json summary_json(const MissionReport& r) {
  nlohmann::json s = exploration_json(r.exploration);
  s["gridnbv_version"] = GRIDNBV_VERSION;
  s["world"] = r.world;
  s["world_warnings"] = r.world_warnings;
  s["planner"] = to_string(r.planner);
  s["seed"] = r.seed;
  s["start"] = {{"x", r.start.x}, {"y", r.start.y}, {"yaw_deg", rad2deg(r.start.yaw)}};
  s["coverage"] = {{"floor", r.floor_coverage},
                   {"walls", r.wall_coverage},
                   {"reachable_floor_m2", r.reachable_floor_m2},
                   {"wall_samples", r.wall_samples}};
  s["model_error"] =
      r.model_error ? model_error_json(*r.model_error, r.evaluation) : nlohmann::json(nullptr);
  s["localization"] = localization_json(r.pose_source, r.exploration, &r.trajectory);
  s["doors_found"] = r.doors_found;
  s["map_regions"] = map_regions_json(r.map_regions);
  s["milestones"] = milestones_json(r.coverage_curve, r.exploration.mission_time_s);
  s["coverage_curve"] = nlohmann::json::array();
  for (const auto& p : r.coverage_curve)
    s["coverage_curve"].push_back({{"scan", p.scan},
                                   {"time_s", p.time_s},
                                   {"path_m", p.path_m},
                                   {"floor", p.floor},
                                   {"walls", p.walls}});
  s["config"] = r.config_yaml;  // `--config` takes it back as it is
  return s;
}

namespace {

nlohmann::json view_offsets_json(const std::vector<ViewOffset>& v) {
  const ViewOffsetStats st = view_offset_stats(v);
  nlohmann::json j;
  j["views"] = st.views;
  j["median_m"] = st.median_m;
  j["max_m"] = st.max_m;
  j["within_0_5_m"] = st.within_0_5_m;
  j["each"] = nlohmann::json::array();
  for (const auto& o : v)
    j["each"].push_back({{"scan", o.scan},
                         {"view", {o.view.x, o.view.y, rad2deg(o.view.yaw)}},
                         {"recorded", {o.recorded.x, o.recorded.y, rad2deg(o.recorded.yaw)}},
                         {"distance_m", o.distance_m},
                         {"heading_deg", o.heading_deg}});
  return j;
}

}  // namespace

nlohmann::json replay_summary_json(const ReplayReport& r) {
  const ExplorationResult& x = r.exploration;
  nlohmann::json s = exploration_json(x);
  s["gridnbv_version"] = GRIDNBV_VERSION;
  s["planner"] = to_string(r.planner);
  nlohmann::json rep;
  rep["source"] = r.source;
  rep["recorded_images"] = r.recorded;
  rep["replayed_images"] = x.scans;
  rep["left_images"] = r.recorded >= static_cast<std::size_t>(x.scans) ? r.recorded - x.scans : 0;
  rep["view_offsets"] = view_offsets_json(r.view_offsets);
  s["replay"] = rep;
  s["explored_m2"] = r.explored_m2;
  s["localization"] = localization_json(r.pose_source, x, nullptr);
  s["doors_found"] = r.doors_found;
  s["map_regions"] = map_regions_json(r.map_regions);
  s["config"] = r.config_yaml;
  return s;
}

const char* const kTrajectoryHeader =
    "scan,time_s,x,y,z,yaw_deg,qx,qy,qz,qw,final_x,final_y,final_z,final_yaw_deg,final_qx,final_qy,"
    "final_qz,final_qw,true_x,true_y,true_z,true_yaw_deg,true_qx,true_qy,true_qz,true_qw\n";

namespace {

// x, y, z, yaw_deg, qx, qy, qz, qw of base_link in map (z = 0: the robot stands on the floor).
void put_pose(std::ostream& f, const Pose2& p) {
  f << ',' << p.x << ',' << p.y << ",0," << rad2deg(p.yaw) << ",0,0," << std::sin(p.yaw / 2) << ','
    << std::cos(p.yaw / 2);
}

}  // namespace

// x, y, yaw: the estimate when the image was taken; final_*: after the last graph update (empty
// while the mission runs); true_*: the simulator's ground truth.
std::string trajectory_row(const ExplorationResult& r, std::size_t i) {
  std::ostringstream f;
  f << i + 1 << ',' << r.trajectory_t[i];
  put_pose(f, r.trajectory[i]);
  for (const auto* v : {&r.final_poses, &r.truth}) {
    if (i < v->size())
      put_pose(f, (*v)[i]);
    else
      f << ",,,,,,,,";
  }
  f << '\n';
  return f.str();
}

std::string event_line(const MissionEvent& e) {
  return nlohmann::json{{"step", e.step},
                        {"time_s", e.time_s},
                        {"mode", e.mode},
                        {"type", to_string(e.type)},
                        {"detail", e.detail}}
             .dump() +
         '\n';
}

void write_trajectory_csv(const std::string& path, const ExplorationResult& r) {
  write_file_atomic(path, [&](std::ostream& f) {
    f << kTrajectoryHeader;
    for (std::size_t i = 0; i < r.trajectory.size(); ++i) f << trajectory_row(r, i);
  });
}

void write_trajectory_tum(const std::string& path, std::span<const double> t_s,
                          std::span<const Pose2> poses) {
  std::vector<Iso3> T;
  for (const Pose2& p : poses) T.push_back(to_iso3(p));
  write_poses_tum(path, t_s, T, "gridnbv: base_link in map, docs/exploration.md");
}

void write_events_jsonl(const std::string& path, const ExplorationResult& r) {
  write_file_atomic(path, [&](std::ostream& f) {
    for (const auto& e : r.events) f << event_line(e);
  });
}

}  // namespace gridnbv
