#include "gridnbv/registration/icp.hpp"

#include <nanoflann.hpp>

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "gridnbv/core/error.hpp"

namespace gridnbv {

void IcpSettings::validate() const {
  auto bad = [](const std::string& k, const std::string& w) { throw Error("config", "registration." + k + ": " + w); };
  if (method != "point_to_plane" && method != "point_to_point") bad("method", "must be point_to_plane or point_to_point");
  if (!(target_resolution_m >= 0.005 && target_resolution_m <= 2)) bad("target_resolution_m", "must lie in [0.005, 2]");
  if (!(source_resolution_m >= 0.005 && source_resolution_m <= 2)) bad("source_resolution_m", "must lie in [0.005, 2]");
  if (!(silhouette_jump_m > 0)) bad("silhouette_jump_m", "must be > 0");
  if (silhouette_iterations < 0) bad("silhouette_iterations", "must be >= 0");
  if (max_iterations < 1 || max_iterations > 1000) bad("max_iterations", "must lie in [1, 1000]");
  if (!(min_correspondence_m > 0 && min_correspondence_m <= max_correspondence_m))
    bad("min_correspondence_m", "must be > 0 and <= max_correspondence_m");
  if (!(shrink > 0 && shrink <= 1)) bad("shrink", "must lie in (0, 1]");
  if (!(normal_radius_m > 0)) bad("normal_radius_m", "must be > 0");
  if (!(converged_translation_m > 0) || !(converged_rotation_deg > 0)) bad("converged_translation_m", "convergence thresholds must be > 0");
  if (min_inliers < 3) bad("min_inliers", "must be >= 3");
  if (!(min_overlap >= 0 && min_overlap <= 1)) bad("min_overlap", "must lie in [0, 1]");
  if (!(max_rms_m > 0)) bad("max_rms_m", "must be > 0");
  if (!(max_correction_m > 0) || !(max_correction_deg > 0)) bad("max_correction_m", "must be > 0");
  if (!(weak_constraint >= 0 && weak_constraint < 1)) bad("weak_constraint", "must lie in [0, 1)");
}

// ---- k-d tree over the thinned points (nanoflann dataset adaptor) ----

namespace {
// Holds the points' buffer, not their vector: a moved ScanFeatures keeps the buffer.
struct PointsAdaptor {
  const Vec3f* pts;
  std::size_t n;
  std::size_t kdtree_get_point_count() const { return n; }
  float kdtree_get_pt(std::size_t i, std::size_t d) const { return pts[i][static_cast<int>(d)]; }
  template <class B>
  bool kdtree_get_bbox(B&) const { return false; }
};
using KdTree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, PointsAdaptor>, PointsAdaptor, 3, std::uint32_t>;

std::uint64_t cube_key(const Vec3f& p, float inv_res) {
  constexpr std::int64_t kHalf = 1 << 20;
  auto c = [&](float v) {
    const auto k = static_cast<std::int64_t>(std::floor(v * inv_res)) + kHalf;
    return static_cast<std::uint64_t>(std::clamp<std::int64_t>(k, 0, 2 * kHalf - 1));
  };
  return (c(p.x()) << 42) | (c(p.y()) << 21) | c(p.z());
}

// The plane through `nb` (at least 5 points): unit normal, or zero when they do not span a plane.
Vec3f fit_normal(const Vec3f* nb, int n) {
  if (n < 5) return Vec3f::Zero();
  Vec3f mean = Vec3f::Zero();
  for (int i = 0; i < n; ++i) mean += nb[i];
  mean /= static_cast<float>(n);
  Eigen::Matrix3f C = Eigen::Matrix3f::Zero();
  for (int i = 0; i < n; ++i) {
    const Vec3f d = nb[i] - mean;
    C += d * d.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3f> es;
  es.computeDirect(C);
  const Vec3f ev = es.eigenvalues();  // ascending
  // A plane: the smallest spread well below the middle one (not a line, not a blob).
  if (!(ev(1) > 0) || ev(0) > 0.2f * ev(1)) return Vec3f::Zero();
  return es.eigenvectors().col(0).normalized();
}
}  // namespace

struct ScanFeatures::Tree {
  PointsAdaptor adaptor;
  KdTree index;
  explicit Tree(const std::vector<Vec3f>* p) : adaptor{p->data(), p->size()}, index(3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(12)) {}
};

std::vector<std::size_t> thin_to_resolution(const std::vector<Vec3f>& pts, double res, std::vector<Vec3f>* centroids) {
  if (!(res > 0)) throw Error("thinning", "resolution must be > 0");
  const float inv = static_cast<float>(1.0 / res);
  // An open-addressing table of cubes, reused per thread: a depth image has 64,800 points, and on
  // some VMs faulting in a fresh table's pages costs more than the thinning (as in RosiScanner).
  std::size_t cap = 64;
  int bits = 6;
  while (cap < 2 * pts.size()) cap *= 2, ++bits;
  constexpr std::uint64_t kEmpty = ~0ull;
  thread_local std::vector<std::uint64_t> keys;
  thread_local std::vector<std::uint32_t> slot_of;  // table slot -> cube number
  keys.assign(cap, kEmpty);
  slot_of.resize(cap);
  std::vector<std::size_t> first;
  std::vector<Eigen::Vector4f> sums;  // x, y, z, count
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const Vec3f& p = pts[i];
    const std::uint64_t k = cube_key(p, inv);
    std::size_t h = static_cast<std::size_t>((k * 0x9E3779B97F4A7C15ull) >> (64 - bits));  // the top bits mix all of k
    while (keys[h] != kEmpty && keys[h] != k) h = (h + 1) & (cap - 1);
    if (keys[h] == kEmpty) {
      keys[h] = k;
      slot_of[h] = static_cast<std::uint32_t>(first.size());
      first.push_back(i);
      if (centroids) sums.emplace_back(0.0f, 0.0f, 0.0f, 0.0f);
    }
    if (centroids) sums[slot_of[h]] += Eigen::Vector4f(p.x(), p.y(), p.z(), 1.0f);
  }
  if (centroids) {
    centroids->resize(first.size());
    for (std::size_t c = 0; c < first.size(); ++c) (*centroids)[c] = sums[c].head<3>() / sums[c].w();
  }
  return first;  // in input order: deterministic
}

std::vector<std::size_t> find_silhouettes(const PointCloud& c, double jump_m) {
  if (!c.has_line() || !c.has_beam() || !c.has_range()) return {};
  int lines = 0, beams = 0;
  for (std::size_t i = 0; i < c.size(); ++i) lines = std::max<int>(lines, c.line[i] + 1), beams = std::max<int>(beams, c.beam[i] + 1);
  // (line, beam) -> index; -1 where the image has no beam. Scratch, reused per thread.
  thread_local std::vector<std::int32_t> at;
  at.assign(static_cast<std::size_t>(lines) * beams, -1);
  for (std::size_t i = 0; i < c.size(); ++i) at[static_cast<std::size_t>(c.line[i]) * beams + c.beam[i]] = static_cast<std::int32_t>(i);
  auto range_at = [&](int l, int b, bool& ret) -> float {
    const std::int32_t k = at[static_cast<std::size_t>(l) * beams + b];
    if (k < 0) {
      ret = false;
      return 0.0f;
    }
    ret = c.is_return(static_cast<std::size_t>(k));
    return c.range_m[static_cast<std::size_t>(k)];
  };
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (!c.is_return(i)) continue;
    const int l = c.line[i], b = c.beam[i];
    const float r = c.range_m[i];
    const float jump = static_cast<float>(jump_m) + 0.05f * r;
    bool edge = false;
    const int nb[4][2] = {{l, b - 1}, {l, b + 1}, {l - 1, b}, {l + 1, b}};
    for (const auto& q : nb) {
      if (q[0] < 0 || q[1] < 0 || q[0] >= lines || q[1] >= beams) continue;
      bool ret = false;
      const float rn = range_at(q[0], q[1], ret);
      if (at[static_cast<std::size_t>(q[0]) * beams + q[1]] < 0) continue;
      if (!ret || rn - r > jump) {  // a no-return or a farther surface beside it: r is in front
        edge = true;
        break;
      }
    }
    if (edge) out.push_back(i);
  }
  return out;
}

