#include "gridnbv/registration/icp.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nanoflann.hpp>
#include <optional>

#include "gridnbv/core/error.hpp"

namespace gridnbv {

void IcpSettings::validate() const {
  auto bad = [](const std::string& k, const std::string& w) {
    throw Error("config", "registration." + k + ": " + w);
  };
  if (!(target_resolution_m >= 0.005 && target_resolution_m <= 2))
    bad("target_resolution_m", "must lie in [0.005, 2]");
  if (!(source_resolution_m >= 0.005 && source_resolution_m <= 2))
    bad("source_resolution_m", "must lie in [0.005, 2]");
  if (!(silhouette_jump_m > 0)) bad("silhouette_jump_m", "must be > 0");
  if (silhouette_iterations < 0) bad("silhouette_iterations", "must be >= 0");
  if (coarse_sample_stride < 1 || coarse_sample_stride > 100)
    bad("coarse_sample_stride", "must lie in [1, 100]");
  if (max_iterations < 1 || max_iterations > 1000) bad("max_iterations", "must lie in [1, 1000]");
  if (!(min_correspondence_m > 0 && min_correspondence_m <= max_correspondence_m))
    bad("min_correspondence_m", "must be > 0 and <= max_correspondence_m");
  if (!(shrink > 0 && shrink <= 1)) bad("shrink", "must lie in (0, 1]");
  if (!(normal_radius_m > 0)) bad("normal_radius_m", "must be > 0");
  if (!(normal_planarity > 0 && normal_planarity <= 1))
    bad("normal_planarity", "must lie in (0, 1]");
  if (!(converged_translation_m > 0) || !(converged_rotation_deg > 0))
    bad("converged_translation_m", "convergence thresholds must be > 0");
  if (min_inliers < 3) bad("min_inliers", "must be >= 3");
  if (!(min_overlap >= 0 && min_overlap <= 1)) bad("min_overlap", "must lie in [0, 1]");
  if (!(max_rms_m > 0)) bad("max_rms_m", "must be > 0");
  if (!(max_correction_m > 0) || !(max_correction_deg > 0)) bad("max_correction_m", "must be > 0");
  if (!(weak_constraint >= 0 && weak_constraint < 1)) bad("weak_constraint", "must lie in [0, 1)");
  if (!(back_face_margin >= 0 && back_face_margin <= 1))
    bad("back_face_margin", "must lie in [0, 1]");
  if (!(back_face_below_m > 0)) bad("back_face_below_m", "must be > 0");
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
  bool kdtree_get_bbox(B&) const {
    return false;
  }
};
using KdTree =
    nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, PointsAdaptor>,
                                        PointsAdaptor, 3, std::uint32_t>;

std::uint64_t cube_key(const Vec3f& p, float inv_res) {
  constexpr std::int64_t kHalf = 1 << 20;
  auto c = [&](float v) {
    const float u = v * inv_res;
    std::int64_t k;
    if (std::abs(u) < 1000.0f)  // floor() by truncating a positive float (to 1e-4 of a cube; cheap)
      k = static_cast<std::int64_t>(u + 1024.0f) - 1024;
    else
      k = static_cast<std::int64_t>(std::floor(static_cast<double>(u)));
    return static_cast<std::uint64_t>(std::clamp<std::int64_t>(k + kHalf, 0, 2 * kHalf - 1));
  };
  return (c(p.x()) << 42) | (c(p.y()) << 21) | c(p.z());
}

// The unit eigenvector of the smallest eigenvalue of a covariance C if it describes a plane (that
// eigenvalue at most `planarity` of the middle one: not a line, not a blob), else zero. Without the
// trigonometry of a closed-form eigen solver (a fifth of the cost of preparing a target): the
// columns of adj(C) are C^-1 scaled, so the longest is the smallest eigenvector already improved by
// one inverse iteration; a second one leaves an error of (l0 / l1)^3.
Vec3f plane_normal(const Eigen::Matrix3f& C, float inv_planarity) {
  const Vec3f r0 = C.row(0).transpose(), r1 = C.row(1).transpose(), r2 = C.row(2).transpose();
  Eigen::Matrix3f adj;
  adj.col(0) = r1.cross(r2);
  adj.col(1) = r2.cross(r0);
  adj.col(2) = r0.cross(r1);
  int best = 0;
  for (int c = 1; c < 3; ++c)
    if (adj.col(c).squaredNorm() > adj.col(best).squaredNorm()) best = c;
  Vec3f n = adj * adj.col(best);  // adj(C) is symmetric: the second inverse iteration
  const float nn = n.squaredNorm();
  if (!(nn > 0) || !std::isfinite(nn)) return Vec3f::Zero();
  n /= std::sqrt(nn);
  const float l0 = n.dot(C * n);
  // The other two eigenvalues are those of C within the plane, spanned by u and v = n x u (both of
  // length |u|, so every form below is scaled by |u|^2): the plane test l0 <= planarity * l1
  // without roots.
  const Vec3f u = (std::abs(n.x()) < 0.9f ? Vec3f::UnitX() : Vec3f::UnitY()).cross(n),
              v = n.cross(u);
  const float uu = u.squaredNorm();
  const float a = u.dot(C * u), b = u.dot(C * v), d = v.dot(C * v);
  const float m = 0.5f * (a + d) -
                  inv_planarity * l0 * uu;  // l1 >= l0 / p  <=>  m >= sqrt(((a - d) / 2)^2 + b^2)
  if (!(m > 0) || m * m < 0.25f * (a - d) * (a - d) + b * b) return Vec3f::Zero();
  return n;
}

// The plane through `nb` (at least 5 points): unit normal, or zero when they do not span a plane.
Vec3f fit_normal(const Vec3f* nb, int n, float inv_planarity) {
  if (n < 5) return Vec3f::Zero();
  // One pass, about the first point (floats keep the spread of a few centimetres that way); the
  // scale of C does not matter to the normal or the plane test.
  // Scalar sums: Eigen's 3 x 3 outer product goes through the stack, and its narrow stores read
  // back wide stall store forwarding.
  float sx = 0, sy = 0, sz = 0, xx = 0, xy = 0, xz = 0, yy = 0, yz = 0, zz = 0;
  for (int i = 1; i < n; ++i) {
    const float dx = nb[i].x() - nb[0].x(), dy = nb[i].y() - nb[0].y(), dz = nb[i].z() - nb[0].z();
    sx += dx, sy += dy, sz += dz;
    xx += dx * dx, xy += dx * dy, xz += dx * dz, yy += dy * dy, yz += dy * dz, zz += dz * dz;
  }
  const float nf = static_cast<float>(n);
  Eigen::Matrix3f C;
  C << xx - sx * sx / nf, xy - sx * sy / nf, xz - sx * sz / nf,  //
      xy - sy * sx / nf, yy - sy * sy / nf, yz - sy * sz / nf,   //
      xz - sz * sx / nf, yz - sz * sy / nf, zz - sz * sz / nf;
  return plane_normal(C, inv_planarity);
}
}  // namespace

