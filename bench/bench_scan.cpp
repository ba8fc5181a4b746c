// bench_scan: one 64,800-beam RoSi depth image of builtin:lab (issue: goal <= 4 ms on one core).
#include <benchmark/benchmark.h>

#include "gridnbv/sensor/rosi.hpp"
#include "gridnbv/world/load.hpp"

namespace {

using namespace gridnbv;

// As a robot's loop takes images: into one DepthImage whose buffers are reused.
void BM_ScanLab(benchmark::State& state) {
  const World lab = load_world("builtin:lab");
  const RayCaster rc(lab.mesh);
  const RosiScanner sc;
  const Iso3 T = sc.sensor_pose(*lab.start);
  std::uint64_t seed = 0;
  DepthImage img;
  for (auto _ : state) {
    sc.scan_into(img, rc, T, ++seed);
    benchmark::DoNotOptimize(img.cloud.points.data());
  }
  state.counters["beams"] = 64800;
  state.counters["beams_per_s"] = benchmark::Counter(64800.0 * state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ScanLab)->Unit(benchmark::kMillisecond);

// A new DepthImage each time: its 2.5 MB of fresh pages are faulted in on every image (on this
// VM that costs more than the rays).
void BM_ScanLabFreshImage(benchmark::State& state) {
  const World lab = load_world("builtin:lab");
  const RayCaster rc(lab.mesh);
  const RosiScanner sc;
  const Iso3 T = sc.sensor_pose(*lab.start);
  std::uint64_t seed = 0;
  for (auto _ : state) {
    DepthImage img = sc.scan(rc, T, ++seed);
    benchmark::DoNotOptimize(img.cloud.points.data());
  }
}
BENCHMARK(BM_ScanLabFreshImage)->Unit(benchmark::kMillisecond);

// The bare rays alone (no noise, no depth image), for comparison with Embree's own figure.
void BM_RaysLab(benchmark::State& state) {
  const World lab = load_world("builtin:lab");
  const RayCaster rc(lab.mesh);
  const RosiScanner sc;
  const Iso3 T = sc.sensor_pose(*lab.start);
  std::vector<Vec3f> dirs;
  for (const auto& d : sc.directions()) dirs.push_back(T.linear().cast<float>() * d);
  std::vector<float> t(dirs.size());
  const Vec3f o = T.translation().cast<float>();
  for (auto _ : state) {
    rc.cast(o, dirs.data(), dirs.size(), 8.0f, t.data());
    benchmark::DoNotOptimize(t.data());
  }
}
BENCHMARK(BM_RaysLab)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
