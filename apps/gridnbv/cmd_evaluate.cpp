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

struct EvaluateOptions {
  CommonOptions common;
  std::string model, world, offsets, axis = "x", out = "out/evaluate";
  std::optional<double> resolution;
  bool json = false;
};

struct Evaluation {
  std::string world_name;
  std::size_t raw_points = 0;
  PointCloud model;  // what was evaluated: merged, or the returns as given
  bool as_given = false;
  ModelErrorResult error;
  std::vector<double> offsets;
  std::vector<ErrorStats> shifted;  // per offset
};

// The config with --resolution applied (0: evaluate every point as given).
Config evaluation_config(const EvaluateOptions& o, bool& as_given) {
  Config c = make_config(o.common);
  as_given = o.resolution && *o.resolution == 0.0;
  if (o.resolution && !as_given) {
    c.evaluation.merge_resolution_m = *o.resolution;
    try {
      c.validate();
    } catch (const Error& e) {
      throw Error("--resolution", e.what());
    }
  }
  return c;
}

Evaluation evaluate(const EvaluateOptions& o, const Config& c, bool as_given) {
  Evaluation e;
  e.as_given = as_given;
  e.offsets = o.offsets.empty() ? std::vector<double>{} : parse_offsets(o.offsets);
  const World w = load_world_for_cli(o.world, c);
  e.world_name = w.name;
  CloudReadResult in = read_cloud(o.model);
  in.cloud.validate(o.model);
  if (in.cloud.empty()) throw Error(o.model, "the model has no points");
  e.raw_points = in.cloud.size();
  if (as_given) {
    for (std::size_t i = 0; i < in.cloud.size(); ++i)
      if (in.cloud.is_return(i)) e.model.points.push_back(in.cloud.points[i]);
  } else {
    try {
      e.model = merge_model({in.cloud}, c.evaluation.merge_resolution_m);
    } catch (const Error& err) {
      throw Error(o.model, err.what());  // the stage's error, with the file it came from
    }
  }
  const SurfaceDistance surface(w.mesh);
  e.error = evaluate_model(e.model, w, surface, c.evaluation, o.model);
  const int axis = o.axis == "x" ? 0 : o.axis == "y" ? 1 : 2;
  e.shifted = shifted_errors(e.model, surface, e.offsets, axis, c.evaluation);
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(o.out, ec);
  if (ec) throw Error(o.out, "cannot create folder: " + ec.message());
  write_png((fs::path(o.out) / "histogram.png").string(),
            render_error_histogram(e.error.distances, e.error.all, c.evaluation));
  ImageRgb top;
  try {
    top = render_error_top_view(e.model, e.error.distances, w, c.evaluation, &e.error.all);
  } catch (const Error& err) {
    throw Error(o.model, err.what());
  }
  write_png((fs::path(o.out) / "error_top.png").string(), top);
  return e;
}

nlohmann::json evaluation_json(const EvaluateOptions& o, const Evaluation& e, const Config& c) {
  nlohmann::json j = model_error_json(e.error, c.evaluation);
  j["model"] = o.model;
  j["world"] = o.world;
  j["model_points"] = e.raw_points;
  if (e.offsets.empty()) return j;
  j["offset_axis"] = o.axis;
  j["offsets"] = nlohmann::json::array();
  for (std::size_t i = 0; i < e.offsets.size(); ++i) {
    nlohmann::json row = error_stats_json(e.shifted[i]);
    row["offset_m"] = e.offsets[i];
    j["offsets"].push_back(row);
  }
  return j;
}

void print_evaluation(const EvaluateOptions& o, const Evaluation& e, const Config& c) {
  const auto& a = e.error.all;
  std::printf("%s against %s: %zu points (%zu merged at %g m)\n", o.model.c_str(),
              e.world_name.c_str(), e.raw_points, e.model.size(),
              e.as_given ? 0.0 : c.evaluation.merge_resolution_m);
  std::printf(
      "mean %.2f cm, std %.2f cm, rms %.2f cm, median %.2f cm, p95 |d| %.2f cm, within %g cm "
      "%.1f%%\n",
      100 * a.mean_m, 100 * a.std_m, 100 * a.rms_m, 100 * a.median_m, 100 * a.p95_m,
      100 * c.evaluation.within_m, 100 * a.within_share);
  if (!e.error.regions.empty()) {
    std::printf("%-24s %9s %9s %9s %9s\n", "region", "points", "mean cm", "std cm", "p95 cm");
    for (const auto& g : e.error.regions)
      std::printf("%-24s %9zu %9.2f %9.2f %9.2f\n", g.name.c_str(), g.stats.points,
                  100 * g.stats.mean_m, 100 * g.stats.std_m, 100 * g.stats.p95_m);
  }
  if (e.offsets.empty()) return;
  std::printf("%-12s %10s %14s\n", ("offset (" + o.axis + ")").c_str(), "mean [cm]",
              "deviation [cm]");
  for (std::size_t i = 0; i < e.offsets.size(); ++i)
    std::printf("%9.0f cm %10.2f %14.2f\n", 100 * e.offsets[i], 100 * e.shifted[i].mean_m,
                100 * e.shifted[i].std_m);
}

}  // namespace

void register_evaluate(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "evaluate",
      "a model against the world's ground truth: signed point-to-surface error (Sec. V-A)");
  auto o = std::make_shared<EvaluateOptions>();
  cmd->add_option("--model", o->model, "the model: a PLY or PCD file of world-frame points")
      ->required();
  cmd->add_option("--world", o->world,
                  "the ground truth: builtin:lab, builtin:clinic, or a world file")
      ->required();
  cmd->add_option("--offsets", o->offsets,
                  "Table I: shift the model by each offset in metres, one row each");
  cmd->add_option("--offset-axis", o->axis, "axis of the --offsets shift: x, y or z")
      ->capture_default_str();
  cmd->add_option("--resolution", o->resolution,
                  "merge to this point resolution in metres (0: evaluate every point as given; "
                  "default: evaluation.merge_resolution_m)");
  cmd->add_option("--out", o->out, "folder for histogram.png and error_top.png")
      ->capture_default_str();
  cmd->add_flag("--json", o->json, "print the figures as JSON");
  add_world_options(*cmd, o->common);
  cmd->callback([o] {
    if (o->axis != "x" && o->axis != "y" && o->axis != "z")
      throw Error("--offset-axis", "'" + o->axis + "' is not x, y or z");
    bool as_given = false;
    const Config c = evaluation_config(*o, as_given);
    const Evaluation e = evaluate(*o, c, as_given);
    if (o->json)
      std::printf("%s\n", evaluation_json(*o, e, c).dump(2).c_str());
    else
      print_evaluation(*o, e, c);
  });
}

}  // namespace gridnbv::cli
