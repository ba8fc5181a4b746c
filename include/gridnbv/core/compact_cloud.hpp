#pragma once
// A depth image's returns stored for later (map rebuilds, registration references, the model):
// coordinates as 16-bit integers on a per-image step (0.25 mm for a RoSi's 8 m), with the line
// and beam of each return where the image has them: as runs of consecutive pixels (a depth image
// in pixel order has a run per gap of no-returns), or per return where the order has no runs.
// About 6 bytes a return instead of 12 (or 21 with line, beam and range as floats).
#include <cstdint>
#include <vector>

#include "gridnbv/core/point_cloud.hpp"

namespace gridnbv {

class CompactCloud {
 public:
  CompactCloud() = default;
  // The returns of `cloud` (its no-returns are left out); line and beam kept if it has both.
  explicit CompactCloud(const PointCloud& cloud);

  std::size_t size() const { return xyz_.size() / 3; }
  bool empty() const { return xyz_.empty(); }
  bool has_structure() const { return lines_ > 0; }
  // The image's size over all its pixels, no-returns included (0 without structure): its
  // returns alone may miss the last lines or beams.
  int image_lines() const { return lines_; }
  int image_beams() const { return beams_; }
  // The largest coordinate error of the stored points: half a step.
  float max_error_m() const { return 0.5f * step_m_; }
  std::size_t bytes() const;

  // The stored points (and line, beam and range where kept), every one a return.
  PointCloud decode() const;
  // The points only, mapped by T.
  PointCloud decode_points(const Iso3& T) const;

 private:
  void store_pixels(const PointCloud& cloud, std::size_t returns);

  float step_m_ = 0.0f;
  int lines_ = 0, beams_ = 0;
  std::vector<std::int16_t> xyz_;
  // Pixel p = line * image_beams() + beam: runs of returns on consecutive pixels (start, length),
  // or, where runs would take more room, every return's line and beam.
  std::vector<std::uint32_t> run_start_;
  std::vector<std::uint16_t> run_length_;
  std::vector<std::uint16_t> line_, beam_;
};

}  // namespace gridnbv
