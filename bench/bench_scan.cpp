// bench_scan: one 64,800-beam RoSi depth image of builtin:lab (issue: goal <= 4 ms on one core).
#include <benchmark/benchmark.h>

#include "gridnbv/sensor/rosi.hpp"
#include "gridnbv/world/load.hpp"

namespace {

using namespace gridnbv;

// The lab, its ray caster, the scanner and its pose at the lab's start.
struct Lab {
  World world = load_world("builtin:lab");
  RayCaster rc{world.mesh};
  RosiScanner sc;
  Iso3 T = sc.sensor_pose(*world.start);
};

// As a robot's loop takes images: into one DepthImage whose buffers are reused.
void BM_ScanLab(benchmark::State& state) {
  const Lab lab;
  std::uint64_t seed = 0;
  DepthImage img;
  for (auto _ : state) {
    lab.sc.scan_into(img, lab.rc, lab.T, ++seed);
    benchmark::DoNotOptimize(img.cloud.points.data());
  }
  state.counters["beams"] = 64800;
  state.counters["beams_per_s"] =
      benchmark::Counter(64800.0 * state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ScanLab)->Unit(benchmark::kMillisecond);

// A new DepthImage each time: its 2.5 MB of fresh pages are faulted in on every image (on this
// VM that costs more than the rays).
void BM_ScanLabFreshImage(benchmark::State& state) {
  const Lab lab;
  std::uint64_t seed = 0;
  for (auto _ : state) {
    DepthImage img = lab.sc.scan(lab.rc, lab.T, ++seed);
    benchmark::DoNotOptimize(img.cloud.points.data());
  }
}
BENCHMARK(BM_ScanLabFreshImage)->Unit(benchmark::kMillisecond);

// The bare rays alone (no noise, no depth image), for comparison with Embree's own figure.
void BM_RaysLab(benchmark::State& state) {
  const Lab lab;
  std::vector<Vec3f> dirs;
  for (const auto& d : lab.sc.directions()) dirs.push_back(lab.T.linear().cast<float>() * d);
  std::vector<float> t(dirs.size());
  const Vec3f o = lab.T.translation().cast<float>();
  for (auto _ : state) {
    lab.rc.cast(o, dirs.data(), dirs.size(), 8.0f, t.data());
    benchmark::DoNotOptimize(t.data());
  }
}
BENCHMARK(BM_RaysLab)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
