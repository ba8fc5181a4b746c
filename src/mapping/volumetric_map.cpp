#include "gridnbv/mapping/volumetric_map.hpp"

#include <octomap/octomap.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <unordered_set>

#include "gridnbv/core/error.hpp"
#include "gridnbv/io/atomic_file.hpp"

namespace gridnbv {

void VolumetricMapSettings::validate() const {
  auto bad = [](const std::string& m) { throw Error("volumetric", m); };
  if (!(resolution_m >= 0.02 && resolution_m <= 1.0)) bad("resolution_m must lie in [0.02, 1]");
  if (!(max_range_m > resolution_m && max_range_m <= 100))
    bad("max_range_m must lie in (resolution_m, 100]");
  if (!(ray_step_deg >= 0.5 && ray_step_deg <= 45)) bad("ray_step_deg must lie in [0.5, 45]");
  if (!(min_z_m < max_z_m)) bad("min_z_m must be below max_z_m");
}

struct VolumetricMap::Impl {
  explicit Impl(double res) : tree(res) {}
  octomap::OcTree tree;
};

VolumetricMap::VolumetricMap(const VolumetricMapSettings& s, double floor_z_m,
                             double sensor_height_m)
    : s_(s), floor_z_(floor_z_m), sensor_h_(sensor_height_m) {
  s_.validate();
  impl_ = std::make_unique<Impl>(s_.resolution_m);
  // Uniform over the sphere: rings of equal elevation step, azimuths by the ring's circumference.
  const double step = deg2rad(s_.ray_step_deg);
  const int rings = std::max(1, static_cast<int>(std::lround(std::numbers::pi / step)));
  for (int r = 0; r < rings; ++r) {
    const double el = -std::numbers::pi / 2 + (r + 0.5) * std::numbers::pi / rings;
    const int n =
        std::max(1, static_cast<int>(std::lround(2 * std::numbers::pi * std::cos(el) / step)));
    for (int k = 0; k < n; ++k) {
      const double az = (k + 0.5) * 2 * std::numbers::pi / n;
      rays_.emplace_back(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
    }
  }
}

VolumetricMap::~VolumetricMap() = default;
VolumetricMap::VolumetricMap(VolumetricMap&&) noexcept = default;
VolumetricMap& VolumetricMap::operator=(VolumetricMap&&) noexcept = default;

void VolumetricMap::clear() { impl_->tree.clear(); }

void VolumetricMap::insert(const PointCloud& cloud, const Iso3& T) {
  octomap::Pointcloud hits, misses;
  const Eigen::Isometry3f Tf = T.cast<float>();
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Vec3f p = Tf * cloud.points[i];
    if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z())) continue;
    (cloud.is_return(i) ? hits : misses).push_back(p.x(), p.y(), p.z());
  }
  const Vec3 o = T.translation();
  const octomap::point3d origin(static_cast<float>(o.x()), static_cast<float>(o.y()),
                                static_cast<float>(o.z()));
  // Returns: free along the ray, occupied at the end (one ray per end voxel: discretize).
  impl_->tree.insertPointCloud(hits, origin, s_.max_range_m, false, true);
  // No-returns lie at max range: cut just short of it, they clear free space only.
  if (misses.size() > 0)
    impl_->tree.insertPointCloud(misses, origin, 0.999 * s_.max_range_m, false, true);
}

double VolumetricMap::gain(const Vec3& o, double* best_heading) const {
  const auto& tree = impl_->tree;
  const double zlo = floor_z_ + s_.min_z_m, zhi = floor_z_ + s_.max_z_m;
  std::unordered_set<octomap::OcTreeKey, octomap::OcTreeKey::KeyHash> counted;
  constexpr int kBins = 36;
  std::array<double, kBins> by_azimuth{};
  octomap::KeyRay ray;
  const octomap::point3d origin(static_cast<float>(o.x()), static_cast<float>(o.y()),
                                static_cast<float>(o.z()));
  for (const Vec3& d : rays_) {
    double t = s_.max_range_m;
    if (d.z() > 1e-9) t = std::min(t, (zhi - o.z()) / d.z());
    if (d.z() < -1e-9) t = std::min(t, (zlo - o.z()) / d.z());
    if (t <= 0) continue;
    const Vec3 e = o + d * t;
    const octomap::point3d end(static_cast<float>(e.x()), static_cast<float>(e.y()),
                               static_cast<float>(e.z()));
    if (!tree.computeRayKeys(origin, end, ray)) continue;  // leaves the tree's key range
    ray.addKey(tree.coordToKey(end));
    for (const auto& k : ray) {
      const octomap::OcTreeNode* n = tree.search(k);
      if (n && tree.isNodeOccupied(n)) break;  // the view ends at a surface
      if (n || !counted.insert(k).second) continue;
      const octomap::point3d c = tree.keyToCoord(k);
      const double az = std::atan2(c.y() - o.y(), c.x() - o.x());
      by_azimuth[static_cast<std::size_t>(
          std::clamp(static_cast<int>((az + std::numbers::pi) / (2 * std::numbers::pi) * kBins), 0,
                     kBins - 1))] += 1;
    }
  }
  if (best_heading) {
    // The 90 deg sector (the dense centre of the RoSi, Sec. I) holding the most unknown voxels.
    int best = 0;
    double most = -1;
    for (int b = 0; b < kBins; ++b) {
      double sum = 0;
      for (int k = -4; k <= 4; ++k)
        sum += by_azimuth[static_cast<std::size_t>((b + k + kBins) % kBins)];
      if (sum > most) most = sum, best = b;
    }
    *best_heading = -std::numbers::pi + (best + 0.5) * 2 * std::numbers::pi / kBins;
  }
  return static_cast<double>(counted.size());
}

void VolumetricMap::write_bt(const std::string& path) {
  impl_->tree.toMaxLikelihood();
  impl_->tree.prune();
  write_file_atomic(path, [&](std::ostream& out) {
    if (!impl_->tree.writeBinaryConst(out)) throw Error(path, "OctoMap could not write the tree");
  });
}

VolumetricMap::Cell VolumetricMap::cell_at(const Vec3& p) const {
  const octomap::OcTreeNode* n = impl_->tree.search(p.x(), p.y(), p.z());
  if (!n) return Cell::kUnknown;
  return impl_->tree.isNodeOccupied(n) ? Cell::kOccupied : Cell::kFree;
}

std::size_t VolumetricMap::leaf_count() const { return impl_->tree.getNumLeafNodes(); }
std::size_t VolumetricMap::memory_bytes() const { return impl_->tree.memoryUsage(); }

}  // namespace gridnbv
