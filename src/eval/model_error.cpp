#include "gridnbv/eval/model_error.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "gridnbv/core/error.hpp"

namespace gridnbv {

void EvalSettings::validate() const {
  auto bad = [](const std::string& k, const std::string& w) {
    throw Error("config", "evaluation." + k + ": " + w);
  };
  if (!(merge_resolution_m >= 0.001 && merge_resolution_m <= 1.0))
    bad("merge_resolution_m", "must lie in [0.001, 1] m");
  if (!(within_m > 0)) bad("within_m", "must be > 0");
  if (!(histogram_range_m > 0)) bad("histogram_range_m", "must be > 0");
  if (histogram_bins < 2 || histogram_bins > 1000) bad("histogram_bins", "must lie in [2, 1000]");
  if (!(error_clip_m > 0)) bad("error_clip_m", "must be > 0");
  if (!(top_view_m_per_px >= 0.005)) bad("top_view_m_per_px", "must be >= 0.005");
  if (threads < 0) bad("threads", "must be >= 0");
}

void merge_model_slabs(const CloudVisitor& clouds, double res, const MergedSlabFn& slab) {
  if (!(res > 0) || !std::isfinite(res)) throw Error("merge", "resolution must be > 0");
  // 21 bits a coordinate: +-2^20 cubes (about +-21 km at 2 cm) around the origin.
  constexpr std::int64_t kHalf = 1 << 20;
  auto key_of = [&](const Vec3f& p) -> std::uint64_t {
    const std::int64_t x = static_cast<std::int64_t>(std::floor(p.x() / res)) + kHalf;
    const std::int64_t y = static_cast<std::int64_t>(std::floor(p.y() / res)) + kHalf;
    const std::int64_t z = static_cast<std::int64_t>(std::floor(p.z() / res)) + kHalf;
    if (x < 0 || y < 0 || z < 0 || x >= 2 * kHalf || y >= 2 * kHalf || z >= 2 * kHalf)
      throw Error("merge", "a point lies too far from the origin for the resolution");
    return (static_cast<std::uint64_t>(x) << 42) | (static_cast<std::uint64_t>(y) << 21) |
           static_cast<std::uint64_t>(z);
  };
  // Sort (cube key, point) pairs and average each run: faster than hashing millions of points,
  // and the output comes ordered by cube. The pairs are sorted a slab of x at a time, slabs of at
  // most kSlabPoints points, so the memory beyond the output stays bounded for any model size.
  constexpr std::size_t kSlabPoints = 2'000'000;
  std::int64_t x_lo = std::numeric_limits<std::int64_t>::max(),
               x_hi = std::numeric_limits<std::int64_t>::min();
  clouds([&](const PointCloud& c) {
    for (std::size_t i = 0; i < c.size(); ++i) {
      if (!c.is_return(i)) continue;
      if (!c.points[i].allFinite()) throw Error("merge", "a point is not finite");
      const auto x = static_cast<std::int64_t>(key_of(c.points[i]) >> 42);
      x_lo = std::min(x_lo, x), x_hi = std::max(x_hi, x);
    }
  });
  if (x_lo > x_hi) return;
  std::vector<std::uint32_t> per_x(static_cast<std::size_t>(x_hi - x_lo + 1), 0);
  clouds([&](const PointCloud& c) {
    for (std::size_t i = 0; i < c.size(); ++i)
      if (c.is_return(i))
        ++per_x[static_cast<std::size_t>(static_cast<std::int64_t>(key_of(c.points[i]) >> 42) -
                                         x_lo)];
  });
  // The point's place in the visit breaks ties: an in-place sort (no buffer as large as the
  // slab, as a stable sort takes) with the same, deterministic order. 24 bytes a point, as the
  // pair alone with its padding.
  struct Keyed {
    std::uint64_t key;
    Vec3f p;
    std::uint32_t seq;
  };
  std::vector<Keyed> keyed;
  std::vector<std::uint32_t> cloud_start;  // keyed.size() when each cloud's visit began
  std::vector<std::uint32_t> first_cloud;
  PointCloud out;
  for (std::size_t first = 0; first < per_x.size();) {
    std::size_t last = first, n = 0;  // the slab: x columns [first, last)
    while (last < per_x.size() && (n == 0 || n + per_x[last] <= kSlabPoints)) n += per_x[last++];
    keyed.clear();
    keyed.reserve(n);
    out.points.clear();
    first_cloud.clear();
    cloud_start.clear();
    clouds([&](const PointCloud& c) {
      cloud_start.push_back(static_cast<std::uint32_t>(keyed.size()));
      for (std::size_t i = 0; i < c.size(); ++i) {
        if (!c.is_return(i)) continue;
        const std::uint64_t k = key_of(c.points[i]);
        const auto col = static_cast<std::size_t>(static_cast<std::int64_t>(k >> 42) - x_lo);
        if (col >= first && col < last)
          keyed.push_back({k, c.points[i], static_cast<std::uint32_t>(keyed.size())});
      }
    });
    std::sort(keyed.begin(), keyed.end(), [](const Keyed& l, const Keyed& r) {
      return l.key != r.key ? l.key < r.key : l.seq < r.seq;
    });
    for (std::size_t i = 0; i < keyed.size();) {
      std::size_t j = i;
      Vec3 sum = Vec3::Zero();
      for (; j < keyed.size() && keyed[j].key == keyed[i].key; ++j)
        sum += keyed[j].p.cast<double>();
      out.points.push_back((sum / static_cast<double>(j - i)).cast<float>());
      // The run's first point has its least seq: the earliest cloud in the cube.
      first_cloud.push_back(static_cast<std::uint32_t>(
          std::upper_bound(cloud_start.begin(), cloud_start.end(), keyed[i].seq) -
          cloud_start.begin() - 1));
      i = j;
    }
    slab(out, first_cloud);
    first = last;
  }
}

void merge_model_slabs(const CloudVisitor& clouds, double res,
                       const std::function<void(const PointCloud&)>& slab) {
  merge_model_slabs(clouds, res,
                    [&](const PointCloud& s, std::span<const std::uint32_t>) { slab(s); });
}

PointCloud merge_model(const CloudVisitor& clouds, double res) {
  // At most one cube a point: reserved (address space only, pages are touched as filled), so the
  // output never grows by copying.
  std::size_t total = 0;
  clouds([&](const PointCloud& c) { total += c.size(); });
  PointCloud out;
  out.points.reserve(total);
  merge_model_slabs(clouds, res, [&](const PointCloud& slab) {
    out.points.insert(out.points.end(), slab.points.begin(), slab.points.end());
  });
  return out;
}

ErrorStats error_stats(const std::vector<float>& d, double within_m) {
  ErrorAccumulator a(within_m);
  for (const float v : d) a.add(v);
  return a.stats();
}

namespace {
constexpr double kBinM = 5e-5, kSpanM = 2.0;  // the histogram: 0.05 mm bins over [-2, 2) m
constexpr std::size_t kHalfBins = 40000;      // kSpanM / kBinM
}  // namespace

void ErrorAccumulator::add(float v) {
  if (!std::isfinite(v)) throw Error("distances", "a distance is not finite");
  ++n_;
  sum_ += v;
  sum2_ += static_cast<double>(v) * v;
  const double a = std::abs(static_cast<double>(v));
  within_ += a <= within_m_;
  max_abs_ = std::max(max_abs_, a);
  if (histogram_.empty()) {
    exact_.push_back(v);
    if (exact_.size() > kExactValues) to_histogram();
  } else {
    bin(v);
  }
}

void ErrorAccumulator::bin(float v) {
  const double b = std::floor(v / kBinM) + static_cast<double>(kHalfBins);
  if (b < 0)
    below_.push_back(v);
  else if (b >= 2.0 * kHalfBins)
    above_.push_back(v);
  else
    ++histogram_[static_cast<std::size_t>(b)];
}

void ErrorAccumulator::to_histogram() {
  histogram_.assign(2 * kHalfBins, 0);
  for (const float v : exact_) bin(v);
  exact_ = {};
}

// The rank-th smallest signed distance: in the overflow below, a bin (spread evenly over it), or
// the overflow above.
double ErrorAccumulator::value_at(std::size_t rank) const {
  std::vector<float> lo = below_, hi = above_;
  std::sort(lo.begin(), lo.end());
  std::sort(hi.begin(), hi.end());
  if (rank < lo.size()) return lo[rank];
  rank -= lo.size();
  for (std::size_t b = 0; b < histogram_.size(); ++b) {
    if (rank < histogram_[b])
      return (static_cast<double>(b) - kHalfBins + (rank + 0.5) / histogram_[b]) * kBinM;
    rank -= histogram_[b];
  }
  return hi[std::min(rank, hi.size() - 1)];
}

double ErrorAccumulator::abs_value_at(std::size_t rank) const {
  for (std::size_t j = 0; j < kHalfBins; ++j) {  // |d| in [j, j + 1) bins
    const std::size_t c = histogram_[kHalfBins + j] + histogram_[kHalfBins - 1 - j];
    if (rank < c) return (static_cast<double>(j) + (rank + 0.5) / c) * kBinM;
    rank -= c;
  }
  std::vector<float> far;
  for (const float v : below_) far.push_back(-v);
  far.insert(far.end(), above_.begin(), above_.end());
  std::sort(far.begin(), far.end());
  return far[std::min(rank, far.size() - 1)];
}

ErrorStats ErrorAccumulator::stats() const {
  ErrorStats s;
  s.points = n_;
  if (n_ == 0) return s;
  const double n = static_cast<double>(n_);
  s.mean_m = sum_ / n;
  s.rms_m = std::sqrt(std::max(0.0, sum2_ / n));
  s.std_m = std::sqrt(std::max(0.0, sum2_ / n - s.mean_m * s.mean_m));
  s.within_share = static_cast<double>(within_) / n;
  s.max_abs_m = max_abs_;
  const std::size_t mid = n_ / 2, p95 = std::min(n_ - 1, static_cast<std::size_t>(0.95 * n));
  if (!histogram_.empty()) {
    s.median_m = value_at(mid);
    s.p95_m = abs_value_at(p95);
    return s;
  }
  std::vector<float> sd = exact_, absd(exact_.size());
  for (std::size_t i = 0; i < exact_.size(); ++i) absd[i] = std::abs(exact_[i]);
  std::nth_element(sd.begin(), sd.begin() + static_cast<std::ptrdiff_t>(mid), sd.end());
  s.median_m = sd[mid];
  std::nth_element(absd.begin(), absd.begin() + static_cast<std::ptrdiff_t>(p95), absd.end());
  s.p95_m = absd[p95];
  return s;
}

namespace {

bool near_world(const Vec3& q, const Bounds3& wb) {
  const Vec3 lo = wb.min - Vec3::Constant(1.0), hi = wb.max + Vec3::Constant(1.0);
  return (q.array() >= lo.array()).all() && (q.array() <= hi.array()).all();
}

// A model in other units or another frame lies mostly outside the world: say so, rather than
// report metres of "error".
void check_frame(std::size_t inside, std::size_t n, const Bounds3& mb, const Bounds3& wb,
                 const std::string& name) {
  if (n == 0) throw Error(name, "the model has no points");
  const double share = static_cast<double>(inside) / static_cast<double>(n);
  if (share >= 0.5) return;
  const double ratio = mb.size().norm() / std::max(1e-9, wb.size().norm());
  char msg[256];
  std::snprintf(msg, sizeof(msg),
                "only %.0f%% of the points lie within 1 m of the world's bounds (model extent "
                "%.3g m, world %.3g m): %s",
                100 * share, mb.size().norm(), wb.size().norm(),
                ratio > 20 || ratio < 0.05 ? "mismatched units?" : "a different frame?");
  throw Error(name, msg);
}

}  // namespace

ModelEvaluator::ModelEvaluator(const World& world, const SurfaceDistance& surface,
                               const EvalSettings& s, std::string name)
    : world_(world),
      surface_(surface),
      s_(s),
      name_(std::move(name)),
      all_(s.within_m),
      rooms_(world.rooms.empty() ? 0 : world.rooms.size() + 1, ErrorAccumulator(s.within_m)),
      world_bounds_(world.bounds()) {}

std::vector<float> ModelEvaluator::add(const std::vector<Vec3f>& points) {
  for (const auto& p : points) {
    if (!p.allFinite()) throw Error(name_, "a point is not finite");
    const Vec3 q = p.cast<double>();
    bounds_.extend(q);
    inside_ += near_world(q, world_bounds_);
  }
  std::vector<float> d = surface_.signed_distances(points, s_.threads);
  for (std::size_t i = 0; i < points.size(); ++i) {
    all_.add(d[i]);
    if (rooms_.empty()) continue;
    const Vec2 xy = points[i].head<2>().cast<double>();
    std::size_t k = world_.rooms.size();
    for (std::size_t j = 0; j < world_.rooms.size(); ++j)
      if (world_.rooms[j].contains(xy)) {
        k = j;
        break;
      }
    rooms_[k].add(d[i]);
  }
  return d;
}

ModelErrorResult ModelEvaluator::finish() const {
  check_frame(inside_, all_.size(), bounds_, world_bounds_, name_);
  ModelErrorResult r;
  r.all = all_.stats();
  for (std::size_t j = 0; j < rooms_.size(); ++j) {
    if (rooms_[j].size() == 0) continue;
    const bool room = j < world_.rooms.size();
    r.regions.push_back({room ? world_.rooms[j].name : "outside rooms",
                         room ? std::optional(world_.rooms[j].type) : std::nullopt,
                         rooms_[j].stats()});
  }
  return r;
}

ModelErrorResult evaluate_model(const PointCloud& model, const World& world,
                                const SurfaceDistance& surface, const EvalSettings& s,
                                const std::string& name) {
  if (model.empty()) throw Error(name, "the model has no points");
  model.validate(name);
  // The frame first: no distances for a model that is not in the world's.
  const Bounds3 wb = world.bounds();
  Bounds3 mb;
  std::size_t inside = 0;
  for (const auto& p : model.points)
    mb.extend(p.cast<double>()), inside += near_world(p.cast<double>(), wb);
  check_frame(inside, model.size(), mb, wb, name);
  ModelEvaluator e(world, surface, s, name);
  std::vector<float> d = e.add(model.points);
  ModelErrorResult r = e.finish();
  r.distances = std::move(d);
  return r;
}

std::vector<ErrorStats> shifted_errors(const PointCloud& model, const SurfaceDistance& surface,
                                       const std::vector<double>& offsets_m, int axis,
                                       const EvalSettings& s) {
  if (axis < 0 || axis > 2) throw Error("offsets", "the axis must be 0, 1 or 2 (x, y, z)");
  std::vector<ErrorStats> out;
  for (const double off : offsets_m) {
    PointCloud shifted = model;
    for (auto& p : shifted.points) p[axis] += static_cast<float>(off);
    out.push_back(error_stats(surface.signed_distances(shifted.points, s.threads), s.within_m));
  }
  return out;
}

}  // namespace gridnbv
