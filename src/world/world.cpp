#include "gridnbv/world/world.hpp"

#include <cmath>

namespace gridnbv {

double Room::area_m2() const {
  double a = 0.0;
  for (std::size_t i = 0, n = polygon.size(); i < n; ++i) {
    const Vec2& p = polygon[i];
    const Vec2& q = polygon[(i + 1) % n];
    a += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * std::abs(a);
}

bool Room::contains(const Vec2& p) const {
  bool inside = false;
  for (std::size_t i = 0, n = polygon.size(), j = n - 1; i < n; j = i++) {
    const Vec2& a = polygon[i];
    const Vec2& b = polygon[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
      inside = !inside;
  }
  return inside;
}

bool InsideMask::contains(const Vec2& p) const {
  if (inside.empty()) return true;
  const Vec2 local = Eigen::Rotation2Dd(-origin_yaw) * (p - origin);
  const int col = static_cast<int>(std::floor(local.x() / resolution_m));
  const int row = height - 1 - static_cast<int>(std::floor(local.y() / resolution_m));
  return col >= 0 && row >= 0 && col < width && row < height &&
         inside[static_cast<std::size_t>(row) * width + col];
}

const Room* World::room_at(const Vec2& p) const {
  for (const auto& r : rooms)
    if (r.contains(p)) return &r;
  return nullptr;
}

}  // namespace gridnbv
