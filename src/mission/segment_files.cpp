#include "gridnbv/mission/segment_files.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "gridnbv/core/error.hpp"
#include "gridnbv/core/format.hpp"
#include "gridnbv/exploration/region_typing.hpp"
#include "gridnbv/grid/ros_map.hpp"
#include "gridnbv/io/atomic_file.hpp"
#include "gridnbv/io/png.hpp"
#include "gridnbv/render/segment_image.hpp"

namespace gridnbv {

Vec2 RasterFrame::to_metres(double col, double row) const {
  const Vec2 local((col + 0.5) * cell_m, (height - row - 0.5) * cell_m);
  return origin + Eigen::Rotation2Dd(yaw) * local;
}

SegmentSource segment_source_from_plan(const OccupancyPlan& plan, const std::string& path,
                                       bool inside_only, double seal_gaps_below_m) {
  if (!(plan.resolution_m >= kMinCellM && plan.resolution_m <= kMaxCellM))
    throw Error(path,
                "resolution must lie in [0.001, 10] m per pixel, got " + fmt_g(plan.resolution_m));
  SegmentSource s;
  s.path = path;
  s.map.width = plan.width, s.map.height = plan.height, s.map.cell_m = plan.resolution_m;
  s.map.free.resize(plan.cells.size());
  s.map.unknown.resize(plan.cells.size());
  s.occupied.resize(plan.cells.size());
  for (std::size_t i = 0; i < plan.cells.size(); ++i) {
    s.map.free[i] = plan.cells[i] == OccupancyPlan::kFree;
    s.map.unknown[i] = plan.cells[i] == OccupancyPlan::kUnknown;
    s.occupied[i] = plan.cells[i] == OccupancyPlan::kOccupied;
  }
  s.frame = {plan.resolution_m, plan.origin, plan.origin_yaw, plan.height};
  if (inside_only) {
    const std::vector<std::uint8_t> inside =
        plan_inside(plan, seal_gaps_below_m, FloorPlanSettings{}.entrances_below_m);
    if (std::find(inside.begin(), inside.end(), 1) != inside.end())
      for (std::size_t i = 0; i < inside.size(); ++i) s.map.free[i] = s.map.free[i] && inside[i];
  }
  return s;
}

SegmentSource segment_source_from_grid(const NavGrid& g, const std::string& path) {
  if (g.empty()) throw Error(path, "empty grid: nothing to segment");
  SegmentSource s;
  s.path = path;
  // On map.pgm; free: every explored cell that is no obstacle (the far floor is seen sparsely,
  // the ceiling over it densely: cells seen only from above are no walls between rooms).
  s.map = grid_free_space(g, true, FreeCells::kExplored);
  s.occupied.assign(s.map.free.size(), 0);
  for (int y = 0; y < g.height(); ++y)
    for (int x = 0; x < g.width(); ++x)
      s.occupied[static_cast<std::size_t>(g.height() - 1 - y) * g.width() + x] =
          map_cell_class(g.cell(x, y)) == MapCellClass::kOccupied;
  s.frame = {g.cell_m(), g.origin(), 0.0, g.height()};
  return s;
}

SegmentSource load_segment_source(const std::string& path, const SegmentInputOptions& o) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw Error(path, "no such file");
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".gnbv") return segment_source_from_grid(NavGrid::load(path), path);
  FloorPlanSettings fs;
  if (ext == ".yaml" || ext == ".yml")
    return segment_source_from_plan(read_ros_map(path, fs), path);
  if (!(o.meters_per_pixel > 0) || !std::isfinite(o.meters_per_pixel))
    throw Error(path, "a plan image needs its scale: --meters-per-pixel R (> 0)");
  if (!(o.free_thresh > 0 && o.free_thresh < fs.occupied_thresh))
    throw Error(path, "free_thresh must be in (0, occupied_thresh)");
  fs.meters_per_pixel = o.meters_per_pixel;
  fs.free_thresh = o.free_thresh;
  return segment_source_from_plan(read_plan_image(path, fs), path, o.inside_only,
                                  o.seal_gaps_below_m);
}

