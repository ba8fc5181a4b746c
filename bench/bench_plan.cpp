// bench_plan: one full next-best-view decision (reachability, rating of every candidate over K
// headings, path to the best) on builtin:lab after its first FastRoomScan (goal <= 30 ms) and on
// builtin:clinic about half explored (goal <= 150 ms), default settings, this machine's threads.
// BM_PlanArea/N shows how the time grows with the explored area (N FastRoomScans).
#include <benchmark/benchmark.h>

#include <numbers>

#include "gridnbv/planning/nbv.hpp"
#include "gridnbv/sensor/rosi.hpp"
#include "gridnbv/world/load.hpp"

namespace {

using namespace gridnbv;

NavGrid scanned(const std::string& world, const std::vector<Vec2>& spots) {
  const World w = load_world(world);
  const RayCaster rc(w.mesh);
  const RosiScanner sc;
  NavGrid g;
  std::uint64_t seed = 1;
  for (const auto& p : spots)
    for (int k = 0; k < 4; ++k)
      g.insert(sc.scan(rc, sc.sensor_pose({p.x(), p.y(), k * std::numbers::pi / 2}), seed++)
                   .world_cloud());
  return g;
}

void run(benchmark::State& state, const NavGrid& g, const Pose2& robot, RegionType type) {
  NbvDecision d;
  for (auto _ : state) {
    d = decide_next_view(g, robot, type);
    benchmark::DoNotOptimize(d.rating.ranked.data());
  }
  state.counters["explored_m2"] = static_cast<double>(g.count(kExplored)) * g.cell_m() * g.cell_m();
  state.counters["candidates"] = static_cast<double>(d.rating.reachable);
  state.counters["best_quality"] = d.rating.has_view() ? d.rating.ranked.front().quality : 0.0;
}

void BM_PlanLab(benchmark::State& state) {
  static const NavGrid g = scanned("builtin:lab", {{1.5, 4.0}});
  run(state, g, {1.5, 4.0, 0.0}, RegionType::kRoom);
}
BENCHMARK(BM_PlanLab)->Unit(benchmark::kMillisecond)->UseRealTime();

// FastRoomScan spots exploring the clinic from west to east, corridor and rooms.
const std::vector<Vec2> kClinicSpots = {{3, 1.2},  {5, 5.4},  {5, -3},   {9, 1.2},  {15, 1.2},
                                        {15, 5.4}, {15, -3},  {21, 1.2}, {25, 5.4}, {25, -3},
                                        {27, 1.2}, {33, 1.2}, {35, 5.4}, {35, -3},  {39, 1.2},
                                        {45, 5.4}, {45, -3},  {44, 1.2}};

// About half of it: the first ten spots (the west half: rooms 1 to 3 on both sides, corridor to 27
// m).
void BM_PlanClinic(benchmark::State& state) {
  static const NavGrid g =
      scanned("builtin:clinic", {kClinicSpots.begin(), kClinicSpots.begin() + 10});
  run(state, g, {25.0, -3.0, 0.0}, RegionType::kFloor);
}
BENCHMARK(BM_PlanClinic)->Unit(benchmark::kMillisecond)->UseRealTime();

// Time against explored area: the first N spots.
void BM_PlanArea(benchmark::State& state) {
  std::vector<Vec2> all(kClinicSpots.begin(), kClinicSpots.begin() + state.range(0));
  const NavGrid g = scanned("builtin:clinic", all);
  run(state, g, {all.back().x(), all.back().y(), 0.0}, RegionType::kFloor);
}
BENCHMARK(BM_PlanArea)
    ->Arg(1)
    ->Arg(2)
    ->Arg(4)
    ->Arg(8)
    ->Arg(12)
    ->Arg(18)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
