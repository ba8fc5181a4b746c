// Issue 24: a mission's folder is its own, its logs grow as it runs, and an interrupted mission
// resumes to the result it would have had.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <Eigen/Core>
#include <chrono>
#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "gridnbv/core/error.hpp"
#include "gridnbv/mission/mission_folder.hpp"
#include "test_util.hpp"

namespace gridnbv {
namespace {

nlohmann::json summary_of(const std::string& dir) {
  return nlohmann::json::parse(std::ifstream(dir + "/summary.json"));
}

// A TUM trajectory (t x y z qx qy qz qw) by timestamp, as evo reads it.
std::map<double, Eigen::Vector3d> read_tum(const std::string& path) {
  std::map<double, Eigen::Vector3d> poses;
  std::ifstream f(path);
  std::string line;
  while (std::getline(f, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream in(line);
    double t, x, y, z, qx, qy, qz, qw;
    if (!(in >> t >> x >> y >> z >> qx >> qy >> qz >> qw)) ADD_FAILURE() << path << ": " << line;
    EXPECT_NEAR(qx * qx + qy * qy + qz * qz + qw * qw, 1.0, 1e-6);
    poses[t] = {x, y, z};
  }
  return poses;
}

// evo_ape without alignment: RMS of the position errors over the timestamps both files hold.
double ate_from_tum(const std::string& dir) {
  const auto est = read_tum(dir + "/trajectory.tum"), gt = read_tum(dir + "/trajectory_truth.tum");
  EXPECT_EQ(est.size(), gt.size());
  double sum = 0.0;
  for (const auto& [t, p] : est) sum += (gt.at(t) - p).squaredNorm();
  return std::sqrt(sum / static_cast<double>(est.size()));
}

TEST(MissionFolder, OneMissionAtATimeAndNoMixedRuns) {
  test::TempDir tmp;
  const std::string dir = tmp.file("out");
  {
    const MissionFolder a(dir, FolderUse::kNew);
    EXPECT_THROW(MissionFolder(dir, FolderUse::kNew), Error);  // the lock is held
    test::write_text(a.file("summary.json"), "{}");
  }
  try {
    const MissionFolder b(dir, FolderUse::kNew);
    ADD_FAILURE() << "a folder with another run's summary.json was taken";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("--force"), std::string::npos) << e.what();
  }
  const MissionFolder c(dir, FolderUse::kForce);
  EXPECT_FALSE(std::filesystem::exists(c.file("summary.json")));
}

TEST(MissionFolder, TempFilesOfKilledWritersAreRemoved) {
  test::TempDir tmp;
  const std::string own = tmp.file("a.png.tmp." + std::to_string(::getpid()));
  const std::string dead = tmp.file("b.png.tmp.999999999");
  test::write_text(own, "x");
  test::write_text(dead, "x");
  test::write_text(tmp.file("notes.tmp.txt"), "x");
  remove_stale_temp_files(tmp.path().string());
  EXPECT_TRUE(std::filesystem::exists(own));
  EXPECT_FALSE(std::filesystem::exists(dead));
  EXPECT_TRUE(std::filesystem::exists(tmp.file("notes.tmp.txt")));
}

// The CLI as a user meets it: SIGINT once the tenth image's checkpoint is written, exit status
// 3 with every output written, then --resume to the uninterrupted mission's summary.
TEST(InterruptAndResume, ALabMissionResumesToTheUninterruptedResult) {
  test::TempDir tmp;
  const std::string cli = GRIDNBV_CLI_PATH, full = tmp.file("full"), part = tmp.file("part");
  auto run = [&](const std::string& args) {
    const int s = std::system((cli + " " + args + " > /dev/null 2>&1").c_str());
    return WIFEXITED(s) ? WEXITSTATUS(s) : -1;
  };
  ASSERT_EQ(run("explore --world builtin:lab --no-images --quiet --out " + full), 0);
  // Issue 22: its TUM files give the ATE summary.json states.
  const double ate_m = summary_of(full)["localization"]["ate_m"].get<double>();
  EXPECT_GT(ate_m, 0.0);  // registration: not the truth itself
  EXPECT_NEAR(ate_from_tum(full), ate_m, 1e-6);

  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    execl(cli.c_str(), cli.c_str(), "explore", "--world", "builtin:lab", "--no-images", "--quiet",
          "--out", part.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  const std::string checkpoint = part + "/checkpoint.json";
  int status = 0;
  bool exited = false;
  while (!std::filesystem::exists(checkpoint) && !exited) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    exited = waitpid(pid, &status, WNOHANG) == pid;
  }
  ASSERT_FALSE(exited) << "the mission ended before its first checkpoint";
  kill(pid, SIGINT);
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 3);  // interrupted
  const auto cut = summary_of(part);
  EXPECT_FALSE(cut["finished"].get<bool>());
  EXPECT_TRUE(cut["interrupted"].get<bool>());
  EXPECT_EQ(cut["finish_reason"], "interrupted");
  const int cut_scans = cut["scans"].get<int>();
  EXPECT_GE(cut_scans, 10);
  for (const char* f : {"events.jsonl", "trajectory.csv", "map.yaml", "model.ply"})
    EXPECT_TRUE(std::filesystem::exists(part + "/" + f)) << f;
  // A new mission may not mix into the interrupted one's folder.
  EXPECT_EQ(run("explore --world builtin:lab --no-images --quiet --out " + part), 1);

