// gridnbv evaluate: a model (registered points, world frame) against the world's ground-truth
// surface by signed point-to-triangle distances (Sec. V-A); --offsets repeats the paper's Table I.
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>

#include "common.hpp"
#include "gridnbv/core/error.hpp"
#include "gridnbv/eval/model_error.hpp"
#include "gridnbv/io/cloud_io.hpp"
#include "gridnbv/io/png.hpp"
#include "gridnbv/mission/report_json.hpp"
#include "gridnbv/render/error_images.hpp"

namespace gridnbv::cli {

namespace {

std::vector<double> parse_offsets(const std::string& text) {
  const std::vector<double> v =
      parse_numbers(text, "--offsets", "a list of offsets in metres (e.g. 0,0.03,0.09)");
  if (v.empty()) throw Error("--offsets", "no offsets given");
  for (double x : v)
    if (std::abs(x) > 100) throw Error("--offsets", "'" + text + "': offsets beyond 100 m");
  return v;
}

}  // namespace

void register_evaluate(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "evaluate",
      "a model against the world's ground truth: signed point-to-surface error (Sec. V-A)");
  auto o = std::make_shared<CommonOptions>();
  auto model = std::make_shared<std::string>();
  auto world = std::make_shared<std::string>();
  auto offsets = std::make_shared<std::string>();
  auto axis = std::make_shared<std::string>("x");
  auto out = std::make_shared<std::string>("out/evaluate");
  auto resolution = std::make_shared<std::optional<double>>();
  auto json = std::make_shared<bool>(false);
  cmd->add_option("--model", *model, "the model: a PLY or PCD file of world-frame points")
      ->required();
  cmd->add_option("--world", *world,
                  "the ground truth: builtin:lab, builtin:clinic, or a world file")
      ->required();
  cmd->add_option("--offsets", *offsets,
                  "Table I: shift the model by each offset in metres, one row each");
  cmd->add_option("--offset-axis", *axis, "axis of the --offsets shift: x, y or z")
      ->capture_default_str();
  cmd->add_option("--resolution", *resolution,
                  "merge to this point resolution in metres (0: evaluate every point as given; "
                  "default: evaluation.merge_resolution_m)");
  cmd->add_option("--out", *out, "folder for histogram.png and error_top.png")
      ->capture_default_str();
  cmd->add_flag("--json", *json, "print the figures as JSON");
  add_world_options(*cmd, *o);
  cmd->callback([=] {
    Config c = make_config(*o);
    if (*axis != "x" && *axis != "y" && *axis != "z")
      throw Error("--offset-axis", "'" + *axis + "' is not x, y or z");
    const bool as_given = resolution->has_value() && **resolution == 0.0;
    if (resolution->has_value() && !as_given) {
      c.evaluation.merge_resolution_m = **resolution;
      try {
        c.validate();
      } catch (const Error& e) {
        throw Error("--resolution", e.what());
      }
    }
    const std::vector<double> shifts =
        offsets->empty() ? std::vector<double>{} : parse_offsets(*offsets);
    const World w = load_world_for_cli(*world, c);
    CloudReadResult in = read_cloud(*model);
    in.cloud.validate(*model);
    if (in.cloud.empty()) throw Error(*model, "the model has no points");
    const std::size_t raw = in.cloud.size();
    PointCloud m;
    if (as_given) {
      for (std::size_t i = 0; i < in.cloud.size(); ++i)
        if (in.cloud.is_return(i)) m.points.push_back(in.cloud.points[i]);
    } else {
      m = merge_model({in.cloud}, c.evaluation.merge_resolution_m);
    }
    const SurfaceDistance surface(w.mesh);
    const ModelErrorResult r = evaluate_model(m, w, surface, c.evaluation, *model);

    namespace fs = std::filesystem;
    std::error_code ec;
    fs::create_directories(*out, ec);
    if (ec) throw Error(*out, "cannot create folder: " + ec.message());
    write_png((fs::path(*out) / "histogram.png").string(),
              render_error_histogram(r.distances, r.all, c.evaluation));
    write_png((fs::path(*out) / "error_top.png").string(),
              render_error_top_view(m, r.distances, w, c.evaluation));

    nlohmann::json j = model_error_json(r, c.evaluation);
    j["model"] = *model;
    j["world"] = *world;
    j["model_points"] = raw;
    if (!shifts.empty()) {
      const int k = *axis == "x" ? 0 : *axis == "y" ? 1 : 2;
      j["offset_axis"] = *axis;
      j["offsets"] = nlohmann::json::array();
      for (double off : shifts) {
        PointCloud sh = m;
        for (auto& p : sh.points) p[k] += static_cast<float>(off);
        const ErrorStats st = error_stats(surface.signed_distances(sh.points, c.evaluation.threads),
                                          c.evaluation.within_m);
        nlohmann::json row = error_stats_json(st);
        row["offset_m"] = off;
        j["offsets"].push_back(row);
      }
    }
    if (*json) {
      std::printf("%s\n", j.dump(2).c_str());
      return;
    }
    const auto& a = r.all;
    std::printf("%s against %s: %zu points (%zu merged at %g m)\n", model->c_str(), w.name.c_str(),
                raw, m.size(), as_given ? 0.0 : c.evaluation.merge_resolution_m);
    std::printf(
        "mean %.2f cm, std %.2f cm, rms %.2f cm, median %.2f cm, p95 |d| %.2f cm, within %g cm "
        "%.1f%%\n",
        100 * a.mean_m, 100 * a.std_m, 100 * a.rms_m, 100 * a.median_m, 100 * a.p95_m,
        100 * c.evaluation.within_m, 100 * a.within_share);
    if (!r.regions.empty()) {
      std::printf("%-24s %9s %9s %9s %9s\n", "region", "points", "mean cm", "std cm", "p95 cm");
      for (const auto& g : r.regions)
        std::printf("%-24s %9zu %9.2f %9.2f %9.2f\n", g.name.c_str(), g.stats.points,
                    100 * g.stats.mean_m, 100 * g.stats.std_m, 100 * g.stats.p95_m);
    }
    if (!shifts.empty()) {
      std::printf("%-12s %10s %14s\n", ("offset (" + *axis + ")").c_str(), "mean [cm]",
                  "deviation [cm]");
      for (const auto& row : j["offsets"])
        std::printf("%9.0f cm %10.2f %14.2f\n", 100 * row["offset_m"].get<double>(),
                    100 * row["mean_m"].get<double>(), 100 * row["std_m"].get<double>());
    }
    std::printf("-> %s/histogram.png, %s/error_top.png\n", out->c_str(), out->c_str());
  });
}

}  // namespace gridnbv::cli
