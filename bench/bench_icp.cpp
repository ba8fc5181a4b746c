// bench_icp: two builtin:lab depth images 0.3 m and 10 deg apart, registered from an identity
// start (issue: gridnbv <= 10 ms on one core, <= 2 mm and <= 0.03 deg error), and the same pair
// with PCL's IterativeClosestPoint (full clouds) and Open3D's point-to-plane ICP (5 cm voxel
// copies).
#include <benchmark/benchmark.h>

#include "gridnbv/registration/icp.hpp"
#include "gridnbv/sensor/rosi.hpp"
#include "gridnbv/world/load.hpp"
#include "icp_pair.hpp"

#ifdef GRIDNBV_BENCH_PCL
#include <pcl/point_types.h>
#include <pcl/registration/icp.h>
#endif
#ifdef GRIDNBV_BENCH_OPEN3D
#include <open3d/Open3D.h>
#endif

namespace {

using namespace gridnbv;

const bench::IcpPair& pair() {
  static const bench::IcpPair p = bench::make_lab_pair(0.3, 10.0);
  return p;
}

void report(benchmark::State& state, const Iso3& T_est) {
  const auto [t, r] = bench::pose_error(T_est, pair().T_target_source);
  state.counters["t_err_m"] = t;
  state.counters["r_err_deg"] = r;
}

// Both images prepared (thinning, silhouettes, normals, k-d tree) and registered, with the
// defaults (k-d tree correspondences, projective ones once an update at the final threshold is
// small), with projective ones throughout and with the k-d tree throughout.
void run_pair(benchmark::State& state, const IcpSettings& s) {
  const auto& p = pair();
  IcpResult r;
  for (auto _ : state) {
    const ScanFeatures src(p.source, s, ScanFeatures::Role::kSource),
        dst(p.target, s, ScanFeatures::Role::kTarget);
    r = register_scans(src, dst, Iso3::Identity(), s);
    benchmark::DoNotOptimize(r.rms_m);
  }
  report(state, r.T_target_source);
  state.counters["iterations"] = r.iterations;
  state.counters["accepted"] = r.accepted;
}
void BM_IcpGridnbv(benchmark::State& state) { run_pair(state, IcpSettings{}); }
BENCHMARK(BM_IcpGridnbv)->Unit(benchmark::kMillisecond);
void BM_IcpGridnbvProjective(benchmark::State& state) {
  IcpSettings s;
  s.association = IcpAssociation::kProjective;
  run_pair(state, s);
}
BENCHMARK(BM_IcpGridnbvProjective)->Unit(benchmark::kMillisecond);
void BM_IcpGridnbvNearest(benchmark::State& state) {  // the k-d tree throughout
  IcpSettings s;
  s.association = IcpAssociation::kNearest;
  run_pair(state, s);
}
BENCHMARK(BM_IcpGridnbvNearest)->Unit(benchmark::kMillisecond);

// The registration alone, both images prepared beforehand (in a mission each image is prepared
// once, when it is taken, and then serves as source and as target).
void BM_IcpGridnbvPrepared(benchmark::State& state) {
  const auto& p = pair();
  IcpSettings s;
  s.method = state.range(0) ? IcpMethod::kPointToPlane : IcpMethod::kPointToPoint;
  s.association = static_cast<IcpAssociation>(state.range(1));  // 0 nearest, 1 projective, 2 refine
  const ScanFeatures src(p.source, s), dst(p.target, s);
  IcpResult r;
  for (auto _ : state) {
    r = register_scans(src, dst, Iso3::Identity(), s);
    benchmark::DoNotOptimize(r.rms_m);
  }
  report(state, r.T_target_source);
  state.counters["iterations"] = r.iterations;
  state.counters["accepted"] = r.accepted;
}
// assoc: 0 nearest, 1 projective, 2 refine_projective (the default).
BENCHMARK(BM_IcpGridnbvPrepared)
    ->Args({1, 2})
    ->Args({1, 1})
    ->Args({1, 0})
    ->Args({0, 1})
    ->ArgNames({"plane", "assoc"})
    ->Unit(benchmark::kMillisecond);

#ifdef GRIDNBV_BENCH_PCL
pcl::PointCloud<pcl::PointXYZ>::Ptr to_pcl(const PointCloud& c) {
  pcl::PointCloud<pcl::PointXYZ>::Ptr out(new pcl::PointCloud<pcl::PointXYZ>);
  for (std::size_t i = 0; i < c.size(); ++i)
    if (c.is_return(i)) out->push_back({c.points[i].x(), c.points[i].y(), c.points[i].z()});
  return out;
}

void BM_IcpPcl(benchmark::State& state) {
  const auto src = to_pcl(pair().source), dst = to_pcl(pair().target);
  Eigen::Matrix4f T = Eigen::Matrix4f::Identity();
  for (auto _ : state) {
    pcl::IterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ> icp;
    icp.setInputSource(src);
    icp.setInputTarget(dst);
    icp.setMaxCorrespondenceDistance(1.0);
    icp.setMaximumIterations(50);
    icp.setTransformationEpsilon(1e-10);
    icp.setEuclideanFitnessEpsilon(1e-10);
    pcl::PointCloud<pcl::PointXYZ> aligned;
    icp.align(aligned);
    T = icp.getFinalTransformation();
  }
  Iso3 est(T.cast<double>());
  report(state, est);
  state.counters["points"] = static_cast<double>(src->size());
}
BENCHMARK(BM_IcpPcl)->Unit(benchmark::kMillisecond)->Iterations(1);
#endif

#ifdef GRIDNBV_BENCH_OPEN3D
std::shared_ptr<open3d::geometry::PointCloud> to_o3d(const PointCloud& c) {
  auto out = std::make_shared<open3d::geometry::PointCloud>();
  for (std::size_t i = 0; i < c.size(); ++i)
    if (c.is_return(i)) out->points_.push_back(c.points[i].cast<double>());
  return out;
}

void BM_IcpOpen3d(benchmark::State& state) {
  namespace reg = open3d::pipelines::registration;
  const auto src_full = to_o3d(pair().source), dst_full = to_o3d(pair().target);
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  for (auto _ : state) {
    auto src = src_full->VoxelDownSample(0.05), dst = dst_full->VoxelDownSample(0.05);
    dst->EstimateNormals(open3d::geometry::KDTreeSearchParamHybrid(0.25, 30));
    const auto res = reg::RegistrationICP(*src, *dst, 1.0, Eigen::Matrix4d::Identity(),
                                          reg::TransformationEstimationPointToPlane(),
                                          reg::ICPConvergenceCriteria(1e-8, 1e-8, 50));
    T = res.transformation_;
  }
  report(state, Iso3(T));
}
BENCHMARK(BM_IcpOpen3d)->Unit(benchmark::kMillisecond);
#endif

}  // namespace

BENCHMARK_MAIN();
