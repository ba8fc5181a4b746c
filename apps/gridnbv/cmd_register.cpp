// gridnbv register: one ICP registration of two point clouds (Sec. I), as JSON: the transform
// T_target_source, whether it converged and was accepted, and why not.
#include <cstdio>
#include <nlohmann/json.hpp>

#include "common.hpp"
#include "gridnbv/core/error.hpp"
#include "gridnbv/io/cloud_io.hpp"
#include "gridnbv/io/poses_file.hpp"
#include "gridnbv/registration/icp.hpp"

namespace gridnbv::cli {

namespace {

// "x,y,z,yaw_deg" (or x,y,z,roll_deg,pitch_deg,yaw_deg) -> T.
Iso3 parse_init(const std::string& text) {
  const std::vector<double> v = parse_numbers(text, "--init", "x,y,z,yaw_deg");
  if (v.size() == 4) return iso3_from_xyzrpy(v[0], v[1], v[2], 0, 0, deg2rad(v[3]));
  if (v.size() == 6)
    return iso3_from_xyzrpy(v[0], v[1], v[2], deg2rad(v[3]), deg2rad(v[4]), deg2rad(v[5]));
  throw Error("--init", "'" + text + "' is not x,y,z,yaw_deg or x,y,z,roll_deg,pitch_deg,yaw_deg");
}

}  // namespace

void register_register(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "register", "register a source cloud to a target cloud by ICP (Sec. I); prints JSON");
  auto source = std::make_shared<std::string>();
  auto target = std::make_shared<std::string>();
  auto init = std::make_shared<std::string>();
  auto config = std::make_shared<std::string>();
  auto method = std::make_shared<std::string>();
  auto poses_out = std::make_shared<std::string>();
  cmd->add_option("--source", *source, "the cloud to move (PLY or PCD, compressed PCD included)")
      ->required();
  cmd->add_option("--target", *target, "the reference cloud")->required();
  cmd->add_option(
      "--init", *init,
      "initial T_target_source: x,y,z,yaw_deg (or x,y,z,roll,pitch,yaw in deg); default identity");
  cmd->add_option("--method", *method,
                  "point_to_plane or point_to_point (default: registration.method)");
  cmd->add_option("--config", *config, "YAML config file (its registration section is used)");
  cmd->add_option("--poses-out", *poses_out,
                  "write a poses file (x,y,z,roll_deg,pitch_deg,yaw_deg) for `grid --cloud TARGET "
                  "SOURCE --poses`: the target at the origin, then T_target_source");
  cmd->callback([=] {
    Config c = config->empty() ? Config{} : load_config(*config);
    if (!method->empty()) {
      const auto m = parse_enum<IcpMethod>(*method);
      if (!m)
        throw Error("--method", "must be " + enum_choices<IcpMethod>() + ", got '" + *method + "'");
      c.registration.icp.method = *m;
    }
    const Iso3 T0 = init->empty() ? Iso3::Identity() : parse_init(*init);
    CloudReadResult src = read_cloud(*source), dst = read_cloud(*target);
    src.cloud.validate(*source);
    dst.cloud.validate(*target);
    if (src.cloud.empty()) throw Error(*source, "the cloud has no points");
    if (dst.cloud.empty()) throw Error(*target, "the cloud has no points");
    const IcpSettings& s = c.registration.icp;
    const ScanFeatures fs(src.cloud, s, ScanFeatures::Role::kSource),
        ft(dst.cloud, s, ScanFeatures::Role::kTarget);
    const IcpResult r = register_scans(fs, ft, T0, s);
    nlohmann::json j;
    j["source"] = *source;
    j["target"] = *target;
    j["method"] = to_string(s.method);
    j["T_target_source"] = nlohmann::json::array();
    for (int row = 0; row < 4; ++row)
      j["T_target_source"].push_back({r.T_target_source(row, 0), r.T_target_source(row, 1),
                                      r.T_target_source(row, 2), r.T_target_source(row, 3)});
    const Vec3 t = r.T_target_source.translation();
    const Vec3 rpy = rpy_of(r.T_target_source.linear());  // the poses file's order and convention
    j["translation_m"] = {t.x(), t.y(), t.z()};
    j["roll_pitch_yaw_deg"] = {rad2deg(rpy[0]), rad2deg(rpy[1]), rad2deg(rpy[2])};
    j["converged"] = r.converged;
    j["accepted"] = r.accepted;
    j["failure"] = r.failure;
    j["iterations"] = r.iterations;
    j["inliers"] = r.inliers;
    j["overlap"] = r.overlap;
    j["rms_m"] = r.rms_m;
    j["constraint"] = r.constraint;
    j["weak_directions"] = r.weak_directions;
    j["points"] = {{"source", src.cloud.size()},
                   {"target", dst.cloud.size()},
                   {"source_sample", fs.sample().size()},
                   {"source_silhouettes", fs.silhouettes().size()},
                   {"target_thinned", ft.points().size()}};
    j["information"] = nlohmann::json::array();
    for (int row = 0; row < 6; ++row) {
      nlohmann::json rr = nlohmann::json::array();
      for (int col = 0; col < 6; ++col) rr.push_back(r.information(row, col));
      j["information"].push_back(rr);
    }
    if (!poses_out->empty()) {
      write_poses_csv(*poses_out, {Iso3::Identity(), r.T_target_source});
      j["poses_out"] = *poses_out;
    }
    std::printf("%s\n", j.dump(2).c_str());
  });
}

}  // namespace gridnbv::cli
