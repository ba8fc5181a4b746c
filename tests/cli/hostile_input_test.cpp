// Issue 24's hostile inputs through the CLI (tests/fixtures/hostile/README.md): each is refused
// with one line naming the file, an exit status of 1, within timeout's 20 s and 1.5 GB.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "gridnbv/core/threads.hpp"
#include "test_util.hpp"

namespace gridnbv {
namespace {

struct Case {
  const char* args;   // {F} is the fixture folder, {O} an output folder
  const char* named;  // the file the error must name
};

struct CliResult {
  int code = -1;
  std::string out;
  long max_rss_kb = 0;
};

std::string expand(std::string s, const std::string& f, const std::string& o) {
  for (std::size_t k; (k = s.find("{F}")) != std::string::npos;) s.replace(k, 3, f);
  for (std::size_t k; (k = s.find("{O}")) != std::string::npos;) s.replace(k, 3, o);
  return s;
}

CliResult run(const std::string& args, const std::string& rss_file) {
  const std::string cmd = "/usr/bin/time -f %M -o " + rss_file + " timeout 20 " +
                          std::string(GRIDNBV_CLI_PATH) + " " + args + " 2>&1";
  CliResult r;
  FILE* p = popen(cmd.c_str(), "r");
  std::array<char, 4096> buf;
  while (std::size_t n = fread(buf.data(), 1, buf.size(), p)) r.out.append(buf.data(), n);
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(rss_file);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  r.max_rss_kb = std::atol(last.c_str());
  return r;
}

const Case kCases[] = {
    {"grid --cloud {F}/wrap.pcd --out {O}", "wrap.pcd"},
    {"grid --cloud {F}/negcount.ply --out {O}", "negcount.ply"},
    {"grid --cloud {F}/nan.ply --out {O}", "nan.ply"},
    {"world --world {F}/huge.pgm --meters-per-pixel 0.05 --info", "huge.pgm"},
    {"world --world {F}/trunc.pgm --meters-per-pixel 0.05 --info", "trunc.pgm"},
    {"world --world {F}/huge.png --meters-per-pixel 0.05 --info", "huge.png"},
    {"world --world {F}/res_tiny.yaml --info", "res_tiny.yaml"},
    {"world --world {F}/res_huge.yaml --info", "res_huge.yaml"},
    {"explore --world {F}/black.yaml --no-images --quiet --out {O}", "black.yaml"},
    {"world --world {F}/bigbox.sdf --info", "bigbox.sdf"},
    {"world --world {F}/fan/world.sdf --info", "model.sdf"},
    {"explore --world {F}/alias.yaml --no-images --quiet --out {O}", "alias.yaml"},
    {"explore --world {F}/km3.yaml --no-images --quiet --out {O}", "km3.yaml"},
    {"explore --world {F}/yaw.yaml --no-images --quiet --out {O}", "yaw.yaml"},
    {"world --world {F}/dup.yaml --info", "dup.yaml"},
    {"config --check {F}/complex.yaml", "complex.yaml"},
    {"explore --world builtin:lab --config {F} --no-images --quiet --out {O}", "hostile"},
    // Found by make fuzz (fuzz/): yaml-cpp looping on a second document, an empty read of text,
    // Assimp allocating 16 GB for a 15 KB COLLADA file.
    {"config --check {F}/fuzz/config-yaml-loop.yaml", "config-yaml-loop.yaml"},
    {"world --world {F}/fuzz/world_yaml-yaml-loop.yaml --info", "world_yaml-yaml-loop.yaml"},
    {"world --world {F}/fuzz/ros_map-yaml-loop.yaml --info", "ros_map-yaml-loop.yaml"},
    {"benchmark --suite {F}/fuzz/suite-yaml-loop.yaml --no-plots --out {O}",
     "suite-yaml-loop.yaml"},
    {"world --world {F}/fuzz/mesh-assimp-oom.dae --info", "mesh-assimp-oom.dae"},
    {"world --world {F}/fuzz/sdf-not-numbers.sdf --info", "sdf-not-numbers.sdf"},
    {"world --world {F}/fuzz/mesh-far.obj --info", "mesh-far.obj"},
    {"world --world {F}/fuzz/mesh-vcount.dae --info", "mesh-vcount.dae"},
    {"world --world {F}/fuzz/mesh-bad-count.dae --info", "mesh-bad-count.dae"},
    {"world --world {F}/fuzz/mesh-no-count.dae --info", "mesh-no-count.dae"},
};

TEST(HostileInput, EachIsRefusedWithOneLineNamingTheFile) {
  const std::string fixtures = std::string(GRIDNBV_SOURCE_DIR) + "/tests/fixtures/hostile";
  test::TempDir tmp;
  int k = 0;
  for (const Case& c : kCases) {
    const std::string args = expand(c.args, fixtures, tmp.file("out" + std::to_string(k++)));
    const CliResult r = run(args, tmp.file("rss.txt"));
    SCOPED_TRACE(args);
    EXPECT_EQ(r.code, 1) << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
    EXPECT_NE(r.out.find(c.named), std::string::npos) << r.out;
    EXPECT_LT(r.max_rss_kb, 1'500'000) << r.out;
  }
}

// What parsed slowly or crashed but is valid: a PLY element of 10^17 property-less items before
// the vertices takes no bytes; a thread count beyond the machine is clamped; a mesh world that is
// almost all outside.
TEST(HostileInput, ValidButOddInputIsRead) {
  const std::string fixtures = std::string(GRIDNBV_SOURCE_DIR) + "/tests/fixtures/hostile";
  test::TempDir tmp;
  CliResult r =
      run("grid --cloud " + fixtures + "/noprop.ply --out " + tmp.file("g"), tmp.file("r"));
  EXPECT_EQ(r.code, 0) << r.out;
  r = run("config --check " + fixtures + "/threads.yaml", tmp.file("r"));
  EXPECT_EQ(r.code, 0) << r.out;
  // Found by fuzz_mesh: a world that is nearly all outside queued every outside cell.
  r = run("world --world " + fixtures + "/fuzz/mesh-wide-outside.obj --info", tmp.file("r"));
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_LT(r.max_rss_kb, 1'500'000) << r.out;
}

TEST(HostileInput, ThreadCountsAreClampedToTheMachine) {
  const int machine = worker_threads(0);
  EXPECT_GE(machine, 1);
  EXPECT_EQ(worker_threads(100000), machine);
  EXPECT_EQ(worker_threads(1), 1);
  EXPECT_EQ(worker_threads(-5), machine);
}

}  // namespace
}  // namespace gridnbv