ScanFeatures::ScanFeatures(const PointCloud& cloud, const IcpSettings& s, Role role) : role_(role) {
  thread_local std::vector<Vec3f> returns;  // scratch, reused (see thin_to_resolution)
  thread_local std::vector<std::uint32_t> raw_of;  // index into cloud
  returns.clear();
  raw_of.clear();
  for (std::size_t i = 0; i < cloud.size(); ++i)
    if (cloud.is_return(i)) {
      if (!cloud.points[i].allFinite()) throw Error("registration", "a point is not finite");
      returns.push_back(cloud.points[i]);
      raw_of.push_back(static_cast<std::uint32_t>(i));
    }
  // The target points are the centroids of their cubes: the range noise averaged, and no bias
  // from choosing which noisy point stands for a cube.
  std::vector<std::size_t> kept;
  if (role == Role::kSource) {  // a source needs the sample only: one thinning, to its resolution
    thin_to_resolution(returns, s.source_resolution_m, &sample_);
  } else {
    kept = thin_to_resolution(returns, s.target_resolution_m, &points_);
    if (role == Role::kBoth)  // a target only never registers itself: no sample
      for (std::size_t i : thin_to_resolution(points_, s.source_resolution_m)) sample_.push_back(points_[i]);
  }
  structured_ = cloud.has_line() && cloud.has_beam() && cloud.has_range();
  if (structured_ && role != Role::kTarget) {
    std::vector<Vec3f> sil;
    for (std::size_t i : find_silhouettes(cloud, s.silhouette_jump_m)) sil.push_back(cloud.points[i]);
    for (std::size_t i : thin_to_resolution(sil, s.source_resolution_m)) silhouettes_.push_back(sil[i]);
  }
  if (role == Role::kSource) return;
  tree_ = std::make_unique<Tree>(&points_);
  normals_.assign(points_.size(), Vec3f::Zero());
  const float r2 = static_cast<float>(s.normal_radius_m * s.normal_radius_m);
  constexpr int kMax = 16;
  Vec3f nb[kMax];
  if (structured_) {
    // Normals from the depth image's own neighbours: a 3 x 3 window of lines and beams around
    // each kept point, three apart, those within normal_radius_m (no search needed).
    int lines = 0, beams = 0;
    for (std::size_t i = 0; i < cloud.size(); ++i)
      lines = std::max<int>(lines, cloud.line[i] + 1), beams = std::max<int>(beams, cloud.beam[i] + 1);
    thread_local std::vector<std::int32_t> at;
    at.assign(static_cast<std::size_t>(lines) * beams, -1);
    for (std::size_t i = 0; i < cloud.size(); ++i)
      if (cloud.is_return(i)) at[static_cast<std::size_t>(cloud.line[i]) * beams + cloud.beam[i]] = static_cast<std::int32_t>(i);
    for (std::size_t k = 0; k < kept.size(); ++k) {
      const std::uint32_t i = raw_of[kept[k]];
      const int l = cloud.line[i], b = cloud.beam[i];
      const Vec3f& p = cloud.points[i];
      int n = 0;
      for (int dl = -3; dl <= 3; dl += 3)
        for (int db = -3; db <= 3; db += 3) {
          const int ll = l + dl, bb = b + db;
          if (ll < 0 || bb < 0 || ll >= lines || bb >= beams) continue;
          const std::int32_t j = at[static_cast<std::size_t>(ll) * beams + bb];
          if (j >= 0 && (cloud.points[static_cast<std::size_t>(j)] - p).squaredNorm() <= r2) nb[n++] = cloud.points[static_cast<std::size_t>(j)];
        }
      Vec3f nv = fit_normal(nb, n);
      if (nv.dot(p) > 0) nv = -nv;  // towards the sensor at the origin
      normals_[k] = nv;
    }
  } else {
    // No image structure (a recorded cloud): the nearest thinned points.
    std::uint32_t idx[16];
    float d2[16];
    for (std::size_t i = 0; i < points_.size(); ++i) {
      const std::size_t found = tree_->index.knnSearch(points_[i].data(), 16, idx, d2);
      int n = 0;
      for (std::size_t k = 0; k < found; ++k)
        if (d2[k] <= r2) nb[n++] = points_[idx[k]];
      Vec3f nv = fit_normal(nb, n);
      if (nv.dot(points_[i]) > 0) nv = -nv;
      normals_[i] = nv;
    }
  }
}

