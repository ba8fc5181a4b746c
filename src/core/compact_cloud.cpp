#include "gridnbv/core/compact_cloud.hpp"

#include <algorithm>
#include <cmath>

#include "gridnbv/core/error.hpp"

namespace gridnbv {

CompactCloud::CompactCloud(const PointCloud& cloud) {
  float extent = 0.0f;
  std::size_t n = 0;
  for (std::size_t i = 0; i < cloud.size(); ++i)
    if (cloud.is_return(i)) {
      if (!cloud.points[i].allFinite()) throw Error("cloud", "a point is not finite");
      extent = std::max(extent, cloud.points[i].cwiseAbs().maxCoeff());
      ++n;
    }
  // The step: the farthest coordinate at 32767 steps (a power of two: exact to scale back).
  step_m_ = extent > 0 ? std::exp2(std::ceil(std::log2(extent / 32767.0f))) : 1.0f;
  const float inv = 1.0f / step_m_;
  const bool structured = cloud.has_line() && cloud.has_beam();
  if (structured)
    for (std::size_t i = 0; i < cloud.size(); ++i)
      lines_ = std::max<int>(lines_, cloud.line[i] + 1),
      beams_ = std::max<int>(beams_, cloud.beam[i] + 1);
  xyz_.reserve(3 * n);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (!cloud.is_return(i)) continue;
    for (int a = 0; a < 3; ++a)
      xyz_.push_back(static_cast<std::int16_t>(std::lround(cloud.points[i][a] * inv)));
  }
  if (structured) store_pixels(cloud, n);
}

void CompactCloud::store_pixels(const PointCloud& cloud, std::size_t n) {
  const auto pixel = [&](std::size_t i) {
    return static_cast<std::uint32_t>(cloud.line[i]) * static_cast<std::uint32_t>(beams_) +
           cloud.beam[i];
  };
  std::size_t runs = 0;
  std::uint32_t next = 0, length = 0;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (!cloud.is_return(i)) continue;
    const std::uint32_t p = pixel(i);
    if (length == 0 || p != next || length == 0xffff) ++runs, length = 0;
    next = p + 1, ++length;
  }
  // 6 bytes a run against 4 a return.
  if (runs * 6 > n * 4) {
    line_.reserve(n), beam_.reserve(n);
    for (std::size_t i = 0; i < cloud.size(); ++i)
      if (cloud.is_return(i)) line_.push_back(cloud.line[i]), beam_.push_back(cloud.beam[i]);
    return;
  }
  run_start_.reserve(runs), run_length_.reserve(runs);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (!cloud.is_return(i)) continue;
    const std::uint32_t p = pixel(i);
    if (run_length_.empty() || p != run_start_.back() + run_length_.back() ||
        run_length_.back() == 0xffff)
      run_start_.push_back(p), run_length_.push_back(0);
    ++run_length_.back();
  }
}

std::size_t CompactCloud::bytes() const {
  return xyz_.capacity() * sizeof(std::int16_t) + run_start_.capacity() * sizeof(std::uint32_t) +
         (run_length_.capacity() + line_.capacity() + beam_.capacity()) * sizeof(std::uint16_t);
}

PointCloud CompactCloud::decode() const {
  PointCloud out = decode_points(Iso3::Identity());
  if (has_structure()) {
    if (run_start_.empty() && !xyz_.empty()) {
      out.line = line_;
      out.beam = beam_;
    } else {
      out.line.reserve(out.size()), out.beam.reserve(out.size());
      const auto beams = static_cast<std::uint32_t>(beams_);
      for (std::size_t r = 0; r < run_start_.size(); ++r)
        for (std::uint32_t p = run_start_[r]; p < run_start_[r] + run_length_[r]; ++p)
          out.line.push_back(static_cast<std::uint16_t>(p / beams)),
              out.beam.push_back(static_cast<std::uint16_t>(p % beams));
    }
    out.range_m.resize(out.size());
    for (std::size_t i = 0; i < out.size(); ++i) out.range_m[i] = out.points[i].norm();
  }
  return out;
}

PointCloud CompactCloud::decode_points(const Iso3& T) const {
  PointCloud out;
  out.points.resize(size());
  const Eigen::Isometry3f Tf = T.cast<float>();
  for (std::size_t i = 0; i < out.points.size(); ++i)
    out.points[i] = Tf * (Vec3f(xyz_[3 * i], xyz_[3 * i + 1], xyz_[3 * i + 2]) * step_m_);
  return out;
}

}  // namespace gridnbv
