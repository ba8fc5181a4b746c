// Segmentation of the room segmentation benchmark's maps (docs/segmentation.md): the goal is
// <= 1 s a map on one core.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "gridnbv/mission/segment_files.hpp"

namespace {

const char* const kMaps[] = {"lab_ipa",
                             "office_a",
                             "Freiburg52_scan",
                             "NLB",
                             "lab_ipa_furnitures",
                             "office_a_furnitures",
                             "Freiburg52_scan_furnitures",
                             "NLB_furnitures"};

std::string map_path(int i) {
  const char* env = std::getenv("GRIDNBV_DATA");
  const std::filesystem::path data = env ? env : GRIDNBV_DATA_DIR;
  return (data / "floorplans/ipa-room-segmentation" / (std::string(kMaps[i]) + ".png")).string();
}

void BM_SegmentIpaMap(benchmark::State& state) {
  const std::string path = map_path(static_cast<int>(state.range(0)));
  if (!std::filesystem::exists(path)) {
    state.SkipWithError(("real data not found: " + path + " (set GRIDNBV_DATA)").c_str());
    return;
  }
  gridnbv::SegmentInputOptions o;
  o.meters_per_pixel = 0.05;
  const gridnbv::SegmentSource src = gridnbv::load_segment_source(path, o);
  std::size_t regions = 0;
  for (auto _ : state) {
    const gridnbv::Segmentation s = gridnbv::segment_free_space(src.map);
    regions = s.regions.size();
    benchmark::DoNotOptimize(regions);
  }
  state.SetLabel(kMaps[state.range(0)]);
  state.counters["regions"] = static_cast<double>(regions);
  state.counters["pixels"] = static_cast<double>(src.map.free.size());
}
BENCHMARK(BM_SegmentIpaMap)->DenseRange(0, 7)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
