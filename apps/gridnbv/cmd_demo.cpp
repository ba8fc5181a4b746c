// gridnbv demo: the main job on the built-in default world. Until exploration lands it scans
// builtin:lab from its start and writes the cloud, the world mesh and a top view.
#include <filesystem>

#include "common.hpp"
#include "gridnbv/core/error.hpp"
#include "gridnbv/io/mesh_io.hpp"
#include "scan_job.hpp"

namespace gridnbv::cli {

void register_demo(CLI::App& app) {
  auto* cmd = app.add_subcommand("demo", "run the main job on builtin:lab and write its results");
  auto o = std::make_shared<CommonOptions>();
  auto out = std::make_shared<std::string>("out/demo");
  auto world = std::make_shared<std::string>("builtin:lab");
  cmd->add_option("--out", *out, "output folder")->capture_default_str();
  cmd->add_option("--world", *world, "world")->capture_default_str();
  add_world_options(*cmd, *o);
  cmd->callback([=] {
    std::error_code ec;
    std::filesystem::create_directories(*out, ec);
    if (ec) throw Error(*out, "cannot create folder: " + ec.message());
    const Config c = make_config(*o);
    ScanJob job;
    job.world = *world;
    job.out = *out + "/scan.ply";
    job.top_view = *out + "/scan_top.png";
    run_scan_job(job, c);
    write_mesh(*out + "/world.ply", load_world_for_cli(*world, c).mesh);
    std::printf("wrote %s/scan.ply, %s/scan_top.png, %s/world.ply\n", out->c_str(), out->c_str(), out->c_str());
  });
}

}  // namespace gridnbv::cli
