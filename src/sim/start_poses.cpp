#include "gridnbv/sim/start_poses.hpp"

#include <cmath>
#include <numbers>

#include "gridnbv/core/random.hpp"

namespace gridnbv {

namespace {

// Nearest surface over 16 horizontal rays at height z (+inf beyond `range`).
float horizontal_clearance(const RayCaster& rc, const Vec2& p, double z, float range) {
  Vec3f dirs[16];
  float out[16];
  for (int k = 0; k < 16; ++k) {
    const double a = k * std::numbers::pi / 8;
    dirs[k] = Vec3f(static_cast<float>(std::cos(a)), static_cast<float>(std::sin(a)), 0.f);
  }
  rc.cast(Vec3f(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(z)), dirs,
          16, range, out);
  float m = std::numeric_limits<float>::infinity();
  for (float r : out) m = std::min(m, r);
  return m;
}

bool floor_below(const RayCaster& rc, const World& w, const Vec2& p, double h) {
  const float d = rc.cast_one(Vec3f(static_cast<float>(p.x()), static_cast<float>(p.y()),
                                    static_cast<float>(w.floor_z_m + h)),
                              Vec3f(0.f, 0.f, -1.f), static_cast<float>(h + 0.2));
  return std::isfinite(d) && std::abs(d - h) < 0.05;
}

}  // namespace

std::optional<Pose2> interior_start(const World& w, const RayCaster& rc,
                                    const StartPoseSettings& s) {
  if (w.start) return w.start;
  const Bounds3 b = w.bounds();
  std::optional<Pose2> best;
  float most = 0.f;
  for (double y = b.min.y() + 0.5 * s.lattice_m; y < b.max.y(); y += s.lattice_m)
    for (double x = b.min.x() + 0.5 * s.lattice_m; x < b.max.x(); x += s.lattice_m) {
      const Vec2 p(x, y);
      if (!floor_below(rc, w, p, s.probe_height_m)) continue;
      const float c = horizontal_clearance(rc, p, w.floor_z_m + s.probe_height_m, 30.f);
      if (std::isfinite(c) && c > most) most = c, best = Pose2{x, y, 0.0};
    }
  return best;
}

std::vector<Pose2> draw_start_poses(const World& w, const RayCaster& rc, int count,
                                    std::uint64_t seed,
                                    const std::function<bool(const Vec2&)>& allowed,
                                    const StartPoseSettings& s) {
  const Bounds3 b = w.bounds();
  std::vector<Vec2> cells;
  const float clear = static_cast<float>(s.clearance_m);
  for (double y = b.min.y() + 0.5 * s.lattice_m; y < b.max.y(); y += s.lattice_m)
    for (double x = b.min.x() + 0.5 * s.lattice_m; x < b.max.x(); x += s.lattice_m) {
      const Vec2 p(x, y);
      if (allowed && !allowed(p)) continue;
      if (!floor_below(rc, w, p, s.probe_height_m)) continue;
      bool ok = true;
      for (double z : {0.1, 0.5, 0.8, 0.95})
        ok = ok && horizontal_clearance(rc, p, w.floor_z_m + z, clear) >= clear;
      if (ok) cells.push_back(p);
    }
  std::vector<Pose2> out;
  if (cells.empty()) return out;
  for (int k = 0; k < count; ++k) {
    Rng r(seed * 0x9E3779B97F4A7C15ull + static_cast<std::uint64_t>(k) + 1);
    const Vec2 p = cells[r.next() % cells.size()];
    out.push_back({p.x(), p.y(), deg2rad(std::floor(r.uniform() * 360.0))});
  }
  return out;
}

}  // namespace gridnbv
