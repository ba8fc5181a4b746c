#include "gridnbv/eval/coverage.hpp"

#include <algorithm>
#include <cmath>
#include <deque>

#include "gridnbv/core/raster_distance.hpp"
#include "gridnbv/world/analysis.hpp"

namespace gridnbv {

namespace {

std::uint64_t voxel_key(const Vec3f& p, float inv) {
  const auto q = [inv](float v) {
    return static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(v * inv)) + (1 << 20)) &
           0x1FFFFF;
  };
  return q(p.x()) | (q(p.y()) << 21) | (q(p.z()) << 42);
}

// Whether a wall thinner than a cell crosses the cell around `o` (xy): one pixel of a floor plan
// is thinner than a cell, so sampling cell centres alone lets it fall between two samples.
bool wall_in_cell(const RayCaster& rc, const Vec3f& o, float floor_z, float robot_h, float cell) {
  for (const float h : {0.3f, 0.9f * robot_h}) {
    const Vec3f p(o.x(), o.y(), floor_z + h);
    for (const Vec3f& d : {Vec3f(1, 0, 0), Vec3f(-1, 0, 0), Vec3f(0, 1, 0), Vec3f(0, -1, 0)})
      if (std::isfinite(rc.cast_one(p, d, 0.5f * cell))) return true;
  }
  return false;
}

// The cells reachable 8-connected from (sx, sy) through cells of clearance >= r3.
std::vector<std::uint8_t> flood(int sx, int sy, const std::vector<int>& clearance, int r3, int w,
                                int h) {
  std::vector<std::uint8_t> centre(static_cast<std::size_t>(w) * h, 0);
  if (!(sx >= 0 && sy >= 0 && sx < w && sy < h)) return centre;
  std::deque<std::size_t> q{static_cast<std::size_t>(sy) * w + sx};
  centre[q.front()] = 1;
  while (!q.empty()) {
    const std::size_t i = q.front();
    q.pop_front();
    const int x = static_cast<int>(i % w), y = static_cast<int>(i / w);
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int nx = x + dx, ny = y + dy;
        if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
        const std::size_t j = static_cast<std::size_t>(ny) * w + nx;
        if (centre[j] || clearance[j] < r3) continue;
        centre[j] = 1;
        q.push_back(j);
      }
  }
  return centre;
}

}  // namespace

CoverageReference::CoverageReference(const World& world, const RayCaster& rc, const Pose2& start,
                                     const CoverageSettings& s)
    : s_(s) {
  const Bounds3 b = world.bounds();
  origin_ = b.min.head<2>();
  w_ = static_cast<int>(std::ceil(b.size().x() / s_.cell_m));
  h_ = static_cast<int>(std::ceil(b.size().y() / s_.cell_m));
  const std::size_t n = static_cast<std::size_t>(w_) * h_;
  std::vector<std::uint8_t> floor(n, 0), not_floor(n, 1);
  find_floor(world, rc, floor, not_floor);
  find_reach(start, floor, not_floor);
  sample_walls(world, rc);
}

