// gridnbv grid: the attributed navigation grid (Sec. II) from recorded clouds, e.g. a real robot's.
#include <fstream>
#include <sstream>

#include "common.hpp"
#include "grid_job.hpp"
#include "gridnbv/core/error.hpp"
#include "gridnbv/io/cloud_io.hpp"
#include "gridnbv/io/poses_file.hpp"

namespace gridnbv::cli {

void register_grid(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "grid",
      "build the navigation grid from recorded clouds and write its layers, PNG and ROS map");
  auto clouds = std::make_shared<std::vector<std::string>>();
  auto poses = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto config = std::make_shared<std::string>();
  cmd->add_option("--cloud", *clouds,
                  "point clouds (.ply, .pcd), in the world frame unless --poses")
      ->required();
  cmd->add_option("--poses", *poses, "CSV, one row per cloud: x,y,z,roll_deg,pitch_deg,yaw_deg");
  cmd->add_option("--out", *out, "output folder")->required();
  cmd->add_option("--config", *config, "YAML config file");
  cmd->callback([=] {
    const Config c = config->empty() ? Config{} : load_config(*config);
    std::vector<Iso3> T;
    if (!poses->empty()) {
      T = read_poses_csv(*poses);
      if (T.size() != clouds->size())
        throw Error(*poses, std::to_string(T.size()) + " poses for " +
                                std::to_string(clouds->size()) + " clouds");
    }
    std::vector<PointCloud> world;
    for (std::size_t i = 0; i < clouds->size(); ++i) {
      PointCloud pc = read_cloud((*clouds)[i]).cloud;
      if (!T.empty()) pc.transform(T[i]);
      world.push_back(std::move(pc));
    }
    write_grid_products(world, c, *out);
  });
}

}  // namespace gridnbv::cli
