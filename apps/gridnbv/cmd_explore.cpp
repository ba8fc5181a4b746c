// gridnbv explore: the main job. A simulated robot explores a world with the strategy of Sec. IV
// and writes how (steps, events, trajectory, an animation) and how well (summary.json).
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "common.hpp"
#include "gridnbv/core/error.hpp"
#include "gridnbv/eval/coverage.hpp"
#include "gridnbv/exploration/explorer.hpp"
#include "gridnbv/grid/ros_map.hpp"
#include "gridnbv/io/atomic_file.hpp"
#include "gridnbv/io/cloud_io.hpp"
#include "gridnbv/io/gif.hpp"
#include "gridnbv/io/png.hpp"
#include "gridnbv/render/coverage_image.hpp"
#include "gridnbv/render/error_images.hpp"
#include "gridnbv/render/plan_image.hpp"
#include "gridnbv/sim/simulated_robot.hpp"
#include "gridnbv/sim/start_poses.hpp"

namespace gridnbv::cli {

namespace {

struct Frame {
  ImageRgb img;
  Vec2 origin;
};

// Frames of a growing grid, placed on one canvas by their world origins.
std::vector<ImageRgb> align_frames(const std::vector<Frame>& frames, double px_m) {
  Vec2 lo = frames.front().origin, hi = lo;
  for (const auto& f : frames) {
    lo = lo.cwiseMin(f.origin);
    hi = hi.cwiseMax(f.origin + Vec2(f.img.width, f.img.height) * px_m);
  }
  const int w = static_cast<int>(std::ceil((hi.x() - lo.x()) / px_m)),
            h = static_cast<int>(std::ceil((hi.y() - lo.y()) / px_m));
  std::vector<ImageRgb> out;
  for (const auto& f : frames) {
    ImageRgb c(w, h, {70, 70, 70});
    const int ox = static_cast<int>(std::lround((f.origin.x() - lo.x()) / px_m));
    const int oy = h - static_cast<int>(std::lround((f.origin.y() - lo.y()) / px_m)) - f.img.height;
    for (int y = 0; y < f.img.height; ++y)
      for (int x = 0; x < f.img.width; ++x) c.set(ox + x, oy + y, f.img.get(x, y));
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace

void register_explore(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "explore", "explore a world with a simulated robot (the main job) and report how well");
  auto o = std::make_shared<CommonOptions>();
  auto world = std::make_shared<std::string>("builtin:lab");
  auto start = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>("out/explore");
  auto seed = std::make_shared<std::uint64_t>(1);
  auto quiet = std::make_shared<bool>(false);
  auto no_images = std::make_shared<bool>(false);
  auto planner = std::make_shared<std::string>();
  cmd->add_option("--world", *world, "builtin:lab, builtin:clinic, or a world file")
      ->capture_default_str();
  cmd->add_option("--start", *start,
                  "start pose x,y,yaw_deg (default: the world's, or the inside rule for plans)");
  cmd->add_option("--seed", *seed, "seed of the simulated noise")->capture_default_str();
  cmd->add_option("--out", *out, "output folder")->capture_default_str();
  cmd->add_flag("--quiet", *quiet, "no progress lines");
  cmd->add_option(
         "--planner", *planner,
         "strand (the paper's, default), frontier (explore_lite) or volumetric (nbvplanner)")
      ->check(CLI::IsMember({"strand", "frontier", "volumetric"}));
  cmd->add_flag("--no-images", *no_images,
                "no steps/*.png and explore.gif (faster; the benchmark uses it)");
  add_world_options(*cmd, *o);
  cmd->callback([=] {
    Config c = make_config(*o);
    c.sim.seed = *seed;
    if (!planner->empty()) c.explorer.planner = *parse_enum<PlannerKind>(*planner);
    const World w = load_world_for_cli(*world, c);
    const RayCaster rc(w.mesh);
    // Without a start in the world (meshes, SDF): the inside spot farthest from any surface.
    const auto default_start = start->empty() ? interior_start(w, rc) : std::nullopt;
    if (start->empty() && !default_start)
      throw Error(*world,
                  "the world has no start pose and no enclosed floor to start on: give --start "
                  "x,y,yaw_deg");
    const Pose2 start_pose = start->empty() ? *default_start : parse_pose(*start, "--start");
    namespace fs = std::filesystem;
    std::error_code ec;
    fs::create_directories(*no_images ? fs::path(*out) : fs::path(*out) / "steps", ec);
    if (ec) throw Error(*out, "cannot create folder: " + ec.message());

    const RosiScanner sc(c.scanner);
    SimulatedRobot robot(w, rc, sc, start_pose, c.sim);
    if (robot.collides({start_pose.x, start_pose.y}))
      throw Error("--start",
                  "the start pose collides with the world (inside a wall or too close to it)");
    CoverageSettings cs;
    cs.robot_radius_m = c.sim.robot_radius_m;
    cs.robot_height_m = c.grid.robot_height_m;
    CoverageReference cov(w, rc, start_pose, cs);
    Explorer ex(robot, c);
    nlohmann::json curve = nlohmann::json::array();
    std::vector<Frame> frames;
    const auto result = ex.run([&](const StepView& v) {
      const double walls = cov.add_model_points(v.new_points);
      const double floor = cov.floor_coverage(v.grid);
      curve.push_back({{"scan", v.so_far.scans},
                       {"time_s", robot.clock_s()},
                       {"path_m", v.so_far.path_length_m},
                       {"floor", floor},
                       {"walls", walls}});
      if (!*quiet)
        std::printf("step %3d  %-13s  scans %3d  floor %5.1f%%  walls %5.1f%%  path %6.1f m\n",
                    v.step, to_string(v.mode), v.so_far.scans, 100 * floor, 100 * walls,
                    v.so_far.path_length_m);
      if (*no_images) return;
      char name[32];
      std::snprintf(name, sizeof(name), "steps/%03d.png", v.so_far.scans);
      const auto doors = find_doors(v.grid, c.doors);
      NbvDecision none;
      const ImageRgb img =
          render_plan(v.grid, doors, v.decision ? *v.decision : none, v.pose, c.planner);
      write_png((fs::path(*out) / name).string(), img);
      frames.push_back(
          {render_plan(v.grid, doors, v.decision ? *v.decision : none, v.pose, c.planner, 1),
           v.grid.origin()});
      // At most ~60 frames in memory: beyond, every second one goes (the animation stays even).
      if (frames.size() > 60) {
        std::vector<Frame> kept;
        for (std::size_t i = 0; i < frames.size(); i += 2) kept.push_back(std::move(frames[i]));
        frames = std::move(kept);
      }
    });

    // The animation at one pixel per cell; legend columns differ with the grid, so frames are
    // aligned by their world origin (the legend strip is cropped away).
    for (auto& f : frames) {
      const int gw = f.img.width - 190;
      ImageRgb g(gw, f.img.height);
      for (int y = 0; y < f.img.height; ++y)
        for (int x = 0; x < gw; ++x) g.set(x, y, f.img.get(x, y));
      f.img = std::move(g);
    }
    if (!frames.empty())
      write_gif((fs::path(*out) / "explore.gif").string(), align_frames(frames, c.grid.cell_m), 60);
    frames.clear();
    frames.shrink_to_fit();

    // The model, the map, the trajectory, the events, the animation, the summary.
    std::vector<PointCloud> model = ex.clouds();  // world frame, by the final poses
    write_ply_points((fs::path(*out) / "model.ply").string(), model);
    write_ros_map(ex.grid(), (fs::path(*out) / "map.yaml").string());
    ex.grid().save((fs::path(*out) / "grid.gnbv").string());  // for gridnbv plan
    write_png((fs::path(*out) / "coverage.png").string(), render_coverage(cov, ex.grid()));
    write_file_atomic((fs::path(*out) / "trajectory.csv").string(), [&](std::ostream& f) {
      // x, y, yaw: the estimate when the image was taken; final_*: after the last graph update;
      // true_*: the simulator's ground truth.
      f << "scan,time_s,x,y,yaw_deg,final_x,final_y,final_yaw_deg,true_x,true_y,true_yaw_deg\n";
      for (std::size_t i = 0; i < result.trajectory.size(); ++i) {
        f << i + 1 << ',' << result.trajectory_t[i] << ',' << result.trajectory[i].x << ','
          << result.trajectory[i].y << ',' << rad2deg(result.trajectory[i].yaw);
        for (const auto* v : {&result.final_poses, &result.truth}) {
          if (i < v->size())
            f << ',' << (*v)[i].x << ',' << (*v)[i].y << ',' << rad2deg((*v)[i].yaw);
          else
            f << ",,,";
        }
        f << '\n';
      }
    });
    write_file_atomic((fs::path(*out) / "events.jsonl").string(), [&](std::ostream& f) {
      for (const auto& e : result.events)
        f << nlohmann::json{{"step", e.step},
                            {"time_s", e.time_s},
                            {"mode", e.mode},
                            {"type", e.type},
                            {"detail", e.detail}}
                 .dump()
          << '\n';
    });
    // Sec. V-A: the merged model against the ground-truth surface.
    const PointCloud merged = merge_model(model, c.evaluation.merge_resolution_m);
    model.clear();
    model.shrink_to_fit();
    nlohmann::json model_error = nullptr;
    if (!merged.empty()) {
      const SurfaceDistance surface(w.mesh);
      const ModelErrorResult me = evaluate_model(merged, w, surface, c.evaluation, "model");
      model_error = model_error_json(me, c.evaluation);
      write_png((fs::path(*out) / "model_error.png").string(),
                render_error_top_view(merged, me.distances, w, c.evaluation));
    }
    nlohmann::json s;
    s["world"] = *world;
    s["planner"] = to_string(c.explorer.planner);
    s["seed"] = *seed;
    s["start"] = {{"x", start_pose.x}, {"y", start_pose.y}, {"yaw_deg", rad2deg(start_pose.yaw)}};
    s["finished"] = result.finished;
    s["finish_reason"] = result.finish_reason;
    s["modes"] = nlohmann::json::array();
    for (const auto& m : result.modes) s["modes"].push_back({{"mode", m.mode}, {"scans", m.scans}});
    s["scans"] = result.scans;
    s["path_length_m"] = result.path_length_m;
    s["mission_time_s"] = result.mission_time_s;
    s["compute_s"] = result.compute_s;
    s["planning"] = {
        {"decisions", result.decisions},
        {"compute_s", result.planning_s},
        {"per_decision_ms", result.decisions ? 1e3 * result.planning_s / result.decisions : 0.0}};
    s["coverage"] = {{"floor", curve.empty() ? 0.0 : curve.back()["floor"].get<double>()},
                     {"walls", cov.wall_coverage()},
                     {"reachable_floor_m2", cov.reachable_floor_m2()},
                     {"wall_samples", cov.wall_samples()}};
    s["model_error"] = model_error;
    {
      // Absolute trajectory error: every depth image's final pose against the truth (RMS).
      nlohmann::json loc;
      loc["pose_source"] = to_string(c.explorer.pose_source);
      const std::size_t n = std::min(result.final_poses.size(), result.truth.size());
      double se = 0, sa = 0, worst = 0;
      for (std::size_t i = 0; i < n; ++i) {
        const double e = std::hypot(result.final_poses[i].x - result.truth[i].x,
                                    result.final_poses[i].y - result.truth[i].y);
        const double a =
            rad2deg(std::abs(wrap_angle(result.final_poses[i].yaw - result.truth[i].yaw)));
        se += e * e, sa += a * a, worst = std::max(worst, e);
      }
      loc["ate_m"] = n ? std::sqrt(se / n) : 0.0;
      loc["ate_deg"] = n ? std::sqrt(sa / n) : 0.0;
      loc["max_error_m"] = worst;
      const auto& st = result.localization;
      if (c.explorer.pose_source == PoseSource::kRegistration)
        loc["registration"] = {{"images", st.images},
                               {"accepted", st.accepted},
                               {"failed", st.failed},
                               {"no_reference", st.no_reference},
                               {"loop_edges", st.loop_edges},
                               {"optimizations", st.optimizations},
                               {"mean_rms_m", st.accepted ? st.rms_sum_m / st.accepted : 0.0},
                               {"icp_s", st.icp_s},
                               {"graph_s", st.graph_s},
                               {"map_rebuilds", result.map_rebuilds}};
      s["localization"] = loc;
    }
    s["regions"] = nlohmann::json::array();
    for (const auto& r : result.regions)
      s["regions"].push_back({{"type", to_string(r.type)},
                              {"spot", {r.spot.x(), r.spot.y()}},
                              {"no_return_share", r.no_return_share},
                              {"scans", r.scans},
                              {"area_m2", r.area_m2}});
    s["doors_found"] = find_doors(ex.grid(), c.doors).size();
    s["collisions"] = result.collisions;
    s["leftovers"] = nlohmann::json::array();
    for (const auto& l : result.leftovers)
      s["leftovers"].push_back({{"what", l.what}, {"reason", l.reason}});
    s["coverage_curve"] = curve;
    write_file_atomic((fs::path(*out) / "summary.json").string(),
                      [&](std::ostream& f) { f << s.dump(2) << '\n'; });
    std::printf(
        "%s, %s: %s (%s); %d scans, %.1f m, %.0f s mission, floor %.1f%%, walls %.1f%%, model "
        "error %.2f +- %.2f cm, "
        "ATE %.3f m, %d collisions -> %s/\n",
        w.name.c_str(), to_string(c.explorer.planner),
        result.finished ? "finished" : "NOT finished", result.finish_reason.c_str(), result.scans,
        result.path_length_m, result.mission_time_s, 100 * s["coverage"]["floor"].get<double>(),
        100 * cov.wall_coverage(),
        model_error.is_null() ? 0.0 : 100 * model_error["mean_m"].get<double>(),
        model_error.is_null() ? 0.0 : 100 * model_error["std_m"].get<double>(),
        s["localization"]["ate_m"].get<double>(), result.collisions, out->c_str());
  });
}

}  // namespace gridnbv::cli
