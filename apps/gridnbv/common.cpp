#include "common.hpp"

#include <csignal>
#include <fstream>
#include <sstream>

#include "gridnbv/core/error.hpp"
#include "gridnbv/io/poses_file.hpp"
#include "gridnbv/world/load.hpp"

namespace gridnbv::cli {

int& exit_status() {
  static int status = 0;
  return status;
}

namespace {
std::atomic<bool> g_stop{false};
static_assert(std::atomic<bool>::is_always_lock_free, "set from a signal handler");
extern "C" void on_stop_signal(int) { g_stop.store(true); }
}  // namespace

StopOnSignals::StopOnSignals() {
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sa.sa_flags = SA_RESETHAND;  // a second signal kills the process as usual
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

StopOnSignals::~StopOnSignals() {
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
}

const std::atomic<bool>* StopOnSignals::flag() { return &g_stop; }

void add_world_options(CLI::App& app, CommonOptions& o) {
  app.add_option("--config", o.config_file, "YAML config file (see gridnbv config --dump)");
  app.add_option("--meters-per-pixel", o.meters_per_pixel, "scale of a floor-plan bitmap");
  app.add_option("--unit-scale", o.unit_scale, "scale of mesh coordinates (0.001: mm)");
  app.add_option("--up-axis", o.up_axis, "up axis of mesh files: z or y");
  app.add_option("--unknown", o.unknown,
                 "unknown cells of plans and maps: solid (default), void or free");
  app.add_option("--model-path", o.model_paths,
                 "folder for model:// URIs of SDF worlds (repeatable)");
  app.add_flag("--skip-missing-models", o.skip_missing_models,
               "SDF worlds: skip models that cannot be found, with a warning");
  app.add_option("--ground-plane", o.ground_plane,
                 "a ground plane floors the building's footprint (default) or everywhere");
}

Config make_config(const CommonOptions& o) {
  Config c = o.config_file.empty() ? Config{} : load_config(o.config_file);
  if (o.meters_per_pixel != 0.0) c.floorplan.meters_per_pixel = o.meters_per_pixel;
  if (o.unit_scale != 0.0) c.mesh.unit_scale = o.unit_scale;
  if (!o.up_axis.empty()) {
    const auto axis = parse_enum<UpAxis>(o.up_axis);
    if (!axis) throw Error("--up-axis", "must be z or y, got '" + o.up_axis + "'");
    c.mesh.up_axis = *axis;
  }
  if (!o.unknown.empty()) {
    const auto u = parse_enum<UnknownCells>(o.unknown);
    if (!u) throw Error("--unknown", "must be solid, void or free, got '" + o.unknown + "'");
    c.floorplan.unknown = *u;
  }
  for (const auto& p : o.model_paths) c.mesh.model_paths.push_back(p);
  if (o.skip_missing_models) c.mesh.skip_missing_models = true;
  if (!o.ground_plane.empty()) {
    const auto g = parse_enum<GroundPlane>(o.ground_plane);
    if (!g)
      throw Error("--ground-plane",
                  "must be footprint or everywhere, got '" + o.ground_plane + "'");
    c.mesh.floor.ground_plane = *g;
  }
  c.validate();
  return c;
}

std::vector<std::string> planner_names() {
  std::vector<std::string> out;
  for (const auto& n : names_of(PlannerKind{})) out.push_back(n.name);
  return out;
}

World load_world_for_cli(const std::string& spec, const Config& c) {
  World w = load_world(spec, c.world_load());
  for (const auto& m : w.warnings)
    std::fprintf(stderr, "warning: %s: %s\n", spec.c_str(), m.c_str());
  return w;
}

std::vector<double> parse_numbers(const std::string& text, const std::string& option,
                                  const std::string& form) {
  const auto v = parse_csv_numbers(text);
  if (!v) throw Error(option, "'" + text + "' is not " + form + " (numbers)");
  return *v;
}

Pose2 parse_pose(const std::string& text, const std::string& option) {
  const std::vector<double> v = parse_numbers(text, option, "x,y,yaw_deg");
  if (v.size() != 2 && v.size() != 3) throw Error(option, "'" + text + "' is not x,y[,yaw_deg]");
  if (v.size() == 3 && std::abs(v[2]) > 3600)
    throw Error(option, "yaw " + text + ": must lie within +-3600 deg");
  for (int k = 0; k < 2; ++k)
    if (std::abs(v[k]) > 1e4) throw Error(option, "'" + text + "': x and y must lie within 10 km");
  return {v[0], v[1], v.size() == 3 ? wrap_angle(deg2rad(v[2])) : 0.0};
}

}  // namespace gridnbv::cli
