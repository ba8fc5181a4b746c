#include "gridnbv/eval/surface_distance.hpp"

#include <embree3/rtcore.h>
#include <omp.h>

#include <algorithm>
#include <limits>

#include "gridnbv/core/error.hpp"
#include "gridnbv/core/threads.hpp"
#include "world/embree_scene.hpp"

namespace gridnbv {

namespace {

Vec3f closest_on_segment(const Vec3f& p, const Vec3f& a, const Vec3f& b) {
  const Vec3f ab = b - a;
  const float l2 = ab.squaredNorm();
  const float t = l2 > 0 ? std::clamp((p - a).dot(ab) / l2, 0.0f, 1.0f) : 0.0f;
  return a + ab * t;
}

// Closest point to p on triangle abc (Ericson, Real-Time Collision Detection, Sec. 5.1.5). A
// degenerate triangle (zero area: real meshes hold them) is its nearest edge.
Vec3f closest_on_triangle(const Vec3f& p, const Vec3f& a, const Vec3f& b, const Vec3f& c) {
  const Vec3f ab = b - a, ac = c - a, ap = p - a;
  const float d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vec3f bp = p - b;
  const float d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const float vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + ab * (d1 / (d1 - d3));
  const Vec3f cp = p - c;
  const float d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const float vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + ac * (d2 / (d2 - d6));
  const float va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const float sum = va + vb + vc;
  if (!(sum > 0)) {
    Vec3f best = closest_on_segment(p, a, b);
    for (const Vec3f& q : {closest_on_segment(p, b, c), closest_on_segment(p, c, a)})
      if ((q - p).squaredNorm() < (best - p).squaredNorm()) best = q;
    return best;
  }
  const float denom = 1.0f / sum;
  return a + ab * (vb * denom) + ac * (vc * denom);
}

struct Triangles {
  std::vector<Vec3f> a, b, c, n;  // per triangle: corners and unit normal
};

}  // namespace

struct SurfaceDistance::Impl {
  explicit Impl(const TriangleMesh& mesh) : embree(mesh, RTC_BUILD_QUALITY_MEDIUM) {}
  EmbreeScene embree;  // Embree's default build quality
  Triangles t;
};

namespace {

struct Query {
  const Triangles* m;
  Vec3f p;
  float best_d2 = std::numeric_limits<float>::infinity();
  float best_align = -1.0f;  // |cos| between the offset and the normal of the best triangle
  float best_signed = 0.0f;
  int best_tri = -1;
};

bool on_triangle(RTCPointQueryFunctionArguments* args) {
  auto* q = static_cast<Query*>(args->userPtr);
  const unsigned t = args->primID;
  const Vec3f cp = closest_on_triangle(q->p, q->m->a[t], q->m->b[t], q->m->c[t]);
  const Vec3f off = q->p - cp;
  const float d2 = off.squaredNorm();
  // Equally near triangles (within float noise) meet at an edge: take the best aligned normal.
  const float tie = 1e-6f * q->best_d2 + 1e-12f;
  if (!(d2 <= q->best_d2 + tie)) return false;  // farther (or not a number: never taken)
  const float d = std::sqrt(d2);
  const float along = off.dot(q->m->n[t]);
  const float align = d > 1e-9f ? std::abs(along) / d : 1.0f;
  if (d2 < q->best_d2 - tie || align > q->best_align) {
    q->best_align = align;
    q->best_signed = along < 0 ? -d : d;
    q->best_tri = static_cast<int>(t);
  }
  q->best_d2 = std::min(q->best_d2, d2);
  // Shrink the search sphere, keeping a margin so equally near neighbours are still visited.
  const float r = d * 1.0001f + 1e-6f;
  if (r < args->query->radius) {
    args->query->radius = r;
    return true;
  }
  return false;
}

}  // namespace

SurfaceDistance::SurfaceDistance(const TriangleMesh& mesh) {
  if (mesh.empty()) throw Error("surface distance", "the ground-truth mesh has no triangles");
  impl_ = std::make_unique<Impl>(mesh);
  Triangles& m = impl_->t;
  const std::size_t nt = mesh.triangles.size();
  m.a.resize(nt), m.b.resize(nt), m.c.resize(nt), m.n.resize(nt);
  for (std::size_t i = 0; i < nt; ++i) {
    const auto& t = mesh.triangles[i];
    m.a[i] = mesh.vertices[t[0]], m.b[i] = mesh.vertices[t[1]], m.c[i] = mesh.vertices[t[2]];
    const Vec3f cr = (m.b[i] - m.a[i]).cross(m.c[i] - m.a[i]);
    const float len = cr.norm();
    m.n[i] = len > 0 ? Vec3f(cr / len) : Vec3f::Zero();  // a degenerate triangle gives no sign
  }
}

SurfaceDistance::~SurfaceDistance() = default;

double SurfaceDistance::signed_distance(const Vec3f& p, int* triangle) const {
  Query q{&impl_->t, p};
  RTCPointQuery pq;
  pq.x = p.x(), pq.y = p.y(), pq.z = p.z(), pq.time = 0.0f;
  pq.radius = std::numeric_limits<float>::infinity();
  RTCPointQueryContext ctx;
  rtcInitPointQueryContext(&ctx);
  rtcPointQuery(impl_->embree.scene, &pq, &ctx, on_triangle, &q);
  if (triangle) *triangle = q.best_tri;
  return q.best_signed;
}

std::vector<float> SurfaceDistance::signed_distances(const std::vector<Vec3f>& points,
                                                     int threads) const {
  std::vector<float> out(points.size());
  const int nt = worker_threads(threads);
  const long long n = static_cast<long long>(points.size());
#pragma omp parallel for num_threads(nt) schedule(dynamic, 4096)
  for (long long i = 0; i < n; ++i) out[i] = static_cast<float>(signed_distance(points[i]));
  return out;
}

}  // namespace gridnbv
