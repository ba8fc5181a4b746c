// icp_basin: the convergence basin of gridnbv ICP on the bench_icp pair (docs/registration.md).
// Run: build/bin/icp_basin [nearest|projective|refine_projective [normal_planarity
// [coarse_sample_stride]]]
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "gridnbv/registration/icp.hpp"
#include "icp_pair.hpp"
using namespace gridnbv;
// The lab pair (0.3 m, 10 deg) started from the truth perturbed by an offset of d metres in one of
// 8 directions and yaw y degrees (alternating sign): success = accepted with < 1 cm and < 0.1 deg.
int main(int argc, char** argv) {
  auto p = bench::make_lab_pair(0.3, 10.0);
  IcpSettings s;
  if (argc > 1) {
    const auto a = parse_enum<IcpAssociation>(argv[1]);
    if (!a) {
      std::fprintf(stderr, "icp_basin: association must be %s\n",
                   enum_choices<IcpAssociation>().c_str());
      return 2;
    }
    s.association = *a;
  }
  if (argc > 2) s.normal_planarity = std::atof(argv[2]);
  if (argc > 3) s.coarse_sample_stride = std::atoi(argv[3]);
  try {
    s.validate();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "icp_basin: %s\n", e.what());
    return 2;
  }
  ScanFeatures src(p.source, s), dst(p.target, s);
  printf(
      "| offset \\ yaw | 0 deg | 5 deg | 10 deg | 20 deg | 30 deg |\n|---|---|---|---|---|---|\n");
  for (double d : {0.0, 0.1, 0.25, 0.5, 1.0, 1.5}) {
    printf("| %.2f m |", d);
    for (double y : {0.0, 5.0, 10.0, 20.0, 30.0}) {
      int ok = 0, n = 0;
      for (int k = 0; k < 8; ++k) {
        const double a = k * std::numbers::pi / 4;
        Iso3 P = iso3_from_xyzrpy(d * cos(a), d * sin(a), 0, 0, 0, deg2rad(k % 2 ? y : -y));
        auto r = register_scans(src, dst, p.T_target_source * P, s);
        auto [t, e] = bench::pose_error(r.T_target_source, p.T_target_source);
        ok += r.accepted && t < 0.01 && e < 0.1;
        ++n;
      }
      printf(" %d/%d |", ok, n);
    }
    printf("\n");
  }
}
