// gridnbv grid: the attributed navigation grid (Sec. II) from recorded clouds, e.g. a real robot's.
#include <cmath>
#include <fstream>
#include <sstream>

#include "common.hpp"
#include "grid_job.hpp"
#include "gridnbv/core/error.hpp"
#include "gridnbv/grid/floor_level.hpp"
#include "gridnbv/io/cloud_io.hpp"
#include "gridnbv/io/poses_file.hpp"
#include "gridnbv/mapping/volumetric_map.hpp"
#ifdef GRIDNBV_HAVE_ROS
#include "gridnbv_ros/bag_clouds.hpp"
#endif

namespace gridnbv::cli {

namespace {

struct BagOptions {
  std::string path, topic, fixed_frame = "map";
  bool tf = false;
};

// Clouds (the fixed frame) and their sensors' poses from a rosbag (docs/ros.md).
std::vector<PointCloud> bag_clouds(const BagOptions& b, const Config& c,
                                   std::vector<Iso3>& T_world_sensor) {
#ifdef GRIDNBV_HAVE_ROS
  ros1::BagClouds r =
      ros1::read_bag_clouds(b.path, {b.topic, b.tf, b.fixed_frame, 100000}, c.scanner);
  std::printf("%s: %zu clouds on %s%s", b.path.c_str(), r.clouds.size(), b.topic.c_str(),
              b.tf ? (" taken into " + b.fixed_frame).c_str() : "");
  if (r.messages_without_tf > 0)
    std::printf(", %zu left out (no transform at their stamp)", r.messages_without_tf);
  std::printf("\n");
  T_world_sensor = std::move(r.T_fixed_sensor);
  return std::move(r.clouds);
#else
  (void)c, (void)T_world_sensor;
  throw Error(b.path, "this gridnbv was built without ROS 1: make deps installs it (docs/ros.md)");
#endif
}

}  // namespace

void register_grid(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "grid",
      "build the navigation grid from recorded clouds and write its layers, PNG and ROS map");
  auto clouds = std::make_shared<std::vector<std::string>>();
  auto poses = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto config = std::make_shared<std::string>();
  auto octomap = std::make_shared<std::string>();
  cmd->add_option("--cloud", *clouds,
                  "point clouds (.ply, .pcd, 3DTK .3d, libpointmatcher .csv), in the world frame "
                  "unless --poses or a 3DTK .frames/.pose beside them");
  auto bag = std::make_shared<BagOptions>();
  cmd->add_option("--bag", bag->path, "a rosbag whose --cloud-topic holds the clouds")
      ->excludes("--cloud");
  cmd->add_option("--cloud-topic", bag->topic, "with --bag: the sensor_msgs/PointCloud2 topic");
  cmd->add_flag("--tf", bag->tf,
                "with --bag: take each cloud into --fixed-frame by the bag's /tf and /tf_static");
  cmd->add_option("--fixed-frame", bag->fixed_frame, "with --bag --tf: the clouds' frame")
      ->capture_default_str();
  cmd->add_option("--poses", *poses,
                  "one pose T_world_cloud per cloud: CSV x,y,z,roll_deg,pitch_deg,yaw_deg, TUM, or "
                  "a libpointmatcher list (docs/point-cloud-io.md)");
  cmd->add_option("--out", *out, "output folder")->required();
  cmd->add_option("--config", *config, "YAML config file");
  cmd->add_option("--octomap", *octomap,
                  "also write an OctoMap .bt of the clouds' rays at volumetric.map.resolution_m, "
                  "up to volumetric.map.max_range_m (each cloud needs its sensor's origin: "
                  "--poses, a VIEWPOINT or a 3DTK pose)");
  cmd->callback([=] {
    const Config c = config->empty() ? Config{} : load_config(*config);
    if (clouds->empty() && bag->path.empty()) throw Error("grid", "give --cloud FILE... or --bag");
    if (!bag->path.empty() && !poses->empty())
      throw Error("--poses", "not with --bag: the bag's TF places the clouds (--tf)");
    if (!bag->path.empty() && bag->topic.empty())
      throw Error("--bag", "needs --cloud-topic, the sensor_msgs/PointCloud2 topic");
    std::vector<Iso3> T;
    if (!poses->empty()) {
      T = read_poses_file(*poses);
      if (T.size() != clouds->size())
        throw Error(*poses, std::to_string(T.size()) + " poses for " +
                                std::to_string(clouds->size()) + " clouds");
    }
    std::optional<VolumetricMap> volume;
    if (!octomap->empty()) volume.emplace(c.volumetric.map, c.grid.floor_z_m, 0.0);
    std::vector<PointCloud> world;
    if (!bag->path.empty()) {
      std::vector<Iso3> sensor;
      world = bag_clouds(*bag, c, sensor);
      for (std::size_t i = 0; volume && i < world.size(); ++i) {
        PointCloud local = world[i];
        local.transform(sensor[i].inverse());
        volume->insert(local, sensor[i]);
      }
    }
    for (std::size_t i = 0; i < clouds->size(); ++i) {
      const std::string& file = (*clouds)[i];
      CloudReadResult r = read_cloud(file);
      if (r.nan_points > 0)
        std::printf("%s: %zu NaN points (no-returns) left out\n", file.c_str(), r.nan_points);
      if (T.empty() && r.pose)
        std::printf("%s: pose from %s\n", file.c_str(), r.pose_source.c_str());
      const std::optional<Iso3> T_world_cloud = !T.empty() ? std::optional<Iso3>(T[i]) : r.pose;
      if (volume) {
        if (!T_world_cloud && !r.viewpoint)
          throw Error(file,
                      "--octomap needs the sensor's origin: give --poses, or a cloud with a "
                      "VIEWPOINT (PCD) or viewpoint comment (PLY)");
        // Rays from the sensor: its pose in the cloud's frame (the viewpoint), then the cloud's.
        const Iso3 V = r.viewpoint.value_or(Iso3::Identity());
        PointCloud sensor = r.cloud;
        sensor.transform(V.inverse());
        volume->insert(sensor, T_world_cloud.value_or(Iso3::Identity()) * V);
      }
      if (T_world_cloud) r.cloud.transform(*T_world_cloud);
      world.push_back(std::move(r.cloud));
    }
    if (const auto floor = estimate_floor_z(world);
        floor && std::abs(*floor - c.grid.floor_z_m) > 0.25)
      std::fprintf(stderr,
                   "warning: the clouds' floor appears at z = %.2f m, the grid's is at "
                   "grid.floor_z_m = %.2f m: give the sensor's height above the floor as the "
                   "poses' z, or set grid.floor_z_m (docs/point-cloud-io.md)\n",
                   *floor, c.grid.floor_z_m);
    write_grid_products(world, c, *out);
    if (volume) {
      volume->write_bt(*octomap);
      std::printf("octomap: %s, %zu leaves at %.2f m\n", octomap->c_str(), volume->leaf_count(),
                  volume->resolution_m());
    }
  });
}

}  // namespace gridnbv::cli
