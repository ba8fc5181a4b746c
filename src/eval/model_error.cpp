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

PointCloud merge_model(const CloudVisitor& clouds, double res) {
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
  PointCloud out;
  if (x_lo > x_hi) return out;
  std::vector<std::uint32_t> per_x(static_cast<std::size_t>(x_hi - x_lo + 1), 0);
  clouds([&](const PointCloud& c) {
    for (std::size_t i = 0; i < c.size(); ++i)
      if (c.is_return(i))
        ++per_x[static_cast<std::size_t>(static_cast<std::int64_t>(key_of(c.points[i]) >> 42) -
                                         x_lo)];
  });
  // At most one cube a point: reserved (address space only, pages are touched as filled), so the
  // output never grows by copying.
  std::size_t total = 0;
  for (const auto n : per_x) total += n;
  out.points.reserve(total);
  std::vector<std::pair<std::uint64_t, Vec3f>> keyed;
  for (std::size_t first = 0; first < per_x.size();) {
    std::size_t last = first, n = 0;  // the slab: x columns [first, last)
    while (last < per_x.size() && (n == 0 || n + per_x[last] <= kSlabPoints)) n += per_x[last++];
    keyed.clear();
    keyed.reserve(n);
    clouds([&](const PointCloud& c) {
      for (std::size_t i = 0; i < c.size(); ++i) {
        if (!c.is_return(i)) continue;
        const std::uint64_t k = key_of(c.points[i]);
        const auto col = static_cast<std::size_t>(static_cast<std::int64_t>(k >> 42) - x_lo);
        if (col >= first && col < last) keyed.emplace_back(k, c.points[i]);
      }
    });
    // Stable: equal keys keep the input order, so the sums (and the output) are deterministic.
    std::stable_sort(keyed.begin(), keyed.end(),
                     [](const auto& l, const auto& r) { return l.first < r.first; });
    for (std::size_t i = 0; i < keyed.size();) {
      std::size_t j = i;
      Vec3 sum = Vec3::Zero();
      for (; j < keyed.size() && keyed[j].first == keyed[i].first; ++j)
        sum += keyed[j].second.cast<double>();
      out.points.push_back((sum / static_cast<double>(j - i)).cast<float>());
      i = j;
    }
    first = last;
  }
  return out;
}

ErrorStats error_stats(const std::vector<float>& d, double within_m) {
  ErrorStats s;
  s.points = d.size();
  if (d.empty()) return s;
  double sum = 0, sum2 = 0;
  std::size_t within = 0;
  std::vector<float> absd(d.size());
  for (std::size_t i = 0; i < d.size(); ++i) {
    sum += d[i];
    sum2 += static_cast<double>(d[i]) * d[i];
    absd[i] = std::abs(d[i]);
    within += absd[i] <= within_m;
  }
  const double n = static_cast<double>(d.size());
  s.mean_m = sum / n;
  s.rms_m = std::sqrt(sum2 / n);
  s.std_m = std::sqrt(std::max(0.0, sum2 / n - s.mean_m * s.mean_m));
  s.within_share = static_cast<double>(within) / n;
  std::vector<float> sd = d;
  const auto mid = sd.begin() + static_cast<std::ptrdiff_t>(sd.size() / 2);
  std::nth_element(sd.begin(), mid, sd.end());
  s.median_m = *mid;
  const auto p95 = absd.begin() + static_cast<std::ptrdiff_t>(std::min(
                                      absd.size() - 1, static_cast<std::size_t>(0.95 * n)));
  std::nth_element(absd.begin(), p95, absd.end());
  s.p95_m = *p95;
  s.max_abs_m = *std::max_element(p95, absd.end());
  return s;
}

ModelErrorResult evaluate_model(const PointCloud& model, const World& world,
                                const SurfaceDistance& surface, const EvalSettings& s,
                                const std::string& name) {
  if (model.empty()) throw Error(name, "the model has no points");
  model.validate(name);
  // A model in other units or another frame lies mostly outside the world: say so, rather than
  // report metres of "error".
  Bounds3 wb = world.bounds();
  Bounds3 mb;
  std::size_t inside = 0;
  const Vec3 lo = wb.min - Vec3::Constant(1.0), hi = wb.max + Vec3::Constant(1.0);
  for (const auto& p : model.points) {
    const Vec3 q = p.cast<double>();
    mb.extend(q);
    inside += (q.array() >= lo.array()).all() && (q.array() <= hi.array()).all();
  }
  const double share = static_cast<double>(inside) / static_cast<double>(model.size());
  if (share < 0.5) {
    const double ratio = mb.size().norm() / std::max(1e-9, wb.size().norm());
    char msg[256];
    std::snprintf(msg, sizeof(msg),
                  "only %.0f%% of the points lie within 1 m of the world's bounds (model extent "
                  "%.3g m, world %.3g m): "
                  "%s",
                  100 * share, mb.size().norm(), wb.size().norm(),
                  ratio > 20 || ratio < 0.05 ? "mismatched units?" : "a different frame?");
    throw Error(name, msg);
  }
  ModelErrorResult r;
  r.distances = surface.signed_distances(model.points, s.threads);
  r.all = error_stats(r.distances, s.within_m);
  if (!world.rooms.empty()) {
    std::vector<std::vector<float>> per(world.rooms.size() + 1);
    for (std::size_t i = 0; i < model.size(); ++i) {
      const Vec2 xy = model.points[i].head<2>().cast<double>();
      std::size_t k = world.rooms.size();
      for (std::size_t j = 0; j < world.rooms.size(); ++j)
        if (world.rooms[j].contains(xy)) {
          k = j;
          break;
        }
      per[k].push_back(r.distances[i]);
    }
    for (std::size_t j = 0; j < per.size(); ++j) {
      if (per[j].empty()) continue;
      const bool room = j < world.rooms.size();
      r.regions.push_back({room ? world.rooms[j].name : "outside rooms",
                           room ? std::optional(world.rooms[j].type) : std::nullopt,
                           error_stats(per[j], s.within_m)});
    }
  }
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
