#include "gridnbv/grid/floor_level.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace gridnbv {

namespace {

// Returns per layer of `layer_m`, sparse (clouds may span kilometres in height); lo/hi: only
// heights in [lo, hi).
std::map<long, std::size_t> layers(const std::vector<PointCloud>& clouds, double layer_m, double lo,
                                   double hi) {
  std::map<long, std::size_t> out;
  for (const auto& c : clouds)
    for (std::size_t i = 0; i < c.size(); ++i) {
      const double z = c.points[i].z();
      if (c.is_return(i) && z >= lo && z < hi) ++out[std::lround(std::floor(z / layer_m))];
    }
  return out;
}

}  // namespace

std::optional<double> estimate_floor_z(const std::vector<PointCloud>& clouds,
                                       const FloorLevelSettings& s) {
  const double inf = std::numeric_limits<double>::infinity();
  const auto coarse = layers(clouds, s.layer_m, -inf, inf);
  std::size_t n = 0, peak = 0;
  for (const auto& [k, count] : coarse) n += count, peak = std::max(peak, count);
  if (n < s.min_points) return std::nullopt;
  for (const auto& [k, count] : coarse) {  // lowest first
    if (static_cast<double>(count) < s.min_share_of_peak * static_cast<double>(peak)) continue;
    // The floor's own height: the fullest fine layer of this layer and the next.
    const double lo = static_cast<double>(k) * s.layer_m;
    const auto fine = layers(clouds, s.fine_m, lo, lo + 2 * s.layer_m);
    const auto best = std::max_element(
        fine.begin(), fine.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
    return (static_cast<double>(best->first) + 0.5) * s.fine_m;
  }
  return std::nullopt;
}

}  // namespace gridnbv
