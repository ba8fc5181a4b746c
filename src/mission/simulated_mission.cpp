#include "gridnbv/mission/simulated_mission.hpp"

#include <filesystem>

#include "gridnbv/core/error.hpp"
#include "gridnbv/core/format.hpp"
#include "gridnbv/eval/coverage.hpp"
#include "gridnbv/io/atomic_file.hpp"
#include "gridnbv/io/png.hpp"
#include "gridnbv/io/text_file.hpp"
#include "gridnbv/mission/report_json.hpp"
#include "gridnbv/render/coverage_image.hpp"
#include "gridnbv/render/error_images.hpp"
#include "gridnbv/sim/simulated_robot.hpp"
#include "gridnbv/sim/start_poses.hpp"
#include "gridnbv/world/load.hpp"
#include "mission_files.hpp"

namespace gridnbv {

namespace {

namespace fs = std::filesystem;

Pose2 start_pose(const MissionOptions& o, const World& w, const RayCaster& rc) {
  if (o.start) return *o.start;
  // Without a start in the world (meshes, SDF): the inside spot farthest from any surface.
  const auto s = interior_start(w, rc);
  if (!s)
    throw Error(o.world,
                "the world has no start pose and no enclosed floor to start on: give --start "
                "x,y,yaw_deg");
  return *s;
}

// The start must stand on the world's floor, clear of obstacles, inside the building (a plan's
// inside, docs/world-format.md).
void check_start(const Pose2& s, const World& w, const SimulatedRobot& robot,
                 const std::string& source) {
  const Vec2 p(s.x, s.y);
  const std::string at = "the start " + fmt_xy(p);
  if (robot.in_solid(p))
    throw Error(source, at + " is inside an obstacle (a solid: a wall, or unknown space of a map)");
  switch (robot.contact(p)) {
    case SimulatedRobot::Contact::kObstacle:
      throw Error(source, at + " is in an obstacle or closer to one than the robot's radius");
    case SimulatedRobot::Contact::kNoFloor:
      throw Error(source, at + " has no floor under it (outside the world, a step or a hole)");
    case SimulatedRobot::Contact::kNone:
      break;
  }
  if (!w.inside.contains(p))
    throw Error(source, at + " is outside the building (the plan's inside, docs/world-format.md)");
}

// Sec. V-A: the merged model against the ground-truth surface, and its picture, a slab of the
// model at a time as model.ply is written (neither the merged model nor its distances are held
// whole).
class ModelJudge {
 public:
  ModelJudge(const CloudVisitor& clouds, const World& w, const EvalSettings& s) : surface_(w.mesh) {
    // The picture: the world and the model's points within 5 m of it (a stray point does not
    // make it huge).
    const Bounds3 wb = w.bounds();
    const Vec3 lo = wb.min - Vec3::Constant(5.0), hi = wb.max + Vec3::Constant(5.0);
    Bounds3 b = wb;
    bool any = false;
    clouds([&](const PointCloud& c) {
      for (const auto& p : c.points)
        b.extend(p.cast<double>().cwiseMax(lo).cwiseMin(hi)), any = true;
    });
    if (!any) return;
    ev_.emplace(w, surface_, s, "model");
    top_.emplace(b, w, s);
  }
  // The slab's signed distances (empty where the world gave nothing to judge against).
  std::vector<float> add(const PointCloud& slab) {
    if (!ev_) return {};
    std::vector<float> d = ev_->add(slab.points);
    top_->add(slab.points, d);
    return d;
  }
  void finish(MissionReport& r, const std::string& dir) const {
    if (!ev_) return;
    r.model_error = ev_->finish();
    write_png((fs::path(dir) / "model_error.png").string(), top_->image(&r.model_error->all));
  }