  ASSERT_EQ(run("explore --resume " + part + " --quiet"), 0);
  auto a = summary_of(full), b = summary_of(part);
  for (auto* j : {&a, &b}) {  // wall-clock timings differ between any two runs
    j->erase("compute_s");
    j->erase("planning");
    (*j)["localization"]["registration"].erase("icp_s");
    (*j)["localization"]["registration"].erase("graph_s");
  }
  EXPECT_EQ(a.dump(), b.dump());
  EXPECT_GT(b["scans"].get<int>(), cut_scans);
  // A finished mission has nothing to resume.
  EXPECT_EQ(run("explore --resume " + part + " --quiet"), 1);
}

// SIGTERM to `gridnbv benchmark` reaches its runs: the running one ends interrupted, no new one
// starts, and results.csv keeps the runs that ended.
TEST(InterruptAndResume, ABenchmarkForwardsSigtermAndKeepsItsResults) {
  test::TempDir tmp;
  test::write_text(tmp.file("suite.yaml"),
                   "gridnbv_suite: 1\nname: lab3\nplanners: [strand]\nseeds: 3\nworlds:\n"
                   "  - {name: lab, world: 'builtin:lab'}\n");
  const std::string cli = GRIDNBV_CLI_PATH, out = tmp.file("b"), suite = tmp.file("suite.yaml");
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const int fd = open("/dev/null", O_WRONLY);
    dup2(fd, 1), dup2(fd, 2);
    execl(cli.c_str(), cli.c_str(), "benchmark", "--suite", suite.c_str(), "--jobs", "1",
          "--no-plots", "--out", out.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  auto rows = [&] {
    std::ifstream csv(out + "/results.csv");
    std::vector<std::string> lines;
    for (std::string l; std::getline(csv, l);) lines.push_back(l);
    return lines;
  };
  int status = 0;
  bool exited = false;
  while (rows().size() < 2 && !exited) {  // the header and the first run
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    exited = waitpid(pid, &status, WNOHANG) == pid;
  }
  ASSERT_FALSE(exited);
  kill(pid, SIGTERM);
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 3);
  const auto lines = rows();
  ASSERT_GE(lines.size(), 3u);
  EXPECT_LT(lines.size(), 4u + 1);  // the third run never started
  EXPECT_EQ(lines[1].rfind("lab,strand,1,ok,", 0), 0u) << lines[1];
  EXPECT_NE(lines[2].find("interrupted"), std::string::npos) << lines[2];
  EXPECT_TRUE(std::filesystem::exists(out + "/runs/lab/strand-s2/summary.json"));
  EXPECT_FALSE(std::filesystem::exists(out + "/runs/lab/strand-s3/summary.json"));
}

}  // namespace
}  // namespace gridnbv
