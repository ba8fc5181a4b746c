// bench_eval: signed distances of 1 million model points to the builtin:clinic mesh (Sec. V-A;
// issue: goal <= 2 s on this machine). The points are drawn on the mesh's surface, area-weighted,
// with 1 cm of Gaussian noise along the normal, as a registered model's points lie.
#include <benchmark/benchmark.h>

#include <random>

#include "gridnbv/eval/model_error.hpp"
#include "gridnbv/world/load.hpp"

namespace {

using namespace gridnbv;

PointCloud surface_samples(const TriangleMesh& m, std::size_t n, std::uint64_t seed) {
  std::vector<double> cum;
  double total = 0;
  for (const auto& t : m.triangles) {
    total += 0.5 * (m.vertices[t[1]] - m.vertices[t[0]])
                       .cross(m.vertices[t[2]] - m.vertices[t[0]])
                       .cast<double>()
                       .norm();
    cum.push_back(total);
  }
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<float> noise(0.0f, 0.01f);
  PointCloud c;
  c.points.reserve(n);
  while (c.size() < n) {
    const auto k = static_cast<std::size_t>(
        std::lower_bound(cum.begin(), cum.end(), u(rng) * total) - cum.begin());
    const auto& t = m.triangles[std::min(k, m.triangles.size() - 1)];
    double a = u(rng), b = u(rng);
    if (a + b > 1) a = 1 - a, b = 1 - b;
    const Vec3f p0 = m.vertices[t[0]], e1 = m.vertices[t[1]] - p0, e2 = m.vertices[t[2]] - p0;
    const Vec3f nrm = e1.cross(e2).normalized();
    if (!nrm.allFinite()) continue;
    c.points.push_back(p0 + static_cast<float>(a) * e1 + static_cast<float>(b) * e2 +
                       noise(rng) * nrm);
  }
  return c;
}

struct Clinic {
  World world = load_world("builtin:clinic");
  PointCloud model = surface_samples(world.mesh, 1'000'000, 1);
};

// The whole evaluation of a merged model: the BVH, 1 M point queries, the statistics.
void BM_EvalClinic(benchmark::State& state) {
  static const Clinic c;
  EvalSettings s;
  s.threads = static_cast<int>(state.range(0));
  ModelErrorResult r;
  for (auto _ : state) {
    const SurfaceDistance sd(c.world.mesh);
    r = evaluate_model(c.model, c.world, sd, s);
    benchmark::DoNotOptimize(r.all.mean_m);
  }
  state.counters["points"] = static_cast<double>(c.model.size());
  state.counters["triangles"] = static_cast<double>(c.world.mesh.num_triangles());
  state.counters["std_m"] = r.all.std_m;
}
BENCHMARK(BM_EvalClinic)->Arg(1)->Arg(2)->ArgName("threads")->Unit(benchmark::kMillisecond);

// Merging 64 depth images' worth of points (4.1 M, as a builtin:lab mission) to 2 cm.
void BM_MergeModel(benchmark::State& state) {
  static const Clinic c;
  std::vector<PointCloud> images(4, c.model);
  for (auto& im : images)
    for (auto& p : im.points) p.x() += 0.001f;  // not identical copies
  for (auto _ : state) {
    const PointCloud m = merge_model(images, 0.02);
    benchmark::DoNotOptimize(m.points.data());
  }
}
BENCHMARK(BM_MergeModel)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