 private:
  SurfaceDistance surface_;
  std::optional<ModelEvaluator> ev_;
  std::optional<ErrorTopView> top_;
};

// The mission's files, its model's error, its regions and the summary.
void write_outputs(MissionReport& r, const Explorer& ex, const CoverageReference& cov,
                   const World& w, const Config& c, const std::string& dir, const MissionOptions& o,
                   MissionSteps& steps) {
  auto file = [&](const char* name) { return (fs::path(dir) / name).string(); };
  ModelJudge judge(ex.map().world_model(), w, c.evaluation);
  write_mission_files(ex, r.exploration, c, dir,
                      {o.octomap, o.save_images, o.no_returns, o.raw_model},
                      [&](const PointCloud& slab, std::span<const std::uint32_t> first) {
                        steps.add_model(slab, first, judge.add(slab));
                      });
  judge.finish(r, dir);
  steps.finish_viewer(ex, r.exploration, w.name, c);
  write_png(file("coverage.png"), render_coverage(cov, ex.grid(), cov.wall_coverage()));
  r.doors_found = find_doors(ex.grid(), c.doors).size();
  r.map_regions = segment_final_grid(ex.grid(), &w, c, dir);
  const nlohmann::json s = summary_json(r);
  write_file_atomic(file("summary.json"), [&](std::ostream& f) { f << s.dump(2) << '\n'; });
}

}  // namespace

namespace {

// checkpoint.json: what resume_simulated_mission needs to run the mission again, and the pose of
// every image so far to check the replay against.
void write_checkpoint(const MissionOptions& o, const std::string& world_as_given, const Config& c,
                      const ExplorationResult& x, bool ended, const std::string& path) {
  nlohmann::json j;
  j["gridnbv_checkpoint"] = 1;
  j["world"] = world_as_given;
  std::error_code ec;  // and a world file by its absolute path: --resume may run from elsewhere
  j["world_path"] = fs::is_regular_file(o.world, ec) ? fs::absolute(o.world).string() : o.world;
  j["start"] = o.start ? nlohmann::json{o.start->x, o.start->y, o.start->yaw} : nlohmann::json();
  j["images"] = o.images;
  j["octomap"] = o.octomap;
  j["save_images"] = o.save_images;
  j["raw_model"] = o.raw_model;
  j["viewer"] = o.viewer;
  j["no_returns"] = enum_name(o.no_returns);
  j["checkpoint_every"] = o.checkpoint_every;
  j["config"] = dump_config(c);
  j["scans"] = x.scans;
  j["ended"] = ended;
  j["poses"] = nlohmann::json::array();
  for (const auto& p : x.trajectory) j["poses"].push_back({p.x, p.y, p.yaw});
  write_file_atomic(path, [&](std::ostream& f) { f << j.dump() << '\n'; });
}

struct Replay {
  std::string source;  // the checkpoint
  std::string world;   // the world as the interrupted mission was given it
  std::vector<Pose2> poses;
};

MissionReport run_mission(
    const MissionOptions& o, const Config& c, const Replay* replay,
    const std::function<void(const StepView&, const CoveragePoint&)>& progress) {
  const World w = load_world(o.world, c.world_load());
  const RayCaster rc(w.mesh);
  MissionReport r;
  r.world = replay ? replay->world : o.world, r.world_name = w.name, r.seed = c.sim.seed;
  r.world_warnings = w.warnings;
  if (o.warn)
    for (const auto& m : w.warnings) o.warn(m);
  r.planner = c.explorer.planner, r.pose_source = c.explorer.pose_source;
  r.evaluation = c.evaluation;
  r.config_yaml = dump_config(c);
  r.start = start_pose(o, w, rc);
  const RosiScanner scanner(c.scanner);
  SimulatedRobot robot(w, rc, scanner, r.start, c.sim);
  check_start(r.start, w, robot, o.start ? "--start" : o.world);
  const MissionFolder folder(o.out_dir, replay ? FolderUse::kResume : o.folder);
  std::error_code ec;
  if (o.images) fs::create_directories(fs::path(o.out_dir) / "steps", ec);
  if (ec) throw Error(o.out_dir, "cannot create folder: " + ec.message());
  if (replay) r.resumed_at = static_cast<int>(replay->poses.size());

  CoverageReference cov(w, rc, r.start, c.coverage());
  MissionSteps steps(o.out_dir, c, o.images, o.viewer, o.warn);
  LiveLog log(folder);
  Explorer ex(robot, c.exploration());
  ex.stop_when(o.stop);
  if (o.octomap || o.save_images) ex.keep_no_returns();
  const std::string checkpoint = folder.file("checkpoint.json");
  r.exploration = ex.run([&](const StepView& v) {
    const CoveragePoint p{v.so_far.scans, robot.clock_s(), v.so_far.path_length_m,
                          cov.floor_coverage(v.grid()), cov.add_model_points(v.new_points)};
    r.coverage_curve.push_back(p);
    const std::size_t i = static_cast<std::size_t>(v.so_far.scans) - 1;
    const bool replayed = replay && i < replay->poses.size();
    if (replayed) {
      const Pose2& want = replay->poses[i];
      if (std::abs(want.x - v.pose.x) > 1e-9 || std::abs(want.y - v.pose.y) > 1e-9 ||
          std::abs(wrap_angle(want.yaw - v.pose.yaw)) > 1e-9)
        throw Error(replay->source, "the mission took another course at depth image " +
                                        std::to_string(i + 1) +
                                        " (another gridnbv build, or changed input files): "
                                        "cannot resume it");
    }
    if (progress && !replayed) progress(v, p);
    steps.add(v, {v.so_far.scans, v.mode_name, p.floor, p.walls, v.grid().explored_m2(),
                  robot.clock_s(), v.so_far.path_length_m});
    log.append(v.so_far);
    if (o.checkpoint_every > 0 && v.so_far.scans % o.checkpoint_every == 0)
      write_checkpoint(o, r.world, c, v.so_far, false, checkpoint);
  });
  // Interrupted again while replaying: written as any interrupted mission, resumable again.
  if (replay && !r.exploration.interrupted && r.exploration.scans < r.resumed_at)
    throw Error(replay->source, "the mission ended at depth image " +
                                    std::to_string(r.exploration.scans) + ", before the " +
                                    std::to_string(r.resumed_at) + " the checkpoint holds");
  steps.finish_animation();
  r.floor_coverage = r.coverage_curve.empty() ? 0.0 : r.coverage_curve.back().floor;
  r.wall_coverage = cov.wall_coverage();
  r.reachable_floor_m2 = cov.reachable_floor_m2();
  r.wall_samples = cov.wall_samples();
  r.trajectory = trajectory_error(r.exploration.final_poses, r.exploration.truth);
  write_outputs(r, ex, cov, w, c, o.out_dir, o, steps);
  write_checkpoint(o, r.world, c, r.exploration, !r.exploration.interrupted, checkpoint);
  return r;
}

}  // namespace

MissionReport run_simulated_mission(
    const MissionOptions& o, const Config& c,
    const std::function<void(const StepView&, const CoveragePoint&)>& progress) {
  return run_mission(o, c, nullptr, progress);
}

MissionReport resume_simulated_mission(
    const std::string& dir, const std::atomic<bool>* stop,
    const std::function<void(const StepView&, const CoveragePoint&)>& progress) {
  Replay replay;
  replay.source = (fs::path(dir) / "checkpoint.json").string();
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(read_text_file(replay.source));
  } catch (const nlohmann::json::exception& e) {
    throw Error(replay.source, std::string("not a checkpoint: ") + e.what());
  }
  MissionOptions o;
  Config c;
  try {
    if (j.value("gridnbv_checkpoint", 0) != 1) throw Error(replay.source, "not a checkpoint");
    if (j.at("ended").get<bool>())
      throw Error(replay.source, "the mission ended (summary.json): nothing to resume");
    replay.world = j.at("world").get<std::string>();
    o.world = j.value("world_path", replay.world);
    if (!j.at("start").is_null())
      o.start = Pose2{j["start"][0].get<double>(), j["start"][1].get<double>(),
                      j["start"][2].get<double>()};
    o.images = j.at("images").get<bool>();
    o.octomap = j.value("octomap", false);
    o.save_images = j.value("save_images", false);
    o.raw_model = j.value("raw_model", false);
    o.viewer = j.value("viewer", true);
    o.no_returns = parse_enum<NoReturns>(j.value("no_returns", "flag")).value_or(NoReturns::kFlag);
    o.checkpoint_every = j.at("checkpoint_every").get<int>();
    c = parse_config(j.at("config").get<std::string>(), replay.source);
    for (const auto& p : j.at("poses"))
      replay.poses.push_back({p.at(0).get<double>(), p.at(1).get<double>(), p.at(2).get<double>()});
  } catch (const nlohmann::json::exception& e) {
    throw Error(replay.source, std::string("malformed checkpoint: ") + e.what());
  }
  o.out_dir = dir;
  o.stop = stop;
  return run_mission(o, c, &replay, progress);
}

}  // namespace gridnbv
