// gridnbv grid: the attributed navigation grid (Sec. II) from recorded clouds, e.g. a real robot's.
#include <fstream>
#include <sstream>

#include "common.hpp"
#include "grid_job.hpp"
#include "gridnbv/core/error.hpp"
#include "gridnbv/io/cloud_io.hpp"

namespace gridnbv::cli {

namespace {

// One pose per cloud, in order: x,y,z,roll_deg,pitch_deg,yaw_deg (T_world_cloud). A first line
// that is not numbers is a header; '#' starts a comment.
std::vector<Iso3> read_poses(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error(path, "cannot open");
  std::vector<Iso3> poses;
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (const auto h = line.find('#'); h != std::string::npos) line.resize(h);
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::stringstream ss(line);
    std::string tok;
    std::vector<double> v;
    bool numbers = true;
    while (std::getline(ss, tok, ',')) {
      try {
        std::size_t used = 0;
        v.push_back(std::stod(tok, &used));
        if (tok.find_first_not_of(" \t\r", used) != std::string::npos || !std::isfinite(v.back()))
          numbers = false;
      } catch (const std::exception&) {
        numbers = false;
      }
    }
    if (!numbers && poses.empty() && n == 1) continue;  // header
    if (!numbers || v.size() != 6)
      throw Error(path,
                  "line " + std::to_string(n) + ": expected x,y,z,roll_deg,pitch_deg,yaw_deg");
    poses.push_back(
        iso3_from_xyzrpy(v[0], v[1], v[2], deg2rad(v[3]), deg2rad(v[4]), deg2rad(v[5])));
  }
  return poses;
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
      T = read_poses(*poses);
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
