// gridnbv demo: the main job on the built-in default world. Until exploration lands it does the
// first stage of the strategy (Sec. IV): a FastRoomScan of builtin:lab from its start (n images
// 360/n degrees apart), the grid of it, its doors and the room/floor decision.
#include <filesystem>
#include <numbers>

#include "common.hpp"
#include "gridnbv/core/error.hpp"
#include "gridnbv/io/cloud_io.hpp"
#include "gridnbv/io/mesh_io.hpp"
#include "gridnbv/sensor/rosi.hpp"
#include "grid_job.hpp"
#include "scan_job.hpp"

namespace gridnbv::cli {

void register_demo(CLI::App& app) {
  auto* cmd = app.add_subcommand("demo", "run the main job on builtin:lab and write its results");
  auto o = std::make_shared<CommonOptions>();
  auto out = std::make_shared<std::string>("out/demo");
  auto world = std::make_shared<std::string>("builtin:lab");
  auto n = std::make_shared<int>(4);
  cmd->add_option("--out", *out, "output folder")->capture_default_str();
  cmd->add_option("--world", *world, "world")->capture_default_str();
  cmd->add_option("--images", *n, "depth images of the FastRoomScan")->capture_default_str()->check(CLI::Range(1, 36));
  add_world_options(*cmd, *o);
  cmd->callback([=] {
    std::error_code ec;
    std::filesystem::create_directories(*out, ec);
    if (ec) throw Error(*out, "cannot create folder: " + ec.message());
    const Config c = make_config(*o);
    const World w = load_world_for_cli(*world, c);
    if (!w.start) throw Error(*world, "the world has no start pose");
    const RayCaster rc(w.mesh);
    const RosiScanner sc(c.scanner);
    std::vector<PointCloud> clouds;
    PointCloud all;
    for (int k = 0; k < *n; ++k) {
      Pose2 p = *w.start;
      p.yaw += 2 * std::numbers::pi * k / *n;
      clouds.push_back(sc.scan(rc, sc.sensor_pose(p, w.floor_z_m), static_cast<std::uint64_t>(k + 1)).world_cloud());
      all.append(clouds.back());
    }
    write_cloud(*out + "/scans.ply", all);
    write_mesh(*out + "/world.ply", w.mesh);
    write_grid_products(clouds, c, *out);
    std::printf("wrote %s/: scans.ply world.ply grid.png grid.gnbv grid.json map.pgm map.yaml\n", out->c_str());
  });
}

}  // namespace gridnbv::cli
