// bench_grid: inserting one 64,800-point depth image of builtin:lab into the navigation grid,
// attributes included (goal <= 1 ms on one core), beside OctoMap's insertPointCloud of the same
// points at the same 5 cm resolution and 8 m range. Memory: the grid of a fully scanned
// builtin:clinic beside OctoMap's memoryUsage() for the same points.
#include <benchmark/benchmark.h>
#include <octomap/octomap.h>

#include <numbers>

#include "gridnbv/grid/nav_grid.hpp"
#include "gridnbv/sensor/rosi.hpp"
#include "gridnbv/world/load.hpp"

namespace {

using namespace gridnbv;

struct LabImage {
  DepthImage img;
  PointCloud world;
  LabImage() {
    const World lab = load_world("builtin:lab");
    const RayCaster rc(lab.mesh);
    const RosiScanner sc;
    img = sc.scan(rc, sc.sensor_pose(*lab.start), 1);
    world = img.world_cloud();
  }
};
const LabImage& lab_image() {
  static const LabImage l;
  return l;
}

// Into an empty grid that already covers the lab (allocation is not what is measured):
// classification, inflation and step checks of every touched cell all count.
void BM_GridInsert(benchmark::State& state) {
  const PointCloud& pc = lab_image().world;
  NavGrid empty;
  empty.cover(Vec2(-1, -1), Vec2(21, 10));
  NavGrid g = empty;
  std::size_t cells = 0;
  for (auto _ : state) {
    state.PauseTiming();
    g = empty;  // reuses g's storage
    state.ResumeTiming();
    cells = g.insert(pc).cells_touched;
    benchmark::DoNotOptimize(g.cells().data());
  }
  state.counters["points"] = static_cast<double>(pc.count_returns());
  state.counters["cells_touched"] = static_cast<double>(cells);
}
BENCHMARK(BM_GridInsert)->Unit(benchmark::kMillisecond);

// The first image of a mission: the grid is allocated (2.6 MB for the lab) as well.
void BM_GridInsertFirst(benchmark::State& state) {
  const PointCloud& pc = lab_image().world;
  for (auto _ : state) {
    NavGrid g;
    benchmark::DoNotOptimize(g.insert(pc).cells_touched);
  }
}
BENCHMARK(BM_GridInsertFirst)->Unit(benchmark::kMillisecond);

// The same image again into a grid that already holds it (a re-scan of known space).
void BM_GridInsertAgain(benchmark::State& state) {
  const PointCloud& pc = lab_image().world;
  NavGrid g;
  g.insert(pc);
  for (auto _ : state) benchmark::DoNotOptimize(g.insert(pc).cells_touched);
}
BENCHMARK(BM_GridInsertAgain)->Unit(benchmark::kMillisecond);

octomap::Pointcloud to_octomap(const PointCloud& pc) {
  octomap::Pointcloud out;
  for (std::size_t i = 0; i < pc.size(); ++i)
    if (pc.is_return(i)) out.push_back(pc.points[i].x(), pc.points[i].y(), pc.points[i].z());
  return out;
}

void BM_OctomapInsert(benchmark::State& state) {
  const LabImage& l = lab_image();
  const octomap::Pointcloud cloud = to_octomap(l.world);
  const Vec3 o = l.img.T_world_sensor.translation();
  for (auto _ : state) {
    octomap::OcTree tree(0.05);
    tree.insertPointCloud(cloud, octomap::point3d(o.x(), o.y(), o.z()), 8.0);
    benchmark::DoNotOptimize(tree.size());
  }
  state.counters["points"] = static_cast<double>(cloud.size());
}
BENCHMARK(BM_OctomapInsert)->Unit(benchmark::kMillisecond);

// A fully scanned clinic: FastRoomScans in every room and along the corridor.
void BM_ClinicMemory(benchmark::State& state) {
  const World w = load_world("builtin:clinic");
  const RayCaster rc(w.mesh);
  const RosiScanner sc;
  std::vector<Vec2> spots;
  for (int i = 0; i < 5; ++i) {
    spots.push_back({10.0 * i + 5, 5.4});
    spots.push_back({10.0 * i + 5, -3.0});
  }
  for (double x = 3; x < 47; x += 6) spots.push_back({x, 1.2});
  std::vector<PointCloud> clouds;
  std::vector<Vec3> origins;
  for (const auto& p : spots)
    for (int k = 0; k < 4; ++k) {
      const Iso3 T = sc.sensor_pose({p.x(), p.y(), k * std::numbers::pi / 2});
      clouds.push_back(sc.scan(rc, T, clouds.size()).world_cloud());
      origins.push_back(T.translation());
    }
  std::size_t grid_bytes = 0, octo_bytes = 0, explored = 0;
  for (auto _ : state) {
    NavGrid g;
    for (const auto& c : clouds) g.insert(c);
    grid_bytes = g.memory_bytes();
    explored = g.count(kExplored);
    octomap::OcTree tree(0.05);
    for (std::size_t i = 0; i < clouds.size(); ++i)
      tree.insertPointCloud(to_octomap(clouds[i]),
                            octomap::point3d(origins[i].x(), origins[i].y(), origins[i].z()), 8.0);
    octo_bytes = tree.memoryUsage();
  }
  state.counters["images"] = static_cast<double>(clouds.size());
  state.counters["grid_MB"] = static_cast<double>(grid_bytes) / 1e6;
  state.counters["grid_explored_m2"] = static_cast<double>(explored) * 0.0025;
  state.counters["octomap_MB"] = static_cast<double>(octo_bytes) / 1e6;
}
BENCHMARK(BM_ClinicMemory)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
