#include "gridnbv/core/point_cloud.hpp"

#include <algorithm>

#include "gridnbv/core/error.hpp"

namespace gridnbv {

std::size_t PointCloud::count_returns() const {
  if (returned.empty()) return points.size();
  return static_cast<std::size_t>(
      std::count_if(returned.begin(), returned.end(), [](std::uint8_t r) { return r != 0; }));
}

void PointCloud::reserve(std::size_t n) {
  points.reserve(n);
  if (has_line()) line.reserve(n);
  if (has_beam()) beam.reserve(n);
  if (has_range()) range_m.reserve(n);
  if (has_returned()) returned.reserve(n);
  if (has_intensity()) intensity.reserve(n);
}

namespace {
template <class T>
void append_field(std::vector<T>& a, const std::vector<T>& b, bool a_was_empty_cloud) {
  if (a_was_empty_cloud) {
    a = b;
  } else if (!a.empty() && !b.empty()) {
    a.insert(a.end(), b.begin(), b.end());
  } else {
    a.clear();
  }
}
}  // namespace

PointCloud PointCloud::select(const std::function<bool(std::size_t)>& keep) const {
  PointCloud out;
  for (std::size_t i = 0; i < size(); ++i) {
    if (!keep(i)) continue;
    out.points.push_back(points[i]);
    if (has_line()) out.line.push_back(line[i]);
    if (has_beam()) out.beam.push_back(beam[i]);
    if (has_range()) out.range_m.push_back(range_m[i]);
    if (has_returned()) out.returned.push_back(returned[i]);
    if (has_intensity()) out.intensity.push_back(intensity[i]);
  }
  return out;
}

void PointCloud::append(const PointCloud& other) {
  const bool was_empty = points.empty();
  if (other.empty()) return;
  append_field(line, other.line, was_empty);
  append_field(beam, other.beam, was_empty);
  append_field(range_m, other.range_m, was_empty);
  append_field(returned, other.returned, was_empty);
  append_field(intensity, other.intensity, was_empty);
  points.insert(points.end(), other.points.begin(), other.points.end());
}

void PointCloud::transform(const Iso3& T) {
  const Eigen::Isometry3f Tf = T.cast<float>();
  for (auto& p : points) p = Tf * p;
}

void PointCloud::validate(const std::string& name, bool allow_nan_points) const {
  const std::size_t n = points.size();
  auto check = [&](std::size_t s, const char* field) {
    if (s != 0 && s != n)
      throw Error(name, std::string("field '") + field + "' has " + std::to_string(s) +
                            " values for " + std::to_string(n) + " points");
  };
  check(line.size(), "line");
  check(beam.size(), "beam");
  check(range_m.size(), "range");
  check(returned.size(), "returned");
  check(intensity.size(), "intensity");
  for (std::size_t i = 0; i < n; ++i)
    if (!points[i].allFinite() && !(allow_nan_points && points[i].array().isNaN().all()))
      throw Error(name, "point " + std::to_string(i) + " has a non-finite coordinate");
}

CloudVisitor visit_each(const std::vector<PointCloud>& clouds) {
  return [&clouds](const std::function<void(const PointCloud&)>& fn) {
    for (const auto& c : clouds) fn(c);
  };
}

}  // namespace gridnbv
