#pragma once
// Options shared by the subcommands of the gridnbv CLI.
#include <CLI/CLI.hpp>
#include <atomic>
#include <string>

#include "gridnbv/config/config.hpp"
#include "gridnbv/world/world.hpp"

namespace gridnbv::cli {

struct CommonOptions {
  std::string config_file;
  double meters_per_pixel = 0.0;
  double unit_scale = 0.0;
  std::string up_axis;
  std::string unknown;
  std::vector<std::string> model_paths;
  bool skip_missing_models = false;
  std::string ground_plane;
};

// --config and the world-loading options, on a subcommand that loads worlds.
void add_world_options(CLI::App& app, CommonOptions& o);
// The config file (if any) with the command-line overrides applied, validated.
Config make_config(const CommonOptions& o);
// The planners' names, for --planner.
std::vector<std::string> planner_names();
World load_world_for_cli(const std::string& spec, const Config& c);
// A comma-separated list of finite numbers; Error(option, "... is not <form>") otherwise.
std::vector<double> parse_numbers(const std::string& text, const std::string& option,
                                  const std::string& form);
// "x,y,yaw_deg" -> Pose2 (yaw in degrees on the command line).
Pose2 parse_pose(const std::string& text, const std::string& option);

// Exit statuses (docs/exploration.md): 0 finished, 1 an error, these for a mission that ended
// without finishing (a collision, the step limit) and for one stopped by SIGINT or SIGTERM.
inline constexpr int kExitNotFinished = 2;
inline constexpr int kExitInterrupted = 3;
// What main returns once the subcommand's callback is done (0 unless a callback sets it).
int& exit_status();

// Until the returned guard goes, SIGINT and SIGTERM set the flag instead of killing the process
// (a second one kills it); the flag is what Explorer::stop_when reads.
struct StopOnSignals {
  StopOnSignals();
  ~StopOnSignals();
  static const std::atomic<bool>* flag();
};

void register_world(CLI::App& app);
void register_scan(CLI::App& app);
void register_config(CLI::App& app);
void register_grid(CLI::App& app);
void register_plan(CLI::App& app);
void register_segment(CLI::App& app);
void register_explore(CLI::App& app);
void register_evaluate(CLI::App& app);
void register_register(CLI::App& app);
void register_benchmark(CLI::App& app);

}  // namespace gridnbv::cli
