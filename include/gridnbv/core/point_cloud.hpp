#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "gridnbv/core/types.hpp"

namespace gridnbv {

// A point set with optional per-point fields. Each optional vector is either empty (field absent)
// or holds one value per point. The RoSi fields (line, beam, range_m, returned) let later stages
// find silhouettes and thin the dense center (Sec. I); a no-return beam is kept as a point at max
// range along its direction with returned = 0.
struct PointCloud {
  std::vector<Vec3f> points;
  std::vector<std::uint16_t> line;     // scan line (rotation step) of a depth image
  std::vector<std::uint16_t> beam;     // beam index within the line
  std::vector<float> range_m;          // measured range along the beam
  std::vector<std::uint8_t> returned;  // 1: reflection within range, 0: no-return
  std::vector<float> intensity;

  std::size_t size() const { return points.size(); }
  bool empty() const { return points.empty(); }
  bool has_line() const { return !line.empty(); }
  bool has_beam() const { return !beam.empty(); }
  bool has_range() const { return !range_m.empty(); }
  bool has_returned() const { return !returned.empty(); }
  bool has_intensity() const { return !intensity.empty(); }
  bool is_return(std::size_t i) const { return returned.empty() || returned[i] != 0; }
  std::size_t count_returns() const;

  void reserve(std::size_t n);
  // Appends `other`; fields missing on either side are dropped from the result unless both lack
  // them (so the result never holds a half-filled field).
  void append(const PointCloud& other);
  // The points i for which keep(i) holds, with every field they have.
  PointCloud select(const std::function<bool(std::size_t)>& keep) const;
  // Maps every point by T (e.g. T_world_scan to take a scan into the world frame).
  void transform(const Iso3& T);
  // Throws Error(name, ...) if a field's size differs from the point count or a coordinate is not
  // finite (with allow_nan_points, a point whose x, y and z are all NaN passes: PCL's invalid
  // point, as a file may hold it).
  void validate(const std::string& name, bool allow_nan_points = false) const;
};

// A sequence of clouds visited one at a time (a model too large to hold as one set of floats):
// calls its argument with each cloud in turn, as often as it is called.
using CloudVisitor = std::function<void(const std::function<void(const PointCloud&)>&)>;
CloudVisitor visit_each(const std::vector<PointCloud>& clouds);

}  // namespace gridnbv
