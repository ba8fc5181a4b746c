#pragma once
#include <cstdint>
#include <vector>

#include "gridnbv/core/depth_image.hpp"
#include "gridnbv/world/ray_caster.hpp"

namespace gridnbv {

// The RoSi scanner (Sec. I): a 2D laser scanner (a SICK LMS200: 180 deg at 0.5 deg) rotating about
// its optical axis, which points along the robot's heading. Line i is the scan plane rotated by
// i * 180 deg / lines about the heading axis; beam j lies at -fov/2 + j * fov / beams in that
// plane. All lines share the heading direction, so the image is densest there.
struct RosiSettings {
  int lines = 180;                    // rotation steps over half a turn
  int beams_per_line = 360;           // beams over the 2D scanner's field of view
  double fov_deg = 180.0;             // the 2D scanner's field of view
  double max_range_m = 8.0;           // beyond it: a no-return
  double min_range_m = 0.05;          // closer returns are dropped (no-return)
  double range_noise_sigma_m = 0.01;  // Gaussian range noise
  double scan_duration_s = 5.0;       // time for one depth image
  // Mounting of the sensor on the robot base (base frame: x forward, z up, origin on the floor).
  double mount_x_m = 0.0;
  double mount_y_m = 0.0;
  double mount_z_m = 0.8;
  double mount_roll_deg = 0.0;
  double mount_pitch_deg = 0.0;
  double mount_yaw_deg = 0.0;

  // Throws Error("scanner", ...) for impossible values.
  void validate() const;
  Iso3 T_base_sensor() const;
  std::size_t num_beams() const { return static_cast<std::size_t>(lines) * beams_per_line; }
};

class RosiScanner {
 public:
  explicit RosiScanner(const RosiSettings& s = {});
  const RosiSettings& settings() const { return s_; }
  // Unit beam directions in the sensor frame, index line * beams + beam.
  const std::vector<Vec3f>& directions() const { return dirs_; }

  // One depth image of `world` from T_world_sensor. `seed` drives the range noise: the same seed
  // and pose give the same image. The image's T_world_sensor is the true pose; callers replace it
  // with their estimate.
  DepthImage scan(const RayCaster& world, const Iso3& T_world_sensor, std::uint64_t seed,
                  double stamp_s = 0.0) const;
  // The same into `out`, reusing its buffers (and per-thread scratch): a loop taking image after
  // image allocates nothing after the first (fresh pages cost more than the rays on some VMs).
  void scan_into(DepthImage& out, const RayCaster& world, const Iso3& T_world_sensor,
                 std::uint64_t seed, double stamp_s = 0.0) const;
  // The sensor pose of a robot standing at `base` on a floor at height floor_z.
  Iso3 sensor_pose(const Pose2& base, double floor_z = 0.0) const;

 private:
  RosiSettings s_;
  std::vector<Vec3f> dirs_;
  std::vector<std::uint16_t> line_, beam_;
};

}  // namespace gridnbv
