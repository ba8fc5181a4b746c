// gridnbv scan: one simulated RoSi depth image of a world.
#include "common.hpp"
#include "gridnbv/core/error.hpp"
#include "scan_job.hpp"

namespace gridnbv::cli {

void register_scan(CLI::App& app) {
  auto* cmd =
      app.add_subcommand("scan", "take one simulated RoSi depth image (64,800 beams) of a world");
  auto o = std::make_shared<CommonOptions>();
  auto job = std::make_shared<ScanJob>();
  auto pose = std::make_shared<std::string>();
  auto format = std::make_shared<std::string>();
  auto frame = std::make_shared<std::string>("world");
  auto no_returns = std::make_shared<std::string>("flag");
  cmd->add_option("--world", job->world, "builtin:lab, builtin:clinic, or a world file")
      ->capture_default_str();
  cmd->add_option("--pose", *pose, "robot pose x,y,yaw_deg (default: the world's start)");
  cmd->add_option("--out", job->out, "write the cloud: .ply or .pcd");
  cmd->add_option("--format", *format, "ascii, binary or binary_compressed (PCD)");
  cmd->add_option("--frame", *frame, "frame of the written points: world or sensor")
      ->capture_default_str();
  cmd->add_option("--no-returns", *no_returns,
                  "beams without a reflection: flag (a point at max range with returned = 0), nan "
                  "(PCL's invalid point) or drop")
      ->capture_default_str();
  cmd->add_option("--seed", job->seed, "range-noise seed")->capture_default_str();
  cmd->add_option("--top-view", job->top_view, "write a PNG top view of the scan");
  add_world_options(*cmd, *o);
  cmd->callback([=] {
    if (!pose->empty()) job->pose = parse_pose(*pose, "--pose");
    if (*frame != "world" && *frame != "sensor")
      throw Error("--frame", "must be world or sensor, got '" + *frame + "'");
    job->world_frame = *frame == "world";
    const auto nr = parse_enum<NoReturns>(*no_returns);
    if (!nr)
      throw Error("--no-returns",
                  "must be " + enum_choices<NoReturns>() + ", got '" + *no_returns + "'");
    job->no_returns = *nr;
    if (!format->empty()) {
      job->encoding = parse_enum<CloudEncoding>(*format);
      if (!job->encoding)
        throw Error("--format",
                    "must be " + enum_choices<CloudEncoding>() + ", got '" + *format + "'");
    }
    run_scan_job(*job, make_config(*o));
  });
}

}  // namespace gridnbv::cli