// Floor cells at the main floor's level, nothing in the column up to robot height, inside the
// building; not_floor is cleared where the robot may also stand (no thin wall in the cell).
void CoverageReference::find_floor(const World& world, const RayCaster& rc,
                                   std::vector<std::uint8_t>& floor,
                                   std::vector<std::uint8_t>& not_floor) const {
  const float probe = static_cast<float>(world.floor_z_m + s_.robot_height_m +
                                         0.01);  // a box as tall as the robot is hit
  for (int y = 0; y < h_; ++y)
    for (int x = 0; x < w_; ++x) {
      const Vec3f o(static_cast<float>(origin_.x() + (x + 0.5) * s_.cell_m),
                    static_cast<float>(origin_.y() + (y + 0.5) * s_.cell_m), probe);
      int tri = -1;
      const float t =
          rc.cast_one(o, Vec3f(0, 0, -1), static_cast<float>(s_.robot_height_m + 1.0), &tri);
      if (tri < 0 || std::abs(probe - t - world.floor_z_m) > s_.floor_tolerance_m) continue;
      if (!world.inside.contains(o.head<2>().cast<double>()))
        continue;                                // outside a plan's building
      if (inside_solid(world, rc, o)) continue;  // under a wall
      const auto& f = world.mesh.triangles[tri];
      const Vec3f nrm = (world.mesh.vertices[f[1]] - world.mesh.vertices[f[0]])
                            .cross(world.mesh.vertices[f[2]] - world.mesh.vertices[f[0]]);
      if (nrm.z() <= 0) continue;  // seen from inside a solid
      floor[static_cast<std::size_t>(y) * w_ + x] = 1;
      // A cell a thin wall crosses counts as floor, but the robot cannot stand in it or pass it.
      if (wall_in_cell(rc, o, static_cast<float>(world.floor_z_m),
                       static_cast<float>(s_.robot_height_m), static_cast<float>(s_.cell_m)))
        continue;
      not_floor[static_cast<std::size_t>(y) * w_ + x] = 0;
    }
}

// Where the robot's centre may be (at least the radius from anything that is not floor), flooded
// from the start, grown back by the radius across floor only: floor behind a thin wall (the inside
// of a pillar drawn as an outline, the gap between a window's two lines) is no closer for being
// near.
void CoverageReference::find_reach(const Pose2& start, const std::vector<std::uint8_t>& floor,
                                   const std::vector<std::uint8_t>& not_floor) {
  const std::size_t n = floor.size();
  const int r3 = static_cast<int>(std::round(3.0 * s_.robot_radius_m / s_.cell_m));
  const int sx = static_cast<int>((start.x - origin_.x()) / s_.cell_m),
            sy = static_cast<int>((start.y - origin_.y()) / s_.cell_m);
  const std::vector<std::uint8_t> centre =
      flood(sx, sy, chamfer_distance(not_floor, w_, h_), r3, w_, h_);
  std::vector<std::uint8_t> passable(n);
  for (std::size_t i = 0; i < n; ++i) passable[i] = floor[i] && !not_floor[i];
  const auto grown = geodesic_distance(centre, passable, w_, h_, r3);
  reach_.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i)
    if (floor[i] && grown[i] <= r3) reach_[i] = 1, ++reachable_cells_;
}