ScanFeatures::~ScanFeatures() = default;
ScanFeatures::ScanFeatures(ScanFeatures&& o) noexcept = default;
ScanFeatures& ScanFeatures::operator=(ScanFeatures&& o) noexcept = default;

int ScanFeatures::nearest(const Vec3f& q, float max_dist, float* dist2) const {
  if (points_.empty() || !tree_) return -1;
  std::uint32_t i = 0;
  float d2 = 0.0f;
  nanoflann::KNNResultSet<float, std::uint32_t> rs(1);
  rs.init(&i, &d2);
  d2 = max_dist * max_dist;  // the search prunes beyond the threshold (outliers cost little)
  tree_->index.findNeighbors(rs, q.data(), nanoflann::SearchParams(10));
  if (rs.size() == 0 || d2 > max_dist * max_dist) return -1;
  if (dist2) *dist2 = d2;
  return static_cast<int>(i);
}

// ---- the ICP loop ----

namespace {

using Mat6 = Eigen::Matrix<double, 6, 6>;
using Vec6 = Eigen::Matrix<double, 6, 1>;

Iso3 exp_se3(const Vec6& x) {  // [v, w]: translation, then rotation vector (left perturbation)
  Iso3 T = Iso3::Identity();
  const double a = x.tail<3>().norm();
  if (a > 1e-12) T.linear() = Eigen::AngleAxisd(a, x.tail<3>() / a).toRotationMatrix();
  T.translation() = x.head<3>();
  return T;
}

struct Pass {
  std::size_t matched = 0;  // source points with a target point within the threshold
  std::size_t inliers = 0;  // ... of which those used (point-to-plane: with a normal)
  double sq = 0.0;   // sum of squared residuals
  Mat6 H = Mat6::Zero();  // point-to-plane normal equations
  Vec6 b = Vec6::Zero();
  std::vector<std::pair<Vec3, Vec3>> pairs;  // point-to-point: the pairs for the SVD
};

// One association pass over `pts` at threshold `thr`.
void associate(const std::vector<Vec3f>& pts, const ScanFeatures& target, const Iso3& T, float thr, bool keep_pairs, Pass& p) {
  const Eigen::Isometry3f Tf = T.cast<float>();
  for (const Vec3f& s : pts) {
    const Vec3f q = Tf * s;
    float d2 = 0.0f;
    const int j = target.nearest(q, thr, &d2);
    if (j < 0) continue;
    ++p.matched;
    const Vec3f& t = target.points()[static_cast<std::size_t>(j)];
    const Vec3f& n = target.normals()[static_cast<std::size_t>(j)];
    if (n.squaredNorm() > 0.5f) {
      const double r = n.dot(q - t);
      Vec6 J;
      J.head<3>() = n.cast<double>();
      J.tail<3>() = q.cast<double>().cross(n.cast<double>());
      p.H += J * J.transpose();
      p.b += J * r;
      p.sq += r * r;
      ++p.inliers;
      if (keep_pairs) p.pairs.emplace_back(q.cast<double>(), t.cast<double>());
    } else if (keep_pairs) {  // no plane here: still a point pair for the SVD
      p.pairs.emplace_back(q.cast<double>(), t.cast<double>());
      p.sq += d2;
      ++p.inliers;
    }
  }
}

// The rigid motion taking the pairs' first points onto their second (Arun/Umeyama by SVD).
Iso3 svd_step(const std::vector<std::pair<Vec3, Vec3>>& pairs) {
  Vec3 ms = Vec3::Zero(), md = Vec3::Zero();
  for (const auto& [s, d] : pairs) ms += s, md += d;
  ms /= static_cast<double>(pairs.size());
  md /= static_cast<double>(pairs.size());
  Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
  for (const auto& [s, d] : pairs) C += (d - md) * (s - ms).transpose();
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(C, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  if ((svd.matrixU() * svd.matrixV().transpose()).determinant() < 0) D(2, 2) = -1;
  Iso3 T = Iso3::Identity();
  T.linear() = svd.matrixU() * D * svd.matrixV().transpose();
  T.translation() = md - T.linear() * ms;
  return T;
}

}  // namespace

IcpResult register_scans(const ScanFeatures& source, const ScanFeatures& target, const Iso3& T_init, const IcpSettings& s) {
  IcpResult r;
  r.T_target_source = T_init;
  if (!T_init.matrix().allFinite()) throw Error("registration", "the initial transform is not finite");
  if (!target.is_target()) throw Error("registration", "the target was prepared as a source only");
  if (source.sample().size() < static_cast<std::size_t>(s.min_inliers) || target.points().size() < static_cast<std::size_t>(s.min_inliers)) {
    r.failure = "too few points (source " + std::to_string(source.sample().size()) + ", target " +
                std::to_string(target.points().size()) + ")";
    return r;
  }
  const bool plane = s.method == "point_to_plane";
  // Sec. I: silhouettes first (if the image has enough of them), then silhouettes and the sample.
  const bool use_sil = source.silhouettes().size() >= 30 && s.silhouette_iterations > 0;
  std::vector<Vec3f> detail = source.silhouettes();
  detail.insert(detail.end(), source.sample().begin(), source.sample().end());
  double thr = s.max_correspondence_m;
  bool use_sil_now = use_sil;
  Iso3 T = T_init;
  for (int it = 0; it < s.max_iterations; ++it) {
    const bool silhouettes_only = use_sil_now && it < s.silhouette_iterations;
    Pass p;
    associate(silhouettes_only ? source.silhouettes() : detail, target, T, static_cast<float>(thr), !plane, p);
    r.iterations = it + 1;
    if (p.inliers < 6 && silhouettes_only) {  // the silhouettes found nothing: go on with detail
      use_sil_now = false;
      continue;
    }
    if (p.inliers < 6) break;
    Iso3 step;
    if (plane) {
      // Damped (Levenberg-Marquardt): a direction the data hardly fixes (along a corridor) stays
      // put instead of sliding, so the iterations converge and the remapping below applies.
      const Mat6 A = p.H + 1e-3 * p.H.trace() / 6.0 * Mat6::Identity();
      const Vec6 x = A.ldlt().solve(-p.b);
      if (!x.allFinite()) break;
      step = exp_se3(x);
    } else {
      if (p.pairs.size() < 3) break;
      step = svd_step(p.pairs);
    }
    T = step * T;
    // Convergence counts the translation the data fixes: along a corridor's weak direction the
    // estimate may creep forever, and it is remapped to the guess at the end anyway.
    Vec3 t_step = step.translation();
    if (plane) {
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(p.H.topLeftCorner<3, 3>());
      for (int k = 0; k < 3; ++k)
        if (es.eigenvalues()(2) > 0 && std::max(0.0, es.eigenvalues()(k)) / es.eigenvalues()(2) < s.weak_constraint)
          t_step -= es.eigenvectors().col(k) * es.eigenvectors().col(k).dot(t_step);
    }
    const double dt = t_step.norm();
    const double dr = Eigen::AngleAxisd(step.linear()).angle();
    const bool at_floor = thr <= s.min_correspondence_m * 1.0001;
    if (!silhouettes_only && at_floor && dt < s.converged_translation_m && dr < deg2rad(s.converged_rotation_deg)) {
      r.converged = true;
      break;
    }
    thr = std::max(s.min_correspondence_m, thr * s.shrink);
  }
  r.T_target_source = T;
  // The final figures at the final threshold over the whole sample.
  Pass fin;
  associate(source.sample(), target, T, static_cast<float>(s.min_correspondence_m), !plane, fin);
  r.inliers = fin.inliers;
  r.overlap = static_cast<double>(fin.matched) / static_cast<double>(source.sample().size());
  r.rms_m = fin.inliers ? std::sqrt(fin.sq / static_cast<double>(fin.inliers)) : 0.0;
  const double var = std::max(r.rms_m * r.rms_m, 0.005 * 0.005);
  r.information = fin.H / var;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> et(fin.H.topLeftCorner<3, 3>());
  const Vec3 ev = et.eigenvalues();
  r.constraint = ev(2) > 0 ? std::max(0.0, ev(0)) / ev(2) : 0.0;
  // Degeneracy (a corridor: walls, floor and ceiling fix all but the direction along it): the
  // translation the data does not fix is taken from the initial guess, not from the data, and the
  // information says so (solution remapping, Zhang et al. 2016). Correspondences slid along a
  // corridor otherwise look like a good fit.
  const Eigen::Matrix3d V = et.eigenvectors();
  for (int k = 0; k < 3; ++k) {
    if (ev(2) > 0 && std::max(0.0, ev(k)) / ev(2) >= s.weak_constraint) continue;
    const Vec3 dir = V.col(k);
    // The correction's component along dir (in the target frame), undone.
    const Vec3 along = dir * dir.dot(T.translation() - T_init.translation());
    T.translation() -= along;
    ++r.weak_directions;
    const Eigen::Matrix<double, 6, 1> u = (Eigen::Matrix<double, 6, 1>() << dir, Vec3::Zero()).finished();
    const Eigen::Matrix<double, 6, 6> Pr = Eigen::Matrix<double, 6, 6>::Identity() - u * u.transpose();
    r.information = Pr * r.information * Pr;
  }
  r.T_target_source = T;
  const Iso3 corr = T_init.inverse() * T;
  const double corr_m = corr.translation().norm(), corr_deg = rad2deg(Eigen::AngleAxisd(corr.linear()).angle());
  char why[160] = "";
  if (!r.converged)
    std::snprintf(why, sizeof(why), "did not converge in %d iterations", r.iterations);
  else if (r.inliers < static_cast<std::size_t>(s.min_inliers))
    std::snprintf(why, sizeof(why), "too few inliers (%zu < %d): no overlap", r.inliers, s.min_inliers);
  else if (r.overlap < s.min_overlap)
    std::snprintf(why, sizeof(why), "too little overlap (%.0f%% < %.0f%%)", 100 * r.overlap, 100 * s.min_overlap);
  else if (r.rms_m > s.max_rms_m)
    std::snprintf(why, sizeof(why), "residual too large (rms %.3f m > %.3f m)", r.rms_m, s.max_rms_m);
  else if (corr_m > s.max_correction_m || corr_deg > s.max_correction_deg)
    std::snprintf(why, sizeof(why), "diverged (%.2f m, %.1f deg from the initial guess)", corr_m, corr_deg);
  else if (r.weak_directions >= 3)
    std::snprintf(why, sizeof(why), "degenerate: no translation is constrained");
  r.failure = why;
  r.accepted = r.failure.empty();
  return r;
}

}  // namespace gridnbv
