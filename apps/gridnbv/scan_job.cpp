#include "scan_job.hpp"

#include <chrono>
#include <cstdio>

#include "common.hpp"
#include "gridnbv/core/error.hpp"
#include "gridnbv/io/cloud_io.hpp"
#include "gridnbv/io/png.hpp"
#include "gridnbv/render/top_view.hpp"
#include "gridnbv/sensor/rosi.hpp"
#include "gridnbv/world/ray_caster.hpp"

namespace gridnbv::cli {

DepthImage run_scan_job(const ScanJob& job, const Config& c) {
  const World w = load_world_for_cli(job.world, c);
  if (!job.pose && !w.start)
    throw Error(job.world, "the world has no start pose: give --pose x,y,yaw_deg");
  const Pose2 pose = job.pose ? *job.pose : *w.start;
  const RayCaster caster(w.mesh);
  const RosiScanner scanner(c.scanner);
  const auto t0 = std::chrono::steady_clock::now();
  DepthImage img = scanner.scan(caster, scanner.sensor_pose(pose, w.floor_z_m), job.seed);
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  if (!job.out.empty()) {
    // VIEWPOINT: where the sensor was in the frame of the written points.
    const CloudWriteOptions o{
        job.encoding, job.no_returns,
        job.world_frame ? std::optional<Iso3>(img.T_world_sensor) : std::nullopt};
    write_cloud(job.out, job.world_frame ? img.world_cloud() : img.cloud, o);
  }
  if (!job.top_view.empty()) {
    TopView tv(w.bounds(), 0.03);
    tv.draw_world(w);
    const double z_top = w.bounds().max.z();
    tv.draw_cloud(img.world_cloud(), w.floor_z_m, z_top - 0.3, z_top - 0.1);
    tv.draw_pose(pose, {220, 0, 0});
    write_png(job.top_view, tv.img);
  }
  std::printf(
      "scan of %s from (%.2f, %.2f, %.1f deg): %zu beams, %zu returns, %.1f%% no-returns, %.1f "
      "ms\n",
      w.name.c_str(), pose.x, pose.y, rad2deg(pose.yaw), img.cloud.size(),
      img.cloud.count_returns(), 100.0 * img.no_return_share(), ms);
  return img;
}

}  // namespace gridnbv::cli
