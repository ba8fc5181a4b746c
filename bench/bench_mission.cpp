// Whole missions on real maps, each in a child process so that its peak resident memory is its
// own (issue 26: a 1,300 m2 building's mission under 1 GiB). Default settings (registration as
// pose source), no step images. map:2 and map:3 are the NLB and office_a maps of the room
// segmentation benchmark (1,258 and 1,532 m2 of floor at their 0.05 m/px).
#include <benchmark/benchmark.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "gridnbv/mission/simulated_mission.hpp"

namespace {

struct Case {
  const char* name;
  const char* path;             // under the data folder
  double meters_per_pixel = 0;  // plain bitmaps
};
const Case kCases[] = {{"building_31", "floorplans/mit-racecar/building_31.yaml"},
                       {"stata_basement", "floorplans/mit-racecar/stata_basement.yaml"},
                       {"nlb", "floorplans/ipa-room-segmentation/NLB.png", 0.05},
                       {"office_a", "floorplans/ipa-room-segmentation/office_a.png", 0.05}};

struct Figures {
  double images = 0, reachable_m2 = 0, floor = 0;
};

void BM_MissionPeakMemory(benchmark::State& state) {
  const Case& c = kCases[state.range(0)];
  const char* env = std::getenv("GRIDNBV_DATA");
  const std::filesystem::path data = env ? env : GRIDNBV_DATA_DIR;
  const std::string world = (data / c.path).string();
  if (!std::filesystem::exists(world)) {
    state.SkipWithError(("real data not found: " + world + " (set GRIDNBV_DATA)").c_str());
    return;
  }
  const std::string out =
      (std::filesystem::temp_directory_path() / ("gridnbv_bench_mission_" + std::string(c.name)))
          .string();
  for (auto _ : state) {
    int fds[2];
    if (pipe(fds) != 0) {
      state.SkipWithError("pipe failed");
      return;
    }
    const pid_t pid = fork();
    if (pid == 0) {  // the mission, alone in its process
      close(fds[0]);
      Figures f;
      try {
        gridnbv::MissionOptions o;
        o.world = world;
        o.out_dir = out;
        o.images = false;
        gridnbv::Config cfg;
        cfg.floorplan.meters_per_pixel = c.meters_per_pixel;
        const gridnbv::MissionReport r = gridnbv::run_simulated_mission(o, cfg);
        f = {static_cast<double>(r.exploration.scans), r.reachable_floor_m2, r.floor_coverage};
      } catch (const std::exception& e) {
        std::fprintf(stderr, "%s: %s\n", c.name, e.what());
        _exit(1);
      }
      _exit(write(fds[1], &f, sizeof f) == sizeof f ? 0 : 1);
    }
    close(fds[1]);
    Figures f;
    const bool got = read(fds[0], &f, sizeof f) == sizeof f;
    close(fds[0]);
    int status = 0;
    rusage ru{};
    wait4(pid, &status, 0, &ru);
    if (!got || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
      state.SkipWithError("the mission failed");
      return;
    }
    state.counters["images"] = f.images;
    state.counters["reachable_floor_m2"] = f.reachable_m2;
    state.counters["floor_coverage"] = f.floor;
    state.counters["peak_rss_MB"] = static_cast<double>(ru.ru_maxrss) / 1024.0;  // kB on Linux
    state.counters["MB_per_image"] = static_cast<double>(ru.ru_maxrss) / 1024.0 / f.images;
  }
  std::filesystem::remove_all(out);
}
BENCHMARK(BM_MissionPeakMemory)
    ->DenseRange(0, 3)
    ->ArgName("map")
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
