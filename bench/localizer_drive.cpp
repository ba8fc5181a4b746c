// localizer_drive: ScanLocalizer on a fixed drive through builtin:lab (room A ring, its door, the
// corridor out and back), an image a metre, odometry 5 % and 2 deg per m: the ATE of odometry and
// of the localiser, and the registration edges more than 2 cm or 0.2 deg off the truth. Options as
// key value pairs (weak, refs, minsig, tres, sres, huber, overlap, nrad, assoc: 0 nearest,
// 1 projective, 2 refine_projective (the default), verbose); an odd
// count lists every pose.
// Run: build/bin/localizer_drive
#include <Eigen/Eigenvalues>
#include <cstdio>
#include <random>

#include "gridnbv/registration/localizer.hpp"
#include "icp_pair.hpp"
using namespace gridnbv;

namespace {

LocalizerSettings settings_from(int argc, char** argv, bool& verbose) {
  LocalizerSettings ls;
  for (int a = 1; a + 1 < argc; a += 2) {
    std::string k = argv[a];
    double v = atof(argv[a + 1]);
    if (k == "weak") ls.icp.weak_constraint = v;
    if (k == "refs") ls.max_references = (int)v;
    if (k == "minsig") ls.min_sigma_m = v;
    if (k == "tres") ls.icp.target_resolution_m = v;
    if (k == "sres") ls.icp.source_resolution_m = v;
    if (k == "huber") ls.graph.huber_loss = v;
    if (k == "overlap") ls.min_reference_overlap = v;
    if (k == "nrad") ls.icp.normal_radius_m = v;
    if (k == "assoc")
      ls.icp.association = v == 0   ? IcpAssociation::kNearest
                           : v == 1 ? IcpAssociation::kProjective
                                    : IcpAssociation::kRefineProjective;
    if (k == "verbose") verbose = v != 0;
  }
  return ls;
}

// The true poses: room A's ring at its centre, its door (3.55, 2.0), the corridor y = 1.0 to
// x = 17 and back to x = 4, an image every metre.
std::vector<Pose2> drive() {
  std::vector<Pose2> truth;
  truth.push_back({1.5, 4.0, 0.0});
  for (int k = 1; k < 4; ++k) truth.push_back({1.5, 4.0, deg2rad(90.0 * k)});
  auto go = [&](Vec2 to) {
    Pose2 p = truth.back();
    Vec2 from(p.x, p.y);
    const double len = (to - from).norm(), yaw = std::atan2(to.y() - from.y(), to.x() - from.x());
    const int n = std::max(1, (int)std::ceil(len / 1.0));
    for (int i = 1; i <= n; ++i) {
      Vec2 q = from + (to - from) * (double(i) / n);
      truth.push_back({q.x(), q.y(), yaw});
    }
  };
  go({3.55, 3.0});
  go({3.55, 1.0});
  go({17.0, 1.0});
  go({4.0, 1.2});
  return truth;
}

// The odometry increments, 5 % of distance and 2 deg per metre (plus 0.5 % of each turn), drawn
// once.
std::vector<Pose2> odometry_increments(const std::vector<Pose2>& truth) {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> N(0, 1);
  std::vector<Pose2> incs(truth.size());
  for (std::size_t i = 1; i < truth.size(); ++i) {
    Pose2 inc = relative_pose(truth[i - 1], truth[i]);
    const double d = std::hypot(inc.x, inc.y);
    inc.x *= 1 + 0.05 * N(rng);
    inc.yaw += deg2rad(2.0) * d * N(rng) + 0.005 * inc.yaw * N(rng);
    incs[i] = inc;
  }
  return incs;
}

// The registration edges more than 2 cm or 0.2 deg off the truth.
void print_bad_edges(const ScanLocalizer& loc, const std::vector<Pose2>& truth) {
  for (const auto& e : loc.graph().edges()) {
    if (!e.loop) continue;  // registration edges only
    const Pose2 t = relative_pose(truth[e.i], truth[e.j]);
    const double et = std::hypot(e.T_i_j.x - t.x, e.T_i_j.y - t.y),
                 ea = rad2deg(std::abs(wrap_angle(e.T_i_j.yaw - t.yaw)));
    if (et > 0.02 || ea > 0.2) {
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(e.information.topLeftCorner<2, 2>());
      printf("edge %d-%d %s: err %.3f m %.2f deg  (dx %.3f dy %.3f) info eig %.3g %.3g\n", e.i, e.j,
             "reg", et, ea, e.T_i_j.x - t.x, e.T_i_j.y - t.y, es.eigenvalues()(0),
             es.eigenvalues()(1));
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  const World w = load_world("builtin:lab");
  const RayCaster rc(w.mesh);
  const RosiScanner sc;
  bool verbose = false;  // every image's registrations
  ScanLocalizer loc(settings_from(argc, argv, verbose), sc.settings().T_base_sensor());
  const std::vector<Pose2> truth = drive();
  const std::vector<Pose2> incs = odometry_increments(truth);
  Pose2 odo = truth[0];
  for (std::size_t i = 0; i < truth.size(); ++i) {
    if (i > 0) odo = compose(odo, incs[i]);
    auto r = loc.add(sc.scan(rc, sc.sensor_pose(truth[i]), 100 + i).cloud, odo);
    if (verbose) printf("%zu: %s\n", i, r.detail.c_str());
    loc.odometry_reset(r.pose);
    odo = r.pose;
  }
  // The same increments integrated alone (odometry only) against the localiser's final poses.
  Pose2 o = truth[0];
  double se_odo = 0, se = 0, worst = 0;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    if (i > 0) o = compose(o, incs[i]);
    se_odo += std::pow(std::hypot(o.x - truth[i].x, o.y - truth[i].y), 2);
    const Pose2 p = loc.poses()[i];
    const double e = std::hypot(p.x - truth[i].x, p.y - truth[i].y);
    worst = std::max(worst, e);
    se += e * e;
    if (argc % 2 == 0) printf("%zu %.3f %.3f e %.3f\n", i, truth[i].x, truth[i].y, e);
  }
  print_bad_edges(loc, truth);
  const auto& st = loc.stats();
  printf(
      "images %zu ATE odometry %.3f m, localiser %.4f m (worst %.3f); accepted %d failed %d loops "
      "%d\n",
      truth.size(), std::sqrt(se_odo / truth.size()), std::sqrt(se / truth.size()), worst,
      st.accepted, st.failed, st.loop_edges);
}
