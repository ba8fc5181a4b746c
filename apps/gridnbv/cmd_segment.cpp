// gridnbv segment: rooms, corridors, halls and doors of a map (docs/segmentation.md).
#include <chrono>
#include <cstdio>
#include <filesystem>

#include "common.hpp"
#include "gridnbv/core/error.hpp"
#include "gridnbv/mission/segment_files.hpp"

namespace gridnbv::cli {

namespace {

struct SegmentArgs {
  std::string map, out, gt;
  SegmentInputOptions input;
  std::string config_file;
};

// --gt: the benchmark's ground-truth image, or a world (its room polygons).
std::vector<int> load_truth(const std::string& gt, const SegmentSource& src, const Config& c) {
  const std::string ext = std::filesystem::path(gt).extension().string();
  if (ext == ".yaml" || ext == ".yml" || gt.rfind("builtin:", 0) == 0) {
    const World w = load_world_for_cli(gt, c);
    if (w.rooms.empty()) throw Error(gt, "the world has no room polygons to compare with");
    return ground_truth_from_rooms(w.rooms, src);
  }
  return ground_truth_from_image(gt, src);
}

void run_segment(const SegmentArgs& a) {
  const Config c = a.config_file.empty() ? Config{} : load_config(a.config_file);
  const SegmentSource src = load_segment_source(a.map, a.input);
  std::vector<int> truth;
  if (!a.gt.empty()) truth = load_truth(a.gt, src, c);  // bad ground truth: before any output
  const auto t0 = std::chrono::steady_clock::now();
  const Segmentation seg = segment_free_space(src.map, c.segmentation);
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  int count[3] = {0, 0, 0};
  for (const auto& r : seg.regions) ++count[static_cast<int>(r.type)];
  nlohmann::json extra = {{"time_ms", ms}};
  std::printf("%s: %zu regions (%d rooms, %d corridors, %d halls), %zu doors, %.0f ms\n",
              a.map.c_str(), seg.regions.size(), count[0], count[1], count[2], seg.doors.size(),
              ms);
  if (!a.gt.empty()) {
    const SegmentationScore s = score_segmentation(seg.label, truth);
    extra["evaluation"] = {{"ground_truth", a.gt},
                           {"recall", s.recall},
                           {"precision", s.precision},
                           {"rooms", s.rooms},
                           {"segments", s.segments}};
    std::printf("against %s: recall %.1f %%, precision %.1f %% (%d rooms, %d segments)\n",
                a.gt.c_str(), 100.0 * s.recall, 100.0 * s.precision, s.rooms, s.segments);
  }
  write_segmentation(a.out, "segments", seg, src, extra);
  std::printf("wrote %s/segments.png, segments.json, segments_color.png\n", a.out.c_str());
}

}  // namespace

void register_segment(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "segment",
      "cut a map into rooms, corridors and halls joined by doors (docs/segmentation.md)");
  auto a = std::make_shared<SegmentArgs>();
  cmd->add_option("--map", a->map,
                  "a ROS map_server YAML, a plan image (white = free) or a mission's grid.gnbv")
      ->required();
  cmd->add_option("--out", a->out, "output folder")->required();
  cmd->add_option("--meters-per-pixel", a->input.meters_per_pixel,
                  "scale of a plan image (a YAML or grid.gnbv gives its own)");
  cmd->add_option("--free-thresh", a->input.free_thresh,
                  "plan images: darkness (0..1) below which a pixel is free")
      ->capture_default_str();
  cmd->add_flag("!--with-outside", a->input.inside_only,
                "also segment free space around the building (connected to the map's border)");
  cmd->add_option("--gt", a->gt,
                  "ground truth to score against: the benchmark's image (white rooms, doorways "
                  "closed by black lines) or a world with room polygons");
  cmd->add_option("--config", a->config_file, "YAML config file (its segmentation: section)");
  cmd->callback([a] { run_segment(*a); });
}

}  // namespace gridnbv::cli