struct ScanFeatures::Tree {
  PointsAdaptor adaptor;
  KdTree index;
  explicit Tree(const std::vector<Vec3f>* p)
      : adaptor{p->data(), p->size()},
        index(3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(32)) {}
};

namespace {
// An open-addressing table of cube keys -> cube numbers (see thin_to_resolution).
struct CubeTable {
  static constexpr std::uint64_t kEmpty = ~0ull;
  std::vector<std::uint64_t> keys;
  std::vector<std::uint32_t> cube;  // slot -> cube number
  int bits = 0;
  void reset(int b) {
    bits = b;
    keys.assign(std::size_t{1} << bits, kEmpty);
    cube.resize(keys.size());
  }
  std::size_t slot(std::uint64_t k) const {
    const std::size_t mask = keys.size() - 1;
    std::size_t h = static_cast<std::size_t>((k * 0x9E3779B97F4A7C15ull) >>
                                             (64 - bits));  // the top bits mix all of k
    while (keys[h] != kEmpty && keys[h] != k) h = (h + 1) & mask;
    return h;
  }
  // Doubled and refilled from the cube keys so far (out of the hot loop).
  [[gnu::noinline]] void grow(const std::vector<std::uint64_t>& cube_keys) {
    reset(bits + 1);
    for (std::uint32_t c = 0; c < cube_keys.size(); ++c) {
      const std::size_t h = slot(cube_keys[c]);
      keys[h] = cube_keys[c];
      cube[h] = c;
    }
  }
};
}  // namespace

