// gridnbv explore: the main job. A simulated robot explores a world with the strategy of Sec. IV
// and writes how (steps, events, trajectory, an animation) and how well (summary.json).
#include <cstdio>
#include <filesystem>

#include "common.hpp"
#include "gridnbv/core/error.hpp"
#include "gridnbv/mission/replay_mission.hpp"
#include "gridnbv/mission/simulated_mission.hpp"
#ifdef GRIDNBV_HAVE_ROS
#include "gridnbv_ros/bag_clouds.hpp"
#endif

namespace gridnbv::cli {

namespace {

// Where to look at the mission (docs/viewer.md), if it wrote its viewer.
void print_viewer(const std::string& out) {
  std::error_code ec;
  const std::filesystem::path index = std::filesystem::path(out) / "viewer" / "index.html";
  if (std::filesystem::is_regular_file(index, ec))
    std::printf("replay it: open %s in a browser\n",
                std::filesystem::absolute(index, ec).string().c_str());
}

void print_summary(const MissionReport& r, const std::string& out) {
  const ExplorationResult& x = r.exploration;
  const double mean = r.model_error ? r.model_error->all.mean_m : 0.0;
  const double std = r.model_error ? r.model_error->all.std_m : 0.0;
  std::printf(
      "%s, %s: %s (%s); %d scans, %.1f m, %.0f s mission, floor %.1f%%, walls %.1f%%, model "
      "error %.2f +- %.2f cm, ATE %.3f m, %d collisions -> %s/\n",
      r.world_name.c_str(), to_string(r.planner), x.finished ? "finished" : "NOT finished",
      x.finish_reason.c_str(), x.scans, x.path_length_m, x.mission_time_s, 100 * r.floor_coverage,
      100 * r.wall_coverage, 100 * mean, 100 * std, r.trajectory.ate_m, x.collisions, out.c_str());
  print_viewer(out);
}

struct ReplayCli {
  std::string bag, cloud_topic, odom_frame = "odom", base_frame = "base_link", odom_topic;
};

// explore --replay: the explorer on a rosbag's depth images and odometry (docs/ros.md, "Replay").
// Returns the exit status: 0 once the recording (or the explorer) is done, 2 for a mission that
// ended otherwise, 3 interrupted.
int replay(const ReplayCli& b, ReplayOptions o, const Config& c, bool quiet) {
#ifdef GRIDNBV_HAVE_ROS
  if (b.cloud_topic.empty())
    throw Error("--replay", "needs --cloud-topic, the sensor_msgs/PointCloud2 topic");
  ros1::BagImages bag(b.bag, {b.cloud_topic, b.odom_frame, b.base_frame, b.odom_topic, 100000},
                      c.scanner);
  bool mount_from_bag = false;
  const Iso3 mount = bag.T_base_sensor(c.scanner.T_base_sensor(), &mount_from_bag);
  if (!mount_from_bag)
    std::fprintf(stderr,
                 "warning: %s: no transform from %s to the clouds' frame: the scanner mounting "
                 "of the config (scanner.mount_*) is taken\n",
                 b.bag.c_str(), b.base_frame.c_str());
  LogRobot robot([&bag] { return bag.next(); }, mount, b.bag);
  o.source = b.bag;
  o.recorded = bag.messages();
  const ReplayReport r = run_replay_mission(robot, o, c, [&](const StepView& v) {
    if (!quiet)
      std::printf("step %3d  %-13s  scans %3d  explored %7.1f m2  path %6.1f m\n", v.step,
                  v.mode_name, v.so_far.scans, v.grid().explored_m2(), v.so_far.path_length_m);
  });
  const ExplorationResult& x = r.exploration;
  if (bag.skipped() > 0)
    std::printf("%s: %zu clouds left out (no odometry at their stamp)\n", b.bag.c_str(),
                bag.skipped());
  const ViewOffsetStats off = view_offset_stats(r.view_offsets);
  std::printf(
      "replay of %s, %s: %s (%s); %d of %zu images, %.1f m, %.0f s, %.1f m2 explored, %zu views "
      "decided (median %.2f m from where the recording went) -> %s/\n",
      b.bag.c_str(), to_string(r.planner), x.finished ? "finished" : "NOT finished",
      x.finish_reason.c_str(), x.scans, r.recorded, x.path_length_m, x.mission_time_s,
      r.explored_m2, off.views, off.median_m, o.out_dir.c_str());
  print_viewer(o.out_dir);
  return x.interrupted                       ? kExitInterrupted
         : (x.finished || x.recording_ended) ? 0
                                             : kExitNotFinished;
#else
  (void)o, (void)c, (void)quiet;
  throw Error(b.bag, "this gridnbv was built without ROS 1: make deps installs it (docs/ros.md)");
#endif
}

}  // namespace

void register_explore(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "explore", "explore a world with a simulated robot (the main job) and report how well");
  auto o = std::make_shared<CommonOptions>();
  auto m = std::make_shared<MissionOptions>();
  auto start = std::make_shared<std::string>();
  auto seed = std::make_shared<std::uint64_t>(1);
  auto quiet = std::make_shared<bool>(false);
  auto no_images = std::make_shared<bool>(false);
  auto planner = std::make_shared<std::string>();
  cmd->add_option("--world", m->world, "builtin:lab, builtin:clinic, or a world file")
      ->capture_default_str();
  cmd->add_option("--start", *start,
                  "start pose x,y,yaw_deg (default: the world's, or the inside rule for plans)");
  cmd->add_option("--seed", *seed, "seed of the simulated noise")->capture_default_str();
  cmd->add_option("--out", m->out_dir, "output folder")->capture_default_str();
  cmd->add_flag("--quiet", *quiet, "no progress lines");
  cmd->add_option("--planner", *planner,
                  "strand (the paper's, default), frontier (explore_lite) or volumetric "
                  "(nbvplanner)")
      ->check(CLI::IsMember(planner_names()));
  cmd->add_flag("--no-images", *no_images,
                "no steps/*.png and explore.gif (faster; the benchmark uses it)");
  auto no_returns = std::make_shared<std::string>("flag");
  cmd->add_flag("--save-images", m->save_images,
                "also write images/NNN.pcd: each depth image in the world frame by its final pose, "
                "VIEWPOINT the sensor's pose (and images/sensor_poses.tum)");
  cmd->add_option("--no-returns", *no_returns,
                  "in --save-images: flag (max range, returned = 0), nan or drop")
      ->capture_default_str();
  cmd->add_flag("--raw-model", m->raw_model,
                "model.ply with every return (large) instead of the merged model at "
                "evaluation.merge_resolution_m, the set the evaluation judges");
  auto no_viewer = std::make_shared<bool>(false);
  cmd->add_flag("--no-viewer", *no_viewer,
                "no viewer/ (the mission replayed in the browser, docs/viewer.md)");
  cmd->add_flag("--octomap", m->octomap,
                "also write octomap.bt: every image's rays by its final pose, at "
                "volumetric.map.resolution_m (octovis, octomap_server)");
  auto force = std::make_shared<bool>(false);
  auto resume = std::make_shared<std::string>();
  cmd->add_flag("--force", *force, "clear a non-empty --out folder first");
  cmd->add_option("--resume", *resume,
                  "continue the interrupted mission in this folder (its checkpoint.json); every "
                  "other option is the checkpoint's")
      ->excludes("--world", "--start", "--seed", "--out", "--planner", "--no-images", "--force");
  cmd->add_option("--checkpoint-every", m->checkpoint_every,
                  "images between two checkpoints (0: only at the end)")
      ->capture_default_str()
      ->check(CLI::Range(0, 1000000));
  auto rep = std::make_shared<ReplayCli>();
  cmd->add_option("--replay", rep->bag,
                  "run the explorer on a recorded mission: a rosbag's depth images (--cloud-topic) "
                  "and odometry (TF, or --odom-topic); the recording decides where the robot goes")
      ->excludes("--world", "--start", "--seed", "--resume", "--checkpoint-every");
  cmd->add_option("--cloud-topic", rep->cloud_topic,
                  "with --replay: the sensor_msgs/PointCloud2 topic of the depth images");
  cmd->add_option("--odom-frame", rep->odom_frame, "with --replay: the odometry frame of the TF")
      ->capture_default_str();
  cmd->add_option("--base-frame", rep->base_frame, "with --replay: the robot's base frame")
      ->capture_default_str();
  cmd->add_option("--odom-topic", rep->odom_topic,
                  "with --replay: a nav_msgs/Odometry topic instead of TF odom -> base");
  add_world_options(*cmd, *o);
  cmd->callback([=] {
    const StopOnSignals signals;
    const auto on_step = [&](const StepView& v, const CoveragePoint& p) {
      if (!*quiet)
        std::printf("step %3d  %-13s  scans %3d  floor %5.1f%%  walls %5.1f%%  path %6.1f m\n",
                    v.step, v.mode_name, p.scan, 100 * p.floor, 100 * p.walls, p.path_m);
    };
    const auto no_returns_mode = [&] {
      const auto nr = parse_enum<NoReturns>(*no_returns);
      if (!nr)
        throw Error("--no-returns",
                    "must be " + enum_choices<NoReturns>() + ", got '" + *no_returns + "'");
      return *nr;
    };
    if (!rep->bag.empty()) {
      Config c = make_config(*o);
      if (!planner->empty()) c.explorer.planner = *parse_enum<PlannerKind>(*planner);
      ReplayOptions ro;
      ro.out_dir = m->out_dir, ro.images = !*no_images, ro.octomap = m->octomap;
      ro.save_images = m->save_images, ro.no_returns = no_returns_mode();
      ro.raw_model = m->raw_model, ro.viewer = !*no_viewer;
      ro.folder = *force ? FolderUse::kForce : FolderUse::kNew;
      ro.stop = StopOnSignals::flag();
      exit_status() = replay(*rep, ro, c, *quiet);
      return;
    }
    for (const char* opt : {"--cloud-topic", "--odom-frame", "--base-frame", "--odom-topic"})
      if (cmd->count(opt) > 0) throw Error(opt, "only with --replay");
    MissionReport r;
    std::string out = m->out_dir;
    if (!resume->empty()) {
      if (!o->config_file.empty())
        throw Error("--resume", "takes the checkpoint's settings, not --config");
      out = *resume;
      r = resume_simulated_mission(*resume, StopOnSignals::flag(), on_step);
    } else {
      Config c = make_config(*o);
      c.sim.seed = *seed;
      if (!planner->empty()) c.explorer.planner = *parse_enum<PlannerKind>(*planner);
      MissionOptions options = *m;
      if (!start->empty()) options.start = parse_pose(*start, "--start");
      options.images = !*no_images, options.viewer = !*no_viewer;
      options.no_returns = no_returns_mode();
      options.warn = [&](const std::string& m) {
        std::fprintf(stderr, "warning: %s: %s\n", options.world.c_str(), m.c_str());
      };
      options.folder = *force ? FolderUse::kForce : FolderUse::kNew;
      options.stop = StopOnSignals::flag();
      r = run_simulated_mission(options, c, on_step);
    }
    print_summary(r, out);
    const ExplorationResult& x = r.exploration;
    exit_status() = x.interrupted ? kExitInterrupted : x.finished ? 0 : kExitNotFinished;
  });
}

}  // namespace gridnbv::cli
