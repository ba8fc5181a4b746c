#include "gridnbv/exploration/safety.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "gridnbv/core/error.hpp"

namespace gridnbv {

void SafetySettings::validate() const {
  auto bad = [](const std::string& m) { throw Error("safety", m); };
  if (!(footprint_radius_m > 0 && footprint_radius_m < 5))
    bad("footprint_radius_m must lie in (0, 5)");
  if (!(margin_m >= 0 && margin_m < 1)) bad("margin_m must lie in [0, 1)");
  if (min_points < 1) bad("min_points must be >= 1");
  if (!(stop_short_m >= 0 && stop_short_m < 5)) bad("stop_short_m must lie in [0, 5)");
  if (!(cell_m >= 0.02 && cell_m <= 1)) bad("cell_m must lie in [0.02, 1]");
  if (max_stops < 1) bad("max_stops must be >= 1");
}

std::vector<Vec2> obstacle_returns(const PointCloud& cloud, const Iso3& T_base_sensor,
                                   const GridSettings& g, const SafetySettings& s) {
  std::vector<Vec3> pts;
  pts.reserve(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (!cloud.is_return(i) || !cloud.points[i].allFinite()) continue;
    const Vec3 p = T_base_sensor * cloud.points[i].cast<double>();
    if (p.z() < g.robot_height_m) pts.push_back(p);
  }
  const auto key = [&](const Vec3& p) {
    const auto x = static_cast<std::int64_t>(std::floor(p.x() / s.cell_m));
    const auto y = static_cast<std::int64_t>(std::floor(p.y() / s.cell_m));
    return (x << 32) ^ (y & 0xffffffff);
  };
  std::unordered_map<std::int64_t, double> lowest;
  lowest.reserve(pts.size() / 4 + 1);
  for (const Vec3& p : pts) {
    auto [it, fresh] = lowest.try_emplace(key(p), p.z());
    if (!fresh) it->second = std::min(it->second, p.z());
  }
  const double above_any_ground = g.ground_max_height_m + g.floor_tolerance_m;
  std::vector<Vec2> out;
  for (const Vec3& p : pts)
    if (p.z() > above_any_ground || p.z() - lowest[key(p)] > g.floor_tolerance_m)
      out.push_back(p.head<2>());
  return out;
}

SweptCheck check_swept_path(std::span<const Vec2> obstacles, std::span<const Vec2> path,
                            const SafetySettings& s) {
  SweptCheck r;
  if (path.size() < 2) return r;
  // A robot already closer than the reach to something (it stopped near what it just saw) may
  // leave, and pass along it, but not come closer than it is (less a noise tolerance).
  double now = std::numeric_limits<double>::infinity();
  for (const Vec2& o : obstacles) now = std::min(now, (o - path.front()).norm());
  const double reach =
      std::min(s.footprint_radius_m + s.margin_m, now - SafetySettings::kNoiseTolerance_m);
  if (!(reach > 0)) return r;  // touching already: the robot's own contact check decides
  std::vector<double> at;      // per blocking return: the path length where the footprint meets it
  std::vector<Vec2> where;
  for (const Vec2& o : obstacles) {
    double along = 0.0, first = std::numeric_limits<double>::infinity();
    for (std::size_t i = 1; i < path.size() && !std::isfinite(first); ++i) {
      const Vec2 a = path[i - 1], d = path[i] - a;
      const double len = d.norm();
      const double t = len > 0 ? std::clamp((o - a).dot(d) / (len * len), 0.0, 1.0) : 0.0;
      const double dist = (a + t * d - o).norm();
      if (dist <= reach)  // the footprint's centre first comes within reach before t
        first = along + std::max(0.0, t * len - std::sqrt(reach * reach - dist * dist));
      along += len;
    }
    if (std::isfinite(first)) at.push_back(first), where.push_back(o);
  }
  r.returns = static_cast<int>(at.size());
  if (r.returns < s.min_points) return r;
  // The min_points-th nearest block along the path: single stray returns do not stop the robot.
  std::vector<std::size_t> order(at.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::nth_element(order.begin(), order.begin() + (s.min_points - 1), order.end(),
                   [&](std::size_t a, std::size_t b) { return at[a] < at[b]; });
  const std::size_t k = order[static_cast<std::size_t>(s.min_points - 1)];
  r.blocked = true, r.free_m = at[k], r.at = where[k];
  return r;
}

std::vector<Vec2> returns_behind(std::span<const Vec2> earlier, const Pose2& at, double keep_m) {
  const Vec2 o(at.x, at.y), ahead(std::cos(at.yaw), std::sin(at.yaw));
  std::vector<Vec2> out;
  for (const Vec2& p : earlier)
    if ((p - o).dot(ahead) < 0 && (p - o).norm() < keep_m) out.push_back(p);
  return out;
}

}  // namespace gridnbv
