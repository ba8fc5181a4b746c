// gridnbv benchmark: every world x planner x seed of a suite as its own `gridnbv explore` process,
// up to --jobs at once; results.csv, a Markdown table per world, and coverage plots
// (docs/benchmark.md).
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "common.hpp"
#include "gridnbv/benchmark/runner.hpp"
#include "gridnbv/core/error.hpp"
#include "gridnbv/core/format.hpp"
#include "gridnbv/render/plots.hpp"

namespace gridnbv::cli {

namespace {

struct Options {
  std::string suite, out, data, planners;
  int seeds = 0, jobs = 1;
  double timeout_s = 0;
  bool no_plots = false;
};

std::vector<PlannerKind> parse_planners(const std::string& text) {
  std::vector<PlannerKind> out;
  std::stringstream ss(text);
  std::string p;
  while (std::getline(ss, p, ',')) {
    const auto kind = parse_enum<PlannerKind>(p);
    if (!kind)
      throw Error("--planners", "'" + p + "' is no planner (" + enum_choices<PlannerKind>() + ")");
    out.push_back(*kind);
  }
  if (out.empty()) throw Error("--planners", "is empty");
  return out;
}

Suite suite_of(const Options& o) {
  namespace fs = std::filesystem;
  std::string data = o.data;
  if (data.empty())
    data = std::getenv("GRIDNBV_DATA") ? std::getenv("GRIDNBV_DATA") : "../shared/data";
  Suite suite = load_suite(o.suite, fs::exists(data) ? fs::absolute(data).string() : data);
  if (!o.planners.empty()) suite.planners = parse_planners(o.planners);
  if (o.seeds > 0) suite.seeds = o.seeds;
  return suite;
}

// A progress bar on a terminal, a line a run otherwise.
void print_progress(const SuiteProgress& p) {
  static const bool tty = isatty(2);
  std::string last;
  if (p.last) {
    char b[256];
    std::snprintf(b, sizeof(b), "%s %s s%d %s %.0f s", p.last->world.c_str(),
                  to_string(p.last->planner), p.last->seed, to_string(p.last->status),
                  p.last->wall_s);
    last = b;
  }
  const int width = 30, fill = p.total ? static_cast<int>(width * p.finished / p.total) : width;
  char line[512];
  std::snprintf(line, sizeof(line), "[%s%s] %zu/%zu runs, %zu running, elapsed %s, ETA %s%s%s",
                std::string(fill, '#').c_str(), std::string(width - fill, '.').c_str(), p.finished,
                p.total, p.running, fmt_hms(p.elapsed_s).c_str(),
                p.eta_s >= 0 ? fmt_hms(p.eta_s).c_str() : "?",
                last.empty() ? "" : "  last: ", last.c_str());
  if (tty)
    std::fprintf(stderr, "\r%-150s%s", line, p.finished == p.total ? "\n" : "");
  else if (!last.empty())
    std::fprintf(stderr, "%s\n", line);
}

}  // namespace

void register_benchmark(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "benchmark", "run a suite of worlds x planners x seeds and compare the planners");
  auto o = std::make_shared<Options>();
  cmd->add_option("--suite", o->suite, "suite file (bench/suites/default.yaml)")->required();
  cmd->add_option("--out", o->out, "output folder")->required();
  cmd->add_option("--planners", o->planners, "comma-separated planners (default: the suite's)");
  cmd->add_option("--seeds", o->seeds, "seeds per world and planner, 1..N (default: the suite's)")
      ->check(CLI::Range(1, 1000));
  cmd->add_option("--jobs", o->jobs, "runs at once")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  cmd->add_option("--data", o->data,
                  "the public data folder (default: $GRIDNBV_DATA, else ../shared/data)");
  cmd->add_option("--timeout-s", o->timeout_s, "per run (default: the suite's)")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--no-plots", o->no_plots, "skip the PNG plots");
  cmd->callback([o] {
    const Suite suite = suite_of(*o);
    for (const auto& sw : suite.worlds)
      if (!sw.available)
        std::fprintf(stderr, "benchmark: world %s skipped: %s\n", sw.name.c_str(),
                     sw.missing.c_str());
    const StopOnSignals signals;
    const SuiteRunOptions ro{o->out, "/proc/self/exe", o->jobs, o->timeout_s,
                             StopOnSignals::flag()};
    const SuiteRun run = run_suite(suite, ro, print_progress);
    std::string plots;
    if (!o->no_plots) {
      const PlotResult p = make_benchmark_plots(ro.out);
      if (!p.error.empty()) std::fprintf(stderr, "benchmark: plots skipped: %s\n", p.error.c_str());
      plots = p.markdown;
    }
    write_suite_report(suite, run, ro, plots);
    std::size_t ok = 0;
    for (const auto& r : run.runs) ok += r.status == RunStatus::kOk;
    std::printf("benchmark %s: %zu runs, %zu ok%s -> %s/ (results.csv, report.md)\n",
                suite.name.c_str(), run.runs.size(), ok,
                run.interrupted ? ", interrupted (the runs that ended are kept)" : "",
                o->out.c_str());
    if (run.interrupted) exit_status() = kExitInterrupted;
  });
}

}  // namespace gridnbv::cli