// Wall and furniture samples: vertical faces every sample_m, exposed and facing reachable floor;
// samples closer than half a step are one (shared triangle edges).
void CoverageReference::sample_walls(const World& world, const RayCaster& rc) {
  const float h = static_cast<float>(s_.sample_m);
  const float ceiling = static_cast<float>(world.bounds().max.z());
  for (const auto& t : world.mesh.triangles) {
    const Vec3f a = world.mesh.vertices[t[0]], e1 = world.mesh.vertices[t[1]] - a,
                e2 = world.mesh.vertices[t[2]] - a;
    Vec3f nrm = e1.cross(e2);
    if (nrm.norm() < 1e-9f) continue;
    nrm.normalize();
    if (std::abs(nrm.z()) > 0.3f) continue;
    const int n1 = std::max(1, static_cast<int>(std::ceil(e1.norm() / h))),
              n2 = std::max(1, static_cast<int>(std::ceil(e2.norm() / h)));
    for (int i = 0; i <= n1; ++i)
      for (int j = 0; j <= n2; ++j) {
        const float u = static_cast<float>(i) / n1, v = static_cast<float>(j) / n2;
        if (u + v > 1.0f) continue;
        const Vec3f p = a + e1 * u + e2 * v;
        if (p.z() < world.floor_z_m + 0.05f || p.z() > ceiling - 0.05f) continue;
        if (!reachable((p + nrm * 0.3f).head<2>().cast<double>())) continue;
        if (rc.cast_one(p + nrm * 0.005f, nrm, 0.1f) < 0.1f)
          continue;  // covered by another surface
        if (inside_solid(world, rc, p + nrm * 0.01f))
          continue;  // a face between two solids (a plan's wall against its solid unknown)
        samples_.push_back(p);
      }
  }
  const float inv = 1.0f / (0.5f * h);
  std::unordered_map<std::uint64_t, std::uint32_t> dedupe;
  std::vector<Vec3f> unique;
  for (const auto& p : samples_)
    if (dedupe.emplace(voxel_key(p, inv), static_cast<std::uint32_t>(unique.size())).second)
      unique.push_back(p);
  dedupe = {};
  // The samples ordered by their match voxel, each voxel's a run: the index holds where it
  // starts and how many, not a list per voxel.
  const float vinv = static_cast<float>(1.0 / s_.match_m);
  std::vector<std::pair<std::uint64_t, std::uint32_t>> order(unique.size());
  for (std::uint32_t i = 0; i < unique.size(); ++i) order[i] = {voxel_key(unique[i], vinv), i};
  std::sort(order.begin(), order.end());
  samples_.clear();
  samples_.shrink_to_fit();
  samples_.reserve(unique.size());
  for (const auto& [key, i] : order) {
    if (samples_.empty() || key != order[samples_.size() - 1].first)
      sample_voxels_.emplace(key, static_cast<std::uint64_t>(samples_.size()) << 32);
    ++sample_voxels_[key];
    samples_.push_back(unique[i]);
  }
  covered_.assign(samples_.size(), 0);
}

bool CoverageReference::reachable(const Vec2& p) const {
  const int x = static_cast<int>(std::floor((p.x() - origin_.x()) / s_.cell_m));
  const int y = static_cast<int>(std::floor((p.y() - origin_.y()) / s_.cell_m));
  return x >= 0 && y >= 0 && x < w_ && y < h_ && reach_[static_cast<std::size_t>(y) * w_ + x];
}

double CoverageReference::floor_coverage(const NavGrid& g) const {
  if (reachable_cells_ == 0) return 0.0;
  std::size_t seen = 0;
  for (int y = 0; y < h_; ++y)
    for (int x = 0; x < w_; ++x) {
      if (!reachable_cell(x, y)) continue;
      const auto c = g.cell_of(cell_center(x, y));
      seen += c && g.is_explored(c->x(), c->y());
    }
  return static_cast<double>(seen) / static_cast<double>(reachable_cells_);
}

double CoverageReference::add_model_points(const PointCloud& pc) {
  const float inv = static_cast<float>(1.0 / s_.match_m);
  const float m2 = static_cast<float>(s_.match_m * s_.match_m);
  for (std::size_t i = 0; i < pc.size(); ++i) {
    if (!pc.is_return(i)) continue;
    const Vec3f& p = pc.points[i];
    const auto k0 = [&](float v) { return static_cast<std::int64_t>(std::floor(v * inv)); };
    const std::int64_t bx = k0(p.x()), by = k0(p.y()), bz = k0(p.z());
    for (std::int64_t dz = -1; dz <= 1; ++dz)
      for (std::int64_t dy = -1; dy <= 1; ++dy)
        for (std::int64_t dx = -1; dx <= 1; ++dx) {
          const Vec3f q((bx + dx + 0.5f) / inv, (by + dy + 0.5f) / inv, (bz + dz + 0.5f) / inv);
          const auto it = sample_voxels_.find(voxel_key(q, inv));
          if (it == sample_voxels_.end()) continue;
          const std::size_t first = it->second >> 32, end = first + (it->second & 0xFFFFFFFFu);
          for (std::size_t s = first; s < end; ++s)
            if (!covered_[s] && (samples_[s] - p).squaredNorm() <= m2)
              covered_[s] = 1, ++covered_count_;
        }
  }
  return wall_coverage();
}

}  // namespace gridnbv
