#include "gridnbv/benchmark/runner.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <thread>

#include "gridnbv/config/config.hpp"
#include "gridnbv/core/error.hpp"
#include "gridnbv/core/format.hpp"
#include "gridnbv/eval/coverage.hpp"
#include "gridnbv/io/atomic_file.hpp"
#include "gridnbv/io/text_file.hpp"
#include "gridnbv/sim/simulated_robot.hpp"
#include "gridnbv/sim/start_poses.hpp"
#include "gridnbv/world/load.hpp"

extern char** environ;

namespace gridnbv {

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

std::string pose_arg(const Pose2& p) {
  char b[96];
  std::snprintf(b, sizeof(b), "%.3f,%.3f,%.1f", p.x, p.y, rad2deg(p.yaw));
  return b;
}

// The pose as a run gets it on its command line (1 mm, 0.1 deg), so results.csv reproduces the
// run exactly.
Pose2 as_given(const Pose2& p) {
  double x = 0, y = 0, yaw_deg = 0;
  std::sscanf(pose_arg(p).c_str(), "%lf,%lf,%lf", &x, &y, &yaw_deg);
  return {x, y, deg2rad(yaw_deg)};
}

// The environment of a run: each gets its share of the cores.
std::vector<std::string> child_environment(int jobs) {
  std::vector<std::string> env;
  for (char** e = environ; *e; ++e)
    if (std::string(*e).rfind("OMP_NUM_THREADS=", 0) != 0) env.emplace_back(*e);
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  env.push_back("OMP_NUM_THREADS=" +
                std::to_string(std::max(1u, cores / static_cast<unsigned>(jobs))));
  return env;
}

pid_t spawn(const std::string& exe, const std::vector<std::string>& args, const fs::path& log,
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
    execve(exe.c_str(), argv.data(), envp.data());
    _exit(127);
  }
  if (pid < 0) throw Error("benchmark", "cannot start a run (fork failed)");
  return pid;
}

// One world's runs: jobs to start, or failed rows when it has no start pose.
void world_jobs(const Suite& suite, const SuiteWorld& sw, const SuiteRunOptions& o,
                std::vector<Job>& jobs, std::vector<RunRecord>& done) {
  std::string why;
  std::vector<Pose2> starts;
  try {
    starts = suite_start_poses(sw, suite.seeds, &why);
  } catch (const std::exception& e) {
    why = e.what();
  }
  std::error_code ec;
  const fs::path wdir = o.out / "runs" / sw.name;
  fs::create_directories(wdir, ec);
  const fs::path cfg = wdir / "config.yaml";
  if (!sw.config_yaml.empty())
    write_file_atomic(cfg.string(), [&](std::ostream& f) { f << sw.config_yaml; });
  for (const auto planner : suite.planners)
    for (int seed = 1; seed <= suite.seeds; ++seed) {
      Job j;
      j.rec.world = sw.name, j.rec.planner = planner, j.rec.seed = seed;
      if (starts.empty()) {
        j.rec.status = RunStatus::kFailed, j.rec.reason = "no start pose: " + why;
        done.push_back(j.rec);
        continue;
      }
      j.rec.start = as_given(starts[static_cast<std::size_t>(seed - 1)]);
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
        j.args.insert(j.args.end(), {"--meters-per-pixel", std::to_string(sw.meters_per_pixel)});
      j.timeout_s = o.timeout_s > 0 ? o.timeout_s : sw.timeout_s;
      jobs.push_back(std::move(j));
    }
}

// The outcome of an ended run, from its exit status, its summary and its log.
void record_outcome(Job& j, int status, bool timed_out) {
  const fs::path summary = j.dir / "summary.json";
  const std::string log = (j.dir / "log.txt").string();
  if (timed_out) {
    j.rec.status = RunStatus::kTimeout;
    j.rec.reason = "killed after " + fmt_hms(j.timeout_s) + " (timeout_s)";
  } else if (WIFEXITED(status) && (WEXITSTATUS(status) == 0 || WEXITSTATUS(status) == 2) &&
             fs::exists(summary)) {  // 2: ended without finishing, a result all the same
    try {
      std::ifstream in(summary);
      j.rec.summary = nlohmann::json::parse(in);
      j.rec.status = RunStatus::kOk;
      j.rec.reason = j.rec.summary.value("finish_reason", "");
    } catch (const std::exception& e) {
      j.rec.status = RunStatus::kFailed;
      j.rec.reason = summary.string() + ": unreadable (" + e.what() + ")";
    }
  } else if (WIFEXITED(status) && WEXITSTATUS(status) == 3) {
    j.rec.status = RunStatus::kFailed;
    j.rec.reason = "interrupted (the benchmark was stopped)";
  } else {
    j.rec.status = RunStatus::kFailed;
    j.rec.reason = WIFSIGNALED(status) ? "killed by signal " + std::to_string(WTERMSIG(status)) +
                                             ": " + last_line_of(log)
                                       : last_line_of(log);
  }
}

