#pragma once
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "gridnbv/core/types.hpp"
#include "gridnbv/planning/planner.hpp"

namespace gridnbv {

// A benchmark suite (issue 8, docs/benchmark.md): worlds x planners x seeds, each run a simulated
// mission with `gridnbv explore`.
struct SuiteWorld {
  std::string name;               // row label and folder name
  std::string spec;               // --world; "data:REL" is resolved under the data folder
  double meters_per_pixel = 0.0;  // for bitmap plans
  std::string config_yaml;        // the suite's and this world's config overrides, as YAML text
  double timeout_s = 0.0;         // per run
  bool available = true;          // false: its data file is absent (skipped with `missing`)
  std::string missing;
};

struct Suite {
  std::string name;
  std::vector<PlannerKind> planners{PlannerKind::kStrand, PlannerKind::kFrontier,
                                    PlannerKind::kVolumetric};
  int seeds = 5;
  double timeout_s = 1800.0;
  std::vector<SuiteWorld> worlds;
};

// Reads a suite file; errors name the file and the key. `data_dir` resolves "data:" worlds.
Suite load_suite(const std::string& path, const std::string& data_dir);

// One run's outcome: ok (the mission ran; it may still have ended early, see the summary's
// finished and finish_reason), failed (the process failed: reason holds its error) or timeout.
enum class RunStatus { kOk, kFailed, kTimeout };
inline std::span<const EnumName<RunStatus>> names_of(RunStatus) {
  static constexpr EnumName<RunStatus> kNames[] = {
      {RunStatus::kOk, "ok"}, {RunStatus::kFailed, "failed"}, {RunStatus::kTimeout, "timeout"}};
  return kNames;
}
inline const char* to_string(RunStatus s) { return enum_name(s); }

struct RunRecord {
  std::string world;
  PlannerKind planner = PlannerKind::kStrand;
  int seed = 0;
  RunStatus status = RunStatus::kFailed;
  std::string reason;
  Pose2 start;
  double wall_s = 0.0;
  nlohmann::json summary;  // null unless ok
};

// Figures read off a run's coverage curve: the first image at which the floor coverage reaches
// 90 % / 95 %, and the mission time and path length then (nothing if never reached).
struct CurveFigures {
  std::optional<double> scans_to_90, scans_to_95, t90_s, t95_s, path_to_90_m, path_to_95_m;
};
CurveFigures curve_figures(const nlohmann::json& summary);

// Every scalar of a summary as dotted names (coverage.floor, planning.per_decision_ms, ...);
// arrays (curves, events, regions) are left out.
std::vector<std::pair<std::string, nlohmann::json>> flatten_scalars(const nlohmann::json& summary);

// results.csv: one row per run (every record, whatever its status).
std::string results_csv(const std::vector<RunRecord>& runs);
// A Markdown table for one world: per planner, median and [min, max] of each figure over the
// seeds, and its ratio to strand's median.
std::string world_table_markdown(const std::string& world, const std::vector<PlannerKind>& planners,
                                 const std::vector<RunRecord>& runs);
// The coverage curves of every ok run, one row per depth image (for the plots).
std::string curves_csv(const std::vector<RunRecord>& runs);

}  // namespace gridnbv
