#pragma once
#include <atomic>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "gridnbv/benchmark/suite.hpp"

namespace gridnbv {

struct SuiteRunOptions {
  std::filesystem::path out;  // runs/WORLD/PLANNER-sSEED/ and results.csv go here
  std::string executable;     // the gridnbv CLI: each mission is its `explore` subcommand
  int jobs = 1;               // runs at once; each gets cores / jobs OpenMP threads
  double timeout_s = 0.0;     // per run; 0: the suite's
  // Once it turns true (a signal handler may set it): no new run starts, the running ones get
  // SIGTERM (each ends after its current image and writes its outputs), and run_suite returns
  // the runs that ended, SuiteRun::interrupted set.
  const std::atomic<bool>* stop = nullptr;
};

// After every run that ends (and once at the start, with no last run).
struct SuiteProgress {
  std::size_t finished = 0, total = 0, running = 0;
  double elapsed_s = 0.0;
  double eta_s = -1.0;              // < 0 until a run has ended
  const RunRecord* last = nullptr;  // the run that just ended
};

struct SuiteRun {
  std::vector<RunRecord> runs;       // every world x planner x seed, in suite order
  std::vector<std::string> skipped;  // worlds whose data is absent: "NAME: why"
  double wall_s = 0.0;
  bool interrupted = false;  // stopped by SuiteRunOptions::stop: runs holds the runs that ended
};

// Start poses for seeds 1..n, each drawn from the floor the robot can reach from the world's
// start with a metre of clearance around it (draw_start_poses); none, with `why`, when the world
// has no such floor.
std::vector<Pose2> suite_start_poses(const SuiteWorld& world, int seeds, std::string* why);

// Runs the suite: every mission is its own `gridnbv explore` process (a crash or a hang costs one
// row, not the suite), killed after its timeout; results.csv is rewritten after every run.
SuiteRun run_suite(const Suite& suite, const SuiteRunOptions& options,
                   const std::function<void(const SuiteProgress&)>& progress = {});

// Writes curves.csv, WORLD.md (a table per world) and report.md (the tables, the skipped worlds
// and `plots`, Markdown); returns the report.
std::string write_suite_report(const Suite& suite, const SuiteRun& run,
                               const SuiteRunOptions& options, const std::string& plots);

}  // namespace gridnbv
