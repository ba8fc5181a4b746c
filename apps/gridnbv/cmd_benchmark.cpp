// gridnbv benchmark: every world x planner x seed of a suite as its own `gridnbv explore` process
// (a crash or a hang costs one row, not the suite), up to --jobs at once; results.csv, a Markdown
// table per world, and coverage plots (docs/benchmark.md).
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "common.hpp"
#include "gridnbv/benchmark/suite.hpp"
#include "gridnbv/core/error.hpp"
#include "gridnbv/eval/coverage.hpp"
#include "gridnbv/io/atomic_file.hpp"
#include "gridnbv/io/text_file.hpp"
#include "gridnbv/render/plots.hpp"
#include "gridnbv/sim/simulated_robot.hpp"
#include "gridnbv/sim/start_poses.hpp"
#include "gridnbv/world/load.hpp"

extern char** environ;

namespace gridnbv::cli {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct Job {
  RunRecord rec;
  std::vector<std::string> args;
  fs::path dir;
  double timeout_s = 0;
  pid_t pid = -1;
  Clock::time_point t0;
};

std::string hms(double s) {
  const int t = static_cast<int>(s + 0.5);
  char b[32];
  std::snprintf(b, sizeof(b), "%d:%02d:%02d", t / 3600, t / 60 % 60, t % 60);
  return b;
}

std::string pose_arg(const Pose2& p) {
  char b[96];
  std::snprintf(b, sizeof(b), "%.3f,%.3f,%.1f", p.x, p.y, rad2deg(p.yaw));
  return b;
}

pid_t spawn(const std::vector<std::string>& args, const fs::path& log,
            const std::vector<std::string>& env) {
  std::vector<char*> argv, envp;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  for (const auto& e : env) envp.push_back(const_cast<char*>(e.c_str()));
  envp.push_back(nullptr);
  const std::string log_s = log.string();
  const pid_t pid = fork();
  if (pid == 0) {  // only async-signal-safe calls from here on
    const int fd = open(log_s.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) dup2(fd, 1), dup2(fd, 2), close(fd);
    execve("/proc/self/exe", argv.data(), envp.data());
    _exit(127);
  }
  if (pid < 0) throw Error("benchmark", "cannot start a run (fork failed)");
  return pid;
}

// Start poses for every seed, or the reason there are none.
std::vector<Pose2> starts_for(const SuiteWorld& sw, int seeds, std::string* why) {
  Config c = sw.config_yaml.empty() ? Config{} : parse_config(sw.config_yaml, sw.name + " config");
  if (sw.meters_per_pixel > 0) c.floorplan.meters_per_pixel = sw.meters_per_pixel;
  c.validate();
  const World w = load_world(sw.spec, c.world_load());
  const RayCaster rc(w.mesh);
  const auto anchor = interior_start(w, rc);
  if (!anchor) {
    *why = "the world has no start and no enclosed floor to start on";
    return {};
  }
  const RosiScanner sc(c.scanner);
  const SimulatedRobot robot(w, rc, sc, *anchor, c.sim);
  CoverageSettings cs;
  cs.robot_radius_m = c.sim.robot_radius_m;
  cs.robot_height_m = c.grid.robot_height_m;
  const CoverageReference ref(w, rc, *anchor, cs);
  const auto allowed = [&](const Vec2& p) { return ref.reachable(p) && !robot.collides(p); };
  std::vector<Pose2> out;
  for (int s = 1; s <= seeds; ++s) {
    const auto p = draw_start_poses(w, rc, 1, static_cast<std::uint64_t>(s), allowed);
    if (p.empty()) {
      *why = "no reachable floor with clearance to start on";
      return {};
    }
    out.push_back(p.front());
  }
  return out;
}

}  // namespace

