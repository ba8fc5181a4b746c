#include "gridnbv/mapping/map_model.hpp"

#include <limits>

#include "gridnbv/core/error.hpp"
#include "gridnbv/grid/floor_crossings.hpp"

namespace gridnbv {

MapModel::MapModel(const GridSettings& grid, const Iso3& T_base_sensor,
                   std::optional<VolumetricMapSettings> volume)
    : grid_(grid), T_base_sensor_(T_base_sensor) {
  if (volume) volume_.emplace(*volume, grid.floor_z_m, T_base_sensor.translation().z());
}

Iso3 MapModel::T_world_sensor(const Pose2& pose) const {
  return to_iso3(pose, grid_.settings().floor_z_m) * T_base_sensor_;
}

MapUpdate MapModel::add(const PointCloud& cloud, const Pose2& pose,
                        std::optional<PoseUpdate> update) {
  ++revision_;
  const Iso3 T = T_world_sensor(pose);
  if (volume_) volume_->insert(cloud, T);
  if (volume_ || keep_misses_) {
    // Kept for rebuilds, with the beams' fields.
    PointCloud misses = cloud.select([&](std::size_t i) { return !cloud.is_return(i); });
    misses.returned.assign(misses.points.size(), 0);
    sensor_misses_.resize(poses_.size());  // images before keep_no_returns: none kept
    sensor_misses_.push_back(std::move(misses));
  }
  // The returns are the model (as stored, so that a rebuild inserts the very same points); the
  // no-returns leave their floor crossings.
  CompactCloud own(cloud);
  PointCloud world = own.decode_points(T);
  const Eigen::Isometry3f Tf = T.cast<float>();
  // The grid covers what the image could have seen, its no-returns at the sensor's range too:
  // unknown cells there are what views are rated on. Nothing beyond (no growth by stray
  // points: the grid stays the size of the places the robot looked at).
  cover_view(cloud, Tf);
  const std::vector<Vec2> crossings = floor_crossings(cloud, T, grid_.settings().floor_z_m);
  std::vector<Eigen::Vector2f> base;
  const Iso3 T_base_world = to_iso3(pose).inverse();
  for (const auto& c : crossings)
    base.push_back((T_base_world * Vec3(c.x(), c.y(), 0.0)).head<2>().cast<float>());
  sensor_returns_.push_back(std::move(own));
  crossings_base_.push_back(std::move(base));
  poses_.push_back(pose);

  MapUpdate out;
  if (update) poses_ = std::move(update->poses);
  if (update && update->rebuild) {
    const std::size_t before = grid_.count_explored();
    rebuild();
    const std::size_t after = grid_.count_explored();
    out.cells_newly_explored = after > before ? after - before : 0;
    out.rebuilt = true;
  } else {
    out.cells_newly_explored = grid_.insert(world).cells_newly_explored;
    grid_.mark_void(crossings);
  }
  last_world_ = std::move(world);
  return out;
}

void MapModel::cover_view(const PointCloud& cloud, const Eigen::Isometry3f& T) {
  Eigen::Vector2f lo = Eigen::Vector2f::Constant(std::numeric_limits<float>::infinity()), hi = -lo;
  for (const Vec3f& p : cloud.points) {
    const Vec3f w = T * p;
    if (!(w.head<2>().cwiseAbs().maxCoeff() < 1e7f)) continue;  // NaN, inf, absurd
    lo = lo.cwiseMin(w.head<2>()), hi = hi.cwiseMax(w.head<2>());
  }
  if (lo.x() <= hi.x()) grid_.cover(lo.cast<double>(), hi.cast<double>());
}

void MapModel::mark_unseen(std::span<const Vec2> cells) {
  ++revision_;
  grid_.mark_unseen(cells);
  unseen_.insert(unseen_.end(), cells.begin(), cells.end());
}

std::vector<PointCloud> MapModel::world_clouds() const {
  std::vector<PointCloud> out(sensor_returns_.size());
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = sensor_returns_[i].decode_points(T_world_sensor(poses_[i]));
  return out;
}

DepthImage MapModel::sensor_image(std::size_t i) const {
  const CompactCloud& c = sensor_returns_.at(i);
  DepthImage img;
  img.lines = c.image_lines();
  img.beams = c.image_beams();
  img.cloud = c.decode();
  return img;
}

const PointCloud& MapModel::no_returns(std::size_t i) const {
  static const PointCloud kNone;
  return i < sensor_misses_.size() ? sensor_misses_[i] : kNone;
}

CloudVisitor MapModel::world_model() const {
  return [this](const std::function<void(const PointCloud&)>& fn) {
    for (std::size_t i = 0; i < sensor_returns_.size(); ++i)
      fn(sensor_returns_[i].decode_points(T_world_sensor(poses_[i])));
  };
}

VolumetricMap MapModel::volume_of_images(const VolumetricMapSettings& s) const {
  VolumetricMap v(s, grid_.settings().floor_z_m, T_base_sensor_.translation().z());
  for (std::size_t i = 0; i < sensor_returns_.size(); ++i) {
    const Iso3 T = T_world_sensor(poses_[i]);
    v.insert(sensor_returns_[i].decode_points(Iso3::Identity()), T);
    if (i < sensor_misses_.size()) v.insert(sensor_misses_[i], T);
  }
  return v;
}

// After a loop closure moved earlier images: the map again from every image at its new pose, so
// that it stays consistent with the model.
void MapModel::rebuild() {
  grid_.clear_cells();  // the extent stays: no allocation, and no growth by the margin
  for (std::size_t i = 0; i < sensor_returns_.size(); ++i) {
    grid_.insert(sensor_returns_[i].decode_points(T_world_sensor(poses_[i])));
    std::vector<Vec2> cr;
    const Iso3 T = to_iso3(poses_[i]);
    for (const auto& b : crossings_base_[i]) cr.push_back((T * Vec3(b.x(), b.y(), 0.0)).head<2>());
    grid_.mark_void(cr);
  }
  grid_.mark_unseen(unseen_);
  if (volume_) {
    volume_->clear();
    for (std::size_t i = 0; i < sensor_returns_.size(); ++i) {
      const Iso3 T = T_world_sensor(poses_[i]);
      volume_->insert(sensor_returns_[i].decode_points(Iso3::Identity()), T);
      volume_->insert(sensor_misses_[i], T);
    }
  }
  ++rebuilds_;
}

}  // namespace gridnbv
