#include "gridnbv/sensor/rosi.hpp"

#include <cmath>

#include "gridnbv/core/error.hpp"
#include "gridnbv/core/random.hpp"

namespace gridnbv {

void RosiSettings::validate() const {
  auto bad = [](const std::string& what) { throw Error("scanner", what); };
  if (lines < 1 || lines > 4096) bad("lines must lie in [1, 4096], got " + std::to_string(lines));
  if (beams_per_line < 1 || beams_per_line > 4096)
    bad("beams_per_line must lie in [1, 4096], got " + std::to_string(beams_per_line));
  if (!(fov_deg > 0 && fov_deg <= 360)) bad("fov_deg must lie in (0, 360]");
  if (!(max_range_m > 0) || !std::isfinite(max_range_m)) bad("max_range_m must be > 0 and finite");
  if (!(min_range_m >= 0 && min_range_m < max_range_m))
    bad("min_range_m must lie in [0, max_range_m)");
  if (!(range_noise_sigma_m >= 0) || !std::isfinite(range_noise_sigma_m))
    bad("range_noise_sigma_m must be >= 0");
  if (!(scan_duration_s >= 0) || !std::isfinite(scan_duration_s))
    bad("scan_duration_s must be >= 0");
  for (double v : {mount_x_m, mount_y_m, mount_z_m, mount_roll_deg, mount_pitch_deg, mount_yaw_deg})
    if (!std::isfinite(v)) bad("mount values must be finite");
}

Iso3 RosiSettings::T_base_sensor() const {
  return iso3_from_xyzrpy(mount_x_m, mount_y_m, mount_z_m, deg2rad(mount_roll_deg),
                          deg2rad(mount_pitch_deg), deg2rad(mount_yaw_deg));
}

RosiScanner::RosiScanner(const RosiSettings& s) : s_(s) {
  s_.validate();
  const std::size_t n = s_.num_beams();
  dirs_.resize(n);
  line_.resize(n);
  beam_.resize(n);
  const double fov = deg2rad(s_.fov_deg);
  for (int i = 0; i < s_.lines; ++i) {
    const double phi = std::numbers::pi * i / s_.lines;  // rotation about the heading axis
    for (int j = 0; j < s_.beams_per_line; ++j) {
      const double alpha = -0.5 * fov + fov * j / s_.beams_per_line;  // angle in the scan plane
      const std::size_t k = static_cast<std::size_t>(i) * s_.beams_per_line + j;
      dirs_[k] =
          Vec3(std::cos(alpha), std::sin(alpha) * std::cos(phi), std::sin(alpha) * std::sin(phi))
              .cast<float>();
      line_[k] = static_cast<std::uint16_t>(i);
      beam_[k] = static_cast<std::uint16_t>(j);
    }
  }
}

Iso3 RosiScanner::sensor_pose(const Pose2& base, double floor_z) const {
  return to_iso3(base, floor_z) * s_.T_base_sensor();
}

DepthImage RosiScanner::scan(const RayCaster& world, const Iso3& T_world_sensor, std::uint64_t seed,
                             double stamp_s) const {
  DepthImage img;
  scan_into(img, world, T_world_sensor, seed, stamp_s);
  return img;
}

void RosiScanner::scan_into(DepthImage& img, const RayCaster& world, const Iso3& T_world_sensor,
                            std::uint64_t seed, double stamp_s) const {
  const std::size_t n = dirs_.size();
  const Eigen::Matrix3f R = T_world_sensor.linear().cast<float>();
  const Vec3f origin = T_world_sensor.translation().cast<float>();
  thread_local std::vector<Vec3f> world_dirs;
  thread_local std::vector<float> t;
  world_dirs.resize(n);
  t.resize(n);
  for (std::size_t k = 0; k < n; ++k) world_dirs[k] = R * dirs_[k];
  const float max_r = static_cast<float>(s_.max_range_m);
  world.cast(origin, world_dirs.data(), n, max_r, t.data());

  img.lines = s_.lines;
  img.beams = s_.beams_per_line;
  img.T_world_sensor = T_world_sensor;
  img.stamp_s = stamp_s;
  img.duration_s = s_.scan_duration_s;
  img.max_range_m = s_.max_range_m;
  PointCloud& c = img.cloud;
  c.points.resize(n);
  c.range_m.resize(n);
  c.returned.resize(n);
  c.line = line_;
  c.beam = beam_;
  c.intensity.clear();
  Rng rng(seed);
  const double sigma = s_.range_noise_sigma_m;
  for (std::size_t k = 0; k < n; ++k) {
    float r = t[k];
    bool ret = std::isfinite(r);
    if (ret && sigma > 0) r += static_cast<float>(sigma * rng.normal());
    if (ret && (r < s_.min_range_m || r > max_r)) ret = false;
    if (!ret) r = max_r;
    c.points[k] = dirs_[k] * r;
    c.range_m[k] = r;
    c.returned[k] = ret ? 1 : 0;
  }
}

}  // namespace gridnbv