std::vector<std::size_t> thin_to_resolution(const std::vector<Vec3f>& pts, double res,
                                            std::vector<Vec3f>* centroids,
                                            std::vector<std::uint32_t>* cube_of) {
  if (!(res > 0)) throw Error("thinning", "resolution must be > 0");
  if (cube_of) cube_of->resize(pts.size());
  const float inv = static_cast<float>(1.0 / res);
  // The table is reused per thread and sized for the cubes (a quarter of the points to start;
  // doubled when half full): a depth image has 64,800 points but a few thousand cubes, and a
  // table that stays in cache is what makes this fast.
  thread_local CubeTable table;
  int bits = 6;
  while ((std::size_t{1} << bits) < pts.size() / 4) ++bits;
  table.reset(bits);
  std::vector<std::size_t> first;
  std::vector<std::uint64_t> cube_keys;  // cube number -> key (for growing the table)
  std::vector<Eigen::Vector4f> sums;     // x, y, z, count
  std::uint32_t* const out = cube_of ? cube_of->data() : nullptr;
  std::uint64_t last_key = CubeTable::kEmpty;
  std::uint32_t last_cube = 0;
  // The current run of points in one cube, in scalars: an Eigen::Vector4f built per point goes
  // through the stack and stalls store forwarding.
  float rx = 0, ry = 0, rz = 0, rn = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const Vec3f& p = pts[i];
    const std::uint64_t k = cube_key(p, inv);
    if (k != last_key) {  // neighbours in a depth image mostly share a cube: no lookup then
      if (centroids && last_key != CubeTable::kEmpty)
        sums[last_cube] += Eigen::Vector4f(rx, ry, rz, rn);
      rx = ry = rz = rn = 0;
      std::size_t h = table.slot(k);
      if (table.keys[h] == CubeTable::kEmpty) {
        if (2 * (first.size() + 1) > table.keys.size()) {  // half full
          table.grow(cube_keys);
          h = table.slot(k);
        }
        table.keys[h] = k;
        table.cube[h] = static_cast<std::uint32_t>(first.size());
        first.push_back(i);
        cube_keys.push_back(k);
        if (centroids) sums.emplace_back(0.0f, 0.0f, 0.0f, 0.0f);
      }
      last_key = k;
      last_cube = table.cube[h];
    }
    rx += p.x(), ry += p.y(), rz += p.z(), rn += 1.0f;
    if (out) out[i] = last_cube;
  }
  if (centroids && last_key != CubeTable::kEmpty)
    sums[last_cube] += Eigen::Vector4f(rx, ry, rz, rn);
  if (centroids) {
    centroids->resize(first.size());
    for (std::size_t c = 0; c < first.size(); ++c)
      (*centroids)[c] = sums[c].head<3>() / sums[c].w();
  }
  return first;  // in input order: deterministic
}

