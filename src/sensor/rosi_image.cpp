#include "gridnbv/sensor/rosi_image.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include "gridnbv/core/error.hpp"

namespace gridnbv {

namespace {

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

// The RoSi beam nearest to a direction (Sec. I): line i is the scan plane rotated by
// i * pi / lines about x, beam j at -fov/2 + j * fov / beams within it. Returns false outside the
// field of view.
bool nearest_beam(const Vec3f& p, const RosiSettings& s, int& line, int& beam) {
  const double ryz = std::hypot(p.y(), p.z());
  double phi = std::atan2(p.z(), p.y());
  double alpha = std::atan2(ryz, p.x());
  if (phi < 0) phi += std::numbers::pi, alpha = -alpha;  // the same plane, the other half
  line = static_cast<int>(std::lround(phi * s.lines / std::numbers::pi));
  if (line >= s.lines) line -= s.lines, alpha = -alpha;  // phi = pi is line 0 mirrored
  const double fov = s.fov_deg * std::numbers::pi / 180.0;
  beam = static_cast<int>(std::lround((alpha + 0.5 * fov) * s.beams_per_line / fov));
  return beam >= 0 && beam < s.beams_per_line;
}

Vec3f beam_direction(int i, int j, const RosiSettings& s) {
  const double phi = std::numbers::pi * i / s.lines;
  const double fov = s.fov_deg * std::numbers::pi / 180.0;
  const double alpha = -0.5 * fov + fov * j / s.beams_per_line;
  return Vec3(std::cos(alpha), std::sin(alpha) * std::cos(phi), std::sin(alpha) * std::sin(phi))
      .cast<float>();
}

// For every beam, the index of the cloud's point taken for it (kNone: no point).
std::vector<std::uint32_t> assign_points(const PointCloud& c, const RosiSettings& s,
                                         const std::string& name) {
  std::vector<std::uint32_t> taken(s.num_beams(), kNone);
  const bool fields = c.has_line() && c.has_beam();
  for (std::size_t k = 0; k < c.size(); ++k) {
    const Vec3f& p = c.points[k];
    const float r = p.norm();
    if (!p.allFinite() || !c.is_return(k) || r < s.min_range_m || r > s.max_range_m) continue;
    int line = 0, beam = 0;
    if (fields) {
      line = c.line[k], beam = c.beam[k];
      if (line >= s.lines || beam >= s.beams_per_line)
        throw Error(name, "point " + std::to_string(k) + " has line " + std::to_string(line) +
                              " and beam " + std::to_string(beam) + ", beyond the scanner's " +
                              std::to_string(s.lines) + " x " + std::to_string(s.beams_per_line) +
                              " (scanner.lines, scanner.beams_per_line)");
    } else if (!nearest_beam(p, s, line, beam)) {
      continue;
    }
    std::uint32_t& t = taken[static_cast<std::size_t>(line) * s.beams_per_line + beam];
    if (t == kNone || r < c.points[t].norm()) t = static_cast<std::uint32_t>(k);
  }
  return taken;
}

}  // namespace

DepthImage rosi_image_from_cloud(const PointCloud& c, const RosiSettings& s,
                                 const std::string& name) {
  s.validate();
  c.validate(name, /*allow_nan_points=*/true);
  const std::vector<std::uint32_t> taken = assign_points(c, s, name);
  DepthImage img;
  img.lines = s.lines, img.beams = s.beams_per_line;
  img.max_range_m = s.max_range_m;
  img.duration_s = s.scan_duration_s;
  PointCloud& out = img.cloud;
  const std::size_t n = s.num_beams();
  out.points.resize(n), out.line.resize(n), out.beam.resize(n);
  out.range_m.resize(n), out.returned.resize(n);
  if (c.has_intensity()) out.intensity.assign(n, 0.0f);
  const float max_r = static_cast<float>(s.max_range_m);
  for (int i = 0; i < s.lines; ++i)
    for (int j = 0; j < s.beams_per_line; ++j) {
      const std::size_t k = img.index(i, j);
      out.line[k] = static_cast<std::uint16_t>(i), out.beam[k] = static_cast<std::uint16_t>(j);
      const std::uint32_t t = taken[k];
      const bool ret = t != kNone;
      const float r = ret ? c.points[t].norm() : max_r;
      out.returned[k] = ret ? 1 : 0;
      out.range_m[k] = r;
      out.points[k] = ret ? c.points[t] : Vec3f(beam_direction(i, j, s) * max_r);
      if (ret && c.has_intensity()) out.intensity[k] = c.intensity[t];
    }
  return img;
}

}  // namespace gridnbv