std::vector<int> ground_truth_from_image(const std::string& path, const SegmentSource& src) {
  FloorPlanSettings fs;
  fs.meters_per_pixel = src.map.cell_m;
  fs.free_thresh = 5.0 / 255.0;  // the benchmark's threshold: > 250 is a room
  const OccupancyPlan gt = read_plan_image(path, fs);
  if (gt.width != src.map.width || gt.height != src.map.height)
    throw Error(path, "ground truth is " + std::to_string(gt.width) + "x" +
                          std::to_string(gt.height) + ", the map " + std::to_string(src.map.width) +
                          "x" + std::to_string(src.map.height));
  std::vector<std::uint8_t> free(gt.cells.size());
  for (std::size_t i = 0; i < free.size(); ++i) free[i] = gt.cells[i] == OccupancyPlan::kFree;
  return label_components(free, gt.width, gt.height, true);
}

std::vector<int> ground_truth_from_rooms(const std::vector<Room>& rooms, const SegmentSource& src) {
  std::vector<int> truth(src.map.free.size(), 0);
  for (int row = 0; row < src.map.height; ++row)
    for (int col = 0; col < src.map.width; ++col) {
      const std::size_t i = static_cast<std::size_t>(row) * src.map.width + col;
      if (!src.map.free[i]) continue;
      const Vec2 p = src.frame.to_metres(col, row);
      for (std::size_t k = 0; k < rooms.size(); ++k)
        if (rooms[k].contains(p)) {
          truth[i] = static_cast<int>(k) + 1;
          break;
        }
    }
  return truth;
}

nlohmann::json segmentation_json(const Segmentation& seg, const RasterFrame& frame) {
  auto xy = [](const Vec2& p) { return nlohmann::json::array({p.x(), p.y()}); };
  nlohmann::json regions = nlohmann::json::array(), doors = nlohmann::json::array();
  for (const auto& r : seg.regions) {
    const Vec2 a = frame.to_metres(r.min_col - 0.5, r.max_row + 0.5);
    const Vec2 b = frame.to_metres(r.max_col + 0.5, r.min_row - 0.5);
    regions.push_back({{"id", r.id},
                       {"type", to_string(r.type)},
                       {"area_m2", r.area_m2},
                       {"centroid_m", xy(frame.to_metres(r.centroid_px.x(), r.centroid_px.y()))},
                       {"bbox_m", {{"min", xy(a.cwiseMin(b))}, {"max", xy(a.cwiseMax(b))}}},
                       {"width_m", r.width_m},
                       {"elongation", r.elongation},
                       {"neighbours", r.neighbours}});
  }
  for (const auto& d : seg.doors)
    doors.push_back({{"center_m", xy(frame.to_metres(d.center_px.x(), d.center_px.y()))},
                     {"width_m", d.width_m},
                     {"regions", {d.region_a, d.region_b}}});
  return {{"regions", regions}, {"doors", doors}};
}

void write_segmentation(const std::string& dir, const std::string& name, const Segmentation& seg,
                        const SegmentSource& src, const nlohmann::json& extra) {
  std::filesystem::create_directories(dir);
  const std::string base = (std::filesystem::path(dir) / name).string();
  write_png_gray16(base + ".png", seg.width, seg.height, seg.label);
  nlohmann::json j = segmentation_json(seg, src.frame);
  j["map"] = {{"source", src.path},
              {"width", seg.width},
              {"height", seg.height},
              {"resolution_m", seg.cell_m}};
  if (!extra.is_null()) j.update(extra);  // null: nothing to add
  write_file_atomic(base + ".json", [&](std::ostream& o) { o << j.dump(2) << "\n"; });
  write_png(base + "_color.png", render_segmentation(seg, src.occupied));
}

}  // namespace gridnbv