void register_benchmark(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "benchmark", "run a suite of worlds x planners x seeds and compare the planners");
  struct Opts {
    std::string suite, out, data, planners;
    int seeds = 0, jobs = 1;
    double timeout_s = 0;
    bool no_plots = false;
  };
  auto o = std::make_shared<Opts>();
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
    std::string data = o->data;
    if (data.empty())
      data = std::getenv("GRIDNBV_DATA") ? std::getenv("GRIDNBV_DATA") : "../shared/data";
    Suite suite = load_suite(o->suite, fs::exists(data) ? fs::absolute(data).string() : data);
    if (!o->planners.empty()) {
      suite.planners.clear();
      std::stringstream ss(o->planners);
      std::string p;
      while (std::getline(ss, p, ',')) {
        const auto kind = parse_enum<PlannerKind>(p);
        if (!kind)
          throw Error("--planners",
                      "'" + p + "' is no planner (" + enum_choices<PlannerKind>() + ")");
        suite.planners.push_back(*kind);
      }
      if (suite.planners.empty()) throw Error("--planners", "is empty");
    }
    if (o->seeds > 0) suite.seeds = o->seeds;
    const fs::path out = o->out;
    std::error_code ec;
    fs::create_directories(out / "runs", ec);
    if (ec) throw Error(o->out, "cannot create folder: " + ec.message());

    // The jobs, and the rows of runs that cannot start.
    std::vector<Job> jobs;
    std::vector<RunRecord> done;
    std::vector<std::string> skipped;
    for (const auto& sw : suite.worlds) {
      if (!sw.available) {
        skipped.push_back(sw.name + ": " + sw.missing);
        std::fprintf(stderr, "benchmark: world %s skipped: %s\n", sw.name.c_str(),
                     sw.missing.c_str());
        continue;
      }
      std::string why;
      std::vector<Pose2> starts;
      try {
        starts = starts_for(sw, suite.seeds, &why);
      } catch (const std::exception& e) {
        why = e.what();
      }
      const fs::path wdir = out / "runs" / sw.name;
      fs::create_directories(wdir, ec);
      const fs::path cfg = wdir / "config.yaml";
      if (!sw.config_yaml.empty())
        write_file_atomic(cfg.string(), [&](std::ostream& f) { f << sw.config_yaml; });
      for (const auto& planner : suite.planners)
        for (int seed = 1; seed <= suite.seeds; ++seed) {
          Job j;
          j.rec.world = sw.name, j.rec.planner = planner, j.rec.seed = seed;
          if (starts.empty()) {
            j.rec.status = RunStatus::kFailed, j.rec.reason = "no start pose: " + why;
            done.push_back(j.rec);
            continue;
          }
          // The pose as the run gets it on its command line (1 mm, 0.1 deg), so results.csv
          // reproduces the run exactly.
          j.rec.start = parse_pose(pose_arg(starts[static_cast<std::size_t>(seed - 1)]), "--start");
          j.dir = wdir / (std::string(to_string(planner)) + "-s" + std::to_string(seed));
          fs::remove_all(j.dir, ec);
          fs::create_directories(j.dir, ec);
          j.args = {"gridnbv",   "explore",
                    "--world",   sw.spec,
                    "--planner", to_string(planner),
                    "--seed",    std::to_string(seed),
                    "--start",   pose_arg(j.rec.start),
                    "--out",     j.dir.string(),
                    "--quiet",   "--no-images"};
          if (!sw.config_yaml.empty()) j.args.insert(j.args.end(), {"--config", cfg.string()});
          if (sw.meters_per_pixel > 0)
            j.args.insert(j.args.end(),
                          {"--meters-per-pixel", std::to_string(sw.meters_per_pixel)});
          j.timeout_s = o->timeout_s > 0 ? o->timeout_s : sw.timeout_s;
          jobs.push_back(std::move(j));
        }
    }
    // Each run gets its share of the cores.
    std::vector<std::string> env;
    for (char** e = environ; *e; ++e)
      if (std::string(*e).rfind("OMP_NUM_THREADS=", 0) != 0) env.emplace_back(*e);
    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    env.push_back("OMP_NUM_THREADS=" +
                  std::to_string(std::max(1u, cores / static_cast<unsigned>(o->jobs))));

    auto write_results = [&] {
      write_file_atomic((out / "results.csv").string(),
                        [&](std::ostream& f) { f << results_csv(done); });
    };
    const bool tty = isatty(2);
    const auto t_start = Clock::now();
    const std::size_t total = jobs.size();
    std::size_t next = 0, finished_runs = 0;
    double busy_s = 0;
    std::vector<Job*> running;
    auto progress = [&](const std::string& last) {
      const double el = std::chrono::duration<double>(Clock::now() - t_start).count();
      const double per = finished_runs ? busy_s / static_cast<double>(finished_runs) : 0;
      const double eta =
          finished_runs ? per * static_cast<double>(total - finished_runs) / o->jobs : 0;
      const int width = 30, fill = total ? static_cast<int>(width * finished_runs / total) : width;
      char line[512];
      std::snprintf(line, sizeof(line), "[%s%s] %zu/%zu runs, %zu running, elapsed %s, ETA %s%s%s",
                    std::string(fill, '#').c_str(), std::string(width - fill, '.').c_str(),
                    finished_runs, total, running.size(), hms(el).c_str(),
                    finished_runs ? hms(eta).c_str() : "?",
                    last.empty() ? "" : "  last: ", last.c_str());
      if (tty)
        std::fprintf(stderr, "\r%-150s", line);
      else if (!last.empty())
        std::fprintf(stderr, "%s\n", line);
    };
    progress("");
    while (next < jobs.size() || !running.empty()) {
      while (running.size() < static_cast<std::size_t>(o->jobs) && next < jobs.size()) {
        Job& j = jobs[next++];
        j.t0 = Clock::now();
        j.pid = spawn(j.args, j.dir / "log.txt", env);
        running.push_back(&j);
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
      for (auto it = running.begin(); it != running.end();) {
        Job& j = **it;
        const double el = std::chrono::duration<double>(Clock::now() - j.t0).count();
        int status = 0;
        pid_t r = waitpid(j.pid, &status, WNOHANG);
        bool timed_out = false;
        if (r == 0 && el > j.timeout_s) {
          kill(j.pid, SIGKILL);
          r = waitpid(j.pid, &status, 0);
          timed_out = true;
        }
        if (r == 0) {
          ++it;
          continue;
        }
        j.rec.wall_s = el;
        const fs::path summary = j.dir / "summary.json";
        if (timed_out) {
          j.rec.status = RunStatus::kTimeout,
          j.rec.reason = "killed after " + hms(j.timeout_s) + " (timeout_s)";
        } else if (WIFEXITED(status) && WEXITSTATUS(status) == 0 && fs::exists(summary)) {
          try {
            std::ifstream in(summary);
            j.rec.summary = nlohmann::json::parse(in);
            j.rec.status = RunStatus::kOk;
            j.rec.reason = j.rec.summary.value("finish_reason", "");
          } catch (const std::exception& e) {
            j.rec.status = RunStatus::kFailed,
            j.rec.reason = summary.string() + ": unreadable (" + e.what() + ")";
          }
        } else {
          j.rec.status = RunStatus::kFailed;
          j.rec.reason = WIFSIGNALED(status)
                             ? "killed by signal " + std::to_string(WTERMSIG(status)) + ": " +
                                   last_line_of((j.dir / "log.txt").string())
                             : last_line_of((j.dir / "log.txt").string());
        }
        busy_s += el;
        ++finished_runs;
        done.push_back(j.rec);
        write_results();
        char last[256];
        std::snprintf(last, sizeof(last), "%s %s s%d %s %.0f s", j.rec.world.c_str(),
                      to_string(j.rec.planner), j.rec.seed, to_string(j.rec.status), el);
        it = running.erase(it);
        progress(last);
      }
    }
    if (tty) std::fprintf(stderr, "\n");
    // Rows in suite order, whatever order the runs ended in.
    std::vector<RunRecord> rows;
    for (const auto& sw : suite.worlds)
      for (const auto& p : suite.planners)
        for (int s = 1; s <= suite.seeds; ++s)
          for (const auto& r : done)
            if (r.world == sw.name && r.planner == p && r.seed == s) rows.push_back(r);
    done = rows;
    write_results();
    write_file_atomic((out / "curves.csv").string(),
                      [&](std::ostream& f) { f << curves_csv(done); });
    std::string report = "# Benchmark: " + suite.name + "\n\n" + std::to_string(suite.seeds) +
                         " seeds (start poses drawn from the reachable floor), planners:";
    for (const auto p : suite.planners) report += std::string(" ") + to_string(p);
    report += ". Wall time " + hms(std::chrono::duration<double>(Clock::now() - t_start).count()) +
              " with " + std::to_string(o->jobs) + " jobs.\n\n";
    for (const auto& sw : suite.worlds) {
      if (!sw.available) continue;
      const std::string t = world_table_markdown(sw.name, suite.planners, done);
      write_file_atomic((out / (sw.name + ".md")).string(), [&](std::ostream& f) { f << t; });
      report += t;
    }
    if (!skipped.empty()) {
      report += "Skipped worlds:\n\n";
      for (const auto& s : skipped) report += "- " + s + "\n";
      report += "\n";
    }
    if (!o->no_plots) {
      const PlotResult plots = make_benchmark_plots(out);
      if (!plots.error.empty())
        std::fprintf(stderr, "benchmark: plots skipped: %s\n", plots.error.c_str());
      report += plots.markdown;
    }
    write_file_atomic((out / "report.md").string(), [&](std::ostream& f) { f << report; });
    std::size_t ok = 0;
    for (const auto& r : done) ok += r.status == RunStatus::kOk;
    std::printf("benchmark %s: %zu runs, %zu ok -> %s/ (results.csv, report.md)\n",
                suite.name.c_str(), done.size(), ok, o->out.c_str());
  });
}

}  // namespace gridnbv::cli
