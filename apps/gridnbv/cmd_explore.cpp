// gridnbv explore: the main job. A simulated robot explores a world with the strategy of Sec. IV
// and writes how (steps, events, trajectory, an animation) and how well (summary.json).
#include <cstdio>

#include "common.hpp"
#include "gridnbv/core/error.hpp"
#include "gridnbv/mission/simulated_mission.hpp"

namespace gridnbv::cli {

namespace {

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
  add_world_options(*cmd, *o);
  cmd->callback([=] {
    const StopOnSignals signals;
    const auto on_step = [&](const StepView& v, const CoveragePoint& p) {
      if (!*quiet)
        std::printf("step %3d  %-13s  scans %3d  floor %5.1f%%  walls %5.1f%%  path %6.1f m\n",
                    v.step, v.mode_name, p.scan, 100 * p.floor, 100 * p.walls, p.path_m);
    };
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
      options.images = !*no_images;
      const auto nr = parse_enum<NoReturns>(*no_returns);
      if (!nr)
        throw Error("--no-returns",
                    "must be " + enum_choices<NoReturns>() + ", got '" + *no_returns + "'");
      options.no_returns = *nr;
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