// Whether the run has ended (it is killed once past its timeout), and its record then.
bool reap(Job& j) {
  const double el = std::chrono::duration<double>(Clock::now() - j.t0).count();
  int status = 0;
  pid_t r = waitpid(j.pid, &status, WNOHANG);
  bool timed_out = false;
  if (r == 0 && el > j.timeout_s) {
    kill(j.pid, SIGKILL);
    r = waitpid(j.pid, &status, 0);
    timed_out = true;
  }
  if (r == 0) return false;
  j.rec.wall_s = el;
  record_outcome(j, status, timed_out);
  return true;
}

// Rows in suite order, whatever order the runs ended in.
std::vector<RunRecord> in_suite_order(const Suite& suite, const std::vector<RunRecord>& done) {
  std::vector<RunRecord> rows;
  for (const auto& sw : suite.worlds)
    for (const auto p : suite.planners)
      for (int s = 1; s <= suite.seeds; ++s)
        for (const auto& r : done)
          if (r.world == sw.name && r.planner == p && r.seed == s) rows.push_back(r);
  return rows;
}

}  // namespace

std::vector<Pose2> suite_start_poses(const SuiteWorld& sw, int seeds, std::string* why) {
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
  const CoverageReference ref(w, rc, *anchor, c.coverage());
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

SuiteRun run_suite(const Suite& suite, const SuiteRunOptions& o,
                   const std::function<void(const SuiteProgress&)>& progress) {
  if (o.jobs < 1) throw Error("benchmark", "jobs must be >= 1");
  std::error_code ec;
  fs::create_directories(o.out / "runs", ec);
  if (ec) throw Error(o.out.string(), "cannot create folder: " + ec.message());
  SuiteRun run;
  std::vector<Job> jobs;  // and the rows of runs that cannot start
  for (const auto& sw : suite.worlds)
    if (!sw.available)
      run.skipped.push_back(sw.name + ": " + sw.missing);
    else
      world_jobs(suite, sw, o, jobs, run.runs);
  const std::vector<std::string> env = child_environment(o.jobs);
  auto write_results = [&] {
    write_file_atomic((o.out / "results.csv").string(),
                      [&](std::ostream& f) { f << results_csv(run.runs); });
  };
  const auto t_start = Clock::now();
  SuiteProgress p;
  p.total = jobs.size();
  double busy_s = 0;
  std::size_t next = 0;
  std::vector<Job*> running;
  auto report = [&](const RunRecord* last) {
    p.running = running.size(), p.last = last;
    p.elapsed_s = std::chrono::duration<double>(Clock::now() - t_start).count();
    p.eta_s = p.finished ? busy_s / static_cast<double>(p.finished) *
                               static_cast<double>(p.total - p.finished) / o.jobs
                         : -1.0;
    if (progress) progress(p);
  };
  report(nullptr);
  bool forwarded = false;
  while (next < jobs.size() || !running.empty()) {
    if (o.stop && o.stop->load()) {
      run.interrupted = true;
      next = jobs.size();  // no new run
      if (!forwarded)
        for (Job* j : running) kill(j->pid, SIGTERM);
      forwarded = true;
    }
    while (running.size() < static_cast<std::size_t>(o.jobs) && next < jobs.size()) {
      Job& j = jobs[next++];
      j.t0 = Clock::now();
      j.pid = spawn(o.executable, j.args, j.dir / "log.txt", env);
      running.push_back(&j);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    for (auto it = running.begin(); it != running.end();) {
      if (!reap(**it)) {
        ++it;
        continue;
      }
      busy_s += (*it)->rec.wall_s;
      ++p.finished;
      run.runs.push_back((*it)->rec);
      write_results();
      it = running.erase(it);
      report(&run.runs.back());
    }
  }
  run.runs = in_suite_order(suite, run.runs);
  write_results();
  run.wall_s = std::chrono::duration<double>(Clock::now() - t_start).count();
  return run;
}

std::string write_suite_report(const Suite& suite, const SuiteRun& run, const SuiteRunOptions& o,
                               const std::string& plots) {
  write_file_atomic((o.out / "curves.csv").string(),
                    [&](std::ostream& f) { f << curves_csv(run.runs); });
  std::string report = "# Benchmark: " + suite.name + "\n\n" + std::to_string(suite.seeds) +
                       " seeds (start poses drawn from the reachable floor), planners:";
  for (const auto p : suite.planners) report += std::string(" ") + to_string(p);
  report += ". Wall time " + fmt_hms(run.wall_s) + " with " + std::to_string(o.jobs) + " jobs.\n\n";
  for (const auto& sw : suite.worlds) {
    if (!sw.available) continue;
    const std::string t = world_table_markdown(sw.name, suite.planners, run.runs);
    write_file_atomic((o.out / (sw.name + ".md")).string(), [&](std::ostream& f) { f << t; });
    report += t;
  }
  if (!run.skipped.empty()) {
    report += "Skipped worlds:\n\n";
    for (const auto& s : run.skipped) report += "- " + s + "\n";
    report += "\n";
  }
  report += plots;
  write_file_atomic((o.out / "report.md").string(), [&](std::ostream& f) { f << report; });
  return report;
}

}  // namespace gridnbv