std::vector<std::size_t> find_silhouettes(const PointCloud& c, double jump_m) {
  if (!c.has_line() || !c.has_beam() || !c.has_range()) return {};
  int lines = 0, beams = 0;
  for (std::size_t i = 0; i < c.size(); ++i)
    lines = std::max<int>(lines, c.line[i] + 1), beams = std::max<int>(beams, c.beam[i] + 1);
  // (line, beam) -> index; -1 where the image has no beam. Scratch, reused per thread.
  thread_local std::vector<std::int32_t> at;
  at.assign(static_cast<std::size_t>(lines) * beams, -1);
  for (std::size_t i = 0; i < c.size(); ++i)
    at[static_cast<std::size_t>(c.line[i]) * beams + c.beam[i]] = static_cast<std::int32_t>(i);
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

ScanFeatures::ScanFeatures(const PointCloud& cloud, const IcpSettings& s, Role role,
                           int image_lines, int image_beams)
    : role_(role) {
  thread_local std::vector<Vec3f> returns;         // scratch, reused (see thin_to_resolution)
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
  std::vector<std::uint32_t> cube_of;
  if (role == Role::kSource) {  // a source needs the sample only: one thinning, to its resolution
    thin_to_resolution(returns, s.source_resolution_m, &sample_);
  } else {
    kept = thin_to_resolution(returns, s.target_resolution_m, &points_, &cube_of);
    if (role == Role::kBoth)  // a target only never registers itself: no sample
      for (std::size_t i : thin_to_resolution(points_, s.source_resolution_m))
        sample_.push_back(points_[i]);
  }
  structured_ = cloud.has_line() && cloud.has_beam() && cloud.has_range();
  if (structured_ && role != Role::kTarget) {
    std::vector<Vec3f> sil;
    for (std::size_t i : find_silhouettes(cloud, s.silhouette_jump_m))
      sil.push_back(cloud.points[i]);
    for (std::size_t i : thin_to_resolution(sil, s.source_resolution_m))
      silhouettes_.push_back(sil[i]);
  }
  if (role == Role::kSource) return;
  int lines = image_lines, beams = image_beams;  // the image's size (structured clouds)
  if (structured_) {
    for (std::size_t i = 0; i < cloud.size(); ++i)
      lines = std::max<int>(lines, cloud.line[i] + 1),
      beams = std::max<int>(beams, cloud.beam[i] + 1);
    recover_projection(cloud, lines, beams, raw_of, cube_of);
  }
  tree_ = std::make_unique<Tree>(&points_);
  normals_.assign(points_.size(), Vec3f::Zero());
  const float r2 = static_cast<float>(s.normal_radius_m * s.normal_radius_m);
  const auto inv_planarity = static_cast<float>(1.0 / s.normal_planarity);
  if (structured_)
    image_normals(cloud, lines, beams, kept, raw_of, r2, inv_planarity);
  else
    cloud_normals(r2, inv_planarity);
}

// Normals from the depth image's own neighbours: a 3 x 3 window of lines and beams around each
// kept point, three apart, those within normal_radius_m (no search needed). A window two beams
// apart where the wider one spans no plane: a door jamb's 15 cm face seen from a few metres, whose
// normal is the only fix along a corridor. (Adjacent beams, one apart, give normals too noisy.)
void ScanFeatures::image_normals(const PointCloud& cloud, int lines, int beams,
                                 const std::vector<std::size_t>& kept,
                                 const std::vector<std::uint32_t>& raw_of, float r2,
                                 float inv_planarity) {
  thread_local std::vector<std::int32_t> at;
  at.assign(static_cast<std::size_t>(lines) * beams, -1);
  for (std::size_t i = 0; i < cloud.size(); ++i)
    if (cloud.is_return(i))
      at[static_cast<std::size_t>(cloud.line[i]) * beams + cloud.beam[i]] =
          static_cast<std::int32_t>(i);
  Vec3f nb[16];
  for (std::size_t k = 0; k < kept.size(); ++k) {
    const std::uint32_t i = raw_of[kept[k]];
    const int l = cloud.line[i], b = cloud.beam[i];
    const Vec3f& p = cloud.points[i];
    Vec3f nv = Vec3f::Zero();
    for (int step = 3; step >= 2 && nv.squaredNorm() < 0.5f; --step) {
      int n = 0;
      for (int dl = -step; dl <= step; dl += step)
        for (int db = -step; db <= step; db += step) {
          const int ll = l + dl, bb = b + db;
          if (ll < 0 || bb < 0 || ll >= lines || bb >= beams) continue;
          const std::int32_t j = at[static_cast<std::size_t>(ll) * beams + bb];
          if (j >= 0 && (cloud.points[static_cast<std::size_t>(j)] - p).squaredNorm() <= r2)
            nb[n++] = cloud.points[static_cast<std::size_t>(j)];
        }
      nv = fit_normal(nb, n, inv_planarity);
    }
    if (nv.dot(p) > 0) nv = -nv;  // towards the sensor at the origin
    normals_[k] = nv;
  }
}

// No image structure (a recorded cloud): the nearest thinned points.
void ScanFeatures::cloud_normals(float r2, float inv_planarity) {
  Vec3f nb[16];
  std::uint32_t idx[16];
  float d2[16];
  for (std::size_t i = 0; i < points_.size(); ++i) {
    const std::size_t found = tree_->index.knnSearch(points_[i].data(), 16, idx, d2);
    int n = 0;
    for (std::size_t k = 0; k < found; ++k)
      if (d2[k] <= r2) nb[n++] = points_[idx[k]];
    Vec3f nv = fit_normal(nb, n, inv_planarity);
    if (nv.dot(points_[i]) > 0) nv = -nv;
    normals_[i] = nv;
  }
}

namespace {
constexpr float kPi = static_cast<float>(M_PI);
// (phi, alpha) of a direction under the RoSi model, phi in [0, pi): see ScanFeatures::Projection.
// atan2 to 2e-6 rad (a ten-thousandth of a RoSi pixel), cheaper than libm's (two per pixel lookup
// on ICP's hot path): a polynomial on [0, 1] (Abramowitz & Stegun 4.4.49's form), then the
// octant. Plain float arithmetic: the same on every machine.
inline float fast_atan2(float y, float x) {
  const float ax = std::abs(x), ay = std::abs(y);
  const float mx = std::max(ax, ay), mn = std::min(ax, ay);
  if (!(mx > 0)) return 0.0f;
  const float a = mn / mx, s = a * a;
  float r =
      a * (0.99997726f +
           s * (-0.33262347f +
                s * (0.19354346f + s * (-0.11643287f + s * (0.05265332f - s * 0.01172120f)))));
  if (ay > ax) r = 0.5f * kPi - r;
  if (x < 0) r = kPi - r;
  return std::signbit(y) ? -r : r;
}
inline void rosi_angles(const Vec3f& q, float& phi, float& alpha) {
  phi = fast_atan2(q.z(), q.y());
  alpha = fast_atan2(std::sqrt(q.y() * q.y() + q.z() * q.z()), q.x());
  if (phi < 0) phi += kPi, alpha = -alpha;
}
}  // namespace

void ScanFeatures::recover_projection(const PointCloud& cloud, int lines, int beams,
                                      const std::vector<std::uint32_t>& raw_of,
                                      const std::vector<std::uint32_t>& cube_of) {
  if (lines < 2 || beams < 2 || raw_of.size() < 100) return;
  // Least squares of phi on line and alpha on beam over a sample of the returns, then every sampled
  // return must project back onto its own pixel.
  const std::size_t stride = std::max<std::size_t>(1, raw_of.size() / 2000);
  Eigen::Matrix2d Ap = Eigen::Matrix2d::Zero(), Aa = Eigen::Matrix2d::Zero();
  Eigen::Vector2d bp = Eigen::Vector2d::Zero(), ba = Eigen::Vector2d::Zero();
  for (std::size_t j = 0; j < raw_of.size(); j += stride) {
    const std::uint32_t i = raw_of[j];
    float phi, alpha;
    rosi_angles(cloud.points[i], phi, alpha);
    // Off the axis (phi undefined there) and off the wrap of phi at 0 = pi (line 0's far half reads
    // pi).
    if (std::abs(alpha) < 0.02f || phi < 0.05f || phi > kPi - 0.05f) continue;
    const Eigen::Vector2d xl(1.0, cloud.line[i]), xb(1.0, cloud.beam[i]);
    Ap += xl * xl.transpose(), bp += xl * phi;
    Aa += xb * xb.transpose(), ba += xb * alpha;
  }
  if (std::abs(Ap.determinant()) < 1e-9 || std::abs(Aa.determinant()) < 1e-9) return;
  const Eigen::Vector2d cp = Ap.ldlt().solve(bp), ca = Aa.ldlt().solve(ba);
  Projection m{true,
               lines,
               beams,
               static_cast<float>(cp(0)),
               static_cast<float>(cp(1)),
               static_cast<float>(ca(0)),
               static_cast<float>(ca(1))};
  if (!(m.phi_step > 1e-5f) || !(std::abs(m.alpha_step) > 1e-5f)) return;
  proj_ = m;
  std::size_t checked = 0, wrong = 0;
  for (std::size_t j = 0; j < raw_of.size(); j += stride) {
    const std::uint32_t i = raw_of[j];
    const int px = pixel_of(cloud.points[i]);
    const int want = static_cast<int>(cloud.line[i]) * beams + cloud.beam[i];
    ++checked;
    if (px == want) continue;
    // On the axis every line meets: only the beam must match there.
    float phi, alpha;
    rosi_angles(cloud.points[i], phi, alpha);
    if (!(std::abs(alpha) < 0.02f && px >= 0 && px % beams == want % beams)) ++wrong;
  }
  if (checked == 0 || wrong * 200 > checked) {  // more than 0.5 % off: not this geometry
    proj_ = {};
    return;
  }
  const auto pixel = [&](std::size_t j) {
    return static_cast<std::size_t>(cloud.line[raw_of[j]]) * beams + cloud.beam[raw_of[j]];
  };
  const std::size_t n = static_cast<std::size_t>(lines) * beams;
  if (points_.size() < 0xFFFF) {
    pixel_point_.assign(n, 0xFFFF);
    for (std::size_t j = 0; j < raw_of.size(); ++j)
      pixel_point_[pixel(j)] = static_cast<std::uint16_t>(cube_of[j]);
  } else {
    pixel_point32_.assign(n, -1);
    for (std::size_t j = 0; j < raw_of.size(); ++j)
      pixel_point32_[pixel(j)] = static_cast<std::int32_t>(cube_of[j]);
  }
}

int ScanFeatures::pixel_of(const Vec3f& q) const {
  float phi, alpha;
  rosi_angles(q, phi, alpha);
  const float fl = (phi - proj_.phi0) / proj_.phi_step;
  if (!(fl > -1.0f && fl < proj_.lines + 1.0f)) return -1;
  int l = static_cast<int>(fl + 1.5f) - 1;  // rounded (fl > -1: truncation is floor here)
  if (l >= proj_.lines) l -= proj_.lines, alpha = -alpha;  // phi near pi: line 0, turned over
  if (l < 0 || l >= proj_.lines) return -1;
  const float fb = (alpha - proj_.alpha0) / proj_.alpha_step;
  if (!(fb > -1.0f && fb < proj_.beams + 1.0f)) return -1;
  const int b = static_cast<int>(fb + 1.5f) - 1;
  if (b < 0 || b >= proj_.beams) return -1;
  return l * proj_.beams + b;
}

int ScanFeatures::projected(const Vec3f& q, float max_dist, float* dist2) const {
  // One pixel: the nearest of it and its neighbours costs more and was no better in missions.
  if (!proj_.valid) return -1;
  const int px = pixel_of(q);
  if (px < 0) return -1;
  const int k = point_at_pixel(static_cast<std::size_t>(px));
  if (k < 0) return -1;
  const float d2 = (points_[static_cast<std::size_t>(k)] - q).squaredNorm();
  if (d2 > max_dist * max_dist) return -1;
  if (dist2) *dist2 = d2;
  return k;
}

ScanFeatures::~ScanFeatures() = default;
ScanFeatures::ScanFeatures(ScanFeatures&& o) noexcept = default;
ScanFeatures& ScanFeatures::operator=(ScanFeatures&& o) noexcept = default;

int ScanFeatures::nearest(const Vec3f& q, float max_dist, float* dist2, int hint) const {
  if (points_.empty() || !tree_) return -1;
  std::uint32_t i = 0;
  float d2 = 0.0f;
  nanoflann::KNNResultSet<float, std::uint32_t> rs(1);
  rs.init(&i, &d2);
  d2 = max_dist * max_dist;  // the search prunes beyond the threshold (outliers cost little)
  // ... and beyond the hint (a little over its distance, so the hint itself is found again
  // whatever the rounding: the answer is the search's own).
  if (hint >= 0 && static_cast<std::size_t>(hint) < points_.size())
    d2 = std::min(d2,
                  (points_[static_cast<std::size_t>(hint)] - q).squaredNorm() * 1.0001f + 1e-12f);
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
  double sq = 0.0;          // sum of squared residuals
  Mat6 H = Mat6::Zero();    // point-to-plane normal equations
  Vec6 b = Vec6::Zero();
  std::vector<std::pair<Vec3, Vec3>> pairs;  // point-to-point: the pairs for the SVD
};

// The fine phase (the whole sample; refine_projective: the image grid) begins after an update at
// the threshold's floor below both.
constexpr double kRefineSwitchM = 0.005, kRefineSwitchDeg = 0.1;

// One association pass over `pts` at threshold `thr`.
constexpr float kNoBackFaceTest = 2.0f;  // a margin no view exceeds

// `match` (one per point, -1 at first) holds each point's match of the last k-d pass: its hint.
// `stride`: every n-th point only (IcpSettings::coarse_sample_stride).
void associate(const std::vector<Vec3f>& pts, const ScanFeatures& target, const Iso3& T, float thr,
               bool keep_pairs, Pass& p, bool projective, float back_face, std::vector<int>& match,
               std::size_t stride = 1) {
  const Eigen::Isometry3f Tf = T.cast<float>();
  const Vec3f origin = Tf.translation();  // the source's sensor in the target frame
  match.resize(pts.size(), -1);
  for (std::size_t i = 0; i < pts.size(); i += stride) {
    const Vec3f q = Tf * pts[i];
    float d2 = 0.0f;
    int j;
    if (projective) {
      j = target.projected(q, thr, &d2);
    } else {
      j = target.nearest(q, thr, &d2, match[i]);
      if (j >= 0) match[i] = j;
    }
    if (j < 0) continue;
    const Vec3f& t = target.points()[static_cast<std::size_t>(j)];
    const Vec3f& n = target.normals()[static_cast<std::size_t>(j)];
    // Both sensors see a surface from its front: a target plane whose back faces the source's
    // sensor is the other face of a thin wall, never this point (IcpSettings::back_face_margin).
    // Normals face their own sensor; no plane, no test.
    const Vec3f to_origin = origin - q;
    const float facing = n.dot(to_origin);  // < -margin * |to_origin|, without the square root
    if (facing < 0.0f && facing * facing > back_face * back_face * to_origin.squaredNorm())
      continue;
    ++p.matched;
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

namespace {

// The iterations' state.
struct IcpRun {
  IcpRun(const ScanFeatures& src, const ScanFeatures& dst, const IcpSettings& settings)
      : source(src), target(dst), s(settings) {}
  const ScanFeatures& source;
  const ScanFeatures& target;
  const IcpSettings& s;
  bool plane = true;
  bool projective = false;         // association projective (and the target has the geometry)
  bool refine_projective = false;  // association refine_projective (...)
  bool use_sil_now = false;        // the silhouettes first (Sec. I)
  // An update at the threshold's floor was small: the whole sample (and refine_projective's grid)
  // from now on.
  bool fine = false;
  double thr = 1.0;
  Iso3 T = Iso3::Identity();
  // The sample's share of the last pass at the final threshold: when the iterations converge
  // there, it is the final figures' pass (the update after it is below the convergence limits).
  Pass last_sample;
  bool have_last = false;
  std::vector<int> sil_match, sample_match;  // the last k-d matches: the next searches' hints
  bool sample_projective() const { return projective || (refine_projective && fine); }
};

// One pass: the silhouettes, and unless `silhouettes_only` the sample (Sec. I: silhouettes first,
// then more and more detail). Returns whether the whole sample was associated.
bool associate_pass(IcpRun& run, Pass& p, bool silhouettes_only, bool at_floor) {
  const IcpSettings& s = run.s;
  const float thr = static_cast<float>(run.thr);
  const float bf = run.thr <= s.back_face_below_m * 1.0001 ? static_cast<float>(s.back_face_margin)
                                                           : kNoBackFaceTest;
  associate(run.source.silhouettes(), run.target, run.T, thr, !run.plane, p, false, bf,
            run.sil_match);
  run.have_last = false;
  if (silhouettes_only) return false;
  Pass ps;
  const std::size_t stride = run.fine ? 1 : static_cast<std::size_t>(s.coarse_sample_stride);
  associate(run.source.sample(), run.target, run.T, thr, !run.plane, ps, run.sample_projective(),
            bf, run.sample_match, stride);
  p.matched += ps.matched, p.inliers += ps.inliers, p.sq += ps.sq, p.H += ps.H, p.b += ps.b;
  p.pairs.insert(p.pairs.end(), ps.pairs.begin(), ps.pairs.end());
  const bool full = stride == 1;
  run.have_last = at_floor && full;  // the final figures need the whole sample
  if (run.have_last) run.last_sample = std::move(ps);
  return full;
}

// The update: damped (Levenberg-Marquardt) point-to-plane normal equations, so that a direction
// the data hardly fixes (along a corridor) stays put instead of sliding, and the iterations
// converge and the remapping applies; or the SVD of the pairs. None where the data fixes none.
std::optional<Iso3> solve_step(const Pass& p, bool plane) {
  if (plane) {
    const Mat6 A = p.H + 1e-3 * p.H.trace() / 6.0 * Mat6::Identity();
    const Vec6 x = A.ldlt().solve(-p.b);
    if (!x.allFinite()) return std::nullopt;
    return exp_se3(x);
  }
  if (p.pairs.size() < 3) return std::nullopt;
  return svd_step(p.pairs);
}

// The update's translation and rotation. Convergence counts the translation the data fixes:
// along a corridor's weak direction the estimate may creep forever, and it is remapped to the
// guess at the end anyway.
std::pair<double, double> update_size(const Iso3& step, const Pass& p, bool plane, double weak) {
  Vec3 t_step = step.translation();
  if (plane) {
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(p.H.topLeftCorner<3, 3>());
    for (int k = 0; k < 3; ++k)
      if (es.eigenvalues()(2) > 0 &&
          std::max(0.0, es.eigenvalues()(k)) / es.eigenvalues()(2) < weak)
        t_step -= es.eigenvectors().col(k) * es.eigenvectors().col(k).dot(t_step);
  }
  return {t_step.norm(), Eigen::AngleAxisd(step.linear()).angle()};
}

// The iterations, the threshold shrinking from max to min_correspondence_m.
void iterate(IcpRun& run, IcpResult& r) {
  const IcpSettings& s = run.s;
  for (int it = 0; it < s.max_iterations; ++it) {
    const bool silhouettes_only = run.use_sil_now && it < s.silhouette_iterations;
    const bool at_floor = run.thr <= s.min_correspondence_m * 1.0001;
    Pass p;
    const bool full_pass = associate_pass(run, p, silhouettes_only, at_floor);
    r.iterations = it + 1;
    if (p.inliers < 6 && silhouettes_only) {  // the silhouettes found nothing: go on with detail
      run.use_sil_now = false;
      continue;
    }
    if (p.inliers < 6) break;
    const std::optional<Iso3> step = solve_step(p, run.plane);
    if (!step) break;
    run.T = *step * run.T;
    const auto [dt, dr] = update_size(*step, p, run.plane, s.weak_constraint);
    if (full_pass && at_floor && dt < s.converged_translation_m &&
        dr < deg2rad(s.converged_rotation_deg)) {
      r.converged = true;
      break;
    }
    if (!silhouettes_only && at_floor && dt < kRefineSwitchM && dr < deg2rad(kRefineSwitchDeg))
      run.fine = true;
    run.thr = std::max(s.min_correspondence_m, run.thr * s.shrink);
  }
}

// Degeneracy (a corridor: walls, floor and ceiling fix all but the direction along it): the
// translation the data does not fix is taken from the initial guess, not from the data, and the
// information says so (solution remapping, Zhang et al. 2016). Correspondences slid along a
// corridor otherwise look like a good fit.
void remap_weak_directions(IcpResult& r, Iso3& T, const Iso3& T_init, const Pass& fin,
                           double weak) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> et(fin.H.topLeftCorner<3, 3>());
  const Vec3 ev = et.eigenvalues();
  r.constraint = ev(2) > 0 ? std::max(0.0, ev(0)) / ev(2) : 0.0;
  const Eigen::Matrix3d V = et.eigenvectors();
  for (int k = 0; k < 3; ++k) {
    if (ev(2) > 0 && std::max(0.0, ev(k)) / ev(2) >= weak) continue;
    const Vec3 dir = V.col(k);
    // The correction's component along dir (in the target frame), undone.
    const Vec3 along = dir * dir.dot(T.translation() - T_init.translation());
    T.translation() -= along;
    ++r.weak_directions;
    const Eigen::Matrix<double, 6, 1> u =
        (Eigen::Matrix<double, 6, 1>() << dir, Vec3::Zero()).finished();
    const Eigen::Matrix<double, 6, 6> Pr =
        Eigen::Matrix<double, 6, 6>::Identity() - u * u.transpose();
    r.information = Pr * r.information * Pr;
  }
}

// Why the result is not accepted ("" when it is): a result failing any test is reported.
std::string acceptance_failure(const IcpResult& r, const Iso3& T_init, const IcpSettings& s) {
  const Iso3 corr = T_init.inverse() * r.T_target_source;
  const double corr_m = corr.translation().norm(),
               corr_deg = rad2deg(Eigen::AngleAxisd(corr.linear()).angle());
  char why[160] = "";
  if (!r.converged)
    std::snprintf(why, sizeof(why), "did not converge in %d iterations", r.iterations);
  else if (r.inliers < static_cast<std::size_t>(s.min_inliers))
    std::snprintf(why, sizeof(why), "too few inliers (%zu < %d): no overlap", r.inliers,
                  s.min_inliers);
  else if (r.overlap < s.min_overlap)
    std::snprintf(why, sizeof(why), "too little overlap (%.0f%% < %.0f%%)", 100 * r.overlap,
                  100 * s.min_overlap);
  else if (r.rms_m > s.max_rms_m)
    std::snprintf(why, sizeof(why), "residual too large (rms %.3f m > %.3f m)", r.rms_m,
                  s.max_rms_m);
  else if (corr_m > s.max_correction_m || corr_deg > s.max_correction_deg)
    std::snprintf(why, sizeof(why), "diverged (%.2f m, %.1f deg from the initial guess)", corr_m,
                  corr_deg);
  else if (r.weak_directions >= 2)  // the floor alone, or one wall: the heading rests on little
    std::snprintf(why, sizeof(why), "degenerate: %d of 3 translations unconstrained",
                  r.weak_directions);
  return why;
}

}  // namespace

IcpResult register_scans(const ScanFeatures& source, const ScanFeatures& target, const Iso3& T_init,
                         const IcpSettings& s) {
  IcpResult r;
  r.T_target_source = T_init;
  if (!T_init.matrix().allFinite())
    throw Error("registration", "the initial transform is not finite");
  if (!target.is_target()) throw Error("registration", "the target was prepared as a source only");
  if (source.sample().size() < static_cast<std::size_t>(s.min_inliers) ||
      target.points().size() < static_cast<std::size_t>(s.min_inliers)) {
    r.failure = "too few points (source " + std::to_string(source.sample().size()) + ", target " +
                std::to_string(target.points().size()) + ")";
    return r;
  }
  IcpRun run(source, target, s);
  run.plane = s.method == IcpMethod::kPointToPlane;
  run.projective = s.association == IcpAssociation::kProjective && target.projective();
  // refine_projective: the k-d tree while the threshold shrinks and until an update at its floor
  // is small (forgiving of the guess), then the image grid, where the pose is close and most of
  // the searches are. Switching at the floor alone left a start 10 deg off stuck 0.44 deg from
  // the truth with a third of the sample matched (the grid's rotational basin is narrower).
  run.refine_projective = s.association == IcpAssociation::kRefineProjective && target.projective();
  run.use_sil_now = source.silhouettes().size() >= 30 && s.silhouette_iterations > 0;
  run.thr = s.max_correspondence_m;
  run.T = T_init;
  iterate(run, r);
  // The final figures at the final threshold over the whole sample.
  Pass fin;
  if (r.converged && run.have_last)
    fin = std::move(run.last_sample);
  else
    associate(source.sample(), target, run.T, static_cast<float>(s.min_correspondence_m),
              !run.plane, fin, run.sample_projective(), static_cast<float>(s.back_face_margin),
              run.sample_match);
  r.inliers = fin.inliers;
  r.overlap = static_cast<double>(fin.matched) / static_cast<double>(source.sample().size());
  r.rms_m = fin.inliers ? std::sqrt(fin.sq / static_cast<double>(fin.inliers)) : 0.0;
  const double var = std::max(r.rms_m * r.rms_m, 0.005 * 0.005);
  r.information = fin.H / var;
  remap_weak_directions(r, run.T, T_init, fin, s.weak_constraint);
  r.T_target_source = run.T;
  r.failure = acceptance_failure(r, T_init, s);
  r.accepted = r.failure.empty();
  return r;
}

}  // namespace gridnbv
